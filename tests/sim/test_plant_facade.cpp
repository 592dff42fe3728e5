// Plant facade: three CiA 402 drives on the robot, PDO in / PDO out per 125 µs cycle. Torque only
// when enabled, the lag and limits seen in 0x6077, quick stop on the moving arm, fault injection,
// configuration (pose, parameter set, friction), determinism bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include "deltaplc/sim/dynamics.hpp"
#include "deltaplc/sim/plant/plant.hpp"

namespace deltaplc::sim::plant {
namespace {

using Eigen::Vector3d;
namespace c4 = cia402;

void command_all(Plant& p, std::uint16_t cw, std::int16_t torque = 0) {
  for (int i = 0; i < 3; ++i) {
    p.rxpdo(i).controlword = cw;
    p.rxpdo(i).target_torque = torque;
    p.rxpdo(i).modes_of_operation = c4::kModeCyclicSyncTorque;
  }
}

bool all_in(const Plant& p, DriveState s) {
  for (int i = 0; i < 3; ++i)
    if (decode_statusword(p.txpdo(i).statusword) != s) return false;
  return true;
}

/// Standard enable sequence, one cycle per command, then Enable operation until every drive is in
/// Operation enabled (after the brake release delay); returns the cycles spent waiting for it.
int enable(Plant& p) {
  for (std::uint16_t cw : {c4::kDisableVoltage, c4::kShutdown, c4::kSwitchOn}) {
    command_all(p, cw);
    EXPECT_EQ(p.step(), StepStatus::ok);
  }
  int n = 0;
  command_all(p, c4::kEnableOperation);
  do {
    EXPECT_EQ(p.step(), StepStatus::ok);
    ++n;
  } while (!all_in(p, DriveState::operation_enabled) && n < 2000);
  EXPECT_TRUE(all_in(p, DriveState::operation_enabled));
  return n;
}

/// A config without holding brakes (the arms fall whenever the torque is off).
PlantConfig without_brakes(PlantConfig c) {
  for (AxisParams& a : c.robot.axes) a.brake.present = false;
  return c;
}

/// Static holding torque at the current pose in ‰ of rated (what a controller would feed forward).
std::int16_t hold_permille(const Plant& p, int i) {
  const Vector3d g = inverse_dynamics_fast(p.config().robot.robot, p.state().q, Vector3d::Zero(),
                                           Vector3d::Zero()).gravity;
  return static_cast<std::int16_t>(std::lround(g(i) / 36.358 * 1000.0));
}

TEST(PlantFacade, DefaultsAndInitialTxPdo) {
  const Plant p;
  EXPECT_EQ(Plant::kDriveCycle, 125e-6);
  EXPECT_LT((p.platform_position() - robot_origin()).norm(), 1e-12);  // starts at the robot origin
  EXPECT_EQ(p.config().robot.robot.mass.mp, robot_params().mass.mp);  // table 5-1 robot by default
  EXPECT_EQ(p.config().robot.robot.friction.Kv, 2.3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(decode_statusword(p.txpdo(i).statusword), DriveState::not_ready_to_switch_on);
    EXPECT_EQ(p.txpdo(i).position_actual_value, 0);  // power-on count
    EXPECT_EQ(p.txpdo(i).digital_inputs, 0u);
  }
  // the sim study's plant column
  const Plant s(plant_config(ParameterSet::sim_plant, false));
  EXPECT_EQ(s.config().robot.robot.mass.mp, 1.8310481);
  EXPECT_EQ(s.config().robot.robot.friction.Fc, 0.0);
}

// Torque off unless Operation enabled: in every other state the arms move exactly as an unpowered
// DeltaRobot does (bit for bit), whatever target torque is sent — with brakes (held, the bare robot's
// brakes engaged) and without (falling).
TEST(PlantFacade, NoTorqueUnlessOperationEnabled) {
  for (bool brakes : {false, true}) {
  SCOPED_TRACE(brakes ? "brakes" : "no brakes");
  PlantConfig cfg = plant_config(ParameterSet::robot, true);
  if (!brakes) cfg = without_brakes(cfg);
  Plant p(cfg);
  DeltaRobot free(cfg.robot, cfg.initial_q);
  for (int i = 0; i < 3; ++i) free.set_brake_engaged(i, true);
  const std::vector<std::uint16_t> script = {c4::kDisableVoltage, c4::kShutdown, c4::kSwitchOn};
  for (std::uint16_t cw : script) {
    for (int k = 0; k < 40; ++k) {
      command_all(p, cw, 1000);
      ASSERT_EQ(p.step(), StepStatus::ok);
      free.step(Vector3d::Zero(), Plant::kDriveCycle);
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(p.txpdo(i).torque_actual_value, 0);
        EXPECT_EQ(p.state().q(i), free.state().q(i));
        EXPECT_EQ(p.state().qd(i), free.state().qd(i));
      }
    }
  }
  if (brakes) {
    EXPECT_LT((p.state().q - cfg.initial_q).cwiseAbs().maxCoeff(), 1e-4);  // held
  } else {
    EXPECT_GT((p.state().q - cfg.initial_q).cwiseAbs().maxCoeff(), 1e-3);  // fell
  }
  // Switched on → Operation enabled (at once without a brake, after the 50 ms release delay with
  // one): now the torque flows, through the 1 ms lag: 63 % after 8 cycles
  command_all(p, c4::kEnableOperation, 500);
  int waited = 0;  // cycles in Switched on, no torque, before the one that enters Operation enabled
  for (p.step(); !all_in(p, DriveState::operation_enabled) && waited < 1000; p.step()) {
    ++waited;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(p.txpdo(i).torque_actual_value, 0);
  }
  EXPECT_EQ(waited, brakes ? 400 : 0);
  for (int k = 2; k <= 8; ++k) p.step();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(decode_statusword(p.txpdo(i).statusword), DriveState::operation_enabled);
    EXPECT_EQ(p.txpdo(i).torque_actual_value, std::lround(500.0 * (1.0 - std::exp(-1.0))));  // 316
    EXPECT_NEAR(p.state().motor_torque(i), 0.5 * 36.358 * (1.0 - std::exp(-1.0)), 1e-9);
  }
  // disable voltage: zero at once without a brake (with one the drive holds until it grips)
  command_all(p, c4::kDisableVoltage, 500);
  p.step();
  if (!brakes) {
    for (int i = 0; i < 3; ++i) EXPECT_EQ(p.txpdo(i).torque_actual_value, 0);
  }
  for (int k = 0; k < 240; ++k) p.step();
  for (int i = 0; i < 3; ++i) EXPECT_EQ(p.txpdo(i).torque_actual_value, 0);
  }
}

