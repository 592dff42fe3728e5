// deltaplc::canopen — CiA 301 constants: predefined connection set (COB-IDs), NMT, SDO command
// specifiers and abort codes, EMCY codes used by the master and the drive simulator.
#pragma once

#include <cstdint>

namespace deltaplc::canopen {

// Predefined connection set (CiA 301 7.3.5), node IDs 1…127.
inline constexpr std::uint32_t kCobNmt = 0x000;
inline constexpr std::uint32_t kCobSync = 0x080;
inline constexpr std::uint32_t kCobEmcy = 0x080;       // + node
inline constexpr std::uint32_t kCobTpdo[4] = {0x180, 0x280, 0x380, 0x480};  // + node
inline constexpr std::uint32_t kCobRpdo[4] = {0x200, 0x300, 0x400, 0x500};  // + node
inline constexpr std::uint32_t kCobSdoTx = 0x580;      // + node: server → client
inline constexpr std::uint32_t kCobSdoRx = 0x600;      // + node: client → server
inline constexpr std::uint32_t kCobHeartbeat = 0x700;  // + node
inline constexpr std::uint32_t kCobIdInvalid = 0x80000000u;  // PDO COB-ID bit 31: PDO not valid

// NMT commands (byte 0 of COB-ID 0) and the states a heartbeat reports.
enum class NmtCommand : std::uint8_t {
  start = 0x01, stop = 0x02, enter_preoperational = 0x80, reset_node = 0x81, reset_communication = 0x82,
};
enum class NmtState : std::uint8_t { bootup = 0x00, stopped = 0x04, operational = 0x05, preoperational = 0x7F, unknown = 0xFF };
[[nodiscard]] const char* to_string(NmtState s);

// SDO abort codes (CiA 301 7.2.4.3.17).
namespace sdo_abort {
inline constexpr std::uint32_t kToggle = 0x05030000;            // toggle bit not alternated
inline constexpr std::uint32_t kTimeout = 0x05040000;           // SDO protocol timed out
inline constexpr std::uint32_t kCommand = 0x05040001;           // command specifier not valid or unknown
inline constexpr std::uint32_t kOutOfMemory = 0x05040005;
inline constexpr std::uint32_t kUnsupportedAccess = 0x06010000;
inline constexpr std::uint32_t kWriteOnly = 0x06010001;         // attempt to read a write-only object
inline constexpr std::uint32_t kReadOnly = 0x06010002;          // attempt to write a read-only object
inline constexpr std::uint32_t kNoObject = 0x06020000;          // object does not exist
inline constexpr std::uint32_t kNotMappable = 0x06040041;       // object cannot be mapped to the PDO
inline constexpr std::uint32_t kPdoLength = 0x06040042;         // mapped objects exceed the PDO length
inline constexpr std::uint32_t kLength = 0x06070010;            // data type / length does not match
inline constexpr std::uint32_t kLengthHigh = 0x06070012;
inline constexpr std::uint32_t kLengthLow = 0x06070013;
inline constexpr std::uint32_t kNoSubindex = 0x06090011;
inline constexpr std::uint32_t kInvalidValue = 0x06090030;
inline constexpr std::uint32_t kValueHigh = 0x06090031;
inline constexpr std::uint32_t kValueLow = 0x06090032;
inline constexpr std::uint32_t kGeneral = 0x08000000;
inline constexpr std::uint32_t kDeviceState = 0x08000022;       // not possible in the present device state
}  // namespace sdo_abort
[[nodiscard]] const char* sdo_abort_text(std::uint32_t code);

// EMCY / error codes (CiA 301 table 21) the master raises for communication faults of a node; they
// reach the PLC as 0x603F with a Fault statusword (runtime/canopen/README.md).
namespace emcy {
inline constexpr std::uint16_t kCommunication = 0x8100;  // synchronous TPDO missing
inline constexpr std::uint16_t kCanOverrun = 0x8110;     // received frames lost (queue overflow); drives send it too
inline constexpr std::uint16_t kHeartbeat = 0x8130;      // life guard / heartbeat error
inline constexpr std::uint16_t kBusOff = 0x8140;         // interface down / bus off
inline constexpr std::uint16_t kPdoLength = 0x8210;      // PDO not processed due to length error
inline constexpr std::uint16_t kParameter = 0x6320;      // a parameter the drive refused (start-up)
inline constexpr std::uint16_t kRpdoTimeout = 0x8250;    // drive: RPDO deadline (0x1400:5) expired
inline constexpr std::uint16_t kSyncLost = 0x8100;       // drive: no SYNC (0x1006 set) for its SYNC timeout
}  // namespace emcy

}  // namespace deltaplc::canopen
