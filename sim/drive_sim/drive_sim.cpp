// deltaplc::drive_sim — CiA 402 drive nodes on a CAN bus around the simulated robot.
#include "deltaplc/drive_sim/drive_sim.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace deltaplc::drive_sim {

using namespace canopen;
namespace cia = sim::plant::cia402;

namespace {
constexpr std::uint16_t U8 = 0x0005, U16 = 0x0006, U32 = 0x0007, I8 = 0x0002, I16 = 0x0003, I32 = 0x0004;
}  // namespace

DriveNode::DriveNode(Transport& bus, std::uint8_t id, int axis, sim::plant::Plant& plant, std::int64_t sync_timeout_ns)
    : bus_(bus), id_(id), axis_(axis), plant_(plant), sdo_(bus, id, od_), sync_timeout_ns_(sync_timeout_ns) {
  build_od();
}

void DriveNode::build_od() {
  od_ = ObjectDictionary{};
  od_.add(0x1000, 0, "Device type", U32, Access::ro, 0x00020192);  // CiA 402, servo drive
  od_.add(0x1001, 0, "Error register", U8, Access::ro, 0, true);
  od_.add(0x1006, 0, "Communication cycle period", U32, Access::rw, 0);  // us; != 0 arms the SYNC timeout
  od_.add(0x1017, 0, "Producer heartbeat time", U16, Access::rw, 0);
  od_.add(0x1018, 0, "Highest sub-index supported", U8, Access::constant, 4);
  od_.add(0x1018, 1, "Vendor-ID", U32, Access::ro, 0);
  od_.add(0x1018, 2, "Product code", U32, Access::ro, 0x00000402);
  od_.add(0x1018, 3, "Revision number", U32, Access::ro, 1);
  od_.add(0x1018, 4, "Serial number", U32, Access::ro, id_);
  for (int k = 0; k < 4; ++k) {
    for (int tx = 0; tx < 2; ++tx) {
      const auto comm = static_cast<std::uint16_t>((tx ? 0x1800 : 0x1400) + k);
      const auto map = static_cast<std::uint16_t>((tx ? 0x1A00 : 0x1600) + k);
      const std::uint32_t cob = (tx ? kCobTpdo : kCobRpdo)[k] + id_;
      od_.add(comm, 0, "Highest sub-index supported", U8, Access::constant, 5);
      OdEntry& c = od_.add(comm, 1, "COB-ID used by PDO", U32, Access::rw, kCobIdInvalid | cob);
      c.on_write = [this, comm](const std::vector<std::uint8_t>& d) -> std::uint32_t {
        const auto v = static_cast<std::uint32_t>(decode_le(d.data(), 4, false));
        const auto old = static_cast<std::uint32_t>(od_.get(comm, 1));
        if (v & 0x20000000u) return sdo_abort::kInvalidValue;  // 29-bit IDs not supported
        if (!(old & kCobIdInvalid) && !(v & kCobIdInvalid) && (v & 0x7FF) != (old & 0x7FF)) return sdo_abort::kInvalidValue;
        return 0;
      };
      c.after_write = [this] { rebuild_pdos(); };
      OdEntry& t = od_.add(comm, 2, "Transmission type", U8, Access::rw, tx ? 254 : 255);
      t.on_write = [](const std::vector<std::uint8_t>& d) -> std::uint32_t {
        return (d[0] <= 240 || d[0] >= 252) ? 0 : sdo_abort::kInvalidValue;
      };
      t.after_write = [this] { rebuild_pdos(); };
      if (tx) od_.add(comm, 3, "Inhibit time", U16, Access::rw, 0);
      // TPDO: event timer; RPDO: deadline monitoring (CiA 301 4.2), ms without the RPDO → EMCY 0x8250
      od_.add(comm, 5, "Event timer", U16, Access::rw, 0).after_write = [this] { rebuild_pdos(); };
      OdEntry& n = od_.add(map, 0, "Number of mapped objects", U8, Access::rw, 0);
      n.max = 8;
      n.on_write = [this, comm, map, tx](const std::vector<std::uint8_t>& d) -> std::uint32_t {
        if (!(static_cast<std::uint32_t>(od_.get(comm, 1)) & kCobIdInvalid)) return sdo_abort::kDeviceState;
        std::size_t bits = 0;
        for (int s = 1; s <= d[0]; ++s) {
          const auto v = static_cast<std::uint32_t>(od_.get(map, static_cast<std::uint8_t>(s)));
          if (std::uint32_t a = check_mapping_entry(tx != 0, v)) return a;
          bits += v & 0xFF;
        }
        return bits > 64 ? sdo_abort::kPdoLength : 0;
      };
      n.after_write = [this] { rebuild_pdos(); };
      for (int s = 1; s <= 8; ++s) {
        OdEntry& m = od_.add(map, static_cast<std::uint8_t>(s), "Mapped object " + std::to_string(s), U32, Access::rw, 0);
        m.on_write = [this, map, tx](const std::vector<std::uint8_t>& d) -> std::uint32_t {
          if (od_.get(map, 0) != 0) return sdo_abort::kDeviceState;  // sub 0 must be 0 while mapping
          return check_mapping_entry(tx != 0, static_cast<std::uint32_t>(decode_le(d.data(), 4, false)));
        };
      }
    }
  }
  od_.add(0x6007, 0, "Abort connection option code", I16, Access::rw, 1).on_write =
      [](const std::vector<std::uint8_t>& d) -> std::uint32_t {
    const auto v = decode_le(d.data(), 2, true);  // 0 none, 1 fault, 2 disable voltage, 3 quick stop
    return v >= 0 && v <= 3 ? 0 : sdo_abort::kInvalidValue;
  };
  od_.add(0x603F, 0, "Error code", U16, Access::ro, 0, true);
  od_.add(0x6040, 0, "Controlword", U16, Access::rw, 0, true);
  od_.add(0x6041, 0, "Statusword", U16, Access::ro, 0, true);
  OdEntry& qs = od_.add(0x605A, 0, "Quick stop option code", I16, Access::rw, plant_.drive(axis_).params().quick_stop_option_code);
  qs.on_write = [](const std::vector<std::uint8_t>& d) -> std::uint32_t {
    const auto v = decode_le(d.data(), 2, true);
    return (v == 0 || v == 2 || v == 6) ? 0 : sdo_abort::kInvalidValue;
  };
  OdEntry& mo = od_.add(0x6060, 0, "Modes of operation", I8, Access::rw, 0, true);
  mo.on_write = [](const std::vector<std::uint8_t>& d) -> std::uint32_t {
    const auto v = static_cast<std::int8_t>(d[0]);
    return (v == 0 || v == 10) ? 0 : sdo_abort::kInvalidValue;  // only CST is supported
  };
  od_.add(0x6061, 0, "Modes of operation display", I8, Access::ro, 0, true);
  od_.add(0x6064, 0, "Position actual value", I32, Access::ro, 0, true);
  od_.add(0x606C, 0, "Velocity actual value", I32, Access::ro, 0, true);
  od_.add(0x6071, 0, "Target torque", I16, Access::rw, 0, true);
  od_.add(0x6072, 0, "Max torque", U16, Access::ro, plant_.drive(axis_).params().max_torque);
  od_.add(0x6076, 0, "Motor rated torque", U32, Access::ro, 2272);  // mN·m: 36.358 N·m / 16 at the motor
  od_.add(0x6077, 0, "Torque actual value", I16, Access::ro, 0, true);
  od_.add(0x608F, 0, "Highest sub-index supported", U8, Access::constant, 2);
  od_.add(0x608F, 1, "Encoder increments", U32, Access::ro, 131072);
  od_.add(0x608F, 2, "Motor revolutions", U32, Access::ro, 1);
  od_.add(0x6091, 0, "Highest sub-index supported", U8, Access::constant, 2);
  od_.add(0x6091, 1, "Motor revolutions", U32, Access::ro, 16);
  od_.add(0x6091, 2, "Shaft revolutions", U32, Access::ro, 1);
  od_.add(0x60B8, 0, "Touch probe function", U16, Access::rw, 0, true);
  od_.add(0x60B9, 0, "Touch probe status", U16, Access::ro, 0, true);
  od_.add(0x60BA, 0, "Touch probe 1 positive edge", I32, Access::ro, 0, true);
  od_.add(0x60FD, 0, "Digital inputs", U32, Access::ro, 0, true);
  od_.add(0x6502, 0, "Supported drive modes", U32, Access::ro, 1u << 9);  // bit 9: CST
  rebuild_pdos();
}

