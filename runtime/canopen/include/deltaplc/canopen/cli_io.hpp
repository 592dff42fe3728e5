// deltaplc-runtime --io socketcan:IFACE (and --io canopen-sim): the bus I/O the command line builds.
// runtime/cli calls only these functions; everything about the bus lives in runtime/canopen.
//   socketcan:IFACE  the drives on a SocketCAN interface (vcan0, can0), e.g. deltaplc-drive-sim
//   canopen-sim      master + drive simulator in this process over the in-process bus (the whole
//                    robot through the CANopen stack without a kernel bus)
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "deltaplc/runtime/io.hpp"

namespace deltaplc::drive_sim { class DriveSim; }
namespace deltaplc::sim::plant { class Plant; }

namespace deltaplc::canopen {

class CanopenIo;
class InProcessBus;

struct BusCliOptions {
  std::vector<std::uint8_t> nodes{1, 2, 3};
  bool sync_bcm = false;                       ///< --can-sync bcm: the kernel's CAN_BCM sends SYNC
  std::int64_t heartbeat_timeout_ns = 200'000'000;
  std::uint16_t heartbeat_ms = 50;
  int tpdo_missing_limit = 10;
  bool compact_mapping = true;                 ///< --can-mapping compact (default): no TPDO2, velocity derived; full: 0x606C in TPDO2
  std::int64_t lockstep_wait_ns = -1;          ///< -1: 50 ms on the simulated clock, 0 on real time
};

class BusIo {
 public:
  virtual ~BusIo() = default;
  virtual runtime::IoDriver& driver() = 0;
  virtual runtime::SimulatedPlant* clock() = 0;
  /// Configure the drives (blocking, bounded); throws std::runtime_error with the reason.
  virtual void start(bool simulated_clock) = 0;
  virtual void set_estop_pressed(bool pressed) = 0;
  virtual std::string summary_json() const = 0;
  virtual CanopenIo& canopen_io() = 0;
  /// canopen-sim only (tests inject bus and drive faults): the bus and the simulator; else nullptr.
  virtual InProcessBus* inprocess_bus() { return nullptr; }
  virtual drive_sim::DriveSim* simulator() { return nullptr; }
  /// canopen-sim only: the simulator's plant (the host measures tracking against it); else nullptr.
  virtual const sim::plant::Plant* simulated_plant() const { return nullptr; }
};

/// "socketcan:IFACE" or "canopen-sim".
[[nodiscard]] bool is_bus_spec(const std::string& spec);
/// Opens the interface (throws std::runtime_error: no CAN in the kernel, no such interface).
[[nodiscard]] std::unique_ptr<BusIo> make_bus_io(const std::string& spec, const BusCliOptions& options);
/// Registers --can-nodes, --can-sync, --can-heartbeat, --can-heartbeat-timeout, --can-tpdo-missing,
/// --can-wait with a command line's add_option (parse errors throw std::invalid_argument).
using AddOption = std::function<void(const std::string& name, const std::string& metavar, const std::string& help,
                                     std::function<void(const std::string&)> apply)>;
void add_bus_options(const AddOption& add, BusCliOptions& options);

}  // namespace deltaplc::canopen
