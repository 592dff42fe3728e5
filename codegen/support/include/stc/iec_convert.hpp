// stc support library: the <type>_TO_<type> conversions and TRUNC.
//
//   iec::convert<To>(v)   for To, From among BOOL, SINT..ULINT, BYTE..LWORD, REAL, LREAL, TIME,
//                         String<N> (and C strings as a source).
//   iec::trunc<To>(r)     TRUNC: REAL/LREAL -> integer, toward zero.
//
// Rules (IEC 61131-3, 3rd ed., 6.6.2.5.6 and Table 22; CODESYS where the standard leaves it
// to the implementer):
//  * integer -> integer (incl. BYTE..LWORD, which are plain bit conversions): modulo 2^n, i.e.
//    the low n bits reinterpreted (DINT_TO_INT(70000) = 4464, INT_TO_UINT(-1) = 65535).
//  * REAL/LREAL -> integer: round to nearest, ties to EVEN. The standard requires "the
//    convention of IEC 60559, according to which, if the two nearest integers are equally
//    near, the result shall be the nearest even integer", with the examples
//    REAL_TO_INT(1.5) = 2, REAL_TO_INT(-1.5) = -2, REAL_TO_INT(2.5) = 2, REAL_TO_INT(-2.5) = -2
//    (IEC 61131-3 Table 22, footnote on REAL/LREAL -> ANY_INT conversion; same text in the 2nd
//    edition 2003, Table 22 note b). So 2.5 -> 2, not 3: ties are NOT rounded away from zero.
//    NaN -> 0, +-inf or out of range -> saturated to the type's min/max; both raise
//    ConversionOverflow. The rounding does not depend on the FPU rounding mode.
//  * TRUNC: toward zero, same NaN/range rules.
//  * LREAL -> REAL: IEEE rounding; a finite value beyond REAL's range becomes +-inf and raises
//    ConversionOverflow (NaN and inf pass through without a fault).
//  * integer/real -> REAL/LREAL: the nearest representable value (never a fault).
//  * BOOL -> number: 0/1; number -> BOOL: <> 0 (a NaN gives FALSE and raises
//    ConversionOverflow); TIME -> BOOL: <> T#0s; BOOL -> TIME: T#0ms / T#1ms.
//  * number -> TIME and TIME -> number count MILLISECONDS (as CODESYS):
//    DINT_TO_TIME(1500) = T#1s500ms, LREAL_TO_TIME(1.5) = T#1ms500us, TIME_TO_DINT(T#1s) = 1000.
//    TIME -> integer truncates to whole ms toward zero, then wraps like integer -> integer.
//    TIME -> REAL/LREAL keeps the fraction (T#1500us -> 1.5). integer/real -> TIME rounds to
//    the nearest ns (ties to even) and saturates with ConversionOverflow.
//  * anything -> STRING: BOOL 'TRUE'/'FALSE'; integers in decimal; REAL/LREAL the shortest
//    text that reads back to the same value ('1.5', '0.1', '1e+20', 'inf', 'nan');
//    TIME as 'T#1d2h3m4s5ms6us7ns' with zero parts left out ('T#0ms' for zero).
//    A result longer than the target's capacity is cut and raises StringOverflow.
//  * STRING -> value: IEC literal forms, case-insensitive, surrounding blanks ignored, with an
//    optional type prefix ('INT#5', 'REAL#1.5'): integers with '_' separators ('1_000'),
//    based integers '2#1010', '8#17', '16#FF' (a based literal is a bit pattern:
//    STRING_TO_INT('16#FFFF') = -1), reals '1.5', '-1.5E3', '1e3', 'inf', 'nan';
//    a real string converted to an integer type rounds as above; BOOL 'TRUE', 'FALSE', '1', '0';
//    TIME 'T#1s500ms', 'TIME#-2.5s', 't#1h_30m' (units d h m s ms us ns, the last may have a
//    fraction), or a bare number meaning ms ('1500'); DATE/TOD/DT in the literal form with the
//    prefix optional ('D#2024-02-29', 'TIME_OF_DAY#12:30:15.5', '2024-02-29-12:30:15'), read by
//    stc's literal parser (a day that does not exist is malformed). Anything else gives 0 (FALSE,
//    T#0s, D#1970-01-01) and raises ConversionOverflow; an out-of-range number saturates and
//    raises it too.
//
// Every conversion takes trailing `file`/`line` arguments defaulted to the call site, so a
// fault points at the .st line. No conversion is undefined for any input.
#pragma once

#include <charconv>
#include <cstddef>
#include <system_error>
#include <type_traits>

#include "iec_arith.hpp"
#include "iec_date.hpp"
#include "iec_runtime.hpp"
#include "iec_string.hpp"
#include "iec_types.hpp"

