// stc support library: IEC 61131-3 elementary data types.
//
// Header-only, no heap, no exceptions, no virtual functions, no UB for any input.
// The generated C++ of the `stc` compiler includes <stc/iec.hpp>, which pulls this in.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace iec {

// --- Elementary types (IEC 61131-3, 3rd ed., Table 10) ----------------------------------
using BOOL = bool;
using SINT = std::int8_t;
using INT = std::int16_t;
using DINT = std::int32_t;
using LINT = std::int64_t;
using USINT = std::uint8_t;
using UINT = std::uint16_t;
using UDINT = std::uint32_t;
using ULINT = std::uint64_t;
using BYTE = std::uint8_t;   // same C++ type as USINT (the compiler has type-checked)
using WORD = std::uint16_t;  // same as UINT
using DWORD = std::uint32_t; // same as UDINT
using LWORD = std::uint64_t; // same as ULINT
using REAL = float;
using LREAL = double;

static_assert(std::numeric_limits<REAL>::is_iec559 && std::numeric_limits<LREAL>::is_iec559,
              "REAL/LREAL must be IEC 60559 binary32/binary64");

// --- TIME --------------------------------------------------------------------------------
// A duration in nanoseconds. Distinct, trivially copyable literal type; value-initialised
// to T#0s. Arithmetic wraps modulo 2^64 like every other integer operation of the library.
struct TIME {
  std::int64_t ns = 0;
};
static_assert(std::is_trivially_copyable<TIME>::value, "TIME must be trivially copyable");
static_assert(sizeof(TIME) == 8, "TIME is one int64");

namespace detail {
// Two's-complement wrap of an unsigned value back into int64 (well defined in C++17 as
// implemented by g++/clang: conversion is modulo 2^64).
constexpr std::int64_t wrap64(std::uint64_t u) noexcept { return static_cast<std::int64_t>(u); }
constexpr std::uint64_t u64(std::int64_t s) noexcept { return static_cast<std::uint64_t>(s); }

template <class T>
using is_int = std::integral_constant<bool, std::is_integral<T>::value && !std::is_same<T, bool>::value>;

// 2^e as a floating value, exact for the exponents used here (constexpr, no <cmath>).
template <class F>
constexpr F two_pow(int e) noexcept {
  F r = 1;
  for (int i = 0; i < e; ++i) r *= 2;
  return r;
}

// Round to nearest, ties to even (the IEC 60559 convention that IEC 61131-3 prescribes for
// REAL/LREAL -> integer conversions, see iec_convert.hpp). Independent of the dynamic FP
// rounding mode. NaN and +-inf are returned unchanged.
template <class F>
constexpr F round_half_even(F x) noexcept {
  // Every float of magnitude >= 2^(digits-1) is already an integer.
  constexpr F big = two_pow<F>(std::numeric_limits<F>::digits - 1);
  if (!(x > -big && x < big)) return x;
  const std::int64_t ti = static_cast<std::int64_t>(x); // exact truncation, |x| < 2^52
  F t = static_cast<F>(ti);
  const F d = x - t; // exact fractional part, in (-1, 1)
  const bool odd = (ti & 1) != 0;
  if (d > F(0.5) || (d == F(0.5) && odd)) t += 1;
  else if (d < F(-0.5) || (d == F(-0.5) && odd)) t -= 1;
  return t + F(0); // +F(0) turns -0 into +0
}

// Truncation toward zero, same conventions as round_half_even.
template <class F>
constexpr F trunc_toward_zero(F x) noexcept {
  constexpr F big = two_pow<F>(std::numeric_limits<F>::digits - 1);
  if (!(x > -big && x < big)) return x;
  return static_cast<F>(static_cast<std::int64_t>(x)) + F(0);
}

// Range-checked conversion of an integral-valued float to integer type To.
// status: 0 ok, 1 NaN (result 0), 2 out of range (result saturated to To's min/max).
template <class To, class F>
constexpr To real_to_int_checked(F r, int& status) noexcept {
  static_assert(is_int<To>::value && std::is_floating_point<F>::value, "real_to_int_checked");
  status = 0;
  if (r != r) { status = 1; return To(0); }
  constexpr F hi = two_pow<F>(std::numeric_limits<To>::digits); // exclusive upper bound
  constexpr F lo = std::is_signed<To>::value ? -hi : F(0);      // inclusive lower bound
  if (r < lo) { status = 2; return std::numeric_limits<To>::min(); }
  if (r >= hi) { status = 2; return std::numeric_limits<To>::max(); }
  return static_cast<To>(r);
}
} // namespace detail

