// Time per optimisation of FB_TimeOptimalPickPlace (st_lib/planning, compiled by stc): one call with
// StepsPerCall = 0 builds the path table, searches Af and T and computes the peak torques.
//
//   BM_Plan_TimeOptimal_Friction   path 1 of the thesis, a = 0.125, with friction (the case)
//   BM_Plan_TimeOptimal_NoFriction path 1, a = 0.125, without friction (table 3-3, first row)
//   BM_Plan_FixedAf                path 1, Af = 0.5 fixed (T only)
//   BM_Plan_PathTable              the path table alone (33 dynamics calls)
//   BM_Plan_EvalAf                 one evaluation of an Af (241 samples, closed-form T)
//   BM_Plan_Spline                 issue 12: one FB_SplineTimeScaling plan (path 1, 2000 N·m/s, all in one
//                                  call; goal <= 5 ms of CPU, declared in run_all.py's GOALS)
//   BM_Plan_SplineSliced10         the same plan with StepsPerCall = 10, as the planning task runs it:
//                                  counters calls and longest_call_us (the longest call's CPU time)
//   BM_Plan_SplineEval             one shape evaluation of that planner on all 301 samples, with the
//                                  gradient and the Gauss-Newton matrix (a plan makes ~40 of them and
//                                  ~70 on every 4th sample)
//   BM_Plan_Budget100us            a 100 us busy wait on the CPU clock: the goal as a benchmark, so
//                                  that run_all.py can check BM_Plan_TimeOptimal_Friction /
//                                  BM_Plan_Budget100us <= 1 as a ratio in the same run
// The thesis needed 2.5 ms per trajectory on a 2 GHz Core 2 Quad Q8200.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>

#include "deltaplc_st.hpp"

