// The plant (sim/plant DeltaRobot: closed-form Lagrangian dynamics, RK4 at 125 µs) against MuJoCo, the
// simulator a user would otherwise pick, on the same 3-arm Delta robot (issue 14, "the closed-loop
// speed goal"). MuJoCo's C library is the one the pinned PyPI wheel ships (requirements.txt), called
// from C++ in the same process as the plant, so both are timed by the same harness in one run.
//
// The MuJoCo model (delta_mjcf below) is written from sim's parameters (sim::robot_params(): thesis
// tables 3-2 / 5-1, DIGEST §2) as a tree with the closed chains cut at the platform:
//   arm i      hinge at the base pivot, uniform rod ma (pivot inertia ma·a²/3) + elbow point mass me,
//              the rotor inertia Im reflected through the 16:1 reducer as the joint's armature Im·N²;
//   rod i      the parallelogram as one uniform thin rod mb on a universal joint (2 hinges ⟂ the rod)
//              at the elbow (no spin inertia about its axis, as the sim model);
//   platform   a point mass mp on three slide joints (translation only, as the parallelograms keep it);
//   closure    an equality `connect` between each rod's far end and the platform attachment r·ui;
//   motors     one torque actuator per arm joint (N·m at the joint); gravity +9.81 along +z (z down).
// No friction on either side (the plant's friction is a regularised Coulomb law MuJoCo does not have).
//
// Inputs: the same torques for both, zero-order hold per 1 ms (a PLC cycle): the inverse dynamics
// (sim::inverse_dynamics_fast) of a smooth 1 s task-space motion through the workspace (x −0.06…0.06 m,
// y −0.05…0.05 m, z 0.70…0.80 m), integrated open loop from rest.
// Accuracy: each simulator against its own fine-step reference (the plant: RK4 at 125/16 µs; MuJoCo:
// RK4 at 1/1024 ms) — the integration error at the step it runs at — and the two fine references
// against each other (that both model the same robot). Error = max over the 1000 ms samples of the
// platform position |FK(q) − FK(q_ref)| (µm), FK = sim::forward_kinematics of the arm angles.
// Speed: one iteration = one simulated millisecond. BM_DeltaPlant_SimMs: 8 DeltaRobot steps of 125 µs;
// BM_MuJoCo_SimMs: MuJoCo at the integrator and the largest step (1 ms / 2^k) whose error is at most
// the plant's — the cheapest MuJoCo configuration that is as accurate; the others are reported as
// BM_MuJoCo_SimMs_<integrator>. Goal (bench/run_all.py): plant ≥ 20× faster, i.e. the CPU-time ratio
// BM_DeltaPlant_SimMs / BM_MuJoCo_SimMs ≤ 0.05.
//
//   bench_mujoco [--study]  [google benchmark flags]     --study: the accuracy table only, then exit
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "deltaplc/sim/dynamics.hpp"
#include "deltaplc/sim/kinematics.hpp"
#include "deltaplc/sim/plant/delta_robot.hpp"

