// DeltaRobot (plain C++ plant API): energy consistency of the integration, the motor lag and
// saturation, friction, the end stops.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "deltaplc/sim/dynamics.hpp"
#include "deltaplc/sim/plant/delta_robot.hpp"
#include "sampling.hpp"

namespace deltaplc::sim::plant {
namespace {

using Eigen::Vector3d;
constexpr double kDt = 125e-6;

/// Motors ideal (no lag), no friction.
RobotPlantParams ideal_params(ParameterSet set = ParameterSet::sim_plant) {
  RobotPlantParams p = plant_params(set, false);
  for (AxisParams& a : p.axes) a.motor.lag_time_constant = 0.0;
  return p;
}

/// Symmetric hanging equilibrium (all θ equal, zero torque): the minimum of V along θ1 = θ2 = θ3.
double hanging_angle(const RobotParams& p) {
  double lo = 1.2, hi = 1.75;  // gravity torque changes sign in between (checked below)
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    const double g = inverse_dynamics_fast(p, Vector3d::Constant(mid), Vector3d::Zero(), Vector3d::Zero()).gravity(0);
    (g < 0.0 ? lo : hi) = mid;  // ∂V/∂θ < 0 below the minimum
  }
  return 0.5 * (lo + hi);
}

struct Drift {
  double max_abs = 0.0, max_kinetic = 0.0;
  bool touched_stop = false, ok = true;
};

/// Constant torque u (lag off, friction off): H = T + V − uᵀq is conserved.
Drift run_conserved(const RobotPlantParams& p, const Vector3d& q0, const Vector3d& qd0, const Vector3d& u,
                    int steps) {
  DeltaRobot r(p, q0, qd0);
  const auto H = [&] { return r.mechanical_energy() - u.dot(r.state().q); };
  const double H0 = H();
  Drift d;
  for (int k = 0; k < steps; ++k) {
    if (r.step(u, kDt) != StepStatus::ok) {
      d.ok = false;
      return d;
    }
    d.max_abs = std::max(d.max_abs, std::abs(H() - H0));
    d.max_kinetic = std::max(d.max_kinetic, kinetic_energy(p.robot, r.state().q, r.state().qd).value);
    for (int i = 0; i < 3; ++i) d.touched_stop = d.touched_stop || r.sensors(i).at_end_stop;
  }
  return d;
}

// Torque off, lag and friction disabled: 1 s (8000 steps) of free swinging about the hanging
// equilibrium, both parameter columns of the sim study. Same bound as the bare model's test
// (tests/sim/test_integration.cpp): |ΔE| ≤ 1e-10·max T; the stops must not be touched, or the
// test would be vacuous (they dissipate).
TEST(PlantMechanics, EnergyConservedTorqueOffNoFriction) {
  for (ParameterSet set : {ParameterSet::sim_plant, ParameterSet::robot}) {
    const RobotPlantParams p = ideal_params(set);
    const double th = hanging_angle(p.robot);
    EXPECT_GT(th, 1.4);
    EXPECT_LT(th, p.axes[0].limits.upper_stop - 0.1);
    testing::Uniform u(71);
    for (int n = 0; n < 3; ++n) {
      const Vector3d q0 = Vector3d::Constant(th) + 0.06 * u.vec(-1, 1);
      const Vector3d qd0 = 0.3 * u.vec(-1, 1);
      const Drift d = run_conserved(p, q0, qd0, Vector3d::Zero(), 8000);
      ASSERT_TRUE(d.ok);
      EXPECT_FALSE(d.touched_stop);
      EXPECT_GT(d.max_kinetic, 1e-3);
      EXPECT_LT(d.max_abs, 1e-10 * d.max_kinetic) << "max T " << d.max_kinetic;
      RecordProperty("relative_drift_" + std::to_string(static_cast<int>(set)) + "_" + std::to_string(n),
                     testing::sci(d.max_abs / d.max_kinetic));
    }
  }
}

// Without gravity from working poses (the thesis's working region), |q̇| ≤ 0.3 rad/s.
TEST(PlantMechanics, EnergyConservedWithoutGravity) {
  RobotPlantParams p = ideal_params();
  p.robot.gravity = 0.0;
  testing::Uniform u(72);
  for (const Vector3d& q0 : testing::working_configurations(p.robot.geometry, 3, 73)) {
    const Drift d = run_conserved(p, q0, 0.3 * u.vec(-1, 1), Vector3d::Zero(), 8000);
    ASSERT_TRUE(d.ok);
    EXPECT_FALSE(d.touched_stop);
    EXPECT_LT(d.max_abs, 1e-10 * d.max_kinetic);
  }
}

// The torque command reaches the mechanics unscaled: with a constant torque u the work uᵀΔq is
// exactly what T + V gains (H = T + V − uᵀq conserved). u = static holding torque at the origin
// pose plus a perturbation, 0.25 s.
TEST(PlantMechanics, ConstantTorqueWorkBalance) {
  const RobotPlantParams p = ideal_params();
  const Vector3d q0(0.17742, 0.2, 0.15);
  const Vector3d hold =
      inverse_dynamics_fast(p.robot, q0, Vector3d::Zero(), Vector3d::Zero()).gravity;
  const Vector3d u = hold + Vector3d(1.5, -1.0, 0.5);
  const Drift d = run_conserved(p, q0, Vector3d(0.2, 0.0, -0.1), u, 2000);
  ASSERT_TRUE(d.ok);
  EXPECT_FALSE(d.touched_stop);
  EXPECT_GT(d.max_kinetic, 1e-3);
  EXPECT_LT(d.max_abs, 1e-10 * d.max_kinetic);
  // and not a vacuous check: ignoring the work term would miss by O(|u|·|Δq|)
  DeltaRobot r(p, q0, Vector3d(0.2, 0.0, -0.1));
  const double E0 = r.mechanical_energy();
  for (int k = 0; k < 2000; ++k) r.step(u, kDt);
  EXPECT_GT(std::abs(r.mechanical_energy() - E0), 1e3 * d.max_abs);
}

// 63.2 % of a torque step after one time constant (1 ms = 8 drive cycles), 99.3 % after 5 τ;
// exact exponential (the lag is integrated in closed form).
TEST(PlantMotor, LagStepResponse) {
  RobotPlantParams p = plant_params(ParameterSet::sim_plant, false);
  p.robot.gravity = 0.0;
  const double T = p.axes[0].motor.lag_time_constant;
  ASSERT_EQ(T, 1e-3);
  DeltaRobot r(p, Vector3d::Constant(0.3));
  const Vector3d u(10.0, -20.0, 5.0);
  for (int k = 1; k <= 40; ++k) {
    ASSERT_EQ(r.step(u, kDt), StepStatus::ok);
    const double t = k * kDt;
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(r.state().motor_torque(i), u(i) * (1.0 - std::exp(-t / T)), 1e-12 * std::abs(u(i)));
    if (k == 8) {
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(r.sensors(i).motor_torque / u(i), 0.632120558828558, 1e-12);
      }
    }
    if (k == 40) {
      EXPECT_NEAR(r.state().motor_torque(0) / u(0), 1.0 - std::exp(-5.0), 1e-12);
    }
  }
}