// Saturation through the PDOs: 2000 ‰ requested, 1500 ‰ delivered (bit 11); an injected drive
// saturation at 400 ‰ caps the torque and flags it, the other axes are unaffected.
TEST(PlantFacade, SaturationAndInjectedSaturation) {
  PlantConfig cfg = plant_config(ParameterSet::sim_plant, false);
  cfg.initial_q = Vector3d::Constant(0.0);
  Plant p(cfg);
  enable(p);
  p.inject_drive_saturation(1, 400);
  command_all(p, c4::kEnableOperation, -2000);
  for (int k = 0; k < 80; ++k) p.step();  // 10 ms: the lag has settled; the arms move up
  EXPECT_EQ(p.txpdo(0).torque_actual_value, -1500);
  EXPECT_EQ(p.txpdo(1).torque_actual_value, -400);
  EXPECT_EQ(p.txpdo(2).torque_actual_value, -1500);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(p.txpdo(i).statusword & c4::kSwInternalLimitActive);
  p.clear_drive_saturation(1);
  command_all(p, c4::kEnableOperation, -300);
  for (int k = 0; k < 80; ++k) p.step();
  EXPECT_EQ(p.txpdo(1).torque_actual_value, -300);
  EXPECT_FALSE(p.txpdo(1).statusword & c4::kSwInternalLimitActive);
}

