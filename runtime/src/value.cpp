#include "deltaplc/runtime/value.hpp"

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <stc/iec_display.hpp>
#include <stc/iec_meta.hpp>
#include <stc/utf8.hpp>

namespace deltaplc::runtime {

using iec::TypeCode;

std::size_t storage_size(TypeCode c) noexcept {
  switch (c) {
    case TypeCode::BOOL:
    case TypeCode::SINT:
    case TypeCode::USINT:
    case TypeCode::BYTE: return 1;
    case TypeCode::INT:
    case TypeCode::UINT:
    case TypeCode::WORD: return 2;
    case TypeCode::DINT:
    case TypeCode::UDINT:
    case TypeCode::DWORD:
    case TypeCode::REAL: return 4;
    case TypeCode::LINT:
    case TypeCode::ULINT:
    case TypeCode::LWORD:
    case TypeCode::LREAL:
    case TypeCode::TIME:
    case TypeCode::DATE:
    case TypeCode::TOD:
    case TypeCode::DT: return 8;
    case TypeCode::STRING:
    case TypeCode::WSTRING: return 0;
  }
  return 0;
}

bool is_string(TypeCode c) noexcept { return c == TypeCode::STRING || c == TypeCode::WSTRING; }
bool is_known(TypeCode c) noexcept { return static_cast<unsigned>(c) <= static_cast<unsigned>(iec::kLastTypeCode); }

bool is_signed_int(TypeCode c) noexcept {
  return c == TypeCode::SINT || c == TypeCode::INT || c == TypeCode::DINT || c == TypeCode::LINT;
}
bool is_unsigned_int(TypeCode c) noexcept {
  switch (c) {
    case TypeCode::USINT:
    case TypeCode::UINT:
    case TypeCode::UDINT:
    case TypeCode::ULINT:
    case TypeCode::BYTE:
    case TypeCode::WORD:
    case TypeCode::DWORD:
    case TypeCode::LWORD: return true;
    default: return false;
  }
}

Value Value::from_bits(TypeCode code, std::uint64_t bits) {
  Value v;
  v.code_ = code;
  const std::size_t n = storage_size(code);
  if (code == TypeCode::BOOL) bits = bits ? 1 : 0;
  else if (n > 0 && n < 8) bits &= (std::uint64_t{1} << (8 * n)) - 1;
  v.bits_ = is_string(code) ? 0 : bits;
  return v;
}

Value Value::from_wstring(std::u16string text) {
  Value v;
  v.code_ = TypeCode::WSTRING;
  v.wtext_ = std::move(text);
  return v;
}

Value Value::from_string(std::string text) {
  Value v;
  v.code_ = TypeCode::STRING;
  v.text_ = std::move(text);
  return v;
}

Value Value::from_enum(const stc::EnumType* enumeration, TypeCode code, std::uint64_t bits) {
  Value v = from_bits(code, bits);
  v.enum_ = enumeration;
  return v;
}

namespace {
// The enumerator value an integer base's bits stand for (the representation of stc::EnumValue).
long long enum_key(const Value& v) noexcept {
  return is_signed_int(v.code()) ? static_cast<long long>(v.as_int()) : static_cast<long long>(v.as_uint());
}
}  // namespace

const char* Value::enumerator() const noexcept {
  if (!enum_) return nullptr;
  const long long k = enum_key(*this);
  for (std::size_t i = 0; i < enum_->count; ++i)
    if (enum_->values[i].value == k) return enum_->values[i].name;
  return nullptr;
}

std::int64_t Value::as_int() const noexcept {
  const std::size_t n = storage_size(code_);
  if (n == 0 || n >= 8) return static_cast<std::int64_t>(bits_);
  const unsigned shift = static_cast<unsigned>(64 - 8 * n);
  return static_cast<std::int64_t>(bits_ << shift) >> shift;  // sign-extend
}

std::uint64_t Value::as_uint() const noexcept { return bits_; }

double Value::as_real() const noexcept {
  if (code_ == TypeCode::REAL) {
    float f;
    const std::uint32_t b = static_cast<std::uint32_t>(bits_);
    std::memcpy(&f, &b, sizeof f);
    return f;
  }
  double d;
  std::memcpy(&d, &bits_, sizeof d);
  return d;
}

std::string Value::to_string() const {
  if (const char* name = enumerator()) return name;  // an unknown value falls through to its number
  switch (code_) {
    case TypeCode::BOOL: return iec::to_display(as_bool());
    case TypeCode::SINT:
    case TypeCode::INT:
    case TypeCode::DINT:
    case TypeCode::LINT: return iec::to_display(static_cast<iec::LINT>(as_int()));
    case TypeCode::REAL: return iec::to_display(static_cast<float>(as_real()));
    case TypeCode::LREAL: return iec::to_display(as_real());
    case TypeCode::TIME: return iec::to_display(as_time());
    case TypeCode::DATE: return iec::to_display(iec::DATE{as_ns()});
    case TypeCode::TOD: return iec::to_display(iec::TOD{as_ns()});
    case TypeCode::DT: return iec::to_display(iec::DT{as_ns()});
    case TypeCode::STRING: return iec::quote_iec(text_.data(), text_.size());
    case TypeCode::WSTRING: return iec::quote_iec_wide(wtext_.data(), wtext_.size());
    default: return iec::to_display(static_cast<iec::ULINT>(as_uint()));
  }
}

// ------------------------------------------------------------------------------------ parsing
namespace {

[[noreturn]] void bad(std::string_view text, TypeCode code, const std::string& why) {
  throw BadValue("'" + std::string(text) + "' is not a valid " + iec::type_name(code) + ": " + why);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

// Removes a typed-literal prefix "INT#" (which must name `code`); leaves based literals (16#FF).
std::string_view strip_type_prefix(std::string_view s, TypeCode code, std::string_view original) {
  const std::size_t hash = s.find('#');
  if (hash == std::string_view::npos) return s;
  const std::string_view head = s.substr(0, hash);
  if (head.empty() || std::isdigit(static_cast<unsigned char>(head[0])) || head[0] == '-' || head[0] == '+') return s;
  if (code == TypeCode::TIME && (iequal(head, "T") || iequal(head, "TIME") || iequal(head, "LTIME"))) return s;
  if ((code == TypeCode::DATE || code == TypeCode::TOD || code == TypeCode::DT) &&
      iec::is_date_prefix(code == TypeCode::DATE ? 'D' : code == TypeCode::TOD ? 'T' : 'X', head.data(), head.size()))
    return s.substr(hash + 1);
  if (is_string(code)) return s;
  if (!iequal(head, iec::type_name(code)))
    bad(original, code, "the literal is typed " + std::string(head) + "#, the variable is " + iec::type_name(code));
  return s.substr(hash + 1);
}

// Digits of `base` with single '_' between digits; value accumulated in unsigned __int128.
bool digits(std::string_view s, unsigned base, unsigned __int128& out) {
  if (s.empty() || s.front() == '_' || s.back() == '_') return false;
  out = 0;
  bool prev_us = false;
  for (char ch : s) {
    if (ch == '_') {
      if (prev_us) return false;
      prev_us = true;
      continue;
    }
    prev_us = false;
    const int c = std::toupper(static_cast<unsigned char>(ch));
    unsigned d;
    if (c >= '0' && c <= '9') d = static_cast<unsigned>(c - '0');
    else if (c >= 'A' && c <= 'F') d = static_cast<unsigned>(c - 'A' + 10);
    else return false;
    if (d >= base) return false;
    out = out * base + d;
    if (out > (static_cast<unsigned __int128>(1) << 65)) return false;  // far beyond any type
  }
  return true;
}

void int_range(TypeCode code, __int128& lo, __int128& hi) {
  const std::size_t n = storage_size(code);
  if (is_signed_int(code)) {
    hi = (static_cast<__int128>(1) << (8 * n - 1)) - 1;
    lo = -hi - 1;
  } else {
    lo = 0;
    hi = (static_cast<__int128>(1) << (8 * n)) - 1;
  }
}

std::string i128(__int128 v) {
  if (v == 0) return "0";
  const bool neg = v < 0;
  unsigned __int128 u = neg ? static_cast<unsigned __int128>(-v) : static_cast<unsigned __int128>(v);
  std::string s;
  while (u) {
    s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(u % 10)));
    u /= 10;
  }
  return neg ? "-" + s : s;
}

Value parse_int(TypeCode code, std::string_view s, std::string_view original) {
  bool neg = false;
  unsigned base = 10;
  std::string_view body = s;
  const std::size_t hash = s.find('#');
  if (hash != std::string_view::npos) {
    const std::string_view b = s.substr(0, hash);
    if (b == "2") base = 2;
    else if (b == "8") base = 8;
    else if (b == "16") base = 16;
    else bad(original, code, "the base of a based literal must be 2, 8 or 16");
    body = s.substr(hash + 1);
  } else if (!body.empty() && (body.front() == '-' || body.front() == '+')) {
    neg = body.front() == '-';
    body.remove_prefix(1);
  }
  unsigned __int128 mag = 0;
  if (!digits(body, base, mag)) bad(original, code, "expected an integer (decimal, or 2#/8#/16# digits)");
  const __int128 v = neg ? -static_cast<__int128>(mag) : static_cast<__int128>(mag);
  __int128 lo, hi;
  int_range(code, lo, hi);
  if (v < lo || v > hi)
    throw BadValue(std::string(original) + " is out of range for " + iec::type_name(code) + " (" + i128(lo) + ".." +
                   i128(hi) + ")");
  return Value::from_bits(code, static_cast<std::uint64_t>(v));
}

Value parse_real(TypeCode code, std::string_view s, std::string_view original) {
  std::string clean;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '_') {
      if (i == 0 || i + 1 >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i - 1])) ||
          !std::isdigit(static_cast<unsigned char>(s[i + 1])))
        bad(original, code, "'_' is only allowed between digits");
      continue;
    }
    clean += s[i];
  }
  std::string_view c = clean;
  bool neg = false;
  std::string_view mag = c;
  if (!mag.empty() && (mag.front() == '-' || mag.front() == '+')) {
    neg = mag.front() == '-';
    mag.remove_prefix(1);
  }
  double d;
  if (iequal(mag, "inf") || iequal(mag, "infinity")) {
    d = neg ? -HUGE_VAL : HUGE_VAL;
  } else if (iequal(mag, "nan")) {
    d = neg ? -std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::quiet_NaN();
  } else {
    // IEC real literal: digits [. digits] [e [sign] digits]; also "1." is not allowed, ".5" neither.
    std::size_t i = 0;
    auto run = [&](void) {
      const std::size_t st = i;
      while (i < mag.size() && std::isdigit(static_cast<unsigned char>(mag[i]))) ++i;
      return i > st;
    };
    if (!run()) bad(original, code, "expected a number such as 1.5, -2, 3.0E-3");
    if (i < mag.size() && mag[i] == '.') {
      ++i;
      if (!run()) bad(original, code, "digits are expected after the '.'");
    }
    if (i < mag.size() && (mag[i] == 'e' || mag[i] == 'E')) {
      ++i;
      if (i < mag.size() && (mag[i] == '+' || mag[i] == '-')) ++i;
      if (!run()) bad(original, code, "digits are expected in the exponent");
    }
    if (i != mag.size()) bad(original, code, "unexpected '" + std::string(mag.substr(i)) + "'");
    errno = 0;
    d = std::strtod(clean.c_str(), nullptr);
    if (errno == ERANGE && std::isinf(d)) throw BadValue(std::string(original) + " is out of range for " + iec::type_name(code));
  }
  std::uint64_t bits;
  if (code == TypeCode::REAL) {
    if (std::isfinite(d) && std::fabs(d) > static_cast<double>(FLT_MAX))
      throw BadValue(std::string(original) + " is out of range for REAL (|x| <= 3.40282347E+38)");
    const float f = static_cast<float>(d);
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    bits = b;
  } else {
    std::memcpy(&bits, &d, sizeof bits);
  }
  return Value::from_bits(code, bits);
}