namespace iec {

namespace detail {

template <class T>
struct is_string : std::false_type {};
template <std::size_t N>
struct is_string<String<N>> : std::true_type {};

template <class T>
struct is_wstring : std::false_type {};
template <std::size_t N>
struct is_wstring<WString<N>> : std::true_type {};

// STRING <-> WSTRING: a byte is the code unit of the same value (ISO 8859-1); a code unit above 255
// has no STRING character and becomes '?' (no fault: the text stays readable).
template <std::size_t N, class C, std::size_t M>
constexpr WString<N> widen(const BasicString<C, M>& s, const char* file, int line) noexcept {
  WString<N> r;
  bool ok = true;
  for (std::size_t i = 0; i < s.len(); ++i)
    ok = r.push_back(static_cast<char16_t>(static_cast<std::make_unsigned_t<C>>(s.data()[i]))) && ok;
  if (!ok) raise_fault(Fault::StringOverflow, file, line);
  return r;
}
template <std::size_t N, std::size_t M>
constexpr String<N> narrow(const WString<M>& s, const char* file, int line) noexcept {
  String<N> r;
  bool ok = true;
  for (std::size_t i = 0; i < s.len(); ++i) {
    const char16_t c = s.data()[i];
    ok = r.push_back(c <= 0xFF ? static_cast<char>(static_cast<unsigned char>(c)) : '?') && ok;
  }
  if (!ok) raise_fault(Fault::StringOverflow, file, line);
  return r;
}

template <class T>
constexpr bool is_cstr_v = std::is_same<T, const char*>::value || std::is_same<T, char*>::value;

constexpr std::int64_t kNsPerMs = 1000000;

// ---- integer <-> integer -----------------------------------------------------------------------
template <class To, class From>
constexpr To int_to_int(From v) noexcept {
  // From -> uint64 is modulo 2^64; truncating to To's width and reinterpreting is modulo 2^n.
  return static_cast<To>(static_cast<std::make_unsigned_t<To>>(static_cast<std::uint64_t>(v)));
}

// ---- REAL/LREAL -> REAL/LREAL ------------------------------------------------------------------
template <class To, class From>
constexpr To real_to_real(From v, const char* file, int line) noexcept {
  if constexpr (sizeof(To) >= sizeof(From)) {
    (void)file;
    (void)line;
    return static_cast<To>(v);
  } else {
    constexpr double lim = 0x1.ffffffp+127; // FLT_MAX + half an ulp: first value rounding to inf
    constexpr double dmax = std::numeric_limits<double>::max();
    if (v >= lim && v <= dmax) {
      raise_fault(Fault::ConversionOverflow, file, line);
      return std::numeric_limits<To>::infinity();
    }
    if (v <= -lim && v >= -dmax) {
      raise_fault(Fault::ConversionOverflow, file, line);
      return -std::numeric_limits<To>::infinity();
    }
    return static_cast<To>(v);
  }
}

// ---- REAL/LREAL -> integer ---------------------------------------------------------------------
template <class To, class F>
constexpr To real_to_int_round(F v, const char* file, int line) noexcept {
  int st = 0;
  const To r = real_to_int_checked<To>(round_half_even(v), st);
  if (st != 0) raise_fault(Fault::ConversionOverflow, file, line);
  return r;
}
template <class To, class F>
constexpr To real_to_int_trunc(F v, const char* file, int line) noexcept {
  int st = 0;
  const To r = real_to_int_checked<To>(trunc_toward_zero(v), st);
  if (st != 0) raise_fault(Fault::ConversionOverflow, file, line);
  return r;
}

// ---- integer/real (milliseconds) -> TIME ------------------------------------------------------
template <class From>
constexpr TIME int_ms_to_time(From v, const char* file, int line) noexcept {
  constexpr std::int64_t hi = INT64_MAX / kNsPerMs;
  constexpr std::int64_t lo = INT64_MIN / kNsPerMs;
  if constexpr (std::is_signed<From>::value) {
    const std::int64_t x = static_cast<std::int64_t>(v);
    if (x > hi) {
      raise_fault(Fault::ConversionOverflow, file, line);
      return TIME{INT64_MAX};
    }
    if (x < lo) {
      raise_fault(Fault::ConversionOverflow, file, line);
      return TIME{INT64_MIN};
    }
    return TIME{x * kNsPerMs};
  } else {
    const std::uint64_t x = static_cast<std::uint64_t>(v);
    if (x > static_cast<std::uint64_t>(hi)) {
      raise_fault(Fault::ConversionOverflow, file, line);
      return TIME{INT64_MAX};
    }
    return TIME{static_cast<std::int64_t>(x) * kNsPerMs};
  }
}
template <class F>
constexpr TIME real_ms_to_time(F v, const char* file, int line) noexcept {
  int st = 0;
  const std::int64_t r = real_to_int_checked<std::int64_t>(round_half_even(static_cast<double>(v) * 1e6), st);
  if (st != 0) raise_fault(Fault::ConversionOverflow, file, line);
  return TIME{r};
}

// ---- text helpers --------------------------------------------------------------------------------
constexpr bool is_blank(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}
constexpr char upper(char c) noexcept { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }
constexpr bool is_alpha(char c) noexcept { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
constexpr bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
constexpr int digit_value(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'z') return c - 'a' + 10;
  if (c >= 'A' && c <= 'Z') return c - 'A' + 10;
  return 99;
}
constexpr bool ieq(StrView s, const char* lit) noexcept {
  std::size_t i = 0;
  for (; i < s.n; ++i) {
    if (lit[i] == '\0' || upper(s.p[i]) != upper(lit[i])) return false;
  }
  return lit[i] == '\0';
}
constexpr StrView trim(StrView s) noexcept {
  while (s.n > 0 && is_blank(s.p[0])) {
    ++s.p;
    --s.n;
  }
  while (s.n > 0 && is_blank(s.p[s.n - 1])) --s.n;
  return s;
}
// Splits "<letters>#rest" into the letters and the rest; no prefix -> empty prefix.
struct Prefixed {
  StrView prefix;
  StrView rest;
};
constexpr Prefixed split_type_prefix(StrView s) noexcept {
  std::size_t i = 0;
  while (i < s.n && (is_alpha(s.p[i]) || s.p[i] == '_')) ++i;
  if (i > 0 && i < s.n && s.p[i] == '#') return Prefixed{StrView{s.p, i}, StrView{s.p + i + 1, s.n - i - 1}};
  return Prefixed{StrView{s.p, 0}, s};
}

// Digits of `base` with single '_' between digits, from s.p[i]; accumulates into mag
// (sets overflow when it exceeds 64 bits). Returns the number of digits read.
constexpr std::size_t parse_digits(StrView s, std::size_t& i, unsigned base, std::uint64_t& mag,
                                   bool& overflow) noexcept {
  std::size_t count = 0;
  while (i < s.n) {
    const char c = s.p[i];
    if (c == '_') {
      if (count == 0 || i + 1 >= s.n || digit_value(s.p[i + 1]) >= static_cast<int>(base)) break;
      ++i;
      continue;
    }
    const int d = digit_value(c);
    if (d >= static_cast<int>(base)) break;
    if (mag > (UINT64_MAX - static_cast<unsigned>(d)) / base) overflow = true;
    else mag = mag * base + static_cast<unsigned>(d);
    ++count;
    ++i;
  }
  return count;
}

struct ParsedNum {
  enum Kind : unsigned char { Bad, Int, Real } kind = Bad;
  bool neg = false;
  bool based = false;
  bool overflow = false; // integer magnitude beyond 64 bits, or real beyond LREAL
  std::uint64_t mag = 0;
  double real = 0;
};

// Parses an IEC numeric literal (see the header comment). A real literal (or a decimal
// integer beyond 64 bits) is read as the floating type F (correctly rounded, by
// std::from_chars) and stored widened in `real`.
template <class F = double>
inline ParsedNum parse_number(StrView s) noexcept {
  ParsedNum r;
  s = trim(s);
  s = split_type_prefix(s).rest;
  std::size_t i = 0;
  if (i < s.n && (s.p[i] == '+' || s.p[i] == '-')) {
    r.neg = s.p[i] == '-';
    ++i;
  }
  const StrView body{s.p + i, s.n - i};
  if (body.n == 0) return r;
  if (ieq(body, "INF") || ieq(body, "INFINITY")) {
    r.kind = ParsedNum::Real;
    r.real = r.neg ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return r;
  }
  if (ieq(body, "NAN")) {
    r.kind = ParsedNum::Real;
    r.real = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  std::size_t j = 0;
  std::uint64_t lead = 0;
  bool ovf = false;
  const std::size_t nd = parse_digits(body, j, 10, lead, ovf);
  if (nd == 0) return r;
  if (j < body.n && body.p[j] == '#') { // based integer
    if (ovf || (lead != 2 && lead != 8 && lead != 16)) return r;
    ++j;
    const std::size_t nb = parse_digits(body, j, static_cast<unsigned>(lead), r.mag, r.overflow);
    if (nb == 0 || j != body.n) return ParsedNum{};
    r.kind = ParsedNum::Int;
    r.based = true;
    return r;
  }
  if (j == body.n && !ovf) {
    r.kind = ParsedNum::Int;
    r.mag = lead;
    return r;
  }
  // Real: digits ['.' digits] [('e'|'E') [sign] digits], single '_' only between digits.
  // Copied without '_' into a bounded buffer for std::from_chars.
  char buf[400] = {};
  std::size_t bn = 0;
  bool too_long = false;
  auto put = [&](char c) noexcept {
    if (bn < sizeof(buf) - 1) buf[bn++] = c;
    else too_long = true;
  };
  long long int_digits = 0;      // significant integer digits
  long long lead_frac_zeros = 0; // zeros after the point before the first significant digit
  bool seen_nonzero = false;
  // Copies a run of digits (with '_' between digits) from body.p[k]; returns the digit count.
  auto copy_digits = [&](std::size_t& k, bool integer_part, bool fraction_part) noexcept {
    std::size_t count = 0;
    while (k < body.n) {
      const char c = body.p[k];
      if (c == '_') {
        if (count == 0 || k + 1 >= body.n || !is_digit(body.p[k + 1])) break;
        ++k;
        continue;
      }
      if (!is_digit(c)) break;
      put(c);
      if (c != '0') {
        seen_nonzero = true;
      } else if (fraction_part && !seen_nonzero) {
        ++lead_frac_zeros;
      }
      if (integer_part && seen_nonzero) ++int_digits;
      ++count;
      ++k;
    }
    return count;
  };
  if (r.neg) put('-');
  std::size_t k = 0;
  copy_digits(k, true, false);
  if (k < body.n && body.p[k] == '.') {
    put('.');
    ++k;
    if (copy_digits(k, false, true) == 0) return r; // "1." is not a literal
  }
  long long e = 0;
  if (k < body.n && (body.p[k] == 'e' || body.p[k] == 'E')) {
    put('e');
    ++k;
    bool eneg = false;
    if (k < body.n && (body.p[k] == '+' || body.p[k] == '-')) {
      eneg = body.p[k] == '-';
      put(body.p[k]);
      ++k;
    }
    std::size_t ed = 0;
    for (; k < body.n && is_digit(body.p[k]); ++k) {
      put(body.p[k]);
      if (e < 100000) e = e * 10 + (body.p[k] - '0');
      ++ed;
    }
    if (ed == 0) return r;
    if (eneg) e = -e;
  }
  if (k != body.n || too_long) return r;
  // Decimal exponent of the first significant digit: tells overflow from underflow.
  const long long dec_exp = (int_digits > 0 ? int_digits : -lead_frac_zeros) + e;
  F v = 0;
  const std::from_chars_result fc = std::from_chars(buf, buf + bn, v, std::chars_format::general);
  if (fc.ptr != buf + bn) return r;
  if (fc.ec == std::errc::result_out_of_range) {
    if (dec_exp > 0) {
      r.overflow = true;
      v = r.neg ? -std::numeric_limits<F>::infinity() : std::numeric_limits<F>::infinity();
    } else {
      v = r.neg ? F(-0.0) : F(0.0); // underflow: the nearest value is (signed) zero
    }
  } else if (fc.ec != std::errc()) {
    return r;
  }
  r.kind = ParsedNum::Real;
  r.real = static_cast<double>(v);
  return r;
}

template <class To>
inline To parsed_to_int(const ParsedNum& p, const char* file, int line) noexcept {
  constexpr std::uint64_t umax = static_cast<std::uint64_t>(std::numeric_limits<To>::max());
  if (p.kind == ParsedNum::Real) return real_to_int_round<To>(p.real, file, line);
  if (p.kind != ParsedNum::Int) {
    raise_fault(Fault::ConversionOverflow, file, line);
    return To(0);
  }
  if (p.overflow) {
    raise_fault(Fault::ConversionOverflow, file, line);
    return p.neg ? std::numeric_limits<To>::min() : std::numeric_limits<To>::max();
  }
  if (!p.neg) {
    if (p.based) {
      // A based literal is a bit pattern of To's width.
      constexpr unsigned width = static_cast<unsigned>(std::numeric_limits<std::make_unsigned_t<To>>::digits);
      if (width >= 64 || p.mag < (std::uint64_t{1} << (width % 64))) return int_to_int<To>(p.mag);
    } else if (p.mag <= umax) {
      return static_cast<To>(p.mag);
    }
    raise_fault(Fault::ConversionOverflow, file, line);
    return std::numeric_limits<To>::max();
  }
  // negative
  if constexpr (std::is_signed<To>::value) {
    if (p.mag <= umax + 1u) return int_to_int<To>(0u - p.mag);
  } else {
    if (p.mag == 0) return To(0);
  }
  raise_fault(Fault::ConversionOverflow, file, line);
  return std::numeric_limits<To>::min();
}

template <class To>
inline To parsed_to_real(const ParsedNum& p, const char* file, int line) noexcept {
  if (p.kind == ParsedNum::Bad) {
    raise_fault(Fault::ConversionOverflow, file, line);
    return To(0);
  }
  double v;
  if (p.kind == ParsedNum::Int) {
    if (p.overflow) {
      raise_fault(Fault::ConversionOverflow, file, line);
      return p.neg ? To(-1.8446744073709552e19) : To(1.8446744073709552e19); // beyond 64 bits: saturate
    }
    v = static_cast<double>(p.mag);
    if (p.neg) v = -v;
  } else {
    if (p.overflow) raise_fault(Fault::ConversionOverflow, file, line);
    v = p.real;
  }
  return real_to_real<To>(v, file, line);
}

// ---- STRING -> TIME ------------------------------------------------------------------------------
// Returns false for a malformed string. On overflow, saturates and sets `overflow`.
inline bool parse_time(StrView s, std::int64_t& out, bool& overflow) noexcept {
  out = 0;
  overflow = false;
  s = trim(s);
  const Prefixed pf = split_type_prefix(s);
  const bool has_prefix = pf.prefix.n != 0;
  if (has_prefix && !ieq(pf.prefix, "T") && !ieq(pf.prefix, "TIME") && !ieq(pf.prefix, "LT") &&
      !ieq(pf.prefix, "LTIME"))
    return false;
  StrView b = pf.rest;
  std::size_t i = 0;
  bool neg = false;
  if (i < b.n && (b.p[i] == '+' || b.p[i] == '-')) {
    neg = b.p[i] == '-';
    ++i;
  }
  // A bare number (no unit) means milliseconds, only without a T# prefix.
  {
    bool has_unit = false;
    for (std::size_t k = i; k < b.n; ++k)
      if (is_alpha(b.p[k]) && b.p[k] != 'e' && b.p[k] != 'E') has_unit = true;
    if (!has_unit) {
      if (has_prefix) return false;
      const ParsedNum pn = parse_number(b);
      if (pn.kind == ParsedNum::Bad) return false;
      double ms;
      if (pn.kind == ParsedNum::Int) {
        if (pn.overflow) {
          overflow = true;
          out = pn.neg ? INT64_MIN : INT64_MAX;
          return true;
        }
        ms = static_cast<double>(pn.mag);
        if (pn.neg) ms = -ms;
        if (pn.mag <= static_cast<std::uint64_t>(INT64_MAX / kNsPerMs)) { // exact path
          const std::int64_t m = static_cast<std::int64_t>(pn.mag) * kNsPerMs;
          out = pn.neg ? -m : m;
          return true;
        }
      } else {
        ms = pn.real;
      }
      int st = 0;
      out = real_to_int_checked<std::int64_t>(round_half_even(ms * 1e6), st);
      if (st == 1) return false; // NaN
      overflow = st != 0;
      return true;
    }
  }
  const std::uint64_t limit = neg ? (std::uint64_t{1} << 63) : static_cast<std::uint64_t>(INT64_MAX);
  std::uint64_t total = 0;
  bool any = false;
  while (i < b.n) {
    if (any && b.p[i] == '_') { // separator between components: T#1h_30m
      ++i;
      continue;
    }
    std::uint64_t ip = 0;
    bool ovf = false;
    const std::size_t nd = parse_digits(b, i, 10, ip, ovf);
    if (nd == 0) return false;
    // optional fraction
    std::uint64_t frac = 0, frac_scale = 1;
    bool has_frac = false;
    if (i < b.n && b.p[i] == '.') {
      ++i;
      std::size_t fd = 0;
      while (i < b.n && (is_digit(b.p[i]) || b.p[i] == '_')) {
        if (b.p[i] != '_') {
          if (frac_scale < 1000000000000000000ull) {
            frac = frac * 10 + static_cast<unsigned>(b.p[i] - '0');
            frac_scale *= 10;
          }
          ++fd;
        }
        ++i;
      }
      if (fd == 0) return false;
      has_frac = true;
    }
    // unit (longest match)
    std::uint64_t unit = 0;
    const char c0 = i < b.n ? upper(b.p[i]) : '\0';
    const char c1 = i + 1 < b.n ? upper(b.p[i + 1]) : '\0';
    if (c0 == 'M' && c1 == 'S') { unit = 1000000ull; i += 2; }
    else if (c0 == 'U' && c1 == 'S') { unit = 1000ull; i += 2; }
    else if (c0 == 'N' && c1 == 'S') { unit = 1ull; i += 2; }
    else if (c0 == 'D') { unit = 86400000000000ull; i += 1; }
    else if (c0 == 'H') { unit = 3600000000000ull; i += 1; }
    else if (c0 == 'M') { unit = 60000000000ull; i += 1; }
    else if (c0 == 'S') { unit = 1000000000ull; i += 1; }
    else return false;
    if (i < b.n && is_alpha(b.p[i])) return false; // e.g. "5sec"
    any = true;
    std::uint64_t part = 0;
    if (ovf || ip > limit / unit) {
      overflow = true;
    } else {
      part = ip * unit;
      if (has_frac) {
        const double f = static_cast<double>(frac) / static_cast<double>(frac_scale);
        part += static_cast<std::uint64_t>(round_half_even(f * static_cast<double>(unit)));
      }
      if (part > limit - total) overflow = true;
      else total += part;
    }
    if (overflow) break;
  }
  if (!any && !overflow) return false;
  if (overflow) {
    out = neg ? INT64_MIN : INT64_MAX;
    return true;
  }
  out = neg ? static_cast<std::int64_t>(0u - total) : static_cast<std::int64_t>(total);
  return true;
}

// ---- value -> text (bounded buffers, no heap) -------------------------------------------------------
// Writes the decimal digits of v ending at `end`; returns the start.
constexpr char* format_u64(std::uint64_t v, char* end) noexcept {
  char* p = end;
  do {
    *--p = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  return p;
}

struct TextBuf {
  char b[64] = {};
  std::size_t n = 0;
  constexpr void put(char c) noexcept {
    if (n < sizeof(b) - 1) b[n++] = c;
  }
  constexpr void put(const char* s) noexcept {
    while (*s != '\0') put(*s++);
  }
  constexpr void put(const char* s, std::size_t k) noexcept {
    for (std::size_t i = 0; i < k; ++i) put(s[i]);
  }
  constexpr StrView view() const noexcept { return StrView{b, n}; }
};

template <class I>
constexpr void format_int(TextBuf& t, I v) noexcept {
  char tmp[24] = {};
  char* end = tmp + sizeof(tmp);
  if constexpr (std::is_signed<I>::value) {
    if (v < 0) {
      t.put('-');
      const std::uint64_t m = 0u - static_cast<std::uint64_t>(static_cast<std::int64_t>(v));
      char* p = format_u64(m, end);
      t.put(p, static_cast<std::size_t>(end - p));
      return;
    }
  }
  char* p = format_u64(static_cast<std::uint64_t>(v), end);
  t.put(p, static_cast<std::size_t>(end - p));
}

// TIME as T#[-]1d2h3m4s5ms6us7ns (zero parts omitted; T#0ms for zero).
constexpr void format_time(TextBuf& t, TIME v) noexcept {
  t.put("T#");
  std::uint64_t m = static_cast<std::uint64_t>(v.ns);
  if (v.ns < 0) {
    t.put('-');
    m = 0u - m;
  }
  if (m == 0) {
    t.put("0ms");
    return;
  }
  struct U {
    std::uint64_t ns;
    const char* name;
  };
  constexpr U units[] = {{86400000000000ull, "d"}, {3600000000000ull, "h"}, {60000000000ull, "m"},
                         {1000000000ull, "s"},     {1000000ull, "ms"},       {1000ull, "us"},
                         {1ull, "ns"}};
  for (const U& u : units) {
    const std::uint64_t q = m / u.ns;
    m %= u.ns;
    if (q != 0) {
      format_int(t, q);
      t.put(u.name);
    }
  }
}

// DATE/TOD/DT in the standard's literal form: D#2024-01-31, TOD#12:30:15.5, DT#2024-01-31-12:30:15.5
// (the fraction of a second without trailing zeros, none when it is zero).
constexpr void format_2(TextBuf& t, std::int64_t v, int width) noexcept {
  char d[12] = {};
  for (int i = width - 1; i >= 0; --i, v /= 10) d[i] = static_cast<char>('0' + v % 10);
  t.put(d, static_cast<std::size_t>(width));
}
constexpr void format_ymd(TextBuf& t, std::int64_t ns) noexcept {
  const Civil c = civil_from_days(floor_div(ns, kNsPerDay));
  format_2(t, c.y, 4);
  t.put('-');
  format_2(t, c.m, 2);
  t.put('-');
  format_2(t, c.d, 2);
}
constexpr void format_hms(TextBuf& t, std::int64_t ns) noexcept {
  std::int64_t r = floor_mod(ns, kNsPerDay);
  format_2(t, r / 3600000000000, 2);
  t.put(':');
  format_2(t, r / 60000000000 % 60, 2);
  t.put(':');
  format_2(t, r / 1000000000 % 60, 2);
  std::int64_t frac = r % 1000000000;
  if (frac == 0) return;
  int width = 9;
  while (frac % 10 == 0) {
    frac /= 10;
    --width;
  }
  t.put('.');
  format_2(t, frac, width);
}

// Shortest text that reads back to the same REAL/LREAL.
template <class F>
inline void format_real(TextBuf& t, F v) noexcept {
  if (v != v) {
    t.put("nan");
    return;
  }
  char tmp[48];
  const std::to_chars_result r = std::to_chars(tmp, tmp + sizeof(tmp), v);
  if (r.ec != std::errc()) {
    t.put("?");
    return;
  }
  t.put(tmp, static_cast<std::size_t>(r.ptr - tmp));
}

template <class V>
inline void format_value(TextBuf& t, const V& v) noexcept {
  if constexpr (std::is_same<V, bool>::value) t.put(v ? "TRUE" : "FALSE");
  else if constexpr (is_int<V>::value) format_int(t, v);
  else if constexpr (std::is_floating_point<V>::value) format_real(t, v);
  else if constexpr (std::is_same<V, TIME>::value) format_time(t, v);
  else if constexpr (std::is_same<V, DATE>::value) { t.put("D#"); format_ymd(t, v.ns); }
  else if constexpr (std::is_same<V, TOD>::value) { t.put("TOD#"); format_hms(t, v.ns); }
  else if constexpr (std::is_same<V, DT>::value) { t.put("DT#"); format_ymd(t, v.ns); t.put('-'); format_hms(t, v.ns); }
  else static_assert(sizeof(V) == 0, "no text form for this type");
}

} // namespace detail

// ==== convert ==========================================================================================
template <class To, class From>
constexpr To convert(From v, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept {
  using F = std::remove_cv_t<From>;
  if constexpr (std::is_same<To, F>::value) {
    (void)file;
    (void)line;
    return v;
  } else if constexpr (detail::is_wstring<To>::value) {
    // ---- anything -> WSTRING: another WSTRING as it is, the rest as its STRING form, widened
    if constexpr (detail::is_wstring<F>::value) {
      To r;
      r.assign(v, file, line);
      return r;
    } else {
      return detail::widen<To::capacity()>(convert<StringResult>(v, file, line), file, line);
    }
  } else if constexpr (detail::is_wstring<F>::value) {
    // ---- WSTRING -> anything: through its STRING form (numbers, TRUE/FALSE, T#… are ASCII)
    return convert<To>(detail::narrow<STRING_RESULT_LEN>(v, file, line), file, line);
  } else if constexpr (detail::is_string<To>::value) {
    // ---- anything -> STRING
    if constexpr (detail::is_string<F>::value || detail::is_cstr_v<F>) {
      To r;
      r.assign(v, file, line);
      return r;
    } else {
      detail::TextBuf t;
      detail::format_value(t, v);
      To r;
      r.assign_bytes(t.b, t.n < sizeof(t.b) ? t.n : sizeof(t.b) - 1, file, line);  // (the bound, for -Warray-bounds)
      return r;
    }
  } else if constexpr (detail::is_string<F>::value || detail::is_cstr_v<F>) {
    // ---- STRING -> anything
    const detail::StrView s = detail::view(v);
    if constexpr (std::is_same<To, bool>::value) {
      const detail::StrView b = detail::trim(s);
      const detail::Prefixed pf = detail::split_type_prefix(b);
      if (pf.prefix.n == 0 || detail::ieq(pf.prefix, "BOOL")) {
        if (detail::ieq(pf.rest, "TRUE") || detail::ieq(pf.rest, "1")) return true;
        if (detail::ieq(pf.rest, "FALSE") || detail::ieq(pf.rest, "0")) return false;
      }
      raise_fault(Fault::ConversionOverflow, file, line);
      return false;
    } else if constexpr (detail::is_int<To>::value) {
      return detail::parsed_to_int<To>(detail::parse_number(s), file, line);
    } else if constexpr (std::is_floating_point<To>::value) {
      return detail::parsed_to_real<To>(detail::parse_number<To>(s), file, line);
    } else if constexpr (std::is_same<To, TIME>::value) {
      std::int64_t ns = 0;
      bool ovf = false;
      if (!detail::parse_time(s, ns, ovf)) {
        raise_fault(Fault::ConversionOverflow, file, line);
        return TIME{0};
      }
      if (ovf) raise_fault(Fault::ConversionOverflow, file, line);
      return TIME{ns};
    } else if constexpr (detail::is_date_kind<To>::value) {
      // the literal's body read by stc's own literal parser, its type prefix optional
      constexpr char kind = std::is_same<To, DATE>::value ? 'D' : std::is_same<To, TOD>::value ? 'T' : 'X';
      const detail::Prefixed pf = detail::split_type_prefix(detail::trim(s));
      const bool prefix_ok = pf.prefix.n == 0 || is_date_prefix(kind, pf.prefix.p, pf.prefix.n);
      const DateText r = parse_date_text(kind, pf.rest.p, pf.rest.n);
      if (!prefix_ok || r.error != DateTextError::None || r.used != pf.rest.n) {
        raise_fault(Fault::ConversionOverflow, file, line);
        return To{0};
      }
      return To{r.ns};
    } else {
      static_assert(sizeof(To) == 0, "convert: unsupported target type");
    }
  } else if constexpr (std::is_same<To, DATE>::value || std::is_same<To, TOD>::value) {
    // ---- DT_TO_DATE, DT_TO_TOD (the checker allows no other source)
    static_assert(std::is_same<F, DT>::value, "convert: only DT converts to DATE and TOD");
    if constexpr (std::is_same<To, DATE>::value) return dt_date(v);
    else return dt_tod(v);
  } else if constexpr (detail::is_date_kind<F>::value) {
    // ---- DATE -> days since 1970-01-01, TOD -> ms since midnight, DT -> ms since 1970 (as STruC++;
    // TIME -> integer counts ms too), wrapped like integer -> integer
    static_assert(detail::is_int<To>::value, "convert: DATE/TOD/DT convert only to integers and strings");
    if constexpr (std::is_same<F, DATE>::value) return detail::int_to_int<To>(detail::floor_div(v.ns, detail::kNsPerDay));
    else return detail::int_to_int<To>(detail::floor_div(v.ns, detail::kNsPerMs));
  } else if constexpr (std::is_same<To, bool>::value) {
    // ---- number/TIME -> BOOL
    if constexpr (std::is_floating_point<F>::value) {
      if (v != v) {
        raise_fault(Fault::ConversionOverflow, file, line);
        return false;
      }
      return v != F(0);
    } else if constexpr (std::is_same<F, TIME>::value) {
      return v.ns != 0;
    } else {
      static_assert(detail::is_int<F>::value, "convert: unsupported source type");
      return v != F(0);
    }
  } else if constexpr (std::is_same<F, bool>::value) {
    // ---- BOOL -> number/TIME
    if constexpr (std::is_same<To, TIME>::value) return TIME{v ? detail::kNsPerMs : 0};
    else return v ? To(1) : To(0);
  } else if constexpr (detail::is_int<To>::value) {
    // ---- -> integer
    if constexpr (detail::is_int<F>::value) return detail::int_to_int<To>(v);
    else if constexpr (std::is_floating_point<F>::value) return detail::real_to_int_round<To>(v, file, line);
    else if constexpr (std::is_same<F, TIME>::value) return detail::int_to_int<To>(v.ns / detail::kNsPerMs);
    else static_assert(sizeof(F) == 0, "convert: unsupported source type");
  } else if constexpr (std::is_floating_point<To>::value) {
    // ---- -> REAL/LREAL
    if constexpr (detail::is_int<F>::value) return static_cast<To>(v);
    else if constexpr (std::is_floating_point<F>::value) return detail::real_to_real<To>(v, file, line);
    else if constexpr (std::is_same<F, TIME>::value) return static_cast<To>(static_cast<double>(v.ns) / 1e6);
    else static_assert(sizeof(F) == 0, "convert: unsupported source type");
  } else if constexpr (std::is_same<To, TIME>::value) {
    // ---- -> TIME (milliseconds)
    if constexpr (detail::is_int<F>::value) return detail::int_ms_to_time(v, file, line);
    else if constexpr (std::is_floating_point<F>::value) return detail::real_ms_to_time(v, file, line);
    else static_assert(sizeof(F) == 0, "convert: unsupported source type");
  } else {
    static_assert(sizeof(To) == 0, "convert: unsupported target type");
  }
}

// TRUNC(IN): REAL/LREAL -> integer, toward zero (TRUNC(1.6) = 1, TRUNC(-1.6) = -1); NaN -> 0,
// out of range -> saturated; both raise ConversionOverflow. An integer IN converts as convert().
template <class To, class From>
constexpr To trunc(From v, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept {
  static_assert(detail::is_int<To>::value, "TRUNC yields an integer type");
  if constexpr (std::is_floating_point<From>::value) return detail::real_to_int_trunc<To>(v, file, line);
  else return convert<To>(v, file, line);
}

// STruC++'s TIME_TO_NS/US/MS (LINT, toward zero) and TIME_TO_S (LREAL): not IEC 61131-3, whose
// TIME_TO_LINT leaves the unit to the implementation (ms in stc); `stc --portable` reports their use.
constexpr LINT time_to_ns(TIME v) noexcept { return v.ns; }
constexpr LINT time_to_us(TIME v) noexcept { return v.ns / 1000; }
constexpr LINT time_to_ms(TIME v) noexcept { return v.ns / detail::kNsPerMs; }
constexpr LREAL time_to_s(TIME v) noexcept { return static_cast<LREAL>(v.ns) / 1e9; }

// TIME from a REAL/LREAL count of ms / ns: rounded to the nearest ns (ties to even),
// NaN -> T#0s and saturation raise ConversionOverflow.
template <class F, std::enable_if_t<std::is_floating_point<F>::value, int> = 0>
constexpr TIME ms(F x, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept {
  return detail::real_ms_to_time(x, file, line);
}
template <class F, std::enable_if_t<std::is_floating_point<F>::value, int> = 0>
inline TIME ns(F x, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept {
  return detail::time_from_ns_real(static_cast<double>(x), file, line);
}

} // namespace iec
