// Closed-loop harness of the control tests: the compiled ST controllers (deltaplc_st) against the
// independent reference plant (deltaplc_sim).
//
//   plant       q̈ = M⁻¹(τm − h − G) of the sim/ Lagrangian with sim_plant_params() (frictionless, as in
//               the thesis's simulation study), integrated with classic RK4 at 125 µs;
//   motor       first-order lag τ̇m = (τc − τm)/1 ms (thesis 3.3), part of the RK4 state;
//   controller  called every 1 ms with the state sampled at that instant; its torque command τc is held
//               (zero-order hold) for the next 8 plant steps. No encoder quantisation.
//   error       |Xd(t) − FK(q(t))| at every 125 µs plant step (the thesis sampled at its 125 µs base).
//
// The reference plant's forward dynamics is forward_dynamics_fast (the same Lagrangian differentiated
// by hand, 2 µs per call instead of 160 µs for the automatic-differentiation forward_dynamics); the
// tests check it against forward_dynamics along the run.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <functional>
#include <limits>

#include "deltaplc/sim/dynamics.hpp"
#include "deltaplc/sim/kinematics.hpp"
#include "deltaplc/st_eigen.hpp"

namespace deltaplc::control_test {

using Eigen::Vector3d;
using st_eigen::from_joint;
using st_eigen::Joint3;
using st_eigen::to_joint;
using st_eigen::to_vec;

constexpr double kControlPeriod = 1e-3;  // s
constexpr int kSubsteps = 8;             // 8 x 125 µs per control period
constexpr double kMotorLag = 1e-3;       // s
constexpr double kTorqueLimit = 54.537;  // N·m, 1.5 x rated

/// Desired task-space motion at one instant.
struct TaskPoint {
  Vector3d X = Vector3d::Zero();    // m
  Vector3d Xd = Vector3d::Zero();   // m/s
  Vector3d Xdd = Vector3d::Zero();  // m/s²
};

/// Pick-and-place-like round trips built here (not the planning library): each stroke is a quintic
/// point-to-point move s(u) = 10u³ − 15u⁴ + 6u⁵, u = t/T (zero velocity and acceleration at both ends)
/// along the parabolic arc P(s) = A + (B − A)·s − 4·lift·s·(1 − s)·ez (lift towards the base, i.e. −z;
/// peak lift at mid-stroke). Sequence: hold at P1 for `lead`, then `trips` × (P1→P2, dwell, P2→P1,
/// dwell).
struct RoundTrips {
  Vector3d P1{0.150, 0.0, 0.750};
  Vector3d P2{-0.150, 0.0, 0.750};
  double lift = 0.025;   // m
  double T = 0.30;       // s per stroke
  double dwell = 0.050;  // s
  double lead = 0.100;   // s
  int trips = 6;

  [[nodiscard]] double duration() const { return lead + trips * 2.0 * (T + dwell); }
  [[nodiscard]] double motion_start() const { return lead; }

  [[nodiscard]] TaskPoint at(double t) const {
    TaskPoint p;
    if (t <= lead) {
      p.X = P1;
      return p;
    }
    double tc = std::fmod(t - lead, 2.0 * (T + dwell));
    if (t >= duration()) tc = 2.0 * (T + dwell);  // end: back at P1
    Vector3d A = P1, B = P2;
    if (tc >= T + dwell) {
      tc -= T + dwell;
      A = P2;
      B = P1;
    }
    if (tc >= T) {
      p.X = B;
      return p;
    }
    const double u = tc / T;
    const double s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    const double sd = 30.0 * u * u * (1.0 - u) * (1.0 - u) / T;
    const double sdd = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (T * T);
    const Vector3d ez(0.0, 0.0, 1.0);
    const Vector3d P = A + (B - A) * s - 4.0 * lift * s * (1.0 - s) * ez;
    const Vector3d dP = (B - A) - 4.0 * lift * (1.0 - 2.0 * s) * ez;
    const Vector3d ddP = 8.0 * lift * ez;
    p.X = P;
    p.Xd = dP * sd;
    p.Xdd = ddP * sd * sd + dP * sdd;
    return p;
  }
};

/// Plant state: joints, joint rates and the lagged motor torque.
struct PlantState {
  Vector3d q = Vector3d::Zero();
  Vector3d qd = Vector3d::Zero();
  Vector3d tau_m = Vector3d::Zero();
};

/// The reference plant with a first-order motor lag.
class Plant {
 public:
  explicit Plant(const sim::RobotParams& p) : p_(p) {}

