// deltaplc-runtime: the variable table of a configuration, built from its describe().
//
// Names: program variables as "<instance>.<variable>" ("Main.count"), members of structures and
// function block instances with dots ("Main.timer.ET"), array elements with their indices
// ("Main.history[2]", "Main.grid[1,2]", nested arrays "x[1][2]"), globals by their name
// ("G_Speed"). Lookup is case-insensitive (ST identifiers are) and ignores blanks; a name of the
// form "%IX0.1" finds the (first) variable located at that address.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <stc/iec_meta.hpp>

#include "deltaplc/runtime/address.hpp"
#include "deltaplc/runtime/value.hpp"

namespace deltaplc::runtime {

class UnknownVariable : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct Variable {
  std::string name;         // full path, as declared
  iec::TypeCode code;       // elementary type (enumerations: their integer base)
  void* addr;               // the live value
  std::uint32_t capacity;   // STRING/WSTRING capacity (characters), 0 otherwise
  std::string iec_type;     // declared type name ("LREAL", "E_State", "STRING[16]")
  std::string located;      // "IX0.1" for AT %IX0.1, "" otherwise
  std::optional<IoAddress> address;  // parsed `located`
  const stc::EnumType* enumeration = nullptr;  // enumerated types: their names (static, generated)
  bool retain = false;      // declared in a RETAIN section (or a RETAIN instance): kept over a warm start

  std::size_t size() const noexcept;  // bytes of storage
  // Reads the live value (not synchronised with the cycle); an enumeration's value carries its names.
  Value load() const;
  // The value of `text` for this variable (value.hpp: enumerations by name too); throws BadValue.
  Value parse(std::string_view text) const;
  // Throws BadValue unless `v` suits this variable: its code, STRING capacity, and for an
  // enumeration one of its values.
  void check(const Value& v) const;
  // Writes the live value at once after check(v) (BadValue). Not synchronised:
  // while tasks run, use OnlineAccess::write, which the I/O task applies between cycles.
  void store(const Value& v) const;
};

// The visitor a generated describe() drives (see stc/iec_meta.hpp).
class VariableTableBuilder {
 public:
  void var(const stc::VarRef& r);
  void enter(const char* name);
  void enter_index(const char* name, std::initializer_list<long long> idx);
  void enter_index(const char* name, const long long* idx, std::size_t n);  // loadable applications (C ABI)
  void leave();
  void retain(bool begin) { retain_depth_ += begin ? 1 : -1; }  // RETAIN sections (stc::retain_scope)
  std::vector<Variable> take() { return std::move(vars_); }
  std::size_t unknown_types() const noexcept { return unknown_; }  // entries left out (a type code unknown here)

 private:
  std::string prefix_;
  std::vector<std::size_t> marks_;
  std::vector<Variable> vars_;
  int retain_depth_ = 0;
  std::size_t unknown_ = 0;
};

class VariableTable {
 public:
  VariableTable() = default;
  explicit VariableTable(std::vector<Variable> vars);  // throws std::invalid_argument on bad AT

  std::size_t size() const noexcept { return vars_.size(); }
  const Variable& operator[](std::size_t i) const noexcept { return vars_[i]; }
  std::vector<Variable>::const_iterator begin() const noexcept { return vars_.begin(); }
  std::vector<Variable>::const_iterator end() const noexcept { return vars_.end(); }

  const Variable* find(std::string_view name) const noexcept;  // nullptr when unknown
  // Throws UnknownVariable ("unknown variable 'Main.cont' (did you mean 'Main.count'?)").
  const Variable& at(std::string_view name) const;
  std::size_t index_of(const Variable& v) const noexcept { return static_cast<std::size_t>(&v - vars_.data()); }

 private:
  std::vector<Variable> vars_;
  std::unordered_map<std::string, std::size_t> by_name_;  // normalised (upper case, no blanks)
  std::unordered_map<std::string, std::size_t> by_address_;
};

std::string normalise_name(std::string_view name);

}  // namespace deltaplc::runtime
