// deltaplc::canopen — object dictionary.
#include "deltaplc/canopen/od.hpp"

#include <stdexcept>

#include "deltaplc/canopen/protocol.hpp"

namespace deltaplc::canopen {

std::size_t data_type_size(std::uint16_t t) {
  switch (t) {
    case 0x0001: case 0x0002: case 0x0005: return 1;  // BOOLEAN, INTEGER8, UNSIGNED8
    case 0x0003: case 0x0006: return 2;               // INTEGER16, UNSIGNED16
    case 0x0004: case 0x0007: return 4;               // INTEGER32, UNSIGNED32
    default: return 0;
  }
}
bool data_type_signed(std::uint16_t t) { return t == 0x0002 || t == 0x0003 || t == 0x0004; }

OdEntry& ObjectDictionary::add(std::uint16_t index, std::uint8_t sub, std::string name, std::uint16_t type,
                               Access access, std::int64_t initial, bool mappable) {
  const std::size_t n = data_type_size(type);
  if (n == 0) throw std::invalid_argument("object dictionary: unsupported data type");
  OdEntry e;
  e.name = std::move(name);
  e.data_type = type;
  e.size = n;
  e.access = access;
  e.pdo_mappable = mappable;
  e.is_signed = data_type_signed(type);
  if (e.is_signed) { e.min = -(std::int64_t{1} << (8 * n - 1)); e.max = (std::int64_t{1} << (8 * n - 1)) - 1; }
  else { e.min = 0; e.max = static_cast<std::int64_t>((std::uint64_t{1} << (8 * n)) - 1); }
  e.value.assign(n, 0);
  encode_le(e.value.data(), n, initial);
  return e_[key(index, sub)] = std::move(e);
}

OdEntry* ObjectDictionary::find(std::uint16_t i, std::uint8_t s) {
  auto it = e_.find(key(i, s));
  return it == e_.end() ? nullptr : &it->second;
}
const OdEntry* ObjectDictionary::find(std::uint16_t i, std::uint8_t s) const {
  auto it = e_.find(key(i, s));
  return it == e_.end() ? nullptr : &it->second;
}
bool ObjectDictionary::has_index(std::uint16_t i) const {
  auto it = e_.lower_bound(key(i, 0));
  return it != e_.end() && (it->first >> 8) == i;
}

std::uint32_t ObjectDictionary::read(std::uint16_t i, std::uint8_t s, std::vector<std::uint8_t>& out) {
  OdEntry* e = find(i, s);
  if (!e) return has_index(i) ? sdo_abort::kNoSubindex : sdo_abort::kNoObject;
  if (e->access == Access::wo) return sdo_abort::kWriteOnly;
  if (e->on_read)
    if (std::uint32_t a = e->on_read()) return a;
  out = e->value;
  return 0;
}

std::uint32_t ObjectDictionary::write(std::uint16_t i, std::uint8_t s, const std::vector<std::uint8_t>& d) {
  OdEntry* e = find(i, s);
  if (!e) return has_index(i) ? sdo_abort::kNoSubindex : sdo_abort::kNoObject;
  if (e->access == Access::ro || e->access == Access::constant) return sdo_abort::kReadOnly;
  if (d.size() > e->size) return sdo_abort::kLengthHigh;
  if (d.size() < e->size) return sdo_abort::kLengthLow;
  const std::int64_t v = decode_le(d.data(), d.size(), e->is_signed);
  if (e->min <= e->max) {
    if (v > e->max) return sdo_abort::kValueHigh;
    if (v < e->min) return sdo_abort::kValueLow;
  }
  if (e->on_write)
    if (std::uint32_t a = e->on_write(d)) return a;
  e->value = d;
  if (e->after_write) e->after_write();
  return 0;
}

std::int64_t ObjectDictionary::get(std::uint16_t i, std::uint8_t s) const {
  const OdEntry* e = find(i, s);
  return e ? decode_le(e->value.data(), e->size, e->is_signed) : 0;
}
void ObjectDictionary::set(std::uint16_t i, std::uint8_t s, std::int64_t v) {
  if (OdEntry* e = find(i, s)) encode_le(e->value.data(), e->size, v);
}

}  // namespace deltaplc::canopen
