// Benchmarks of plc/ hosted by the runtime on the simulated robot, in automatic pick-and-place
// (time-optimal strokes between [±0.15, 0, 0.75] m, cycles until stopped):
//   BM_PlcMotionScan        one MotionTask cycle of PRG_Motion — from the driver's read_inputs to
//                           its write_outputs: input latch, drives, FK, trajectory, CTC, safety,
//                           output write (manual time; the plant steps between are not counted).
//                           Goal (bench/run_all.py): ≤ 5 µs median.
//   BM_RuntimeClosedLoop1ms one simulated millisecond of runtime + plc + plant: the MotionTask
//                           cycle, the PlanningTask's every 10th, the host hook and 8 plant steps.
//                           Counter realtime_factor = simulated seconds per CPU second.
#include <benchmark/benchmark.h>

#include <time.h>

#include <memory>
#include <stdexcept>

#include "delta_application.hpp"
#include "deltaplc/runtime/runtime.hpp"

namespace {

namespace rt = deltaplc::runtime;
using rt::cli::DeltaApplication;

std::int64_t now_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Forwards to the plant's driver and times the I/O task's cycle between its two driver calls.
class TimedIo final : public rt::IoDriver {
 public:
  explicit TimedIo(rt::IoDriver& inner) : inner_(inner) {}
  void read_inputs(rt::IoImage& image) override {
    t0_ = now_ns();
    inner_.read_inputs(image);
  }
  void write_outputs(const rt::IoImage& image) override {
    inner_.write_outputs(image);
    last_ = now_ns() - t0_;
  }
  std::int64_t last_cycle_ns() const noexcept { return last_; }

 private:
  rt::IoDriver& inner_;
  std::int64_t t0_ = 0, last_ = 0;
};

// One rig for the whole process (the generated globals are process-wide), brought to auto once.
struct Rig {
  Rig() : app(options()), io(app.io_driver()), runtime(app, io) {
    runtime.set_plant(app.plant());
    app.prepare(runtime);
    for (int ms = 0; ms < 60'000 && app.status().phase != auto_phase(); ++ms) runtime.run_for(1'000'000);
    if (app.status().phase != auto_phase()) throw std::runtime_error("bench_plc: the robot did not reach PhaseAuto");
    runtime.run_for(500'000'000);  // into the strokes
  }
  static rt::cli::DeltaOptions options() {
    rt::cli::DeltaOptions o;
    o.auto_sequence = true;
    o.cycles = 0;
    return o;
  }
  static int auto_phase() {
    for (int i = 0; i < 32; ++i)
      if (std::string(DeltaApplication::phase_name(i)) == "PhaseAuto") return i;
    return -1;
  }
  bool in_auto() const { return app.status().phase == auto_phase(); }

  DeltaApplication app;
  TimedIo io;
  rt::Runtime runtime;
};

Rig& rig() {
  static Rig r;
  return r;
}

void BM_PlcMotionScan(benchmark::State& state) {
  Rig& r = rig();
  for (auto _ : state) {
    r.runtime.run_for(1'000'000);
    state.SetIterationTime(static_cast<double>(r.io.last_cycle_ns()) * 1e-9);
  }
  if (!r.in_auto()) state.SkipWithError("left PhaseAuto during the benchmark");
}
BENCHMARK(BM_PlcMotionScan)->UseManualTime();

void BM_RuntimeClosedLoop1ms(benchmark::State& state) {
  Rig& r = rig();
  for (auto _ : state) r.runtime.run_for(1'000'000);
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3, benchmark::Counter::kIsRate);
  if (!r.in_auto()) state.SkipWithError("left PhaseAuto during the benchmark");
}
BENCHMARK(BM_RuntimeClosedLoop1ms);

}  // namespace

BENCHMARK_MAIN();
