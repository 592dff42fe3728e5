// System tests (issue 6): the runtime hosting plc/ (C_DeltaPlc) on the simulated robot through
// PlantIo, commanded like an HMI (G_HostCmd online, G_HostStatus and the PLCopen blocks' answers
// read back), on the simulated clock. Positions are the plant's truth (Plant::platform_position).
#include <algorithm>
#include <limits>
#include <random>

#include "deltaplc/runtime/value.hpp"
#include "deltaplc/sim/kinematics.hpp"
#include "rig.hpp"

namespace deltaplc::system_test {
namespace {

using runtime::OnlineAccess;

constexpr std::uint16_t kQuickStop = 0x0002;  // 0x6040 quick stop command (plc/README.md)

double dist(const Eigen::Vector3d& a, double x, double y, double z) { return (a - Eigen::Vector3d(x, y, z)).norm(); }

bool outputs_all_zero(const runtime::PlantIo& io) {
  const auto& o = io.last_outputs();
  return std::all_of(o.begin(), o.end(), [](std::uint8_t b) { return b == 0; });
}

// ---------------------------------------------------------------------------- full sequence
TEST(FullSequence, PowerUpHomingOriginHundredPickPlaceCyclesThenStop) {
  DeltaOptions o;
  o.auto_sequence = true;
  o.cycles = 100;
  Rig r(o);
  // Every cycle: torque outputs within the drive's 1.5 × rated, a task-space setpoint in auto.
  int max_permille = 0;
  r.app.on_cycle = [&](DeltaApplication& a, OnlineAccess&, std::int64_t) {
    for (int i = 0; i < 3; ++i) max_permille = std::max(max_permille, std::abs(int{a.plant_io()->target_torque(i)}));
  };
  ASSERT_TRUE(r.run_until([&] { return r.app.host_step() == HostStep::Done; }, 200 * kS))
      << "host step " << to_string(r.app.host_step()) << ", phases " << join(phases_of(r.app.transitions()));

  // The fig. 4-6 sequence, each phase in its PLCopen group state.
  const std::vector<std::pair<const char*, const char*>> expected = {
      {"GroupDisabled", "PhasePowerUp"},     {"GroupDisabled", "PhaseEnabling"}, {"GroupStandby", "PhaseJointHold"},
      {"GroupHoming", "PhaseHomingSearch"},  {"GroupHoming", "PhaseHomingIndex"}, {"GroupHoming", "PhaseToOrigin"},
      {"GroupStandby", "PhaseReady"},        {"GroupMoving", "PhasePlanning"},   {"GroupMoving", "PhaseAuto"},
      {"GroupStandby", "PhaseReady"}};
  const auto& log = r.app.transitions();
  ASSERT_EQ(log.size(), expected.size()) << join(phases_of(log));
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_STREQ(DeltaApplication::state_name(log[i].state), expected[i].first) << "transition " << i;
    EXPECT_STREQ(DeltaApplication::phase_name(log[i].phase), expected[i].second) << "transition " << i;
  }
  // Ready at the origin; the auto cycle ends its last return stroke at P1.
  EXPECT_EQ(r.st().cycles_done, 100);
  EXPECT_LT(dist(r.truth(), o.pick[0], o.pick[1], o.pick[2]), 0.5e-3) << r.truth().transpose();
  const auto& m = r.app.metrics();
  EXPECT_GT(m.track_samples, 50'000u);  // 100 round trips of two strokes of ~0.23 s each
  EXPECT_LT(m.track_max, 2e-3);         // thesis-grade tracking (the PLC faults at 20 mm)
  EXPECT_LT(m.track_mean(), 0.5e-3);
  EXPECT_LE(max_permille, 1500);
  EXPECT_EQ(m.error_stops, 0u);
  EXPECT_TRUE(m.command_errors.empty());
  EXPECT_EQ(m.nonfinite_torque, 0u);
  EXPECT_EQ(r.io().failed_steps(), 0u);
  for (std::size_t t = 0; t < r.rt->task_count(); ++t) {
    EXPECT_EQ(r.rt->statistics(t).overruns, 0u) << r.rt->task(t).name;
    EXPECT_EQ(r.rt->statistics(t).program_faults, 0u) << r.rt->task(t).name;
  }

  // Stop: FB_GroupStop, power off by the PLC, then the runtime's safe outputs.
  const auto rep = r.rt->shutdown(2 * kS);
  EXPECT_TRUE(rep.controlled_stop_done);
  EXPECT_EQ(r.app.host_step(), HostStep::Off);
  EXPECT_FALSE(r.st().power_on);
  EXPECT_TRUE(rep.outputs_safe);
  EXPECT_TRUE(outputs_all_zero(r.io()));
}

// ------------------------------------------------------------------- homing from random poses
TEST(Homing, FromTenRandomInitialPosesEndsAtTheOriginWithinATenthOfAMillimetre) {
  std::mt19937 gen(20240613u);
  std::uniform_real_distribution<double> angle(-0.55, 1.55);  // inside the PLC's joint range
  int done = 0, tried = 0;
  while (done < 10) {
    ASSERT_LT(++tried, 100) << "too few assemblable poses";
    const std::array<double, 3> q{angle(gen), angle(gen), angle(gen)};
    DeltaOptions o;
    o.initial_joints = runtime::cli::Vec3{q[0], q[1], q[2]};
    Rig r(o);
    if (r.truth().isZero()) continue;  // no closed mechanism at these angles (FK fails): not a pose
    ++done;
    SCOPED_TRACE("initial joints " + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " + std::to_string(q[2]));
    ASSERT_TRUE(r.power_and_home(60 * kS)) << join(phases_of(r.app.transitions())) << " error "
                                           << DeltaApplication::error_name(r.st().error_id);
    EXPECT_LT(dist(r.truth(), 0.0, 0.0, 0.700), 0.1e-3) << r.truth().transpose();
    EXPECT_TRUE(r.st().homed);
    EXPECT_EQ(r.app.metrics().error_stops, 0u);
  }
}

// ----------------------------------------------------------------------------- bad commands
struct BadCommands : ::testing::Test {
  // Pulses G_HostCmd.<cmd>, returns the block's ErrorID (MotionOk if it did not answer Error).
  int pulse(Rig& r, const std::string& cmd, const std::string& block) {
    r.set("G_HostCmd." + cmd, true);
    r.run_until([&] { return r.get_bool("Motion." + block + ".Error") || r.get_bool("Motion." + block + ".Done"); },
                2 * kS);
    const int id = r.get_bool("Motion." + block + ".Error") ? r.get_int("Motion." + block + ".ErrorID") : 0;
    r.set("G_HostCmd." + cmd, false);
    r.run(5 * kMs);
    return id;
  }
  void set_request(Rig& r, double x1, double x2, double height, double period) {
    r.set_vec("G_HostCmd.P1", x1, 0.0, 0.75);
    r.set_vec("G_HostCmd.P2", x2, 0.0, 0.75);
    r.set("G_HostCmd.Height", height);
    r.set("G_HostCmd.MotionTime", period);
    r.set("G_HostCmd.Dwell", 0.05);
  }
};

TEST_F(BadCommands, AreRejectedWithTheirErrorIdCountedAndTheRobotStaysAtRest) {
  Rig r;
  // Wrong state: nothing powered yet.
  EXPECT_EQ(pulse(r, "Home", "Home"), error("ErrNotPowered"));
  ASSERT_TRUE(r.power_and_home());
  const std::size_t errors0 = r.app.metrics().command_errors.size();
  const Eigen::Vector3d x0 = r.truth();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    double x1, height, period;
    const char* cmd;
    const char* block;
    const char* expected;
  };
  const Case cases[] = {
      {0.15, 0.025, 0.0, "Reset", "Reset", "ErrWrongState"},  // reset outside GroupErrorStop
      {0.9, 0.025, 0.0, "Auto", "MoveCmd", "ErrTargetUnreachable"},
      {nan, 0.025, 0.0, "Auto", "MoveCmd", "ErrNotFinite"},
      {0.15, 0.5, 0.0, "Auto", "MoveCmd", "ErrHeightOutOfRange"},
      {0.15, 0.025, 20.0, "Auto", "MoveCmd", "ErrPeriodOutOfRange"},
      {0.15, 0.025, -1.0, "Auto", "MoveCmd", "ErrPeriodOutOfRange"},
      {0.15, 0.025, 0.11, "Auto", "MoveCmd", "ErrPeriodTooShort"},
  };
  int n = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.expected);
    set_request(r, c.x1, -0.15, c.height, c.period);
    EXPECT_EQ(DeltaApplication::error_name(pulse(r, c.cmd, c.block)), std::string(c.expected));
    ++n;
    r.run(200 * kMs);  // a plan refused late (too short) must not have moved anything either
    EXPECT_EQ(r.st().state, state("GroupStandby"));
    EXPECT_EQ(r.st().phase, phase("PhaseReady"));
    EXPECT_LT((r.truth() - x0).norm(), 0.05e-3);
  }
  EXPECT_EQ(r.app.metrics().command_errors.size(), errors0 + static_cast<std::size_t>(n));
  EXPECT_EQ(r.app.metrics().error_stops, 0u);
}