namespace {

using namespace deltaplc_st;

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

FB_TimeOptimalPickPlace& planner(bool friction, bool fixed) {
  static FB_TimeOptimalPickPlace fb;  // large tables: static, not on the stack
  fb.P1 = F_Vec3(0.2, 0.2, 0.75);
  fb.P2 = F_Vec3(-0.2, -0.2, 0.75);
  fb.Height = 0.025;
  fb.A = 0.125;
  fb.FixedAf = fixed;
  fb.Af = 0.5;
  fb.UseFriction = friction;
  fb.Geo = F_DeltaGeometryThesis(1.0);
  fb.Mass = F_DeltaMassRobot(9.81);
  fb.Limits = F_PlanLimitsThesis(1.0e-3);
  fb.StepsPerCall = 0;
  return fb;
}

void run_plans(benchmark::State& state, bool friction, bool fixed) {
  FB_TimeOptimalPickPlace& fb = planner(friction, fixed);
  double sum = 0.0;
  for (auto _ : state) {
    fb.Execute = false;
    fb.body();
    fb.Execute = true;
    fb.body();  // rising edge: the whole plan in this call
    sum += fb.MotionTime;
    benchmark::DoNotOptimize(sum);
  }
  if (!fb.Done) state.SkipWithError("planner did not finish");
  state.counters["T_s"] = fb.MotionTime;
  state.counters["Af"] = fb.OptimalAf;
  state.counters["evaluations"] = fb.Evaluations;
}

void BM_Plan_TimeOptimal_Friction(benchmark::State& state) { run_plans(state, true, false); }
void BM_Plan_TimeOptimal_NoFriction(benchmark::State& state) { run_plans(state, false, false); }
void BM_Plan_FixedAf(benchmark::State& state) { run_plans(state, true, true); }

struct Parts {
  ST_PlanPathTable tab;
  ST_PlanProfileTable prof;
  ST_EllipsePath path;
};

Parts& parts() {
  static Parts p = [] {
    Parts q{};
    q.path = F_EllipsePathMake(F_Vec3(0.2, 0.2, 0.75), F_Vec3(-0.2, -0.2, 0.75), 0.025);
    return q;
  }();
  return p;
}

// The path-table size, from the ST type itself (ST_PlanPathTable.Val : ARRAY[0..N, 1..15]).
constexpr int GC_PlanNodes = static_cast<int>(decltype(ST_PlanPathTable::Val)::upper);

void BM_Plan_PathTable(benchmark::State& state) {
  Parts& p = parts();
  const ST_DeltaGeometry geo = F_DeltaGeometryThesis(1.0);
  const ST_DeltaMass mass = F_DeltaMassRobot(9.81);
  for (auto _ : state) {
    for (int j = 0; j <= GC_PlanNodes; ++j)
      F_PlanTableSetNode(p.tab, j, F_PlanPathCoefAt(geo, mass, p.path, double(j) / GC_PlanNodes));
    F_PlanTableFinish(p.tab);
    benchmark::ClobberMemory();
  }
}

void BM_Plan_EvalAf(benchmark::State& state) {
  Parts& p = parts();
  const ST_DeltaGeometry geo = F_DeltaGeometryThesis(1.0);
  const ST_DeltaMass mass = F_DeltaMassRobot(9.81);
  for (int j = 0; j <= GC_PlanNodes; ++j)
    F_PlanTableSetNode(p.tab, j, F_PlanPathCoefAt(geo, mass, p.path, double(j) / GC_PlanNodes));
  F_PlanTableFinish(p.tab);
  F_PlanProfileBuild(p.prof, 0.125);
  ST_PlanModel m{};
  m.Viscous = mass.ViscousFriction;
  m.Coulomb = mass.CoulombFriction;
  m.Eps = mass.FrictionEps;
  m.TauLim = 54.48;
  m.VelLim = 39.2;
  m.AccLim = 1935.0;
  double af = 0.8, sum = 0.0;
  for (auto _ : state) {
    sum += F_PlanEvalAf(p.tab, p.prof, af, m, 3.0, 0.0).T;
    af = af > 0.85 ? 0.8 : af + 1e-4;
    benchmark::DoNotOptimize(sum);
  }
}

// The spline planner on path 1 at 2000 N·m/s, StepsPerCall as given (one static instance: large tables).
FB_SplineTimeScaling& spline_planner(int steps_per_call) {
  static FB_SplineTimeScaling fb;
  fb.P1 = F_Vec3(0.2, 0.2, 0.75);
  fb.P2 = F_Vec3(-0.2, -0.2, 0.75);
  fb.Height = 0.025;
  fb.Geo = F_DeltaGeometryThesis(1.0);
  fb.Mass = F_DeltaMassRobot(9.81);
  fb.Limits = F_PlanLimitsSpline(1.5);
  fb.TorqueRateMax = 2000.0;
  fb.StepsPerCall = static_cast<iec::INT>(steps_per_call);
  return fb;
}

void BM_Plan_Spline(benchmark::State& state) {
  FB_SplineTimeScaling& fb = spline_planner(0);
  double sum = 0.0;
  for (auto _ : state) {
    fb.Execute = false;
    fb.body();
    fb.Execute = true;
    fb.body();
    sum += fb.MotionTime;
    benchmark::DoNotOptimize(sum);
  }
  if (!fb.Done) state.SkipWithError("planner did not finish");
  state.counters["T_s"] = fb.MotionTime;
  state.counters["evaluations"] = fb.Evaluations;
}

// The same plan in the planning task's slices (StepsPerCall = 10): the longest call's CPU time and the
// number of calls, as counters (a 10 ms planning cycle takes one call).
void BM_Plan_SplineSliced10(benchmark::State& state) {
  FB_SplineTimeScaling& fb = spline_planner(10);
  double longest = 0.0;
  int calls = 0;
  for (auto _ : state) {
    fb.Execute = false;
    fb.body();
    fb.Execute = true;
    calls = 0;
    do {
      const double t0 = thread_cpu_seconds();
      fb.body();
      longest = std::max(longest, thread_cpu_seconds() - t0);
      ++calls;
    } while (!fb.Done && !fb.Error && calls < 1000);
  }
  if (!fb.Done) state.SkipWithError("planner did not finish");
  state.counters["calls"] = calls;
  state.counters["longest_call_us"] = longest * 1e6;
}

void BM_Plan_SplineEval(benchmark::State& state) {
  static ST_PlanPathTable tab;
  static ST_SplineBasisTable bt;
  const ST_EllipsePath path = F_EllipsePathMake(F_Vec3(0.2, 0.2, 0.75), F_Vec3(-0.2, -0.2, 0.75), 0.025);
  ST_DeltaMass mass = F_DeltaMassRobot(9.81);
  mass.ViscousFriction = 0.0;
  mass.CoulombFriction = 0.0;
  for (int j = 0; j <= GC_PlanNodes; ++j)
    F_PlanTableSetNode(tab, j, F_PlanPathCoefAt(F_DeltaGeometryThesis(1.0), mass, path, double(j) / GC_PlanNodes));
  F_PlanTableFinish(tab);
  constexpr int samples = static_cast<int>(decltype(ST_SplineBasisTable::B)::upper);
  for (int k = 0; k <= samples; ++k) bt.B[k] = F_SplineBasisAt(double(k) / samples);
  iec::Array<iec::LREAL, 1, 26> x, g;  // T_SplineFree
  static iec::Array<iec::Array<iec::LREAL, 1, 3>, 0, 300> warm;  // T_SplineWarm
  static iec::Array<iec::Array<iec::LREAL, 1, 26>, 1, 26> h;  // T_SplineHess
  for (int k = 1; k <= 26; ++k) x[k] = double(k) / 27.0;
  ST_PlanModel m{};
  m.TauLim = 54.537;
  m.VelLim = 39.27;
  m.AccLim = 1937.5;
  double sum = 0.0;
  for (auto _ : state) {
    ST_SplineProfile prof = F_SplineFromFree(x);
    sum += F_SplineObjectiveAt(tab, bt, prof, g, h, warm, m, 2000.0, 300, 0.25, 300, 1, 0.0).Smooth;
    x[13] += 1e-9;
    benchmark::DoNotOptimize(sum);
  }
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

void BM_Plan_Budget100us(benchmark::State& state) {
  for (auto _ : state) {
    const double end = cpu_seconds() + 100e-6;
    while (cpu_seconds() < end) {
    }
  }
}

BENCHMARK(BM_Plan_TimeOptimal_Friction)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Plan_TimeOptimal_NoFriction)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Plan_FixedAf)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Plan_PathTable)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Plan_EvalAf)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Plan_Spline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Plan_SplineSliced10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Plan_SplineEval)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Plan_Budget100us)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
