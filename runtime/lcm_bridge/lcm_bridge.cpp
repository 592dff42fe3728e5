// The LCM bridge of deltaplc-runtime — see lcm_bridge.hpp.
#include "lcm_bridge.hpp"

#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <time.h>

#include <algorithm>
#include <cctype>
#include <cstdarg>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "deltaplc/alarm_t.hpp"
#include "deltaplc/command_t.hpp"
#include "deltaplc/heartbeat_t.hpp"
#include "deltaplc/reply_t.hpp"
#include "deltaplc/status_t.hpp"
#include "deltaplc/var_reply_t.hpp"
#include "deltaplc/var_request_t.hpp"
#include "delta_application.hpp"
#include "deltaplc/runtime/runtime.hpp"
#include "deltaplc/runtime/stats.hpp"
#include "spsc_ring.hpp"

namespace deltaplc::runtime::lcm_bridge {

namespace {

using Msg = ::deltaplc::command_t;

constexpr const char* kChStatus = "DELTAPLC_STATUS";
constexpr const char* kChAlarm = "DELTAPLC_ALARM";
constexpr const char* kChCommand = "DELTAPLC_COMMAND";
constexpr const char* kChReply = "DELTAPLC_REPLY";
constexpr const char* kChHeartbeat = "DELTAPLC_HEARTBEAT";
constexpr const char* kChVarRequest = "DELTAPLC_VAR_REQUEST";
constexpr const char* kChVarReply = "DELTAPLC_VAR_REPLY";

constexpr std::int8_t kDeadmanStop = 100;  // internal: the bridge thread asks for the deadman stop
constexpr int kMaxHosts = 64;

// E_GroupState / E_RobotPhase / E_MotionError values the bridge needs (plc/README.md); the names
// come from DeltaApplication, whose static_asserts pin the enumerations.
constexpr int kStandby = 1, kErrorStop = 5;
constexpr int kPhasePlanning = 8, kPhaseAuto = 9;
constexpr int kErrWrongState = 1, kErrGroupBusy = 4, kErrNotHomed = 5;

std::int64_t mono_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}
std::int64_t wall_us() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000LL + ts.tv_nsec / 1000;
}

// A command as the motion task sees it (plain data: crosses the ring).
struct Cmd {
  std::int8_t kind = 0;
  std::int16_t host = -1;  // index in the bridge's host table, -1 = the bridge itself
  std::int64_t seq = 0;
  bool use_taught = false;
  double p1[3]{}, p2[3]{};
  double height = 0, motion_time = 0, dwell = 0;
  std::int32_t cycles = 0;
  std::int8_t jog_mode = 0, jog_axis = 0;
  double jog_velocity = 0;
  std::int8_t teach_slot = 0;
};

struct Reply {
  std::int16_t host = -1;
  std::int64_t seq = 0;
  std::int8_t kind = 0;
  bool accepted = false;
  std::int16_t error_id = 0;
  char text[120]{};
};

// One motion-task cycle, as handed to the bridge thread.
struct Snapshot {
  std::int64_t task_ns = 0, wall_us = 0;
  std::int8_t state = 0, phase = 0;
  bool power_on = false, homed = false, ready = false, estop = false, soft_estop = false;
  std::int16_t error_id = 0, cmd_error_id = 0;
  double q[3]{}, qd[3]{}, torque[3]{}, pos[3]{}, cmd_pos[3]{}, p1[3]{}, p2[3]{};
  double track = 0, plan_t = 0, plan_af = 0, height = 0;
  std::int32_t picks = 0;
  std::int64_t motion_cycles = 0;
  std::int16_t auto_owner = -1, jog_host = -1;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

// ===================================================================================== motion side
// Runs in the motion (I/O) task's thread, from DeltaApplication::on_cycle. Never blocks on the
// bridge thread: rings only. Online writes (by name) happen only when a command is applied.
class MotionSide {
 public:
  MotionSide(const VariableTable& vars, const BridgeOptions& opt) : opt_(opt), auto_vars_(vars) {
    const char* names[kBlocks] = {"Motion.Home", "Motion.MoveCmd", "Motion.JogCmd", "Motion.Stop", "Motion.Reset"};
    for (int k = 0; k < kBlocks; ++k) {
      const std::string n = names[k];
      blocks_[k].busy = &vars.at(n + ".Busy");
      blocks_[k].done = &vars.at(n + ".Done");
      blocks_[k].error = &vars.at(n + ".Error");
      blocks_[k].error_id = &vars.at(n + ".ErrorID");
      blocks_[k].aborted = vars.find(n + ".CommandAborted");
    }
    power_error_ = &vars.at("Motion.Power.Error");
    power_error_id_ = &vars.at("Motion.Power.ErrorID");
    cycle_busy_ = &vars.at("Motion.Kernel.Cycle.Busy");
    cycle_moving_ = &vars.at("Motion.Kernel.Cycle.Moving");
    for (int i = 0; i < 3; ++i) {
      const std::string idx = "[" + std::to_string(i + 1) + "]";
      q_[i] = &vars.at("G_HostStatus.Q" + idx);
      qd_[i] = &vars.at("Motion.Group.Qd" + idx);
      const char* xyz[] = {".X", ".Y", ".Z"};
      p1_[i] = &vars.at(std::string("G_HostCmd.P1") + xyz[i]);
      p2_[i] = &vars.at(std::string("G_HostCmd.P2") + xyz[i]);
    }
    height_ = &vars.at("G_HostCmd.Height");
    for (int k = 0; k < kBlocks; ++k) exec_[k] = &vars.at(kExec[k]);
    power_cmd_ = &vars.at("G_HostCmd.Power");
    jog_mode_ = &vars.at("G_HostCmd.JogMode");
    jog_axis_ = &vars.at("G_HostCmd.JogAxis");
    jog_velocity_ = &vars.at("G_HostCmd.JogVelocity");
  }

