// deltaplc::drive_sim — the simulated robot (sim/plant) with its three CiA 402 drives as CANopen
// nodes on a bus: NMT slave, SDO server over an object dictionary (written out as the CiA 306 EDS
// file deltaplc_drive.eds), PDO mapping configurable by SDO with CiA 301's rules, synchronous and
// event-driven TPDOs, synchronous RPDOs, heartbeat producer, EMCY producer.
//
// Time: the plant advances one SYNC period per SYNC received (all axes together): the RPDOs received
// since the previous SYNC are actuated, the plant is stepped, and the TPDOs answering that SYNC carry
// the state at the end of the period — the same ordering as the in-process PlantIo, so the PLC sees
// the same numbers through the bus as through --io sim. Heartbeats follow plant time while SYNCs come
// and the wall clock (tick) when they do not.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "deltaplc/canopen/can.hpp"
#include "deltaplc/canopen/od.hpp"
#include "deltaplc/canopen/pdo.hpp"
#include "deltaplc/canopen/protocol.hpp"
#include "deltaplc/canopen/sdo.hpp"
#include "deltaplc/sim/plant/plant.hpp"

namespace deltaplc::drive_sim {

struct DriveSimConfig {
  std::vector<std::uint8_t> nodes{1, 2, 3};     ///< node ID of axis 0, 1, 2
  std::int64_t sync_period_ns = 1'000'000;      ///< plant time per SYNC
  sim::plant::PlantConfig plant = sim::plant::plant_config(sim::plant::ParameterSet::robot, true);
  /// SYNC loss (active once 0x1006 is set and a SYNC came while operational): wall time since the
  /// last SYNC. A real drive allows a few periods; the simulator on a shared host allows for stalls.
  std::int64_t sync_timeout_ns = 200'000'000;
};

struct NodeCounters {
  std::uint64_t syncs = 0, rpdos = 0, rpdo_malformed = 0, tpdos = 0, heartbeats = 0, emcys = 0, nmt = 0;
  std::uint64_t rpdo_timeouts = 0, sync_timeouts = 0;  ///< communication losses detected (0x6007 reaction)
  std::uint64_t overruns = 0;  ///< receive-queue overflows (bus overload) reported by EMCY 0x8110
};

/// One CiA 402 drive node (axis of the shared plant).
class DriveNode {
 public:
  DriveNode(canopen::Transport& bus, std::uint8_t id, int axis, sim::plant::Plant& plant,
            std::int64_t sync_timeout_ns = 200'000'000);
  void on_frame(const canopen::CanFrame& f, std::int64_t wall_ns);
  /// At a SYNC, before the plant step: the RPDO values (and 0x6060) to the drive.
  void actuate(std::int64_t wall_ns = 0);
  /// After the step: the drive's TxPDO into the OD, EMCY on an error-code change, the RPDO
  /// deadline check, TPDOs.
  void publish(std::int64_t plant_ns, std::int64_t wall_ns);
  /// Heartbeats when no SYNC comes, the SYNC timeout, the SDO server's timeout.
  void tick(std::int64_t wall_ns, bool syncs_running);
  void boot(std::int64_t wall_ns);  ///< power-on / reset communication: defaults, boot-up message
  /// Frames were lost from the receive queue (overload): EMCY 0x8110, a warning (no 0x6007 reaction).
  void overrun();
  /// Unplugged: neither receives nor sends (the drive keeps its last commands).
  void set_silent(bool s) { silent_ = s; sdo_.set_silent(s); }
  bool silent() const { return silent_; }
  /// Its RPDOs are lost (a wrong COB-ID, a filter): everything else still arrives.
  void set_rpdos_lost(bool lost) { rpdos_lost_ = lost; }

  canopen::ObjectDictionary& od() { return od_; }
  canopen::NmtState nmt_state() const { return nmt_; }
  std::uint8_t id() const { return id_; }
  const NodeCounters& counters() const { return c_; }
  const canopen::SdoServer& sdo() const { return sdo_; }

