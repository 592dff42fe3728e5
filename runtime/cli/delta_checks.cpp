// The start-up checks of the delta application's options — see delta_checks.hpp.
#include "delta_checks.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "deltaplc_plc.hpp"

namespace deltaplc::runtime::cli {

namespace plc = deltaplc_plc;

namespace {

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

std::string vec(const Vec3& v) { return fmt("%g,%g,%g", v[0], v[1], v[2]); }

plc::ST_Vec3 st_vec(const Vec3& v) { return plc::F_Vec3(v[0], v[1], v[2]); }

const char* error_name(plc::E_MotionError e) { return DeltaApplication::error_name(static_cast<int>(e)); }

const char* plan_error_name(plc::E_PlanError e) {
  for (const stc::EnumValue& v : plc::stc_enumv_E_PlanError)
    if (v.value == static_cast<long long>(e)) return v.name;
  return "?";
}

// Why a point or a path failed F_CheckTaskPoint, in words.
const char* point_reason(plc::E_MotionError e) {
  switch (e) {
    case plc::E_MotionError::ErrNotFinite: return "beyond the sanity bound 1e6";
    case plc::E_MotionError::ErrTargetUnreachable: return "outside the reach of the arms";
    case plc::E_MotionError::ErrOutsideWorkspace: return "outside the PLC's workspace (|xy| <= RadiusMax, ZMin <= z <= ZMax, joint limits)";
    case plc::E_MotionError::ErrNearSingular: return "too close to a singular pose (the PLC's MinParallel / MinSerial)";
    default: return "refused";
  }
}

// F_CheckPickPlace's answer, blamed on the option(s) it comes from.
std::string explain(const DeltaOptions& o, const plc::ST_GroupConfig& c, plc::E_MotionError e) {
  using E = plc::E_MotionError;
  const std::string id = std::string(": ") + error_name(e) + ": ";
  switch (e) {
    case E::ErrHeightOutOfRange:
      return "--height " + fmt("%g", o.height) + id + fmt("the lift must be within %g .. %g m", c.HeightMin, c.HeightMax);
    case E::ErrPeriodOutOfRange:
      return "--period " + fmt("%g", o.motion_time) + id +
             fmt("a fixed stroke time must be within %g .. %g s (or optimal)", c.MotionTimeMin, c.MotionTimeMax);
    case E::ErrDwellOutOfRange:
      return "--dwell " + fmt("%g", o.dwell) + id + fmt("the dwell must be within 0 .. %g s", c.DwellMax);
    case E::ErrInvalidParameter: return "--cycles " + std::to_string(o.cycles) + id + "must be >= 0";
    case E::ErrPointsTooClose:
      return "--pick " + vec(o.pick) + " / --place " + vec(o.place) + id +
             fmt("the points must be at least %g m apart", c.PointDistMin);
    case E::ErrNotFinite:
      if (!plc::F_IsFiniteBounded(o.height, 1.0e6)) return "--height" + id + "beyond the sanity bound 1e6";
      if (!plc::F_IsFiniteBounded(o.motion_time, 1.0e6)) return "--period" + id + "beyond the sanity bound 1e6";
      if (!plc::F_IsFiniteBounded(o.dwell, 1.0e6)) return "--dwell" + id + "beyond the sanity bound 1e6";
      break;
    default: break;
  }
  const plc::E_MotionError p1 = plc::F_CheckTaskPoint(c, st_vec(o.pick));
  if (p1 != E::MotionOk) return "--pick " + vec(o.pick) + ": " + error_name(p1) + ": " + point_reason(p1);
  const plc::E_MotionError p2 = plc::F_CheckTaskPoint(c, st_vec(o.place));
  if (p2 != E::MotionOk) return "--place " + vec(o.place) + ": " + error_name(p2) + ": " + point_reason(p2);
  return "--pick " + vec(o.pick) + " / --place " + vec(o.place) + " / --height " + fmt("%g", o.height) + id +
         "a point of the path (or of the approach from the origin " +
         fmt("%g,%g,%g", c.Origin.X, c.Origin.Y, c.Origin.Z) + ") is " + point_reason(e);
}

struct Stroke {
  plc::E_PlanError error = plc::E_PlanError::PlanOk;
  double t = 0.0;
};

// One stroke planned as PRG_Planning plans it (same inputs from the configuration), in one call.
Stroke plan_stroke(const plc::ST_GroupConfig& c, const plc::ST_Vec3& from, const plc::ST_Vec3& to, double height,
                   bool fixed_af) {
  auto fb = std::make_unique<plc::FB_TimeOptimalPickPlace>();  // large path tables: not on the stack
  fb->Execute = true;
  fb->P1 = from;
  fb->P2 = to;
  fb->Height = height;
  fb->A = c.JerkFactor;
  fb->FixedAf = fixed_af;
  fb->Af = 0.5;
  fb->UseFriction = c.UseFriction;
  fb->Geo = c.Geo;
  fb->Mass = c.CtrlMass;
  fb->Limits.TorqueMax = c.TorqueMax;
  fb->Limits.VelMax = c.PlanVelMax;
  fb->Limits.AccMax = c.PlanAccMax;
  fb->Limits.Margin = c.PlanMargin;
  fb->StepsPerCall = 0;
  fb->body();
  Stroke s;
  if (fb->Error) s.error = fb->ErrorID;
  else if (!fb->Done) s.error = plc::E_PlanError::PlanBadInput;
  s.t = fb->MotionTime;
  return s;
}

}  // namespace

std::string check_stop_time(const DeltaOptions& o) {
  const plc::ST_GroupConfig c = plc::F_GroupConfigThesis(0.001);  // as PRG_Motion configures it (1 ms motion task)
  if (plc::F_IsFiniteBounded(o.stop_time, 1.0e6) && o.stop_time >= 0.0 && o.stop_time <= c.StopTimeMax) return "";
  return "--stop-time " + fmt("%g", o.stop_time) + ": " + error_name(plc::E_MotionError::ErrInvalidParameter) +
         fmt(": FB_GroupStop takes 0 .. %g s (0: the PLC's default %g s)", c.StopTimeMax, c.StopTimeDefault);
}

std::string check_auto_request(const DeltaOptions& o) {
  const plc::ST_GroupConfig c = plc::F_GroupConfigThesis(0.001);  // as PRG_Motion configures it (1 ms motion task)
  const plc::E_MotionError e = plc::F_CheckPickPlace(c, c.Origin, st_vec(o.pick), st_vec(o.place), o.height,
                                                     o.motion_time, o.dwell, static_cast<iec::DINT>(o.cycles));
  if (e != plc::E_MotionError::MotionOk) return explain(o, c, e);

  const bool fixed = o.motion_time > 0.0;
  const Stroke go = plan_stroke(c, st_vec(o.pick), st_vec(o.place), o.height, fixed);
  const Stroke back = go.error == plc::E_PlanError::PlanOk ? plan_stroke(c, st_vec(o.place), st_vec(o.pick), o.height, fixed)
                                                           : go;
  const std::string where = "--pick " + vec(o.pick) + " / --place " + vec(o.place) + " / --height " + fmt("%g", o.height);
  if (go.error != plc::E_PlanError::PlanOk || back.error != plc::E_PlanError::PlanOk)
    return where + ": " + error_name(plc::E_MotionError::ErrPlanFailed) + ": the time-optimal planner answered " +
           plan_error_name(go.error != plc::E_PlanError::PlanOk ? go.error : back.error);
  const double t_min = std::fmax(go.t, back.t);
  if (fixed && o.motion_time < t_min)
    return "--period " + fmt("%g", o.motion_time) + ": " + error_name(plc::E_MotionError::ErrPeriodTooShort) +
           fmt(": the torque, velocity and acceleration limits need at least %.4f s per stroke", t_min);
  return "";
}

}  // namespace deltaplc::runtime::cli
