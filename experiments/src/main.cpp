// deltaplc-experiments — runs the chapter-5 studies (experiments/README.md) and writes report.md and
// the figures into --out. Progress lines on stderr.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include "deltaplc/experiments/report.hpp"

namespace {

void usage(std::FILE* f) {
  std::fputs(
      "usage: deltaplc-experiments [--out DIR] [--quick] [--no-figures]\n"
      "\n"
      "Runs the three studies of thesis chapter 5 in simulated time (compiled ST controllers and\n"
      "trajectories against the plant) for T = 0.35, 0.30, 0.25 s and writes DIR/report.md and\n"
      "DIR/fig_*.png.\n"
      "  --out DIR     output directory (created; default build/experiments)\n"
      "  --quick       one round trip per run instead of three\n"
      "  --no-figures  report only\n"
      "exit status: 0 ok, 1 a run failed, 2 bad command line or output directory\n",
      f);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace deltaplc::experiments;
  std::string out = "build/experiments";
  Options opt;
  bool figures = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    } else if (a == "--out") {
      if (i + 1 >= argc || argv[i + 1][0] == '\0') {
        std::fprintf(stderr, "deltaplc-experiments: --out needs a directory\n");
        return 2;
      }
      out = argv[++i];
    } else if (a == "--quick") {
      opt.trips = 1;
    } else if (a == "--no-figures") {
      figures = false;
    } else {
      std::fprintf(stderr, "deltaplc-experiments: unknown option '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out)) {
    std::fprintf(stderr, "deltaplc-experiments: cannot create output directory '%s'%s%s\n", out.c_str(),
                 ec ? ": " : "", ec ? ec.message().c_str() : "");
    return 2;
  }
  opt.traces = figures;
  set_progress_stream(stderr);
  std::fprintf(stderr, "deltaplc-experiments: %d round trip(s) per run, output %s\n", opt.trips, out.c_str());
  const AllResults r = run_all_studies(opt);
  const std::string err = write_report(out, r, figures);
  if (!err.empty()) {
    std::fprintf(stderr, "deltaplc-experiments: %s\n", err.c_str());
    return 2;
  }
  bool all_ok = true;
  for (const Study* s : {&r.control, &r.trajectory, &r.optimised, &r.mismatch, &r.spline})
    for (const Run& run : s->runs) all_ok = all_ok && run.result.ok;
  for (const PlannedPath& p : r.planned) all_ok = all_ok && p.ok;
  for (const SplinePlanned& p : r.spline_plans) all_ok = all_ok && p.ok;
  std::fprintf(stderr, "deltaplc-experiments: wrote %s/report.md%s\n", out.c_str(), all_ok ? "" : " (some runs FAILED)");
  return all_ok ? 0 : 1;
}
