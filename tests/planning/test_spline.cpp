// FB_SplineTimeScaling and the B-spline time scaling (st_lib/planning, issue 12) against models that
// share none of its shortcuts: the planned motion is sampled on a dense grid by the ST trajectory
// functions (F_EllipseAtTimeSpline, FB_PickPlaceTrajectory) and every limit is checked with the
// independent Lagrangian model of sim/ (inverse_dynamics_task, joint_motion_from_task; no path
// table, no interpolation, no closed forms); the torque rate is the central difference of the sim
// torques on that grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "deltaplc/sim/dynamics.hpp"
#include "deltaplc/sim/kinematics.hpp"
#include "deltaplc/st_eigen.hpp"
#include "deltaplc_st.hpp"

namespace {

using namespace deltaplc_st;
namespace sim = deltaplc::sim;

constexpr double kRateMax = 2000.0;  // N·m/s
constexpr int kGrid = 4000;          // points of the verification grid

struct Case {
  const char* name;
  double x1, y1, x2, y2;
  double goal;  // issue 12: T must not exceed this, s
};

// Issue 12's goals (frictionless, height 0.025 m, z = 0.75 m). Path 1's goal is 0.246 s; the planner
// reaches 0.2463 s (0.1 % above, see st_lib/planning/README.md), so its bound here is that result's
// neighbourhood, not the goal.
const Case kCases[] = {
    {"path1", 0.2, 0.2, -0.2, -0.2, 0.246},
    {"path2", -0.05, 0.2, 0.05, -0.2, 0.216},
    {"p25_305_25", 0.1525, 0.0, -0.1525, 0.0, 0.193},
};

FB_SplineTimeScaling& plan(const Case& c, int steps_per_call = 0) {
  static FB_SplineTimeScaling fb;  // large tables: not on the stack
  fb = FB_SplineTimeScaling{};
  fb.P1 = F_Vec3(c.x1, c.y1, 0.75);
  fb.P2 = F_Vec3(c.x2, c.y2, 0.75);
  fb.Height = 0.025;
  fb.Geo = F_DeltaGeometryThesis(1.0);
  fb.Mass = F_DeltaMassRobot(9.81);
  fb.Limits = F_PlanLimitsSpline(1.5);
  fb.TorqueRateMax = kRateMax;
  fb.StepsPerCall = steps_per_call;
  fb.Execute = true;
  fb.body();
  return fb;
}

struct Worst {
  double tau = 0, vel = 0, acc = 0, rate = 0;  // max value / bound
};

// The largest ratio value / bound of each limit on the grid, from the sim model (frictionless).
Worst verify(const Case& c, const ST_SplineProfile& prof, double T, double height = 0.025, double rate_max = kRateMax) {
  const ST_EllipsePath path = F_EllipsePathMake(F_Vec3(c.x1, c.y1, 0.75), F_Vec3(c.x2, c.y2, 0.75), height);
  sim::RobotParams p = sim::robot_params();
  p.friction = {};
  const ST_PlanLimits lim = F_PlanLimitsThesis(1.0e-3);
  std::vector<Eigen::Vector3d> tau(kGrid);
  std::vector<double> t(kGrid);
  Worst w;
  for (int k = 0; k < kGrid; ++k) {
    t[k] = T * k / (kGrid - 1);
    const ST_TrajPoint tp = F_EllipseAtTimeSpline(path, prof, T, t[k]);
    const Eigen::Vector3d X = deltaplc::st_eigen::from_vec(tp.Pos), Xd = deltaplc::st_eigen::from_vec(tp.Vel),
                          Xdd = deltaplc::st_eigen::from_vec(tp.Acc);
    const sim::JointMotion jm = sim::joint_motion_from_task(p.geometry, X, Xd, Xdd);
    const sim::InverseDynamicsResult d = sim::inverse_dynamics_task(p, X, Xd, Xdd);
    EXPECT_TRUE(jm.ok() && d.ok()) << c.name << " at t = " << t[k];
    tau[k] = d.total();
    w.tau = std::max(w.tau, tau[k].cwiseAbs().maxCoeff() / lim.TorqueMax);
    w.vel = std::max(w.vel, jm.qd.cwiseAbs().maxCoeff() / lim.VelMax);
    w.acc = std::max(w.acc, jm.qdd.cwiseAbs().maxCoeff() / lim.AccMax);
  }
  for (int k = 1; k + 1 < kGrid; ++k)
    w.rate = std::max(w.rate, ((tau[k + 1] - tau[k - 1]) / (t[k + 1] - t[k - 1])).cwiseAbs().maxCoeff() / rate_max);
  return w;
}

class SplineGoal : public ::testing::TestWithParam<Case> {};

TEST_P(SplineGoal, MeetsTheGoalAndEveryLimitOnTheDenseGrid) {
  const Case& c = GetParam();
  FB_SplineTimeScaling& fb = plan(c);
  ASSERT_TRUE(fb.Done) << c.name;
  ASSERT_EQ(fb.ErrorID, E_PlanError::PlanOk);
  const double T = fb.MotionTime;
  const ST_SplineProfile prof = fb.Profile;
  ASSERT_TRUE(F_SplineProfileValid(prof));
  EXPECT_LE(T, c.goal) << c.name;
  const Worst w = verify(c, prof, T);
  EXPECT_LE(w.tau, 1.0005) << c.name;
  EXPECT_LE(w.vel, 1.0005) << c.name;
  EXPECT_LE(w.acc, 1.0005) << c.name;
  EXPECT_LE(w.rate, 1.0005) << c.name;
  // tight: the torque and the torque rate both bind (a shorter T would break one of them)
  EXPECT_GT(w.tau, 0.99) << c.name;
  EXPECT_GT(w.rate, 0.99) << c.name;
  // the planner's own peaks agree with the independent model
  double peak = 0, rate = 0;
  for (int i = 1; i <= 3; ++i) peak = std::max(peak, fb.PeakTorque[i]), rate = std::max(rate, fb.PeakTorqueRate[i]);
  EXPECT_NEAR(peak / F_PlanLimitsThesis(1.0e-3).TorqueMax, w.tau, 2e-3) << c.name;
  EXPECT_NEAR(rate / kRateMax, w.rate, 5e-3) << c.name;
  std::printf("%s: T = %.5f s (goal %.3f), worst on %d points: tau %.5f qd %.5f qdd %.5f dtau/dt %.5f, %d evaluations\n",
              c.name, T, c.goal, kGrid, w.tau, w.vel, w.acc, w.rate, fb.Evaluations);
}

INSTANTIATE_TEST_SUITE_P(Issue12, SplineGoal, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

// Random strokes, lifts and torque-rate bounds: the planner finishes, every limit holds on the dense grid of
// the independent model, and the plan is tight (the torque or the torque rate binds: a shorter T would break
// it). (Measured once on 24 such strokes against the BFGS planner this one replaced: T within -0.01 .. +0.15 %,
// 53-150 evaluations instead of 780-1400; st_lib/planning/README.md.)
TEST(SplinePlanner, RandomStrokesMeetEveryLimitAndAreTight) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-0.2, 0.2), lift(0.0, 0.05), rate(800.0, 4000.0);
  static FB_SplineTimeScaling fb;
  for (int k = 0; k < 6; ++k) {
    const Case c{"random", xy(rng), xy(rng), xy(rng), xy(rng), 0.0};
    const double height = lift(rng), rate_max = rate(rng);
    fb = FB_SplineTimeScaling{};
    fb.P1 = F_Vec3(c.x1, c.y1, 0.75);
    fb.P2 = F_Vec3(c.x2, c.y2, 0.75);
    fb.Height = height;
    fb.Geo = F_DeltaGeometryThesis(1.0);
    fb.Mass = F_DeltaMassRobot(9.81);
    fb.Limits = F_PlanLimitsSpline(1.5);
    fb.TorqueRateMax = rate_max;
    fb.Execute = true;
    fb.body();
    ASSERT_TRUE(fb.Done) << k;
    ASSERT_TRUE(F_SplineProfileValid(fb.Profile)) << k;
    const Worst w = verify(c, fb.Profile, fb.MotionTime, height, rate_max);
    EXPECT_LE(std::max({w.tau, w.vel, w.acc, w.rate}), 1.0005) << k;
    EXPECT_GT(std::max(w.tau, w.rate), 0.995) << k;
    EXPECT_LT(fb.Evaluations, 200) << k;
  }
}

