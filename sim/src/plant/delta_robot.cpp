#include "deltaplc/sim/plant/delta_robot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "deltaplc/sim/dynamics.hpp"
#include "kernel_impl.hpp"

namespace deltaplc::sim::plant {

using Eigen::Vector3d;

namespace {

void check_params(const RobotPlantParams& p) {
  if (!(p.max_substep > 0.0) || !std::isfinite(p.max_substep))
    throw std::invalid_argument("DeltaRobot: max_substep must be positive");
  if (!(p.coulomb_velocity > 0.0)) throw std::invalid_argument("DeltaRobot: coulomb_velocity must be positive");
  for (const AxisParams& a : p.axes) {
    if (!(a.motor.lag_time_constant >= 0.0)) throw std::invalid_argument("DeltaRobot: negative lag");
    if (!(a.motor.peak_torque() > 0.0)) throw std::invalid_argument("DeltaRobot: peak torque must be positive");
    const JointLimits& l = a.limits;
    if (!(l.lower_stop < l.upper_stop)) throw std::invalid_argument("DeltaRobot: lower_stop >= upper_stop");
    if (!(l.stop_stiffness >= 0.0) || !(l.stop_damping >= 0.0))
      throw std::invalid_argument("DeltaRobot: negative end-stop constants");
    const BrakeParams& b = a.brake;
    if (b.present && !(b.holding_torque > 0.0 && b.kinetic_torque > 0.0 && b.kinetic_torque <= b.holding_torque &&
                       b.stiffness > 0.0 && b.damping >= 0.0 && b.stick_velocity >= 0.0 &&
                       b.engage_delay >= 0.0 && b.release_delay >= 0.0))
      throw std::invalid_argument("DeltaRobot: bad brake parameters");
  }
}

}  // namespace

DeltaRobot::DeltaRobot(const RobotPlantParams& params, const Vector3d& q0, const Vector3d& qd0)
    : p_(params), kernel_(params.robot) {
  check_params(p_);
  kv_ = p_.robot.friction.Kv;
  fc_ = p_.robot.friction.Fc;
  inv_eps_ = 1.0 / p_.coulomb_velocity;
  if (!q0.allFinite() || !qd0.allFinite()) throw std::invalid_argument("DeltaRobot: non-finite initial state");
  for (int i = 0; i < 3; ++i) {
    const JointLimits& l = p_.axes[i].limits;
    if (q0(i) < l.lower_stop || q0(i) > l.upper_stop)
      throw std::invalid_argument("DeltaRobot: initial joint angle outside the end stops");
    encoders_[i] = IncrementalEncoder(p_.axes[i].encoder, p_.robot.gear_ratio, q0(i));
  }
  if (!forward_dynamics_fast(p_.robot, q0, qd0, Vector3d::Zero()).ok())
    throw std::invalid_argument("DeltaRobot: initial pose is singular or not assembled");
  state_.q = q0;
  state_.qd = qd0;
  // sensors at t = 0: the power-on readings, zero velocity
  for (int i = 0; i < 3; ++i) {
    AxisSensors& s = sensors_[i];
    const IncrementalEncoder& e = encoders_[i];
    const JointLimits& l = p_.axes[i].limits;
    s.position_counts = e.count();
    s.position = e.line_angle(e.homed_line());
    s.index = e.index();
    s.negative_limit = q0(i) <= l.negative_switch;
    s.positive_limit = q0(i) >= l.positive_switch;
  }
}

void DeltaRobot::set_power_stage_enabled(int axis, bool on) {
  enabled_[axis] = on;
  if (!on) {
    state_.motor_torque(axis) = 0.0;
    sensors_[axis].motor_torque = 0.0;
  }
}

void DeltaRobot::set_brake_engaged(int axis, bool engaged) {
  if (!p_.axes[axis].brake.present) return;
  if (engaged && !brake_on_[axis]) {  // grips where it is; slips if the joint moves
    state_.brake_anchor(axis) = state_.q(axis);
    brake_slipping_[axis] = std::abs(state_.qd(axis)) >= p_.axes[axis].brake.stick_velocity;
  }
  brake_on_[axis] = engaged;
  if (!engaged) brake_bound_[axis] = 0.0;
}

void DeltaRobot::update_brake_bounds() {
  for (int i = 0; i < 3; ++i) {
    const BrakeParams& b = p_.axes[i].brake;
    if (brake_slipping_[i] && std::abs(state_.qd(i)) < b.stick_velocity) brake_slipping_[i] = false;
    brake_bound_[i] = !brake_on_[i] ? 0.0 : brake_slipping_[i] ? b.kinetic_torque : b.holding_torque;
  }
}

void DeltaRobot::drag_brake_anchors() {
  for (int i = 0; i < 3; ++i) {
    if (!brake_on_[i]) continue;
    const double reach = brake_bound_[i] / p_.axes[i].brake.stiffness;  // largest spring deflection
    const double d = state_.q(i) - state_.brake_anchor(i);
    if (std::abs(d) <= reach) continue;
    state_.brake_anchor(i) = state_.q(i) - (d > 0.0 ? reach : -reach);
    brake_slipping_[i] = true;
  }
}

Vector3d DeltaRobot::brake_torque() const {
  Vector3d tau = Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const BrakeParams& b = p_.axes[i].brake;
    if (!brake_on_[i]) continue;
    const double bound = brake_slipping_[i] ? b.kinetic_torque : b.holding_torque;
    tau(i) = -std::clamp(b.stiffness * (state_.q(i) - state_.brake_anchor(i)) + b.damping * state_.qd(i), -bound, bound);
  }
  return tau;
}

