#include "deltaplc/runtime/online.hpp"

#include <cstring>

#include "forcing.hpp"

namespace deltaplc::runtime {

OnlineAccess::OnlineAccess(const VariableTable& vars, detail::ForceTable& forces, detail::WriteQueue& writes)
    : vars_(vars), forces_(forces), writes_(writes) {}

void OnlineAccess::check_type(const Variable& v, bool matches, const char* cpp_type) const {
  if (!matches)
    throw BadValue(v.name + " is " + v.iec_type + " (stored as " + iec::type_name(v.code) + "), which " + cpp_type +
                   " does not match");
}

Value OnlineAccess::read(std::string_view name) const { return vars_.at(name).load(); }

namespace {
void check_value(const Variable& v, const Value& value) {
  v.check(value);  // type, capacity, enumerator
  if (v.code == iec::TypeCode::STRING) {
    if (value.text().size() > detail::kMaxStringValue)
      throw BadValue(v.name + ": online writes and forces of STRINGs are limited to " +
                     std::to_string(detail::kMaxStringValue) + " characters");
  }
  if (v.code == iec::TypeCode::WSTRING && value.wtext().size() > detail::kMaxWStringValue)
    throw BadValue(v.name + ": online writes and forces of WSTRINGs are limited to " +
                   std::to_string(detail::kMaxWStringValue) + " characters");
}
}  // namespace

void OnlineAccess::write(std::string_view name, std::string_view text) {
  const Variable& v = vars_.at(name);
  write(name, v.parse(text));
}

void OnlineAccess::write(std::string_view name, const Value& value) {
  const Variable& v = vars_.at(name);
  check_value(v, value);
  enqueue_write(v, value);
}

void OnlineAccess::enqueue_write(const Variable& v, const Value& value) {
  const detail::Encoded e = detail::encode(value);
  std::lock_guard<std::mutex> lock(mu_);
  if (!writes_.push(static_cast<std::uint32_t>(vars_.index_of(v)), e))
    throw std::runtime_error("write to " + v.name + " refused: the write queue is full (is the I/O task running?)");
}

void OnlineAccess::force(std::string_view name, std::string_view text) {
  const Variable& v = vars_.at(name);
  force(name, v.parse(text));
}

void OnlineAccess::force(std::string_view name, const Value& value) {
  const Variable& v = vars_.at(name);
  check_value(v, value);
  const detail::Encoded e = detail::encode(value);
  std::lock_guard<std::mutex> lock(mu_);
  if (!forces_.set(static_cast<std::uint32_t>(vars_.index_of(v)), e, detail::words_used(v, e.w[0])))
    throw std::runtime_error("force of " + v.name + " refused: all " + std::to_string(forces_.capacity()) +
                             " force slots are in use");
}

void OnlineAccess::release(std::string_view name) {
  const Variable& v = vars_.at(name);
  std::lock_guard<std::mutex> lock(mu_);
  if (!forces_.clear(static_cast<std::uint32_t>(vars_.index_of(v))))
    throw std::invalid_argument(v.name + " is not forced");
}

void OnlineAccess::release_all() {
  std::lock_guard<std::mutex> lock(mu_);
  forces_.clear_all();
}

bool OnlineAccess::is_forced(std::string_view name) const {
  const Variable& v = vars_.at(name);
  std::lock_guard<std::mutex> lock(mu_);
  return forces_.find(static_cast<std::uint32_t>(vars_.index_of(v))) != forces_.capacity();
}

std::vector<OnlineAccess::Forced> OnlineAccess::forced() const {
  std::vector<Forced> out;
  std::lock_guard<std::mutex> lock(mu_);
  for (std::size_t i = 0; i < forces_.capacity(); ++i) {
    const std::uint32_t var = forces_.slot_var(i);
    if (var == detail::kNoVariable || var >= vars_.size()) continue;
    const Variable& v = vars_[var];
    detail::Encoded e;
    forces_.slot_value(i, e);
    Value val;
    if (v.code == iec::TypeCode::STRING) {
      val = Value::from_string(std::string(reinterpret_cast<const char*>(&e.w[1]),
                                           detail::encoded_length(v.code, e.w[0])));
    } else if (v.code == iec::TypeCode::WSTRING) {
      std::u16string w(detail::encoded_length(v.code, e.w[0]), u'\0');
      std::memcpy(&w[0], &e.w[1], 2 * w.size());
      val = Value::from_wstring(std::move(w));
    } else {
      val = v.enumeration ? Value::from_enum(v.enumeration, v.code, e.w[0]) : Value::from_bits(v.code, e.w[0]);
    }
    out.push_back({v.name, std::move(val)});
  }
  return out;
}

}  // namespace deltaplc::runtime
