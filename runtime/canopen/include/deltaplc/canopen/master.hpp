// deltaplc::canopen — the CANopen master of the CiA 402 drives (CiA 301 + 402): NMT, start-up
// configuration by SDO (heartbeat producer, PDO mapping, modes of operation 10 = CST, the scaling
// objects the PLC's units rely on), SYNC, RPDO/TPDO exchange, heartbeat consumer, EMCY, and the
// communication supervision that turns a lost or garbled node into a drive fault the PLC sees.
//
// Cycle (driven by the I/O driver, canopen_io.hpp): poll() takes every received frame (TPDOs update
// the node's input objects, heartbeats, EMCY, SDO responses) and checks the timeouts; the driver
// sets the output objects; send_cycle() sends the RPDOs and then SYNC (when the SYNC comes from the
// task; with CAN_BCM the kernel sends it). The drives actuate the RPDOs at that SYNC and answer it
// with their synchronous TPDOs, which the next poll() takes.
//
// Time: every call takes now_ns, the master's clock (the I/O driver's task time), so timeouts are
// deterministic on the simulated clock.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "deltaplc/canopen/can.hpp"
#include "deltaplc/canopen/pdo.hpp"
#include "deltaplc/canopen/protocol.hpp"
#include "deltaplc/canopen/sdo.hpp"

namespace deltaplc::canopen {

/// The objects of one CiA 402 drive the PLC's process image carries (plc/README.md).
enum class InputObject : std::uint8_t { statusword, modes_display, position, velocity, torque, error_code, digital_inputs, probe_status, probe_position, count };
enum class OutputObject : std::uint8_t { controlword, modes, target_torque, probe_function, count };
inline constexpr std::size_t kInputCount = static_cast<std::size_t>(InputObject::count);
inline constexpr std::size_t kOutputCount = static_cast<std::size_t>(OutputObject::count);
struct ObjectRef { std::uint16_t index; std::uint8_t sub; std::uint8_t bits; bool is_signed; };
[[nodiscard]] ObjectRef object_ref(InputObject o);
[[nodiscard]] ObjectRef object_ref(OutputObject o);

/// One SDO write (or read-and-compare) of the start-up configuration.
struct SdoStep {
  bool upload = false;   ///< false: write value; true: read and expect value
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::int64_t value = 0;
  std::size_t size = 0;
  /// Optional in CiA 301 (0x1006, the RPDO deadline 0x1400:5 of 4.2): a drive without the object
  /// (abort 0x06020000 / 0x06090011) is configured without it, counted in skipped_optional.
  bool optional = false;
};

struct MasterConfig {
  std::vector<std::uint8_t> nodes{1, 2, 3};
  std::int64_t sync_period_ns = 1'000'000;
  bool sync_from_task = true;                      ///< false: the transport's CAN_BCM sends SYNC
  std::uint16_t heartbeat_producer_ms = 50;        ///< written to each node's 0x1017
  std::int64_t heartbeat_timeout_ns = 200'000'000; ///< consumer: no heartbeat this long → 0x8130
  int tpdo_missing_limit = 10;                     ///< consecutive cycles without the sync TPDOs → 0x8100
  /// The drives' side of the supervision: 0x1006 = the SYNC period (arms their SYNC timeout) and
  /// the synchronous RPDOs' deadline 0x1400:5 (ms, 0 = none); on a loss the drive reacts per its
  /// 0x6007 abort connection option code (EMCY 0x8100 / 0x8250, default: Fault).
  std::uint16_t rpdo_deadline_ms = 10;
  /// false: 0x1006 = 0 — the SYNC is lock-stepped to a simulated clock, it has no wall-clock period
  /// a drive could time out on (a stalled host would fault it).
  bool announce_cycle_period = true;
  std::int64_t sdo_timeout_ns = 1'000'000'000;  // a common master default; a drive answers in ms, but a loaded host stalls a VM (UML: 0.5 s seen)
  std::int64_t mode_check_timeout_ns = 1'000'000'000;  ///< 0x6061 must show 10 within this after NMT start
  std::vector<PdoConfig> tpdos;                    ///< compact_tpdos() (derive_velocity) or full_tpdos()
  std::vector<PdoConfig> rpdos;                    ///< default_rpdos()
  std::vector<SdoStep> extra_steps;                ///< appended to the start-up (before NMT start)
  bool check_scaling = true;                       ///< read 0x608F, 0x6091, 0x6076 and compare
  /// Compact mapping (default, the bus-load goal: 62.8 % instead of 86.6 % of 1 Mbit/s at 1 kHz):
  /// 0x606C is not mapped (no TPDO2); the master derives the velocity from consecutive 0x6064 over
  /// the SYNC period (counts/s, wrap-safe). false: the full mapping, 0x606C in TPDO2.
  bool derive_velocity = true;
};

/// The full mapping: TPDO1 0x6041 + 0x6064 + 0x6077 (8 bytes, every SYNC); TPDO2 0x606C (every SYNC); TPDO3 0x60FD +
/// 0x60B9 + 0x6061 and TPDO4 0x60BA + 0x603F on change (type 254, event timer 100 ms).
[[nodiscard]] std::vector<PdoConfig> full_tpdos();
/// The default: full_tpdos() without TPDO2 (velocity derived by the master), one 8-byte TPDO per SYNC.
[[nodiscard]] std::vector<PdoConfig> compact_tpdos();
/// RPDO1 0x6040 + 0x6071 (every SYNC); RPDO2 0x60B8 on change.
[[nodiscard]] std::vector<PdoConfig> default_rpdos();
/// The scaling the PLC's ST_AxisScaling assumes (plc/README.md): 131072 counts per motor revolution
/// (0x608F), gear 16:1 (0x6091), motor rated torque 2272 mN·m (0x6076, = 36.358 N·m / 16).
[[nodiscard]] std::vector<SdoStep> scaling_checks();

enum class NodePhase : std::uint8_t { idle, configuring, starting, operational, failed };
[[nodiscard]] const char* to_string(NodePhase p);

struct NodeStatus {
  std::uint8_t id = 0;
  NodePhase phase = NodePhase::idle;
  NmtState nmt = NmtState::unknown;    ///< last heartbeat / boot-up
  std::int64_t last_heartbeat_ns = -1;
  bool mode_confirmed = false;         ///< 0x6061 read back as 10
  std::uint16_t comm_fault = 0;        ///< 0: none; else the EMCY code the PLC sees as 0x603F
  std::string startup_error;           ///< why the start-up failed (SDO abort, wrong value)
  std::uint16_t last_emcy = 0;
  std::uint64_t emcy_count = 0;
  std::uint64_t tpdo_received = 0, tpdo_malformed = 0, heartbeats = 0, bootups = 0;
  int missed_cycles = 0;               ///< consecutive cycles without this node's sync TPDOs
  std::uint64_t comm_faults_raised = 0;
  std::uint64_t skipped_optional = 0;  ///< optional start-up objects the drive does not have
  std::int64_t inputs[kInputCount] = {};
};

struct MasterStats {
  std::uint64_t syncs = 0, rpdos = 0, unknown_cob = 0, malformed = 0, error_frames = 0, sdo_transfers = 0;
};

class Master {
 public:
  Master(Transport& bus, MasterConfig config);

