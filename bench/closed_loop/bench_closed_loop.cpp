// Goals (bench/run_all.py): BM_CtcCycle ≤ 2 µs median; BM_ClosedLoop1ms (controller + trajectory + 8
// plant drive cycles, without the report's metrics) ≤ 2000 ns (500× real time).
// realtime_factor = simulated seconds per CPU second. The loop is study 1's (ellipse, T = 0.30 s,
// CTC with the robot model, plant with friction), long enough not to end inside a benchmark run
// (it is rebuilt outside the timing if it does).
#include <benchmark/benchmark.h>

#include <memory>

#include "deltaplc/experiments/closed_loop.hpp"

namespace {

using namespace deltaplc::experiments;

MotionPlan study1_plan(int trips) {
  Stroke go;
  go.T = 0.30;
  Stroke back = go;
  std::swap(back.from, back.to);
  return MotionPlan(go, back, trips);
}

const MotionPlan& plan() {
  static const MotionPlan p = study1_plan(200);
  return p;
}

void set_rate(benchmark::State& state) {
  state.counters["realtime_factor"] =
      benchmark::Counter(double(state.iterations()) * kControlPeriod, benchmark::Counter::kIsRate);
}

/// One CTC control cycle: read the PDOs, sample the ST trajectory, FB_ComputedTorque.
void BM_CtcCycle(benchmark::State& state) {
  ClosedLoop loop(plan(), RunConfig{});
  for (int k = 0; k < 500; ++k) loop.step();  // somewhere in the first stroke
  double t = loop.time();
  for (auto _ : state) {
    benchmark::DoNotOptimize(loop.control_only(t));
    t += kControlPeriod;
    if (t > plan().duration()) t = 0.0;
  }
}
BENCHMARK(BM_CtcCycle);

/// Runs `one_ms(loop)` per iteration on a fresh loop, rebuilt outside the timing when it ends.
template <class OneMs>
void run_closed_loop(benchmark::State& state, OneMs one_ms) {
  auto loop = std::make_unique<ClosedLoop>(plan(), RunConfig{});
  for (auto _ : state) {
    if (loop->finished()) {
      state.PauseTiming();
      loop = std::make_unique<ClosedLoop>(plan(), RunConfig{});
      state.ResumeTiming();
    }
    one_ms(*loop);
  }
  set_rate(state);
}

/// One simulated millisecond of the experiment's loop as the experiments run it: controller +
/// trajectory + 8 drive cycles of the plant + the metrics (FK of the true angles and the planned
/// point at every 125 µs).
void BM_ClosedLoop1ms_WithMetrics(benchmark::State& state) {
  run_closed_loop(state, [](ClosedLoop& loop) { benchmark::DoNotOptimize(loop.step()); });
}
BENCHMARK(BM_ClosedLoop1ms_WithMetrics);

/// The closed loop of the goal (plant + compiled control code at 1 kHz): controller + trajectory +
/// 8 drive cycles, no measurement for the report.
void BM_ClosedLoop1ms(benchmark::State& state) {
  run_closed_loop(state, [](ClosedLoop& loop) {
    benchmark::DoNotOptimize(loop.control_only(loop.time()));
    benchmark::DoNotOptimize(loop.plant_only());
  });
}
BENCHMARK(BM_ClosedLoop1ms);

/// Breakdown: the plant alone, 8 drive cycles with a held torque command.
void BM_ClosedLoop_Plant8Steps(benchmark::State& state) {
  auto loop = std::make_unique<ClosedLoop>(plan(), RunConfig{});
  for (int k = 0; k < 300; ++k) loop->step();  // holding at the start with the gravity torque
  for (auto _ : state) benchmark::DoNotOptimize(loop->plant_only());
  set_rate(state);
}
BENCHMARK(BM_ClosedLoop_Plant8Steps);

/// Breakdown: the cascade controller cycle (IK of the plan + FB_DeltaCascade3), for comparison.
void BM_CascadeCycle(benchmark::State& state) {
  RunConfig cfg;
  cfg.controller = ControllerKind::cascade;
  ClosedLoop loop(plan(), cfg);
  for (int k = 0; k < 500; ++k) loop.step();
  double t = loop.time();
  for (auto _ : state) {
    benchmark::DoNotOptimize(loop.control_only(t));
    t += kControlPeriod;
    if (t > plan().duration()) t = 0.0;
  }
}
BENCHMARK(BM_CascadeCycle);

}  // namespace

BENCHMARK_MAIN();
