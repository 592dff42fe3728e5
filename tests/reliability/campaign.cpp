// The soak and fault campaign (campaign.hpp).
#include "campaign.hpp"

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <time.h>

#include "deltaplc/runtime/value.hpp"
#include "deltaplc/sim/kinematics.hpp"

namespace deltaplc::reliability {

const char* to_string(FaultKind k) {
  switch (k) {
    case FaultKind::EStop: return "e-stop";
    case FaultKind::DriveFault: return "drive fault bit";
    case FaultKind::DriveFaultPersistent: return "drive fault, persists at reset";
    case FaultKind::EncoderDropout: return "encoder drop-out (drive detects)";
    case FaultKind::EncoderFreeze: return "encoder drop-out (count frozen)";
    case FaultKind::EncoderJump: return "encoder jump (lost pulses)";
    case FaultKind::EncoderGlitch: return "encoder glitch (one sample)";
    case FaultKind::TorqueSaturation: return "torque saturation (30 %)";
    case FaultKind::WatchdogOverrun: return "watchdog overrun (1.5 ms cycle)";
    case FaultKind::CommandFlood: return "command flood";
    case FaultKind::HostSilentJog: return "host silent while jogging";
    case FaultKind::HostSilentAuto: return "host silent in auto";
    case FaultKind::kCount: break;
  }
  return "?";
}

namespace {

constexpr double kTorqueLimit = 54.537;  // N·m: the PLC's clamp (1.5 × rated), the drives' peak
constexpr int kPermilleLimit = 1500;
constexpr std::uint16_t kQuickStop = 0x0002;
constexpr double kFreezeRunawayMm = 10.0;  // a frozen count: the arm's largest run-away from its setpoint before the stop

// The PLCopen rules on the real blocks of the running PLC (inputs as the block saw them).
struct BlockMonitor {
  std::string name;
  const runtime::Variable *execute, *busy, *done, *error, *aborted, *error_id;
  bool prev_exec = false, prev_busy = false;
  int prev_term = 0;  // 0 none, 2 Done, 3 Error, 4 CommandAborted

  // Returns "" or the rule broken this cycle.
  std::string check() {
    const bool e = execute->load().as_bool(), b = busy->load().as_bool(), d = done->load().as_bool(),
               er = error->load().as_bool(), ab = aborted ? aborted->load().as_bool() : false;
    const long long id = error_id->load().as_int();
    const int term = d ? 2 : er ? 3 : ab ? 4 : 0;
    std::string v;
    if (b + d + er + ab > 1) v = "Busy/Done/Error/CommandAborted not exclusive";
    else if (er != (id != 0)) v = "ErrorID not set exactly with Error";
    else if (e && !prev_exec) {
      if (!b && !er) v = "rising edge of Execute answered neither Busy nor Error";
    } else {
      if (!prev_busy && prev_term == 0 && (b || term)) v = "an output without a rising edge of Execute";
      else if (prev_busy && !b && term == 0) v = "Busy ended without Done, Error or CommandAborted";
      else if (prev_term && prev_exec && term != prev_term) v = "result not held (Execute TRUE, or the call after it fell)";
      else if (prev_term && !prev_exec && !e && term != 0) v = "result held for more than one call with Execute FALSE";
    }
    prev_exec = e;
    prev_busy = b;
    prev_term = term;
    return v.empty() ? v : name + ": " + v;
  }
};

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Rng {
  explicit Rng(std::uint32_t seed) : gen(seed) {}
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(gen); }
  bool chance(double p) { return uni(0.0, 1.0) < p; }
  std::mt19937 gen;
};

class Campaign {
 public:
  explicit Campaign(const CampaignOptions& o) : o_(o), rng_(o.seed), h_() {
    const auto& vt = h_.rt->variables();
    const char* blocks[] = {"Home", "MoveCmd", "JogCmd", "Stop", "Reset"};
    for (const char* b : blocks) {
      const std::string p = std::string("Motion.") + b + ".";
      mon_.push_back({b, &vt.at(p + "Execute"), &vt.at(p + "Busy"), &vt.at(p + "Done"), &vt.at(p + "Error"),
                      vt.find(p + "CommandAborted"), &vt.at(p + "ErrorID")});
    }
    power_busy_ = &vt.at("Motion.Power.Busy");
    power_status_ = &vt.at("Motion.Power.Status");
    power_error_ = &vt.at("Motion.Power.Error");
    host_alive_ = &vt.at("G_HostAlive");
    for (int i = 0; i < 3; ++i) {
      position_var_[i] = "G_Drive" + std::to_string(i + 1) + "Position";
      velocity_var_[i] = "G_Drive" + std::to_string(i + 1) + "Velocity";
    }
    motion_ = *h_.rt->find_task("MotionTask");
    // every REAL / LREAL variable of the PLC (globals, program and FB instances, nested): "no
    // non-finite value anywhere" in the clean soak (a flood writes NaN into the host's inputs on purpose)
    for (const runtime::Variable& v : vt) {
      if (v.code == iec::TypeCode::LREAL) lreals_.push_back({static_cast<const double*>(v.addr), &v.name});
      if (v.code == iec::TypeCode::REAL) reals_.push_back({static_cast<const float*>(v.addr), &v.name});
    }
    r_.real_variables = lreals_.size() + reals_.size();
    h_.app.on_cycle = [this](DeltaApplication&, runtime::OnlineAccess&, std::int64_t t) { cycle(t); };
    next_fault_ = o_.faults ? rng_.uni(15.0, 20.0) * kS : -1;  // after the first homing
    bag_refill();
  }