  /// NMT "enter pre-operational" to every node, then the SDO start-up of each node (in parallel).
  void start(std::int64_t now_ns);
  /// Receive and handle every pending frame, run the SDO start-up, check the timeouts.
  void poll(std::int64_t now_ns);
  /// Block (wall time, up to timeout) until every operational node's synchronous TPDOs answering the
  /// last SYNC arrived (lock-step on the simulated clock); false on timeout.
  bool wait_sync_answers(std::int64_t now_ns, std::int64_t wall_timeout_ns);
  /// RPDOs of every operational node, then SYNC (sync_from_task). Counts missing TPDO answers.
  void send_cycle(std::int64_t now_ns);
  /// start() then poll/wait until every node is operational or failed, or timeout (wall); true if all
  /// are operational. Sends no SYNC (the mode check finishes in the first cycles). The master's clock
  /// runs with the wall clock meanwhile: now_ns is advanced by the time it took.
  bool run_startup(std::int64_t& now_ns, std::int64_t wall_timeout_ns);

  void set_output(std::size_t node, OutputObject o, std::int64_t v) { out_[node][static_cast<std::size_t>(o)] = v; }
  std::int64_t output(std::size_t node, OutputObject o) const { return out_[node][static_cast<std::size_t>(o)]; }
  /// The fault-reset edge of the PLC (controlword bit 7) for a node: clears its communication fault
  /// if the cause is gone (heartbeat fresh, TPDOs arriving, link up); restarts its start-up if it
  /// rebooted. Returns true if the fault is cleared.
  bool fault_reset(std::size_t node, std::int64_t now_ns);

  const NodeStatus& node(std::size_t i) const { return nodes_[i].st; }
  std::size_t node_count() const { return nodes_.size(); }
  bool all_operational() const;
  const MasterStats& stats() const { return st_; }
  const MasterConfig& config() const { return cfg_; }
  /// Switch the SYNC source (CAN_BCM started/stopped by the caller).
  void set_sync_from_task(bool on) { cfg_.sync_from_task = on; }
  /// Before start(): whether 0x1006 tells the drives the SYNC period (see announce_cycle_period).
  void set_announce_cycle_period(bool on) { cfg_.announce_cycle_period = on; }
  Transport& bus() { return bus_; }
  /// NMT command to one node (0: all).
  void nmt(NmtCommand c, std::uint8_t node);

 private:
  struct Node {
    NodeStatus st;
    SdoClient sdo;
    std::vector<SdoStep> steps;
    std::size_t step = 0;
    bool answered = false;        // sync TPDOs since the last SYNC
    std::uint32_t tpdo_seen = 0;  // bit per synchronous TPDO since the last SYNC
    std::int64_t started_ns = 0;  // NMT start sent
    std::int64_t last_modes = 0;  // 0x6060 last written
    std::int64_t last_probe_fn = -1;
    std::int64_t last_async_rpdo_ns = 0;
    std::uint64_t malformed_at_fault = 0;
    std::int64_t last_pos = 0;        // derive_velocity: 0x6064 at the last TPDO and its SYNC count
    std::uint64_t last_pos_sync = 0;
    bool have_pos = false;
    Node(Transport& bus, std::uint8_t id, std::int64_t t) : sdo(bus, id, t) { st.id = id; }
  };
  void handle(const CanFrame& f, std::int64_t now);
  void run_sdo(Node& n, std::int64_t now);
  void begin_config(Node& n, std::int64_t now);
  void raise(Node& n, std::uint16_t code);
  std::vector<SdoStep> startup_steps() const;

  Transport& bus_;
  MasterConfig cfg_;
  std::vector<Node> nodes_;
  std::vector<std::array<std::int64_t, kOutputCount>> out_;
  std::uint32_t sync_mask_ = 0;  // bits of the synchronous TPDO numbers
  MasterStats st_;
  std::uint64_t drops_seen_ = 0;
};

}  // namespace deltaplc::canopen