Value parse_time(std::string_view s, std::string_view original) {
  const TypeCode code = TypeCode::TIME;
  const std::size_t hash = s.find('#');
  if (hash != std::string_view::npos) s = s.substr(hash + 1);  // T#, TIME#, LTIME# (checked before)
  bool neg = false;
  if (!s.empty() && (s.front() == '-' || s.front() == '+')) {
    neg = s.front() == '-';
    s.remove_prefix(1);
  }
  if (s.empty()) bad(original, code, "expected a duration such as T#1s500ms");
  struct Unit {
    const char* name;
    __int128 ns;
  };
  static const Unit units[] = {{"d", 86400000000000LL}, {"h", 3600000000000LL}, {"m", 60000000000LL},
                               {"s", 1000000000LL},     {"ms", 1000000LL},      {"us", 1000LL},
                               {"ns", 1LL}};
  __int128 total = 0;
  int last_unit = -1;
  bool had_fraction = false;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '_') {
      ++i;
      continue;
    }
    if (had_fraction) bad(original, code, "only the last component may have a fraction");
    const std::size_t st = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    if (i == st) bad(original, code, "a number is expected before each unit (d h m s ms us ns)");
    unsigned __int128 whole = 0;
    for (std::size_t k = st; k < i; ++k) {
      whole = whole * 10 + static_cast<unsigned>(s[k] - '0');
      if (whole > (static_cast<unsigned __int128>(1) << 70)) bad(original, code, "out of range");
    }
    unsigned __int128 frac = 0, frac_den = 1;
    if (i < s.size() && s[i] == '.') {
      ++i;
      const std::size_t fs = i;
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
        if (frac_den < static_cast<unsigned __int128>(1000000000000000000ULL)) {
          frac = frac * 10 + static_cast<unsigned>(s[i] - '0');
          frac_den *= 10;
        }
        ++i;
      }
      if (i == fs) bad(original, code, "digits are expected after the '.'");
      had_fraction = true;
    }
    const std::size_t us = i;
    while (i < s.size() && std::isalpha(static_cast<unsigned char>(s[i]))) ++i;
    const std::string_view uname = s.substr(us, i - us);
    int u = -1;
    for (int k = 0; k < 7; ++k)
      if (iequal(uname, units[k].name)) u = k;
    if (u < 0) bad(original, code, uname.empty() ? "a unit (d h m s ms us ns) is expected" : "unknown unit '" + std::string(uname) + "'");
    if (u <= last_unit) bad(original, code, "units must appear once each, largest first");
    last_unit = u;
    total += static_cast<__int128>(whole) * units[u].ns;
    if (frac) total += static_cast<__int128>((frac * static_cast<unsigned __int128>(units[u].ns) + frac_den / 2) / frac_den);
    if (total > static_cast<__int128>(std::numeric_limits<std::int64_t>::max()) + (neg ? 1 : 0))
      throw BadValue(std::string(original) + " is out of range for TIME (about +-292 years)");
  }
  const __int128 v = neg ? -total : total;
  return Value::from_bits(code, static_cast<std::uint64_t>(static_cast<std::int64_t>(v)));
}

