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
#pragma once

#include <cstdint>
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

}  // namespace iec