TEST_F(BadCommands, WhileMovingAreRejectedAndTheCycleGoesOn) {
  DeltaOptions o;
  o.auto_sequence = true;
  Rig r(o);
  ASSERT_TRUE(r.run_until([&] { return r.st().phase == phase("PhaseAuto"); }, 30 * kS));
  r.run(300 * kMs);
  EXPECT_EQ(DeltaApplication::error_name(pulse(r, "Home", "Home")), std::string("ErrGroupBusy"));
  EXPECT_EQ(DeltaApplication::error_name(pulse(r, "Reset", "Reset")), std::string("ErrWrongState"));
  r.online().set<iec::INT>("G_HostCmd.JogAxis", 1);
  r.set("G_HostCmd.JogVelocity", 0.1);
  EXPECT_EQ(DeltaApplication::error_name(pulse(r, "Jog", "JogCmd")), std::string("ErrGroupBusy"));
  EXPECT_EQ(r.app.metrics().command_errors.size(), 3u);
  const int picks = r.st().cycles_done;
  r.run(3 * kS);
  EXPECT_EQ(r.st().phase, phase("PhaseAuto"));
  EXPECT_GT(r.st().cycles_done, picks);  // still moving
  EXPECT_EQ(r.app.metrics().error_stops, 0u);
}

