// stc support library: value display for the ST test runner and diagnostics.
//
// NOT for the control path: returns std::string (heap). Forms:
//   BOOL TRUE/FALSE; integers in decimal (SINT/USINT/BYTE as numbers, not characters);
//   REAL %.9g and LREAL %.17g (enough digits to read the exact value back);
//   TIME T#1s500ms; DATE D#2024-02-29, TOD TOD#12:30:15.25, DT DT#2024-02-29-12:30:15;
//   WSTRING "…" ($" $$ $XXXX); STRING quoted as an IEC literal ('it$'s', '$$', '$N', '$0A' ...);
//   Array [a, b, c].
#pragma once

#include <cstdio>
#include <string>
#include <type_traits>

#include "iec_array.hpp"
#include "iec_convert.hpp"
#include "iec_string.hpp"
#include "iec_types.hpp"

namespace iec {

// A string as an IEC literal: quoted, with $-escapes for quotes, dollars and non-printing bytes.
inline std::string quote_iec(const char* p, std::size_t n) {
  static const char hex[] = "0123456789ABCDEF";
  std::string r;
  r.reserve(n + 2);
  r.push_back('\'');
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(p[i]);
    switch (c) {
      case '\'': r += "$'"; break;
      case '$': r += "$$"; break;
      case '\n': r += "$N"; break;
      case '\r': r += "$R"; break;
      case '\t': r += "$T"; break;
      case '\f': r += "$P"; break;
      default:
        if (c < 0x20 || c >= 0x7F) {
          r.push_back('$');
          r.push_back(hex[c >> 4]);
          r.push_back(hex[c & 15]);
        } else {
          r.push_back(static_cast<char>(c));
        }
    }
  }
  r.push_back('\'');
  return r;
}

// A WSTRING as an IEC literal: "…" with $" $$ and $XXXX (four hex digits) for what is not printable ASCII.
inline std::string quote_iec_wide(const char16_t* p, std::size_t n) {
  static const char* hex = "0123456789ABCDEF";
  std::string r = "\"";
  for (std::size_t i = 0; i < n; ++i) {
    const char16_t c = p[i];
    if (c == u'"' || c == u'$') {
      r += '$';
      r += static_cast<char>(c);
    } else if (c >= 0x20 && c < 0x7F) {
      r += static_cast<char>(c);
    } else {
      r += '$';
      for (int k = 12; k >= 0; k -= 4) r += hex[(c >> k) & 15];
    }
  }
  return r + "\"";
}

template <class T>
std::string to_display(const T& v) {
  if constexpr (std::is_same<T, bool>::value || detail::is_int<T>::value || std::is_same<T, TIME>::value ||
                detail::is_date_kind<T>::value) {
    detail::TextBuf t;
    detail::format_value(t, v);
    return std::string(t.b, t.n);
  } else if constexpr (std::is_floating_point<T>::value) {
    char buf[64];
    const int n = std::snprintf(buf, sizeof buf, std::is_same<T, float>::value ? "%.9g" : "%.17g",
                                static_cast<double>(v));
    return std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0u);
  } else if constexpr (detail::is_wstring<T>::value) {
    return quote_iec_wide(v.data(), v.len());
  } else if constexpr (detail::is_string<T>::value) {
    const detail::StrView s = detail::view(v);
    return quote_iec(s.p, s.n);
  } else if constexpr (detail::is_array<T>::value) {
    std::string r = "[";
    for (long long i = T::lower; i <= T::upper; ++i) {
      if (i != T::lower) r += ", ";
      r += to_display(v.v[i - T::lower]);
    }
    r += "]";
    return r;
  } else {
    static_assert(sizeof(T) == 0, "to_display: unsupported type");
  }
}

inline std::string to_display(const char* s) {
  const detail::StrView v = detail::view(s);
  return quote_iec(v.p, v.n);
}

} // namespace iec