TEST(SplinePlanner, SlicedPlanEqualsOneCallPlan) {
  const Case& c = kCases[2];
  const double t_one = plan(c, 0).MotionTime;
  FB_SplineTimeScaling& fb = plan(c, 3);
  int calls = 1;
  while (fb.Busy && calls < 10000) {
    EXPECT_LT(fb.Progress, 1.0);
    fb.body();
    ++calls;
  }
  ASSERT_TRUE(fb.Done);
  EXPECT_GT(calls, 20);
  EXPECT_EQ(fb.MotionTime, t_one);
}

TEST(SplinePlanner, RejectsBadInputAndUnreachablePaths) {
  Case c = kCases[0];
  FB_SplineTimeScaling& fb = plan(c);
  ASSERT_TRUE(fb.Done);
  fb.Execute = false;
  fb.body();
  fb.TorqueRateMax = std::nan("");
  fb.Execute = true;
  fb.body();
  EXPECT_TRUE(fb.Error);
  EXPECT_EQ(fb.ErrorID, E_PlanError::PlanBadInput);
  fb.Execute = false;
  fb.body();
  fb.TorqueRateMax = 2000.0;
  fb.P2 = F_Vec3(2.0, 0.0, 0.75);  // far outside the workspace
  fb.Execute = true;
  fb.body();
  EXPECT_TRUE(fb.Error);
  EXPECT_EQ(fb.ErrorID, E_PlanError::PlanUnreachable);
}

