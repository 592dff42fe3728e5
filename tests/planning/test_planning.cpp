// FB_TimeOptimalPickPlace (st_lib/planning, compiled by stc) against searches that share none of
// its shortcuts: every candidate (Af, T) is checked by sampling the timed path with
// F_EllipseAtTime and evaluating the full task-space dynamics F_DeltaDynTask at each sample
// (no path table, no interpolation, no closed-form roots, the smoothed Coulomb sign of the model).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "deltaplc_st.hpp"

namespace {
// Samples per modified-sine segment of the planner, from the ST type (ST_PlanProfileTable.UFrac holds one
// half, rising or falling, of two segments: ARRAY[0..2 * GC_PlanSegSamples]).
constexpr int kPlanSegSamples = static_cast<int>(decltype(deltaplc_st::ST_PlanProfileTable::UFrac)::upper) / 2;


using namespace deltaplc_st;

struct Case {
  double x1, y1, x2, y2;
  bool friction;
};

constexpr Case kPath1{0.2, 0.2, -0.2, -0.2, false};
constexpr Case kPath1Friction{0.2, 0.2, -0.2, -0.2, true};
constexpr Case kPath2{-0.05, 0.2, 0.05, -0.2, false};
constexpr Case kPath2Friction{-0.05, 0.2, 0.05, -0.2, true};
constexpr double kA = 0.125;

ST_DeltaMass model_mass(const Case& c) {
  ST_DeltaMass m = F_DeltaMassRobot(9.81);
  if (!c.friction) {
    m.ViscousFriction = 0.0;
    m.CoulombFriction = 0.0;
  }
  return m;
}

struct Optimum {
  double af = 0, t = 0;
  int evaluations = 0;
  E_PlanBinding binding = E_PlanBinding::BindNone;
};

Optimum run_fb(const Case& c, bool fixed = false, double af = 0.5) {
  static FB_TimeOptimalPickPlace fb;  // large tables: not on the stack
  fb = FB_TimeOptimalPickPlace{};
  fb.Execute = true;
  fb.P1 = F_Vec3(c.x1, c.y1, 0.75);
  fb.P2 = F_Vec3(c.x2, c.y2, 0.75);
  fb.Height = 0.025;
  fb.A = kA;
  fb.FixedAf = fixed;
  fb.Af = af;
  fb.UseFriction = c.friction;
  fb.Geo = F_DeltaGeometryThesis(1.0);
  fb.Mass = F_DeltaMassRobot(9.81);
  fb.Limits = F_PlanLimitsThesis(1.0e-3);
  fb.StepsPerCall = 0;
  fb.body();
  EXPECT_TRUE(fb.Done);
  EXPECT_EQ(fb.ErrorID, E_PlanError::PlanOk);
  return {fb.OptimalAf, fb.MotionTime, fb.Evaluations, fb.Binding};
}

// Largest ratio (value / bound) over the samples of the motion (Af, T) for the three constraints of
// eq. 3-65, from the full dynamics. Samples: either the planner's phase grid refined `refine` times
// (segment ends included) or, with uniform = true, n equally spaced times.
double worst_ratio(const Case& c, double af, double t, double tau_max, double vel_max, double acc_max,
                   int per_segment, bool uniform = false, int n_uniform = 0) {
  const ST_EllipsePath path = F_EllipsePathMake(F_Vec3(c.x1, c.y1, 0.75), F_Vec3(c.x2, c.y2, 0.75), 0.025);
  const ST_DeltaGeometry geo = F_DeltaGeometryThesis(1.0);
  const ST_DeltaMass mass = model_mass(c);
  std::vector<double> us;
  if (uniform) {
    for (int k = 0; k <= n_uniform; ++k) us.push_back(double(k) / n_uniform);
  } else {
    const double b[5] = {0.0, af * kA, af, 1.0 - (1.0 - af) * kA, 1.0};
    for (int seg = 0; seg < 4; ++seg)
      for (int k = 0; k < per_segment; ++k) us.push_back(b[seg] + (b[seg + 1] - b[seg]) * k / per_segment);
    us.push_back(1.0);
  }
  double worst = 0.0;
  for (double u : us) {
    const ST_TrajPoint tp = F_EllipseAtTime(path, E_MotionLaw::LawModifiedSine, kA, af, t, u * t);
    const ST_DeltaDynResult d = F_DeltaDynTask(geo, mass, tp.Pos, tp.Vel, tp.Acc);
    EXPECT_EQ(d.Error, E_KinError::KinOk);
    for (int i = 1; i <= 3; ++i) {
      worst = std::max(worst, std::fabs(d.Total[i]) / tau_max);
      worst = std::max(worst, std::fabs(d.Qd[i]) / vel_max);
      worst = std::max(worst, std::fabs(d.Qdd[i]) / acc_max);
    }
  }
  return worst;
}

// The bounds the planner enforces at its samples (the thesis limits derated by the margin).
struct Bounds {
  double tau, vel, acc;
};
Bounds derated() {
  const ST_PlanLimits l = F_PlanLimitsThesis(1.0e-3);
  return {l.TorqueMax * (1 - l.Margin), l.VelMax * (1 - l.Margin), l.AccMax * (1 - l.Margin)};
}
Bounds full_limits() {
  const ST_PlanLimits l = F_PlanLimitsThesis(1.0e-3);
  return {l.TorqueMax, l.VelMax, l.AccMax};
}

// Brute force: the smallest T of one Af by bisection on the full-dynamics check at the planner's
// samples (60 per segment), with the derated bounds.
double brute_t(const Case& c, double af) {
  const Bounds b = derated();
  double lo = 0.05, hi = 2.0;
  for (int it = 0; it < 44; ++it) {
    const double mid = 0.5 * (lo + hi);
    (worst_ratio(c, af, mid, b.tau, b.vel, b.acc, kPlanSegSamples) <= 1.0 ? hi : lo) = mid;
  }
  return hi;
}

void expect_brute_force_agrees(const Case& c) {
  const Optimum opt = run_fb(c);
  // coarse grid over the whole interval: unimodal, minimum next to the search's Af
  std::vector<double> grid, ts;
  for (int k = 0; k <= 80; ++k) {
    grid.push_back(0.1 + 0.01 * k);
    ts.push_back(brute_t(c, grid.back()));
  }
  // unimodal up to flat wiggles: with friction T(Af) has a shallow bump near Af = 0.1 (1e-4
  // relative, the rising half bound at its speed peak), far above the optimum; steps smaller than
  // 1e-3 of T count as flat
  int turns = 0, last_sign = 0;
  for (size_t k = 1; k < ts.size(); ++k) {
    const double d = ts[k] - ts[k - 1];
    const int sign = std::fabs(d) < 1e-3 * ts[k] ? 0 : (d > 0 ? 1 : -1);
    if (sign != 0 && last_sign != 0 && sign != last_sign) ++turns;
    if (sign != 0) last_sign = sign;
  }
  EXPECT_EQ(turns, 1) << "T(Af) is unimodal on [0.1, 0.9]";
  const size_t kmin = size_t(std::min_element(ts.begin(), ts.end()) - ts.begin());
  EXPECT_NEAR(grid[kmin], opt.af, 0.01) << "coarse grid optimum";
  // fine grid (step 1e-4) within +-0.01 of the coarse optimum
  double best_af = 0, best_t = 1e9;
  for (double af = grid[kmin] - 0.01; af <= grid[kmin] + 0.01 + 1e-12; af += 1e-4) {
    const double t = brute_t(c, af);
    if (t < best_t) best_t = t, best_af = af;
  }
  std::printf("brute force: Af %.5f T %.7f s | search: Af %.5f T %.7f s (%d evaluations)\n", best_af, best_t,
              opt.af, opt.t, opt.evaluations);
  EXPECT_NEAR(best_af, opt.af, 2e-4) << "fine grid optimum at the search's Af";
  // the search is never slower than the grid's best (beyond the path table's interpolation error,
  // ~2e-5), and beats it by no more than the grid step in Af and that error
  EXPECT_LE(opt.t, best_t * (1 + 5e-5));
  EXPECT_GE(opt.t, best_t * (1 - 2e-4));
  // at the search's own Af the brute force gives the same T
  EXPECT_NEAR(brute_t(c, opt.af) / opt.t, 1.0, 5e-5);
}

TEST(TimeOptimal, SameOptimumAsBruteForcePath1WithFriction) { expect_brute_force_agrees(kPath1Friction); }
TEST(TimeOptimal, SameOptimumAsBruteForcePath2NoFriction) { expect_brute_force_agrees(kPath2); }

void expect_feasible_and_tight(const Case& c, bool fixed) {
  const Optimum opt = run_fb(c, fixed);
  const Bounds full = full_limits();
  std::printf("Af %.5f T %.7f s: worst/limit at 10x finer %.6f, uniform 2410 %.6f, at 0.99 T %.6f\n", opt.af, opt.t,
              worst_ratio(c, opt.af, opt.t, full.tau, full.vel, full.acc, 10 * kPlanSegSamples),
              worst_ratio(c, opt.af, opt.t, full.tau, full.vel, full.acc, 0, true, 2410),
              worst_ratio(c, opt.af, 0.99 * opt.t, full.tau, full.vel, full.acc, kPlanSegSamples));
  // feasible: no constraint violated at 10x finer sampling (planner grid x10, and uniform in time)
  EXPECT_LE(worst_ratio(c, opt.af, opt.t, full.tau, full.vel, full.acc, 10 * kPlanSegSamples), 1.0);
  EXPECT_LE(worst_ratio(c, opt.af, opt.t, full.tau, full.vel, full.acc, 0, true, 2410), 1.0);
  // tight: 1 % faster violates a constraint, even at the planner's own samples
  EXPECT_GT(worst_ratio(c, opt.af, 0.99 * opt.t, full.tau, full.vel, full.acc, kPlanSegSamples), 1.0);
  // and the optimum sits on the derated bound (within the interpolation error)
  const Bounds der = derated();
  EXPECT_NEAR(worst_ratio(c, opt.af, opt.t, der.tau, der.vel, der.acc, kPlanSegSamples), 1.0, 2e-5);
}

TEST(TimeOptimal, FeasibleAndTightPath1) { expect_feasible_and_tight(kPath1, false); }
TEST(TimeOptimal, FeasibleAndTightPath2) { expect_feasible_and_tight(kPath2, false); }
TEST(TimeOptimal, FeasibleAndTightPath1WithFriction) { expect_feasible_and_tight(kPath1Friction, false); }
TEST(TimeOptimal, FeasibleAndTightPath2WithFriction) { expect_feasible_and_tight(kPath2Friction, false); }
TEST(TimeOptimal, FeasibleAndTightFixedAf) { expect_feasible_and_tight(kPath1, true); }

TEST(TimeOptimal, TorqueBindsAndFewEvaluations) {
  for (const Case& c : {kPath1, kPath2, kPath1Friction, kPath2Friction}) {
    const Optimum opt = run_fb(c);
    EXPECT_TRUE(opt.binding == E_PlanBinding::BindTorqueMax || opt.binding == E_PlanBinding::BindTorqueMin);
    EXPECT_LE(opt.evaluations, 12);
  }
}

}  // namespace
