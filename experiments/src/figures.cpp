// Figures like thesis figs. 5-2 … 5-5: per study and row, tracking error (mm) and total torque (% of
// rated) over time, the study's conditions in one figure (two stacked panels). This file writes the
// data (fig_*.csv) and a figure spec (fig_*.json) per figure; tools/plot/deltaplc_plot.py draws them
// with matplotlib (render_figures, one interpreter for all figures).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "deltaplc/experiments/report.hpp"
#include "deltaplc/plot/python.hpp"

namespace deltaplc::experiments {

namespace {

std::vector<std::string> g_specs;  // specs written since the last render_figures

std::string slug(const std::string& s) {
  std::string r;
  for (char c : s) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) r += c;
    else if (!r.empty() && r.back() != '_') r += '_';
  }
  while (!r.empty() && r.back() == '_') r.pop_back();
  return r;
}

std::string json_str(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}

std::string legend(const Run& r) {
  std::string name = r.label;
  if (r.label == "cascade") name = "single-axis cascade (thesis scheme)";
  if (r.label == "cascade+ff") name = "cascade + velocity feedforward";
  if (r.label == "CTC") name = "computed torque";
  if (r.label == "rectangle") name = "rectangle + S-curve";
  if (r.label == "ellipse") name = "ellipse + modified sine";
  char b[64];
  if (r.label == "default" || r.label == "optimised") {
    std::snprintf(b, sizeof b, " (Af %.3f / %.3f)", r.af_go, r.af_back);
    name += b;
  }
  if (r.result.saturated_cycles > 0) name += " [torque limit reached]";
  return name;
}

}  // namespace

std::string lost_tracking(const Run& r) {
  if (!r.result.ok) return "run failed: " + r.result.failure;
  if (r.result.max_error_mm > kLostTrackingMm) {
    char b[160];
    std::snprintf(b, sizeof b, "tracking lost (max error %.0f mm > %.0f mm; the plan needs %.0f %% of rated)",
                  r.result.max_error_mm, kLostTrackingMm, r.planned_peak_pct);
    return b;
  }
  return "";
}

std::vector<std::string> write_figures(const std::string& dir, const Study& s) {
  std::vector<std::string> files;
  for (const std::string& key : s.keys) {
    std::vector<const Run*> runs;
    std::vector<std::string> notes;
    for (const std::string& label : s.labels) {
      const Run* r = s.find(label, key);
      if (!r || r->result.trace.t.empty()) continue;
      const std::string why = lost_tracking(*r);
      if (why.empty()) runs.push_back(r);
      else notes.push_back("left out: " + legend(*r) + ": " + why);
    }
    if (runs.empty()) {  // nothing comparable to draw: say so in the report instead
      for (const std::string& n : notes) files.push_back("note: " + key + ", no figure: " + n);
      continue;
    }
    const std::string base = "fig_study" + s.id + "_" + slug(key);
    // every second drive cycle (250 µs) is plenty at this width
    std::FILE* f = std::fopen((dir + "/" + base + ".csv").c_str(), "w");
    if (!f) {
      files.emplace_back();
      continue;
    }
    std::fputs("t_s", f);
    for (std::size_t i = 0; i < runs.size(); ++i) std::fprintf(f, ",err%zu,tot%zu", i, i);
    std::fputc('\n', f);
    std::size_t n = 0;
    for (const Run* r : runs) n = std::max(n, r->result.trace.t.size());
    const Trace& t0 = runs.front()->result.trace;
    for (std::size_t k = 0; k < n; k += 2) {
      std::fprintf(f, "%.6f", k < t0.t.size() ? t0.t[k] : t0.t.back() + (k - t0.t.size() + 1) * 125e-6);
      for (const Run* r : runs) {
        const Trace& tr = r->result.trace;
        if (k < tr.t.size()) std::fprintf(f, ",%.5g,%.5g", tr.error_mm[k], tr.total_pct[k]);
        else std::fputs(",,", f);
      }
      std::fputc('\n', f);
    }
    std::fclose(f);
    // log scale for the error when the runs' errors differ by more than 3x (study 1: CTC vs cascade)
    double lo = 1e300, hi = 0.0;
    for (const Run* r : runs) lo = std::min(lo, r->result.max_error_mm), hi = std::max(hi, r->result.max_error_mm);
    const bool log_err = runs.size() > 1 && lo > 0.0 && hi / lo > 3.0;
    std::string err_series, tot_series;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::string lbl = json_str(legend(*runs[i]));
      err_series += (i ? "," : "") + std::string("{\"column\":\"err") + std::to_string(i) + "\",\"label\":" + lbl + "}";
      tot_series += (i ? "," : "") + std::string("{\"column\":\"tot") + std::to_string(i) + "\",\"label\":" + lbl + "}";
    }
    std::string note_json;
    for (std::size_t i = 0; i < notes.size(); ++i) note_json += (i ? "," : "") + json_str(notes[i]);
    std::FILE* j = std::fopen((dir + "/" + base + ".json").c_str(), "w");
    if (!j) {
      files.emplace_back();
      continue;
    }
    std::fprintf(j,
                 "{\"out\":%s,\"csv\":%s,\"title\":%s,\"x\":\"t_s\",\"xlabel\":\"time since the first stroke (s)\","
                 "\"panels\":[{\"ylabel\":\"tracking error (mm)%s\",\"yscale\":\"%s\",%s\"series\":[%s]},"
                 "{\"ylabel\":\"total torque (%% of rated)\",\"ymin\":0,\"series\":[%s]}],\"notes\":[%s]}\n",
                 json_str(base + ".png").c_str(), json_str(base + ".csv").c_str(),
                 json_str("Study " + s.id + ", " + key + ": tracking error and total torque |tau| (3 motors)").c_str(),
                 log_err ? ", log scale" : "", log_err ? "log" : "linear", log_err ? "" : "\"ymin\":0,",
                 err_series.c_str(), tot_series.c_str(), note_json.c_str());
    std::fclose(j);
    g_specs.push_back(dir + "/" + base + ".json");
    files.push_back(base + ".png");
  }
  return files;
}

std::string render_figures() {
  if (g_specs.empty()) return "";
  std::vector<std::string> args{"figure"};
  args.insert(args.end(), g_specs.begin(), g_specs.end());
  g_specs.clear();
  return plot::run_plot(args);
}

}  // namespace deltaplc::experiments