std::uint32_t DriveNode::check_mapping_entry(bool transmit, std::uint32_t v) const {
  const PdoEntry e = entry_from_mapping(v);
  const OdEntry* o = od_.find(e.index, e.sub);
  if (!o) return sdo_abort::kNoObject;
  if (!o->pdo_mappable) return sdo_abort::kNotMappable;
  if (transmit ? o->access == Access::wo : (o->access == Access::ro || o->access == Access::constant)) return sdo_abort::kNotMappable;
  if (e.bits != o->size * 8) return sdo_abort::kLength;
  return 0;
}

void DriveNode::rebuild_pdos() {
  for (int k = 0; k < 4; ++k) {
    for (int tx = 0; tx < 2; ++tx) {
      Active& a = tx ? tpdo_[k] : rpdo_[k];
      const auto comm = static_cast<std::uint16_t>((tx ? 0x1800 : 0x1400) + k);
      const auto map = static_cast<std::uint16_t>((tx ? 0x1A00 : 0x1600) + k);
      const auto cob = static_cast<std::uint32_t>(od_.get(comm, 1));
      a.valid = !(cob & kCobIdInvalid);
      a.cob = cob & 0x7FF;
      a.cfg.number = k + 1;
      a.cfg.transmit = tx != 0;
      a.cfg.transmission_type = static_cast<std::uint8_t>(od_.get(comm, 2));
      a.cfg.event_timer_ms = static_cast<std::uint16_t>(od_.get(comm, 5));
      a.cfg.entries.clear();
      for (int s = 1; s <= od_.get(map, 0); ++s) {
        PdoEntry e = entry_from_mapping(static_cast<std::uint32_t>(od_.get(map, static_cast<std::uint8_t>(s))));
        if (const OdEntry* o = od_.find(e.index, e.sub)) e.is_signed = o->is_signed;
        a.cfg.entries.push_back(e);
      }
      if (a.cfg.entries.empty()) a.valid = false;
      a.last.clear();
      if (!tx) a.last_ns = -1;  // RPDO deadline monitoring starts with the first RPDO
    }
  }
}

