#include "deltaplc/experiments/studies.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace deltaplc::experiments {

namespace st = deltaplc_st;

namespace {

std::FILE* g_progress = nullptr;

void progress(const Study& s, const Run& r) {
  if (!g_progress) return;
  const RunResult& m = r.result;
  std::fprintf(g_progress, "  [%s] %-16s %-22s err %7.3f / %6.3f mm  torque %6.1f / %5.1f %%  sat %4d%s\n",
               s.id.c_str(), r.key.c_str(), r.label.c_str(), m.max_error_mm, m.mean_error_mm, m.max_total_pct,
               m.mean_total_pct, m.saturated_cycles, m.ok ? "" : ("  FAILED: " + m.failure).c_str());
}

Stroke reversed(Stroke s) {
  std::swap(s.from, s.to);
  return s;
}

st::ST_Vec3 vec(const Vector3d& v) { return st::F_Vec3(v(0), v(1), v(2)); }

void add(Study& s, const std::string& label, const std::string& key, const Stroke& go, const Stroke& back,
         const RunConfig& cfg, const Options& o,
         const st::ST_DeltaMass& plant_model = st::F_DeltaMassRobot(9.81), double dwell = 0.050) {
  Run r;
  r.label = label;
  r.key = key;
  r.T_go = go.T;
  r.T_back = back.T;
  r.af_go = go.af;
  r.af_back = back.af;
  const MotionPlan plan(go, back, o.trips, dwell);
  RunConfig c = cfg;
  c.record_trace = o.traces;
  r.result = run_experiment(plan, c);
  r.planned_peak_pct = planned_peak_torque_pct(plan, plant_model);
  progress(s, r);
  s.runs.push_back(std::move(r));
}

}  // namespace

void set_progress_stream(std::FILE* f) { g_progress = f; }

std::string period_key(double T) {
  char b[32];
  std::snprintf(b, sizeof b, "T=%.2f s", T);
  return b;
}

const Run* Study::find(const std::string& label, const std::string& key) const {
  for (const Run& r : runs)
    if (r.label == label && r.key == key) return &r;
  return nullptr;
}

double planned_peak_torque_pct(const MotionPlan& plan, const st::ST_DeltaMass& mass) {
  const st::ST_DeltaGeometry geo = st::F_DeltaGeometryThesis(1.0);
  double peak = 0.0;
  const double h = 0.25e-3;
  for (double t = plan.motion_start(); t <= plan.duration(); t += h) {
    const TaskPoint p = plan.at(t);
    const auto d = st::F_DeltaDynTask(geo, mass, vec(p.X), vec(p.Xd), vec(p.Xdd));
    for (int i = 1; i <= 3; ++i) peak = std::max(peak, std::abs(d.Total[i]));
  }
  return peak / kRatedTorque * 100.0;
}

Study study_control(const Options& o) {
  Study s{"1", "Control: single-axis cascade vs computed torque (table 5-2)", {"cascade", "CTC", "cascade+ff"}, {}, {}};
  for (double T : o.periods) {
    s.keys.push_back(period_key(T));
    Stroke go;  // ellipse + modified sine, a = 0.125, Af = 0.5, the 5.2 points
    go.T = T;
    RunConfig cfg;
    cfg.controller = ControllerKind::cascade;
    add(s, "cascade", period_key(T), go, reversed(go), cfg, o);
    cfg.controller = ControllerKind::computed_torque;
    add(s, "CTC", period_key(T), go, reversed(go), cfg, o);
    cfg.controller = ControllerKind::cascade_velocity_ff;
    add(s, "cascade+ff", period_key(T), go, reversed(go), cfg, o);
  }
  return s;
}

Study study_trajectory(const Options& o) {
  Study s{"2", "Trajectory: rectangle + S-curve vs ellipse + modified sine, CTC (table 5-3)", {"rectangle", "ellipse"}, {}, {}};
  for (double T : o.periods) {
    s.keys.push_back(period_key(T));
    Stroke ell;
    ell.T = T;
    Stroke rect = ell;
    rect.path = PathKind::rectangle;
    rect.law = st::E_MotionLaw::LawSCurve;
    RunConfig cfg;
    add(s, "rectangle", period_key(T), rect, reversed(rect), cfg, o);
    add(s, "ellipse", period_key(T), ell, reversed(ell), cfg, o);
  }
  return s;
}