// Quick stop on moving arms (option 2): the drives brake against the motion, the arms come to
// rest, then Switch on disabled. Option 6 holds the arms against gravity.
TEST(PlantFacade, QuickStopBrakesTheArms) {
  for (std::int16_t option : {2, 6}) {
    PlantConfig cfg = plant_config(ParameterSet::robot, true);
    cfg.drive.quick_stop_option_code = option;
    Plant p(cfg);
    enable(p);
    // push the arms down (θ grows) for 50 ms on top of gravity compensation
    for (int k = 0; k < 400; ++k) {
      for (int i = 0; i < 3; ++i) {
        p.rxpdo(i).controlword = c4::kEnableOperation;
        p.rxpdo(i).target_torque = static_cast<std::int16_t>(hold_permille(p, i) + 300);
      }
      p.step();
    }
    const double v0 = p.state().qd.minCoeff();
    ASSERT_GT(v0, 1.0);
    command_all(p, c4::kQuickStop);
    int n = 0;
    bool braked = false;
    while (n < 8000) {
      p.step();
      ++n;
      const DriveState s = decode_statusword(p.txpdo(0).statusword);
      if (s != DriveState::quick_stop_active) break;
      if (p.state().qd(0) > 0.5) braked = braked || p.state().motor_torque(0) < 0.0;
    }
    EXPECT_TRUE(braked);
    if (option == 2) {
      EXPECT_EQ(decode_statusword(p.txpdo(0).statusword), DriveState::switch_on_disabled);
      EXPECT_LT(n, 4000);  // stopped well before the 1 s timeout
      EXPECT_LT(std::abs(p.state().qd(0)), 0.1);
    } else {
      EXPECT_EQ(decode_statusword(p.txpdo(0).statusword), DriveState::quick_stop_active);
      EXPECT_LT(p.state().qd.cwiseAbs().maxCoeff(), 0.05);  // holding after 1 s
      EXPECT_LT(p.state().q.maxCoeff(), p.config().robot.axes[0].limits.upper_stop);
    }
  }
}

// Fault injection: a drive fault (statusword Fault, error code, torque off) on one axis.
TEST(PlantFacade, DriveFaultInjection) {
  Plant p;
  enable(p);
  command_all(p, c4::kEnableOperation, 600);
  for (int k = 0; k < 16; ++k) p.step();
  p.inject_drive_fault(2, c4::kErrorOverCurrent);
  p.step();
  EXPECT_EQ(decode_statusword(p.txpdo(2).statusword), DriveState::fault_reaction_active);
  EXPECT_EQ(p.txpdo(2).error_code, c4::kErrorOverCurrent);
  EXPECT_EQ(p.txpdo(2).torque_actual_value, 0);
  EXPECT_GT(p.txpdo(0).torque_actual_value, 500);
  EXPECT_EQ(decode_statusword(p.txpdo(0).statusword), DriveState::operation_enabled);
  p.step();
  EXPECT_EQ(decode_statusword(p.txpdo(2).statusword), DriveState::fault);
  EXPECT_TRUE(p.txpdo(2).statusword & c4::kSwFault);
  p.rxpdo(2).controlword = c4::kFaultReset;
  p.step();
  EXPECT_EQ(decode_statusword(p.txpdo(2).statusword), DriveState::switch_on_disabled);
  EXPECT_EQ(p.txpdo(2).error_code, 0);
}

// Fault injection: NaN in the SI measurement of one axis; the integer PDO values and the true
// state stay finite, and the measurement recovers when the fault is removed.
TEST(PlantFacade, MeasurementNanInjection) {
  Plant p;
  p.step();
  p.inject_measurement_nan(1, true);
  EXPECT_TRUE(std::isnan(p.robot().sensors(1).position));
  for (int k = 0; k < 5; ++k) {
    p.step();
    EXPECT_TRUE(std::isnan(p.robot().sensors(1).position));
    EXPECT_TRUE(std::isnan(p.robot().sensors(1).velocity));
    EXPECT_TRUE(std::isfinite(p.robot().sensors(0).position));
    EXPECT_TRUE(p.state().q.allFinite());
  }
  p.inject_measurement_nan(1, false);
  p.step();
  EXPECT_TRUE(std::isfinite(p.robot().sensors(1).position));
  EXPECT_NEAR(p.robot().sensors(1).position, p.state().q(1), 1e-5);
}