  CampaignResult run() {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = cpu_now();
    const std::int64_t slice = 100 * kMs;
    for (std::int64_t t = 0; t < o_.duration_ns; t += slice) {
      h_.run(std::min(slice, o_.duration_ns - t));
      if (r_.rss_warm == 0 && h_.rt->now_ns() >= o_.warmup_ns) r_.rss_warm = rss_bytes();
    }
    r_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    r_.cpu_s = cpu_now() - c0;
    r_.rss_end = rss_bytes();
    finish();
    return r_;
  }

 private:
  const runtime::cli::GroupStatus& st() const { return h_.app.status(); }

  void problem(const std::string& s) {
    if (r_.problems.size() < 200) r_.problems.push_back("t=" + std::to_string(now_ / kMs) + " ms: " + s);
  }
  bool get(const std::string& n) { return h_.online().read(n).as_bool(); }
  int get_int(const std::string& n) { return static_cast<int>(h_.online().read(n).as_int()); }
  template <class T>
  void set(const std::string& n, const T& v) {
    h_.online().set<T>(n, v);
  }
  bool safe_state() {
    if (h_.rt->faulted()) {
      const auto& out = h_.io().last_outputs();
      return std::all_of(out.begin(), out.end(), [](std::uint8_t b) { return b == 0; });
    }
    if (st().state != state_id("GroupErrorStop")) return false;
    // every drive braking by its quick stop (0x0002) or, a faulted one, without power (0x0000); torque 0
    for (int i = 0; i < 3; ++i) {
      const std::uint16_t cw = h_.io().controlword(i);
      if ((cw != kQuickStop && cw != 0) || h_.io().target_torque(i) != 0) return false;
    }
    return true;
  }
  bool at_rest() {
    return h_.plant().state().qd.cwiseAbs().maxCoeff() < 5e-3;  // rad/s
  }

  // ------------------------------------------------------------------ every cycle
  void cycle(std::int64_t t) {
    now_ = t;
    ++r_.motion_cycles;
    check_invariants();
    if (!o_.faults && t % (10 * kMs) == 0) scan_reals();
    for (BlockMonitor& m : mon_) {
      ++r_.plcopen_checks;
      const std::string v = m.check();
      if (!v.empty()) {
        ++r_.plcopen_violations;
        if (r_.first_plcopen_violation.empty()) r_.first_plcopen_violation = "t=" + std::to_string(t / kMs) + " ms " + v;
      }
    }
    if (power_busy_->load().as_bool() && (power_status_->load().as_bool() || power_error_->load().as_bool())) {
      ++r_.plcopen_violations;
      if (r_.first_plcopen_violation.empty()) r_.first_plcopen_violation = "FB_GroupPower: Busy with Status or Error";
    }
    if (fault_) watch_fault();
    if (silent_) return;  // the host writes nothing (its heartbeat is frozen too)
    if (t % (100 * kMs) == 50 * kMs) set<iec::UDINT>("G_HostCmd.Heartbeat", ++heartbeat_);  // the HMI's own beat
    if (flood_until_ > 0) {
      flood();
      return;
    }
    if (o_.faults && !fault_ && next_fault_ >= 0 && t >= next_fault_) maybe_inject();
    host();
  }

  void scan_reals() {
    ++r_.real_scans;
    for (const auto& [p, name] : lreals_)
      if (!std::isfinite(*p) && r_.nonfinite_variables++ == 0) problem("non-finite PLC variable " + *name);
    for (const auto& [p, name] : reals_)
      if (!std::isfinite(*p) && r_.nonfinite_variables++ == 0) problem("non-finite PLC variable " + *name);
  }

