#include "deltaplc/sim/plant/plant.hpp"

#include <cmath>
#include <stdexcept>

#include "deltaplc/sim/kinematics.hpp"

namespace deltaplc::sim::plant {

using Eigen::Vector3d;

Vector3d robot_origin() { return {0.0, 0.0, 0.700}; }

Vector3d origin_joint_angles(const Geometry& g) {
  const IkResult ik = inverse_kinematics(g, robot_origin());
  if (!ik.ok()) throw std::invalid_argument("origin_joint_angles: the robot origin is unreachable");
  return ik.q;
}

PlantConfig plant_config(ParameterSet set, bool friction) {
  PlantConfig c;
  c.robot = plant_params(set, friction);
  c.initial_q = origin_joint_angles(c.robot.robot.geometry);
  return c;
}

namespace {

Cia402Drive make_drive(const PlantConfig& c, const DeltaRobot& r, int i) {
  return Cia402Drive(c.drive, c.robot.axes[i].motor.rated_torque, r.encoder(i).resolution(), c.robot.axes[i].brake);
}

}  // namespace

Plant::Plant(const PlantConfig& config)
    : config_(config),
      robot_(config.robot, config.initial_q, config.initial_qd),
      drives_{{make_drive(config, robot_, 0), make_drive(config, robot_, 1), make_drive(config, robot_, 2)}} {
  for (int i = 0; i < 3; ++i) {
    robot_.set_brake_engaged(i, drives_[i].brake_engaged());  // power-on: the brakes hold the initial pose
    drives_[i].publish(robot_.sensors(i));
  }
}

StepStatus Plant::step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return StepStatus::invalid_time_step;
  Vector3d torque;
  for (int i = 0; i < 3; ++i) {
    const DriveCommand c = drives_[i].cycle(rx_[i], robot_.sensors(i), dt);
    robot_.set_power_stage_enabled(i, c.power_stage);
    robot_.set_brake_engaged(i, c.brake_engaged);
    torque(i) = c.torque;
  }
  const StepStatus s = robot_.step(torque, dt);
  for (int i = 0; i < 3; ++i) drives_[i].publish(robot_.sensors(i));
  return s;
}

void Plant::inject_encoder_jump(int axis, std::int32_t counts) { robot_.inject_encoder_jump(axis, counts); }

Vector3d Plant::platform_position() const {
  const FkResult fk = forward_kinematics(config_.robot.robot.geometry, robot_.state().q);
  return fk.X;
}

}  // namespace deltaplc::sim::plant
