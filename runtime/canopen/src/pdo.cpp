// deltaplc::canopen — PDO packing.
#include "deltaplc/canopen/pdo.hpp"

#include "deltaplc/canopen/od.hpp"
#include "deltaplc/canopen/protocol.hpp"

namespace deltaplc::canopen {

std::uint32_t PdoConfig::cob_id(std::uint8_t node) const {
  return (transmit ? kCobTpdo : kCobRpdo)[number - 1] + node;
}

PdoEntry entry_from_mapping(std::uint32_t v) {
  PdoEntry e;
  e.index = static_cast<std::uint16_t>(v >> 16);
  e.sub = static_cast<std::uint8_t>(v >> 8);
  e.bits = static_cast<std::uint8_t>(v);
  return e;
}

std::size_t pdo_bytes(const std::vector<PdoEntry>& entries) {
  std::size_t bits = 0;
  for (const PdoEntry& e : entries) bits += e.bits;
  return (bits + 7) / 8;
}

void pack_pdo(const std::vector<PdoEntry>& entries, const std::int64_t* values, CanFrame& f) {
  f.data.fill(0);
  std::size_t at = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::size_t n = entries[i].bits / 8;
    if (at + n > 8) break;
    encode_le(f.data.data() + at, n, values[i]);
    at += n;
  }
  f.dlc = static_cast<std::uint8_t>(at);
}

bool unpack_pdo(const std::vector<PdoEntry>& entries, const CanFrame& f, std::int64_t* values) {
  if (f.rtr || f.dlc != pdo_bytes(entries)) return false;
  std::size_t at = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::size_t n = entries[i].bits / 8;
    values[i] = decode_le(f.data.data() + at, n, entries[i].is_signed);
    at += n;
  }
  return true;
}

}  // namespace deltaplc::canopen
