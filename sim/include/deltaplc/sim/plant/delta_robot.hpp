// deltaplc::sim::plant — the robot as the drives' power stages see it: three motors with reducers,
// joint friction and end stops, on the rigid-body model of deltaplc/sim/dynamics.hpp. Plain C++ API:
// torque commands (N·m at the joints) in, step(dt), state and sensors out. No bus, no CiA 402: that
// is cia402.hpp / plant.hpp on top of this.
//
// Per joint i the equation of motion is
//   M(q) q̈ + h(q, q̇) + G(q) = τm − Kv·q̇ − Fc·clamp(q̇/ε, −1, 1) + τstop(q, q̇),
//   T·τ̇m = clamp(u, ±τpeak) − τm            (T = lag_time_constant; T = 0: τm = clamp(u))
// with u the torque command held constant over the step (zero-order hold, as a drive's torque
// set-point is). The lag is integrated exactly, τm(t) = ū + (τm0 − ū)·e^(−t/T), and fed to the
// mechanics at every RK4 stage; q, q̇ are integrated by the classical fixed-step RK4 with the
// reference model's closed-form forward dynamics (forward_dynamics_fast, or its scalar twin in
// kernel.hpp — the default, ≈ 3.5× faster per call), ceil(dt / max_substep) equal sub-steps per step (one at
// 125 µs).
// End stop (each side): penetration δ ≥ 0 past the stop, τstop = push·max(0, k·δ + c·δ̇) — a stiff
// spring-damper that only pushes (no sticking). With the defaults (k = 2e6 N·m/rad, c = 900
// N·m·s/rad, M ≥ 0.166 kg·m² in the joint range) ω·h ≤ 0.44 at 125 µs, well inside RK4's stability
// region; a stop hit at the maximum joint speed (39.3 rad/s) penetrates ≈ 5 mrad (measured).
// When a drive's power stage is off (set_power_stage_enabled(i, false)) that motor's torque is zero
// at once, and the lag restarts from zero when it is enabled again.
// Holding brake (params.hpp BrakeParams; the drive switches it: set_brake_engaged): while engaged,
//   τbrake = −clamp(kb·(q − qa) + cb·q̇, ±Tb),  qa the anchor (where the brake gripped). After every
// sub-step the anchor is dragged so that |kb·(q − qa)| ≤ Tb: an elasto-plastic stick–slip element.
// Sticking, Tb = the holding torque: held, deflection τload/kb, no creep. A drag (the load broke it
// loose, or it was engaged on a moving joint, |q̇| ≥ stick_velocity) makes it slip: Tb = the kinetic
// torque against the motion, until |q̇| < stick_velocity at the start of a sub-step (sticks again). Lipschitz in (q, q̇) and constant parameters within a sub-step (RK4-friendly), passive (the
// spring stores ≤ Tb²/2kb = 0.4 mJ, the anchor drag and the damper only dissipate), deterministic.
// Released (the default at construction, so that the bare mechanism is unbraked; Plant engages the
// brakes from power-on through its drives) or absent: no term at all.
//
// Sensors are sampled at the end of each step (the drive samples once per drive cycle): the
// encoder (encoder.hpp), the limit switches from the true joint angle, and the actual motor torque.
// Everything is deterministic: no randomness, no clocks, no threads, no global state — the same
// inputs give the same trajectory bit for bit (with the same binary: libm and compiler flags matter).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>

#include "deltaplc/sim/plant/encoder.hpp"
#include "deltaplc/sim/plant/kernel.hpp"
#include "deltaplc/sim/plant/params.hpp"

namespace deltaplc::sim::plant {

/// The true (unmeasured) state.
struct RobotState {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();             ///< joint angles (rad)
  Eigen::Vector3d qd = Eigen::Vector3d::Zero();            ///< joint velocities (rad/s)
  Eigen::Vector3d motor_torque = Eigen::Vector3d::Zero();  ///< torque the motors apply at the joints (N·m)
  Eigen::Vector3d brake_anchor = Eigen::Vector3d::Zero();  ///< stick position of each engaged brake (rad)
  double time = 0.0;                                       ///< s since construction
};

/// What one axis's drive can read (sampled at the end of the last step).
struct AxisSensors {
  std::int32_t position_counts = 0;   ///< incremental encoder count (wraps modulo 2³²)
  std::int32_t velocity_counts = 0;   ///< counts/s, differenced over the encoder's velocity window
  /// Quantised joint angle as a perfectly homed drive reads it, line_angle(homed line) (rad), and
  /// the differenced velocity (rad/s). NaN while a NaN fault is injected.
  double position = 0.0;
  double velocity = 0.0;
  bool negative_limit = false;        ///< θ ≤ negative_switch
  bool positive_limit = false;        ///< θ ≥ positive_switch
  bool index = false;                 ///< index signal level
  bool index_latched = false;         ///< an index mark was crossed during the last step
  std::int32_t index_latch_count = 0; ///< count of the last mark crossed (valid once latched)
  double motor_torque = 0.0;          ///< actual motor torque at the joint (N·m), the lagged value
  bool saturated = false;             ///< the last command exceeded the peak torque
  bool at_end_stop = false;           ///< the joint is past one of its end stops
};

enum class StepStatus : std::uint8_t {
  ok = 0,
  invalid_time_step,  ///< dt not finite or ≤ 0: nothing happened
  dynamics_failed,    ///< forward dynamics failed (singular/unreachable): the state is left unchanged
};

class DeltaRobot {
 public:
  /// Throws std::invalid_argument if q0 lies outside the end stops or a parameter is invalid.
  DeltaRobot(const RobotPlantParams& params, const Eigen::Vector3d& q0,
             const Eigen::Vector3d& qd0 = Eigen::Vector3d::Zero());

