#include "deltaplc/experiments/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "deltaplc/sim/kinematics.hpp"
#include "deltaplc/st_eigen.hpp"
#include "deltaplc/sim/plant/plant.hpp"

namespace deltaplc::experiments {

namespace st = deltaplc_st;
namespace plant = deltaplc::sim::plant;
using st_eigen::from_joint;
using st_eigen::from_vec;
using st_eigen::Joint3;
using st_eigen::to_joint;
using st_eigen::to_vec;

const char* to_string(ControllerKind k) {
  switch (k) {
    case ControllerKind::computed_torque: return "computed torque (task space)";
    case ControllerKind::cascade: return "single-axis cascade (thesis scheme)";
    case ControllerKind::cascade_velocity_ff: return "single-axis cascade + velocity feedforward";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
MotionPlan::MotionPlan(const Stroke& go, const Stroke& back, int trips, double dwell, double lead)
    : go_(go), back_(back), trips_(trips), dwell_(dwell), lead_(lead) {
  for (auto [s, c] : {std::pair<const Stroke*, Compiled*>{&go_, &cgo_}, {&back_, &cback_}}) {
    if (s->path == PathKind::ellipse) {
      c->ellipse = st::F_EllipsePathMake(to_vec(s->from), to_vec(s->to), s->height);
      valid_ = valid_ && c->ellipse.Error == st::E_PlanError::PlanOk;
    } else {
      c->rect = st::F_RectPathMake(to_vec(s->from), to_vec(s->to), s->height);
      valid_ = valid_ && c->rect.Error == st::E_PlanError::PlanOk;
    }
    valid_ = valid_ && s->T > 0.0;
  }
  valid_ = valid_ && trips_ >= 1 && dwell_ >= 0.0 && lead_ >= 0.0 && (go_.to - back_.from).norm() < 1e-12 &&
           (back_.to - go_.from).norm() < 1e-12;
}

TaskPoint MotionPlan::sample(const Stroke& s, const Compiled& c, double tnow) {
  const st::ST_TrajPoint p = s.spline ? st::F_EllipseAtTimeSpline(c.ellipse, s.spline_profile, s.T, tnow)
                             : s.path == PathKind::ellipse
                                 ? st::F_EllipseAtTime(c.ellipse, s.law, s.a, s.af, s.T, tnow)
                                 : st::F_RectAtTime(c.rect, s.law, s.a, s.af, s.T, tnow);
  return {from_vec(p.Pos), from_vec(p.Vel), from_vec(p.Acc)};
}

TaskPoint MotionPlan::at(double t) const {
  if (t <= lead_) return {go_.from, Vector3d::Zero(), Vector3d::Zero()};
  if (t >= duration()) return {go_.from, Vector3d::Zero(), Vector3d::Zero()};
  double tc = std::fmod(t - lead_, period());
  if (tc < go_.T) return sample(go_, cgo_, tc);
  tc -= go_.T;
  if (tc < dwell_) return {go_.to, Vector3d::Zero(), Vector3d::Zero()};
  tc -= dwell_;
  if (tc < back_.T) return sample(back_, cback_, tc);
  return {go_.from, Vector3d::Zero(), Vector3d::Zero()};
}

// ---------------------------------------------------------------------------------------------
struct ClosedLoop::Impl {
  const MotionPlan& plan;
  RunConfig cfg;
  plant::Plant plant;
  st::ST_DeltaGeometry geo = st::F_DeltaGeometryThesis(1.0);
  st::FB_ComputedTorque ctc;
  st::FB_DeltaCascade3 cascade;
  std::array<double, 3> rad_per_count{}, offset{};  // homing: q = offset + counts·rad_per_count
  Vector3d tau_cmd = Vector3d::Zero();
  bool ok = true;
  std::string failure;
  long cycle = 0;  // control cycles done
  // metrics
  RunResult res;
  double err_sum = 0.0, tot_sum = 0.0;
  std::vector<double> tot_history;  // last 8 totals (1 ms back), ring
  std::vector<Vector3d> axis_history;  // last 8 motor torques (N·m), same ring
  int hist_head = 0;
  bool hist_full = false;

  static plant::PlantConfig make_config(const MotionPlan& plan, const RunConfig& cfg) {
    plant::PlantConfig pc = plant::plant_config(cfg.plant_set, cfg.friction);
    const auto ik = sim::inverse_kinematics(pc.robot.robot.geometry, plan.go().from);
    if (!ik.ok()) throw std::invalid_argument("the plan's start point is not reachable");
    pc.initial_q = ik.q;
    // The drive averages the velocity over the control period (8 samples = 1 ms): 3 mrad/s
    // resolution instead of 24 mrad/s for a single 125 µs difference.
    for (auto& ax : pc.robot.axes) ax.encoder.velocity_window = kDriveCyclesPerControl;
    return pc;
  }

  Impl(const MotionPlan& p, const RunConfig& c) : plan(p), cfg(c), plant(make_config(p, c)) {
    tot_history.assign(kDriveCyclesPerControl, 0.0);
    axis_history.assign(kDriveCyclesPerControl, Vector3d::Zero());
    // Drives: Shutdown, then Switch on + Enable operation in CST, zero torque; Operation enabled once
    // the holding brakes have opened (the drives' 50 ms release delay = 400 cycles).
    bool enabled = false;
    for (int k = 0; k < 1000 && !enabled; ++k) {
      for (int i = 0; i < 3; ++i) {
        const auto s = plant::decode_statusword(plant.txpdo(i).statusword);
        const std::uint16_t cw = s == plant::DriveState::switch_on_disabled ? plant::cia402::kShutdown
                                                                            : plant::cia402::kSwitchOnEnableOperation;
        plant.set_rxpdo(i, {cw, 0, plant::cia402::kModeCyclicSyncTorque, 0});
      }
      plant.step();
      enabled = true;
      for (int i = 0; i < 3; ++i)
        enabled = enabled && plant::decode_statusword(plant.txpdo(i).statusword) == plant::DriveState::operation_enabled &&
                  plant.txpdo(i).modes_of_operation_display == plant::cia402::kModeCyclicSyncTorque;
    }
    if (!enabled) fail("the drives did not reach Operation enabled in CST");
    // Homing (as if referenced to the index): the angle of the counter's current line.
    for (int i = 0; i < 3; ++i) {
      const auto& enc = plant.robot().encoder(i);
      rad_per_count[i] = enc.resolution();
      offset[i] = enc.line_angle(enc.homed_line()) - plant.txpdo(i).position_actual_value * enc.resolution();
    }
    Vector3d hold = Vector3d::Zero();  // bumpless start of the cascade: the model's gravity torque
    const auto dyn = st::F_DeltaDynTask(geo, st::F_DeltaMassRobot(9.81), to_vec(plan.go().from), to_vec(Vector3d::Zero()),
                                        to_vec(Vector3d::Zero()));
    hold = from_joint(dyn.Total);
    ctc.Enable = true;
    ctc.Geo = geo;
    ctc.Mass = cfg.model;
    ctc.TorqueMax = kTorqueLimit;
    cascade.Enable = true;
    cascade.Gains = cfg.gains;
    cascade.Gains.TorqueMax = kTorqueLimit;
    cascade.TrackTorque = to_joint(hold);
  }

  void fail(const std::string& why) {
    if (ok) failure = why;
    ok = false;
  }

  void measure(Vector3d& q, Vector3d& qd) const {
    for (int i = 0; i < 3; ++i) {
      q(i) = offset[i] + plant.txpdo(i).position_actual_value * rad_per_count[i];
      qd(i) = plant.txpdo(i).velocity_actual_value * rad_per_count[i];
    }
  }

  Vector3d control(double t, bool& saturated) {
    Vector3d q, qd;
    measure(q, qd);
    const TaskPoint d = plan.at(t);
    saturated = false;
    if (cfg.controller == ControllerKind::computed_torque) {
      ctc.PosDes = to_vec(d.X);
      ctc.VelDes = to_vec(d.Xd);
      ctc.AccDes = to_vec(d.Xdd);
      ctc.Q = to_joint(q);
      ctc.Qd = to_joint(qd);
      ctc.body();
      if (ctc.Error) fail("FB_ComputedTorque refused (error " + std::to_string(int(ctc.ErrorID)) + ")");
      saturated = ctc.Saturated;
      return from_joint(ctc.Torque);
    }
    const auto ik = st::F_DeltaIk(geo, d.X(0), d.X(1), d.X(2));
    if (ik.Error != st::E_KinError::KinOk) {
      fail("F_DeltaIk failed on the plan");
      return tau_cmd;
    }
    cascade.PosDes = ik.Theta;
    Joint3 vff{};
    if (cfg.controller == ControllerKind::cascade_velocity_ff) {
      const auto kin = st::F_DeltaJacobian(geo, ik.Theta, to_vec(d.X));
      const auto sol = st::F_Mat3Solve(kin.J, to_vec(d.Xd), 1e-12);
      vff[1] = sol.V.X;
      vff[2] = sol.V.Y;
      vff[3] = sol.V.Z;
    }
    cascade.VelFf = vff;
    cascade.Q = to_joint(q);
    cascade.Qd = to_joint(qd);
    cascade.body();
    if (cascade.Error) fail("FB_DeltaCascade3 refused");
    saturated = cascade.Saturated;
    return from_joint(cascade.Torque);
  }

  void write_torque(const Vector3d& tau) {
    tau_cmd = tau;
    for (int i = 0; i < 3; ++i) {
      const double permille = std::clamp(std::round(tau(i) / kRatedTorque * 1000.0), -32767.0, 32767.0);
      plant.rxpdo(i).target_torque = static_cast<std::int16_t>(permille);
    }
  }

  bool step_plant(bool measure_metrics) {
    const double t0 = double(cycle) * kControlPeriod;
    for (int j = 1; j <= kDriveCyclesPerControl; ++j) {
      if (plant.step() != plant::StepStatus::ok) {
        fail("plant dynamics failed");
        return false;
      }
      if (!measure_metrics) continue;
      const double t = t0 + j * plant::Plant::kDriveCycle;
      const Vector3d tau_pct = plant.state().motor_torque / kRatedTorque * 100.0;
      const double total = tau_pct.norm();
      const double before = tot_history[hist_head];
      const Vector3d axis_before = axis_history[hist_head];
      tot_history[hist_head] = total;
      axis_history[hist_head] = plant.state().motor_torque;
      hist_head = (hist_head + 1) % kDriveCyclesPerControl;
      if (hist_head == 0) hist_full = true;
      if (t <= plan.motion_start() + 1e-12) continue;
      const double err_mm = (plan.at(t).X - plant.platform_position()).norm() * 1e3;
      res.max_error_mm = std::max(res.max_error_mm, err_mm);
      err_sum += err_mm;
      res.max_total_pct = std::max(res.max_total_pct, total);
      tot_sum += total;
      for (int i = 0; i < 3; ++i) res.peak_axis_pct[i] = std::max(res.peak_axis_pct[i], std::abs(tau_pct(i)));
      if (hist_full) {
        res.max_jump_pct_per_ms = std::max(res.max_jump_pct_per_ms, std::abs(total - before));
        for (int i = 0; i < 3; ++i)
          res.peak_rate_Nm_s[i] = std::max(res.peak_rate_Nm_s[i],
                                           std::abs(plant.state().motor_torque(i) - axis_before(i)) / kControlPeriod);
      }
      ++res.samples;
      if (cfg.record_trace) {
        res.trace.t.push_back(t - plan.motion_start());
        res.trace.error_mm.push_back(err_mm);
        res.trace.total_pct.push_back(total);
        for (int i = 0; i < 3; ++i) res.trace.axis_pct[i].push_back(tau_pct(i));
      }
    }
    return true;
  }

  [[nodiscard]] bool finished() const { return double(cycle) * kControlPeriod >= plan.duration() - 1e-12; }
};

ClosedLoop::ClosedLoop(const MotionPlan& plan, const RunConfig& cfg) {
  if (!plan.valid()) throw std::invalid_argument("invalid motion plan");
  impl_ = std::make_unique<Impl>(plan, cfg);
}
ClosedLoop::~ClosedLoop() = default;
bool ClosedLoop::ok() const { return impl_->ok; }
const std::string& ClosedLoop::failure() const { return impl_->failure; }
double ClosedLoop::time() const { return double(impl_->cycle) * kControlPeriod; }
bool ClosedLoop::finished() const { return impl_->finished(); }

bool ClosedLoop::step() {
  Impl& m = *impl_;
  if (!m.ok) return false;
  bool sat = false;
  const Vector3d tau = m.control(time(), sat);
  if (!tau.allFinite()) m.fail("non-finite torque command");
  if (!m.ok) return false;
  if (sat && time() >= m.plan.motion_start()) ++m.res.saturated_cycles;
  m.write_torque(tau);
  const bool r = m.step_plant(true);
  ++m.cycle;
  return r;
}

Vector3d ClosedLoop::control_only(double t) {
  bool sat = false;
  return impl_->control(t, sat);
}

bool ClosedLoop::plant_only() {
  const bool r = impl_->step_plant(false);
  ++impl_->cycle;
  return r;
}

RunResult ClosedLoop::result() {
  Impl& m = *impl_;
  RunResult r = std::move(m.res);
  m.res = RunResult{};
  r.ok = m.ok;
  r.failure = m.failure;
  if (r.samples > 0) {
    r.mean_error_mm = m.err_sum / double(r.samples);
    r.mean_total_pct = m.tot_sum / double(r.samples);
  }
  return r;
}

RunResult run_experiment(const MotionPlan& plan, const RunConfig& cfg) {
  if (!plan.valid()) {
    RunResult r;
    r.failure = "invalid motion plan";
    return r;
  }
  ClosedLoop loop(plan, cfg);
  while (!loop.finished() && loop.step()) {
  }
  return loop.result();
}

}  // namespace deltaplc::experiments