// Fault injection: an encoder position jump. Against a twin plant the count differs by exactly the
// jump from then on, the velocity shows one spike of jump/dt, the true motion is unaffected.
TEST(PlantFacade, EncoderJumpInjection) {
  Plant a, b;
  for (int k = 0; k < 10; ++k) {
    a.step();
    b.step();
  }
  b.inject_encoder_jump(0, -40000);
  for (int k = 0; k < 10; ++k) {
    a.step();
    b.step();
    EXPECT_EQ(wrap_to_int32(static_cast<std::int64_t>(b.txpdo(0).position_actual_value) -
                            a.txpdo(0).position_actual_value),
              -40000);
    EXPECT_EQ(b.txpdo(1).position_actual_value, a.txpdo(1).position_actual_value);
    const std::int32_t dv = b.txpdo(0).velocity_actual_value - a.txpdo(0).velocity_actual_value;
    if (k == 0) {
      EXPECT_EQ(dv, -320000000);  // −40000 counts in 125 µs
    } else {
      EXPECT_EQ(dv, 0);
    }
    EXPECT_EQ(a.state().q(0), b.state().q(0));
  }
  EXPECT_NEAR(b.robot().sensors(0).position - a.robot().sensors(0).position,
              -40000 * b.robot().encoder(0).resolution(), 1e-12);
}

// Initial pose anywhere within the stops (for homing tests): the negative limit switch of an arm
// parked beyond it shows in 0x60FD bit 0; poses outside the stops are rejected.
TEST(PlantFacade, InitialPoseAndSwitchesInTxPdo) {
  PlantConfig cfg;
  cfg.initial_q = Vector3d(-0.70, 0.3, 1.68);
  Plant p(cfg);
  EXPECT_EQ(p.txpdo(0).digital_inputs & c4::kDiNegativeLimit, c4::kDiNegativeLimit);
  EXPECT_EQ(p.txpdo(1).digital_inputs & (c4::kDiNegativeLimit | c4::kDiPositiveLimit), 0u);
  EXPECT_EQ(p.txpdo(2).digital_inputs & c4::kDiPositiveLimit, c4::kDiPositiveLimit);
  cfg.initial_q = Vector3d(-0.80, 0.3, 0.3);
  EXPECT_THROW(Plant{cfg}, std::invalid_argument);
}

// Parameter set and friction change the physics: unpowered arms fall differently.
TEST(PlantFacade, ParameterSetAndFrictionMatter) {
  Plant robot(without_brakes(plant_config(ParameterSet::robot, false))),
      sim(without_brakes(plant_config(ParameterSet::sim_plant, false))),
      fric(without_brakes(plant_config(ParameterSet::robot, true)));
  for (int k = 0; k < 800; ++k) {
    robot.step();
    sim.step();
    fric.step();
  }
  EXPECT_GT(std::abs(robot.state().q(0) - sim.state().q(0)), 1e-4);
  EXPECT_GT(robot.state().qd(0), fric.state().qd(0) + 0.01);  // friction slows the fall
}