  SpscRing<Cmd, 256> commands;      // bridge thread -> motion task
  SpscRing<Reply, 256> replies;     // motion task -> bridge thread
  SpscRing<Snapshot, 1024> snapshots;  // motion task -> bridge thread (1 s at 1 kHz)

  // Every command kind, in one table: its name and its handler. Motion: from a host, applied here;
  // Bridge: from a host, answered by the bridge thread itself (alarm acknowledge); Internal: from
  // the bridge thread only (the deadman). A kind not in the table is refused.
  enum class Where : std::uint8_t { Motion, Bridge, Internal };
  using Handler = void (MotionSide::*)(const Cmd&, const cli::GroupStatus&, OnlineAccess&);
  struct CommandSpec {
    std::int8_t kind;
    const char* name;
    Where where;
    Handler apply;
  };
  static const CommandSpec* command(int kind) noexcept;

  // What the hook costs the motion task's thread per cycle (after its exec time is taken; read by
  // the bridge thread only after the hook is removed).
  LatencyHistogram hook_ns;

  void cycle(cli::DeltaApplication& app, OnlineAccess& online, std::int64_t t) {
    const std::int64_t t0 = mono_ns();
    run_cycle(app, online, t);
    hook_ns.record(mono_ns() - t0);
  }

 private:
  void run_cycle(cli::DeltaApplication& app, OnlineAccess& online, std::int64_t t) {
    now_ = t;
    const cli::GroupStatus& st = app.status();
    const cli::HostStep step = app.host_step();
    const bool shutting_down =
        step == cli::HostStep::Stopping || step == cli::HostStep::PoweringOff || step == cli::HostStep::Off;
    Cmd c;
    for (int n = 0; n < 16 && commands.pop(c); ++n) {
      if (shutting_down && c.host >= 0) {
        reply(c, false, kErrWrongState, "the runtime is shutting down (controlled stop)");
        continue;
      }
      try {
        apply(c, st, online);
      } catch (const std::exception& e) {  // a name or value the PLC's table refuses
        reply(c, false, 0, e.what());
      }
    }
    track_blocks(st);
    track_power(st);
    if (deadman_pending_) deadman(st);
    if (jog_active() && !jog_released_ && t - jog_refresh_ns_ > static_cast<std::int64_t>(opt_.jog_hold_ms) * 1000000) {
      put(exec_[kJog], false);  // hold-to-run: no refresh, the jog ends
      jog_released_ = true;
    }
    push_snapshot(st, t);
  }

  enum { kHome, kMove, kJog, kStop, kReset, kBlocks };
  struct Block {
    const Variable *busy = nullptr, *done = nullptr, *error = nullptr, *error_id = nullptr, *aborted = nullptr;
  };
  struct Slot {
    bool active = false, replied = false, busy_seen = false;
    Cmd cmd;
    int age = 0, delay = 0;
  };
  static constexpr const char* kExec[kBlocks] = {"G_HostCmd.Home", "G_HostCmd.Auto", "G_HostCmd.Jog", "G_HostCmd.Stop",
                                                "G_HostCmd.Reset"};
  static constexpr const char* kBlockName[kBlocks] = {"FB_GroupHome", "FB_MovePickPlace", "FB_Jog", "FB_GroupStop",
                                                     "FB_GroupReset"};

  void reply(const Cmd& c, bool ok, int error_id, const char* fmt, ...) __attribute__((format(printf, 5, 6))) {
    if (c.host < 0) return;  // the bridge's own commands (deadman) are not answered
    Reply r;
    r.host = c.host;
    r.seq = c.seq;
    r.kind = c.kind;
    r.accepted = ok;
    r.error_id = static_cast<std::int16_t>(error_id);
    va_list ap;
    va_start(ap, fmt);
    std::vsnprintf(r.text, sizeof r.text, fmt, ap);
    va_end(ap);
    replies.push(r);  // a full ring drops (counted): the host sees no reply and times out
  }

  bool jog_active() const { return slots_[kJog].active; }

  // G_HostCmd as the motion side writes it: variables resolved once, stored at once. This runs in
  // the I/O task's thread between two cycles, where the runtime applies queued online writes
  // itself: a store is the same as OnlineAccess::write without its lock and its lookup by name (no
  // allocation on the motion task's thread). The e-stop force still goes through OnlineAccess.
  static void put_bits(const Variable* v, std::uint64_t bits) { v->store(Value::from_bits(v->code, bits)); }
  template <class T>
  static void put(const Variable* v, T x) {
    std::uint64_t bits = 0;
    if constexpr (std::is_same<T, bool>::value) bits = x ? 1 : 0;
    else std::memcpy(&bits, &x, sizeof x);
    put_bits(v, bits);
  }

  // A command followed by one of the slots: a later command for a busy block is refused, a later
  // power or e-stop command supersedes an unanswered earlier one.
  void take(Slot& s, const Cmd& c, const char* superseded) {
    if (s.active && !s.replied) reply(s.cmd, false, 0, "superseded by a later %s", superseded);
    s = Slot{};
    s.active = true;
    s.cmd = c;
  }

  void start_block(int k, const Cmd& c, int delay = 0) {
    Slot& s = slots_[k];
    if (s.active) {
      reply(c, false, kErrGroupBusy, "the previous %s command is still running", command(s.cmd.kind)->name);
      return;
    }
    take(s, c, "");
    s.delay = delay;
    if (delay == 0) put(exec_[k], true);  // rising edge: the block latches and validates
  }