void DriveNode::send(const CanFrame& f) {
  if (!silent_) bus_.send(f);
}

void DriveNode::boot(std::int64_t wall_ns) {
  const std::uint16_t hb = static_cast<std::uint16_t>(od_.get(0x1017, 0));
  build_od();  // communication and application parameters back to their defaults
  od_.set(0x1017, 0, hb);
  nmt_ = NmtState::preoperational;
  hb_wall_ = wall_ns;
  last_sync_wall_ = -1;
  rpdo_lost_ = sync_lost_ = false;
  forced_controlword_ = -1;
  send(make_frame(kCobHeartbeat + id_, {0x00}));  // boot-up
}

void DriveNode::on_frame(const CanFrame& f, std::int64_t wall_ns) {
  if (silent_) return;
  if (f.id == kCobNmt && !f.rtr && !f.ext) {
    if (f.dlc != 2 || (f.data[1] != 0 && f.data[1] != id_)) return;
    ++c_.nmt;
    switch (static_cast<NmtCommand>(f.data[0])) {
      case NmtCommand::start: nmt_ = NmtState::operational; break;
      case NmtCommand::stop: nmt_ = NmtState::stopped; break;
      case NmtCommand::enter_preoperational: nmt_ = NmtState::preoperational; break;
      case NmtCommand::reset_node:
      case NmtCommand::reset_communication: boot(wall_ns); break;
    }
    return;
  }
  if (nmt_ != NmtState::stopped && sdo_.on_frame(f, wall_ns)) return;
  if (nmt_ != NmtState::operational || rpdos_lost_) return;
  for (Active& r : rpdo_) {
    if (!r.valid || f.id != r.cob || f.ext || f.rtr) continue;
    std::int64_t v[8];
    if (!unpack_pdo(r.cfg.entries, f, v)) { ++c_.rpdo_malformed; return; }  // CiA 301: not processed (EMCY 0x8210)
    for (std::size_t k = 0; k < r.cfg.entries.size(); ++k) od_.set(r.cfg.entries[k].index, r.cfg.entries[k].sub, v[k]);
    ++c_.rpdos;
    r.last_ns = plant_now_;
    rpdo_lost_ = false;
    return;
  }
}

