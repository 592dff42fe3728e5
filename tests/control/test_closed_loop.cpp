// Closed loop of the compiled ST controllers (deltaplc_st: FB_ComputedTorque, FB_DeltaCascade3)
// against the independent reference plant (deltaplc_sim, sim_plant_params), see closed_loop.hpp:
// RK4 at 125 µs, control at 1 ms with zero-order hold, 1 ms first-order motor lag, no quantisation.
// Motion: quintic round trips [0.150, 0, 0.750] <-> [-0.150, 0, 0.750] m with a 25 mm lift, 50 ms
// dwell, 6 round trips (the thesis's simulation study ran 6).
//
// Checked: CTC with the controller's (mismatched, section 3.3) parameters tracks within 5 mm at
// T = 0.30 s; the thesis's single-axis scheme (position P around velocity PID, gains of the tuning
// procedure, no feedforward) has a larger max and mean error than CTC; torques stay within the
// 1.5 x rated limit. The figures are printed (RecordProperty and stdout).
#include <gtest/gtest.h>

#include <cstdio>

#include "closed_loop.hpp"

namespace deltaplc::control_test {
namespace {

RunStats run_ctc(const RoundTrips& traj, const sim::RobotParams& plant_params,
                 const deltaplc_st::ST_DeltaMass& model) {
  Plant plant(plant_params);
  EXPECT_TRUE(plant.reset_at(traj.P1));
  deltaplc_st::FB_ComputedTorque fb;
  Controller ctl = make_ctc(fb, traj);
  fb.Mass = model;
  return run_closed_loop(traj, plant, ctl);
}

RunStats run_cascade(const RoundTrips& traj, bool velocity_ff) {
  Plant plant(sim::sim_plant_params());
  EXPECT_TRUE(plant.reset_at(traj.P1));
  deltaplc_st::FB_DeltaCascade3 fb;
  const deltaplc_st::ST_JointCascadeGains gains{};  // the tuned defaults
  Controller ctl = make_cascade(fb, traj, gains, velocity_ff, plant.state().tau_m);
  return run_closed_loop(traj, plant, ctl);
}

void print(const char* name, double T, const RunStats& s) {
  std::printf("  %-34s T = %.2f s: max %6.3f mm, mean %6.3f mm, peak |tau| %5.2f N*m, saturated cycles %d\n",
              name, T, s.max_err * 1e3, s.mean_err * 1e3, s.max_tau_cmd, s.saturated_cycles);
}

TEST(ClosedLoop, ComputedTorqueWithMismatchedParametersTracksWithin5mm) {
  RoundTrips traj;  // T = 0.30 s
  const RunStats s = run_ctc(traj, sim::sim_plant_params(), deltaplc_st::F_DeltaMassSimController(9.81));
  print("CTC, controller parameters", traj.T, s);
  ASSERT_TRUE(s.ok);
  EXPECT_GT(s.samples, 30000);
  EXPECT_LT(s.max_err, 5e-3);
  EXPECT_GT(s.max_err, 0.0);
  EXPECT_LE(s.max_tau_cmd, kTorqueLimit + 1e-9);
  EXPECT_LE(s.max_tau_m, kTorqueLimit + 1e-9);
  EXPECT_EQ(s.saturated_cycles, 0) << "the motion is feasible: CTC should not need the limit";
  RecordProperty("ctc_max_err_mm", std::to_string(s.max_err * 1e3));
  RecordProperty("ctc_mean_err_mm", std::to_string(s.mean_err * 1e3));
  RecordProperty("ctc_peak_torque_Nm", std::to_string(s.max_tau_cmd));
}

TEST(ClosedLoop, MismatchIsWhatTheFeedbackCorrects) {
  // Same loop with the plant's own parameters in the controller: the remaining error is due to the
  // unmodelled motor lag and hold only, so it must be clearly smaller than with the mismatched set.
  RoundTrips traj;
  const RunStats mism = run_ctc(traj, sim::sim_plant_params(), deltaplc_st::F_DeltaMassSimController(9.81));
  const RunStats match = run_ctc(traj, sim::sim_plant_params(), deltaplc_st::F_DeltaMassSimPlant(9.81));
  print("CTC, controller parameters", traj.T, mism);
  print("CTC, plant parameters (matched)", traj.T, match);
  ASSERT_TRUE(mism.ok && match.ok);
  EXPECT_LT(match.mean_err, 0.5 * mism.mean_err);
  EXPECT_LT(match.max_err, mism.max_err);
  // and without feedback (Kp = Kv = 0) the mismatched model alone drifts away
  Plant plant(sim::sim_plant_params());
  ASSERT_TRUE(plant.reset_at(traj.P1));
  deltaplc_st::FB_ComputedTorque fb;
  Controller ctl = make_ctc(fb, traj);
  fb.Kp = 0.0;
  fb.Kv = 0.0;
  RoundTrips short_traj = traj;
  short_traj.trips = 1;
  const RunStats open = run_closed_loop(short_traj, plant, ctl);
  std::printf("  CTC feedforward only (Kp = Kv = 0), 1 round trip: max %.1f mm (ok %d)\n",
              open.max_err * 1e3, static_cast<int>(open.ok));
  EXPECT_TRUE(!open.ok || open.max_err > 5.0 * mism.max_err);
}

TEST(ClosedLoop, SingleAxisSchemeHasLargerErrorThanComputedTorque) {
  std::printf("  cascade gains: PosKp %.0f 1/s, VelKp %.0f N*m/(rad/s), VelKi %.1f N*m/rad, VelKd %.3f\n",
              deltaplc_st::ST_JointCascadeGains{}.PosKp, deltaplc_st::ST_JointCascadeGains{}.VelKp,
              deltaplc_st::ST_JointCascadeGains{}.VelKi, deltaplc_st::ST_JointCascadeGains{}.VelKd);
  for (double T : {0.35, 0.30, 0.25}) {
    RoundTrips traj;
    traj.T = T;
    const RunStats ctc = run_ctc(traj, sim::sim_plant_params(), deltaplc_st::F_DeltaMassSimController(9.81));
    const RunStats pid = run_cascade(traj, false);
    print("CTC, controller parameters", T, ctc);
    print("single-axis cascade (thesis 5.2)", T, pid);
    ASSERT_TRUE(ctc.ok && pid.ok) << "T = " << T;
    const double r_max = pid.max_err / ctc.max_err, r_mean = pid.mean_err / ctc.mean_err;
    std::printf("  ratio cascade / CTC at T = %.2f s: max %.2f, mean %.2f\n", T, r_max, r_mean);
    EXPECT_GT(r_max, 1.0) << "T = " << T;
    EXPECT_GT(r_mean, 1.0) << "T = " << T;
    EXPECT_LE(pid.max_tau_cmd, kTorqueLimit + 1e-9);
    EXPECT_LE(ctc.max_tau_cmd, kTorqueLimit + 1e-9);
    if (T >= 0.30 - 1e-9) {
      EXPECT_LT(ctc.max_err, 5e-3) << "T = " << T;
    }
    if (T == 0.30) {
      RecordProperty("cascade_max_err_mm", std::to_string(pid.max_err * 1e3));
      RecordProperty("cascade_mean_err_mm", std::to_string(pid.mean_err * 1e3));
      RecordProperty("ratio_max", std::to_string(r_max));
      RecordProperty("ratio_mean", std::to_string(r_mean));
    }
  }
}

TEST(ClosedLoop, VelocityFeedforwardVariantOfTheCascade) {
  // Not the thesis's scheme: the same cascade with the planned joint rates fed forward. Reported for
  // the record (in this noise-free simulation its stiff velocity loop tracks very closely); checked
  // only against the cascade without feedforward.
  RoundTrips traj;
  const RunStats ff = run_cascade(traj, true);
  const RunStats plain = run_cascade(traj, false);
  const RunStats ctc = run_ctc(traj, sim::sim_plant_params(), deltaplc_st::F_DeltaMassSimController(9.81));
  print("cascade + velocity feedforward", traj.T, ff);
  std::printf("  ratio (cascade + velocity ff) / CTC: max %.3f, mean %.3f\n", ff.max_err / ctc.max_err,
              ff.mean_err / ctc.mean_err);
  ASSERT_TRUE(ff.ok && plain.ok && ctc.ok);
  EXPECT_LT(ff.max_err, plain.max_err);
  EXPECT_LE(ff.max_tau_cmd, kTorqueLimit + 1e-9);
}

TEST(ClosedLoop, ReferencePlantFastDynamicsMatchesTheAutomaticDifferentiation) {
  // The harness integrates forward_dynamics_fast; check it against forward_dynamics (AD) at states of
  // an actual closed-loop run.
  RoundTrips traj;
  traj.trips = 1;
  Plant plant(sim::sim_plant_params());
  ASSERT_TRUE(plant.reset_at(traj.P1));
  deltaplc_st::FB_ComputedTorque fb;
  Controller ctl = make_ctc(fb, traj);
  double worst = 0.0;
  int checked = 0;
  const RunStats s = run_closed_loop(traj, plant, ctl, [&](double, const Plant& p) {
    if (p.steps() % 97 != 0) return;
    const PlantState& x = p.state();
    const auto a = sim::forward_dynamics(p.params(), x.q, x.qd, x.tau_m);
    const auto b = sim::forward_dynamics_fast(p.params(), x.q, x.qd, x.tau_m);
    ASSERT_TRUE(a.ok() && b.ok());
    worst = std::max(worst, (a.qdd - b.qdd).cwiseAbs().maxCoeff() / (1.0 + a.qdd.cwiseAbs().maxCoeff()));
    ++checked;
  });
  ASSERT_TRUE(s.ok);
  EXPECT_GT(checked, 50);
  EXPECT_LT(worst, 1e-10);
  std::printf("  forward_dynamics_fast vs AD at %d closed-loop states: max rel. diff %.2e\n", checked, worst);
}

TEST(ClosedLoop, NonFiniteMeasurementGivesAFiniteSafeTorque) {
  // A NaN encoder sample in the middle of a move: the ST controller refuses, holds the gravity
  // compensation of its last valid cycle, and the plant keeps finite torques.
  RoundTrips traj;
  traj.trips = 0;
  traj.lead = 0.4;  // hold at P1 for 0.4 s; the NaN arrives at 0.25 s
  Plant plant(sim::sim_plant_params());
  ASSERT_TRUE(plant.reset_at(traj.P1));
  deltaplc_st::FB_ComputedTorque fb;
  Controller inner = make_ctc(fb, traj);
  bool refused = false;
  Controller ctl = [&](double t, const PlantState& s, bool& error, bool& saturated) {
    PlantState m = s;
    if (t > 0.2495 && t < 0.2505) m.q(1) = std::numeric_limits<double>::quiet_NaN();
    const Vector3d tau = inner(t, m, error, saturated);
    if (error) {
      refused = true;
      error = false;  // expected here; keep the run going to look at the torques
    }
    return tau;
  };
  const RunStats st = run_closed_loop(traj, plant, ctl);
  EXPECT_TRUE(refused);
  EXPECT_TRUE(fb.Error);
  EXPECT_EQ(fb.ErrorID, deltaplc_st::E_CtrlError::CtrlNotFiniteInput);
  EXPECT_TRUE(st.ok);
  for (int i = 1; i <= 3; ++i) {
    EXPECT_TRUE(std::isfinite(fb.Torque[i]));
    EXPECT_LE(std::abs(fb.Torque[i]), kTorqueLimit);
    EXPECT_GT(std::abs(fb.Torque[i]), 1.0) << "gravity hold, not zero";
  }
}

}  // namespace
}  // namespace deltaplc::control_test