  void apply(const Cmd& c, const cli::GroupStatus& st, OnlineAccess& online) {
    const CommandSpec* spec = command(c.kind);
    if (!spec || spec->where == Where::Bridge) reply(c, false, 0, "unknown command kind %d", c.kind);
    else (this->*spec->apply)(c, st, online);
  }

  // ---- one handler per command kind (the table: MotionSide::command)
  void on_power(const Cmd& c, const cli::GroupStatus&, OnlineAccess&) {
    const bool on = c.kind == Msg::POWER_ON;
    if (!on) {
      put(exec_[kMove], false);
      put(exec_[kHome], false);
      put(exec_[kJog], false);
    }
    put(power_cmd_, on);  // FB_GroupPower.Enable (level)
    take(power_, c, "power command");
  }
  void on_home(const Cmd& c, const cli::GroupStatus&, OnlineAccess&) { start_block(kHome, c); }
  void on_auto(const Cmd& c, const cli::GroupStatus&, OnlineAccess&) {
    if (slots_[kMove].active) {
      reply(c, false, kErrGroupBusy, "auto is already running");
      return;
    }
    auto_vars_.write(c.use_taught ? nullptr : c.p1, c.use_taught ? nullptr : c.p2, c.height, c.motion_time, c.dwell,
                     c.cycles);
    start_block(kMove, c);  // parameters and the edge in the same cycle
  }
  void on_stop(const Cmd& c, const cli::GroupStatus&, OnlineAccess&) {
    put(exec_[kJog], false);
    start_block(kStop, c);
  }
  void on_reset(const Cmd& c, const cli::GroupStatus&, OnlineAccess& online) {
    int delay = 0;
    if (soft_estop_) {  // releasing the software e-stop: the PLC must see the circuit closed first
      online.release("G_EStopOk");
      soft_estop_ = false;
      delay = 5;
    }
    start_block(kReset, c, delay);
  }
  void on_estop(const Cmd& c, const cli::GroupStatus&, OnlineAccess& online) {
    online.force_value<bool>("G_EStopOk", false);  // the e-stop input as a pressed button: the PLC's supervision
    soft_estop_ = true;
    take(estop_, c, "e-stop");
  }
  void on_jog(const Cmd& c, const cli::GroupStatus&, OnlineAccess&) {
    if (slots_[kJog].active && !jog_released_) {
      jog_refresh_ns_ = now_;  // hold-to-run: the host repeats the jog while the button is held
      reply(c, true, 0, "jog held");
      return;
    }
    if (slots_[kJog].active) {
      reply(c, false, kErrGroupBusy, "the previous jog is still ramping down");
      return;
    }
    put_bits(jog_mode_, c.jog_mode == Msg::JOG_CARTESIAN ? 1 : 0);  // E_JogMode: JogJoint, JogCartesian
    put(jog_axis_, static_cast<iec::INT>(c.jog_axis));
    put(jog_velocity_, c.jog_velocity);
    jog_refresh_ns_ = now_;
    jog_released_ = false;
    start_block(kJog, c);
  }
  void on_jog_stop(const Cmd& c, const cli::GroupStatus&, OnlineAccess&) {
    put(exec_[kJog], false);
    jog_released_ = true;
    reply(c, true, 0, slots_[kJog].active ? "jog released" : "no jog was held");
  }
  void on_teach(const Cmd& c, const cli::GroupStatus& st, OnlineAccess&) {
    if (c.teach_slot != 1 && c.teach_slot != 2) {
      reply(c, false, 0, "teach: slot must be 1 (P1) or 2 (P2)");
      return;
    }
    if (!st.homed) {
      reply(c, false, kErrNotHomed, "teach needs a homed robot (the measured position is unknown)");
      return;
    }
    for (int i = 0; i < 3; ++i) put(c.teach_slot == 1 ? p1_[i] : p2_[i], st.pos[i]);
    reply(c, true, 0, "P%d = [%.4f, %.4f, %.4f] m", c.teach_slot, st.pos[0], st.pos[1], st.pos[2]);
  }
  void on_deadman(const Cmd&, const cli::GroupStatus&, OnlineAccess&) {
    deadman_pending_ = true;
    deadman_age_ = 0;
  }

  void track_blocks(const cli::GroupStatus& st) {
    for (int k = 0; k < kBlocks; ++k) {
      Slot& s = slots_[k];
      if (!s.active) continue;
      if (s.delay > 0) {
        if (--s.delay == 0) put(exec_[k], true);
        continue;
      }
      if (s.age++ == 0) continue;  // the write reaches the program at the next cycle
      const Block& b = blocks_[k];
      const bool busy = b.busy->load().as_bool(), done = b.done->load().as_bool();
      const bool err = b.error->load().as_bool(), ab = b.aborted && b.aborted->load().as_bool();
      s.busy_seen = s.busy_seen || busy;
      const int eid = static_cast<int>(b.error_id->load().as_int());
      const bool timeout = !s.busy_seen && !done && !err && !ab && s.age > 2000;
      if (!s.replied) {
        if (busy || done) reply(s.cmd, true, 0, "%s %s", kBlockName[k], done ? "done" : "busy");
        else if (err) reply(s.cmd, false, eid, "refused by %s: %s", kBlockName[k], cli::DeltaApplication::error_name(eid));
        else if (ab) reply(s.cmd, false, 0, "%s: CommandAborted", kBlockName[k]);
        else if (timeout) reply(s.cmd, false, 0, "no answer from %s within 2 s", kBlockName[k]);
        s.replied = busy || done || err || ab || timeout;
        if (k == kMove && (busy || done)) auto_owner_ = s.cmd.host;
      }
      if (done || err || ab || timeout) {
        if (k != kJog || !jog_released_) put(exec_[k], false);
        if (k == kJog) jog_released_ = true;
        if (k == kMove) auto_owner_ = -1;
        s.active = false;
      }
    }
    if (estop_.active && estop_.age++ > 0) {
      if (st.estop) reply(estop_.cmd, true, 0, "e-stop seen by the PLC");
      else if (estop_.age > 100) reply(estop_.cmd, false, 0, "the PLC did not report the e-stop within 100 ms");
      if (st.estop || estop_.age > 100) estop_.active = false;
    }
  }