// The lagged torque is the one that drives the arm: from rest without gravity, over 1 ms the
// velocity gained is ∫τ dt = u·(t − T(1 − e^(−t/T))) against u·t for ideal motors, a ratio of e^(−1)
// (to the tiny change of M over the 1 ms).
TEST(PlantMotor, LagActsOnTheMechanics) {
  RobotPlantParams lag = plant_params(ParameterSet::sim_plant, false);
  lag.robot.gravity = 0.0;
  RobotPlantParams ideal = lag;
  for (AxisParams& a : ideal.axes) a.motor.lag_time_constant = 0.0;
  const Vector3d q0(0.3, 0.2, 0.4), u(10.0, -10.0, 4.0);
  DeltaRobot a(lag, q0), b(ideal, q0);
  for (int k = 0; k < 8; ++k) {
    a.step(u, kDt);
    b.step(u, kDt);
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.state().qd(i) / b.state().qd(i), std::exp(-1.0), 1e-4);
}

// The power stage saturates at 1.5 × rated = 54.537 N·m, both signs, and flags it.
TEST(PlantMotor, Saturation) {
  RobotPlantParams p = plant_params(ParameterSet::sim_plant, false);
  p.robot.gravity = 0.0;
  const double peak = p.axes[0].motor.peak_torque();
  EXPECT_NEAR(peak, 54.537, 1e-12);
  DeltaRobot r(p, Vector3d::Constant(0.3));
  const Vector3d u(200.0, -60.0, 30.0);
  for (int k = 0; k < 80; ++k) r.step(u, kDt);  // 10 τ
  const double reached = 1.0 - std::exp(-10.0);  // of the clamped command, after 10 τ
  EXPECT_NEAR(r.state().motor_torque(0), peak * reached, 1e-9);
  EXPECT_NEAR(r.state().motor_torque(1), -peak * reached, 1e-9);
  EXPECT_NEAR(r.state().motor_torque(2), 30.0 * reached, 1e-9);
  EXPECT_LE(r.state().motor_torque.cwiseAbs().maxCoeff(), peak);
  EXPECT_TRUE(r.sensors(0).saturated);
  EXPECT_TRUE(r.sensors(1).saturated);
  EXPECT_FALSE(r.sensors(2).saturated);
  // NaN commands count as zero, and never reach the state
  r.step(Vector3d(std::nan(""), 0.0, 0.0), kDt);
  EXPECT_TRUE(r.state().q.allFinite());
  EXPECT_LT(std::abs(r.state().motor_torque(0)), peak);
}

