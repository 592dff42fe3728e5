// deltaplc::experiments — the three studies of thesis chapter 5 (DIGEST §9) in simulation, and the
// model-mismatch check of section 3.3, each run as closed loops of closed_loop.hpp.
//
//  1  single-axis cascade vs computed torque, ellipse + modified sine (a = 0.125, Af = 0.5),
//     [0.150, 0, 0.750] ↔ [−0.150, 0, 0.750] m, height 0.025 m (table 5-2); extra condition: the
//     cascade with velocity feedforward (not the thesis's scheme);
//  2  ellipse + modified sine vs rounded rectangle + S-curve, both under computed torque (table 5-3);
//  3  time-optimised (FB_TimeOptimalPickPlace with friction, go and return planned separately) vs the
//     default profile Af = 0.5 on paths 1 and 2 of table 5-4, computed torque (tables 5-5, 5-6);
//  M  computed torque with the controller's parameter set of section 3.3 on the "plant" set;
//  S  (issue 12, beyond the thesis) the thesis's time-optimal modified sine vs the torque-rate limited
//     B-spline time scaling (FB_SplineTimeScaling, 2000 N·m/s) on paths 1, 2 and 25/305/25, both
//     planned frictionless per stroke, CTC on the frictionless plant, round trips with zero dwell.
// Every study is repeated for the periods T of Options (0.35, 0.30, 0.25 s), 50 ms dwell; study 3 also
// at the planned times (the thesis's condition: "motion time = optimised time").
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "deltaplc/experiments/closed_loop.hpp"

namespace deltaplc::experiments {

struct Options {
  std::vector<double> periods{0.35, 0.30, 0.25};
  int trips = 3;  ///< round trips per run
  bool traces = true;
};

/// One measured condition of a study at one T.
struct Run {
  std::string label;  ///< condition, e.g. "CTC", "cascade"
  std::string key;    ///< row key inside the study (e.g. "T=0.30" or "path 1, T=planned")
  double T_go = 0.0, T_back = 0.0;
  double af_go = 0.5, af_back = 0.5;
  RunResult result;
  /// Peak per-axis torque of the PLAN under the plant's model (ST F_DeltaDynTask), % of
  /// rated: above 150 % the experiment itself asks for more than the torque limit.
  double planned_peak_pct = 0.0;
  [[nodiscard]] bool plan_exceeds_limit() const { return planned_peak_pct > 150.0; }
  /// The plan leaves the feedback less than 2 % of the limit (a time-optimal plan at its own T is
  /// at the limit by construction), so any correction saturates: the experiment asks for the limit.
  [[nodiscard]] bool plan_needs_the_limit() const { return planned_peak_pct > 0.98 * 150.0; }
};

struct Study {
  std::string id, title;
  std::vector<std::string> labels;  ///< the conditions, in table order
  std::vector<std::string> keys;    ///< the rows, in table order
  std::vector<Run> runs;
  [[nodiscard]] const Run* find(const std::string& label, const std::string& key) const;
};

/// One stroke pair planned by FB_TimeOptimalPickPlace (study 3, table 5-4).
struct PlannedPath {
  int path = 1;
  Vector3d P1, P2;
  double height = 0.025;
  bool ok = false;
  double af_go = 0.0, T_go = 0.0, af_back = 0.0, T_back = 0.0;
  double peak_go_Nm = 0.0, peak_back_Nm = 0.0;
};

[[nodiscard]] std::string period_key(double T);
[[nodiscard]] Study study_control(const Options& o);      ///< 1
[[nodiscard]] Study study_trajectory(const Options& o);   ///< 2
/// 3; `planned` receives the planner's results for paths 1 and 2.
[[nodiscard]] Study study_optimised(const Options& o, std::vector<PlannedPath>& planned);
[[nodiscard]] Study study_mismatch(const Options& o);     ///< M

/// One path of study S: both strokes planned by the thesis's search and by the spline planner.
struct SplinePlanned {
  std::string name;  ///< "path 1", "path 2", "25/305/25"
  Vector3d P1, P2;
  bool ok = false;
  double thesis_T_go = 0, thesis_T_back = 0, thesis_af_go = 0, thesis_af_back = 0;
  double spline_T_go = 0, spline_T_back = 0;
  deltaplc_st::ST_SplineProfile spline_go{}, spline_back{};
  double spline_peak_Nm = 0, spline_peak_rate_Nm_s = 0;  ///< planner's own peaks, both strokes
  /// the same planner with the closed-loop margins kSplineHeadroom, kSplineRateHeadroom
  double headroom_T_go = 0, headroom_T_back = 0;
  deltaplc_st::ST_SplineProfile headroom_go{}, headroom_back{};
};
constexpr double kSplineTorqueRate = 2000.0;  ///< N·m/s, study S
/// Study S's third run, planned with closed-loop margins: for (1 − kSplineHeadroom) × 1.5 × rated, so that CTC's
/// corrections are not clipped at 1.5 × rated, and (1 − kSplineRateHeadroom) × kSplineTorqueRate, the rate the
/// feedback adds on the plant (measured: the plain plan's closed loop reaches 1.19–1.40 × its bound). The
/// margins are FB_SplineTimeScaling's own inputs (F_PlanLimitsSpline's TorqueFactor, TorqueRateMax).
constexpr double kSplineHeadroom = 0.05;
constexpr double kSplineRateHeadroom = 0.25;
/// S; `planned` receives the plans.
[[nodiscard]] Study study_spline(const Options& o, std::vector<SplinePlanned>& planned);
/// Plans both strokes of a path (friction, robot model, thesis limits) with the compiled ST.
[[nodiscard]] PlannedPath plan_time_optimal(int path, const Vector3d& P1, const Vector3d& P2, double height);
/// Peak |τ| per axis of a motion plan under a model of the plant (ST F_DeltaDynTask), % of rated.
[[nodiscard]] double planned_peak_torque_pct(const MotionPlan& plan, const deltaplc_st::ST_DeltaMass& plant_model);

/// Progress lines go here (stderr in the program; nullptr = quiet).
void set_progress_stream(std::FILE* f);

}  // namespace deltaplc::experiments
