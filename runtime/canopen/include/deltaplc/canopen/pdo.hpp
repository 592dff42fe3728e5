// deltaplc::canopen — PDO mapping (CiA 301 7.4.7): mapped objects, the mapping parameter values
// written to 0x1600…/0x1A00…, packing of values into a frame and back.
#pragma once

#include <cstdint>
#include <vector>

#include "deltaplc/canopen/can.hpp"

namespace deltaplc::canopen {

struct PdoEntry {
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::uint8_t bits = 0;  ///< 8, 16 or 32
  bool is_signed = false;
};

struct PdoConfig {
  int number = 1;                      ///< 1…4
  bool transmit = true;                ///< TPDO (the node sends) or RPDO (the master sends)
  std::uint8_t transmission_type = 1;  ///< 1: every SYNC; 254/255: on change (event driven)
  std::uint16_t event_timer_ms = 0;    ///< async: also sent after this long without a change
  std::vector<PdoEntry> entries;

  std::uint32_t cob_id(std::uint8_t node) const;
  std::uint16_t comm_index() const { return static_cast<std::uint16_t>((transmit ? 0x1800 : 0x1400) + number - 1); }
  std::uint16_t map_index() const { return static_cast<std::uint16_t>((transmit ? 0x1A00 : 0x1600) + number - 1); }
  bool synchronous() const { return transmission_type <= 240; }
};

[[nodiscard]] inline std::uint32_t mapping_value(const PdoEntry& e) {
  return (static_cast<std::uint32_t>(e.index) << 16) | (static_cast<std::uint32_t>(e.sub) << 8) | e.bits;
}
[[nodiscard]] PdoEntry entry_from_mapping(std::uint32_t v);
/// Bytes of the mapped objects (bits rounded to bytes).
[[nodiscard]] std::size_t pdo_bytes(const std::vector<PdoEntry>& entries);
/// values[i] goes to entries[i]; the frame gets the PDO's length as DLC.
void pack_pdo(const std::vector<PdoEntry>& entries, const std::int64_t* values, CanFrame& f);
/// false (values untouched) if the DLC is not the mapping's length.
bool unpack_pdo(const std::vector<PdoEntry>& entries, const CanFrame& f, std::int64_t* values);

}  // namespace deltaplc::canopen