constexpr bool operator==(TIME a, TIME b) noexcept { return a.ns == b.ns; }
constexpr bool operator!=(TIME a, TIME b) noexcept { return a.ns != b.ns; }
constexpr bool operator<(TIME a, TIME b) noexcept { return a.ns < b.ns; }
constexpr bool operator<=(TIME a, TIME b) noexcept { return a.ns <= b.ns; }
constexpr bool operator>(TIME a, TIME b) noexcept { return a.ns > b.ns; }
constexpr bool operator>=(TIME a, TIME b) noexcept { return a.ns >= b.ns; }

constexpr TIME operator+(TIME a, TIME b) noexcept { return TIME{detail::wrap64(detail::u64(a.ns) + detail::u64(b.ns))}; }
constexpr TIME operator-(TIME a, TIME b) noexcept { return TIME{detail::wrap64(detail::u64(a.ns) - detail::u64(b.ns))}; }
constexpr TIME operator-(TIME a) noexcept { return TIME{detail::wrap64(0u - detail::u64(a.ns))}; }
constexpr TIME operator+(TIME a) noexcept { return a; }
constexpr TIME& operator+=(TIME& a, TIME b) noexcept { return a = a + b; }
constexpr TIME& operator-=(TIME& a, TIME b) noexcept { return a = a - b; }

// MUL(TIME, ANY_INT): wraps modulo 2^64. (MUL/DIV with ANY_REAL and DIV(TIME, ANY_INT) can
// fault, so they live in iec_runtime.hpp, included at the end of this file.)
template <class I, std::enable_if_t<detail::is_int<I>::value, int> = 0>
constexpr TIME operator*(TIME a, I k) noexcept {
  return TIME{detail::wrap64(detail::u64(a.ns) * static_cast<std::uint64_t>(k))};
}
template <class I, std::enable_if_t<detail::is_int<I>::value, int> = 0>
constexpr TIME operator*(I k, TIME a) noexcept { return a * k; }

// Integer constructors wrap modulo 2^64 ns; e.g. iec::ms(1500) == T#1s500ms.
template <class I, std::enable_if_t<detail::is_int<I>::value, int> = 0>
constexpr TIME ns(I x) noexcept { return TIME{detail::wrap64(static_cast<std::uint64_t>(x))}; }
template <class I, std::enable_if_t<detail::is_int<I>::value, int> = 0>
constexpr TIME us(I x) noexcept { return TIME{detail::wrap64(static_cast<std::uint64_t>(x) * 1000u)}; }
template <class I, std::enable_if_t<detail::is_int<I>::value, int> = 0>
constexpr TIME ms(I x) noexcept { return TIME{detail::wrap64(static_cast<std::uint64_t>(x) * 1000000u)}; }
// (iec::ms(double) / iec::ns(double) are in iec_convert.hpp: they round and saturate.)

// --- Type codes ----------------------------------------------------------------------------
// The runtime's variable table, RETAIN files and loadable applications (.dplc) carry these as
// numbers: new codes are appended (DATE..WSTRING came after STRING), existing ones never move, so
// an older .dplc keeps its meaning and the app ABI (stc/app_abi.hpp) stays the same.
enum class TypeCode : std::uint8_t {
  BOOL, SINT, INT, DINT, LINT, USINT, UINT, UDINT, ULINT,
  BYTE, WORD, DWORD, LWORD, REAL, LREAL, TIME, STRING,
  DATE, TOD, DT, WSTRING
};
constexpr TypeCode kLastTypeCode = TypeCode::WSTRING;

constexpr const char* type_name(TypeCode t) noexcept {
  switch (t) {
    case TypeCode::BOOL: return "BOOL";
    case TypeCode::SINT: return "SINT";
    case TypeCode::INT: return "INT";
    case TypeCode::DINT: return "DINT";
    case TypeCode::LINT: return "LINT";
    case TypeCode::USINT: return "USINT";
    case TypeCode::UINT: return "UINT";
    case TypeCode::UDINT: return "UDINT";
    case TypeCode::ULINT: return "ULINT";
    case TypeCode::BYTE: return "BYTE";
    case TypeCode::WORD: return "WORD";
    case TypeCode::DWORD: return "DWORD";
    case TypeCode::LWORD: return "LWORD";
    case TypeCode::REAL: return "REAL";
    case TypeCode::LREAL: return "LREAL";
    case TypeCode::TIME: return "TIME";
    case TypeCode::STRING: return "STRING";
    case TypeCode::DATE: return "DATE";
    case TypeCode::TOD: return "TOD";
    case TypeCode::DT: return "DT";
    case TypeCode::WSTRING: return "WSTRING";
  }
  return "?";
}

} // namespace iec

// The faulting TIME operators need the fault machinery; iec_runtime.hpp includes this file
// first, so either include order works.
#include "iec_runtime.hpp"