// Homing as in the thesis's start-up sequence (fig. 4-6), using nothing but the PDOs: from an unknown
// pose, jog every axis up to its negative limit switch (0x60FD bit 0), then slowly back down with
// touch probe 1 armed on the index (0x60B8), which latches the count of the first index mark; that
// mark is at index_angle, so θ = index_angle + (count − latched)·Δ. Then move to the robot origin
// [0, 0, 0.700] m. The controller here is test-local: a PI velocity loop per axis at 1 kHz on
// velocities differenced from 0x6064 over 1 ms, with a position loop for the final move.
TEST(PlantFacade, HomingThroughPdosFindsTheOrigin) {
  const double res = 2.0 * 3.14159265358979323846 / (16.0 * 131072.0);
  const Vector3d starts[] = {Vector3d(0.6, -0.2, 1.2), Vector3d(-0.5, 0.9, 0.1)};
  for (const Vector3d& start : starts) {
    PlantConfig cfg = plant_config(ParameterSet::robot, true);
    cfg.initial_q = start;
    for (int i = 0; i < 3; ++i) cfg.robot.axes[i].encoder.initial_count = 1000000 * (i - 1);  // arbitrary
    Plant p(cfg);
    enable(p);
    const double index_angle = cfg.robot.axes[0].encoder.index_angle;
    const double origin = origin_joint_angles()(0);
    enum Phase { seek_switch, seek_index, to_origin };
    std::array<Phase, 3> phase{seek_switch, seek_switch, seek_switch};
    std::array<std::int32_t, 3> last{}, latched{};
    std::array<double, 3> integral{};
    for (int i = 0; i < 3; ++i) last[i] = p.txpdo(i).position_actual_value;
    for (int ms = 0; ms < 30000; ++ms) {
      for (int i = 0; i < 3; ++i) {
        const TxPdo& tx = p.txpdo(i);
        const double v = wrap_to_int32(static_cast<std::int64_t>(tx.position_actual_value) - last[i]) * res / 1e-3;
        last[i] = tx.position_actual_value;
        double v_ref = 0.0;
        RxPdo& rx = p.rxpdo(i);
        rx.touch_probe_function = 0;
        if (phase[i] == seek_switch) {
          v_ref = -0.2;
          if (tx.digital_inputs & c4::kDiNegativeLimit) phase[i] = seek_index;
        }
        if (phase[i] == seek_index) {
          v_ref = 0.05;
          rx.touch_probe_function = c4::kTpEnable | c4::kTpPositiveEdge;
          if ((tx.touch_probe_status & c4::kTpsPositiveEdgeStored) && !(tx.digital_inputs & c4::kDiNegativeLimit)) {
            latched[i] = tx.touch_probe_pos1_pos_value;
            phase[i] = to_origin;
          }
        }
        if (phase[i] == to_origin) {
          const double theta = index_angle +
                               wrap_to_int32(static_cast<std::int64_t>(tx.position_actual_value) - latched[i]) * res;
          v_ref = std::clamp(5.0 * (origin - theta), -0.2, 0.2);
        }
        const double e = v_ref - v;
        integral[i] += e * 1e-3;
        const double tau = 20.0 * e + 400.0 * integral[i];
        rx.target_torque = static_cast<std::int16_t>(std::clamp(std::lround(tau / 36.358 * 1000.0), -1500L, 1500L));
      }
      for (int k = 0; k < 8; ++k) ASSERT_EQ(p.step(), StepStatus::ok);
      if (phase[0] >= to_origin && phase[1] >= to_origin && phase[2] >= to_origin && ms % 100 == 0 &&
          (p.state().q - Vector3d::Constant(origin)).cwiseAbs().maxCoeff() < 1e-4 &&
          p.state().qd.cwiseAbs().maxCoeff() < 1e-3)
        break;
    }
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(phase[i], to_origin) << "axis " << i << " from " << start.transpose();
      // the homed angle is the true one to within a count (+ quantisation)
      const double theta = index_angle +
                           wrap_to_int32(static_cast<std::int64_t>(p.txpdo(i).position_actual_value) - latched[i]) * res;
      EXPECT_NEAR(theta, p.state().q(i), 3.0 * res);
    }
    EXPECT_LT((p.platform_position() - robot_origin()).norm(), 2e-4) << p.platform_position().transpose();
  }
}

// ------------------------------------------------------------------------------ holding brakes

/// Joint angle → motor-encoder counts (16 × 131072 / 2π per rad).
constexpr double kCountsPerRad = 16.0 * 131072.0 / (2.0 * 3.14159265358979323846);

// Power-up: the drives never enabled (Not ready, Switch on disabled, Ready, Switched on in turn,
// 2 s): the brakes hold the arms at the initial pose to a few counts and do not creep; without
// brakes the same arms fall onto the stops. Both parameter columns (the sim study's has the
// largest gravity torque), no friction to help.
TEST(PlantBrake, HoldsTheArmsAtPowerUpWithTheDrivesDisabled) {
  for (ParameterSet set : {ParameterSet::robot, ParameterSet::sim_plant}) {
    SCOPED_TRACE(static_cast<int>(set));
    const PlantConfig cfg = plant_config(set, false);
    Plant p(cfg), free(without_brakes(cfg));
    std::array<std::int32_t, 3> c0{}, c1{};
    for (int i = 0; i < 3; ++i) {
      c0[i] = p.txpdo(i).position_actual_value;
      EXPECT_TRUE(p.brake_engaged(i));
      EXPECT_TRUE(p.txpdo(i).statusword & c4::kSwBrakeEngaged);
    }
    int worst = 0;
    const std::uint16_t script[] = {c4::kDisableVoltage, c4::kShutdown, c4::kSwitchOn, c4::kShutdown};
    for (int k = 0; k < 16000; ++k) {
      command_all(p, script[k / 4000], 800);  // a torque request too: never applied
      command_all(free, script[k / 4000], 800);
      ASSERT_EQ(p.step(), StepStatus::ok);
      ASSERT_EQ(free.step(), StepStatus::ok);
      for (int i = 0; i < 3; ++i) {
        worst = std::max(worst, std::abs(p.txpdo(i).position_actual_value - c0[i]));
        ASSERT_TRUE(p.brake_engaged(i));
        ASSERT_EQ(p.txpdo(i).torque_actual_value, 0);
      }
      if (k == 7999)
        for (int i = 0; i < 3; ++i) c1[i] = p.txpdo(i).position_actual_value;
    }
    EXPECT_LE(worst, 5);  // the stick spring's deflection under gravity: G/kb ≤ 6.8e-6 rad = 2.3 counts
    for (int i = 0; i < 3; ++i) EXPECT_EQ(p.txpdo(i).position_actual_value, c1[i]) << "creeps, axis " << i;
    EXPECT_GT((free.state().q - cfg.initial_q).cwiseAbs().maxCoeff(), 0.5);  // without brakes: fallen
    RecordProperty("max_counts_from_initial_" + std::to_string(static_cast<int>(set)), worst);
  }
}

