// deltaplc-runtime: online access to a running program, by variable name (HMI, CLI, tests).
//
// read   the live value, at any time (not synchronised with the cycle: a value being written by a
//        task thread at that moment may be seen before or after, STRINGs may be torn).
// write  a one-shot write: queued, applied at the start of the next cycle of the I/O task, right
//        after its input latch; the program may overwrite it afterwards.
// force  a value re-applied in every cycle of every task until released: after the input latch
//        (so a forced input wins over the driver) and again before the output write (so a forced
//        output wins over the program). In the fault state the outputs are the safe outputs:
//        forcing does not override them.
// release ends a force; the variable keeps its last value until the program or the I/O changes it.
//
// Values as text (value.hpp): read_text of an enumerated variable gives the enumerator name
// (PhaseHomingSearch; a value outside the enumeration prints as its number); write and force take
// Name, Type#Name or one of the enumeration's integer values.
//
// Bad input (unknown name, malformed or out-of-range value, a value that is no enumerator, STRING
// longer than its capacity or than 248 characters, a WSTRING longer than 124) throws UnknownVariable / BadValue and changes nothing. The calls are
// thread-safe among themselves (a mutex, never taken by the cycle) and lock-free towards the cycle.
#pragma once

#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "deltaplc/runtime/value.hpp"
#include "deltaplc/runtime/variables.hpp"

namespace deltaplc::runtime {

namespace detail {
class ForceTable;
class WriteQueue;
}  // namespace detail

class OnlineAccess {
 public:
  OnlineAccess(const VariableTable& vars, detail::ForceTable& forces, detail::WriteQueue& writes);

  const VariableTable& variables() const noexcept { return vars_; }

  Value read(std::string_view name) const;
  std::string read_text(std::string_view name) const { return read(name).to_string(); }
  // Typed read: T must be the variable's storage type (iec::DINT for DINT, iec::TOD for TOD,
  // std::string for STRING, std::u16string for WSTRING).
  template <class T>
  T get(std::string_view name) const;

  void write(std::string_view name, std::string_view text);
  void write(std::string_view name, const Value& value);
  template <class T>
  void set(std::string_view name, const T& value) { write(name, typed(name, value)); }

  void force(std::string_view name, std::string_view text);
  void force(std::string_view name, const Value& value);
  template <class T>
  void force_value(std::string_view name, const T& value) { force(name, typed(name, value)); }

  void release(std::string_view name);  // UnknownVariable, or std::invalid_argument if not forced
  void release_all();
  bool is_forced(std::string_view name) const;

  struct Forced {
    std::string name;
    Value value;
  };
  std::vector<Forced> forced() const;

 private:
  template <class T>
  Value typed(std::string_view name, const T& value) const;
  void check_type(const Variable& v, bool matches, const char* cpp_type) const;
  void enqueue_write(const Variable& v, const Value& value);

  const VariableTable& vars_;
  detail::ForceTable& forces_;
  detail::WriteQueue& writes_;
  mutable std::mutex mu_;
};

template <class T>
T OnlineAccess::get(std::string_view name) const {
  const Variable& v = vars_.at(name);
  check_type(v, stores_as<T>(v.code), "the requested C++ type");
  const Value val = v.load();
  if constexpr (std::is_same<T, std::string>::value) {
    return val.text();
  } else if constexpr (std::is_same<T, std::u16string>::value) {
    return val.wtext();
  } else if constexpr (std::is_same<T, bool>::value) {
    return val.as_bool();
  } else if constexpr (std::is_same<T, iec::TIME>::value) {
    return val.as_time();
  } else if constexpr (iec::detail::is_date_kind<T>::value) {
    return T{val.as_ns()};
  } else {
    T out;
    const std::uint64_t bits = val.bits();
    std::memcpy(&out, &bits, sizeof(T));  // little-endian: the low bytes
    return out;
  }
}

template <class T>
Value OnlineAccess::typed(std::string_view name, const T& value) const {
  const Variable& v = vars_.at(name);
  if constexpr (std::is_same<T, std::string>::value) {
    check_type(v, v.code == iec::TypeCode::STRING, "std::string");
    if (value.size() > v.capacity)
      throw BadValue(v.name + ": " + std::to_string(value.size()) + " characters exceed its capacity " +
                     std::to_string(v.capacity));
    return Value::from_string(value);
  } else if constexpr (std::is_same<T, std::u16string>::value) {
    check_type(v, v.code == iec::TypeCode::WSTRING, "std::u16string");
    if (value.size() > v.capacity)
      throw BadValue(v.name + ": " + std::to_string(value.size()) + " characters exceed its capacity " +
                     std::to_string(v.capacity));
    return Value::from_wstring(value);
  } else {
    check_type(v, stores_as<T>(v.code), "the given C++ type");
    std::uint64_t bits = 0;
    if constexpr (std::is_same<T, bool>::value) bits = value ? 1 : 0;
    else if constexpr (std::is_same<T, iec::TIME>::value || iec::detail::is_date_kind<T>::value)
      bits = static_cast<std::uint64_t>(value.ns);
    else std::memcpy(&bits, &value, sizeof(T));
    return Value::from_bits(v.code, bits);
  }
}

}  // namespace deltaplc::runtime
