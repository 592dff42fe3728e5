// deltaplc::experiments — report.md and the figures (PNG via matplotlib, like thesis figs. 5-2 … 5-5) of a run of
// the studies. The thesis's numbers (tables 5-2 … 5-6) are printed beside the measured ones.
#pragma once

#include <string>
#include <vector>

#include "deltaplc/experiments/studies.hpp"

namespace deltaplc::experiments {

struct AllResults {
  Options options;
  Study control, trajectory, optimised, mismatch, spline;
  std::vector<PlannedPath> planned;
  std::vector<SplinePlanned> spline_plans;
};

[[nodiscard]] AllResults run_all_studies(const Options& o);

/// Writes DIR/report.md and DIR/fig_*.png. Returns "" or the reason it failed.
[[nodiscard]] std::string write_report(const std::string& dir, const AllResults& r, bool figures = true);

/// A run's tracking error above this is "tracking lost" (the thesis's worst, its cascade, is 34 mm): the run is left out of the figures (with
/// the reason under the panels), its numbers stay in the tables.
constexpr double kLostTrackingMm = 60.0;
/// "" or why the run is not comparable in a figure (failed, or tracking lost).
[[nodiscard]] std::string lost_tracking(const Run& r);

/// The data (CSV) and figure spec (JSON) of one study's rows: tracking error and total torque over
/// time, the study's conditions in one figure. Returns the PNG names (relative to dir) that
/// render_figures() will draw; empty entries on failure; "note: …" entries for rows left without a
/// figure (every run lost tracking), with the reason.
std::vector<std::string> write_figures(const std::string& dir, const Study& s);
/// Draws every figure written since the last call (tools/plot/deltaplc_plot.py, matplotlib, one
/// interpreter). Returns "" or why it failed.
[[nodiscard]] std::string render_figures();

}  // namespace deltaplc::experiments