// -------------------------------------------------------------------------------- e-stop
// A reference run (auto, a controlled stop at 14 s) gives the phases and their times; then, for
// instants at the start, middle and end of every phase, the same run with the e-stop circuit
// opened there: the cycle that latches %IX96.0 = FALSE must itself send quick stop and torque 0.
struct EStopRun {
  static constexpr std::int64_t kStopAt = 14 * kS;
  static DeltaOptions options() {
    DeltaOptions o;
    o.auto_sequence = true;
    return o;
  }
  static void script(Rig& r, std::int64_t t) {
    if (t == kStopAt) r.set("G_HostCmd.Stop", true);
  }
};

TEST(EStop, AtAnyMomentOfAnyStateQuickStopAndZeroTorqueInTheCycleThatSeesIt) {
  std::vector<runtime::cli::Transition> ref;
  {
    Rig r(EStopRun::options());
    r.app.on_cycle = [&](DeltaApplication&, OnlineAccess&, std::int64_t t) { EStopRun::script(r, t); };
    r.run(EStopRun::kStopAt + 400 * kMs);
    ref = r.app.transitions();
    ASSERT_EQ(DeltaApplication::phase_name(ref.back().phase), std::string("PhaseStopping")) << join(phases_of(ref));
  }
  std::vector<std::int64_t> instants;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const std::int64_t a = ref[i].t_ns;
    const std::int64_t b = i + 1 < ref.size() ? ref[i + 1].t_ns : a + 200 * kMs;  // stopping lasts ~StopTime
    for (std::int64_t t : {a, a + (b - a) / 2 / kMs * kMs, b - kMs})
      if (t >= a && t < b && (instants.empty() || instants.back() != t)) instants.push_back(t);
  }
  ASSERT_GE(instants.size(), 25u);
  std::vector<std::string> phases_hit;
  for (const std::int64_t at : instants) {
    SCOPED_TRACE("e-stop at " + std::to_string(at / kMs) + " ms");
    Rig r(EStopRun::options());
    bool checked = false;
    int nonzero_after = 0;
    std::string phase_before;
    r.app.on_cycle = [&](DeltaApplication& a, OnlineAccess&, std::int64_t t) {
      EStopRun::script(r, t);
      runtime::PlantIo& io = *a.plant_io();
      if (t == at) {
        phase_before = DeltaApplication::phase_name(a.status().phase);
        io.set_estop_pressed(true);  // the next cycle's read_inputs latches it
      } else if (t == at + kMs) {
        checked = true;
        EXPECT_EQ(a.status().state, state("GroupErrorStop"));
        EXPECT_EQ(a.status().phase, phase("PhaseEStop"));
        EXPECT_TRUE(a.status().estop);
        for (int i = 0; i < 3; ++i) {
          EXPECT_EQ(io.controlword(i), kQuickStop) << "drive " << i + 1;
          EXPECT_EQ(io.target_torque(i), 0) << "drive " << i + 1;
        }
      } else if (t > at) {
        for (int i = 0; i < 3; ++i) nonzero_after += io.target_torque(i) != 0;
      }
    };
    r.run(at + 50 * kMs);
    EXPECT_TRUE(checked);
    EXPECT_EQ(nonzero_after, 0);
    EXPECT_EQ(r.app.metrics().nonfinite_torque, 0u);
    if (std::find(phases_hit.begin(), phases_hit.end(), phase_before) == phases_hit.end()) phases_hit.push_back(phase_before);
  }
  // Every phase of the reference run was hit (power-up ... stopping).
  EXPECT_EQ(phases_hit.size(), phases_of(ref).size()) << join(phases_hit);
}