  /// Advance by dt (s) with the torque commands u (N·m at the joints, held over dt). A non-finite
  /// command is treated as zero.
  StepStatus step(const Eigen::Vector3d& torque_command, double dt);

  [[nodiscard]] const RobotState& state() const { return state_; }
  [[nodiscard]] const AxisSensors& sensors(int axis) const { return sensors_[axis]; }
  [[nodiscard]] const std::array<AxisSensors, 3>& sensors() const { return sensors_; }
  [[nodiscard]] const IncrementalEncoder& encoder(int axis) const { return encoders_[axis]; }
  [[nodiscard]] const RobotPlantParams& params() const { return p_; }

  /// Power stage of one motor (a drive switches it): off → zero torque.
  void set_power_stage_enabled(int axis, bool on);
  [[nodiscard]] bool power_stage_enabled(int axis) const { return enabled_[axis]; }
  /// Holding brake of one joint, mechanically engaged or open (the drive models its delays). On
  /// engaging, the brake grips at the current angle. Ignored for an axis without a brake.
  void set_brake_engaged(int axis, bool engaged);
  [[nodiscard]] bool brake_engaged(int axis) const { return brake_on_[axis]; }
  /// The engaged brake slips (kinetic torque) rather than sticks.
  [[nodiscard]] bool brake_slipping(int axis) const { return brake_on_[axis] && brake_slipping_[axis]; }

  /// Kinetic + potential energy of the rigid body (J); motor and lag carry no energy here.
  [[nodiscard]] double mechanical_energy() const;
  /// Friction, end-stop and holding-brake torques at the current state (N·m at the joints).
  [[nodiscard]] Eigen::Vector3d friction_torque() const;
  [[nodiscard]] Eigen::Vector3d end_stop_torque() const;
  [[nodiscard]] Eigen::Vector3d brake_torque() const;

  // ---- fault injection (for tests of the controller) ----
  /// NaN in the SI measurement of one axis (position and velocity) while on.
  void inject_measurement_nan(int axis, bool on);
  /// The encoder count of one axis jumps by `counts` (a corrupted reading that stays offset).
  void inject_encoder_jump(int axis, std::int32_t counts);

 private:
  bool acceleration(const Eigen::Vector3d& q, const Eigen::Vector3d& qd, const Eigen::Vector3d& tau_motor,
                    Eigen::Vector3d& qdd) const;
  [[nodiscard]] Eigen::Vector3d passive_torque(const Eigen::Vector3d& q, const Eigen::Vector3d& qd) const;
  /// Friction + end stop + brake of one joint (N·m): −Kv q̇ − Fc clamp(q̇/ε, ±1) + τstop + τbrake.
  [[nodiscard]] double passive_torque_axis(int i, double q, double qd) const {
    double t = -kv_ * qd - fc_ * std::clamp(qd * inv_eps_, -1.0, 1.0);
    if (brake_bound_[i] > 0.0) t -= brake_axis(i, q, qd);
    const JointLimits& l = p_.axes[i].limits;
    if (q < l.lower_stop) {  // pushes toward +θ
      t += std::max(0.0, l.stop_stiffness * (l.lower_stop - q) - l.stop_damping * qd);
    } else if (q > l.upper_stop) {  // pushes toward −θ
      t -= std::max(0.0, l.stop_stiffness * (q - l.upper_stop) + l.stop_damping * qd);
    }
    return t;
  }
  [[nodiscard]] double brake_axis(int i, double q, double qd) const {  // −τbrake while engaged
    const BrakeParams& b = p_.axes[i].brake;
    return std::clamp(b.stiffness * (q - state_.brake_anchor(i)) + b.damping * qd, -brake_bound_[i], brake_bound_[i]);
  }
  void update_brake_bounds();  // Tb of each engaged brake for the next sub-step
  void drag_brake_anchors();   // after a sub-step: |kb (q − qa)| ≤ Tb
  void update_lag_factors(double h);
  bool rk4(double h, const Eigen::Vector3d& u);
  bool rk4_kernel(double h, const Eigen::Vector3d& u);
  void sample(double dt);

  RobotPlantParams p_;
  DynamicsCoefficients kernel_;
  RobotState state_;
  std::array<IncrementalEncoder, 3> encoders_;
  std::array<AxisSensors, 3> sensors_{};
  std::array<bool, 3> enabled_{{true, true, true}};
  std::array<bool, 3> nan_{{false, false, false}};
  std::array<bool, 3> saturated_{{false, false, false}};
  std::array<bool, 3> brake_on_{{false, false, false}};
  std::array<double, 3> brake_bound_{{0.0, 0.0, 0.0}};  // Tb of the current sub-step, 0 while released
  std::array<bool, 3> brake_slipping_{{false, false, false}};
  double kv_ = 0.0, fc_ = 0.0, inv_eps_ = 0.0;  // friction constants (Kv, Fc, 1/ε)
  // cached lag factors for the last sub-step length
  double cached_h_ = -1.0;
  Eigen::Vector3d lag_start_ = Eigen::Vector3d::Zero(), lag_half_ = Eigen::Vector3d::Zero(), lag_full_ = Eigen::Vector3d::Zero();
};

}  // namespace deltaplc::sim::plant
