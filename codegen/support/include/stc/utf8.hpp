// stc support library: reading UTF-8 (host side: the PLCopen XML writer, the runtime's WSTRING text).
#pragma once

#include <cstddef>
#include <string_view>

namespace stc {

// Length of the valid UTF-8 sequence at s[i] and its code point, or 0 if the bytes are not valid
// UTF-8 (a truncated sequence, overlong forms, surrogates and values above U+10FFFF are invalid).
inline std::size_t utf8_sequence(std::string_view s, std::size_t i, unsigned& cp) noexcept {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n;
  unsigned min;
  if (c < 0x80) {
    cp = c;
    return 1;
  } else if ((c & 0xE0) == 0xC0) {
    n = 2, cp = c & 0x1F, min = 0x80;
  } else if ((c & 0xF0) == 0xE0) {
    n = 3, cp = c & 0x0F, min = 0x800;
  } else if ((c & 0xF8) == 0xF0) {
    n = 4, cp = c & 0x07, min = 0x10000;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

}  // namespace stc