void DeltaRobot::inject_measurement_nan(int axis, bool on) {
  nan_[axis] = on;
  if (on) {
    sensors_[axis].position = std::numeric_limits<double>::quiet_NaN();
    sensors_[axis].velocity = std::numeric_limits<double>::quiet_NaN();
  }
}

void DeltaRobot::inject_encoder_jump(int axis, std::int32_t counts) {
  encoders_[axis].add_jump(counts);
  sensors_[axis].position_counts = encoders_[axis].count();
}

Vector3d DeltaRobot::passive_torque(const Vector3d& q, const Vector3d& qd) const {
  Vector3d tau;
  for (int i = 0; i < 3; ++i) tau(i) = passive_torque_axis(i, q(i), qd(i));
  return tau;
}

Vector3d DeltaRobot::friction_torque() const {
  const double Kv = p_.robot.friction.Kv, Fc = p_.robot.friction.Fc;
  Vector3d tau;
  for (int i = 0; i < 3; ++i)
    tau(i) = -Kv * state_.qd(i) - Fc * std::clamp(state_.qd(i) / p_.coulomb_velocity, -1.0, 1.0);
  return tau;
}

Vector3d DeltaRobot::end_stop_torque() const {
  Vector3d tau;
  for (int i = 0; i < 3; ++i) {  // the end-stop part of passive_torque_axis alone
    const JointLimits& l = p_.axes[i].limits;
    const double q = state_.q(i), qd = state_.qd(i);
    tau(i) = q < l.lower_stop   ? std::max(0.0, l.stop_stiffness * (l.lower_stop - q) - l.stop_damping * qd)
             : q > l.upper_stop ? -std::max(0.0, l.stop_stiffness * (q - l.upper_stop) + l.stop_damping * qd)
                                : 0.0;
  }
  return tau;
}

double DeltaRobot::mechanical_energy() const {
  return kinetic_energy(p_.robot, state_.q, state_.qd).value + potential_energy(p_.robot, state_.q).value;
}

namespace {

/// sin, cos of q + δ from s = sin q, c = cos q: angle addition with Taylor series of sin δ, cos δ − 1
/// (exact to double precision for |δ| ≤ 0.01: the first omitted terms are < 3e-24); larger δ
/// (huge speeds or sub-steps) falls back to std::sin / std::cos.
inline void shifted_sincos(double q, double s, double c, double d, double& s_out, double& c_out) {
  if (std::abs(d) <= 0.01) {
    // Horner forms of δ − δ³/3! + δ⁵/5! − δ⁷/7! and −δ²/2! + δ⁴/4! − δ⁶/6! + δ⁸/8! (multiplications by
    // the reciprocal constants: no divisions in the inner loop)
    constexpr double k6 = 1.0 / 6.0, k20 = 1.0 / 20.0, k42 = 1.0 / 42.0;
    constexpr double k12 = 1.0 / 12.0, k30 = 1.0 / 30.0, k56 = 1.0 / 56.0;
    const double d2 = d * d;
    const double sd = d * (1.0 - d2 * k6 * (1.0 - d2 * k20 * (1.0 - d2 * k42)));
    const double cdm1 = -0.5 * d2 * (1.0 - d2 * k12 * (1.0 - d2 * k30 * (1.0 - d2 * k56)));
    s_out = s + (s * cdm1 + c * sd);
    c_out = c + (c * cdm1 - s * sd);
  } else {
    s_out = std::sin(q + d);
    c_out = std::cos(q + d);
  }
}

}  // namespace