void DriveNode::connection_lost(std::uint16_t code) {
  ++(code == emcy::kRpdoTimeout ? c_.rpdo_timeouts : c_.sync_timeouts);
  ++c_.emcys;
  // error register 0x11: generic + communication
  send(make_frame(kCobEmcy + id_, {static_cast<std::uint8_t>(code), static_cast<std::uint8_t>(code >> 8), 0x11, 0, 0, 0, 0, 0}));
  const sim::plant::DriveState s = plant_.drive(axis_).state();
  if (s == sim::plant::DriveState::fault || s == sim::plant::DriveState::fault_reaction_active) return;  // already reacting
  switch (od_.get(0x6007, 0)) {
    case 1:  // fault signal: Fault reaction → Fault, 0x603F = code; cleared by the fault reset
      plant_.inject_drive_fault(axis_, code);
      last_error_ = code;  // this EMCY was the one for the new error code
      break;
    case 2: forced_controlword_ = 0x0000; break;  // disable voltage
    case 3: forced_controlword_ = 0x0002; break;  // quick stop
    default: break;
  }
}

void DriveNode::overrun() {
  if (nmt_ == NmtState::stopped) return;  // EMCY is not sent while stopped
  ++c_.overruns;
  ++c_.emcys;
  send(make_frame(kCobEmcy + id_, {static_cast<std::uint8_t>(emcy::kCanOverrun), static_cast<std::uint8_t>(emcy::kCanOverrun >> 8), 0x11, 0, 0, 0, 0, 0}));
}

void DriveNode::actuate(std::int64_t wall_ns) {
  if (!silent_) {
    if (nmt_ == NmtState::operational && od_.get(0x1006, 0) != 0) last_sync_wall_ = wall_ns;
    sync_lost_ = false;
  }
  if (forced_controlword_ >= 0) {  // taken once: the master must command the drive out of it again
    od_.set(0x6040, 0, forced_controlword_);
    forced_controlword_ = -1;
  }
  sim::plant::RxPdo& rx = plant_.rxpdo(axis_);
  rx.controlword = static_cast<std::uint16_t>(od_.get(0x6040, 0));
  rx.target_torque = static_cast<std::int16_t>(od_.get(0x6071, 0));
  rx.modes_of_operation = static_cast<std::int8_t>(od_.get(0x6060, 0));
  rx.touch_probe_function = static_cast<std::uint16_t>(od_.get(0x60B8, 0));
  ++sync_count_;
  ++c_.syncs;
}

void DriveNode::heartbeat(std::int64_t plant_ns, std::int64_t wall_ns) {
  hb_plant_ = plant_ns;
  hb_wall_ = wall_ns;
  ++c_.heartbeats;
  send(make_frame(kCobHeartbeat + id_, {static_cast<std::uint8_t>(nmt_)}));
}