  void track_power(const cli::GroupStatus& st) {
    if (!power_.active || power_.age++ == 0) return;
    const bool on = power_.cmd.kind == Msg::POWER_ON;
    if (on) {
      if (st.power_on && st.state == kStandby) reply(power_.cmd, true, 0, "drives enabled");
      else if (st.state == kErrorStop)
        reply(power_.cmd, false, st.error_id, "group in GroupErrorStop (%s): reset first",
              cli::DeltaApplication::error_name(st.error_id));
      else if (power_error_->load().as_bool()) {
        const int e = static_cast<int>(power_error_id_->load().as_int());
        reply(power_.cmd, false, e, "refused by FB_GroupPower: %s", cli::DeltaApplication::error_name(e));
      } else if (power_.age > 5000) reply(power_.cmd, false, 0, "drives not enabled within 5 s");
      else return;
    } else {
      if (!st.power_on) reply(power_.cmd, true, 0, "drives disabled");
      else if (power_.age > 3000) reply(power_.cmd, false, 0, "drives still enabled after 3 s");
      else return;
    }
    power_.active = false;
  }

  // Deadman: a controlled stop at the end of the current stroke, i.e. once FB_PickPlaceCycle dwells
  // at P1 or P2 (Busy, not Moving); at once while planning; at the latest after 10 s.
  void deadman(const cli::GroupStatus& st) {
    ++deadman_age_;
    const bool in_auto = st.phase == kPhaseAuto;
    const bool at_end = in_auto && cycle_busy_->load().as_bool() && !cycle_moving_->load().as_bool();
    if (!slots_[kMove].active && st.phase != kPhaseAuto && st.phase != kPhasePlanning) {
      deadman_pending_ = false;  // auto already over
      return;
    }
    if (at_end || st.phase == kPhasePlanning || deadman_age_ > 10000) {
      Cmd c;
      c.kind = Msg::STOP;
      c.host = -1;
      if (!slots_[kStop].active) start_block(kStop, c);
      deadman_pending_ = false;
    }
  }

  void push_snapshot(const cli::GroupStatus& st, std::int64_t t) {
    Snapshot s;
    s.task_ns = t;
    s.wall_us = wall_us();
    s.state = static_cast<std::int8_t>(st.state);
    s.phase = static_cast<std::int8_t>(st.phase);
    s.power_on = st.power_on;
    s.homed = st.homed;
    s.ready = st.ready;
    s.estop = st.estop;
    s.soft_estop = soft_estop_;
    s.error_id = static_cast<std::int16_t>(st.error_id);
    s.cmd_error_id = static_cast<std::int16_t>(st.cmd_error_id);
    double e2 = 0;
    for (int i = 0; i < 3; ++i) {
      s.q[i] = q_[i]->load().as_real();
      s.qd[i] = qd_[i]->load().as_real();
      s.torque[i] = st.torque[i] / cli::DeltaApplication::kRatedTorque * 100.0;
      s.pos[i] = st.pos[i];
      s.cmd_pos[i] = st.cmd_pos[i];
      s.p1[i] = p1_[i]->load().as_real();
      s.p2[i] = p2_[i]->load().as_real();
      e2 += (st.cmd_pos[i] - st.pos[i]) * (st.cmd_pos[i] - st.pos[i]);
    }
    s.track = st.ready ? std::sqrt(e2) : 0.0;
    s.height = height_->load().as_real();
    s.picks = st.cycles_done;
    s.plan_t = st.plan_t;
    s.plan_af = st.plan_af;
    s.motion_cycles = st.motion_cycles;
    s.auto_owner = auto_owner_;
    s.jog_host = slots_[kJog].active ? slots_[kJog].cmd.host : -1;
    snapshots.push(s);
  }