  void check_invariants() {
    const auto& s = st();
    auto finite3 = [](const runtime::cli::Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); };
    const auto& ps = h_.plant().state();
    const Eigen::Vector3d x = h_.plant().platform_position();
    if (!finite3(s.pos) || !finite3(s.cmd_pos) || !finite3(s.torque) || !std::isfinite(s.plan_t) || !std::isfinite(s.plan_af) ||
        !ps.q.allFinite() || !ps.qd.allFinite() || !ps.motor_torque.allFinite() || !x.allFinite()) {
      if (r_.nonfinite++ == 0) problem("non-finite value in the host status or the plant state");
    }
    for (int i = 0; i < 3; ++i) {
      const int pm = std::abs(int{h_.io().target_torque(i)});
      r_.max_permille = std::max(r_.max_permille, pm);
      if (pm > kPermilleLimit || std::fabs(s.torque[i]) > kTorqueLimit * (1 + 1e-12)) {
        if (r_.torque_violations++ == 0) problem("torque command beyond its limit");
      }
    }
    const double mt = std::max(ps.motor_torque.cwiseAbs().maxCoeff(), h_.app.metrics().peak_torque);
    r_.max_motor_torque = std::max(r_.max_motor_torque, mt);
    if (mt > kTorqueLimit * (1 + 1e-9)) {
      if (r_.torque_violations++ == 0) problem("motor torque beyond its limit");
    }
    if (st().state == state_id("GroupErrorStop") && !h_.rt->faulted()) {
      for (int i = 0; i < 3; ++i)
        if (h_.io().target_torque(i) != 0) {
          if (r_.nonzero_torque_in_safe_state++ == 0) problem("torque sent in GroupErrorStop");
        }
    }
  }

  // ------------------------------------------------------------------ host (HMI)
  enum class Cmd { None, Home, Move, Reset, Jog };
  void pulse(Cmd c, const char* var) {
    set<bool>(var, true);
    inflight_ = c;
    inflight_var_ = var;
    inflight_since_ = now_;
  }
  BlockMonitor& block(Cmd c) {
    switch (c) {
      case Cmd::Home: return mon_[0];
      case Cmd::Move: return mon_[1];
      case Cmd::Jog: return mon_[2];
      default: return mon_[4];
    }
  }

  void host() {
    if (cooldown_ > 0) {
      --cooldown_;
      return;
    }
    const auto& s = st();
    if (inflight_ != Cmd::None) {
      BlockMonitor& b = block(inflight_);
      const bool done = b.done->load().as_bool(), err = b.error->load().as_bool(),
                 ab = b.aborted && b.aborted->load().as_bool();
      if (inflight_ == Cmd::Move && b.busy->load().as_bool()) move_planned_ = true;
      if (inflight_ == Cmd::Move && !auto_seen_ && s.phase == phase_id("PhaseAuto")) {
        auto_seen_ = true;  // the plan in use: both strokes, time-optimal (MotionTime 0)
        if (s.plan_t > 0.0 && std::isfinite(s.plan_t)) ++r_.strokes_timeopt;
        else problem("a move in PhaseAuto without a time-optimal plan (PlanT " + std::to_string(s.plan_t) + ")");
      }
      if (inflight_ == Cmd::Jog) {
        if (!done && !err && !ab) return;
      } else if (!done && !err && !ab) {
        if (now_ - inflight_since_ > 120 * kS) problem(std::string("command ") + inflight_var_ + " never answered");
        else return;
      }
      on_answer(inflight_, done, err, ab, static_cast<int>(b.error_id->load().as_int()));
      set<bool>(inflight_var_, false);
      inflight_ = Cmd::None;
      cooldown_ = 3;  // Execute seen FALSE, then the held result cleared
      return;
    }
    if (hold_until_ > now_) return;
    if (h_.rt->faulted()) return;  // fault state: only the operator's acknowledgement helps (watch_fault)
    if (s.state == state_id("GroupErrorStop")) {
      if (fault_ && !fault_->cause_removed) return;  // wait until the cause is gone (or try once: e-stop)
      pulse(Cmd::Reset, "G_HostCmd.Reset");
      return;
    }
    if (!powered_) {
      set<bool>("G_HostCmd.Power", true);
      powered_ = true;
      return;
    }
    if (s.state != state_id("GroupStandby")) return;  // enabling, homing, moving, stopping: wait
    if (!s.ready) {
      set<bool>("G_HostCmd.ForceSearch", force_search_);
      pulse(Cmd::Home, "G_HostCmd.Home");
      return;
    }
    if (check_origin_) {
      check_origin_ = false;
      const Eigen::Vector3d d = h_.plant().platform_position() - Eigen::Vector3d(0.0, 0.0, 0.700);
      if (d.norm() > 0.2e-3 && last_fault_ >= 0) {
        r_.faults[last_fault_].origin_ok = false;
        problem(std::string("after ") + to_string(r_.faults[last_fault_].kind) + ": Ready " + std::to_string(d.norm() * 1e3) +
                " mm away from the origin (reference lost)");
      }
    }
    if (rehome_now_) {
      rehome_now_ = false;
      force_search_ = true;
      set<bool>("G_HostCmd.ForceSearch", true);
      pulse(Cmd::Home, "G_HostCmd.Home");
      return;
    }
    if (jog_request_) {
      jog_request_ = false;
      h_.online().write("G_HostCmd.JogMode", "JogCartesian");
      h_.online().set<iec::INT>("G_HostCmd.JogAxis", static_cast<iec::INT>(rng_.integer(1, 2)));
      set<double>("G_HostCmd.JogVelocity", rng_.chance(0.5) ? 0.05 : -0.05);
      pulse(Cmd::Jog, "G_HostCmd.Jog");
      return;
    }
    start_move();
  }

