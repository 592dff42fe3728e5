// Figures like thesis figs. 5-2 … 5-5: per study and row, tracking error (mm) and total torque (% of
// rated) over time, the study's conditions in one figure (two stacked panels).
#include <cstdio>

#include "deltaplc/experiments/report.hpp"
#include "deltaplc/plot/png_plot.hpp"

namespace deltaplc::experiments {

namespace {

std::string slug(const std::string& s) {
  std::string r;
  for (char c : s) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) r += c;
    else if (!r.empty() && r.back() != '_') r += '_';
  }
  while (!r.empty() && r.back() == '_') r.pop_back();
  return r;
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

std::vector<std::string> write_figures(const std::string& dir, const Study& s) {
  std::vector<std::string> files;
  for (const std::string& key : s.keys) {
    plot::Axes err, tot;
    err.title = "Study " + s.id + ", " + key + ": tracking error";
    err.ylabel = "tracking error (mm)";
    err.xlabel = "time since the first stroke (s)";
    tot.title = "Study " + s.id + ", " + key + ": total torque |tau| (3 motors)";
    tot.ylabel = "total torque (% of rated)";
    tot.xlabel = err.xlabel;
    std::size_t colour = 0;
    for (const std::string& label : s.labels) {
      const Run* r = s.find(label, key);
      if (!r || r->result.trace.t.empty()) continue;
      plot::Series e, t;
      e.name = t.name = legend(*r);
      e.color = t.color = plot::kPalette[colour++ % plot::kPalette.size()];
      e.width = t.width = 2;
      // every second sample (250 µs) is plenty at this width
      const Trace& tr = r->result.trace;
      for (std::size_t i = 0; i < tr.t.size(); i += 2) {
        e.x.push_back(tr.t[i]);
        e.y.push_back(tr.error_mm[i]);
        t.x.push_back(tr.t[i]);
        t.y.push_back(tr.total_pct[i]);
      }
      err.series.push_back(std::move(e));
      tot.series.push_back(std::move(t));
    }
    if (err.series.empty()) continue;
    const std::string file = "fig_study" + s.id + "_" + slug(key) + ".png";
    files.push_back(plot::write_figure(dir + "/" + file, {err, tot}) ? file : std::string());
  }
  return files;
}

}  // namespace deltaplc::experiments
