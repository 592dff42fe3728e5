// deltaplc::sim::plant — the simulated Delta robot as a controller sees it: three CiA 402 drives in
// CST mode (cia402.hpp) on the motors, encoders, switches and mechanism of DeltaRobot (delta_robot.hpp).
//
// One call of step() is one drive cycle (125 µs by default): every drive takes its RxPDO and runs its
// state machine, the robot is integrated over dt with the drives' torque commands, the sensors are
// sampled, and every drive publishes its TxPDO. So the TxPDO read after step() describes the state
// at the end of the step, and an RxPDO written before step() acts over that step.
// Holding brakes (BrakeParams, present by default): each drive switches its motor's brake
// (cia402.hpp), the robot's brake element follows the drive's brake_engaged() every cycle; from
// construction on the brakes grip, so the arms stay at initial_q until the drives are enabled.
#pragma once

#include <Eigen/Core>

#include <array>

#include "deltaplc/sim/plant/cia402.hpp"
#include "deltaplc/sim/plant/delta_robot.hpp"
#include "deltaplc/sim/plant/params.hpp"

namespace deltaplc::sim::plant {

/// The robot origin of the start-up sequence (digest §1), m.
[[nodiscard]] Eigen::Vector3d robot_origin();
/// Joint angles at the robot origin for a geometry (elbow-out inverse kinematics), rad.
[[nodiscard]] Eigen::Vector3d origin_joint_angles(const Geometry& g = Geometry{});

struct PlantConfig {
  RobotPlantParams robot = plant_params();  ///< parameter set, friction, motors, encoders, limits
  DriveParams drive{};                      ///< the same for the three drives
  Eigen::Vector3d initial_q = origin_joint_angles();  ///< anywhere within the end stops
  Eigen::Vector3d initial_qd = Eigen::Vector3d::Zero();
};

/// A config with the rigid-body parameters of `set`, friction on or off, everything else default.
[[nodiscard]] PlantConfig plant_config(ParameterSet set, bool friction);

class Plant {
 public:
  static constexpr double kDriveCycle = 125e-6;  ///< s

  /// Throws std::invalid_argument for an invalid configuration (see DeltaRobot, Cia402Drive).
  explicit Plant(const PlantConfig& config = PlantConfig{});

  /// One drive cycle of length dt (s).
  StepStatus step(double dt = kDriveCycle);

  [[nodiscard]] RxPdo& rxpdo(int axis) { return rx_[axis]; }
  [[nodiscard]] const RxPdo& rxpdo(int axis) const { return rx_[axis]; }
  void set_rxpdo(int axis, const RxPdo& rx) { rx_[axis] = rx; }
  [[nodiscard]] const TxPdo& txpdo(int axis) const { return drives_[axis].txpdo(); }

  /// The holding brake of one axis grips (as the drive switches it; false without a brake).
  [[nodiscard]] bool brake_engaged(int axis) const { return robot_.brake_engaged(axis); }
  [[nodiscard]] const DeltaRobot& robot() const { return robot_; }
  [[nodiscard]] DeltaRobot& robot() { return robot_; }
  [[nodiscard]] const Cia402Drive& drive(int axis) const { return drives_[axis]; }
  [[nodiscard]] Cia402Drive& drive(int axis) { return drives_[axis]; }
  [[nodiscard]] const RobotState& state() const { return robot_.state(); }
  [[nodiscard]] double time() const { return robot_.state().time; }
  [[nodiscard]] const PlantConfig& config() const { return config_; }
  /// Platform centre (m) of the true joint angles (forward kinematics; zero if it fails).
  [[nodiscard]] Eigen::Vector3d platform_position() const;

  // ---- fault injection, forwarded to the robot or the drive of one axis ----
  void inject_measurement_nan(int axis, bool on) { robot_.inject_measurement_nan(axis, on); }
  void inject_encoder_jump(int axis, std::int32_t counts);
  void inject_drive_saturation(int axis, std::uint16_t permille) { drives_[axis].inject_torque_limit(permille); }
  void clear_drive_saturation(int axis) { drives_[axis].clear_torque_limit(); }
  void inject_drive_fault(int axis, std::uint16_t error_code, bool persistent = false) {
    drives_[axis].inject_fault(error_code, persistent);
  }
  void clear_drive_fault_condition(int axis) { drives_[axis].clear_fault_condition(); }

 private:
  PlantConfig config_;
  DeltaRobot robot_;
  std::array<Cia402Drive, 3> drives_;
  std::array<RxPdo, 3> rx_{};
};

}  // namespace deltaplc::sim::plant