  // A random pick-and-place request across the workspace (|xy| ≤ 0.28 m, z 0.64…0.86 m).
  void start_move() {
    auto point = [&] {
      const double r = 0.28 * std::sqrt(rng_.uni(0.0, 1.0)), a = rng_.uni(0.0, 2 * M_PI);
      return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), rng_.uni(0.64, 0.86));
    };
    Eigen::Vector3d p1 = point(), p2 = point();
    while ((p1 - p2).norm() < 0.05) p2 = point();
    const double height = std::min(rng_.uni(0.01, 0.08), std::min(p1.z(), p2.z()) - 0.61);
    const char* xyz[] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i) {
      set<double>(std::string("G_HostCmd.P1.") + xyz[i], p1[i]);
      set<double>(std::string("G_HostCmd.P2.") + xyz[i], p2[i]);
    }
    set<double>("G_HostCmd.Height", std::max(height, 0.005));
    set<double>("G_HostCmd.MotionTime", 0.0);  // time-optimal
    set<double>("G_HostCmd.Dwell", rng_.uni(0.0, 0.1));
    set<iec::DINT>("G_HostCmd.Cycles", static_cast<iec::DINT>(rng_.integer(1, 3)));
    set<double>("G_HostCmd.StopTime", 0.0);
    pulse(Cmd::Move, "G_HostCmd.Auto");
    move_planned_ = false;
    auto_seen_ = false;
  }

  void on_answer(Cmd c, bool done, bool err, bool ab, int id) {
    const std::string why = DeltaApplication::error_name(id);
    if (c == Cmd::Move) {
      if (done) {
        ++r_.moves_done;
        if (fault_ == nullptr && last_fault_ >= 0 && r_.faults[last_fault_].t_recovered < 0) {
          r_.faults[last_fault_].t_recovered = now_;  // back in operation: the next fault may come
          schedule_next_fault();
        }
      } else if (err && !move_busy_seen()) {
        ++r_.moves_refused;
        ++r_.refusals[why];
      } else {
        ++r_.moves_failed;
        if (!fault_ && !o_.faults) problem("move ended with " + std::string(ab ? "CommandAborted" : why) + " in the clean soak");
      }
    } else if (c == Cmd::Home) {
      if (done) force_search_ = false, check_origin_ = true;
      else if (!fault_ && !o_.faults) problem("homing ended with " + why);
    } else if (c == Cmd::Reset) {
      if (err && fault_) {
        const std::string n = "reset refused " + why;
        if (fault_->note.find(n) == std::string::npos) fault_->note += (fault_->note.empty() ? "" : ", ") + n;
        if (fault_->kind == FaultKind::DriveFaultPersistent && why == "ErrResetFailed") {
          h_.plant().clear_drive_fault_condition(fault_axis_);  // the technician repairs the drive
        }
        hold_until_ = now_ + 50 * kMs;
      }
      if (done && fault_ && fault_->t_safe >= 0 && fault_->cause_removed) end_fault();
    }
  }
  bool move_busy_seen() const { return move_planned_; }

  // ------------------------------------------------------------------ faults
  struct ActiveFault : FaultRecord {
    bool cause_removed = false;
    bool stopped = false;         // ended in GroupErrorStop or the runtime's fault state: ends with the reset
    std::int64_t remove_at = -1;  // remove the cause at this time (after the safe state)
    std::int32_t frozen_count[3]{};
  };

  void bag_refill() {
    bag_.clear();
    for (int k = 0; k < static_cast<int>(FaultKind::kCount); ++k) bag_.push_back(static_cast<FaultKind>(k));
    std::shuffle(bag_.begin(), bag_.end(), rng_.gen);
  }

  // Some faults only mean something in motion under computed torque: they wait for PhaseAuto.
  static bool needs_auto(FaultKind k) {
    return k == FaultKind::EncoderFreeze || k == FaultKind::EncoderJump || k == FaultKind::EncoderGlitch ||
           k == FaultKind::TorqueSaturation || k == FaultKind::HostSilentAuto;
  }

  void maybe_inject() {
    if (bag_.empty()) bag_refill();
    const FaultKind k = bag_.back();
    const auto& s = st();
    const bool in_auto = s.phase == phase_id("PhaseAuto");
    if (s.state == state_id("GroupErrorStop") || h_.rt->faulted()) return;
    if (needs_auto(k) && !in_auto) return;
    // a third of the other faults hit a reference search: the host re-homes (ForceSearch) first and the
    // fault comes at a random instant of the homing
    if (!needs_auto(k) && k != FaultKind::HostSilentJog && k != FaultKind::CommandFlood) {
      if (homing_plan_ == 0) homing_plan_ = rng_.chance(0.33) ? 1 : 2;
      if (homing_plan_ == 1) {
        if (inflight_ == Cmd::None && s.ready && s.state == state_id("GroupStandby") && !rehome_) {
          rehome_ = true;
          force_search_ = true;
          inject_at_ = -1;
          set<bool>("G_HostCmd.ForceSearch", true);
          pulse(Cmd::Home, "G_HostCmd.Home");
          return;
        }
        if (!rehome_ || s.state != state_id("GroupHoming")) {
          if (rehome_ && inflight_ == Cmd::None && s.state == state_id("GroupStandby")) homing_plan_ = 2, rehome_ = false;
          return;  // (homing ended before the instant: the fault comes now instead)
        }
        if (inject_at_ < 0) inject_at_ = now_ + static_cast<std::int64_t>(rng_.uni(0.0, 9.0) * 1e9);
        if (now_ < inject_at_) return;
      }
    }
    homing_plan_ = 0;
    rehome_ = false;
    if (k == FaultKind::HostSilentJog) {
      // first a jog: asked for when Ready; the silence starts 0.2 s into it
      if (!jog_request_ && inflight_ != Cmd::Jog) {
        if (s.ready && s.state == state_id("GroupStandby") && inflight_ == Cmd::None) jog_request_ = true;
        return;
      }
      if (inflight_ != Cmd::Jog || !mon_[2].busy->load().as_bool() || now_ - inflight_since_ < 200 * kMs) return;
    }
    bag_.pop_back();
    inject(k);
  }

  void inject(FaultKind k) {
    fault_ = std::make_unique<ActiveFault>();
    ActiveFault& f = *fault_;
    f.kind = k;
    f.t_inject = now_;
    f.phase_at_inject = DeltaApplication::phase_name(st().phase);
    fault_axis_ = rng_.integer(0, 2);
    auto& plant = h_.plant();
    switch (k) {
      case FaultKind::EStop:
        h_.io().set_estop_pressed(true);
        f.bound_ns = 1 * kMs;  // the cycle that latches %IX96.0 sends quick stop and torque 0
        f.remove_at = now_ + 300 * kMs;
        try_reset_during_ = true;
        break;
      case FaultKind::DriveFault:
        plant.inject_drive_fault(fault_axis_, 0x2310, false);
        f.bound_ns = 3 * kMs;
        break;
      case FaultKind::DriveFaultPersistent:
        plant.inject_drive_fault(fault_axis_, 0x2310, true);
        f.bound_ns = 3 * kMs;
        f.cause_removed = true;  // the first reset meets it still there (→ ErrResetFailed, then repaired)
        break;
      case FaultKind::EncoderDropout:
        plant.inject_drive_fault(fault_axis_, 0x7305, false);
        f.bound_ns = 3 * kMs;
        force_search_ = true;
        break;
      case FaultKind::EncoderFreeze:
        f.frozen_count[fault_axis_] = static_cast<std::int32_t>(h_.online().read(position_var_[fault_axis_]).as_int());
        h_.online().force_value<iec::DINT>(position_var_[fault_axis_], f.frozen_count[fault_axis_]);
        h_.online().force_value<iec::DINT>(velocity_var_[fault_axis_], 0);
        // detected once the path moves (a dwell or a rest between moves shows nothing): the PLC's
        // standing-count check (ErrEncoderImplausible); the arm's run-away is bounded (end_fault)
        f.bound_ns = 2 * kS;
        force_search_ = true;
        break;
      case FaultKind::EncoderJump: {
        plant.inject_encoder_jump(fault_axis_, 20000);
        // 60 mrad in one cycle is faster than the motor turns (39.27 rad/s): the PLC's step check
        // stops at the next exchange whatever the jump's image at the platform, also below
        // MaxPosError (20 mm), which the following error alone never saw (issue 14)
        f.bound_ns = 3 * kMs;
        force_search_ = true;
        f.cause_removed = true;  // the offset stays; only a new reference search repairs it
        Eigen::Vector3d q(h_.online().read("G_HostStatus.Q[1]").as_real(), h_.online().read("G_HostStatus.Q[2]").as_real(),
                          h_.online().read("G_HostStatus.Q[3]").as_real());
        const sim::Geometry geo{};
        const Eigen::Vector3d x0 = sim::forward_kinematics(geo, q).X;
        q[fault_axis_] += 20000.0 * 2 * M_PI / (16.0 * 131072.0);
        jump_shift_mm_ = (sim::forward_kinematics(geo, q).X - x0).norm() * 1e3;
        if (jump_shift_mm_ < 20.0) f.note = "caught with a platform image below MaxPosError (20 mm)";
        break;
      }
      case FaultKind::EncoderGlitch: {
        const auto c = static_cast<std::int32_t>(h_.online().read(position_var_[fault_axis_]).as_int());
        h_.online().force_value<iec::DINT>(position_var_[fault_axis_], c + 20000);
        f.bound_ns = 3 * kMs;  // a 60 mrad step: the PLC's step check stops
        f.remove_at = now_ + 1 * kMs;  // one sample
        force_search_ = true;
        break;
      }
      case FaultKind::TorqueSaturation:
        plant.inject_drive_saturation(fault_axis_, 300);
        f.needs_safe_state = false;
        f.bound_ns = 3 * kS;  // stops (ErrFollowingError) or rides through while it lasts
        f.remove_at = now_ + 3 * kS;
        break;
      case FaultKind::WatchdogOverrun:
        h_.rt->inject_exec_time(motion_, 1'500'000);
        f.bound_ns = 3 * kMs;  // the next release + the 1.5 ms cycle: the safe outputs at its end
        f.remove_at = now_ + 50 * kMs;  // the operator acknowledges the runtime fault
        break;
      case FaultKind::CommandFlood:
        flood_until_ = now_ + 500 * kMs;
        f.needs_safe_state = false;
        f.bound_ns = 0;
        break;
      case FaultKind::HostSilentJog:
      case FaultKind::HostSilentAuto:
        silent_ = true;
        h_.online().force_value<iec::UDINT>("G_HostCmd.Heartbeat", heartbeat_);  // the beat stops
        ++r_.heartbeats_frozen;
        f.needs_safe_state = false;
        // jog: the PLC's dead-man (1 s without a heartbeat) ends the jog, then it ramps to rest;
        // auto: the cycle runs to its end (at most 3 round trips) and rests at P1
        f.bound_ns = k == FaultKind::HostSilentJog ? 1500 * kMs : 8 * kS;
        f.remove_at = now_ + (k == FaultKind::HostSilentJog ? 2 * kS : 9 * kS);
        break;
      case FaultKind::kCount: break;
    }
  }

  void watch_fault() {
    ActiveFault& f = *fault_;
    const std::int64_t dt = now_ - f.t_inject;
    if (f.t_safe < 0 && st().phase == phase_id("PhaseAuto")) {  // CmdPos is the task-space setpoint there
      const Eigen::Vector3d x = h_.plant().platform_position();
      const auto& c = st().cmd_pos;
      f.deviation_mm = std::max(f.deviation_mm, (x - Eigen::Vector3d(c[0], c[1], c[2])).norm() * 1e3);
    }
    const bool silent_kind = f.kind == FaultKind::HostSilentJog || f.kind == FaultKind::HostSilentAuto;
    if (f.t_safe < 0) {
      if (silent_kind) {
        // at rest in Standby, the host's command ended by the PLC (jog dead-man) or run to its end
        const bool standby = st().state == state_id("GroupStandby");
        const bool rest = (standby || st().state == state_id("GroupErrorStop")) && at_rest() && dt > 50 * kMs;
        if (rest && !standby) {  // a dead-man that stops the group instead: at rest, its reason reported
          f.t_safe = now_;
          f.reason = DeltaApplication::error_name(st().error_id);
          f.reason_ok = st().error_id != 0;
          f.stopped = true;
        } else if (rest) {
          f.t_safe = now_;
          f.reason = f.kind == FaultKind::HostSilentJog ? (host_alive_->load().as_bool() ? "host alive?" : "G_HostAlive FALSE")
                                                        : "cycle ran to its end";
          f.reason_ok = f.kind == FaultKind::HostSilentAuto || !host_alive_->load().as_bool();
        }
      } else if (safe_state()) {
        f.t_safe = now_;
        f.stopped = true;
        if (h_.rt->faulted()) {
          const auto rep = h_.rt->fault();
          f.reason = rep ? std::string("runtime ") + (rep->cause == runtime::FaultCause::CycleTooLong ? "CycleTooLong" : "fault") +
                               " in " + rep->task_name
                         : "runtime fault";
          f.reason_ok = f.kind == FaultKind::WatchdogOverrun && rep && rep->cause == runtime::FaultCause::CycleTooLong;
        } else {
          f.reason = DeltaApplication::error_name(st().error_id);
          f.reason_ok = expected_reason(f.kind, f.reason);
          // the reference is lost after an encoder fault or a following error: re-homing is required
          if (st().homed && (f.kind == FaultKind::EncoderDropout || f.reason == "ErrEncoderImplausible" ||
                             f.reason == "ErrFollowingError")) {
            f.reason_ok = false;
            f.note = "homed kept after " + f.reason;
          }
        }
      } else if (!f.needs_safe_state && f.cause_removed && dt > f.bound_ns) {
        // ridden through: the PLC went on while the cause lasted (the invariants above held every cycle)
        f.t_safe = now_;
        f.reason = "ran on (no stop needed)";
        f.reason_ok = true;
        if (f.kind == FaultKind::TorqueSaturation) f.note = "rode through, tracking within the following-error limit";
      }
    }
    // remove the cause
    if (!f.cause_removed && f.remove_at >= 0 && now_ >= f.remove_at) remove_cause(f);
    if (!f.cause_removed && f.remove_at < 0 && f.t_safe >= 0) remove_cause(f);
    if (f.kind == FaultKind::EStop && try_reset_during_ && f.t_safe >= 0 && !f.cause_removed && inflight_ == Cmd::None &&
        now_ > f.t_safe + 100 * kMs) {
      try_reset_during_ = false;  // an operator presses reset with the e-stop still open
      pulse(Cmd::Reset, "G_HostCmd.Reset");
    }
    // ridden-through faults end here; the others end with the reset's Done (on_answer)
    if (!f.stopped && f.cause_removed && f.t_safe >= 0 && st().state != state_id("GroupErrorStop") && !h_.rt->faulted() &&
        inflight_ != Cmd::Reset && !silent_ && flood_until_ == 0)
      end_fault();
    if (dt > 60 * kS) {
      problem(std::string(to_string(f.kind)) + ": no safe state / recovery within 60 s");
      end_fault();
    }
  }

  static bool expected_reason(FaultKind k, const std::string& r) {
    switch (k) {
      case FaultKind::EStop: return r == "ErrEStop";
      case FaultKind::DriveFault:
      case FaultKind::DriveFaultPersistent:
      case FaultKind::EncoderDropout: return r == "ErrDriveFault";
      case FaultKind::EncoderFreeze:  // the count stands while the setpoint runs / the torque pushes
      case FaultKind::EncoderJump:    // a step faster than the motor turns
      case FaultKind::EncoderGlitch: return r == "ErrEncoderImplausible";
      case FaultKind::TorqueSaturation: return r == "ErrFollowingError";
      default: return false;
    }
  }

  void remove_cause(ActiveFault& f) {
    f.cause_removed = true;
    switch (f.kind) {
      case FaultKind::EStop: h_.io().set_estop_pressed(false); break;
      case FaultKind::DriveFault:
      case FaultKind::EncoderDropout: h_.plant().clear_drive_fault_condition(fault_axis_); break;
      case FaultKind::EncoderFreeze:
      case FaultKind::EncoderGlitch:
        h_.online().release(position_var_[fault_axis_]);
        if (h_.online().is_forced(velocity_var_[fault_axis_])) h_.online().release(velocity_var_[fault_axis_]);
        break;
      case FaultKind::TorqueSaturation: h_.plant().clear_drive_saturation(fault_axis_); break;
      case FaultKind::EncoderJump: rehome_now_ = true; break;  // maintenance: a new reference search
      case FaultKind::WatchdogOverrun:
        h_.rt->acknowledge_fault();  // the programs run again; the drives were disabled meanwhile
        break;
      case FaultKind::HostSilentJog:
      case FaultKind::HostSilentAuto:
        h_.online().release("G_HostCmd.Heartbeat");
        silent_ = false;
        if (inflight_ == Cmd::Jog) {  // the host is back: it lets go of the jog key
          set<bool>("G_HostCmd.Jog", false);
          inflight_ = Cmd::None;
          cooldown_ = 3;
        }
        break;
      default: break;
    }
  }

  void end_fault() {
    FaultRecord rec = *fault_;
    if (rec.t_safe < 0) problem(std::string(to_string(rec.kind)) + ": never reached its safe state");
    else if (rec.needs_safe_state && static_cast<double>(rec.t_safe - rec.t_inject) > o_.bound_scale * static_cast<double>(rec.bound_ns))
      problem(std::string(to_string(rec.kind)) + ": safe state after " + std::to_string((rec.t_safe - rec.t_inject) / kMs) +
              " ms > bound " + std::to_string(rec.bound_ns / kMs) + " ms");
    if (!rec.reason_ok) problem(std::string(to_string(rec.kind)) + ": reason reported '" + rec.reason + "'");
    // Once GAPs (issue 14), now asserted: a frozen count lets the arm run at most kFreezeRunawayMm
    // from its setpoint before the stop (was up to 626 mm).
    if (rec.kind == FaultKind::EncoderFreeze && rec.deviation_mm > kFreezeRunawayMm)
      problem(std::string(to_string(rec.kind)) + ": the arm ran " + std::to_string(rec.deviation_mm) +
              " mm from its setpoint before the stop > " + std::to_string(kFreezeRunawayMm) + " mm");
    r_.faults.push_back(rec);
    last_fault_ = static_cast<int>(r_.faults.size()) - 1;
    fault_.reset();
    next_fault_ = -1;  // scheduled once the robot is back in operation (the next move done)
  }
  void schedule_next_fault() {
    next_fault_ = now_ + static_cast<std::int64_t>(rng_.uni(static_cast<double>(o_.fault_gap_min_ns), static_cast<double>(o_.fault_gap_max_ns)));
  }

  // Random host writes, more than the write queue takes: every refusal is counted; the PLC sees a
  // storm of commands, some valid, many not.
  void flood() {
    static const char* bits[] = {"G_HostCmd.Home", "G_HostCmd.Auto", "G_HostCmd.Stop", "G_HostCmd.Reset",
                                 "G_HostCmd.Jog",  "G_HostCmd.ForceSearch", "G_HostCmd.Power"};
    static const char* reals[] = {"G_HostCmd.P1.X", "G_HostCmd.P1.Z", "G_HostCmd.P2.Y", "G_HostCmd.Height",
                                  "G_HostCmd.MotionTime", "G_HostCmd.Dwell", "G_HostCmd.JogVelocity", "G_HostCmd.StopTime"};
    const double specials[] = {std::nan(""), 1e300, -1e9, 0.0, 0.75, 0.15, -0.15, 0.025, 0.3};
    if (now_ >= flood_until_) {
      // the host takes over again (the queue was emptied by this cycle): every command bit low, power on
      flood_until_ = 0;
      for (const char* b : bits) set<bool>(b, std::string(b) == "G_HostCmd.Power");
      inflight_ = Cmd::None;
      powered_ = true;
      hold_until_ = now_ + 100 * kMs;
      fault_->cause_removed = true;
      return;
    }
    const int n = rng_.integer(40, 120);
    for (int i = 0; i < n; ++i) {
      try {
        if (rng_.chance(0.5)) set<bool>(bits[rng_.integer(0, 6)], rng_.chance(0.5));
        else set<double>(reals[rng_.integer(0, 7)], specials[rng_.integer(0, 8)]);
      } catch (const std::runtime_error&) {
        ++r_.writes_refused;  // "write queue is full": refused and reported to the writer
      }
    }
  }

  void finish() {
    r_.simulated_ns = h_.rt->now_ns();
    for (std::size_t t = 0; t < h_.rt->task_count(); ++t) {
      r_.overruns += h_.rt->statistics(t).overruns;
      r_.program_faults += h_.rt->statistics(t).program_faults;
    }
    r_.failed_plant_steps = h_.io().failed_steps();
    if (last_fault_ >= 0 && r_.faults[last_fault_].t_recovered < 0) r_.faults[last_fault_].recovery_cut_off = true;
    const auto& m = h_.app.metrics();
    r_.track_max_m = m.track_max;
    r_.track_mean_m = m.track_mean();
    r_.track_samples = m.track_samples;
    if (fault_) {  // the run ended during a fault: judged only if its bound has passed
      if (fault_->t_safe < 0 && fault_->needs_safe_state && now_ - fault_->t_inject > fault_->bound_ns)
        problem(std::string(to_string(fault_->kind)) + ": no safe state at the end of the run");
      r_.cut_off = to_string(fault_->kind);
    }
  }

  CampaignOptions o_;
  Rng rng_;
  Harness h_;
  CampaignResult r_;
  std::vector<BlockMonitor> mon_;
  const runtime::Variable *power_busy_, *power_status_, *power_error_, *host_alive_;
  std::string position_var_[3], velocity_var_[3];
  std::vector<std::pair<const double*, const std::string*>> lreals_;
  std::vector<std::pair<const float*, const std::string*>> reals_;
  std::size_t motion_ = 0;
  std::int64_t now_ = 0;
  // host
  Cmd inflight_ = Cmd::None;
  const char* inflight_var_ = "";
  std::int64_t inflight_since_ = 0, hold_until_ = 0;
  int cooldown_ = 0;
  bool powered_ = false, force_search_ = false, check_origin_ = false, jog_request_ = false, move_planned_ = false,
       auto_seen_ = false;
  bool silent_ = false, try_reset_during_ = false;
  std::uint32_t heartbeat_ = 1'000'000;
  // faults
  std::vector<FaultKind> bag_;
  std::unique_ptr<ActiveFault> fault_;
  int last_fault_ = -1;  // index in r_.faults
  std::int64_t next_fault_ = -1, flood_until_ = 0;
  int fault_axis_ = 0;
  int homing_plan_ = 0;
  double jump_shift_mm_ = 0.0;  // platform image of the last encoder jump  // 0 undecided, 1 inject during a homing, 2 now
  bool rehome_ = false, rehome_now_ = false;
  std::int64_t inject_at_ = -1;
};

}  // namespace

CampaignResult run_campaign(const CampaignOptions& o) {
  Campaign c(o);
  CampaignResult r = c.run();
  // the soak's own criteria
  if (!o.faults) {
    if (r.overruns != 0) r.problems.push_back(std::to_string(r.overruns) + " overruns");
    if (r.moves_done == 0) r.problems.push_back("no move done");
    if (r.track_max_m > 3e-3) r.problems.push_back("tracking error " + std::to_string(r.track_max_m * 1e3) + " mm > 3 mm");
  }
  if (r.program_faults) r.problems.push_back(std::to_string(r.program_faults) + " program faults");
  if (r.failed_plant_steps) r.problems.push_back(std::to_string(r.failed_plant_steps) + " failed plant steps");
  if (r.plcopen_violations) r.problems.push_back("PLCopen: " + r.first_plcopen_violation);
  return r;
}

}  // namespace deltaplc::reliability
