// Cost of the plant simulator (sim/include/deltaplc/sim/plant): one 125 µs drive cycle of three
// CiA 402 drives + the mechanism, the mechanism alone, and one simulated millisecond (8 cycles).
//
// Goal (issue 5): the closed loop needs ≥ 500× real time at 1 kHz control with 8 plant steps per ms,
// i.e. ≤ 2 µs of wall time per simulated ms for the plant AND the controller; the counter
// `realtime_factor` is simulated time per wall time (plant only, controller excluded).
//
// The speed work of issue 5 was measured against a frozen copy of the earlier plant in the same run
// (518 → 451 ns per drive cycle, sim/README.md); the copy is gone (a second plant to maintain), the
// figures stay in the README and in the history (commit 1519802).
//
// The arms are kept moving in the working region by a small PD law on the true state at 1 kHz
// (every 8th cycle, a few flops: negligible next to a plant step) toward targets that change every
// 0.25 s, so the inputs vary from cycle to cycle as in a closed loop.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "deltaplc/sim/dynamics.hpp"
#include "deltaplc/sim/plant/plant.hpp"

namespace {

namespace cur = deltaplc::sim::plant;
using Eigen::Vector3d;

// The plant under test (a template parameter, so that another plant can be compared in one run).
struct Current {
  using Plant = cur::Plant;
  using DeltaRobot = cur::DeltaRobot;
  using RobotPlantParams = cur::RobotPlantParams;
  using DynamicsCoefficients = cur::DynamicsCoefficients;
  static cur::PlantConfig config() { return cur::plant_config(cur::ParameterSet::robot, true); }
  static RobotPlantParams robot_params() { return cur::plant_params(cur::ParameterSet::robot, true); }
  static bool ok(cur::StepStatus s) { return s == cur::StepStatus::ok; }
  static bool fa(const DynamicsCoefficients& k, const double* s, const double* c, const double* qd,
                 const double* tau, double* qdd) {
    return cur::forward_acceleration(k, s, c, qd, tau, qdd);
  }
};

constexpr std::array<double, 4> kTargets = {0.05, 0.35, 0.2, -0.1};  // rad, all three arms offset

template <class P>
struct Loop {
  Loop() : plant(P::config()) {
    for (std::uint16_t cw : {cur::cia402::kDisableVoltage, cur::cia402::kShutdown, cur::cia402::kSwitchOn,
                             cur::cia402::kEnableOperation}) {
      for (int i = 0; i < 3; ++i) {
        plant.rxpdo(i).controlword = cw;
        plant.rxpdo(i).modes_of_operation = cur::cia402::kModeCyclicSyncTorque;
      }
      plant.step();
    }
    // Operation enabled once the holding brakes have opened (the drives' release delay).
    for (int n = 0; n < 1000 && plant.drive(0).state() != cur::DriveState::operation_enabled; ++n) plant.step();
  }
  /// PD + constant gravity offset in ‰, once per ms.
  void control() {
    const double target = kTargets[(k / 2000) % kTargets.size()];
    const Vector3d& q = plant.state().q;
    const Vector3d& qd = plant.state().qd;
    for (int i = 0; i < 3; ++i) {
      const double ref = target + 0.1 * i;
      const double tau = 400.0 * (ref - q(i)) - 20.0 * qd(i) + 8.0;  // N·m
      plant.rxpdo(i).target_torque = static_cast<std::int16_t>(std::lround(tau / 36.358 * 1000.0));
    }
  }
  void cycle() {
    if ((k & 7) == 0) control();
    failed += P::ok(plant.step()) ? 0 : 1;
    ++k;
  }
  /// Sanity counters: failed steps (must be 0) and whether the arms ended inside the stops.
  void report(benchmark::State& state) const {
    state.counters["failed_steps"] = static_cast<double>(failed);
    const auto& l = plant.config().robot.axes[0].limits;
    state.counters["in_range"] = plant.state().q.maxCoeff() < l.upper_stop && plant.state().q.minCoeff() > l.lower_stop;
  }
  typename P::Plant plant;
  long k = 0;
  long failed = 0;
};

template <class P>
void BM_Plant_Step(benchmark::State& state) {  // one 125 µs cycle: 3 drives + mechanism
  Loop<P> loop;
  for (auto _ : state) loop.cycle();
  benchmark::DoNotOptimize(loop.plant.txpdo(0));
  loop.report(state);
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 125e-6, benchmark::Counter::kIsRate);
}