// Enable: the drive stays in Switched on with the power stage off for the 50 ms brake release
// delay — no torque (whatever is requested), no motion — and enters Operation enabled on the cycle
// the brake opens; the torque flows from that cycle.
TEST(PlantBrake, ReleaseDelayNoTorqueNoMotionBeforeItElapses) {
  Plant p(plant_config(ParameterSet::robot, false));
  for (std::uint16_t cw : {c4::kDisableVoltage, c4::kShutdown, c4::kSwitchOn}) {
    command_all(p, cw, -1000);
    p.step();
  }
  std::array<std::int32_t, 3> c0{};
  for (int i = 0; i < 3; ++i) c0[i] = p.txpdo(i).position_actual_value;
  command_all(p, c4::kEnableOperation, -1000);  // 36 N·m upward: would lift the arms at once
  int k = 0;
  for (; k < 1000; ++k) {
    p.step();
    if (all_in(p, DriveState::operation_enabled)) break;
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(decode_statusword(p.txpdo(i).statusword), DriveState::switched_on) << k;
      ASSERT_TRUE(p.brake_engaged(i));
      ASSERT_FALSE(p.robot().power_stage_enabled(i));
      ASSERT_EQ(p.state().motor_torque(i), 0.0);
      ASSERT_LE(std::abs(p.txpdo(i).position_actual_value - c0[i]), 3);
    }
  }
  EXPECT_EQ(k, 400);  // 400 × 125 µs = the release delay
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(p.brake_engaged(i));
    EXPECT_FALSE(p.txpdo(i).statusword & c4::kSwBrakeEngaged);
    EXPECT_LT(p.state().motor_torque(i), -1.0);  // through the 1 ms lag
  }
  for (int n = 0; n < 80; ++n) p.step();
  EXPECT_LT(p.state().qd.maxCoeff(), -0.5);  // now it moves up
}

// E-stop in motion, as the PLC does it (quick stop 0x0002, torque 0, held): the drives brake the
// arms with their velocity loop, hold them until the brakes grip, then Switch on disabled with the
// power off — and the platform stays where it stopped for 5 s. Without brakes it falls onto the stops.
TEST(PlantBrake, EStopInMotionQuickStopThenTheBrakesHoldThePlatform) {
  for (bool brakes : {true, false}) {
    SCOPED_TRACE(brakes ? "brakes" : "no brakes");
    PlantConfig cfg = plant_config(ParameterSet::robot, true);
    if (!brakes) cfg = without_brakes(cfg);
    Plant p(cfg);
    enable(p);
    for (int k = 0; k < 400; ++k) {  // 50 ms pushed down (θ grows) on top of gravity compensation
      for (int i = 0; i < 3; ++i) {
        p.rxpdo(i).controlword = c4::kEnableOperation;
        p.rxpdo(i).target_torque = static_cast<std::int16_t>(hold_permille(p, i) + 300);
      }
      p.step();
    }
    ASSERT_GT(p.state().qd.minCoeff(), 1.0);
    command_all(p, c4::kQuickStop, 0);
    int n = 0, in_qsa_after_standstill = 0;
    while (!all_in(p, DriveState::switch_on_disabled) && n < 16000) {
      p.step();
      ++n;
      if (p.state().qd.cwiseAbs().maxCoeff() < 0.05) in_qsa_after_standstill += 1;
    }
    ASSERT_TRUE(all_in(p, DriveState::switch_on_disabled));
    EXPECT_LT(n, 4000);
    const Vector3d stopped = p.platform_position();
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(p.brake_engaged(i), brakes);
      EXPECT_FALSE(p.robot().power_stage_enabled(i));
    }
    if (brakes) {
      EXPECT_GE(in_qsa_after_standstill, 230);  // the drive held during the engage delay
    }
    double worst = 0.0;
    for (int k = 0; k < 40000; ++k) {  // 5 s, quick stop still commanded
      p.step();
      worst = std::max(worst, (p.platform_position() - stopped).norm());
    }
    if (brakes) {
      EXPECT_LT(worst, 0.5e-3) << "m";
      EXPECT_LT(p.state().qd.cwiseAbs().maxCoeff(), 1e-6);
      RecordProperty("platform_drift_5s_m", testing::PrintToString(worst));
    } else {
      EXPECT_GT(worst, 0.05);
    }
  }
}