  /// Starts at rest at task position X, the motors already holding the plant's own gravity torque.
  bool reset_at(const Vector3d& X) {
    const auto ik = sim::inverse_kinematics(p_.geometry, X);
    if (!ik.ok()) return false;
    s_.q = ik.q;
    s_.qd.setZero();
    const auto id = sim::inverse_dynamics_fast(p_, s_.q, Vector3d::Zero(), Vector3d::Zero());
    if (!id.ok()) return false;
    s_.tau_m = id.total();
    return true;
  }

  /// One RK4 step of length h with the torque command tau_c held. False if the dynamics failed.
  bool step(const Vector3d& tau_c, double h) {
    Deriv k1, k2, k3, k4;
    if (!deriv(s_, tau_c, k1)) return false;
    if (!deriv(add(s_, k1, 0.5 * h), tau_c, k2)) return false;
    if (!deriv(add(s_, k2, 0.5 * h), tau_c, k3)) return false;
    if (!deriv(add(s_, k3, h), tau_c, k4)) return false;
    s_.q += h / 6.0 * (k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq);
    s_.qd += h / 6.0 * (k1.dqd + 2.0 * k2.dqd + 2.0 * k3.dqd + k4.dqd);
    s_.tau_m += h / 6.0 * (k1.dtau + 2.0 * k2.dtau + 2.0 * k3.dtau + k4.dtau);
    ++steps_;
    return s_.q.allFinite() && s_.qd.allFinite();
  }

  [[nodiscard]] const PlantState& state() const { return s_; }
  [[nodiscard]] const sim::RobotParams& params() const { return p_; }
  [[nodiscard]] long steps() const { return steps_; }

 private:
  struct Deriv {
    Vector3d dq, dqd, dtau;
  };
  static PlantState add(const PlantState& s, const Deriv& d, double h) {
    PlantState r;
    r.q = s.q + h * d.dq;
    r.qd = s.qd + h * d.dqd;
    r.tau_m = s.tau_m + h * d.dtau;
    return r;
  }
  bool deriv(const PlantState& s, const Vector3d& tau_c, Deriv& d) const {
    const auto fd = sim::forward_dynamics_fast(p_, s.q, s.qd, s.tau_m);
    if (!fd.ok()) return false;
    d.dq = s.qd;
    d.dqd = fd.qdd;
    d.dtau = (tau_c - s.tau_m) / kMotorLag;
    return true;
  }