// ------------------------------------------------------------------------------ watchdog
TEST(Watchdog, ForcedOverrunOfTheMotionTaskFaultsWithSafeOutputs) {
  DeltaOptions o;
  o.auto_sequence = true;
  Rig r(o);
  ASSERT_TRUE(r.run_until([&] { return r.st().phase == phase("PhaseAuto"); }, 30 * kS));
  r.run(200 * kMs);
  const auto motion = r.rt->find_task("MotionTask");
  ASSERT_TRUE(motion.has_value());
  ASSERT_FALSE(outputs_all_zero(r.io()));  // torque is being sent
  r.rt->inject_exec_time(*motion, 1'500'000);  // 1.5 ms > the 1 ms watchdog limit
  r.run(2 * kMs);
  ASSERT_TRUE(r.rt->faulted());
  const auto f = r.rt->fault();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->cause, runtime::FaultCause::CycleTooLong);
  EXPECT_STREQ(f->task_name, "MotionTask");
  EXPECT_GE(r.rt->safe_output_writes(), 1u);
  EXPECT_TRUE(outputs_all_zero(r.io()));  // controlword 0, torque 0 on every drive
  const std::uint64_t writes = r.io().output_writes();
  r.run(100 * kMs);
  EXPECT_GT(r.io().output_writes(), writes);  // the I/O keeps exchanging the frozen safe image
  EXPECT_TRUE(outputs_all_zero(r.io()));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r.io().plant().rxpdo(i).target_torque, 0);
  const auto rep = r.rt->shutdown(2 * kS);
  EXPECT_TRUE(rep.skipped_for_fault);
  EXPECT_TRUE(outputs_all_zero(r.io()));
}

