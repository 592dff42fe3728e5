// deltaplc::experiments — report.md and the figures (PNG, like thesis figs. 5-2 … 5-5) of a run of
// the studies. The thesis's numbers (tables 5-2 … 5-6) are printed beside the measured ones.
#pragma once

#include <string>
#include <vector>

#include "deltaplc/experiments/studies.hpp"

namespace deltaplc::experiments {

struct AllResults {
  Options options;
  Study control, trajectory, optimised, mismatch;
  std::vector<PlannedPath> planned;
};

[[nodiscard]] AllResults run_all_studies(const Options& o);

/// Writes DIR/report.md and DIR/fig_*.png. Returns "" or the reason it failed.
[[nodiscard]] std::string write_report(const std::string& dir, const AllResults& r, bool figures = true);

/// The figures of one study row: tracking error and total torque over time, the study's conditions
/// in one figure. Returns the file names written (relative to dir); empty entries on failure.
std::vector<std::string> write_figures(const std::string& dir, const Study& s);

}  // namespace deltaplc::experiments