  sim::RobotParams p_;
  PlantState s_;
  long steps_ = 0;
};

/// Statistics of one closed-loop run.
struct RunStats {
  double max_err = 0.0;      // m, max |Xd − X| over the motion part
  double mean_err = 0.0;     // m, mean over the motion part
  double max_tau_cmd = 0.0;  // N·m, largest |τc| commanded
  double max_tau_m = 0.0;    // N·m, largest |τm| applied (after the lag)
  bool ok = true;            // plant and kinematics stayed valid, no controller error
  bool controller_error = false;
  int saturated_cycles = 0;
  long samples = 0;
};

/// One controller cycle: (t, plant state sampled at t) -> torque command; sets `error` on refusal
/// and `saturated` when the controller limited its output.
using Controller =
    std::function<Vector3d(double t, const PlantState& s, bool& error, bool& saturated)>;

/// Runs the closed loop over the whole trajectory. `hook` (optional) is called after every plant step.
inline RunStats run_closed_loop(const RoundTrips& traj, Plant& plant, const Controller& ctl,
                                const std::function<void(double, const Plant&)>& hook = {}) {
  RunStats st;
  const double h = kControlPeriod / kSubsteps;
  const long cycles = static_cast<long>(std::llround(traj.duration() / kControlPeriod));
  double sum = 0.0;
  for (long k = 0; k < cycles; ++k) {
    const double t = static_cast<double>(k) * kControlPeriod;
    bool err = false, sat = false;
    const Vector3d tau_c = ctl(t, plant.state(), err, sat);
    if (err) st.controller_error = true;
    if (sat) ++st.saturated_cycles;
    if (!tau_c.allFinite()) {
      st.ok = false;
      return st;
    }
    st.max_tau_cmd = std::max(st.max_tau_cmd, tau_c.cwiseAbs().maxCoeff());
    for (int j = 1; j <= kSubsteps; ++j) {
      if (!plant.step(tau_c, h)) {
        st.ok = false;
        return st;
      }
      const double tj = t + j * h;
      if (hook) hook(tj, plant);
      st.max_tau_m = std::max(st.max_tau_m, plant.state().tau_m.cwiseAbs().maxCoeff());
      if (tj < traj.motion_start()) continue;
      const auto fk = sim::forward_kinematics(plant.params().geometry, plant.state().q);
      if (!fk.ok()) {
        st.ok = false;
        return st;
      }
      const double e = (traj.at(tj).X - fk.X).norm();
      st.max_err = std::max(st.max_err, e);
      sum += e;
      ++st.samples;
    }
  }
  st.mean_err = st.samples > 0 ? sum / static_cast<double>(st.samples) : 0.0;
  st.ok = st.ok && !st.controller_error;
  return st;
}

/// The ST computed-torque controller with the controller's own (mismatched) parameter set.
inline Controller make_ctc(deltaplc_st::FB_ComputedTorque& fb, const RoundTrips& traj) {
  fb.Enable = true;
  fb.Geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
  fb.Mass = deltaplc_st::F_DeltaMassSimController(9.81);
  return [&fb, &traj](double t, const PlantState& s, bool& error, bool& saturated) {
    const TaskPoint d = traj.at(t);
    fb.PosDes = to_vec(d.X);
    fb.VelDes = to_vec(d.Xd);
    fb.AccDes = to_vec(d.Xdd);
    fb.Q = to_joint(s.q);
    fb.Qd = to_joint(s.qd);
    fb.body();
    error = fb.Error;
    saturated = fb.Saturated;
    return from_joint(fb.Torque);
  };
}

/// The ST single-axis cascade (three FB_JointCascade instances) on the joint-space plan q_d = IK(X_d)
/// (ST F_DeltaIk); with `velocity_ff` the joint-rate plan J⁻¹·Ẋd is fed forward as VelFf (not part of
/// the thesis scheme). Bumpless start at the torque the motors hold at t = 0.
inline Controller make_cascade(deltaplc_st::FB_DeltaCascade3& fb, const RoundTrips& traj,
                               const deltaplc_st::ST_JointCascadeGains& gains, bool velocity_ff,
                               const Vector3d& track_torque) {
  fb.Enable = true;
  fb.Gains = gains;
  fb.TrackTorque = to_joint(track_torque);
  return [&fb, &traj, velocity_ff](double t, const PlantState& s, bool& error, bool& saturated) {
    static const deltaplc_st::ST_DeltaGeometry geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
    const TaskPoint d = traj.at(t);
    const auto ik = deltaplc_st::F_DeltaIk(geo, d.X(0), d.X(1), d.X(2));
    if (ik.Error != deltaplc_st::E_KinError::KinOk) {
      error = true;
      return Vector3d(Vector3d::Zero());
    }
    fb.PosDes = ik.Theta;
    Joint3 vff{};
    if (velocity_ff) {
      const auto kin = deltaplc_st::F_DeltaJacobian(geo, ik.Theta, to_vec(d.X));
      const auto sol = deltaplc_st::F_Mat3Solve(kin.J, to_vec(d.Xd), 1e-12);
      vff[1] = sol.V.X;
      vff[2] = sol.V.Y;
      vff[3] = sol.V.Z;
    }
    fb.VelFf = vff;
    fb.Q = to_joint(s.q);
    fb.Qd = to_joint(s.qd);
    fb.body();
    error = fb.Error;
    saturated = fb.Saturated;
    return from_joint(fb.Torque);
  };
}

}  // namespace deltaplc::control_test