void DriveNode::publish(std::int64_t plant_ns, std::int64_t wall_ns) {
  plant_now_ = plant_ns;
  const sim::plant::TxPdo& tx = plant_.txpdo(axis_);
  od_.set(0x6041, 0, tx.statusword);
  od_.set(0x6061, 0, tx.modes_of_operation_display);
  od_.set(0x6064, 0, tx.position_actual_value);
  od_.set(0x606C, 0, tx.velocity_actual_value);
  od_.set(0x6077, 0, tx.torque_actual_value);
  od_.set(0x603F, 0, tx.error_code);
  od_.set(0x60FD, 0, tx.digital_inputs);
  od_.set(0x60B9, 0, tx.touch_probe_status);
  od_.set(0x60BA, 0, tx.touch_probe_pos1_pos_value);
  od_.set(0x1001, 0, tx.error_code ? 1 : 0);
  if (tx.error_code != last_error_) {  // EMCY: error occurred, or error reset (0x0000)
    last_error_ = tx.error_code;
    ++c_.emcys;
    if (nmt_ != NmtState::stopped)
      send(make_frame(kCobEmcy + id_, {static_cast<std::uint8_t>(tx.error_code), static_cast<std::uint8_t>(tx.error_code >> 8),
                                       static_cast<std::uint8_t>(tx.error_code ? 1 : 0), 0, 0, 0, 0, 0}));
  }
  if (nmt_ == NmtState::operational) {
    // Event-driven TPDOs first, then the synchronous ones: the master's lock-step wait ends with
    // the last synchronous TPDO, so everything this SYNC produced is there by then.
    for (int pass = 0; pass < 2; ++pass) {
      for (Active& t : tpdo_) {
        if (!t.valid || t.cfg.synchronous() != (pass == 1)) continue;
        std::int64_t v[8];
        for (std::size_t k = 0; k < t.cfg.entries.size(); ++k) v[k] = od_.get(t.cfg.entries[k].index, t.cfg.entries[k].sub);
        CanFrame f;
        f.id = t.cob;
        pack_pdo(t.cfg.entries, v, f);
        if (pass == 0) {
          std::vector<std::uint8_t> now(f.data.begin(), f.data.begin() + f.dlc);
          const bool timer = t.cfg.event_timer_ms && plant_ns - t.last_ns >= std::int64_t{t.cfg.event_timer_ms} * 1'000'000;
          if (now == t.last && !timer && t.last_ns >= 0) continue;
          t.last = now;
          t.last_ns = plant_ns;
        } else if (t.cfg.transmission_type == 0 || sync_count_ % t.cfg.transmission_type != 0) {
          if (t.cfg.transmission_type != 0) continue;
        }
        ++c_.tpdos;
        send(f);
      }
    }
  }
  // RPDO deadline in plant time (SYNCs come, the RPDO does not); after the EMCY check above, which
  // compares this step's 0x603F: the injected fault shows from the next step on.
  if (nmt_ == NmtState::operational && !rpdo_lost_) {
    for (const Active& r : rpdo_) {
      if (r.valid && r.cfg.event_timer_ms && r.last_ns >= 0 && plant_ns - r.last_ns > std::int64_t{r.cfg.event_timer_ms} * 1'000'000) {
        rpdo_lost_ = true;
        connection_lost(emcy::kRpdoTimeout);
        break;
      }
    }
  }
  const std::int64_t hb = od_.get(0x1017, 0) * 1'000'000;
  if (hb > 0 && plant_ns - hb_plant_ >= hb) heartbeat(plant_ns, wall_ns);
}

void DriveNode::tick(std::int64_t wall_ns, bool syncs_running) {
  if (nmt_ != NmtState::operational || od_.get(0x1006, 0) == 0) last_sync_wall_ = -1;  // disarmed
  else if (last_sync_wall_ >= 0 && !sync_lost_ && wall_ns - last_sync_wall_ > sync_timeout_ns_) {
    sync_lost_ = true;
    connection_lost(emcy::kSyncLost);
  }
  const std::int64_t hb = od_.get(0x1017, 0) * 1'000'000;
  if (hb > 0 && !syncs_running && wall_ns - hb_wall_ >= hb) heartbeat(hb_plant_, wall_ns);
  sdo_.poll(wall_ns);
}

// ------------------------------------------------------------------------------------ DriveSim
DriveSim::DriveSim(Transport& bus, DriveSimConfig config) : bus_(bus), cfg_(std::move(config)), plant_(cfg_.plant) {
  for (std::size_t i = 0; i < cfg_.nodes.size() && i < 3; ++i)
    nodes_.push_back(std::make_unique<DriveNode>(bus_, cfg_.nodes[i], static_cast<int>(i), plant_, cfg_.sync_timeout_ns));
  for (auto& n : nodes_) n->boot(0);
}