// DATE, TOD, DT: the support library's parser (the one stc's lexer reads literals with); the whole
// text must be the literal.
Value parse_date(TypeCode code, std::string_view s, std::string_view original) {
  const char kind = code == TypeCode::DATE ? 'D' : code == TypeCode::TOD ? 'T' : 'X';
  const iec::DateText r = iec::parse_date_text(kind, s.data(), s.size());
  if (r.error == iec::DateTextError::Day)
    bad(original, code, "the day must be 1.." + std::to_string(r.days_in_month) + " in " + std::to_string(r.year) +
                            "-" + (r.month < 10 ? "0" : "") + std::to_string(r.month));
  if (r.error == iec::DateTextError::Range) throw BadValue(std::string(original) + " is out of range for " +
                                                           iec::type_name(code) + " (" + iec::date_text_error(r.error) + ")");
  if (r.error != iec::DateTextError::None) bad(original, code, iec::date_text_error(r.error));
  if (r.used != s.size()) bad(original, code, "unexpected '" + std::string(s.substr(r.used)) + "'");
  return Value::from_bits(code, static_cast<std::uint64_t>(r.ns));
}

int hex_digit(char h) {
  if (h >= '0' && h <= '9') return h - '0';
  h = static_cast<char>(std::toupper(static_cast<unsigned char>(h)));
  if (h >= 'A' && h <= 'F') return h - 'A' + 10;
  return -1;
}
// The character of a one-letter escape ($N, $L, $R, $T, $P, $$, and the literal's own quote); -1 if none.
int letter_escape(char e, char quote) {
  if (e == quote) return quote;
  switch (std::toupper(static_cast<unsigned char>(e))) {
    case '$': return '$';
    case 'L':
    case 'N': return '\n';
    case 'R': return '\r';
    case 'T': return '\t';
    case 'P': return '\f';
    default: return -1;
  }
}