bool DeltaRobot::acceleration(const Vector3d& q, const Vector3d& qd, const Vector3d& tau_motor,
                              Vector3d& qdd) const {
  const ForwardDynamicsResult r = forward_dynamics_fast(p_.robot, q, qd, tau_motor + passive_torque(q, qd));
  qdd = r.qdd;
  return r.ok();
}

void DeltaRobot::update_lag_factors(double h) {  // e^(−h/2T), e^(−h/T), only when h changes
  cached_h_ = h;
  for (int i = 0; i < 3; ++i) {
    const double T = p_.axes[i].motor.lag_time_constant;
    lag_start_(i) = T > 0.0 ? 1.0 : 0.0;  // an ideal motor has the new torque from t0+
    lag_half_(i) = T > 0.0 ? std::exp(-0.5 * h / T) : 0.0;
    lag_full_(i) = T > 0.0 ? std::exp(-h / T) : 0.0;
  }
}

bool DeltaRobot::rk4(double h, const Vector3d& u) {
  if (h != cached_h_) update_lag_factors(h);
  if (!p_.use_reference_dynamics) return rk4_kernel(h, u);
  // motor torque at the stage times t0, t0 + h/2, t0 + h (exact solution of the lag under ZOH)
  const Vector3d d = state_.motor_torque - u;
  const Vector3d t_start = u + d.cwiseProduct(lag_start_);
  const Vector3d t_mid = u + d.cwiseProduct(lag_half_);
  const Vector3d t_end = u + d.cwiseProduct(lag_full_);
  const Vector3d& q = state_.q;
  const Vector3d& v = state_.qd;
  Vector3d a1, a2, a3, a4;
  Vector3d v2, v3, v4;
  if (!acceleration(q, v, t_start, a1)) return false;
  v2 = v + 0.5 * h * a1;
  if (!acceleration(q + 0.5 * h * v, v2, t_mid, a2)) return false;
  v3 = v + 0.5 * h * a2;
  if (!acceleration(q + 0.5 * h * v2, v3, t_mid, a3)) return false;
  v4 = v + h * a3;
  if (!acceleration(q + h * v3, v4, t_end, a4)) return false;
  const Vector3d q_new = q + (h / 6.0) * (v + 2.0 * v2 + 2.0 * v3 + v4);
  const Vector3d v_new = v + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  if (!q_new.allFinite() || !v_new.allFinite()) return false;
  state_.q = q_new;
  state_.qd = v_new;
  state_.motor_torque = t_end;
  state_.time += h;
  return true;
}

