#include "deltaplc/runtime/variables.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>

#include <stc/iec_meta.hpp>

#include "string_layout.hpp"

namespace deltaplc::runtime {

std::string normalise_name(std::string_view name) {
  std::string s;
  s.reserve(name.size());
  for (char c : name)
    if (!std::isspace(static_cast<unsigned char>(c))) s += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// ----------------------------------------------------------------------------- Variable
std::size_t Variable::size() const noexcept {
  if (code == iec::TypeCode::STRING) return sizeof(std::size_t) + capacity + 1;
  if (code == iec::TypeCode::WSTRING) return sizeof(std::size_t) + 2 * (std::size_t{capacity} + 1);
  return storage_size(code);
}

Value Variable::load() const {
  if (code == iec::TypeCode::STRING)
    return Value::from_string(std::string(detail::string_chars(addr), detail::string_length(addr, capacity)));
  if (code == iec::TypeCode::WSTRING) {
    std::u16string w(detail::string_length(addr, capacity), u'\0');
    std::memcpy(&w[0], detail::wstring_bytes(addr), 2 * w.size());
    return Value::from_wstring(std::move(w));
  }
  std::uint64_t bits = 0;
  std::memcpy(&bits, addr, storage_size(code));
  return enumeration ? Value::from_enum(enumeration, code, bits) : Value::from_bits(code, bits);
}

Value Variable::parse(std::string_view text) const {
  if (enumeration) return parse_enum_value(*enumeration, code, text, iec_type);
  return parse_value(code, capacity, text);
}

void Variable::check(const Value& v) const {
  if (v.code() != code)
    throw BadValue(name + " is " + iec::type_name(code) + ", the value is " + iec::type_name(v.code()));
  if (code == iec::TypeCode::STRING && v.text().size() > capacity)
    throw BadValue(name + ": " + std::to_string(v.text().size()) + " characters exceed its capacity " +
                   std::to_string(capacity));
  if (code == iec::TypeCode::WSTRING && v.wtext().size() > capacity)
    throw BadValue(name + ": " + std::to_string(v.wtext().size()) + " characters exceed its capacity " +
                   std::to_string(capacity));
  if (enumeration && !Value::from_enum(enumeration, code, v.bits()).enumerator())
    throw BadValue(name + ": " + v.to_string() + " is not a value of " + describe_enumeration(*enumeration));
}

void Variable::store(const Value& v) const {
  check(v);
  if (code == iec::TypeCode::STRING) {
    detail::string_assign(addr, capacity, v.text().data(), v.text().size());
    return;
  }
  if (code == iec::TypeCode::WSTRING) {
    detail::wstring_assign(addr, capacity, v.wtext().data(), v.wtext().size());
    return;
  }
  if (code == iec::TypeCode::BOOL) {
    *static_cast<bool*>(addr) = v.as_bool();
    return;
  }
  const std::uint64_t bits = v.bits();
  std::memcpy(addr, &bits, storage_size(code));
}

// ----------------------------------------------------------------------------- builder
void VariableTableBuilder::enter(const char* name) {
  marks_.push_back(prefix_.size());
  if (!prefix_.empty()) prefix_ += '.';
  prefix_ += name;
}

void VariableTableBuilder::enter_index(const char* name, std::initializer_list<long long> idx) {
  enter_index(name, idx.begin(), idx.size());
}

void VariableTableBuilder::enter_index(const char* name, const long long* idx, std::size_t n) {
  marks_.push_back(prefix_.size());
  if (name != nullptr && *name != '\0') {
    if (!prefix_.empty()) prefix_ += '.';
    prefix_ += name;
  }
  prefix_ += '[';
  bool first = true;
  for (const long long* p = idx; p != idx + n; ++p) {
    const long long i = *p;
    if (!first) prefix_ += ',';
    prefix_ += std::to_string(i);
    first = false;
  }
  prefix_ += ']';
}

void VariableTableBuilder::leave() {
  if (marks_.empty()) return;
  prefix_.resize(marks_.back());
  marks_.pop_back();
}

void VariableTableBuilder::var(const stc::VarRef& r) {
  // A code from a newer stc (appended after this runtime's last): left out, never misread.
  if (!is_known(r.code)) {
    ++unknown_;
    return;
  }
  std::string name = prefix_;
  if (r.name != nullptr && *r.name != '\0') {
    if (!name.empty()) name += '.';
    name += r.name;
  }
  vars_.push_back(Variable{std::move(name), r.code, r.addr, r.capacity, r.iec_type ? r.iec_type : "",
                           r.located ? r.located : "", std::nullopt, r.enumeration, retain_depth_ > 0});
}

// ----------------------------------------------------------------------------- table
namespace {

bool fits(iec::TypeCode code, const IoAddress& a) {
  if (a.size == IoSize::Bit) return code == iec::TypeCode::BOOL;
  if (code == iec::TypeCode::BOOL || is_string(code)) return false;
  return storage_size(code) == a.byte_count();
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

VariableTable::VariableTable(std::vector<Variable> vars) : vars_(std::move(vars)) {
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    Variable& v = vars_[i];
    by_name_.emplace(normalise_name(v.name), i);
    if (v.located.empty()) continue;
    IoAddress a;
    try {
      a = parse_io_address(v.located);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(v.name + " AT " + e.what());
    }
    if (!fits(v.code, a)) {
      const char* need = a.size == IoSize::Bit ? "BOOL" : a.byte_count() == 1 ? "a 1-byte type (SINT, USINT, BYTE)"
                         : a.byte_count() == 2 ? "a 2-byte type (INT, UINT, WORD)"
                         : a.byte_count() == 4 ? "a 4-byte type (DINT, UDINT, DWORD, REAL)"
                                               : "an 8-byte type (LINT, ULINT, LWORD, LREAL, TIME, DATE, TOD, DT)";
      throw std::invalid_argument(v.name + " AT " + a.to_string() + ": a " + v.iec_type + " does not fit, the address needs " + need);
    }
    v.address = a;
    by_address_.emplace(normalise_name(a.to_string()), i);
  }
}

const Variable* VariableTable::find(std::string_view name) const noexcept {
  try {
    std::string key = normalise_name(name);
    if (!key.empty() && key[0] == '%') {
      // canonical form: %I0.1 -> %IX0.1
      try {
        key = normalise_name(parse_io_address(key).to_string());
      } catch (const std::invalid_argument&) {
        return nullptr;
      }
      auto it = by_address_.find(key);
      return it == by_address_.end() ? nullptr : &vars_[it->second];
    }
    auto it = by_name_.find(key);
    return it == by_name_.end() ? nullptr : &vars_[it->second];
  } catch (...) {  // std::bad_alloc from the key
    return nullptr;
  }
}

const Variable& VariableTable::at(std::string_view name) const {
  if (const Variable* v = find(name)) return *v;
  std::string msg = "unknown variable '" + std::string(name) + "'";
  if (!name.empty() && name[0] == '%') throw UnknownVariable(msg + " (no variable is located there)");
  const std::string key = normalise_name(name);
  const Variable* best = nullptr;
  std::size_t best_d = 4;
  for (const Variable& v : vars_) {
    const std::size_t d = edit_distance(key, normalise_name(v.name));
    if (d < best_d) {
      best_d = d;
      best = &v;
    }
  }
  if (best) msg += " (did you mean '" + best->name + "'?)";
  throw UnknownVariable(msg);
}

}  // namespace deltaplc::runtime