// WSTRING: "…" with $-escapes ($hhhh: one UTF-16 code unit), or unquoted; characters are UTF-8.
Value parse_wstring(std::uint32_t capacity, std::string_view s, std::string_view original) {
  const TypeCode code = TypeCode::WSTRING;
  const bool quoted = s.size() >= 2 && s.front() == '"' && s.back() == '"';
  if (!quoted && !s.empty() && s.front() == '"') bad(original, code, "the quoted text has no closing \"");
  const std::size_t end = quoted ? s.size() - 1 : s.size();
  std::u16string out;
  for (std::size_t i = quoted ? 1 : 0; i < end;) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (quoted && c == '"') bad(original, code, "a double quote inside a quoted WSTRING must be written $\"");
    if (quoted && c == '$') {
      if (i + 1 >= end) bad(original, code, "'$' at the end of the string");
      const char e = s[i + 1];
      const int l = letter_escape(e, '"');
      if (l >= 0) {
        out += static_cast<char16_t>(l);
        i += 2;
        continue;
      }
      int v = 0;
      for (std::size_t k = 1; k <= 4; ++k) {
        const int h = i + k < end ? hex_digit(s[i + k]) : -1;
        if (h < 0) bad(original, code, "unknown escape '$" + std::string(1, e) + "' (a code unit is $ and four hex digits)");
        v = v * 16 + h;
      }
      out += static_cast<char16_t>(v);
      i += 5;
      continue;
    }
    // one UTF-8 sequence -> a code point -> one or two UTF-16 code units
    unsigned cp = 0;
    const std::size_t len = stc::utf8_sequence(s.substr(0, end), i, cp);
    if (len == 0) bad(original, code, "byte " + std::to_string(i) + " is not valid UTF-8");
    if (cp >= 0x10000) {
      out += static_cast<char16_t>(0xD800 + ((cp - 0x10000) >> 10));
      out += static_cast<char16_t>(0xDC00 + ((cp - 0x10000) & 0x3FF));
    } else {
      out += static_cast<char16_t>(cp);
    }
    i += len;
  }
  if (out.size() > capacity)
    throw BadValue("'" + std::string(original) + "' has " + std::to_string(out.size()) +
                   " characters, more than the capacity " + std::to_string(capacity));
  return Value::from_wstring(std::move(out));
}