// Fault reaction: power stage off at once, the brake grips only after its 30 ms engage delay: the arm
// falls during the delay (free, from rest under gravity), is then caught by the slipping brake and held.
TEST(PlantBrake, FaultReactionTheArmFallsOnlyDuringTheEngageDelay) {
  PlantConfig cfg = plant_config(ParameterSet::robot, false);
  cfg.initial_q = Vector3d(0.3, 0.5, 0.4);  // arms near horizontal: a large gravity torque
  Plant p(cfg);
  enable(p);
  for (int k = 0; k < 800; ++k) {  // 0.1 s holding against gravity
    for (int i = 0; i < 3; ++i) p.rxpdo(i).target_torque = hold_permille(p, i);
    p.step();
  }
  for (int i = 0; i < 3; ++i) p.inject_drive_fault(i, c4::kErrorOverCurrent);
  const Vector3d q0 = p.state().q;
  ASSERT_LT(p.state().qd.cwiseAbs().maxCoeff(), 0.05);
  int gripped_at = -1;
  double fall_at_grip = 0.0;
  for (int k = 0; k < 2000 && gripped_at < 0; ++k) {
    p.step();
    for (int i = 0; i < 3; ++i) ASSERT_FALSE(p.robot().power_stage_enabled(i)) << k;  // off at once
    if (p.brake_engaged(0)) {
      gripped_at = k;
      fall_at_grip = (p.state().q - q0).cwiseAbs().maxCoeff();
    }
  }
  EXPECT_EQ(gripped_at, 240);  // 30 ms
  EXPECT_GT(fall_at_grip, 2e-3);  // it did fall meanwhile (rad)
  EXPECT_LT(fall_at_grip, 0.05);
  for (int k = 0; k < 800; ++k) p.step();  // 0.1 s: caught
  const Vector3d caught = p.state().q;
  const Vector3d x_caught = p.platform_position();
  EXPECT_LT((caught - q0).cwiseAbs().maxCoeff(), 2.0 * fall_at_grip);
  for (int k = 0; k < 16000; ++k) p.step();  // then held for 2 s
  EXPECT_LT((p.state().q - caught).cwiseAbs().maxCoeff() * kCountsPerRad, 3.0);
  EXPECT_LT((p.platform_position() - x_caught).norm(), 1e-5);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(decode_statusword(p.txpdo(i).statusword), DriveState::fault);
  RecordProperty("fall_during_engage_delay_rad", testing::PrintToString(fall_at_grip));
}

// A controlled disable from Operation enabled (Disable voltage, Shutdown, Disable operation): the new
// state is shown at once, the drive holds with its hold loop until the brake grips, then the power
// stage goes off; the arm has not moved.
TEST(PlantBrake, ControlledDisableHoldsUntilTheBrakeGrips) {
  for (std::uint16_t cw : {c4::kDisableVoltage, c4::kShutdown, c4::kDisableOperation}) {
    PlantConfig cfg = plant_config(ParameterSet::robot, true);
    cfg.initial_q = Vector3d(0.3, 0.5, 0.4);
    Plant p(cfg);
    enable(p);
    for (int k = 0; k < 800; ++k) {
      for (int i = 0; i < 3; ++i) p.rxpdo(i).target_torque = hold_permille(p, i);
      p.step();
    }
    const Vector3d q0 = p.state().q;
    command_all(p, cw, 0);
    for (int k = 0; k < 240; ++k) {
      p.step();
      ASSERT_TRUE(p.robot().power_stage_enabled(0)) << k;
      ASSERT_FALSE(p.brake_engaged(0));
      ASSERT_NE(decode_statusword(p.txpdo(0).statusword), DriveState::operation_enabled);
    }
    p.step();
    EXPECT_TRUE(p.brake_engaged(0));
    p.step();
    EXPECT_FALSE(p.robot().power_stage_enabled(0));
    for (int k = 0; k < 4000; ++k) p.step();
    EXPECT_LT((p.state().q - q0).cwiseAbs().maxCoeff(), 2e-4) << "controlword " << cw;
  }
}