// Power stage off: the motor torque is zero at once and the command is ignored.
TEST(PlantMotor, PowerStageOffGivesNoTorque) {
  RobotPlantParams p = plant_params(ParameterSet::sim_plant, false);
  DeltaRobot r(p, Vector3d::Constant(0.3));
  for (int k = 0; k < 20; ++k) r.step(Vector3d::Constant(20.0), kDt);
  EXPECT_GT(r.state().motor_torque(1), 10.0);
  r.set_power_stage_enabled(1, false);
  EXPECT_EQ(r.state().motor_torque(1), 0.0);
  r.step(Vector3d::Constant(20.0), kDt);
  EXPECT_EQ(r.state().motor_torque(1), 0.0);
  EXPECT_EQ(r.sensors(1).motor_torque, 0.0);
  EXPECT_GT(r.state().motor_torque(0), 10.0);
  r.set_power_stage_enabled(1, true);  // the lag restarts from zero
  r.step(Vector3d::Constant(20.0), kDt);
  EXPECT_NEAR(r.state().motor_torque(1), 20.0 * (1.0 - std::exp(-0.125)), 1e-12);
}

// Friction: τf = −Kv q̇ − Fc sgn(q̇) with table 3-2's values, and it only takes energy out.
TEST(PlantFriction, ValuesAndDissipation) {
  const RobotPlantParams p = plant_params(ParameterSet::robot, true);
  EXPECT_EQ(p.robot.friction.Kv, 2.3);
  EXPECT_EQ(p.robot.friction.Fc, 1.3);
  EXPECT_EQ(plant_params(ParameterSet::sim_plant, true).robot.friction.Kv, 2.3);
  EXPECT_EQ(plant_params(ParameterSet::robot, false).robot.friction.Fc, 0.0);
  DeltaRobot r(p, Vector3d(1.45, 1.55, 1.5), Vector3d(1.0, -0.5, 0.2));
  const Vector3d tf = r.friction_torque();
  EXPECT_NEAR(tf(0), -2.3 * 1.0 - 1.3, 1e-12);  // |q̇| ≫ ε: full Coulomb torque
  EXPECT_NEAR(tf(1), 2.3 * 0.5 + 1.3, 1e-12);
  EXPECT_NEAR(tf(2), -2.3 * 0.2 - 1.3, 1e-12);
  double E = r.mechanical_energy();
  for (int k = 0; k < 8000; ++k) {
    ASSERT_EQ(r.step(Vector3d::Zero(), kDt), StepStatus::ok);
    ASSERT_FALSE(r.sensors(0).at_end_stop || r.sensors(1).at_end_stop || r.sensors(2).at_end_stop);
    const double En = r.mechanical_energy();
    EXPECT_LE(En, E + 1e-9);
    E = En;
  }
  // after 1 s the arms have settled near the hanging equilibrium (Coulomb band: creeping only)
  EXPECT_LT(r.state().qd.cwiseAbs().maxCoeff(), 0.05);
}

