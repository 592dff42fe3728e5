// stc support library: DATE, TIME_OF_DAY (TOD), DATE_AND_TIME (DT) and their standard arithmetic.
//
// Each is one int64 count of nanoseconds, like TIME: DATE since 1970-01-01 (a whole number of days),
// TOD since midnight (0 <= ns < 24 h), DT since 1970-01-01-00:00:00. That covers the years 1678 to
// 2261; the value-initialised default is D#1970-01-01 / TOD#00:00:00 / DT#1970-01-01-00:00:00 (as
// CODESYS: the 2nd edition's D#0001-01-01 is outside 64-bit ns since 1970).
//
// Arithmetic (IEC 61131-3 2nd ed. Table 30, as operators and as the named functions):
//   TOD + TIME, TOD - TIME -> TOD (modulo one day: a time of day stays a time of day)
//   DT + TIME, DT - TIME   -> DT
//   DATE - DATE, TOD - TOD, DT - DT -> TIME
//   CONCAT_DATE_TOD(DATE, TOD) -> DT; DT_TO_DATE, DT_TO_TOD (iec::convert, iec_convert.hpp)
// Everything wraps modulo 2^64 ns like TIME; no operation is undefined for any input.
// Text -> value: parse_date_text (the literal bodies; stc's lexer and deltaplc-runtime share it);
// value -> text: iec::convert / to_display (iec_convert.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "iec_types.hpp"