 private:
  void build_od();
  void send(const canopen::CanFrame& f);
  void heartbeat(std::int64_t plant_ns, std::int64_t wall_ns);
  struct Active { canopen::PdoConfig cfg; std::uint32_t cob = 0; bool valid = false; std::vector<std::uint8_t> last; std::int64_t last_ns = -1; };
  void rebuild_pdos();
  std::uint32_t check_mapping_entry(bool transmit, std::uint32_t v) const;
  /// Communication loss (RPDO deadline, SYNC timeout): EMCY, then the reaction of 0x6007.
  void connection_lost(std::uint16_t code);

  canopen::Transport& bus_;
  std::uint8_t id_;
  int axis_;
  sim::plant::Plant& plant_;
  canopen::ObjectDictionary od_;
  canopen::SdoServer sdo_;
  canopen::NmtState nmt_ = canopen::NmtState::preoperational;
  Active tpdo_[4], rpdo_[4];
  bool silent_ = false, rpdos_lost_ = false;
  std::uint16_t last_error_ = 0;
  std::int64_t hb_plant_ = 0, hb_wall_ = 0;
  std::uint64_t sync_count_ = 0;
  NodeCounters c_;
  std::int64_t sync_timeout_ns_;
  std::int64_t plant_now_ = 0;         // plant time of the last publish (RPDO reception stamps)
  std::int64_t last_sync_wall_ = -1;   // -1: SYNC monitoring not armed
  bool rpdo_lost_ = false, sync_lost_ = false;  // one reaction per loss, re-armed by the next frame
  int forced_controlword_ = -1;        // 0x6007 = 2 / 3: the command taken at the next SYNC
};

class DriveSim {
 public:
  DriveSim(canopen::Transport& bus, DriveSimConfig config = {});
  /// Handle every pending frame (a SYNC steps the plant). Returns the number handled.
  /// With a clock, each frame is dated by its reading as the frame is taken from the bus: a burst
  /// that takes milliseconds to work through must not date the SYNCs that came during it to its
  /// start (the SYNC timeout would then fire early); and the call returns after 5 ms of work, the
  /// rest left queued for the next. Without one, every frame gets wall_ns and all are handled.
  std::size_t pump(std::int64_t wall_ns, std::int64_t (*clock)() = nullptr);
  /// The last pump() left the receive queue empty: every frame that came before its wall_ns is
  /// handled, so tick(wall_ns) may judge the SYNC timeout (with frames left, a SYNC may be queued).
  bool drained() const { return drained_; }
  /// Heartbeats when no SYNC comes.
  void tick(std::int64_t wall_ns);
  /// One round of a simulator on a real bus: the time read before the queue, pump() with the
  /// clock, then tick() at that time if the queue was emptied. Read after the pump instead, a stall
  /// of the process in between (a stolen CPU) would look like a silence while SYNCs wait queued.
  void serve(std::int64_t (*clock)());

  sim::plant::Plant& plant() { return plant_; }
  const sim::plant::Plant& plant() const { return plant_; }
  DriveNode& node(std::size_t axis) { return *nodes_[axis]; }
  std::size_t node_count() const { return nodes_.size(); }
  std::uint64_t syncs() const { return syncs_; }
  std::uint64_t failed_steps() const { return failed_; }
  std::int64_t plant_ns() const { return plant_ns_; }
  /// Longest wall time between two tick() calls: how late a timeout can be noticed when the
  /// process is not scheduled (a loaded or stolen CPU), so that a test can judge its timing.
  std::int64_t longest_tick_gap_ns() const { return longest_tick_gap_ns_; }
  /// The JSON the command prints at the end.
  std::string summary_json() const;

 private:
  canopen::Transport& bus_;
  DriveSimConfig cfg_;
  sim::plant::Plant plant_;
  std::vector<std::unique_ptr<DriveNode>> nodes_;
  std::uint64_t syncs_ = 0, failed_ = 0, unknown_ = 0;
  std::uint64_t drops_seen_ = 0;  // the transport's rx_dropped at the last pump
  bool overrun_episode_ = false;  // frames lost at the last pump too: one EMCY per overload episode
  std::int64_t plant_ns_ = 0, last_sync_wall_ = -1;
  std::int64_t last_tick_wall_ = -1, longest_tick_gap_ns_ = 0;
  bool drained_ = true;
};

/// The object dictionary of a node as a CiA 306 EDS file.
[[nodiscard]] std::string write_eds(const canopen::ObjectDictionary& od);

}  // namespace deltaplc::drive_sim
