// Compile speed of stc: the whole front end (lex, parse, check) plus C++ emission for every ST file of
// st_lib/ and plc/, in process. Reported as lines of ST per second (counter "lines_per_second").
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "driver/pipeline.hpp"
#include "stage4_cpp/emitter.hpp"

#ifndef DELTAPLC_SOURCE_DIR
#error "DELTAPLC_SOURCE_DIR must be defined"
#endif

namespace {

struct Corpus {
  std::vector<std::pair<std::string, std::string>> files;
  long lines = 0;
  Corpus() {
    namespace fs = std::filesystem;
    for (const char* dir : {"st_lib", "plc"}) {
      fs::path root = fs::path(DELTAPLC_SOURCE_DIR) / dir;
      if (!fs::exists(root)) continue;
      for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (e.path().extension() != ".st") continue;
        std::ifstream in(e.path());
        std::stringstream ss;
        ss << in.rdbuf();
        std::string text = ss.str();
        for (char c : text) lines += c == '\n';
        files.push_back({e.path().string(), text});
      }
    }
  }
};

void BM_StcCompile_StLibAndPlc(benchmark::State& state) {
  static Corpus corpus;
  for (auto _ : state) {
    stc::FrontEnd fe;
    stc::FrontEndOptions fo;
    for (const auto& [path, text] : corpus.files) stc::add_source(fe, path, text, fo);
    if (!stc::check(fe, fo)) {
      state.SkipWithError("the corpus does not compile");
      return;
    }
    auto out = stc::emit_cpp(fe.project, fe.sm, stc::EmitOptions{});
    benchmark::DoNotOptimize(out);
  }
  state.counters["lines"] = static_cast<double>(corpus.lines);
  state.counters["files"] = static_cast<double>(corpus.files.size());
  state.counters["lines_per_second"] =
      benchmark::Counter(static_cast<double>(corpus.lines), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_StcCompile_StLibAndPlc)->Unit(benchmark::kMillisecond);

// Scaling of the checker on large generated inputs (issue 14): a CASE with N labels and a program with
// N unused variables (N warnings). run_all.py's goal compares 2N with N in the same run: linear time
// doubles (ratio 2), quadratic time quadruples it.
std::string case_labels(long n) {
  std::string s = "PROGRAM P\n  VAR x : DINT; y : DINT; END_VAR\n  CASE x OF\n";
  for (long i = 0; i < n; ++i) s += "    " + std::to_string(i * 2) + ": y := " + std::to_string(i) + ";\n";
  return s + "  END_CASE;\nEND_PROGRAM\n";
}
std::string unused_variables(long n) {
  std::string s = "PROGRAM P\n  VAR\n";
  for (long i = 0; i < n; ++i) s += "    v" + std::to_string(i) + " : INT;\n";
  return s + "  END_VAR\nEND_PROGRAM\n";
}

void check_generated(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    stc::FrontEnd fe;
    stc::FrontEndOptions fo;
    stc::add_source(fe, "generated.st", text, fo);
    if (!stc::check(fe, fo)) {
      state.SkipWithError("the generated program does not compile");
      return;
    }
    benchmark::DoNotOptimize(fe.diags.all().size());
  }
}

void BM_StcCaseLabels(benchmark::State& state) { check_generated(state, case_labels(state.range(0))); }
BENCHMARK(BM_StcCaseLabels)->Arg(25000)->Arg(50000)->Unit(benchmark::kMillisecond);

void BM_StcUnusedVariables(benchmark::State& state) { check_generated(state, unused_variables(state.range(0))); }
BENCHMARK(BM_StcUnusedVariables)->Arg(50000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