PlannedPath plan_time_optimal(int path, const Vector3d& P1, const Vector3d& P2, double height) {
  PlannedPath r;
  r.path = path;
  r.P1 = P1;
  r.P2 = P2;
  r.height = height;
  r.ok = true;
  for (int dir = 0; dir < 2; ++dir) {
    auto fb = std::make_unique<st::FB_TimeOptimalPickPlace>();  // large tables: not on the stack
    fb->Execute = true;
    fb->P1 = vec(dir == 0 ? P1 : P2);
    fb->P2 = vec(dir == 0 ? P2 : P1);
    fb->Height = height;
    fb->A = 0.125;
    fb->FixedAf = false;
    fb->UseFriction = true;
    fb->Geo = st::F_DeltaGeometryThesis(1.0);
    fb->Mass = st::F_DeltaMassRobot(9.81);
    fb->Limits = st::F_PlanLimitsThesis(1.0e-3);
    fb->StepsPerCall = 0;
    fb->body();
    const bool ok = fb->Done && !fb->Error;
    r.ok = r.ok && ok;
    double peak = 0.0;
    for (int i = 1; i <= 3; ++i) peak = std::max(peak, std::abs(fb->PeakTorque[i]));
    (dir == 0 ? r.af_go : r.af_back) = fb->OptimalAf;
    (dir == 0 ? r.T_go : r.T_back) = fb->MotionTime;
    (dir == 0 ? r.peak_go_Nm : r.peak_back_Nm) = peak;
  }
  return r;
}

Study study_optimised(const Options& o, std::vector<PlannedPath>& planned) {
  Study s{"3", "Optimisation: time-optimised vs default profile (Af = 0.5), CTC, friction (tables 5-5, 5-6)",
          {"default", "optimised"}, {}, {}};
  planned.clear();
  planned.push_back(plan_time_optimal(1, {0.200, 0.200, 0.750}, {-0.200, -0.200, 0.750}, 0.025));
  planned.push_back(plan_time_optimal(2, {-0.050, 0.200, 0.750}, {0.050, -0.200, 0.750}, 0.025));
  for (const PlannedPath& p : planned) {
    if (!p.ok) continue;
    std::vector<std::pair<std::string, std::pair<double, double>>> times;
    times.push_back({"planned T", {p.T_go, p.T_back}});
    for (double T : o.periods) times.push_back({period_key(T), {T, T}});
    for (const auto& [name, tt] : times) {
      const std::string key = "path " + std::to_string(p.path) + ", " + name;
      s.keys.push_back(key);
      Stroke go;
      go.from = p.P1;
      go.to = p.P2;
      go.height = p.height;
      go.T = tt.first;
      Stroke back = reversed(go);
      back.T = tt.second;
      RunConfig cfg;  // CTC, robot model, plant with friction
      add(s, "default", key, go, back, cfg, o);
      go.af = p.af_go;
      back.af = p.af_back;
      add(s, "optimised", key, go, back, cfg, o);
    }
  }
  return s;
}

Study study_mismatch(const Options& o) {
  Study s{"M", "Model mismatch (section 3.3): CTC with the controller column on the plant column",
          {"CTC, matched model", "CTC, section 3.3 model"}, {}, {}};
  for (double T : o.periods) {
    s.keys.push_back(period_key(T));
    Stroke go;
    go.T = T;
    RunConfig cfg;
    cfg.plant_set = sim::plant::ParameterSet::sim_plant;
    cfg.friction = false;
    cfg.model = st::F_DeltaMassSimPlant(9.81);
    add(s, "CTC, matched model", period_key(T), go, reversed(go), cfg, o, st::F_DeltaMassSimPlant(9.81));
    cfg.model = st::F_DeltaMassSimController(9.81);
    add(s, "CTC, section 3.3 model", period_key(T), go, reversed(go), cfg, o, st::F_DeltaMassSimPlant(9.81));
  }
  return s;
}

}  // namespace deltaplc::experiments