  const BridgeOptions& opt_;
  Block blocks_[kBlocks];
  const Variable *power_error_ = nullptr, *power_error_id_ = nullptr, *height_ = nullptr;
  const Variable *cycle_busy_ = nullptr, *cycle_moving_ = nullptr;
  const Variable *q_[3]{}, *qd_[3]{}, *p1_[3]{}, *p2_[3]{};
  const Variable *exec_[kBlocks]{}, *power_cmd_ = nullptr, *jog_mode_ = nullptr, *jog_axis_ = nullptr,
                 *jog_velocity_ = nullptr;
  cli::AutoRequestVars auto_vars_;
  Slot slots_[kBlocks];
  Slot power_, estop_;
  bool soft_estop_ = false, jog_released_ = true, deadman_pending_ = false;
  std::int64_t jog_refresh_ns_ = 0, now_ = 0;
  int deadman_age_ = 0;
  std::int16_t auto_owner_ = -1;
};

const MotionSide::CommandSpec* MotionSide::command(int kind) noexcept {
  static constexpr CommandSpec kCommands[] = {
      {Msg::POWER_ON, "power on", Where::Motion, &MotionSide::on_power},
      {Msg::POWER_OFF, "power off", Where::Motion, &MotionSide::on_power},
      {Msg::HOME, "home", Where::Motion, &MotionSide::on_home},
      {Msg::AUTO, "auto", Where::Motion, &MotionSide::on_auto},
      {Msg::STOP, "stop", Where::Motion, &MotionSide::on_stop},
      {Msg::ESTOP, "e-stop", Where::Motion, &MotionSide::on_estop},
      {Msg::RESET, "reset", Where::Motion, &MotionSide::on_reset},
      {Msg::JOG, "jog", Where::Motion, &MotionSide::on_jog},
      {Msg::JOG_STOP, "jog stop", Where::Motion, &MotionSide::on_jog_stop},
      {Msg::TEACH, "teach", Where::Motion, &MotionSide::on_teach},
      {Msg::ACK_ALARM, "acknowledge", Where::Bridge, nullptr},
      {kDeadmanStop, "deadman stop", Where::Internal, &MotionSide::on_deadman},
  };
  for (const CommandSpec& c : kCommands)
    if (c.kind == kind) return &c;
  return nullptr;
}

// ===================================================================================== bridge thread
// With --cpu N the motion task owns CPU N: the bridge thread (LCM, JSON-free but allocating) runs on
// the others, as the runtime's watchdog thread does. Nothing to do without pinning or on one CPU.
void keep_off_cpu(int cpu) {
  cpu_set_t set;
  if (cpu < 0 || sched_getaffinity(0, sizeof set, &set) != 0 || !CPU_ISSET(cpu, &set) || CPU_COUNT(&set) < 2) return;
  CPU_CLR(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

struct Bridge::Impl {
  Impl(cli::DeltaApplication& a, Runtime& r, BridgeOptions o)
      : app(a), rt(r), opt(std::move(o)), motion(r.variables(), opt) {
    if (opt.url.empty()) {
      const char* env = std::getenv("LCM_DEFAULT_URL");
      opt.url = env && *env ? env : kDefaultUrl;
    }
    lcm = std::make_unique<lcm::LCM>(opt.url);
    if (!lcm->good()) throw std::runtime_error("cannot open the LCM provider '" + opt.url + "'");
    // LCM's default queue per subscription (30 messages) drops silently: room for a flood, which the
    // bridge's own checks then count (rx_flood) instead.
    lcm->subscribe(kChCommand, &Impl::on_command, this)->setQueueCapacity(1000);
    lcm->subscribe(kChHeartbeat, &Impl::on_heartbeat, this)->setQueueCapacity(1000);
    lcm->subscribe(kChVarRequest, &Impl::on_var_request, this)->setQueueCapacity(200);
    period_ns = 1000000000LL / opt.status_rate_hz;
  }

  cli::DeltaApplication& app;
  Runtime& rt;
  BridgeOptions opt;
  MotionSide motion;
  BridgeCounters counters;
  std::unique_ptr<lcm::LCM> lcm;
  std::thread thread;
  std::atomic<bool> running{false};
  bool started = false;

  struct Host {
    std::string name;
    std::int64_t last_seq = 0;
    std::int64_t last_heartbeat_ns = 0;
    double tokens = 0;
    std::int64_t refill_ns = 0;
  };
  std::vector<Host> hosts;

  struct Alarm {
    std::int16_t error_id;
    std::string text;
    bool acked = false, active = true;
  };
  std::map<std::int32_t, Alarm> alarms;

  Snapshot last{};
  bool have_last = false;
  std::int64_t period_ns = 20000000, next_status_ns = 0, seq = 0;
  std::vector<::deltaplc::task_stats_t> tasks;
  std::int64_t next_slow_ns = 0;
  std::int16_t deadman_for = -1;  // the auto owner the deadman already fired for
  std::uint32_t forwarded_beat = 0;
  std::int64_t last_forward_ns = 0;
  bool fault_alarm = false;

  // ---- input checks: size, fingerprint + exact length, host, sequence number, rate
  template <class M>
  bool decode(const lcm::ReceiveBuffer* rb, M& m) {
    if (rb->data_size > opt.max_message_bytes) {
      ++counters.rx_malformed;
      return false;
    }
    const int n = m.decode(rb->data, 0, static_cast<int>(rb->data_size));
    if (n < 0 || static_cast<std::uint32_t>(n) != rb->data_size) {  // truncated, wrong fingerprint, trailing bytes
      ++counters.rx_malformed;
      return false;
    }
    return true;
  }
  int host_index(const std::string& name) {
    if (name.empty() || name.size() > 64) return -2;
    for (std::size_t i = 0; i < hosts.size(); ++i)
      if (hosts[i].name == name) return static_cast<int>(i);
    if (static_cast<int>(hosts.size()) >= kMaxHosts) return -1;
    Host h;
    h.name = name;
    h.last_heartbeat_ns = mono_ns();  // the deadman counts from the first contact
    h.tokens = opt.commands_per_s;
    h.refill_ns = h.last_heartbeat_ns;
    hosts.push_back(h);
    return static_cast<int>(hosts.size() - 1);
  }
  // Host index for a sequenced request, or -1 (dropped and counted).
  int admit(const std::string& host, std::int64_t s) {
    const int h = host_index(host);
    if (h == -2) {
      ++counters.rx_malformed;
      return -1;
    }
    if (h < 0) {
      ++counters.rx_flood;
      return -1;
    }
    Host& H = hosts[static_cast<std::size_t>(h)];
    if (s <= H.last_seq) {
      ++counters.rx_replayed;
      return -1;
    }
    const std::int64_t now = mono_ns();
    H.tokens = std::min(opt.commands_per_s, H.tokens + static_cast<double>(now - H.refill_ns) * 1e-9 * opt.commands_per_s);
    H.refill_ns = now;
    if (H.tokens < 1.0) {
      ++counters.rx_flood;
      return -1;
    }
    H.tokens -= 1.0;
    H.last_seq = s;
    return h;
  }

  void publish_reply(const std::string& host, std::int64_t s, std::int8_t kind, bool ok, int eid, const std::string& text) {
    ::deltaplc::reply_t r;
    r.utime = wall_us();
    r.host = host;
    r.seq = s;
    r.kind = kind;
    r.accepted = ok;
    r.error_id = static_cast<std::int16_t>(eid);
    r.error_name = cli::DeltaApplication::error_name(eid);
    r.text = text;
    lcm->publish(kChReply, &r);
    ++counters.replies_published;
  }

  void on_command(const lcm::ReceiveBuffer* rb, const std::string&) {
    ::deltaplc::command_t m;
    if (!decode(rb, m)) return;
    const int h = admit(m.host, m.seq);
    if (h < 0) return;
    ++counters.rx_commands;
    const MotionSide::CommandSpec* spec = MotionSide::command(m.kind);
    if (!spec || spec->where == MotionSide::Where::Internal) {
      publish_reply(m.host, m.seq, m.kind, false, 0, "unknown command kind " + std::to_string(m.kind));
      return;
    }
    // Hold-to-run needs a live host: a jog (or its refresh) from a host whose heartbeat has been
    // missing longer than the deadman time is refused, so the jog ends 300 ms later.
    if (m.kind == Msg::JOG &&
        mono_ns() - hosts[static_cast<std::size_t>(h)].last_heartbeat_ns > static_cast<std::int64_t>(opt.deadman_ms) * 1000000) {
      publish_reply(m.host, m.seq, m.kind, false, 0,
                    "jog refused: no heartbeat from this host for > " + std::to_string(opt.deadman_ms) + " ms");
      return;
    }
    if (spec->where == MotionSide::Where::Bridge) {  // alarm acknowledge
      auto it = alarms.find(m.alarm_id);
      if (it == alarms.end()) {
        publish_reply(m.host, m.seq, m.kind, false, 0, "no alarm " + std::to_string(m.alarm_id));
        return;
      }
      it->second.acked = true;
      publish_alarm(m.alarm_id, ::deltaplc::alarm_t::ACKNOWLEDGED, it->second, m.user.empty() ? m.host : m.user);
      if (!it->second.active) alarms.erase(it);
      publish_reply(m.host, m.seq, m.kind, true, 0, "alarm acknowledged");
      return;
    }
    Cmd c;
    c.kind = m.kind;
    c.host = static_cast<std::int16_t>(h);
    c.seq = m.seq;
    c.use_taught = m.use_taught;
    for (int i = 0; i < 3; ++i) {
      c.p1[i] = m.p1[i];
      c.p2[i] = m.p2[i];
    }
    c.height = m.height;
    c.motion_time = m.motion_time;
    c.dwell = m.dwell;
    c.cycles = m.cycles;
    c.jog_mode = m.jog_mode;
    c.jog_axis = m.jog_axis;
    c.jog_velocity = m.jog_velocity;
    c.teach_slot = m.teach_slot;
    if (!motion.commands.push(c)) {
      ++counters.commands_dropped;
      publish_reply(m.host, m.seq, m.kind, false, 0, "command queue full");
    }
  }

  void on_heartbeat(const lcm::ReceiveBuffer* rb, const std::string&) {
    ::deltaplc::heartbeat_t m;
    if (!decode(rb, m)) return;
    const int h = host_index(m.host);
    if (h < 0) {
      ++counters.rx_malformed;
      return;
    }
    const std::int64_t now = mono_ns();
    hosts[static_cast<std::size_t>(h)].last_heartbeat_ns = now;
    ++counters.rx_heartbeats;
    forward_heartbeat(h, now);
  }

  // The PLC's own host supervision (G_HostCmd.Heartbeat -> G_HostAlive, the jog's dead-man) sees
  // the heartbeat of the host that holds the jog, else of the host that owns auto, else of any
  // host — at most every 50 ms. Written from this thread: nothing of it on the motion task's.
  void forward_heartbeat(int h, std::int64_t now) {
    const std::int16_t holder = !have_last ? -1 : last.jog_host >= 0 ? last.jog_host : last.auto_owner;
    if ((holder >= 0 && holder != h) || now - last_forward_ns < 50'000'000) return;
    try {
      rt.online().set<iec::UDINT>("G_HostCmd.Heartbeat", ++forwarded_beat);
      last_forward_ns = now;
      ++counters.heartbeats_forwarded;
    } catch (const std::exception&) {  // the write queue is full: the next heartbeat tries again
    }
  }

  void on_var_request(const lcm::ReceiveBuffer* rb, const std::string&) {
    ::deltaplc::var_request_t m;
    if (!decode(rb, m)) return;
    if (m.n > 200) {
      ++counters.rx_malformed;
      return;
    }
    if (admit(m.host, m.seq) < 0) return;
    ++counters.rx_var_requests;
    ::deltaplc::var_reply_t r;
    r.utime = wall_us();
    r.host = m.host;
    r.seq = m.seq;
    r.op = m.op;
    r.ok = true;
    r.total = 0;
    OnlineAccess& online = rt.online();
    auto add = [&r, &online](const Variable& v) {
      r.names.push_back(v.name);
      r.types.push_back(v.iec_type);
      r.values.push_back(v.load().to_string());
      r.forced.push_back(online.is_forced(v.name));
    };
    try {
      switch (m.op) {
        case ::deltaplc::var_request_t::LIST: {
          const std::string f = lower(m.filter);
          const int limit = std::clamp(m.limit, 1, 500);
          for (const Variable& v : rt.variables()) {
            if (!f.empty() && lower(v.name).find(f) == std::string::npos) continue;
            if (r.total >= m.offset && r.total < m.offset + limit) add(v);
            ++r.total;
          }
          break;
        }
        case ::deltaplc::var_request_t::READ:
          for (const std::string& n : m.names) add(rt.variables().at(n));
          break;
        case ::deltaplc::var_request_t::WRITE:
        case ::deltaplc::var_request_t::FORCE:
          for (int i = 0; i < m.n; ++i) {
            const std::string& n = m.names[static_cast<std::size_t>(i)];
            const std::string& v = m.values[static_cast<std::size_t>(i)];
            if (m.op == ::deltaplc::var_request_t::WRITE) online.write(n, v);
            else online.force(n, v);
            add(rt.variables().at(n));
          }
          break;
        case ::deltaplc::var_request_t::UNFORCE:
          for (const std::string& n : m.names) {
            online.release(n);
            add(rt.variables().at(n));
          }
          break;
        default: throw std::invalid_argument("unknown variable operation " + std::to_string(m.op));
      }
    } catch (const std::exception& e) {  // unknown name (with a suggestion), bad value: nothing changed
      r.ok = false;
      r.error = e.what();
    }
    r.n = static_cast<std::int32_t>(r.names.size());
    lcm->publish(kChVarReply, &r);
  }

  // ---- output
  void publish_alarm(std::int32_t id, std::int8_t event, const Alarm& a, const std::string& by = "") {
    ::deltaplc::alarm_t m;
    m.utime = wall_us();
    m.task_time_ns = have_last ? last.task_ns : 0;
    m.id = id;
    m.event = event;
    m.error_id = a.error_id;
    m.text = a.text;
    m.by = by;
    lcm->publish(kChAlarm, &m);
    ++counters.alarms_published;
  }
  void raise(std::int32_t id, std::int16_t eid, const std::string& text) {
    Alarm a{eid, text};
    alarms[id] = a;
    publish_alarm(id, ::deltaplc::alarm_t::RAISED, a);
  }
  void clear(std::int32_t id) {
    auto it = alarms.find(id);
    if (it == alarms.end() || !it->second.active) return;
    it->second.active = false;
    publish_alarm(id, ::deltaplc::alarm_t::CLEARED, it->second);
    if (it->second.acked) alarms.erase(it);
  }

  void publish_status(const Snapshot& s, bool on_change) {
    ::deltaplc::status_t m;
    m.utime = wall_us();
    m.seq = ++seq;
    m.task_time_ns = s.task_ns;
    m.sampled_utime = s.wall_us;
    m.on_change = on_change;
    m.group_state = s.state;
    m.group_state_name = cli::DeltaApplication::state_name(s.state);
    m.phase = s.phase;
    m.phase_name = cli::DeltaApplication::phase_name(s.phase);
    m.power_on = s.power_on;
    m.homed = s.homed;
    m.ready = s.ready;
    m.estop = s.estop;
    m.soft_estop = s.soft_estop;
    m.error_id = s.error_id;
    m.error_name = cli::DeltaApplication::error_name(s.error_id);
    m.cmd_error_id = s.cmd_error_id;
    m.cmd_error_name = cli::DeltaApplication::error_name(s.cmd_error_id);
    for (int i = 0; i < 3; ++i) {
      m.q[i] = s.q[i];
      m.qd[i] = s.qd[i];
      m.torque_pct[i] = s.torque[i];
      m.pos[i] = s.pos[i];
      m.cmd_pos[i] = s.cmd_pos[i];
      m.p1[i] = s.p1[i];
      m.p2[i] = s.p2[i];
    }
    m.tracking_error_m = s.track;
    m.picks = s.picks;
    m.stroke_time_s = s.plan_t;
    m.plan_af = s.plan_af;
    m.motion_cycles = s.motion_cycles;
    m.height = s.height;
    m.auto_owner = s.auto_owner >= 0 && static_cast<std::size_t>(s.auto_owner) < hosts.size()
                       ? hosts[static_cast<std::size_t>(s.auto_owner)].name
                       : "";
    m.deadman_ms = opt.deadman_ms;
    m.status_rate_hz = opt.status_rate_hz;
    m.tasks = tasks;
    m.ntasks = static_cast<std::int8_t>(m.tasks.size());
    m.rx_commands = static_cast<std::int64_t>(counters.rx_commands.load());
    m.rx_malformed = static_cast<std::int64_t>(counters.rx_malformed.load());
    m.rx_replayed = static_cast<std::int64_t>(counters.rx_replayed.load());
    m.rx_flood = static_cast<std::int64_t>(counters.rx_flood.load());
    m.snapshots_dropped = static_cast<std::int64_t>(motion.snapshots.dropped());
    counters.snapshots_dropped = motion.snapshots.dropped();
    lcm->publish(kChStatus, &m);
    ++counters.status_published;
  }

  void process(const Snapshot& s) {
    const bool changed = !have_last || s.state != last.state || s.phase != last.phase || s.estop != last.estop ||
                         s.error_id != last.error_id || s.cmd_error_id != last.cmd_error_id ||
                         s.power_on != last.power_on || s.homed != last.homed || s.ready != last.ready ||
                         s.soft_estop != last.soft_estop || s.auto_owner != last.auto_owner;
    const bool due = s.task_ns >= next_status_ns;
    // alarms from the PLC's state
    if (have_last && s.error_id != last.error_id && last.error_id != 0) clear(1000 + last.error_id);
    if ((!have_last || s.error_id != last.error_id) && s.error_id != 0)
      raise(1000 + s.error_id, s.error_id,
            std::string("GroupErrorStop: ") + cli::DeltaApplication::error_name(s.error_id));
    if (s.estop && (!have_last || !last.estop))
      raise(2000, 21, s.soft_estop ? "e-stop (software, from a host)" : "e-stop circuit open");
    if (!s.estop && have_last && last.estop) clear(2000);
    if (s.auto_owner >= 0 && (!have_last || last.auto_owner != s.auto_owner)) {
      clear(4000);
      deadman_for = -1;
    }
    last = s;
    have_last = true;
    if (changed || due) publish_status(s, changed && !due);
    if (due) next_status_ns = s.task_ns - s.task_ns % period_ns + period_ns;
  }

  void slow_work() {  // every 100 ms: task statistics, runtime fault, deadman
    tasks.clear();
    for (std::size_t i = 0; i < rt.task_count(); ++i) {
      const TaskStatistics st = rt.statistics(i);
      ::deltaplc::task_stats_t t;
      t.name = rt.task(i).name;
      t.interval_ns = rt.period_ns(i);
      t.cycles = static_cast<std::int64_t>(st.cycles);
      t.overruns = static_cast<std::int64_t>(st.overruns);
      t.exec_p50_ns = st.exec.percentile(50);
      t.exec_p99_ns = st.exec.percentile(99);
      t.exec_max_ns = st.exec.max();
      t.jitter_p99_ns = st.jitter.percentile(99);
      t.jitter_max_ns = st.jitter.max();
      tasks.push_back(t);
    }
    if (rt.faulted() && !fault_alarm) {
      fault_alarm = true;
      raise(3000, 0, "runtime fault: outputs in the safe state, programs stopped");
    }
    const std::int16_t owner = have_last ? last.auto_owner : -1;
    if (owner >= 0 && owner != deadman_for && static_cast<std::size_t>(owner) < hosts.size()) {
      const Host& h = hosts[static_cast<std::size_t>(owner)];
      if (mono_ns() - h.last_heartbeat_ns > static_cast<std::int64_t>(opt.deadman_ms) * 1000000) {
        Cmd c;
        c.kind = kDeadmanStop;
        c.host = -1;
        if (motion.commands.push(c)) {
          deadman_for = owner;
          raise(4000, 0, "deadman: heartbeat of host '" + h.name + "' missing for > " + std::to_string(opt.deadman_ms) +
                             " ms: controlled stop at the end of the stroke");
        }
      }
    }
  }

  void drain() {
    Snapshot s;
    while (motion.snapshots.pop(s)) process(s);
    Reply r;
    while (motion.replies.pop(r))
      if (r.host >= 0 && static_cast<std::size_t>(r.host) < hosts.size())
        publish_reply(hosts[static_cast<std::size_t>(r.host)].name, r.seq, r.kind, r.accepted, r.error_id, r.text);
  }

  void run() {
    // SIGINT/SIGTERM belong to the front end's thread (it turns them into a controlled stop)
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    keep_off_cpu(rt.options().cpu);
    pollfd pfd{lcm->getFileno(), POLLIN, 0};
    while (running.load(std::memory_order_relaxed)) {
      const int rc = ::poll(&pfd, 1, 1);  // 1 ms: the status rate is up to 1 kHz
      if (rc > 0 && (pfd.revents & POLLIN))
        for (int n = 0; n < 256 && lcm->handleTimeout(0) > 0; ++n) {
        }
      drain();
      const std::int64_t now = mono_ns();
      if (now >= next_slow_ns) {
        slow_work();
        next_slow_ns = now + 100000000;
      }
    }
  }
};

Bridge::Bridge(cli::DeltaApplication& app, Runtime& rt, BridgeOptions options)
    : impl_(std::make_unique<Impl>(app, rt, std::move(options))) {}

Bridge::~Bridge() {  // without stop(): end the thread only (the runtime may already be gone)
  Impl& i = *impl_;
  if (!i.started) return;
  i.app.on_cycle = nullptr;
  i.running = false;
  if (i.thread.joinable()) i.thread.join();
}

void Bridge::start() {
  Impl& i = *impl_;
  if (i.started) return;
  i.started = true;
  MotionSide* m = &i.motion;
  i.app.on_cycle = [m](cli::DeltaApplication& a, OnlineAccess& online, std::int64_t t) { m->cycle(a, online, t); };
  i.running = true;
  i.thread = std::thread([&i] { i.run(); });
}

void Bridge::stop() {
  Impl& i = *impl_;
  if (!i.started) return;
  i.started = false;
  i.app.on_cycle = nullptr;  // the runtime's tasks are stopped when the front end calls this
  i.running = false;
  if (i.thread.joinable()) i.thread.join();
  i.drain();
  i.slow_work();
  if (i.have_last) i.publish_status(i.last, true);  // the final state
}

const BridgeCounters& Bridge::counters() const noexcept { return impl_->counters; }

std::string Bridge::report() const {
  const LatencyHistogram& h = impl_->motion.hook_ns;
  char line[200];
  std::snprintf(line, sizeof line, "LCM bridge on the motion task's thread: %llu cycles, p50 %lld ns, p99 %lld ns, max %lld ns",
                static_cast<unsigned long long>(h.count()), static_cast<long long>(h.percentile(50)),
                static_cast<long long>(h.percentile(99)), static_cast<long long>(h.max()));
  return line;
}
const std::string& Bridge::url() const noexcept { return impl_->opt.url; }

}  // namespace deltaplc::runtime::lcm_bridge