Value parse_string(std::uint32_t capacity, std::string_view s, std::string_view original) {
  std::string out;
  if (!s.empty() && s.front() == '\'' && (s.size() < 2 || s.back() != '\''))
    bad(original, TypeCode::STRING, "the quoted text has no closing '");
  if (s.size() >= 2 && s.front() == '\'' && s.back() == '\'') {
    for (std::size_t i = 1; i + 1 < s.size(); ++i) {
      char c = s[i];
      if (c == '\'') bad(original, TypeCode::STRING, "a quote inside a quoted string must be written $'");
      if (c != '$') {
        out += c;
        continue;
      }
      if (i + 2 >= s.size()) bad(original, TypeCode::STRING, "'$' at the end of the string");
      const char e = s[++i];
      const int l = letter_escape(e, '\'');
      if (l >= 0) {
        out += static_cast<char>(l);
        continue;
      }
      if (i + 2 >= s.size() || hex_digit(e) < 0 || hex_digit(s[i + 1]) < 0)
        bad(original, TypeCode::STRING, "unknown escape '$" + std::string(1, e) + "'");
      out += static_cast<char>(hex_digit(e) * 16 + hex_digit(s[i + 1]));
      ++i;
    }
  } else {
    out = std::string(s);
  }
  if (out.size() > capacity)
    throw BadValue("'" + std::string(original) + "' has " + std::to_string(out.size()) +
                   " characters, more than the capacity " + std::to_string(capacity));
  return Value::from_string(std::move(out));
}

}  // namespace