/// A scripted run touching most of the model: enable (brake release), torque profile, saturation, a
/// jump, a fault (the brake grips), a reset, a quick stop (braking, then the brake). Everything observable is appended as raw bytes.
std::vector<unsigned char> scripted_run(Plant* interleave, bool perturb = false) {
  PlantConfig cfg = plant_config(ParameterSet::sim_plant, true);
  cfg.initial_q = Vector3d(0.1, 0.25, -0.2);
  Plant p(cfg);
  std::vector<unsigned char> out;
  const auto put = [&](const void* d, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(d);
    out.insert(out.end(), b, b + n);
  };
  for (int k = 0; k < 4000; ++k) {  // 0.5 s
    const double t = k * Plant::kDriveCycle;
    std::uint16_t cw = c4::kEnableOperation;
    if (k < 3) cw = k == 0 ? c4::kDisableVoltage : k == 1 ? c4::kShutdown : c4::kSwitchOn;
    if (k >= 3000 && k < 3010) cw = c4::kFaultReset;
    if (k >= 3500) cw = c4::kQuickStop;
    for (int i = 0; i < 3; ++i) {
      p.rxpdo(i).controlword = cw;
      p.rxpdo(i).modes_of_operation = c4::kModeCyclicSyncTorque;
      p.rxpdo(i).target_torque = static_cast<std::int16_t>(std::lround(300.0 * std::sin(20.0 * t + i)));
      // 1 ‰ for one cycle (in Operation enabled: the brake release delay ends at k = 403)
      if (perturb && k == 500 && i == 1) p.rxpdo(i).target_torque += 1;
      p.rxpdo(i).touch_probe_function = c4::kTpEnable | c4::kTpPositiveEdge | c4::kTpContinuous;
    }
    if (k == 1000) p.inject_drive_saturation(0, 100);
    if (k == 1500) p.inject_encoder_jump(1, 12345);
    if (k == 2000) p.inject_drive_fault(2, c4::kErrorDeviceTemperature);
    if (k == 2500) p.inject_measurement_nan(0, true);
    p.step();
    if (interleave) interleave->step();  // another plant stepping in between must not matter
    put(p.state().q.data(), sizeof(double) * 3);
    put(p.state().qd.data(), sizeof(double) * 3);
    put(p.state().motor_torque.data(), sizeof(double) * 3);
    for (int i = 0; i < 3; ++i) {
      const TxPdo& tx = p.txpdo(i);
      put(&tx.statusword, sizeof tx.statusword);
      put(&tx.position_actual_value, sizeof tx.position_actual_value);
      put(&tx.velocity_actual_value, sizeof tx.velocity_actual_value);
      put(&tx.torque_actual_value, sizeof tx.torque_actual_value);
      put(&tx.digital_inputs, sizeof tx.digital_inputs);
      put(&tx.error_code, sizeof tx.error_code);
      put(&tx.touch_probe_pos1_pos_value, sizeof tx.touch_probe_pos1_pos_value);
      const double pos = p.robot().sensors(i).position;
      put(&pos, sizeof pos);
    }
  }
  return out;
}

TEST(PlantFacade, DeterministicBitForBit) {
  const std::vector<unsigned char> a = scripted_run(nullptr);
  Plant other(plant_config(ParameterSet::robot, true));
  const std::vector<unsigned char> b = scripted_run(&other);
  const std::vector<unsigned char> c = scripted_run(nullptr);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size()));
  EXPECT_EQ(0, std::memcmp(a.data(), c.data(), a.size()));
  // the comparison is sensitive: 1 ‰ more torque on one axis for one cycle changes the bytes
  const std::vector<unsigned char> d = scripted_run(nullptr, true);
  ASSERT_EQ(a.size(), d.size());
  EXPECT_NE(0, std::memcmp(a.data(), d.data(), a.size()));
}

}  // namespace
}  // namespace deltaplc::sim::plant
