// deltaplc::experiments — the closed loop of the chapter-5 experiments: the stc-compiled ST
// (trajectory functions of st_lib/planning, controllers of st_lib/control) against the plant of
// sim/plant (three CiA 402 drives in CST mode, motors with 1 ms lag and 1.5 × rated saturation,
// 131072-count motor encoders, friction, RK4 at 125 µs).
//
// Timing: control period 1 ms = 8 drive cycles of 125 µs. At each control instant the controller
// reads the TxPDOs (position actual value in counts, velocity actual value in counts/s averaged by
// the drive over the last 1 ms), computes its torque, writes the target torque (‰ of rated, INT16)
// and the plant runs 8 cycles with it. Metrics are sampled at every 125 µs drive cycle (the
// thesis's motion controller sampled at its 125 µs base): tracking error = |planned − true platform
// position| (the plant's forward kinematics of the true joint angles; planned = the ST path at that
// instant), total torque = |actual motor torques in % of rated|.
#pragma once

#include <Eigen/Core>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "deltaplc/sim/plant/params.hpp"
#include "deltaplc_st.hpp"

namespace deltaplc::experiments {

using Eigen::Vector3d;

constexpr double kControlPeriod = 1e-3;  ///< s
constexpr int kDriveCyclesPerControl = 8;
constexpr double kRatedTorque = 36.358;  ///< N·m at the joint
constexpr double kTorqueLimit = 1.5 * kRatedTorque;

enum class PathKind { ellipse, rectangle };

/// One stroke from `from` to `to`: the path and motion law of st_lib/planning.
struct Stroke {
  PathKind path = PathKind::ellipse;
  deltaplc_st::E_MotionLaw law = deltaplc_st::E_MotionLaw::LawModifiedSine;
  Vector3d from{0.150, 0.0, 0.750}, to{-0.150, 0.0, 0.750};
  double height = 0.025;  ///< m, towards the base
  double a = 0.125, af = 0.5;
  double T = 0.30;  ///< s
  /// Ellipse timed by a B-spline time scaling (FB_SplineTimeScaling, issue 12) instead of `law`.
  bool spline = false;
  deltaplc_st::ST_SplineProfile spline_profile{};
};

/// Desired platform motion at one instant.
struct TaskPoint {
  Vector3d X = Vector3d::Zero(), Xd = Vector3d::Zero(), Xdd = Vector3d::Zero();
};

/// Pick-and-place cycle: hold at the first stroke's start for `lead` (settling after enabling the
/// drives, not measured), then `trips` × (go, dwell, back, dwell). Sampled by the ST functions
/// F_EllipseAtTime / F_RectAtTime (the same ones FB_PickPlaceTrajectory calls).
class MotionPlan {
 public:
  MotionPlan(const Stroke& go, const Stroke& back, int trips, double dwell = 0.050, double lead = 0.300);

  [[nodiscard]] TaskPoint at(double t) const;
  [[nodiscard]] double duration() const { return lead_ + trips_ * period(); }
  [[nodiscard]] double motion_start() const { return lead_; }
  [[nodiscard]] const Stroke& go() const { return go_; }
  [[nodiscard]] const Stroke& back() const { return back_; }
  [[nodiscard]] int trips() const { return trips_; }
  [[nodiscard]] bool valid() const { return valid_; }

 private:
  [[nodiscard]] double period() const { return go_.T + back_.T + 2.0 * dwell_; }
  struct Compiled {
    deltaplc_st::ST_EllipsePath ellipse;
    deltaplc_st::ST_RectPath rect;
  };
  static TaskPoint sample(const Stroke& s, const Compiled& c, double tnow);

  Stroke go_, back_;
  Compiled cgo_, cback_;
  int trips_;
  double dwell_, lead_;
  bool valid_ = true;
};

enum class ControllerKind {
  computed_torque,  ///< FB_ComputedTorque (task space, full model, Kp = 8000, Kv = 80)
  cascade,          ///< FB_DeltaCascade3, the thesis's single-axis scheme (no feedforward)
  cascade_velocity_ff,  ///< the same with the joint-rate plan fed forward (not the thesis's scheme)
};

struct RunConfig {
  ControllerKind controller = ControllerKind::computed_torque;
  deltaplc_st::ST_DeltaMass model = deltaplc_st::F_DeltaMassRobot(9.81);  ///< CTC's parameter set
  deltaplc_st::ST_JointCascadeGains gains{};  ///< cascade gains: the tuned defaults
  sim::plant::ParameterSet plant_set = sim::plant::ParameterSet::robot;
  bool friction = true;
  bool record_trace = false;
};

/// Time series at every drive cycle of the measured part.
struct Trace {
  std::vector<double> t;          ///< s since the motion started
  std::vector<double> error_mm;   ///< tracking error
  std::vector<double> total_pct;  ///< total torque, % of rated
  std::array<std::vector<double>, 3> axis_pct;  ///< motor torques, % of rated
};

struct RunResult {
  bool ok = false;
  std::string failure;         ///< why not ok
  double max_error_mm = 0.0, mean_error_mm = 0.0;
  double max_total_pct = 0.0, mean_total_pct = 0.0;
  std::array<double, 3> peak_axis_pct{};  ///< max |τ| per motor, % of rated
  double max_jump_pct_per_ms = 0.0;  ///< max |total(t) − total(t − 1 ms)|
  std::array<double, 3> peak_rate_Nm_s{};  ///< max |τi(t) − τi(t − 1 ms)| / 1 ms per motor (actual torque)
  int saturated_cycles = 0;          ///< control cycles in which the controller hit its torque limit
  long samples = 0;
  Trace trace;
};

/// The closed loop, one control period at a time (run_experiment drives it to the end; the
/// benchmarks drive it step by step).
class ClosedLoop {
 public:
  /// A fresh plant at rest at the plan's start, drives enabled in CST mode. Check ok().
  ClosedLoop(const MotionPlan& plan, const RunConfig& cfg);
  ~ClosedLoop();
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  [[nodiscard]] bool ok() const;
  [[nodiscard]] const std::string& failure() const;
  /// One control period: measure, control, 8 drive cycles, metrics. False once not ok().
  bool step();
  /// The controller alone at time t on the current measurement (no plant step, no metrics).
  Vector3d control_only(double t);
  /// The plant alone: 8 drive cycles with the last torque command.
  bool plant_only();
  [[nodiscard]] double time() const;  ///< s since the start (lead included)
  [[nodiscard]] bool finished() const;
  /// Metrics of the run so far (the trace is moved out).
  [[nodiscard]] RunResult result();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs one closed-loop experiment on a fresh plant.
[[nodiscard]] RunResult run_experiment(const MotionPlan& plan, const RunConfig& cfg);

[[nodiscard]] const char* to_string(ControllerKind k);

}  // namespace deltaplc::experiments