// The plant kernel path of rk4: the same operations as the Eigen path above (same order, so the
// same rounding) on plain arrays, sin/cos of q once and the stages' by angle addition, the passive
// torques and the kernel inlined (kernel_impl.hpp).
bool DeltaRobot::rk4_kernel(double h, const Vector3d& u) {
  const double hh = 0.5 * h, h6 = h / 6.0;
  double q[3], v[3], s0[3], c0[3], t_start[3], t_mid[3], t_end[3];
  for (int i = 0; i < 3; ++i) {
    q[i] = state_.q(i);
    v[i] = state_.qd(i);
    s0[i] = std::sin(q[i]);
    c0[i] = std::cos(q[i]);
    const double d = state_.motor_torque(i) - u(i);
    t_start[i] = u(i) + d * lag_start_(i);
    t_mid[i] = u(i) + d * lag_half_(i);
    t_end[i] = u(i) + d * lag_full_(i);
  }
  // one stage: acceleration at q + dq, velocity vs, motor torque tm
  const auto stage = [&](const double* dq, const double* vs, const double* tm, double* acc) {
    double s[3], c[3], tau[3];
    for (int i = 0; i < 3; ++i) {
      shifted_sincos(q[i], s0[i], c0[i], dq[i], s[i], c[i]);
      tau[i] = tm[i] + passive_torque_axis(i, q[i] + dq[i], vs[i]);
    }
    return detail::forward_acceleration_impl(kernel_, s, c, vs, tau, acc);
  };
  double a1[3], a2[3], a3[3], a4[3], v2[3], v3[3], v4[3], dq[3];
  {
    double tau[3];
    for (int i = 0; i < 3; ++i) tau[i] = t_start[i] + passive_torque_axis(i, q[i], v[i]);
    if (!detail::forward_acceleration_impl(kernel_, s0, c0, v, tau, a1)) return false;
  }
  for (int i = 0; i < 3; ++i) {
    v2[i] = v[i] + hh * a1[i];
    dq[i] = hh * v[i];
  }
  if (!stage(dq, v2, t_mid, a2)) return false;
  for (int i = 0; i < 3; ++i) {
    v3[i] = v[i] + hh * a2[i];
    dq[i] = hh * v2[i];
  }
  if (!stage(dq, v3, t_mid, a3)) return false;
  for (int i = 0; i < 3; ++i) {
    v4[i] = v[i] + h * a3[i];
    dq[i] = h * v3[i];
  }
  if (!stage(dq, v4, t_end, a4)) return false;
  double q_new[3], v_new[3];
  bool finite = true;
  for (int i = 0; i < 3; ++i) {
    q_new[i] = q[i] + h6 * (((v[i] + 2.0 * v2[i]) + 2.0 * v3[i]) + v4[i]);
    v_new[i] = v[i] + h6 * (((a1[i] + 2.0 * a2[i]) + 2.0 * a3[i]) + a4[i]);
    finite = finite && std::isfinite(q_new[i]) && std::isfinite(v_new[i]);
  }
  if (!finite) return false;
  for (int i = 0; i < 3; ++i) {
    state_.q(i) = q_new[i];
    state_.qd(i) = v_new[i];
    state_.motor_torque(i) = t_end[i];
  }
  state_.time += h;
  return true;
}

StepStatus DeltaRobot::step(const Vector3d& torque_command, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return StepStatus::invalid_time_step;
  Vector3d u;
  for (int i = 0; i < 3; ++i) {
    const double peak = p_.axes[i].motor.peak_torque();
    const double c = std::isfinite(torque_command(i)) ? torque_command(i) : 0.0;
    saturated_[i] = enabled_[i] && std::abs(c) > peak;
    u(i) = enabled_[i] ? std::clamp(c, -peak, peak) : 0.0;
    if (!enabled_[i]) state_.motor_torque(i) = 0.0;
  }
  const int n = std::max(1, static_cast<int>(std::ceil(dt / p_.max_substep - 1e-9)));
  const double h = dt / n;
  const RobotState saved = state_;
  const std::array<bool, 3> saved_slipping = brake_slipping_;
  for (int k = 0; k < n; ++k) {
    update_brake_bounds();
    if (!rk4(h, u)) {
      state_ = saved;
      brake_slipping_ = saved_slipping;
      return StepStatus::dynamics_failed;
    }
    drag_brake_anchors();
  }
  sample(dt);
  return StepStatus::ok;
}

void DeltaRobot::sample(double dt) {
  for (int i = 0; i < 3; ++i) {
    IncrementalEncoder& e = encoders_[i];
    e.sample(state_.q(i), dt);
    AxisSensors& s = sensors_[i];
    const JointLimits& l = p_.axes[i].limits;
    s.position_counts = e.count();
    s.velocity_counts = e.velocity();
    if (nan_[i]) {
      s.position = s.velocity = std::numeric_limits<double>::quiet_NaN();
    } else {
      s.position = e.line_angle(e.homed_line());
      s.velocity = static_cast<double>(e.velocity()) * e.resolution();
    }
    s.index = e.index();
    s.index_latched = e.index_latched();
    if (e.index_latched()) s.index_latch_count = e.index_latch_count();
    s.negative_limit = state_.q(i) <= l.negative_switch;
    s.positive_limit = state_.q(i) >= l.positive_switch;
    s.motor_torque = state_.motor_torque(i);
    s.saturated = saturated_[i];
    s.at_end_stop = state_.q(i) < l.lower_stop || state_.q(i) > l.upper_stop;
  }
}

}  // namespace deltaplc::sim::plant