Value parse_value(TypeCode code, std::uint32_t capacity, std::string_view text) {
  if (code == TypeCode::STRING) return parse_string(capacity, text, text);  // blanks are characters
  if (code == TypeCode::WSTRING) return parse_wstring(capacity, text, text);
  if (!is_known(code)) throw BadValue(std::string("type code ") + std::to_string(static_cast<unsigned>(code)) +
                                      " is not known to this runtime");
  const std::string_view s = strip_type_prefix(trim(text), code, text);
  if (s.empty()) bad(text, code, "empty value");
  switch (code) {
    case TypeCode::BOOL:
      if (iequal(s, "TRUE") || s == "1") return Value::from_bits(code, 1);
      if (iequal(s, "FALSE") || s == "0") return Value::from_bits(code, 0);
      bad(text, code, "expected TRUE, FALSE, 1 or 0");
    case TypeCode::REAL:
    case TypeCode::LREAL: return parse_real(code, s, text);
    case TypeCode::TIME: return parse_time(s, text);
    case TypeCode::DATE:
    case TypeCode::TOD:
    case TypeCode::DT: return parse_date(code, s, text);
    default: return parse_int(code, s, text);
  }
}

std::string describe_enumeration(const stc::EnumType& e) {
  std::string s = std::string(e.name) + " (";
  for (std::size_t i = 0; i < e.count; ++i)
    s += (i ? ", " : "") + std::string(e.values[i].name) + " = " + std::to_string(e.values[i].value);
  return s + ")";
}

Value parse_enum_value(const stc::EnumType& e, TypeCode code, std::string_view text, std::string_view declared_type) {
  std::string_view s = trim(text);
  const std::size_t hash = s.find('#');
  if (hash != std::string_view::npos) {
    const std::string_view head = trim(s.substr(0, hash));
    if (iequal(head, e.name) || (!declared_type.empty() && iequal(head, declared_type))) {
      s = trim(s.substr(hash + 1));
    } else if (!head.empty() && !std::isdigit(static_cast<unsigned char>(head[0]))) {
      throw BadValue("'" + std::string(text) + "' is not a valid " + e.name + ": the literal is typed " +
                     std::string(head) + "#, the variable is " + e.name);
    }  // else a based integer literal (16#05)
  }
  const auto invalid = [&](const char* what) -> BadValue {
    return BadValue("'" + std::string(text) + "' is not " + what + " of " + describe_enumeration(e));
  };
  if (s.empty()) throw invalid("an enumerator");
  const char c0 = s.front();
  if (std::isdigit(static_cast<unsigned char>(c0)) || c0 == '-' || c0 == '+') {
    Value v;
    try {
      v = parse_value(code, 0, s);
    } catch (const BadValue&) {
      throw invalid("a value");  // malformed or beyond the base type: either way not an enumerator
    }
    v = Value::from_enum(&e, code, v.bits());
    if (!v.enumerator()) throw invalid("a value");
    return v;
  }
  for (std::size_t i = 0; i < e.count; ++i)
    if (iequal(s, e.values[i].name)) return Value::from_enum(&e, code, static_cast<std::uint64_t>(e.values[i].value));
  throw invalid("an enumerator");
}

}  // namespace deltaplc::runtime
