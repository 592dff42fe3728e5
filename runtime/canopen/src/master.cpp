// deltaplc::canopen — the CiA 402 master.
#include "deltaplc/canopen/master.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace deltaplc::canopen {

namespace {

constexpr ObjectRef kIn[kInputCount] = {
    {0x6041, 0, 16, false}, {0x6061, 0, 8, true},  {0x6064, 0, 32, true},
    {0x606C, 0, 32, true},  {0x6077, 0, 16, true}, {0x603F, 0, 16, false},
    {0x60FD, 0, 32, false}, {0x60B9, 0, 16, false}, {0x60BA, 0, 32, true},
};
constexpr ObjectRef kOut[kOutputCount] = {
    {0x6040, 0, 16, false}, {0x6060, 0, 8, true}, {0x6071, 0, 16, true}, {0x60B8, 0, 16, false},
};

PdoEntry entry(const ObjectRef& r) { return PdoEntry{r.index, r.sub, r.bits, r.is_signed}; }
PdoEntry in(InputObject o) { return entry(kIn[static_cast<std::size_t>(o)]); }
PdoEntry out(OutputObject o) { return entry(kOut[static_cast<std::size_t>(o)]); }

int input_slot(const PdoEntry& e) {
  for (std::size_t i = 0; i < kInputCount; ++i)
    if (kIn[i].index == e.index && kIn[i].sub == e.sub) return static_cast<int>(i);
  return -1;
}
int output_slot(const PdoEntry& e) {
  for (std::size_t i = 0; i < kOutputCount; ++i)
    if (kOut[i].index == e.index && kOut[i].sub == e.sub) return static_cast<int>(i);
  return -1;
}

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

ObjectRef object_ref(InputObject o) { return kIn[static_cast<std::size_t>(o)]; }
ObjectRef object_ref(OutputObject o) { return kOut[static_cast<std::size_t>(o)]; }

const char* to_string(NodePhase p) {
  switch (p) {
    case NodePhase::idle: return "idle";
    case NodePhase::configuring: return "configuring";
    case NodePhase::starting: return "starting";
    case NodePhase::operational: return "operational";
    case NodePhase::failed: return "failed";
  }
  return "?";
}

std::vector<PdoConfig> full_tpdos() {
  using I = InputObject;
  return {
      PdoConfig{1, true, 1, 0, {in(I::statusword), in(I::position), in(I::torque)}},
      PdoConfig{2, true, 1, 0, {in(I::velocity)}},
      PdoConfig{3, true, 254, 100, {in(I::digital_inputs), in(I::probe_status), in(I::modes_display)}},
      PdoConfig{4, true, 254, 100, {in(I::probe_position), in(I::error_code)}},
  };
}

std::vector<PdoConfig> compact_tpdos() {
  std::vector<PdoConfig> t = full_tpdos();
  t.erase(t.begin() + 1);  // TPDO2 (0x606C)
  return t;
}

std::vector<PdoConfig> default_rpdos() {
  using O = OutputObject;
  return {
      PdoConfig{1, false, 1, 0, {out(O::controlword), out(O::target_torque)}},
      PdoConfig{2, false, 254, 0, {out(O::probe_function)}},
  };
}

std::vector<SdoStep> scaling_checks() {
  return {
      SdoStep{true, 0x608F, 1, 131072, 4},  // position encoder resolution: increments
      SdoStep{true, 0x608F, 2, 1, 4},       //   per motor revolution
      SdoStep{true, 0x6091, 1, 16, 4},      // gear ratio: motor revolutions
      SdoStep{true, 0x6091, 2, 1, 4},       //   per shaft revolution
      SdoStep{true, 0x6076, 0, 2272, 4},    // motor rated torque, mN·m
  };
}

Master::Master(Transport& bus, MasterConfig config) : bus_(bus), cfg_(std::move(config)) {
  if (cfg_.tpdos.empty()) cfg_.tpdos = cfg_.derive_velocity ? compact_tpdos() : full_tpdos();
  if (cfg_.rpdos.empty()) cfg_.rpdos = default_rpdos();
  for (std::uint8_t id : cfg_.nodes) nodes_.emplace_back(bus_, id, cfg_.sdo_timeout_ns);
  out_.assign(nodes_.size(), {});
  for (const PdoConfig& p : cfg_.tpdos)
    if (p.synchronous()) sync_mask_ |= 1u << p.number;
}

std::vector<SdoStep> Master::startup_steps() const {
  std::vector<SdoStep> s;
  s.push_back({false, 0x1017, 0, cfg_.heartbeat_producer_ms, 2});
  s.push_back({false, 0x1006, 0, cfg_.announce_cycle_period ? cfg_.sync_period_ns / 1000 : 0, 4, true});  // cycle period, us
  if (cfg_.check_scaling)
    for (const SdoStep& c : scaling_checks()) s.push_back(c);
  for (int tx = 0; tx < 2; ++tx) {
    const std::vector<PdoConfig>& list = tx ? cfg_.tpdos : cfg_.rpdos;
    for (int number = 1; number <= 4; ++number) {
      const PdoConfig* p = nullptr;
      for (const PdoConfig& c : list)
        if (c.number == number) p = &c;
      PdoConfig blank;
      blank.number = number;
      blank.transmit = tx != 0;
      const std::uint16_t comm = blank.comm_index(), map = blank.map_index();
      // COB-ID as a $NODEID-relative value: the node adds its ID (written per node in run_sdo).
      const std::int64_t cob_base = (tx ? kCobTpdo : kCobRpdo)[number - 1];
      s.push_back({false, comm, 1, static_cast<std::int64_t>(kCobIdInvalid) | cob_base, 4});
      if (!p) continue;
      s.push_back({false, map, 0, 0, 1});
      for (std::size_t k = 0; k < p->entries.size(); ++k)
        s.push_back({false, map, static_cast<std::uint8_t>(k + 1), mapping_value(p->entries[k]), 4});
      s.push_back({false, map, 0, static_cast<std::int64_t>(p->entries.size()), 1});
      s.push_back({false, comm, 2, p->transmission_type, 1});
      if (tx && p->event_timer_ms) s.push_back({false, comm, 5, p->event_timer_ms, 2});
      if (!tx && p->synchronous() && cfg_.rpdo_deadline_ms) s.push_back({false, comm, 5, cfg_.rpdo_deadline_ms, 2, true});
      s.push_back({false, comm, 1, cob_base, 4});
    }
  }
  s.push_back({false, 0x6060, 0, 10, 1});  // modes of operation: cyclic synchronous torque
  for (const SdoStep& e : cfg_.extra_steps) s.push_back(e);
  return s;
}

void Master::nmt(NmtCommand c, std::uint8_t node) {
  bus_.send(make_frame(kCobNmt, {static_cast<std::uint8_t>(c), node}));
}

void Master::begin_config(Node& n, std::int64_t now) {
  n.steps = startup_steps();
  n.step = 0;
  n.st.phase = NodePhase::configuring;
  n.st.mode_confirmed = false;
  n.st.startup_error.clear();
  n.st.skipped_optional = 0;
  n.sdo.clear();
  n.started_ns = now;
  n.last_modes = 10;
  n.last_probe_fn = -1;
  nmt(NmtCommand::enter_preoperational, n.st.id);
}

void Master::start(std::int64_t now) {
  for (Node& n : nodes_) begin_config(n, now);
}

bool Master::all_operational() const {
  for (const Node& n : nodes_)
    if (n.st.phase != NodePhase::operational) return false;
  return true;
}

void Master::raise(Node& n, std::uint16_t code) {
  if (n.st.comm_fault) return;
  n.st.comm_fault = code;
  ++n.st.comm_faults_raised;
}

void Master::run_sdo(Node& n, std::int64_t now) {
  SdoClient& c = n.sdo;
  if (c.busy()) return;
  char where[96];
  if (n.st.phase == NodePhase::configuring) {
    if (c.status() == SdoStatus::aborted && n.steps[n.step].optional &&
        (c.abort_code() == sdo_abort::kNoObject || c.abort_code() == sdo_abort::kNoSubindex)) {
      ++n.st.skipped_optional;  // the drive has no such object: configured without it
      ++n.step;
      c.clear();
    } else if (c.status() == SdoStatus::aborted) {
      const SdoStep& s = n.steps[n.step];
      std::snprintf(where, sizeof where, "SDO abort 0x%08X (%s) at 0x%04X:%02X", c.abort_code(),
                    sdo_abort_text(c.abort_code()), s.index, s.sub);
      n.st.startup_error = where;
      n.st.phase = NodePhase::failed;
      raise(n, emcy::kParameter);
      c.clear();
      return;
    }
    if (c.status() == SdoStatus::done) {
      const SdoStep& s = n.steps[n.step];
      if (s.upload) {
        const std::vector<std::uint8_t>& d = c.data();
        const std::int64_t got = decode_le(d.data(), std::min<std::size_t>(d.size(), 8), false);
        if (d.size() != s.size || got != s.value) {
          std::snprintf(where, sizeof where, "0x%04X:%02X is %lld, expected %lld", s.index, s.sub,
                        static_cast<long long>(got), static_cast<long long>(s.value));
          n.st.startup_error = where;
          n.st.phase = NodePhase::failed;
          raise(n, emcy::kParameter);
          c.clear();
          return;
        }
      }
      ++n.step;
      c.clear();
    }
    if (n.step < n.steps.size()) {
      const SdoStep& s = n.steps[n.step];
      ++st_.sdo_transfers;
      std::int64_t v = s.value;
      if (!s.upload && (s.index & 0xFE00) == 0x1400 && s.sub == 1) v += n.st.id;  // PDO COB-IDs
      if (!s.upload && (s.index & 0xFE00) == 0x1800 && s.sub == 1) v += n.st.id;
      if (s.upload) c.upload(s.index, s.sub, now);
      else c.download_value(s.index, s.sub, v, s.size, now);
      return;
    }
    nmt(NmtCommand::start, n.st.id);
    n.st.phase = NodePhase::operational;
    n.started_ns = now;
    n.st.last_heartbeat_ns = now;  // the consumer starts now
    n.st.missed_cycles = 0;
    return;
  }
  if (n.st.phase != NodePhase::operational) return;
  // Mode check: 0x6061 must show 10 (CST).
  if (c.status() == SdoStatus::done && c.index() == 0x6061) {
    if (!c.data().empty() && static_cast<std::int8_t>(c.data()[0]) == 10) n.st.mode_confirmed = true;
    c.clear();
  } else if (c.status() != SdoStatus::idle) {
    c.clear();
  }
  if (!n.st.mode_confirmed) {
    if (now - n.started_ns > cfg_.mode_check_timeout_ns) raise(n, emcy::kParameter);
    else c.upload(0x6061, 0, now);
    return;
  }
  // The PLC changed the mode of operation: 0x6060 by SDO (not in the cyclic RPDO).
  const std::int64_t m = out_[static_cast<std::size_t>(&n - nodes_.data())][static_cast<std::size_t>(OutputObject::modes)];
  if (m != 0 && m != n.last_modes) {
    n.last_modes = m;
    c.download_value(0x6060, 0, m, 1, now);
  }
}

void Master::handle(const CanFrame& f, std::int64_t now) {
  if (f.err) { ++st_.error_frames; return; }
  if (f.ext || f.rtr || f.id > 0x7FF) { ++st_.unknown_cob; return; }
  const std::uint32_t fn = f.id & 0x780, id = f.id & 0x7F;
  Node* n = nullptr;
  for (Node& c : nodes_)
    if (c.st.id == id) n = &c;
  if (f.id == kCobSync) return;  // the BCM's SYNC, seen by this socket too
  if (!n) { ++st_.unknown_cob; return; }
  if (fn == kCobHeartbeat) {
    if (f.dlc != 1) { ++st_.malformed; return; }
    ++n->st.heartbeats;
    n->st.nmt = static_cast<NmtState>(f.data[0] & 0x7F);
    n->st.last_heartbeat_ns = now;
    if (f.data[0] == 0) {  // boot-up: the node reset and lost its configuration
      ++n->st.bootups;
      if (n->st.phase == NodePhase::operational) {
        raise(*n, emcy::kHeartbeat);
        n->st.phase = NodePhase::idle;
      }
    }
    return;
  }
  if (fn == kCobSdoTx) { n->sdo.on_frame(f, now); return; }
  if (fn == kCobEmcy) {
    if (f.dlc < 2) { ++st_.malformed; return; }
    n->st.last_emcy = static_cast<std::uint16_t>(f.data[0] | (f.data[1] << 8));
    ++n->st.emcy_count;
    return;
  }
  for (const PdoConfig& p : cfg_.tpdos) {
    if (f.id != p.cob_id(n->st.id)) continue;
    std::int64_t v[8];
    if (!unpack_pdo(p.entries, f, v)) { ++n->st.tpdo_malformed; ++st_.malformed; return; }
    ++n->st.tpdo_received;
    for (std::size_t k = 0; k < p.entries.size(); ++k)
      if (int s = input_slot(p.entries[k]); s >= 0) n->st.inputs[s] = v[k];
    if (cfg_.derive_velocity) {
      for (std::size_t k = 0; k < p.entries.size(); ++k) {
        if (p.entries[k].index != 0x6064) continue;
        const std::uint64_t periods = st_.syncs - n->last_pos_sync;
        if (n->have_pos && periods > 0) {
          const auto d = static_cast<std::int32_t>(static_cast<std::uint32_t>(v[k]) - static_cast<std::uint32_t>(n->last_pos));
          const double cps = static_cast<double>(d) * 1e9 / (static_cast<double>(periods) * static_cast<double>(cfg_.sync_period_ns));
          n->st.inputs[static_cast<std::size_t>(InputObject::velocity)] = static_cast<std::int64_t>(std::llround(cps));
        }
        n->last_pos = v[k];
        n->last_pos_sync = st_.syncs;
        n->have_pos = true;
      }
    }
    if (p.synchronous()) {
      n->tpdo_seen |= 1u << p.number;
      if ((n->tpdo_seen & sync_mask_) == sync_mask_) n->answered = true;
    }
    return;
  }
  ++st_.unknown_cob;
}

void Master::poll(std::int64_t now) {
  CanFrame f;
  while (bus_.receive(f)) handle(f, now);
  const TransportStats ts = bus_.stats();
  for (Node& n : nodes_) {
    n.sdo.poll(now);
    run_sdo(n, now);
    if (n.st.phase == NodePhase::operational) {
      if (ts.link_down) raise(n, emcy::kBusOff);
      if (now - n.st.last_heartbeat_ns > cfg_.heartbeat_timeout_ns) raise(n, emcy::kHeartbeat);
    }
  }
}

bool Master::wait_sync_answers(std::int64_t now, std::int64_t wall_timeout_ns) {
  if (st_.syncs == 0) return true;
  const std::uint64_t drops = bus_.stats().rx_dropped;
  std::int64_t end = -1;  // the clock is read only when a wait is needed (a system call in a VM)
  for (;;) {
    CanFrame f;
    while (bus_.receive(f)) handle(f, now);
    // A node that missed two cycles is not waited for (a dead node costs two waits, then its
    // heartbeat timeout counts in task time); the others keep pacing the master. If every node
    // missed, the master still waits for any answer: it never free-runs into a stalled simulator.
    bool all = true, any = false, awaited = false, alive = false;
    for (const Node& n : nodes_) {
      if (n.st.phase != NodePhase::operational) continue;
      alive = true;
      any = any || n.answered;
      if (n.st.missed_cycles < 2) { awaited = true; if (!n.answered) all = false; }
    }
    if (!alive || (awaited ? all : any)) return true;
    const TransportStats ts = bus_.stats();
    if (ts.link_down || ts.rx_dropped != drops) return false;  // the answers may be lost: do not wait for them
    if (end < 0) end = wall_ns() + wall_timeout_ns;
    const std::int64_t left = end - wall_ns();
    if (left <= 0) return false;
    bus_.wait(left);
  }
}

void Master::send_cycle(std::int64_t now) {
  BatchScope batch(bus_);  // RPDOs and SYNC in one burst
  const std::uint64_t drops = bus_.stats().rx_dropped;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    Node& n = nodes_[i];
    if (n.st.phase != NodePhase::operational) continue;
    if (st_.syncs > 0 && now - n.started_ns > 2 * cfg_.sync_period_ns) {
      if (n.answered) n.st.missed_cycles = 0;
      else if (++n.st.missed_cycles >= cfg_.tpdo_missing_limit) {
        raise(n, drops > drops_seen_ ? emcy::kCanOverrun
                 : n.st.tpdo_malformed > n.malformed_at_fault ? emcy::kPdoLength : emcy::kCommunication);
      }
    }
    if (n.st.missed_cycles == 0) n.malformed_at_fault = n.st.tpdo_malformed;
    n.answered = false;
    n.tpdo_seen = 0;
    for (const PdoConfig& p : cfg_.rpdos) {
      std::int64_t v[8] = {};
      for (std::size_t k = 0; k < p.entries.size() && k < 8; ++k)
        if (int s = output_slot(p.entries[k]); s >= 0) v[k] = out_[i][static_cast<std::size_t>(s)];
      if (!p.synchronous()) {  // on change (probe function), refreshed every 100 ms
        if (v[0] == n.last_probe_fn && now - n.last_async_rpdo_ns < 100'000'000) continue;
        n.last_probe_fn = v[0];
        n.last_async_rpdo_ns = now;
      }
      CanFrame f;
      f.id = p.cob_id(n.st.id);
      pack_pdo(p.entries, v, f);
      if (bus_.send(f)) ++st_.rpdos;
    }
  }
  if (drops > drops_seen_) drops_seen_ = drops;
  if (cfg_.sync_from_task) {
    CanFrame s;
    s.id = kCobSync;
    bus_.send(s);
  }
  ++st_.syncs;
}

