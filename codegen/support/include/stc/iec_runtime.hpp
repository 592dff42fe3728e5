// stc support library: per-task runtime state (simulated clock, fault record).
//
// All state is thread_local: every PLC task thread has its own clock and fault record, and a
// new thread starts at now() == T#0s with no faults.
#pragma once

#include "iec_types.hpp"

namespace iec {

// --- Faults ----------------------------------------------------------------------------------
enum class Fault : std::uint32_t {
  None = 0,
  DivisionByZero,     // integer DIV/MOD by 0, TIME / 0
  IndexOutOfRange,    // Array index outside [LO, HI]; string position/length outside the string
  MuxOutOfRange,      // MUX selector outside 0..n-1
  ConversionOverflow, // NaN, +-inf or out-of-range value in a conversion; unparsable string
  StringOverflow,     // a string result or assignment was truncated to the capacity
  User                // raised by user code
};

// A fault's name for people (logs, status, JSON).
constexpr const char* to_string(Fault f) noexcept {
  switch (f) {
    case Fault::None: return "none";
    case Fault::DivisionByZero: return "division by zero";
    case Fault::IndexOutOfRange: return "index out of range";
    case Fault::MuxOutOfRange: return "MUX selector out of range";
    case Fault::ConversionOverflow: return "conversion overflow";
    case Fault::StringOverflow: return "string overflow";
    case Fault::User: return "user fault";
  }
  return "?";
}

struct FaultState {
  Fault first;      // the first fault since the last clear_faults()
  std::uint32_t count; // number of faults raised (saturates at 2^32-1)
  const char* file; // location of the first fault (the .st file through #line)
  int line;
};

namespace detail {
inline thread_local FaultState tls_fault{Fault::None, 0u, nullptr, 0};
inline thread_local TIME tls_now{0};
} // namespace detail

inline FaultState& fault_state() noexcept { return detail::tls_fault; }

// Records the first fault's kind and location and counts every fault. Kept out of line and
// cold so that the checks in the hot helpers compile to one predicted-not-taken branch.
// Raising Fault::None does nothing.
#if defined(__GNUC__)
__attribute__((noinline, cold))
#endif
inline void raise_fault(Fault f, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept {
  if (f == Fault::None) return;
  FaultState& s = detail::tls_fault;
  if (s.count == 0) {
    s.first = f;
    s.file = file;
    s.line = line;
  }
  if (s.count != 0xFFFFFFFFu) ++s.count;
}

inline void clear_faults() noexcept { detail::tls_fault = FaultState{Fault::None, 0u, nullptr, 0}; }

// --- Clock -----------------------------------------------------------------------------------
// The task's notion of "now"; the runtime (or a test) advances it once per cycle.
inline TIME now() noexcept { return detail::tls_now; }
inline void set_now(TIME t) noexcept { detail::tls_now = t; }
inline void advance_time(TIME dt) noexcept { detail::tls_now = detail::tls_now + dt; }

// --- TIME operators that can fault -------------------------------------------------------------
namespace detail {
// LREAL nanoseconds -> TIME: round half to even, NaN -> T#0s, saturate; both raise
// ConversionOverflow.
inline TIME time_from_ns_real(double v, const char* file, int line) noexcept {
  int st = 0;
  const std::int64_t r = real_to_int_checked<std::int64_t>(round_half_even(v), st);
  if (st != 0) raise_fault(Fault::ConversionOverflow, file, line);
  return TIME{r};
}
} // namespace detail

// DIV(TIME, ANY_INT): truncates toward zero; / 0 raises DivisionByZero and gives T#0s;
// T#min / -1 wraps to T#min.
template <class I, std::enable_if_t<detail::is_int<I>::value, int> = 0>
inline TIME div_time(TIME t, I k, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept {
  if (k == 0) {
    raise_fault(Fault::DivisionByZero, file, line);
    return TIME{0};
  }
  if constexpr (std::is_signed<I>::value) {
    if (k == I(-1)) return -t;
  } else {
    if (static_cast<std::uint64_t>(k) > static_cast<std::uint64_t>(INT64_MAX)) // |t| <= 2^63 <= k
      return TIME{(t.ns == INT64_MIN && static_cast<std::uint64_t>(k) == (1ull << 63)) ? -1 : 0};
  }
  return TIME{t.ns / static_cast<std::int64_t>(k)};
}
// DIV(TIME, ANY_REAL): the quotient is rounded to the nearest ns (ties to even).
template <class F, std::enable_if_t<std::is_floating_point<F>::value, int> = 0>
inline TIME div_time(TIME t, F k, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept {
  if (k == F(0)) {
    raise_fault(Fault::DivisionByZero, file, line);
    return TIME{0};
  }
  return detail::time_from_ns_real(static_cast<double>(t.ns) / static_cast<double>(k), file, line);
}
// MUL(TIME, ANY_REAL): rounded to the nearest ns; NaN/overflow -> ConversionOverflow (0 / sat.).
template <class F, std::enable_if_t<std::is_floating_point<F>::value, int> = 0>
inline TIME mul_time(TIME t, F k, const char* file = __builtin_FILE(), int line = __builtin_LINE()) noexcept {
  return detail::time_from_ns_real(static_cast<double>(t.ns) * static_cast<double>(k), file, line);
}
template <class I, std::enable_if_t<detail::is_int<I>::value, int> = 0>
constexpr TIME mul_time(TIME t, I k, const char* = nullptr, int = 0) noexcept { return t * k; }

// Operator forms. The right operand converts to a TimeOperand, whose constructor's default
// arguments are evaluated at the conversion, i.e. at the operator's call site: so a fault
// raised by `t / 0` in generated code points at the .st line too.
namespace detail {
struct TimeOperand {
  enum Kind : unsigned char { Signed, Unsigned, Real } kind;
  std::int64_t s;
  std::uint64_t u;
  double f;
  const char* file;
  int line;
  template <class N, std::enable_if_t<is_int<N>::value, int> = 0>
  constexpr TimeOperand(N v, const char* fl = __builtin_FILE(), int ln = __builtin_LINE()) noexcept // NOLINT
      : kind(std::is_signed<N>::value ? Signed : Unsigned),
        s(static_cast<std::int64_t>(v)),
        u(static_cast<std::uint64_t>(v)),
        f(0),
        file(fl),
        line(ln) {}
  template <class N, std::enable_if_t<std::is_floating_point<N>::value, int> = 0>
  constexpr TimeOperand(N v, const char* fl = __builtin_FILE(), int ln = __builtin_LINE()) noexcept // NOLINT
      : kind(Real), s(0), u(0), f(static_cast<double>(v)), file(fl), line(ln) {}
};
struct TimeRealFactor {
  double f;
  const char* file;
  int line;
  template <class N, std::enable_if_t<std::is_floating_point<N>::value, int> = 0>
  constexpr TimeRealFactor(N v, const char* fl = __builtin_FILE(), int ln = __builtin_LINE()) noexcept // NOLINT
      : f(static_cast<double>(v)), file(fl), line(ln) {}
};
} // namespace detail

inline TIME operator/(TIME t, detail::TimeOperand k) noexcept {
  switch (k.kind) {
    case detail::TimeOperand::Signed: return div_time(t, k.s, k.file, k.line);
    case detail::TimeOperand::Unsigned: return div_time(t, k.u, k.file, k.line);
    default: return div_time(t, k.f, k.file, k.line);
  }
}
inline TIME operator*(TIME t, detail::TimeRealFactor k) noexcept { return mul_time(t, k.f, k.file, k.line); }
inline TIME operator*(detail::TimeRealFactor k, TIME t) noexcept { return mul_time(t, k.f, k.file, k.line); }
inline TIME& operator/=(TIME& t, detail::TimeOperand k) noexcept { return t = t / k; }

} // namespace iec