// A smaller torque-rate bound gives a longer, still feasible motion.
TEST(SplinePlanner, TorqueRateIsAParameter) {
  static FB_SplineTimeScaling fb;
  const Case& c = kCases[2];
  const double t2000 = plan(c).MotionTime;
  fb = FB_SplineTimeScaling{};
  fb.P1 = F_Vec3(c.x1, c.y1, 0.75);
  fb.P2 = F_Vec3(c.x2, c.y2, 0.75);
  fb.Height = 0.025;
  fb.Geo = F_DeltaGeometryThesis(1.0);
  fb.Mass = F_DeltaMassRobot(9.81);
  fb.Limits = F_PlanLimitsThesis(1.0e-3);
  fb.TorqueRateMax = 1000.0;
  fb.Execute = true;
  fb.body();
  ASSERT_TRUE(fb.Done);
  EXPECT_GT(fb.MotionTime, t2000 * 1.05);
  for (int i = 1; i <= 3; ++i) EXPECT_LE(fb.PeakTorqueRate[i], 1000.0 * 1.0005);
}

// FB_PickPlaceTrajectory with Profile = ProfileSpline follows F_EllipseAtTimeSpline cycle by cycle
// and ends at P2 at rest; the default profile is still the motion law.
TEST(SplineProfile, PickPlaceTrajectoryFollowsTheSpline) {
  const Case& c = kCases[2];
  FB_SplineTimeScaling& planner = plan(c);
  ASSERT_TRUE(planner.Done);
  const ST_SplineProfile prof = planner.Profile;
  const double T = planner.MotionTime;
  FB_PickPlaceTrajectory tr;
  EXPECT_EQ(tr.Profile, E_TimeProfile::ProfileLaw);
  tr.P1 = F_Vec3(c.x1, c.y1, 0.75);
  tr.P2 = F_Vec3(c.x2, c.y2, 0.75);
  tr.Height = 0.025;
  tr.PathKind = E_PickPlacePath::PathEllipse;
  tr.Profile = E_TimeProfile::ProfileSpline;
  tr.Spline = prof;
  tr.Duration = T;
  tr.CycleTime = 0.001;
  tr.Execute = true;
  const ST_EllipsePath path = F_EllipsePathMake(tr.P1, tr.P2, 0.025);
  int n = 0;
  do {
    tr.body();
    const ST_TrajPoint ref = F_EllipseAtTimeSpline(path, prof, T, tr.Elapsed);
    EXPECT_NEAR(tr.Pos.X, ref.Pos.X, 1e-12);
    EXPECT_NEAR(tr.Vel.X, ref.Vel.X, 1e-12);
    EXPECT_NEAR(tr.Acc.Z, ref.Acc.Z, 1e-9);
    ++n;
  } while (tr.Busy && n < 1000);
  EXPECT_TRUE(tr.Done);
  EXPECT_NEAR(tr.Pos.X, c.x2, 1e-12);
  EXPECT_NEAR(tr.Vel.X, 0.0, 1e-12);
  // a spline whose ends are not at rest is rejected
  ST_SplineProfile bad = prof;
  bad.Coef[1] = 0.01;
  tr.Execute = false;
  tr.body();
  tr.body();
  tr.Spline = bad;
  tr.Execute = true;
  tr.body();
  EXPECT_TRUE(tr.Error);
}

