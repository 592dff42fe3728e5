// UTF-8 <-> UTF-16 for WSTRING literals: the lexer keeps a wide literal's value as UTF-8 (the source's
// own bytes, and `$XXXX` escapes encoded), sema counts its UTF-16 code units, the emitter writes u"…".
#pragma once
#include <cstdint>
#include <string>

#include <stc/utf8.hpp>

namespace stc {

inline void append_utf8(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// UTF-16 code units of a UTF-8 text; a byte that does not start a valid sequence stands for itself
// (ISO 8859-1), so every source file gives some value.
inline std::u16string utf8_to_utf16(const std::string& s) {
  std::u16string out;
  for (std::size_t i = 0; i < s.size();) {
    unsigned cp = 0;
    std::size_t n = utf8_sequence(s, i, cp);
    if (n == 0) {
      cp = static_cast<unsigned char>(s[i]);
      n = 1;
    }
    i += n;
    if (cp >= 0x10000) {
      cp -= 0x10000;
      out += static_cast<char16_t>(0xD800 + (cp >> 10));
      out += static_cast<char16_t>(0xDC00 + (cp & 0x3FF));
    } else {
      out += static_cast<char16_t>(cp);
    }
  }
  return out;
}

inline std::size_t utf16_length(const std::string& utf8) { return utf8_to_utf16(utf8).size(); }

}  // namespace stc