namespace iec {

struct DATE {
  std::int64_t ns = 0;
};
struct TOD {
  std::int64_t ns = 0;
};
struct DT {
  std::int64_t ns = 0;
};

namespace detail {
constexpr std::int64_t kNsPerDay = 86400000000000;

template <class T>
using is_date_kind = std::integral_constant<bool, std::is_same<T, DATE>::value || std::is_same<T, TOD>::value ||
                                                       std::is_same<T, DT>::value>;

// Floor division/modulo by a positive divisor (a DT before 1970 still has a TOD in [0, 24 h)).
constexpr std::int64_t floor_div(std::int64_t a, std::int64_t d) noexcept {
  return a / d - ((a % d != 0 && a < 0) ? 1 : 0);
}
constexpr std::int64_t floor_mod(std::int64_t a, std::int64_t d) noexcept { return a - floor_div(a, d) * d; }

// Proleptic Gregorian calendar <-> days since 1970-01-01 (H. Hinnant's civil-date algorithms).
constexpr std::int64_t days_from_civil(std::int64_t y, unsigned m, unsigned d) noexcept {
  y -= m <= 2 ? 1 : 0;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t yoe = y - era * 400;
  const std::int64_t doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1;
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}
struct Civil {
  std::int64_t y;
  unsigned m, d;
};
constexpr Civil civil_from_days(std::int64_t z) noexcept {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  const unsigned d = static_cast<unsigned>(doy - (153 * mp + 2) / 5 + 1);
  const unsigned m = static_cast<unsigned>(mp < 10 ? mp + 3 : mp - 9);
  return Civil{yoe + era * 400 + (m <= 2 ? 1 : 0), m, d};
}
}  // namespace detail

#define STC_DATE_COMPARE(T)                                                                   \
  constexpr bool operator==(T a, T b) noexcept { return a.ns == b.ns; }                       \
  constexpr bool operator!=(T a, T b) noexcept { return a.ns != b.ns; }                       \
  constexpr bool operator<(T a, T b) noexcept { return a.ns < b.ns; }                         \
  constexpr bool operator<=(T a, T b) noexcept { return a.ns <= b.ns; }                       \
  constexpr bool operator>(T a, T b) noexcept { return a.ns > b.ns; }                         \
  constexpr bool operator>=(T a, T b) noexcept { return a.ns >= b.ns; }                       \
  constexpr TIME operator-(T a, T b) noexcept { return TIME{detail::wrap64(detail::u64(a.ns) - detail::u64(b.ns))}; }
STC_DATE_COMPARE(DATE)
STC_DATE_COMPARE(TOD)
STC_DATE_COMPARE(DT)
#undef STC_DATE_COMPARE

constexpr TOD operator+(TOD a, TIME t) noexcept {
  // modulo one day of the wrapped sum: both are in range, so the sum cannot overflow int64 by more than a day
  return TOD{detail::floor_mod(detail::floor_mod(a.ns, detail::kNsPerDay) + detail::floor_mod(t.ns, detail::kNsPerDay),
                               detail::kNsPerDay)};
}
constexpr TOD operator-(TOD a, TIME t) noexcept {
  return TOD{detail::floor_mod(detail::floor_mod(a.ns, detail::kNsPerDay) - detail::floor_mod(t.ns, detail::kNsPerDay),
                               detail::kNsPerDay)};
}
constexpr DT operator+(DT a, TIME t) noexcept { return DT{detail::wrap64(detail::u64(a.ns) + detail::u64(t.ns))}; }
constexpr DT operator-(DT a, TIME t) noexcept { return DT{detail::wrap64(detail::u64(a.ns) - detail::u64(t.ns))}; }

// (the product is taken modulo 2^64: the first day before INT64_MIN ns does not fit)
constexpr DATE dt_date(DT v) noexcept {
  return DATE{detail::wrap64(detail::u64(detail::floor_div(v.ns, detail::kNsPerDay)) * detail::u64(detail::kNsPerDay))};
}
constexpr DT CONCAT_DATE_TOD(DATE d, TOD t) noexcept {
  return DT{detail::wrap64(detail::u64(dt_date(DT{d.ns}).ns) + detail::u64(detail::floor_mod(t.ns, detail::kNsPerDay)))};
}
constexpr TOD dt_tod(DT v) noexcept { return TOD{detail::floor_mod(v.ns, detail::kNsPerDay)}; }

// --- Text -> DATE / TOD / DT ----------------------------------------------------------------------
// The one parser of the literal bodies (after D#, TOD#, DT#): stc's lexer reads literals with it and
// deltaplc-runtime the values users type. kind 'D' "2024-01-31", 'T' "12:30:15.25" (the seconds may
// have a fraction, digits may be separated by '_'), 'X' "2024-01-31-12:30:15". Parses from p[0] and
// stops at the first byte that does not belong to the literal (`used`); `error` says what is wrong.
enum class DateTextError : std::uint8_t {
  None, ExpectedDate, Month, Day, ExpectedDateTime, ExpectedTime, Hour, Minute, Second, Range
};
struct DateText {
  std::size_t used = 0;  // bytes that belong to the literal
  DateTextError error = DateTextError::None;
  std::int64_t ns = 0;   // the value when error == None
  std::int64_t year = 0;            // for the message of DateTextError::Day
  unsigned month = 0, days_in_month = 0;
};

namespace detail {
// Digits with '_' separators (as the standard's `integer`); -1 when there are none. Saturates near 1e9.
constexpr std::int64_t scan_date_uint(const char* p, std::size_t n, std::size_t& i) noexcept {
  std::int64_t v = 0;
  int digits = 0;
  while (i < n && ((p[i] >= '0' && p[i] <= '9') || (p[i] == '_' && digits))) {
    if (p[i] != '_') {
      if (v < 100000000) v = v * 10 + (p[i] - '0');
      ++digits;
    }
    ++i;
  }
  return digits ? v : -1;
}
// days * one day + ns_of_day without overflow; false when outside int64 ns.
constexpr bool day_ns(std::int64_t days, std::int64_t ns_of_day, std::int64_t& out) noexcept {
  constexpr std::int64_t maxd = std::numeric_limits<std::int64_t>::max() / kNsPerDay;
  if (days > maxd || days < -maxd - 1) return false;
  if (days >= 0) {
    const std::int64_t base = days * kNsPerDay;
    if (base > std::numeric_limits<std::int64_t>::max() - ns_of_day) return false;
    out = base + ns_of_day;
    return true;
  }
  const std::int64_t base = (days + 1) * kNsPerDay, rest = ns_of_day - kNsPerDay;  // rest in [-1 day, 0)
  if (base < std::numeric_limits<std::int64_t>::min() - rest) return false;
  out = base + rest;
  return true;
}
}  // namespace detail

constexpr DateText parse_date_text(char kind, const char* p, std::size_t n) noexcept {
  DateText r;
  std::size_t i = 0;
  auto sep = [&](char c) {
    if (i < n && p[i] == c) {
      ++i;
      return true;
    }
    return false;
  };
  auto fail = [&](DateTextError e) {
    r.error = e;
    r.used = i;
    return r;
  };
  std::int64_t days = 0, ns_of_day = 0;
  if (kind == 'D' || kind == 'X') {
    const std::int64_t y = detail::scan_date_uint(p, n, i);
    const std::int64_t m = sep('-') ? detail::scan_date_uint(p, n, i) : -1;
    const std::int64_t d = m >= 0 && sep('-') ? detail::scan_date_uint(p, n, i) : -1;
    if (y < 0 || m < 0 || d < 0) return fail(DateTextError::ExpectedDate);
    if (m < 1 || m > 12) return fail(DateTextError::Month);
    constexpr unsigned kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    const unsigned dim = kDays[m - 1] + (m == 2 && leap ? 1u : 0u);
    if (d < 1 || d > static_cast<std::int64_t>(dim)) {
      r.year = y;
      r.month = static_cast<unsigned>(m);
      r.days_in_month = dim;
      return fail(DateTextError::Day);
    }
    days = detail::days_from_civil(y, static_cast<unsigned>(m), static_cast<unsigned>(d));
    if (kind == 'X' && !sep('-')) return fail(DateTextError::ExpectedDateTime);
  }
  if (kind == 'T' || kind == 'X') {
    const std::int64_t h = detail::scan_date_uint(p, n, i);
    const std::int64_t mi = h >= 0 && sep(':') ? detail::scan_date_uint(p, n, i) : -1;
    const std::int64_t sec = mi >= 0 && sep(':') ? detail::scan_date_uint(p, n, i) : -1;
    if (h < 0 || mi < 0 || sec < 0) return fail(DateTextError::ExpectedTime);
    std::int64_t frac_ns = 0;
    if (i + 1 < n && p[i] == '.' && p[i + 1] >= '0' && p[i + 1] <= '9') {
      ++i;
      std::int64_t scale = 100000000;
      while (i < n && ((p[i] >= '0' && p[i] <= '9') || p[i] == '_')) {
        if (p[i] != '_') {
          frac_ns += (p[i] - '0') * scale;
          scale /= 10;
        }
        ++i;
      }
    }
    if (h > 23) return fail(DateTextError::Hour);
    if (mi > 59) return fail(DateTextError::Minute);
    if (sec > 59) return fail(DateTextError::Second);
    ns_of_day = ((h * 60 + mi) * 60 + sec) * 1000000000 + frac_ns;
  }
  r.used = i;
  if (!detail::day_ns(days, ns_of_day, r.ns)) r.error = DateTextError::Range;
  return r;
}

// Whether p[0..n) is a type prefix of kind 'D' (D, DATE), 'T' (TOD, TIME_OF_DAY) or 'X' (DT,
// DATE_AND_TIME), in any case: the prefixes stc's literals, STRING_TO_* and the runtime accept.
constexpr bool is_date_prefix(char kind, const char* p, std::size_t n) noexcept {
  auto is = [&](const char* lit) {
    std::size_t i = 0;
    for (; i < n && lit[i] != '\0'; ++i) {
      const char c = p[i] >= 'a' && p[i] <= 'z' ? static_cast<char>(p[i] - 'a' + 'A') : p[i];
      if (c != lit[i]) return false;
    }
    return i == n && lit[i] == '\0';
  };
  return kind == 'D' ? is("D") || is("DATE") : kind == 'T' ? is("TOD") || is("TIME_OF_DAY") : is("DT") || is("DATE_AND_TIME");
}

// The reason of a failed parse_date_text, for messages; Day's bounds are in DateText.
constexpr const char* date_text_error(DateTextError e) noexcept {
  switch (e) {
    case DateTextError::None: return "";
    case DateTextError::ExpectedDate: return "expected YYYY-MM-DD";
    case DateTextError::Month: return "the month must be 1..12";
    case DateTextError::Day: return "the day is not in the month";
    case DateTextError::ExpectedDateTime: return "expected YYYY-MM-DD-hh:mm:ss";
    case DateTextError::ExpectedTime: return "expected hh:mm:ss (seconds may have a fraction)";
    case DateTextError::Hour: return "the hour must be 0..23";
    case DateTextError::Minute: return "the minute must be 0..59";
    case DateTextError::Second: return "the second must be 0..59";
    case DateTextError::Range: return "outside the years 1678..2262 that stc represents";
  }
  return "?";
}

}  // namespace iec