namespace deltaplc::experiments {

namespace {

st::ST_DeltaMass frictionless(st::ST_DeltaMass m) {
  m.ViscousFriction = 0.0;
  m.CoulombFriction = 0.0;
  return m;
}

}  // namespace

Study study_spline(const Options& o, std::vector<SplinePlanned>& planned) {
  Study s{"S", "Beyond the thesis (issue 12): thesis profile vs torque-rate limited B-spline, CTC, no friction",
          {"thesis profile", "spline", "spline, closed-loop margins"}, {}, {}};
  planned.clear();
  const struct {
    const char* name;
    Vector3d P1, P2;
  } paths[] = {{"path 1", {0.200, 0.200, 0.750}, {-0.200, -0.200, 0.750}},
               {"path 2", {-0.050, 0.200, 0.750}, {0.050, -0.200, 0.750}},
               {"25/305/25", {0.1525, 0.0, 0.750}, {-0.1525, 0.0, 0.750}}};
  for (const auto& path : paths) {
    SplinePlanned p;
    p.name = path.name;
    p.P1 = path.P1;
    p.P2 = path.P2;
    p.ok = true;
    for (int dir = 0; dir < 2; ++dir) {
      const Vector3d& a = dir == 0 ? p.P1 : p.P2;
      const Vector3d& b = dir == 0 ? p.P2 : p.P1;
      auto th = std::make_unique<st::FB_TimeOptimalPickPlace>();  // large tables: not on the stack
      th->Execute = true;
      th->P1 = vec(a);
      th->P2 = vec(b);
      th->Height = 0.025;
      th->A = 0.125;
      th->UseFriction = false;
      th->Geo = st::F_DeltaGeometryThesis(1.0);
      th->Mass = st::F_DeltaMassRobot(9.81);
      th->Limits = st::F_PlanLimitsThesis(1.0e-3);
      th->StepsPerCall = 0;
      th->body();
      auto sp = std::make_unique<st::FB_SplineTimeScaling>();
      sp->Execute = true;
      sp->P1 = vec(a);
      sp->P2 = vec(b);
      sp->Height = 0.025;
      sp->Geo = st::F_DeltaGeometryThesis(1.0);
      sp->Mass = st::F_DeltaMassRobot(9.81);
      sp->Limits = st::F_PlanLimitsSpline(1.5);
      sp->TorqueRateMax = kSplineTorqueRate;
      sp->StepsPerCall = 0;
      sp->body();
      p.ok = p.ok && th->Done && sp->Done;
      for (int i = 1; i <= 3; ++i) {
        p.spline_peak_Nm = std::max(p.spline_peak_Nm, sp->PeakTorque[i]);
        p.spline_peak_rate_Nm_s = std::max(p.spline_peak_rate_Nm_s, sp->PeakTorqueRate[i]);
      }
      (dir == 0 ? p.spline_T_go : p.spline_T_back) = sp->MotionTime;
      (dir == 0 ? p.spline_go : p.spline_back) = sp->Profile;
      sp->Execute = false;  // the same block again, with the closed-loop margins
      sp->body();
      sp->Execute = true;
      sp->Limits = st::F_PlanLimitsSpline(1.5 * (1.0 - kSplineHeadroom));
      sp->TorqueRateMax = kSplineTorqueRate * (1.0 - kSplineRateHeadroom);
      sp->body();
      p.ok = p.ok && sp->Done;
      (dir == 0 ? p.headroom_T_go : p.headroom_T_back) = sp->MotionTime;
      (dir == 0 ? p.headroom_go : p.headroom_back) = sp->Profile;
      (dir == 0 ? p.thesis_T_go : p.thesis_T_back) = th->MotionTime;
      (dir == 0 ? p.thesis_af_go : p.thesis_af_back) = th->OptimalAf;
    }
    planned.push_back(p);
    if (!p.ok) continue;
    const std::string key = p.name;
    s.keys.push_back(key);
    RunConfig cfg;  // CTC with the robot model, frictionless plant (the plans are frictionless)
    cfg.friction = false;
    cfg.model = frictionless(st::F_DeltaMassRobot(9.81));
    Stroke go;
    go.from = p.P1;
    go.to = p.P2;
    go.height = 0.025;
    go.T = p.thesis_T_go;
    go.af = p.thesis_af_go;
    Stroke back = reversed(go);
    back.T = p.thesis_T_back;
    back.af = p.thesis_af_back;
    add(s, "thesis profile", key, go, back, cfg, o, cfg.model, 0.0);
    go.spline = back.spline = true;
    go.T = p.spline_T_go;
    go.spline_profile = p.spline_go;
    back.T = p.spline_T_back;
    back.spline_profile = p.spline_back;
    add(s, "spline", key, go, back, cfg, o, cfg.model, 0.0);
    go.T = p.headroom_T_go;
    go.spline_profile = p.headroom_go;
    back.T = p.headroom_T_back;
    back.spline_profile = p.headroom_back;
    add(s, "spline, closed-loop margins", key, go, back, cfg, o, cfg.model, 0.0);
  }
  return s;
}

}  // namespace deltaplc::experiments