// Driven into each end stop with the peak torque: the arm stops at the stop (penetration of a
// few hundred µrad under 54.5 N·m + gravity), never passes through, and rests there.
TEST(PlantEndStop, PeakTorqueDoesNotPassThrough) {
  const RobotPlantParams p = plant_params(ParameterSet::robot, false);
  const JointLimits& l = p.axes[0].limits;
  for (double sign : {1.0, -1.0}) {
    DeltaRobot r(p, Vector3d::Constant(0.5));
    double extreme = 0.0;
    for (int k = 0; k < 8000; ++k) {  // 1 s
      ASSERT_EQ(r.step(Vector3d::Constant(sign * 100.0), kDt), StepStatus::ok);
      extreme = std::max(extreme, sign > 0 ? r.state().q.maxCoeff() - l.upper_stop
                                           : l.lower_stop - r.state().q.minCoeff());
    }
    EXPECT_GT(extreme, 0.0);    // it did reach the stop
    EXPECT_LT(extreme, 0.02);   // and did not pass through
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(r.state().q(i), sign > 0 ? l.upper_stop : l.lower_stop, 1e-3);
      EXPECT_LT(std::abs(r.state().qd(i)), 1e-3);
      EXPECT_TRUE(r.sensors(i).at_end_stop);
    }
    RecordProperty(sign > 0 ? "max_penetration_upper" : "max_penetration_lower", testing::sci(extreme));
  }
}

// An impact at the maximum joint speed (39.27 rad/s): bounded penetration, mostly inelastic
// (rebound speed < 20 % of the impact speed), finite state throughout.
TEST(PlantEndStop, ImpactAtMaximumSpeed) {
  RobotPlantParams p = plant_params(ParameterSet::robot, false);
  p.robot.gravity = 0.0;
  const JointLimits& l = p.axes[0].limits;
  for (double sign : {1.0, -1.0}) {
    const double start = sign > 0 ? l.upper_stop - 0.05 : l.lower_stop + 0.05;
    DeltaRobot r(p, Vector3d::Constant(start), Vector3d::Constant(sign * 39.27));
    double extreme = 0.0, rebound = 0.0;
    for (int k = 0; k < 400; ++k) {  // 50 ms
      ASSERT_EQ(r.step(Vector3d::Zero(), kDt), StepStatus::ok);
      ASSERT_TRUE(r.state().q.allFinite());
      extreme = std::max(extreme, sign > 0 ? r.state().q.maxCoeff() - l.upper_stop
                                           : l.lower_stop - r.state().q.minCoeff());
      // speed away from the stop after the impact
      rebound = std::max(rebound, sign > 0 ? -r.state().qd.minCoeff() : r.state().qd.maxCoeff());
    }
    EXPECT_GT(extreme, 0.0);
    EXPECT_LT(extreme, 0.02);
    EXPECT_LT(rebound, 0.2 * 39.27);
    RecordProperty(sign > 0 ? "impact_penetration_upper" : "impact_penetration_lower", testing::sci(extreme));
  }
}

// ------------------------------------------------------------------------------ holding brakes

/// H = T + V − uᵀq + Σ ½ kb (q − qa)² over the engaged brakes: conserved by everything but the
/// brakes' slip and damper, which may only take energy out.
double brake_energy_balance(const DeltaRobot& r, const Vector3d& u) {
  double spring = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (!r.brake_engaged(i)) continue;
    const double d = r.state().q(i) - r.state().brake_anchor(i);
    spring += 0.5 * r.params().axes[i].brake.stiffness * d * d;
  }
  return r.mechanical_energy() - u.dot(r.state().q) + spring;
}

// Engaged and loaded below the holding torque (a step of 30 N·m against 40: the stick spring's
// overshoot, ≈ 20 % with the arms coupled, must not break it loose; no gravity, no friction): held at
// the deflection 30/kb = 15 µrad, no creep over 1 s; the brake torque balances the load.
TEST(PlantBrakeElement, HoldsUpToTheHoldingTorque) {
  RobotPlantParams p = ideal_params(ParameterSet::robot);
  p.robot.gravity = 0.0;
  const Vector3d q0(0.3, 0.5, 0.4), u(30.0, -30.0, 20.0);
  DeltaRobot r(p, q0);
  for (int i = 0; i < 3; ++i) r.set_brake_engaged(i, true);
  Vector3d q_half;
  for (int k = 0; k < 8000; ++k) {
    ASSERT_EQ(r.step(u, kDt), StepStatus::ok);
    if (k == 3999) q_half = r.state().q;
    for (int i = 0; i < 3; ++i) ASSERT_FALSE(r.brake_slipping(i)) << k;
  }
  const double kb = p.axes[0].brake.stiffness;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.state().q(i) - q0(i), u(i) / kb, 1e-7) << i;
    EXPECT_NEAR(r.state().q(i), q_half(i), 1e-12) << "creep, axis " << i;
    EXPECT_NEAR(r.brake_torque()(i), -u(i), 1e-4);
  }
}