// After acknowledge_fault() the host side runs again (issue 14: DeltaApplication's fault flag was
// never cleared, so its heartbeat stayed silent and a later shutdown claimed a controlled stop
// without sending one).
TEST(Watchdog, AfterTheAcknowledgementTheHostSideRunsAgainAndStopsTheRobotAtShutdown) {
  DeltaOptions o;
  o.auto_sequence = true;
  Rig r(o);
  ASSERT_TRUE(r.run_until([&] { return r.st().phase == phase("PhaseAuto"); }, 30 * kS));
  const auto motion = r.rt->find_task("MotionTask");
  ASSERT_TRUE(motion.has_value());
  r.rt->inject_exec_time(*motion, 1'500'000);
  r.run(2 * kMs);
  ASSERT_TRUE(r.rt->faulted());
  r.run(50 * kMs);
  const int beat_faulted = r.get_int("G_HostCmd.Heartbeat");
  r.run(300 * kMs);
  EXPECT_EQ(r.get_int("G_HostCmd.Heartbeat"), beat_faulted);  // nothing of the host side runs in the fault state
  EXPECT_EQ(r.app.host_step(), HostStep::Auto);               // its sequence is frozen where the fault found it
  r.rt->acknowledge_fault();
  ASSERT_FALSE(r.rt->faulted());
  r.run(300 * kMs);
  // The sequence runs again and sees the aborted move; having stopped commanding the robot it no
  // longer beats (issue 15: the runtime is a host only while its own sequence commands the robot).
  EXPECT_EQ(r.app.host_step(), HostStep::Aborted);
  EXPECT_EQ(r.get_int("G_HostCmd.Heartbeat"), beat_faulted);
  // The programs ran again: the PLC found its drives disabled by the safe outputs.
  EXPECT_EQ(r.st().state, state("GroupErrorStop"));
  EXPECT_EQ(DeltaApplication::error_name(r.st().error_id), std::string("ErrDriveDisabled"));
  const auto rep = r.rt->shutdown(2 * kS);
  EXPECT_FALSE(rep.skipped_for_fault);
  EXPECT_TRUE(rep.controlled_stop_done);
  EXPECT_EQ(r.app.host_step(), HostStep::Off);
  EXPECT_FALSE(r.st().power_on);
  EXPECT_TRUE(outputs_all_zero(r.io()));
}

