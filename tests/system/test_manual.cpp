// System tests (issue 6), manual mode and the safe state after a stop: jog through G_HostCmd like
// an HMI's hold-to-run button, on the simulated robot; positions are the plant's truth.
#include <cmath>

#include "deltaplc_plc.hpp"
#include "rig.hpp"

namespace deltaplc::system_test {
namespace {

Eigen::Vector3d joints(Rig& r) { return r.io().plant().state().q; }

// E_JogMode as the variable table stores it (an enumeration is its DINT value online).
void set_jog_mode(Rig& r, deltaplc_plc::E_JogMode m) {  // by name, as an operator or the HMI writes it
  r.online().write("G_HostCmd.JogMode", m == deltaplc_plc::E_JogMode::JogCartesian ? "JogCartesian" : "JogJoint");
}
constexpr auto kJogJoint = deltaplc_plc::E_JogMode::JogJoint;
constexpr auto kJogCartesian = deltaplc_plc::E_JogMode::JogCartesian;

// Hold the jog button for `hold_ns`, release, and wait until the jog has ramped down (Done).
void jog(Rig& r, deltaplc_plc::E_JogMode mode, int axis, double velocity, std::int64_t hold_ns) {
  set_jog_mode(r, mode);
  r.online().set<iec::INT>("G_HostCmd.JogAxis", static_cast<iec::INT>(axis));
  r.set("G_HostCmd.JogVelocity", velocity);
  r.set("G_HostCmd.Jog", true);
  r.run(hold_ns);
  r.set("G_HostCmd.Jog", false);
  ASSERT_TRUE(r.run_until([&] { return r.get_bool("Motion.JogCmd.Done"); }, 2 * kS)) << "jog did not end";
  r.run(50 * kMs);
}

TEST(Manual, JointJogBeforeHomingMovesOnlyThatJointAndHoldsItThere) {
  Rig r;
  r.set("G_HostCmd.Power", true);
  ASSERT_TRUE(r.run_until([&] { return r.st().state == state("GroupStandby"); }, 3 * kS));
  r.run(200 * kMs);
  EXPECT_EQ(r.st().phase, phase("PhaseJointHold"));
  const Eigen::Vector3d q0 = joints(r);
  jog(r, kJogJoint, 2, 0.2, 1 * kS);  // 0.2 rad/s for 1 s (+ the ramps at 2 rad/s²)
  const Eigen::Vector3d q1 = joints(r);
  EXPECT_NEAR(q1(1) - q0(1), 0.2, 0.03);  // joint 2 moved by ≈ v·t
  EXPECT_LT(std::abs(q1(0) - q0(0)), 2e-3);  // the others are held by their single-axis loops
  EXPECT_LT(std::abs(q1(2) - q0(2)), 2e-3);
  EXPECT_EQ(r.st().state, state("GroupStandby"));
  EXPECT_EQ(r.st().phase, phase("PhaseJointHold"));  // still not homed, not Ready
  r.run(1 * kS);
  EXPECT_LT((joints(r) - q1).norm(), 1e-3) << "held where the jog ended";
  EXPECT_EQ(r.app.metrics().error_stops, 0u);
}

TEST(Manual, CartesianJogAfterHomingMovesThePlatformAlongTheAxis) {
  Rig r;
  ASSERT_TRUE(r.power_and_home());
  const Eigen::Vector3d x0 = r.truth();
  jog(r, kJogCartesian, 1, 0.05, 1 * kS);  // +x at 0.05 m/s for 1 s
  const Eigen::Vector3d x1 = r.truth();
  EXPECT_NEAR(x1.x() - x0.x(), 0.05, 0.01);
  EXPECT_LT(std::abs(x1.y() - x0.y()), 0.5e-3);  // computed torque keeps the other two axes
  EXPECT_LT(std::abs(x1.z() - x0.z()), 0.5e-3);
  EXPECT_EQ(r.st().phase, phase("PhaseReady"));
  jog(r, kJogCartesian, 3, -0.05, 500 * kMs);  // up (z decreases), 25 mm
  const Eigen::Vector3d x2 = r.truth();
  EXPECT_NEAR(x2.z() - x1.z(), -0.025, 0.006);
  EXPECT_LT(std::abs(x2.x() - x1.x()), 0.5e-3);
  EXPECT_EQ(r.app.metrics().error_stops, 0u);
}

TEST(Manual, CartesianJogIsRefusedBeforeHoming) {
  Rig r;
  r.set("G_HostCmd.Power", true);
  ASSERT_TRUE(r.run_until([&] { return r.st().state == state("GroupStandby"); }, 3 * kS));
  set_jog_mode(r, kJogCartesian);
  r.online().set<iec::INT>("G_HostCmd.JogAxis", 1);
  r.set("G_HostCmd.JogVelocity", 0.05);
  r.set("G_HostCmd.Jog", true);
  ASSERT_TRUE(r.run_until([&] { return r.get_bool("Motion.JogCmd.Error"); }, 1 * kS));
  EXPECT_EQ(DeltaApplication::error_name(r.get_int("Motion.JogCmd.ErrorID")), std::string("ErrNotHomed"));
  r.set("G_HostCmd.Jog", false);
}

// After an e-stop in auto the drives stop the arms and their holding brakes keep them there: the
// safe state is one that stays put (no torque, no fall under gravity).
TEST(SafeState, AfterAnEStopInAutoTheRobotStaysWhereItStopped) {
  DeltaOptions o;
  o.auto_sequence = true;
  Rig r(o);
  ASSERT_TRUE(r.run_until([&] { return r.st().phase == phase("PhaseAuto"); }, 30 * kS));
  r.run(400 * kMs);
  r.io().set_estop_pressed(true);
  r.run(300 * kMs);  // quick stop in the drives, brakes engaged
  EXPECT_EQ(r.st().phase, phase("PhaseEStop"));
  const Eigen::Vector3d x_stop = r.truth();
  r.run(5 * kS);
  EXPECT_LT((r.truth() - x_stop).norm(), 1e-3) << "the platform sagged after the e-stop";
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.io().target_torque(i), 0);
    EXPECT_TRUE(r.io().plant().drive(i).brake_engaged()) << "axis " << i;
  }
}

}  // namespace
}  // namespace deltaplc::system_test