// Overloaded (50 N·m > 40 N·m holding): the joint slips against the kinetic torque 32 N·m, the other
// two stay held; H never grows, and what it loses is the kinetic friction work Tk·Δq (the spring and
// the damper hold < 1 %).
TEST(PlantBrakeElement, OverloadedBrakeSlipsButDissipates) {
  RobotPlantParams p = ideal_params(ParameterSet::robot);
  p.robot.gravity = 0.0;
  const Vector3d q0(0.3, 0.5, 0.4), u(50.0, 0.0, 0.0);
  DeltaRobot r(p, q0);
  for (int i = 0; i < 3; ++i) r.set_brake_engaged(i, true);
  double H = brake_energy_balance(r, u), worst_rise = 0.0;
  const double H0 = H;
  for (int k = 0; k < 800; ++k) {  // 0.1 s
    ASSERT_EQ(r.step(u, kDt), StepStatus::ok);
    const double Hn = brake_energy_balance(r, u);
    worst_rise = std::max(worst_rise, Hn - H);
    H = Hn;
  }
  const double slip = r.state().q(0) - q0(0);
  EXPECT_GT(slip, 0.05);                        // it slipped (rad) ...
  EXPECT_GT(r.state().qd(0), 1.0);              // ... and still accelerates under u − Tk
  EXPECT_LT(std::abs(r.state().q(1) - q0(1)), 1e-4);  // the others held by their brakes
  EXPECT_LT(std::abs(r.state().q(2) - q0(2)), 1e-4);
  EXPECT_LT(worst_rise, 1e-9);                  // dissipative at every step (J)
  const double Tk = p.axes[0].brake.kinetic_torque;
  EXPECT_NEAR((H0 - H) / (Tk * slip), 1.0, 0.01);
  EXPECT_NEAR(r.brake_torque()(0), -Tk, 1e-9);  // slipping: the kinetic torque against the motion
  EXPECT_TRUE(r.brake_slipping(0));
  EXPECT_FALSE(r.brake_slipping(1));
  RecordProperty("slip_rad", testing::sci(slip));
  RecordProperty("dissipated_over_Tk_slip", testing::sci((H0 - H) / (Tk * slip)));
}

// Engaged on a moving joint (3 rad/s, no torque, no gravity): it stops within ½·M·q̇²/Tk-ish, H only
// decreases, and once stopped it stays stopped (the static torque takes over below stick_velocity).
TEST(PlantBrakeElement, CatchesAMovingJointAndHoldsIt) {
  RobotPlantParams p = ideal_params(ParameterSet::robot);
  p.robot.gravity = 0.0;
  DeltaRobot r(p, Vector3d(0.3, 0.5, 0.4), Vector3d(3.0, -2.0, 1.0));
  for (int i = 0; i < 3; ++i) r.set_brake_engaged(i, true);
  double H = brake_energy_balance(r, Vector3d::Zero()), worst_rise = 0.0;
  for (int k = 0; k < 1600; ++k) {  // 0.2 s
    ASSERT_EQ(r.step(Vector3d::Zero(), kDt), StepStatus::ok);
    const double Hn = brake_energy_balance(r, Vector3d::Zero());
    worst_rise = std::max(worst_rise, Hn - H);
    H = Hn;
  }
  EXPECT_LT(worst_rise, 1e-9);
  EXPECT_LT(r.state().qd.cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(H, 1e-6);  // all kinetic energy gone (≈ 4 J at the start)
  const Vector3d q = r.state().q;
  for (int k = 0; k < 8000; ++k) r.step(Vector3d::Zero(), kDt);
  EXPECT_LT((r.state().q - q).cwiseAbs().maxCoeff(), 1e-9);
}

// Released, or absent, the brake is no term at all: bit-identical trajectories (and the energy
// tests above run with the default, released brakes). Engaging an absent brake does nothing.
TEST(PlantBrakeElement, ReleasedOrAbsentChangesNothing) {
  RobotPlantParams with = plant_params(ParameterSet::robot, true), without = with;
  for (AxisParams& a : without.axes) a.brake.present = false;
  ASSERT_TRUE(with.axes[0].brake.present);  // present by default
  DeltaRobot a(with, Vector3d(0.1, 0.4, -0.3), Vector3d(2.0, -1.0, 0.5)), b(without, Vector3d(0.1, 0.4, -0.3), Vector3d(2.0, -1.0, 0.5));
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(a.brake_engaged(i));  // the bare mechanism starts released
    a.set_brake_engaged(i, true);
    a.set_brake_engaged(i, false);
    b.set_brake_engaged(i, true);
    EXPECT_FALSE(b.brake_engaged(i));
  }
  for (int k = 0; k < 4000; ++k) {
    const Vector3d tau(10.0 * std::sin(k * 1e-3), -5.0, 3.0);
    ASSERT_EQ(a.step(tau, kDt), StepStatus::ok);
    ASSERT_EQ(b.step(tau, kDt), StepStatus::ok);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.state().q(i), b.state().q(i));
    EXPECT_EQ(a.state().qd(i), b.state().qd(i));
  }
  EXPECT_EQ(a.brake_torque(), Vector3d::Zero());
  RobotPlantParams bad = with;
  bad.axes[2].brake.kinetic_torque = 50.0;  // > holding
  EXPECT_THROW(DeltaRobot(bad, Vector3d::Zero()), std::invalid_argument);
}