namespace {

namespace sim = deltaplc::sim;
namespace plant = deltaplc::sim::plant;
using Eigen::Vector3d;

constexpr int kMs = 1000;  // samples of the 1 s motion (one per 1 ms)

// ------------------------------------------------------------------ the common input
struct Input {
  Vector3d q0;                       // start (at rest)
  std::vector<Vector3d> torque;      // per ms, N·m at the joints
};

Vector3d task_point(double t, int deriv) {
  // X(t) = X0 + A·sin²(π f t) per axis: at rest at t = 0, smooth, through the workspace
  const double A[3] = {0.24, 0.20, 0.10}, f[3] = {1.9, 2.3, 2.7}, x0[3] = {0.0, 0.0, 0.70};
  Vector3d v;
  for (int k = 0; k < 3; ++k) {
    const double w = 2 * M_PI * f[k];  // sin²(πft) = (1 − cos(wt))/2
    if (deriv == 0) v[k] = x0[k] + A[k] * 0.5 * (1 - std::cos(w * t));
    if (deriv == 1) v[k] = A[k] * 0.5 * w * std::sin(w * t);
    if (deriv == 2) v[k] = A[k] * 0.5 * w * w * std::cos(w * t);
  }
  if (deriv == 0) v[0] -= 0.12, v[1] -= 0.10;  // x −0.12 … +0.12 m, y −0.10 … +0.10 m, z 0.70 … 0.80 m
  return v;
}

const sim::RobotParams& robot() {
  static const sim::RobotParams p = [] {
    sim::RobotParams r = sim::robot_params();
    r.friction = {};
    return r;
  }();
  return p;
}

const Input& input() {
  static const Input in = [] {
    Input r;
    const auto& p = robot();
    const auto m0 = sim::joint_motion_from_task(p.geometry, task_point(0, 0), Vector3d::Zero(), Vector3d::Zero());
    if (!m0.ok()) throw std::runtime_error("start pose unreachable");
    r.q0 = m0.q;
    for (int k = 0; k < kMs; ++k) {
      const double t = (k + 0.5) * 1e-3;
      const auto m = sim::joint_motion_from_task(p.geometry, task_point(t, 0), task_point(t, 1), task_point(t, 2));
      const auto id = sim::inverse_dynamics_fast(p, m.q, m.qd, m.qdd);
      if (!m.ok() || !id.ok()) throw std::runtime_error("reference motion leaves the workspace");
      r.torque.push_back(id.total());
    }
    return r;
  }();
  return in;
}

Vector3d platform(const Vector3d& q) { return sim::forward_kinematics(robot().geometry, q).X; }

// ------------------------------------------------------------------ the plant
plant::RobotPlantParams plant_params(double substep) {
  plant::RobotPlantParams p = plant::plant_params(plant::ParameterSet::robot, /*friction=*/false);
  for (auto& a : p.axes) a.motor.lag_time_constant = 0.0;  // the torque as commanded (MuJoCo's motor)
  p.max_substep = substep;
  return p;
}

// Joint angles at every ms; `steps_per_ms` RK4 steps of 1 ms / steps_per_ms.
std::vector<Vector3d> run_plant(int steps_per_ms) {
  const Input& in = input();
  plant::DeltaRobot r(plant_params(1e-3 / steps_per_ms), in.q0);
  std::vector<Vector3d> q;
  for (int k = 0; k < kMs; ++k) {
    for (int s = 0; s < steps_per_ms; ++s) r.step(in.torque[k], 1e-3 / steps_per_ms);
    q.push_back(r.state().q);
  }
  return q;
}

// ------------------------------------------------------------------ the MuJoCo model
std::string vec(const Vector3d& v) {
  char b[128];
  std::snprintf(b, sizeof b, "%.17g %.17g %.17g", v.x(), v.y(), v.z());
  return b;
}

// MJCF of the robot in its start pose q0 (so that the connect constraints hold in the model's
// reference configuration, where MuJoCo takes the second body's anchor from).
std::string delta_mjcf(const Vector3d& q0, double dt, const char* integrator) {
  const auto& p = robot();
  const auto& g = p.geometry;
  const auto& m = p.mass;
  const Vector3d X0 = platform(q0);
  const double tiny = 1e-9;  // kg·m²: the thin rods' spin inertia (0 in the sim model; MuJoCo needs > 0)
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"delta3\">\n <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << " <option timestep=\"" << dt << "\" gravity=\"0 0 " << p.gravity << "\" integrator=\"" << integrator << "\">\n"
    << "  <flag contact=\"disable\"/>\n </option>\n"
    << " <default><equality solref=\"0.002 1\" solimp=\"0.9999 0.9999 0.001 0.5 2\"/></default>\n <worldbody>\n";
  const double c = (m.ma * g.a / 2 + m.me * g.a) / (m.ma + m.me);  // arm + elbow centre of mass
  const double i_pivot = m.ma * g.a * g.a / 3 + m.me * g.a * g.a;
  const double i_com = i_pivot - (m.ma + m.me) * c * c;
  const double i_rod = m.mb * g.b * g.b / 12;
  for (int i = 0; i < 3; ++i) {
    const Vector3d u(sim::arm_cos_phi(i), sim::arm_sin_phi(i), 0.0), z(0, 0, 1);
    const Vector3d xa = std::cos(q0[i]) * u + std::sin(q0[i]) * z;  // along the arm
    const Vector3d w = u.cross(z);                                    // hinge axis: +θ turns the arm down (+z)
    Eigen::Matrix3d Ra;
    Ra << xa, w, xa.cross(w);
    const Vector3d B = g.R * u + g.a * xa;         // elbow (full geometry)
    const Vector3d d = (X0 + g.r * u - B).normalized();  // rod direction at the start
    const Vector3d h1 = (w - w.dot(d) * d).normalized(), h2 = d.cross(h1);
    Eigen::Matrix3d Rr;
    Rr << h1, h2, d;
    const Eigen::Matrix3d Rrel = Ra.transpose() * Rr;
    x << "  <body name=\"arm" << i << "\" pos=\"" << vec(g.R * u) << "\" xyaxes=\"" << vec(xa) << " " << vec(w) << "\">\n"
      << "   <joint name=\"q" << i << "\" type=\"hinge\" axis=\"0 1 0\" ref=\"" << q0[i] << "\" armature=\""
      << p.reflected_rotor_inertia() << "\"/>\n"
      << "   <inertial pos=\"" << c << " 0 0\" mass=\"" << m.ma + m.me << "\" diaginertia=\"" << tiny << " " << i_com << " "
      << i_com << "\"/>\n"
      << "   <body name=\"rod" << i << "\" pos=\"" << g.a << " 0 0\" xyaxes=\"" << vec(Rrel.col(0)) << " " << vec(Rrel.col(1))
      << "\">\n"
      << "    <joint name=\"ua" << i << "\" type=\"hinge\" axis=\"1 0 0\"/>\n"
      << "    <joint name=\"ub" << i << "\" type=\"hinge\" axis=\"0 1 0\"/>\n"
      << "    <inertial pos=\"0 0 " << g.b / 2 << "\" mass=\"" << m.mb << "\" diaginertia=\"" << i_rod << " " << i_rod << " "
      << tiny << "\"/>\n   </body>\n  </body>\n";
  }
  x << "  <body name=\"platform\" pos=\"" << vec(X0) << "\">\n"
    << "   <joint name=\"px\" type=\"slide\" axis=\"1 0 0\"/><joint name=\"py\" type=\"slide\" axis=\"0 1 0\"/>"
    << "<joint name=\"pz\" type=\"slide\" axis=\"0 0 1\"/>\n"
    << "   <inertial pos=\"0 0 0\" mass=\"" << m.mp << "\" diaginertia=\"" << tiny << " " << tiny << " " << tiny << "\"/>\n"
    << "  </body>\n </worldbody>\n <equality>\n";
  for (int i = 0; i < 3; ++i)
    x << "  <connect body1=\"rod" << i << "\" body2=\"platform\" anchor=\"0 0 " << g.b << "\"/>\n";
  x << " </equality>\n <actuator>\n";
  for (int i = 0; i < 3; ++i) x << "  <motor joint=\"q" << i << "\" gear=\"1\"/>\n";
  x << " </actuator>\n</mujoco>\n";
  return x.str();
}

struct Mujoco {
  Mujoco(double dt, const char* integrator) {
    char err[1024] = "";
    const std::string xml = delta_mjcf(input().q0, dt, integrator);
    mjSpec* spec = mj_parseXMLString(xml.c_str(), nullptr, err, sizeof err);
    if (!spec) throw std::runtime_error(std::string("MJCF: ") + err);
    model = mj_compile(spec, nullptr);
    mj_deleteSpec(spec);
    if (!model) throw std::runtime_error("MuJoCo could not compile the Delta model");
    data = mj_makeData(model);
    for (int i = 0; i < 3; ++i) {
      const std::string n = "q" + std::to_string(i);
      qadr[i] = model->jnt_qposadr[mj_name2id(model, mjOBJ_JOINT, n.c_str())];
    }
    steps_per_ms = static_cast<int>(std::lround(1e-3 / dt));
    reset();
  }
  ~Mujoco() {
    mj_deleteData(data);
    mj_deleteModel(model);
  }
  Mujoco(const Mujoco&) = delete;
  Mujoco& operator=(const Mujoco&) = delete;
  void reset() { mj_resetData(model, data); }  // qpos0 = the start pose, at rest
  void millisecond(const Vector3d& tau) {
    for (int i = 0; i < 3; ++i) data->ctrl[i] = tau[i];
    for (int s = 0; s < steps_per_ms; ++s) mj_step(model, data);
  }
  Vector3d q() const { return {data->qpos[qadr[0]], data->qpos[qadr[1]], data->qpos[qadr[2]]}; }
  // the largest connect residual (m): how well the closed chains hold
  double closure() const {
    double e = 0;
    for (int k = 0; k < data->nefc; ++k) e = std::max(e, std::fabs(data->efc_pos[k]));
    return e;
  }
  mjModel* model = nullptr;
  mjData* data = nullptr;
  int qadr[3]{};
  int steps_per_ms = 1;
};

std::vector<Vector3d> run_mujoco(double dt, const char* integrator, double* closure = nullptr) {
  Mujoco mj(dt, integrator);
  std::vector<Vector3d> q;
  double c = 0;
  for (int k = 0; k < kMs; ++k) {
    mj.millisecond(input().torque[k]);
    q.push_back(mj.q());
    c = std::max(c, mj.closure());
  }
  if (closure) *closure = c;
  return q;
}

double error_um(const std::vector<Vector3d>& a, const std::vector<Vector3d>& b) {
  double e = 0;
  for (int k = 0; k < kMs; ++k) {
    const double d = (platform(a[k]) - platform(b[k])).norm();
    e = std::max(e, std::isfinite(d) ? d : INFINITY);
  }
  return e * 1e6;
}

// ------------------------------------------------------------------ the accuracy study
struct Choice {
  const char* integrator;
  int steps_per_ms;
  double error_um;
};
struct Study {
  double plant_error_um = 0;       // the plant at 125 µs vs its fine reference
  double plant_ref_check_um = 0;   // the plant's reference vs one twice as fine (its noise floor)
  double mujoco_ref_check_um = 0;  // MuJoCo's reference vs one twice as fine
  double models_um = 0;            // the two fine references against each other
  double tolerance_um = 0;         // "equal accuracy": the plant's error, or what the references resolve
  double excursion_mm = 0, peak_torque = 0;
  double closure_um = 0;           // MuJoCo's largest chain-closure residual at the goal's step
  std::vector<Choice> tried;       // every MuJoCo configuration
  std::vector<Choice> equal;       // per integrator: the largest step at least as accurate as the plant
  Choice at_plant_step{"RK4", 8, 0};    // MuJoCo RK4 at the plant's 125 µs
  Choice at_10nm{"RK4", 0, 0};          // the largest step within 0.01 µm (the figure)
  double plant_1ms_error_um = 0;        // the plant's integrator at one RK4 step per 1 ms (context)
};

const Study& study() {
  static const Study s = [] {
    Study r;
    const auto ref = run_plant(128), ref2 = run_plant(256), pl = run_plant(8);
    r.plant_error_um = error_um(pl, ref);
    r.plant_ref_check_um = error_um(ref, ref2);
    r.plant_1ms_error_um = error_um(run_plant(1), ref);
    for (int k = 0; k < kMs; ++k) {
      r.excursion_mm = std::max(r.excursion_mm, (platform(ref[k]) - platform(input().q0)).norm() * 1e3);
      r.peak_torque = std::max(r.peak_torque, input().torque[k].cwiseAbs().maxCoeff());
    }
    const auto mref = run_mujoco(1e-3 / 256, "RK4"), mref2 = run_mujoco(1e-3 / 512, "RK4");
    r.mujoco_ref_check_um = error_um(mref, mref2);
    r.models_um = error_um(mref, ref);
    r.tolerance_um = std::max({r.plant_error_um, r.plant_ref_check_um, r.mujoco_ref_check_um});
    for (const char* integ : {"Euler", "implicitfast", "RK4"}) {
      bool found = false;
      for (int n = 1; n <= 64; n *= 2) {  // first-order integrators: error ∝ dt, far from the plant's
        const double e = error_um(run_mujoco(1e-3 / n, integ), mref);
        r.tried.push_back({integ, n, e});
        if (!found && e <= r.tolerance_um) {
          r.equal.push_back({integ, n, e});
          found = true;
        }
        if (std::string(integ) == "RK4" && n == 8) r.at_plant_step.error_um = e;
        if (std::string(integ) == "RK4" && r.at_10nm.steps_per_ms == 0 && e <= 0.01) r.at_10nm = {integ, n, e};
        if (found && n >= 8) break;
      }
    }
    if (!r.equal.empty()) run_mujoco(1e-3 / r.equal.front().steps_per_ms, r.equal.front().integrator, &r.closure_um);
    r.closure_um *= 1e6;
    return r;
  }();
  return s;
}

void print_study() {
  const Study& s = study();
  std::printf("Delta robot, 1 s open-loop motion (platform excursion %.0f mm, peak torque %.1f N·m), same torques (ZOH 1 ms);\n"
              "error = max platform position error over the 1000 ms samples:\n",
              s.excursion_mm, s.peak_torque);
  std::printf("  plant RK4 125 us vs its reference (RK4 7.8 us): %.3g um (the reference vs 3.9 us: %.2g um)\n",
              s.plant_error_um, s.plant_ref_check_um);
  std::printf("  MuJoCo reference (RK4 3.9 us) vs 1.95 us: %.2g um; MuJoCo reference vs plant reference (model agreement): %.3g um\n",
              s.mujoco_ref_check_um, s.models_um);
  std::printf("  equal accuracy = error <= %.3g um (the plant's error, or what the references resolve if larger)\n", s.tolerance_um);
  for (const Choice& c : s.tried)
    std::printf("  MuJoCo %-12s dt = 1/%-3d ms: error %.3g um%s\n", c.integrator, c.steps_per_ms, c.error_um,
                c.error_um <= s.tolerance_um ? "  (as accurate as the plant)" : "");
  std::printf("  MuJoCo chain-closure residual at the goal's step: %.3g um\n", s.closure_um);
  std::printf("  context: the plant's RK4 at 1 ms steps (not how it runs: its drives sample at 125 us): %.3g um\n",
              s.plant_1ms_error_um);
  std::fflush(stdout);
}

// ------------------------------------------------------------------ benchmarks
void plant_bench(benchmark::State& state, int steps_per_ms) {
  const Input& in = input();
  const double dt = 1e-3 / steps_per_ms;
  const plant::RobotPlantParams p = plant_params(dt);
  plant::DeltaRobot r(p, in.q0);
  int k = 0;
  for (auto _ : state) {
    for (int s = 0; s < steps_per_ms; ++s) r.step(in.torque[k], dt);
    benchmark::DoNotOptimize(r.state().q.data());
    if (++k == kMs) k = 0, r = plant::DeltaRobot(p, in.q0);  // the 1 s motion again (1 in 1000: negligible)
  }
  state.counters["error_um"] = steps_per_ms == 8 ? study().plant_error_um : study().plant_1ms_error_um;
  state.counters["step_us"] = dt * 1e6;
  state.counters["realtime_factor"] = benchmark::Counter(1e-3 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void mujoco_bench(benchmark::State& state, Choice c) {
  const Input& in = input();
  Mujoco mj(1e-3 / c.steps_per_ms, c.integrator);
  int k = 0;
  for (auto _ : state) {
    mj.millisecond(in.torque[k]);
    benchmark::DoNotOptimize(mj.data->qpos[0]);
    if (++k == kMs) k = 0, mj.reset();
  }
  state.counters["error_um"] = c.error_um;
  state.counters["plant_error_um"] = study().plant_error_um;
  state.counters["step_us"] = 1e3 / c.steps_per_ms;
  state.counters["realtime_factor"] = benchmark::Counter(1e-3 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(c.integrator) + " dt=1/" + std::to_string(c.steps_per_ms) + " ms");
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  bool only_study = false;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--study") == 0) only_study = true;
  try {
    print_study();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mujoco: %s\n", e.what());
    return 1;
  }
  const Study& s = study();
  // the goal is meaningful only if both simulate the same robot: the fine references must agree far
  // better than the tracking errors that matter (0.1 mm); they agree to nanometres
  if (s.equal.empty() || !(s.models_um < 1.0)) {
    std::fprintf(stderr, "bench_mujoco: %s\n", s.equal.empty() ? "no MuJoCo configuration reaches the plant's accuracy"
                                                                 : "MuJoCo and the plant disagree: the models differ");
    return 1;
  }
  if (only_study) return 0;
  // BM_MuJoCo_SimMs (the goal): the cheapest MuJoCo configuration as accurate as the plant, measured
  // briefly here; the other accurate ones are reported beside it, and MuJoCo RK4 at the plant's step
  // and at the 0.01 um for context (no goal).
  Choice fastest = s.equal.front();
  double best_t = INFINITY;
  for (const Choice& c : s.equal) {
    Mujoco mj(1e-3 / c.steps_per_ms, c.integrator);
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 200; ++k) mj.millisecond(input().torque[k]);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (t < best_t) best_t = t, fastest = c;
  }
  benchmark::RegisterBenchmark("BM_DeltaPlant_SimMs", [](benchmark::State& st) { plant_bench(st, 8); });
  benchmark::RegisterBenchmark("BM_MuJoCo_SimMs", [fastest](benchmark::State& st) { mujoco_bench(st, fastest); });
  benchmark::RegisterBenchmark("BM_MuJoCo_SimMs_PlantStep", [c = s.at_plant_step](benchmark::State& st) { mujoco_bench(st, c); });
  if (s.at_10nm.steps_per_ms > 0)
    benchmark::RegisterBenchmark("BM_MuJoCo_SimMs_10nm", [c = s.at_10nm](benchmark::State& st) { mujoco_bench(st, c); });
  benchmark::RegisterBenchmark("BM_DeltaPlant_SimMs_1msStep", [](benchmark::State& st) { plant_bench(st, 1); });
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
    if (std::strcmp(argv[i], "--study") != 0) args.push_back(argv[i]);
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