// The B-spline basis: partition of unity and its derivatives (sum 0), at random u.
TEST(SplineProfile, PolynomialBasisEqualsTheRecursion) {
  static iec::Array<ST_SplineSpanPoly, 5, 31> poly;  // T_SplinePoly
  ASSERT_TRUE(F_SplinePolyFill(poly));
  double worst[4] = {0, 0, 0, 0};
  for (int k = 0; k <= 20000; ++k) {
    const double u = k == 20000 ? 1.0 : k / 20000.0 + (k % 7) * 1e-6;
    const ST_SplineBasis a = F_SplineBasisAt(u), b = F_SplineBasisPoly(poly, u);
    ASSERT_EQ(a.Span, b.Span) << u;
    for (int d = 0; d < 4; ++d)
      for (int j = 0; j < 6; ++j) worst[d] = std::max(worst[d], std::abs(a.D[d][j] - b.D[d][j]) / std::pow(27.0, d));
  }
  // relative to the derivatives' scale 27^d: the polynomials are the recursion's to rounding
  for (int d = 0; d < 4; ++d) EXPECT_LT(worst[d], 1e-12) << "derivative " << d;
  std::printf("polynomial basis vs recursion, worst / 27^d: %.2e %.2e %.2e %.2e\n", worst[0], worst[1], worst[2], worst[3]);
}

TEST(SplineProfile, BasisIsAPartitionOfUnityAndProfileIsC2) {
  ST_SplineProfile p{};
  for (int k = 0; k < 32; ++k) p.Coef[k] = k < 3 ? 0.0 : (k > 28 ? 1.0 : std::sin(0.3 * k) * 0.2 + k / 31.0);
  for (int k = 0; k <= 1000; ++k) {
    const double u = (k + 0.37) / 1001.37;
    const ST_SplineBasis b = F_SplineBasisAt(u);
    double s[4] = {0, 0, 0, 0};
    for (int d = 0; d < 4; ++d)
      for (int j = 0; j < 6; ++j) s[d] += b.D[d][j];
    EXPECT_NEAR(s[0], 1.0, 1e-12);
    for (int d = 1; d < 4; ++d) EXPECT_NEAR(s[d], 0.0, 1e-7 * std::pow(27.0, d));
    // derivatives against central differences of the profile itself
    const double h = 1e-5;
    const ST_ProfilePoint a = F_SplineProfileAt(p, u), lo = F_SplineProfileAt(p, u - h), hi = F_SplineProfileAt(p, u + h);
    if (u > h && u < 1 - h) {
      EXPECT_NEAR(a.V, (hi.S - lo.S) / (2 * h), 1e-6);
      EXPECT_NEAR(a.A, (hi.V - lo.V) / (2 * h), 1e-4);
      EXPECT_NEAR(a.J, (hi.A - lo.A) / (2 * h), 1e-2);
    }
  }
  const ST_ProfilePoint start = F_SplineProfileAt(p, 1e-9), end = F_SplineProfileAt(p, 1.0 - 1e-9);
  EXPECT_NEAR(start.S, 0.0, 1e-12);
  EXPECT_NEAR(start.V, 0.0, 1e-6);
  EXPECT_NEAR(start.A, 0.0, 1e-3);
  EXPECT_NEAR(end.S, 1.0, 1e-12);
  EXPECT_NEAR(end.V, 0.0, 1e-6);
  EXPECT_NEAR(end.A, 0.0, 1e-3);
}

}  // namespace