TEST(PlantRobot, RejectsBadConfiguration) {
  const RobotPlantParams p = plant_params();
  EXPECT_THROW(DeltaRobot(p, Vector3d(0.0, 0.0, 2.0)), std::invalid_argument);
  EXPECT_THROW(DeltaRobot(p, Vector3d(std::nan(""), 0.0, 0.0)), std::invalid_argument);
  RobotPlantParams bad = p;
  bad.axes[1].limits.lower_stop = 2.0;
  EXPECT_THROW(DeltaRobot(bad, Vector3d::Zero()), std::invalid_argument);
  DeltaRobot r(p, Vector3d::Zero());
  EXPECT_EQ(r.step(Vector3d::Zero(), 0.0), StepStatus::invalid_time_step);
  EXPECT_EQ(r.step(Vector3d::Zero(), std::nan("")), StepStatus::invalid_time_step);
  EXPECT_EQ(r.state().time, 0.0);
}

// A long step is split into equal RK4 sub-steps of at most max_substep.
TEST(PlantRobot, LongStepIsSubdivided) {
  RobotPlantParams p = plant_params(ParameterSet::robot, true);
  DeltaRobot a(p, Vector3d::Constant(0.2)), b(p, Vector3d::Constant(0.2));
  a.step(Vector3d(5, 6, 7), 1e-3);
  for (int k = 0; k < 8; ++k) b.step(Vector3d(5, 6, 7), 125e-6);
  EXPECT_NEAR(a.state().time, 1e-3, 1e-18);
  for (int i = 0; i < 3; ++i) {  // 1e-3 / 8 is exactly the double nearest 125e-6: identical sub-steps
    EXPECT_EQ(a.state().q(i), b.state().q(i));
    EXPECT_EQ(a.state().qd(i), b.state().qd(i));
    EXPECT_EQ(a.state().motor_torque(i), b.state().motor_torque(i));
  }
}

}  // namespace
}  // namespace deltaplc::sim::plant

