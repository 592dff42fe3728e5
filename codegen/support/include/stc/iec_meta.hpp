// What stc-generated code needs beyond the IEC support library: the task table and variable-table
// records the runtime reads, and small helpers for loops and unbound function outputs.
#pragma once
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <type_traits>
#include <utility>

#include "stc/iec.hpp"

namespace stc {

// One TASK of a CONFIGURATION. interval_ns == 0: not cyclic (SINGLE-triggered or free-running).
struct TaskInfo {
  const char* name;
  long long interval_ns;
  int priority;  // 0 is the highest, as in IEC 61131-3
  bool single;
  bool (*trigger)() = nullptr;  // SINGLE: the trigger's current value (the runtime looks for rising edges)
};

// One enumerator of an enumerated type: its ST spelling and value (the value of the integer base,
// as long long: an unsigned 64-bit value above LLONG_MAX keeps its bits).
struct EnumValue {
  const char* name;
  long long value;
};
// An enumerated type's names, emitted once per type as a constexpr table in the generated header
// (stc_enum_<Type>); variable-table entries point at it, so describing costs no copies.
struct EnumType {
  const char* name;          // the ST type name, e.g. "E_Mode"
  const EnumValue* values;   // in declaration order; nullptr when count == 0
  std::size_t count;
};

// One elementary variable in a program's variable table; `addr` points at the live value.
struct VarRef {
  const char* name;        // the last path component ("" for an array element)
  iec::TypeCode code;      // elementary type (enumerations report their integer base)
  void* addr;
  std::uint32_t capacity;  // STRING capacity; 0 otherwise
  const char* iec_type;    // the declared IEC type name, e.g. "LREAL", "E_Mode"
  const char* located;     // "IX0.1" for AT %IX0.1, "" otherwise
  const EnumType* enumeration = nullptr;  // the enumerated type's names; nullptr for other types
};
// A variable-table visitor provides:
//   void var(const VarRef&);  void enter(const char* name);
//   void enter_index(const char* name, std::initializer_list<long long> idx);  void leave();

// Iterations of FOR v := from TO to BY by, computed once so a bound at the type's limit cannot wrap
// into an endless loop. BY 0 raises a fault and runs no iteration (the standard leaves it undefined).
template <class T>
constexpr std::uint64_t for_count(T from, T to, T by, const char* file = __builtin_FILE(),
                                  int line = __builtin_LINE()) noexcept {
  using W = std::conditional_t<std::is_signed<T>::value, long long, unsigned long long>;
  const W f = static_cast<W>(from), t = static_cast<W>(to), b = static_cast<W>(by);
  if (b == 0) {
    iec::raise_fault(iec::Fault::User, file, line);
    return 0;
  }
  if constexpr (std::is_signed<T>::value) {
    if (b > 0) {
      if (f > t) return 0;
      return (static_cast<unsigned long long>(t) - static_cast<unsigned long long>(f)) /
                 static_cast<unsigned long long>(b) + 1;
    }
    if (f < t) return 0;
    return (static_cast<unsigned long long>(f) - static_cast<unsigned long long>(t)) /
               (0ULL - static_cast<unsigned long long>(b)) + 1;
  } else {
    if (f > t) return 0;
    return (t - f) / b + 1;
  }
}

// A scratch lvalue for a function output the caller did not bind.
template <class T>
T& sink() noexcept {
  static thread_local T value{};
  return value;
}

}  // namespace stc

namespace stc {
// RETAIN sections: generated describe() code brackets the variables of a RETAIN declaration (and a
// RETAIN program instance) with retain_scope(v, true) ... retain_scope(v, false). Visitors with a
// `retain(bool)` member (the runtime's variable table) mark everything in between as retained;
// others ignore it.
template <class V, class = void>
struct has_retain_member : std::false_type {};
template <class V>
struct has_retain_member<V, std::void_t<decltype(std::declval<V&>().retain(true))>> : std::true_type {};
template <class V>
void retain_scope(V& v, bool begin) {
  if constexpr (has_retain_member<V>::value) v.retain(begin);
  else (void)v, (void)begin;
}
}  // namespace stc
