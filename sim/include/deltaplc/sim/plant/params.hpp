// deltaplc::sim::plant — parameters of the simulated robot: motors and reducers, encoders, joint
// limits (end stops, limit switches), on top of the rigid-body parameters of deltaplc/sim/params.hpp.
//
// Units: SI at the JOINT (output side of the reducer) unless a name says otherwise: N·m, rad, rad/s.
// Encoder quantities are in counts of the motor-shaft encoder (131072 per motor revolution).
// Sources: thesis digest §1 (Sanyo R2AA08075F, 131072 P/R, 16:1, rated output torque 36.358 N·m,
// limit 1.5 × rated), §3.3 (first-order motor lag, 1 ms), table 3-2 (Kv = 2.3, Fc = 1.3). The joint
// range, the switch and index positions, the end-stop constants and the holding brakes are this
// model's choices (the thesis gives none); they are documented in sim/README.md.
#pragma once

#include <array>
#include <cstdint>

#include "deltaplc/sim/params.hpp"

namespace deltaplc::sim::plant {

/// Motor + drive power stage seen at the joint: τ = lag(clamp(τ_cmd, ±peak)).
struct MotorParams {
  double rated_torque = 36.358;     ///< rated torque at the joint (N·m): motor rated × 16 (§1)
  double peak_torque_factor = 1.5;  ///< saturation of the power stage, × rated (54.537 N·m)
  double lag_time_constant = 1e-3;  ///< first-order lag of the torque (current) loop (s); 0 = ideal

  [[nodiscard]] constexpr double peak_torque() const { return rated_torque * peak_torque_factor; }
};

/// Incremental encoder on the motor shaft (before the reducer).
struct EncoderParams {
  std::int32_t counts_per_rev = 131072;  ///< counts per MOTOR revolution
  std::int32_t initial_count = 0;        ///< count reported at power-on (position actual at t = 0)
  /// Joint angle (rad) of one index mark; the marks repeat every motor revolution, i.e. every
  /// 2π/N rad of joint angle. Default: half a motor turn past the negative limit switch.
  double index_angle = -0.45;
  std::int32_t index_width = 2048;  ///< counts during which the index signal is high after a mark
  int velocity_window = 1;          ///< velocity = Δcount over this many samples (1 … 16)
};

/// Joint range: stiff, damped end stops and the limit switches inside them.
/// θ is positive DOWNWARD (kinematics.hpp), so the negative stop holds the arm up.
struct JointLimits {
  double lower_stop = -0.75;      ///< mechanical end stop, negative side (rad, ≈ −43.0°)
  double upper_stop = 1.75;       ///< mechanical end stop, positive side (rad, ≈ 100.3°)
  double negative_switch = -0.65; ///< negative (lower) limit switch is ON for θ ≤ this (rad)
  double positive_switch = 1.65;  ///< positive limit switch is ON for θ ≥ this (rad)
  double stop_stiffness = 2.0e6;  ///< end-stop spring (N·m/rad), acts on the penetration only
  double stop_damping = 900.0;    ///< end-stop damper (N·m·s/rad); the contact only ever pushes
};

/// Spring-applied holding brake on the motor shaft, switched by the drive (cia402.hpp): engaged
/// whenever its coil is not powered. Torques at the joint (motor brake × 16). In the mechanism it
/// is a stick–slip element (delta_robot.hpp): a stiff spring-damper anchored where the brake
/// gripped, saturating at the static holding torque while it sticks; once the load breaks it loose
/// it slips at the kinetic torque (the anchor is dragged along) until |q̇| < stick_velocity.
/// Sizing: the worst static gravity torque over the whole joint box is 10.97 N·m for the robot
/// (table 5-1) and 13.57 N·m for the sim study's plant column; 40 N·m (2.5 N·m at the motor, a
/// usual brake for a 750 W servo) is 3.6× / 2.9× that, the kinetic 32 N·m still 2.9× / 2.4×.
struct BrakeParams {
  bool present = true;
  double holding_torque = 40.0;  ///< static friction torque while held (N·m)
  double kinetic_torque = 32.0;  ///< friction torque while slipping (N·m), ≤ holding_torque
  double engage_delay = 30e-3;   ///< coil off → brake grips (s): the drive keeps holding meanwhile
  double release_delay = 50e-3;  ///< coil on → brake open (s): the drive waits before torque
  double stiffness = 2.0e6;      ///< stick spring (N·m/rad): ω·h ≤ 0.46 at 125 µs, like the end stop
  double damping = 1000.0;       ///< stick damper (N·m·s/rad): ζ ≈ 0.9 at the smallest inertia 0.166 kg·m²
  double stick_velocity = 0.01;  ///< a slipping brake sticks again below this |q̇| (rad/s)
};

struct AxisParams {
  MotorParams motor{};
  EncoderParams encoder{};
  JointLimits limits{};
  BrakeParams brake{};
};

/// Everything DeltaRobot needs.
struct RobotPlantParams {
  RobotParams robot = robot_params();  ///< rigid body, gear ratio, friction (Kv, Fc), gravity
  std::array<AxisParams, 3> axes{};
  /// Coulomb friction Fc·sgn(q̇) is regularised as Fc·clamp(q̇/ε, −1, 1) with this ε (rad/s).
  double coulomb_velocity = 2e-3;
  /// Largest RK4 step (s): step(dt) takes ceil(dt / max_substep) equal sub-steps.
  double max_substep = 125e-6;
  /// Integrate with sim::forward_dynamics_fast instead of the plant's scalar kernel (kernel.hpp):
  /// the same equations, for cross-checking; slower.
  bool use_reference_dynamics = false;
};

/// Which rigid-body parameter column drives the plant (digest §2 table).
enum class ParameterSet : std::uint8_t {
  robot,           ///< the real robot, tables 3-2 / 5-1 (robot_params())
  sim_plant,       ///< simulation study, "plant" column of table 3-1 (sim_plant_params())
  sim_controller,  ///< simulation study, "controller" column (for model-mismatch experiments)
};

/// Rigid-body parameters of `set`; with `friction` the joint friction of table 3-2 (Kv = 2.3,
/// Fc = 1.3) is used whatever the set, without it friction is zero.
[[nodiscard]] RobotPlantParams plant_params(ParameterSet set = ParameterSet::robot,
                                            bool friction = true);

}  // namespace deltaplc::sim::plant