// ------------------------------------------------------------------- issue #5 plant faults
// In auto, inject a fault and watch every output image: bounded, never non-finite, and the group
// ends in GroupErrorStop with torque 0 (or, for a fault the PDOs cannot carry, runs on normally).
struct PlantFault : ::testing::Test {
  struct Watch {
    int max_permille = 0;
    int nonzero_in_error_stop = 0;
  };
  static std::unique_ptr<Rig> in_auto() {
    DeltaOptions o;
    o.auto_sequence = true;
    auto r = std::make_unique<Rig>(o);
    EXPECT_TRUE(r->run_until([&] { return r->st().phase == phase("PhaseAuto"); }, 30 * kS));
    r->run(300 * kMs);
    return r;
  }
  static void watch(Rig& r, Watch& w) {
    r.app.on_cycle = [&w](DeltaApplication& a, OnlineAccess&, std::int64_t) {
      const bool es = a.status().state == state("GroupErrorStop");
      for (int i = 0; i < 3; ++i) {
        const int tq = a.plant_io()->target_torque(i);
        w.max_permille = std::max(w.max_permille, std::abs(tq));
        if (es) w.nonzero_in_error_stop += tq != 0;
      }
    };
  }
  static void expect_error_stop(Rig& r, const Watch& w, const char* error_id) {
    EXPECT_EQ(r.st().state, state("GroupErrorStop")) << join(phases_of(r.app.transitions()));
    EXPECT_EQ(DeltaApplication::error_name(r.st().error_id), std::string(error_id));
    EXPECT_EQ(w.nonzero_in_error_stop, 0);
    EXPECT_LE(w.max_permille, 1500);
    EXPECT_EQ(r.app.metrics().nonfinite_torque, 0u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(r.io().target_torque(i), 0);
  }
};

TEST_F(PlantFault, MeasurementNanInThePlantCannotReachTheIntegerPdosTheCycleRunsOn) {
  auto r = in_auto();
  Watch w;
  watch(*r, w);
  const int picks = r->st().cycles_done;
  r->io().plant().inject_measurement_nan(0, true);  // the SI reading; 0x6064/0x606C are counts
  r->run(3 * kS);
  EXPECT_EQ(r->st().phase, phase("PhaseAuto"));
  EXPECT_GT(r->st().cycles_done, picks);
  EXPECT_LE(w.max_permille, 1500);
  EXPECT_EQ(r->app.metrics().nonfinite_torque, 0u);
}

TEST_F(PlantFault, NanInThePlcMeasuredStateEndsInErrorStopWithZeroTorque) {
  auto r = in_auto();
  Watch w;
  watch(*r, w);
  // Every joint angle the PLC derives from the counts becomes NaN (the scaling is forced NaN).
  r->online().force("Motion.Group.Config.Scaling.CountsPerRev", "nan");
  r->run(50 * kMs);
  // Whichever supervision sees it first: the following error check (NaN position), the
  // controller's refusal or the safety stage's non-finite torque.
  const std::string id = DeltaApplication::error_name(r->st().error_id);
  EXPECT_TRUE(id == "ErrFollowingError" || id == "ErrControllerFault" || id == "ErrTorqueNotFinite") << id;
  expect_error_stop(*r, w, id.c_str());
  EXPECT_EQ(r->app.metrics().error_stops, 1u);
}

TEST_F(PlantFault, EncoderJumpEndsInErrorStopWithZeroTorque) {
  auto r = in_auto();
  Watch w;
  watch(*r, w);
  r->io().plant().inject_encoder_jump(1, 20000);  // 60 mrad at the joint
  r->run(100 * kMs);
  expect_error_stop(*r, w, "ErrEncoderImplausible");
  EXPECT_FALSE(r->st().homed);  // the reference is lost: re-homing is required
}

// Issue 14: a jump whose image at the platform is below MaxPosError (20 mm) was never seen. 16000
// counts in one cycle (47.9 mrad: 47.9 rad/s, above 1.2 × the motor's 39.27 rad/s) at the origin.
TEST_F(PlantFault, EncoderJumpBelowTheFollowingErrorLimitStopsInTheNextExchange) {
  DeltaOptions o;
  Rig r(o);
  ASSERT_TRUE(r.power_and_home());
  Watch w;
  watch(r, w);
  const auto q = [&](int i) { return r.online().read("G_HostStatus.Q[" + std::to_string(i + 1) + "]").as_real(); };
  Eigen::Vector3d q0(q(0), q(1), q(2));
  const sim::Geometry geo{};
  Eigen::Vector3d q1 = q0;
  q1[2] += 16000.0 * 2 * M_PI / (16.0 * 131072.0);
  const double image = (sim::forward_kinematics(geo, q1).X - sim::forward_kinematics(geo, q0).X).norm();
  ASSERT_LT(image, 0.020) << "the jump's platform image must be below MaxPosError";
  ASSERT_GT(image, 0.005);
  r.io().plant().inject_encoder_jump(2, 16000);
  r.run(3 * kMs);
  expect_error_stop(r, w, "ErrEncoderImplausible");
  EXPECT_FALSE(r.st().homed);
}

// Issue 14: a frozen count (stale 0x6064 / 0x606C) let the arm run up to 626 mm before the following
// error or a limit switch stopped it. Now the standing count is seen within a few mm.
TEST_F(PlantFault, FrozenEncoderCountStopsBeforeTheArmRunsAway) {
  for (int axis = 0; axis < 3; ++axis) {
    auto r = in_auto();
    Watch w;
    watch(*r, w);
    double run_away = 0.0;
    r->app.on_cycle = [&, prev = r->app.on_cycle](DeltaApplication& a, OnlineAccess& on, std::int64_t t) {
      if (prev) prev(a, on, t);
      if (a.status().state == state("GroupErrorStop")) return;
      const auto& c = a.status().cmd_pos;
      run_away = std::max(run_away, (a.plant_io()->plant().platform_position() - Eigen::Vector3d(c[0], c[1], c[2])).norm());
    };
    const std::string pos = "G_Drive" + std::to_string(axis + 1) + "Position";
    const std::string vel = "G_Drive" + std::to_string(axis + 1) + "Velocity";
    r->online().force_value<iec::DINT>(pos, static_cast<iec::DINT>(r->online().read(pos).as_int()));
    r->online().force_value<iec::DINT>(vel, 0);
    ASSERT_TRUE(r->run_until([&] { return r->st().state == state("GroupErrorStop"); }, 2 * kS)) << "axis " << axis;
    r->run(5 * kMs);
    expect_error_stop(*r, w, "ErrEncoderImplausible");
    EXPECT_EQ(r->get_int("Motion.Group.ErrorAxis"), axis + 1);
    EXPECT_LT(run_away, 0.010) << "axis " << axis;
    EXPECT_FALSE(r->st().homed);
  }
}

TEST_F(PlantFault, SaturatedDriveEndsInErrorStopWithTorqueLimited) {
  auto r = in_auto();
  Watch w;
  watch(*r, w);
  r->io().plant().inject_drive_saturation(2, 50);  // 5 % of rated: cannot hold the arm
  ASSERT_TRUE(r->run_until([&] { return r->st().state == state("GroupErrorStop"); }, 2 * kS));
  r->run(20 * kMs);
  expect_error_stop(*r, w, "ErrFollowingError");
  EXPECT_FALSE(r->st().homed);  // issue 14: after a following error the reference is not trusted
  EXPECT_LE(std::abs(r->io().plant().drive(2).txpdo().torque_actual_value), 1500);
}

// ------------------------------------------------------------- a stop the PLC refuses (issue 14)
// The command line refuses an invalid --stop-time at start; a DeltaApplication built around that
// check (as a tool could) must still never call the drives cut while moving a controlled stop.
TEST(RefusedStop, IsReportedAsNoControlledStopWithExitStatus3) {
  for (const double stop_time : {0.0, -1.0}) {
    DeltaOptions o;
    o.auto_sequence = true;
    o.stop_time = stop_time;
    Rig r(o);
    ASSERT_TRUE(r.run_until([&] { return r.st().phase == phase("PhaseAuto"); }, 60 * kS))
        << "phases " << join(phases_of(r.app.transitions()));
    r.run(100 * kMs);  // in the middle of a stroke
    ASSERT_EQ(r.st().state, state("GroupMoving"));
    const auto rep = r.rt->shutdown(2 * kS);
    EXPECT_TRUE(rep.outputs_safe);
    if (stop_time == 0.0) {
      EXPECT_EQ(r.app.controlled_stop_problem(), "") << "the PLC's default stop time";
      EXPECT_EQ(r.app.exit_status(), 0);
    } else {
      EXPECT_NE(r.app.controlled_stop_problem().find("the PLC refused the stop (ErrInvalidParameter)"), std::string::npos)
          << r.app.controlled_stop_problem();
      EXPECT_EQ(r.app.exit_status(), 3);
    }
  }
}

}  // namespace
}  // namespace deltaplc::system_test