template <class P>
void BM_Plant_SimulatedMillisecond(benchmark::State& state) {  // 8 cycles + the 1 kHz PD
  Loop<P> loop;
  for (auto _ : state) {
    for (int j = 0; j < 8; ++j) loop.cycle();
  }
  loop.report(state);
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3, benchmark::Counter::kIsRate);
}

template <class P>
void robot_step(benchmark::State& state, const typename P::RobotPlantParams& p) {
  typename P::DeltaRobot r(p, cur::origin_joint_angles());
  long k = 0;
  Vector3d tau = Vector3d::Zero();
  for (auto _ : state) {
    if ((k & 7) == 0) {
      const double target = kTargets[(k / 2000) % kTargets.size()];
      for (int i = 0; i < 3; ++i) tau(i) = 400.0 * (target + 0.1 * i - r.state().q(i)) - 20.0 * r.state().qd(i) + 8.0;
    }
    benchmark::DoNotOptimize(r.step(tau, 125e-6));
    ++k;
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 125e-6, benchmark::Counter::kIsRate);
}

template <class P>
void BM_Plant_RobotStep(benchmark::State& state) {  // the mechanism alone (DeltaRobot::step)
  robot_step<P>(state, P::robot_params());
}

void BM_Plant_RobotStep_ReferenceDynamics(benchmark::State& state) {  // same, forward_dynamics_fast
  cur::RobotPlantParams p = Current::robot_params();
  p.use_reference_dynamics = true;
  robot_step<Current>(state, p);
}

/// 1024 states spread over the joint box of the end stops, for the per-call kernels.
struct KernelInput {
  double s[3], c[3], qd[3], tau[3];
  Vector3d q, qdv, tauv;
};
const std::vector<KernelInput>& kernel_inputs() {
  static const std::vector<KernelInput> in = [] {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<KernelInput> v(1024);
    for (KernelInput& x : v) {
      for (int i = 0; i < 3; ++i) {
        x.q(i) = -0.75 + 2.5 * u(rng);
        x.qdv(i) = -20.0 + 40.0 * u(rng);
        x.tauv(i) = -50.0 + 100.0 * u(rng);
        x.s[i] = std::sin(x.q(i));
        x.c[i] = std::cos(x.q(i));
        x.qd[i] = x.qdv(i);
        x.tau[i] = x.tauv(i);
      }
    }
    return v;
  }();
  return in;
}

template <class P>
void BM_Plant_Kernel(benchmark::State& state) {  // one forward_acceleration call (one RK4 stage)
  const typename P::DynamicsCoefficients k(deltaplc::sim::robot_params());
  const auto& in = kernel_inputs();
  std::size_t i = 0;
  double qdd[3];
  for (auto _ : state) {
    const KernelInput& x = in[i];
    benchmark::DoNotOptimize(P::fa(k, x.s, x.c, x.qd, x.tau, qdd));
    benchmark::DoNotOptimize(qdd);
    i = (i + 1) & 1023;
  }
}

void BM_Plant_KernelReference(benchmark::State& state) {  // forward_dynamics_fast on the same inputs
  const deltaplc::sim::RobotParams p = deltaplc::sim::robot_params();
  const auto& in = kernel_inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const KernelInput& x = in[i];
    auto r = deltaplc::sim::forward_dynamics_fast(p, x.q, x.qdv, x.tauv);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & 1023;
  }
}

BENCHMARK(BM_Plant_Step<Current>)->Name("BM_Plant_Step");
BENCHMARK(BM_Plant_SimulatedMillisecond<Current>)->Name("BM_Plant_SimulatedMillisecond");
BENCHMARK(BM_Plant_RobotStep<Current>)->Name("BM_Plant_RobotStep");
BENCHMARK(BM_Plant_RobotStep_ReferenceDynamics);
BENCHMARK(BM_Plant_Kernel<Current>)->Name("BM_Plant_Kernel");
BENCHMARK(BM_Plant_KernelReference);

}  // namespace

BENCHMARK_MAIN();