std::size_t DriveSim::pump(std::int64_t wall_ns, std::int64_t (*clock)()) {
  std::size_t handled = 0;
  BatchScope batch(bus_);  // every answer to this burst in one burst
  CanFrame f;
  const std::int64_t start_ns = wall_ns;
  // With a clock, at most 5 ms (the main loop's poll) per call: a simulator that only just keeps up
  // would otherwise never leave a steady stream, and tick() — SYNC timeout, heartbeats — would wait.
  drained_ = false;
  while (true) {
    if (clock && wall_ns - start_ns >= 5'000'000) break;
    if (!bus_.receive(f)) {
      drained_ = true;
      break;
    }
    ++handled;
    if (clock) wall_ns = clock();
    if (f.err || f.ext) continue;
    if (f.id == kCobSync && !f.rtr) {
      last_sync_wall_ = wall_ns;
      ++syncs_;
      for (auto& n : nodes_) n->actuate(wall_ns);
      const std::int64_t steps = cfg_.sync_period_ns / 125'000;
      for (std::int64_t k = 0; k < steps; ++k)
        if (plant_.step() != sim::plant::StepStatus::ok) ++failed_;
      plant_ns_ += steps * 125'000;
      for (auto& n : nodes_) n->publish(plant_ns_, wall_ns);
      continue;
    }
    bool mine = false;
    for (auto& n : nodes_) {
      const std::uint32_t id = f.id & 0x7F;
      if (f.id == kCobNmt || id == n->id()) { n->on_frame(f, wall_ns); mine = true; }
    }
    if (!mine) ++unknown_;
  }
  if (handled) {  // SocketCAN reports the drops with the frames read: the count is current now
    const std::uint64_t drops = bus_.stats().rx_dropped;
    if (drops > drops_seen_ && !overrun_episode_)
      for (auto& n : nodes_) n->overrun();
    overrun_episode_ = drops > drops_seen_;
    drops_seen_ = drops;
  }
  return handled;
}

void DriveSim::tick(std::int64_t wall_ns) {
  BatchScope batch(bus_);
  if (last_tick_wall_ >= 0) longest_tick_gap_ns_ = std::max(longest_tick_gap_ns_, wall_ns - last_tick_wall_);
  last_tick_wall_ = wall_ns;
  const bool running = last_sync_wall_ >= 0 && wall_ns - last_sync_wall_ < 100'000'000;
  for (auto& n : nodes_) n->tick(wall_ns, running);
}

void DriveSim::serve(std::int64_t (*clock)()) {
  const std::int64_t now = clock();
  pump(now, clock);
  if (drained_) tick(now);
}

std::string DriveSim::summary_json() const {
  std::ostringstream os;
  os << "{\"syncs\": " << syncs_ << ", \"plant_time_s\": " << static_cast<double>(plant_ns_) * 1e-9
     << ", \"failed_steps\": " << failed_ << ", \"unknown_frames\": " << unknown_
     << ", \"longest_tick_gap_s\": " << static_cast<double>(longest_tick_gap_ns_) * 1e-9 << ", \"nodes\": [";
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const DriveNode& n = *nodes_[i];
    const NodeCounters& c = n.counters();
    os << (i ? ", " : "") << "{\"id\": " << int(n.id()) << ", \"nmt\": \"" << to_string(n.nmt_state())
       << "\", \"rpdos\": " << c.rpdos << ", \"rpdo_malformed\": " << c.rpdo_malformed << ", \"tpdos\": " << c.tpdos
       << ", \"heartbeats\": " << c.heartbeats << ", \"emcys\": " << c.emcys
       << ", \"rpdo_timeouts\": " << c.rpdo_timeouts << ", \"sync_timeouts\": " << c.sync_timeouts << ", \"overruns\": " << c.overruns
       << ", \"sdo_requests\": " << n.sdo().stats().requests << ", \"sdo_aborts\": " << n.sdo().stats().aborts_sent
       << ", \"state\": \"" << sim::plant::to_string(plant_.drive(static_cast<int>(i)).state()) << "\"}";
  }
  os << "]}";
  return os.str();
}