namespace deltaplc::sim::plant {
namespace {

// The plant's scalar kernel is forward_dynamics_fast: over the whole joint box of the end stops (and
// a margin), speeds up to the maximum joint speed and torques up to 1.5 × the peak, both agree to
// round-off; where the reference fails (random poses over (−π, π]³) the kernel fails too.
TEST(PlantKernel, AgreesWithForwardDynamicsFast) {
  for (ParameterSet set : {ParameterSet::robot, ParameterSet::sim_plant}) {
    const RobotParams p = plant_params(set, false).robot;
    const DynamicsCoefficients k(p);
    testing::Uniform u(91);
    double worst = 0.0;
    for (int n = 0; n < 20000; ++n) {
      const Vector3d q = u.vec(-0.8, 1.8), qd = u.vec(-40, 40), tau = u.vec(-80, 80);
      const ForwardDynamicsResult ref = forward_dynamics_fast(p, q, qd, tau);
      ASSERT_TRUE(ref.ok());
      double s[3], c[3], qdd[3];
      for (int i = 0; i < 3; ++i) {
        s[i] = std::sin(q(i));
        c[i] = std::cos(q(i));
      }
      ASSERT_TRUE(forward_acceleration(k, s, c, qd.data(), tau.data(), qdd));
      const double scale = std::max(1.0, ref.qdd.cwiseAbs().maxCoeff());
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(qdd[i] - ref.qdd(i)) / scale);
    }
    EXPECT_LT(worst, 1e-13);  // measured ≈ 1.3e-14
    RecordProperty("worst_relative_difference_" + std::to_string(static_cast<int>(set)), testing::sci(worst));
    int failures = 0, disagreements = 0;
    for (int n = 0; n < 20000; ++n) {
      const Vector3d q = u.vec(-testing::kPi, testing::kPi), qd = u.vec(-5, 5), tau = u.vec(-50, 50);
      const ForwardDynamicsResult ref = forward_dynamics_fast(p, q, qd, tau);
      double s[3], c[3], qdd[3];
      for (int i = 0; i < 3; ++i) {
        s[i] = std::sin(q(i));
        c[i] = std::cos(q(i));
      }
      const bool ok = forward_acceleration(k, s, c, qd.data(), tau.data(), qdd);
      failures += ref.ok() ? 0 : 1;
      disagreements += ok == ref.ok() ? 0 : 1;
    }
    EXPECT_GT(failures, 100);  // the sample does reach unassembled poses
    EXPECT_EQ(disagreements, 0);
  }
}

// The kernel against the AD reference forward_dynamics (Lagrangian differentiated automatically,
// sim/src/dynamics.cpp), which shares no algebra with it: random states over the joint box and a
// margin, speeds up to the maximum joint speed, torques up to 1.5 × the peak, all three parameter
// sets (the sim_controller column has other masses), and zero speed / zero torque corners.
TEST(PlantKernel, AgreesWithAutomaticDifferentiationReference) {
  for (ParameterSet set : {ParameterSet::robot, ParameterSet::sim_plant, ParameterSet::sim_controller}) {
    const RobotParams p = plant_params(set, false).robot;
    const DynamicsCoefficients k(p);
    testing::Uniform u(17 + static_cast<int>(set));
    double worst = 0.0;
    for (int n = 0; n < 3000; ++n) {
      const Vector3d q = u.vec(-0.8, 1.8);
      const Vector3d qd = n % 10 == 0 ? Vector3d::Zero() : u.vec(-40, 40);
      const Vector3d tau = n % 10 == 1 ? Vector3d::Zero() : u.vec(-80, 80);
      const ForwardDynamicsResult ref = forward_dynamics(p, q, qd, tau);
      ASSERT_TRUE(ref.ok());
      double s[3], c[3], qdd[3];
      for (int i = 0; i < 3; ++i) {
        s[i] = std::sin(q(i));
        c[i] = std::cos(q(i));
      }
      ASSERT_TRUE(forward_acceleration(k, s, c, qd.data(), tau.data(), qdd));
      const double scale = std::max(1.0, ref.qdd.cwiseAbs().maxCoeff());
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(qdd[i] - ref.qdd(i)) / scale);
    }
    EXPECT_LT(worst, 1e-12);
    RecordProperty("worst_relative_difference_ad_" + std::to_string(static_cast<int>(set)), testing::sci(worst));
  }
}

// Whole trajectories agree too: 1 s of unpowered fall onto the stops with friction, kernel vs
// forward_dynamics_fast inside the same integrator.
TEST(PlantKernel, TrajectoryMatchesReferenceDynamics) {
  RobotPlantParams a = plant_params(ParameterSet::robot, true);
  RobotPlantParams b = a;
  b.use_reference_dynamics = true;
  DeltaRobot ra(a, Vector3d(0.1, 0.4, -0.3), Vector3d(2.0, -1.0, 0.5)), rb(b, Vector3d(0.1, 0.4, -0.3), Vector3d(2.0, -1.0, 0.5));
  bool touched = false;
  for (int k = 0; k < 8000; ++k) {
    const Vector3d tau(10.0 * std::sin(k * 1e-3), -5.0, 3.0);
    ASSERT_EQ(ra.step(tau, kDt), StepStatus::ok);
    ASSERT_EQ(rb.step(tau, kDt), StepStatus::ok);
    touched = touched || ra.sensors(0).at_end_stop || ra.sensors(1).at_end_stop || ra.sensors(2).at_end_stop;
  }
  EXPECT_TRUE(touched);
  EXPECT_LT((ra.state().q - rb.state().q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((ra.state().qd - rb.state().qd).cwiseAbs().maxCoeff(), 1e-7);
}

}  // namespace
}  // namespace deltaplc::sim::plant
