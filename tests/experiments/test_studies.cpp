// The chapter-5 studies (experiments/): the stc-compiled ST against the plant. All studies are run
// once (three round trips per run, ≈ 1 s) and the tests compare conditions of that same run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "deltaplc/experiments/report.hpp"
#include "deltaplc/sim/plant/plant.hpp"

namespace deltaplc::experiments {
namespace {

const AllResults& results() {
  static const AllResults r = [] {
    Options o;
    o.traces = false;
    return run_all_studies(o);
  }();
  return r;
}

const experiments::Run& get(const Study& s, const std::string& label, const std::string& key) {
  const experiments::Run* r = s.find(label, key);
  if (!r) throw std::runtime_error("missing run " + label + " / " + key);
  return *r;
}

TEST(Studies, EveryRunCompletes) {
  for (const Study* s : {&results().control, &results().trajectory, &results().optimised, &results().mismatch,
                         &results().spline}) {
    EXPECT_FALSE(s->runs.empty()) << s->id;
    for (const experiments::Run& r : s->runs) {
      EXPECT_TRUE(r.result.ok) << s->id << " " << r.key << " " << r.label << ": " << r.result.failure;
      // Every stroke was run: one sample per drive cycle over at least the trips' motion time (the
      // dwells come on top; study S has none).
      const double motion_s = Options{}.trips * (r.T_go + r.T_back);
      EXPECT_GE(r.result.samples, long(0.99 * motion_s / sim::plant::Plant::kDriveCycle))
          << s->id << " " << r.key << " " << r.label;
      EXPECT_GT(r.result.max_error_mm, 0.0);
      EXPECT_GT(r.result.mean_total_pct, 0.0);
    }
  }
}

// Table 5-2: CTC tracks better than the thesis's single-axis scheme (tuned defaults, no feedforward).
TEST(Studies, ComputedTorqueBeatsTheSingleAxisSchemeAtEveryPeriod) {
  const Study& s = results().control;
  ASSERT_EQ(s.keys.size(), 3u);
  for (const std::string& key : s.keys) {
    const experiments::Run& pid = get(s, "cascade", key);
    const experiments::Run& ctc = get(s, "CTC", key);
    EXPECT_LT(ctc.result.max_error_mm, pid.result.max_error_mm) << key;
    EXPECT_LT(ctc.result.mean_error_mm, pid.result.mean_error_mm) << key;
    std::printf("  %s: cascade/CTC max err %.1fx, mean err %.1fx (thesis 7-9x)\n", key.c_str(),
                pid.result.max_error_mm / ctc.result.max_error_mm, pid.result.mean_error_mm / ctc.result.mean_error_mm);
    RecordProperty("max_err_ratio_" + key, std::to_string(pid.result.max_error_mm / ctc.result.max_error_mm));
  }
}

TEST(Studies, BaselineUsesTheTunedCascadeGains) {
  const RunConfig cfg;  // what study_control passes for the cascade
  const deltaplc_st::ST_JointCascadeGains tuned{};
  EXPECT_EQ(cfg.gains.PosKp, tuned.PosKp);
  EXPECT_EQ(cfg.gains.VelKp, tuned.VelKp);
  EXPECT_EQ(cfg.gains.VelKi, tuned.VelKi);
  EXPECT_EQ(cfg.gains.VelKd, tuned.VelKd);
}

// Table 5-3: the rectangle + S-curve needs more torque, with jumps the ellipse does not have.
TEST(Studies, RectangleNeedsMoreTorqueWithJumps) {
  const Study& s = results().trajectory;
  int compared = 0;
  for (const std::string& key : s.keys) {
    const experiments::Run& rect = get(s, "rectangle", key);
    const experiments::Run& ell = get(s, "ellipse", key);
    // The plans themselves (model torque, per axis): at least 1.5x at every period.
    EXPECT_GE(rect.planned_peak_pct, 1.5 * ell.planned_peak_pct) << key;
    // Measured peak total torque: where the ellipse run is not clipped by the torque limit (a ratio
    // of two clipped peaks says nothing about the paths).
    if (ell.result.saturated_cycles == 0) {
      EXPECT_GE(rect.result.max_total_pct, 1.5 * ell.result.max_total_pct) << key;
      ++compared;
    }
    EXPECT_GE(rect.result.max_jump_pct_per_ms, 3.0 * ell.result.max_jump_pct_per_ms) << key;
    std::printf("  %s: rect/ellipse peak total %.2fx, jump %.1fx\n", key.c_str(),
                rect.result.max_total_pct / ell.result.max_total_pct,
                rect.result.max_jump_pct_per_ms / ell.result.max_jump_pct_per_ms);
  }
  EXPECT_GE(compared, 2);
}

// Tables 5-5, 5-6: the optimised profile lowers the peak torque at the same T on both paths.
TEST(Studies, OptimisedProfileLowersThePeakTorque) {
  const Study& s = results().optimised;
  ASSERT_EQ(results().planned.size(), 2u);
  for (const PlannedPath& p : results().planned) {
    EXPECT_TRUE(p.ok) << "path " << p.path;
    EXPECT_GT(p.af_go, 0.1);
    EXPECT_LT(p.af_go, 0.9);
  }
  int compared = 0;
  for (const std::string& key : s.keys) {
    const experiments::Run& d = get(s, "default", key);
    const experiments::Run& o = get(s, "optimised", key);
    EXPECT_LT(o.planned_peak_pct, d.planned_peak_pct) << key;  // the plans, every period
    if (o.planned_peak_pct <= 150.5) {  // measured: where the optimised plan is within the limit
      EXPECT_LT(o.result.max_total_pct, d.result.max_total_pct) << key;
      ++compared;
    }
  }
  EXPECT_GE(compared, 4) << "planned T and 0.35 s on both paths";
}

// Saturation only where the plan itself needs (nearly) all of the torque limit.
TEST(Studies, NoRunReachesTheLimitUnlessThePlanAsksForIt) {
  for (const Study* s : {&results().control, &results().trajectory, &results().optimised, &results().mismatch})
    for (const experiments::Run& r : s->runs) {
      if (r.result.saturated_cycles > 0) {
        EXPECT_TRUE(r.plan_needs_the_limit())
            << s->id << " " << r.key << " " << r.label << ": " << r.result.saturated_cycles << " saturated cycles, plan "
            << r.planned_peak_pct << " %";
      }
    }
  // and the easy periods of study 1 do not saturate at all
  EXPECT_EQ(get(results().control, "CTC", period_key(0.35)).result.saturated_cycles, 0);
  EXPECT_EQ(get(results().control, "cascade", period_key(0.30)).result.saturated_cycles, 0);
}

// Section 3.3: the mismatched parameter set is corrected by the feedback.
TEST(Studies, ComputedTorqueWithSection33MismatchTracksWithin5mm) {
  const experiments::Run& off = get(results().mismatch, "CTC, section 3.3 model", period_key(0.30));
  const experiments::Run& on = get(results().mismatch, "CTC, matched model", period_key(0.30));
  EXPECT_EQ(off.result.saturated_cycles, 0);
  EXPECT_LT(off.result.max_error_mm, 5.0);
  EXPECT_GT(off.result.max_error_mm, on.result.max_error_mm) << "the mismatch must cost something";
  RecordProperty("mismatch_max_err_mm", std::to_string(off.result.max_error_mm));
}

// Study S (issue 12): the spline plans give shorter cycles than the thesis's profile on every path, the
// 25/305/25 round trip within the goal (<= 0.386 s, zero dwell), CTC keeps tracking (< 2 mm, as the thesis
// profile) and the measured torque rate stays near the planned bound (the feedback adds some).
TEST(Studies, SplineProfileShortensEveryCycleAndStillTracks) {
  const Study& s = results().spline;
  ASSERT_EQ(results().spline_plans.size(), 3u);
  for (const SplinePlanned& p : results().spline_plans) {
    ASSERT_TRUE(p.ok) << p.name;
    const double th = p.thesis_T_go + p.thesis_T_back, sp = p.spline_T_go + p.spline_T_back;
    EXPECT_LT(sp, 0.85 * th) << p.name;
    EXPECT_LE(p.spline_peak_rate_Nm_s, kSplineTorqueRate * 1.0005) << p.name;
    if (p.name == "25/305/25") {
      EXPECT_LE(sp, 0.386) << "round trip";
      EXPECT_GT(th, 0.45) << "the thesis method's round trip";
    }
    const experiments::Run& a = get(s, "thesis profile", p.name);
    const experiments::Run& b = get(s, "spline", p.name);
    EXPECT_LT(b.result.max_error_mm, 2.0) << p.name;
    EXPECT_LT(a.result.max_error_mm, 2.0) << p.name;
    const double rate = std::max({b.result.peak_rate_Nm_s[0], b.result.peak_rate_Nm_s[1], b.result.peak_rate_Nm_s[2]});
    EXPECT_GT(rate, 0.8 * kSplineTorqueRate) << p.name;
    EXPECT_LT(rate, 1.5 * kSplineTorqueRate) << p.name;
    // planned with closed-loop margins (5 % of the torque, 25 % of the torque rate): the closed loop's
    // rate stays within the 2000 N·m/s the plain plan exceeds, hardly a clipped cycle, a longer cycle but
    // still shorter than the thesis profile's (measured 9-18 %)
    const experiments::Run& c = get(s, "spline, closed-loop margins", p.name);
    const double rate_c = std::max({c.result.peak_rate_Nm_s[0], c.result.peak_rate_Nm_s[1], c.result.peak_rate_Nm_s[2]});
    EXPECT_GT(rate, kSplineTorqueRate) << p.name << ": the plain plan's closed loop exceeds its bound";
    EXPECT_LE(rate_c, kSplineTorqueRate) << p.name;
    EXPECT_LE(c.result.saturated_cycles, 2) << p.name;
    EXPECT_LT(c.result.max_error_mm, 2.0) << p.name;
    const double sc = p.headroom_T_go + p.headroom_T_back;
    EXPECT_GT(sc, sp) << p.name;
    EXPECT_LT(sc, 0.95 * th) << p.name;
  }
}

}  // namespace
}  // namespace deltaplc::experiments