bool Master::run_startup(std::int64_t& now, std::int64_t wall_timeout_ns) {
  start(now);
  const std::int64_t t0 = wall_ns(), now0 = now, end = t0 + wall_timeout_ns;
  for (;;) {
    now = now0 + (wall_ns() - t0);  // before the first cycle the master's clock is the wall clock
    poll(now);
    bool done = true;
    for (const Node& n : nodes_)
      if (n.st.phase == NodePhase::configuring) done = false;
    if (done) return all_operational();
    const std::int64_t left = end - wall_ns();
    if (left <= 0) return false;
    bus_.wait(std::min<std::int64_t>(left, 5'000'000));
  }
}

bool Master::fault_reset(std::size_t i, std::int64_t now) {
  Node& n = nodes_[i];
  if (!n.st.comm_fault) return true;
  if (n.st.phase == NodePhase::idle || n.st.phase == NodePhase::failed) {
    if (now - n.st.last_heartbeat_ns <= cfg_.heartbeat_timeout_ns || n.st.phase == NodePhase::failed) begin_config(n, now);
    return false;
  }
  if (n.st.phase != NodePhase::operational) return false;
  if (bus_.stats().link_down) return false;
  if (now - n.st.last_heartbeat_ns > cfg_.heartbeat_timeout_ns) return false;
  if (n.st.missed_cycles != 0) return false;
  if (!n.st.mode_confirmed) return false;
  n.st.comm_fault = 0;
  return true;
}

}  // namespace deltaplc::canopen