// ------------------------------------------------------------------------------------ EDS
std::string write_eds(const ObjectDictionary& od) {
  std::ostringstream os;
  auto hex = [](unsigned v, int w) { char b[16]; std::snprintf(b, sizeof b, "0x%0*X", w, v); return std::string(b); };
  auto access = [](Access a) { return a == Access::ro ? "ro" : a == Access::wo ? "wo" : a == Access::rw ? "rw" : "const"; };
  std::vector<std::uint16_t> indices;
  for (const auto& [k, e] : od.entries())
    if (indices.empty() || indices.back() != (k >> 8)) indices.push_back(static_cast<std::uint16_t>(k >> 8));
  os << "; deltaplc simulated CiA 402 servo drive (sim/drive_sim). Written by deltaplc-drive-sim --write-eds;\n"
        "; tests/canopen checks that this file is what the simulator's object dictionary says.\n"
        "[FileInfo]\nFileName=deltaplc_drive.eds\nFileVersion=1\nFileRevision=0\nEDSVersion=4.0\n"
        "Description=deltaplc simulated CiA 402 servo drive, cyclic synchronous torque\nCreatedBy=deltaplc\n\n"
        "[DeviceInfo]\nVendorName=deltaplc\nVendorNumber=0x00000000\nProductName=deltaplc drive sim\n"
        "ProductNumber=0x00000402\nRevisionNumber=0x00000001\nOrderCode=\nBaudRate_10=0\nBaudRate_20=0\n"
        "BaudRate_50=0\nBaudRate_125=1\nBaudRate_250=1\nBaudRate_500=1\nBaudRate_800=0\nBaudRate_1000=1\n"
        "SimpleBootUpMaster=0\nSimpleBootUpSlave=1\nGranularity=8\nDynamicChannelsSupported=0\n"
        "GroupMessaging=0\nNrOfRXPDO=4\nNrOfTXPDO=4\nLSS_Supported=0\n\n[DummyUsage]\n";
  for (int d = 1; d <= 7; ++d) os << "Dummy000" << d << "=0\n";
  os << "\n[Comments]\nLines=0\n\n";
  std::vector<std::uint16_t> mandatory, optional;
  for (std::uint16_t i : indices) (i == 0x1000 || i == 0x1001 || i == 0x1018 ? mandatory : optional).push_back(i);
  auto list = [&](const char* name, const std::vector<std::uint16_t>& v) {
    os << "[" << name << "]\nSupportedObjects=" << v.size() << "\n";
    for (std::size_t k = 0; k < v.size(); ++k) os << k + 1 << "=" << hex(v[k], 4) << "\n";
    os << "\n";
  };
  list("MandatoryObjects", mandatory);
  list("OptionalObjects", optional);
  os << "[ManufacturerObjects]\nSupportedObjects=0\n\n";
  auto var = [&](const OdEntry& e, std::uint16_t index, std::uint8_t sub) {
    os << "ParameterName=" << e.name << "\nObjectType=0x7\nDataType=" << hex(e.data_type, 4) << "\nAccessType="
       << access(e.access) << "\nDefaultValue=";
    const std::int64_t v = decode_le(e.value.data(), e.size, e.is_signed);
    const bool pdo_cob = sub == 1 && ((index & 0xFE00) == 0x1400 || (index & 0xFE00) == 0x1800);
    if (pdo_cob) os << "$NODEID+" << hex(static_cast<unsigned>(v) & ~0x7Fu, 8);
    else if (index == 0x1018 && sub == 4) os << "$NODEID";
    else if (e.is_signed) os << v;
    else os << hex(static_cast<unsigned>(v), 1);
    os << "\nPDOMapping=" << (e.pdo_mappable ? 1 : 0) << "\n\n";
  };
  for (std::uint16_t i : indices) {
    std::vector<std::pair<std::uint8_t, const OdEntry*>> subs;
    for (int s = 0; s < 256; ++s)
      if (const OdEntry* e = od.find(i, static_cast<std::uint8_t>(s))) subs.emplace_back(static_cast<std::uint8_t>(s), e);
    char name[16];
    std::snprintf(name, sizeof name, "%04X", i);
    if (subs.size() == 1 && subs[0].first == 0) {
      os << "[" << name << "]\n";
      var(*subs[0].second, i, 0);
      continue;
    }
    const char* title = (i & 0xFF00) == 0x1400 || (i & 0xFF00) == 0x1800 ? "PDO communication parameter"
                      : (i & 0xFF00) == 0x1600 || (i & 0xFF00) == 0x1A00 ? "PDO mapping parameter"
                      : i == 0x1018 ? "Identity object" : i == 0x608F ? "Position encoder resolution" : "Gear ratio";
    os << "[" << name << "]\nParameterName=" << title << "\nObjectType=0x9\nSubNumber=" << subs.size() << "\n\n";
    for (const auto& [s, e] : subs) {
      os << "[" << name << "sub" << std::hex << std::uppercase << int(s) << std::dec << "]\n";
      var(*e, i, s);
    }
  }
  return os.str();
}

}  // namespace deltaplc::drive_sim
