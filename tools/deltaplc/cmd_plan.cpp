// `deltaplc plan` — time-optimal pick-and-place motion on the elliptical path (thesis section
// 3.4.2), computed by the compiled ST: FB_TimeOptimalPickPlace of st_lib/planning searches Af and T;
// the CSV and the torque plot sample the optimal motion with F_EllipseAtTime and evaluate the full
// task-space dynamics F_DeltaDynTask at every sample; --export-coef writes the path coefficients of
// eq. 3-52..3-55 (F_PlanPathCoefAt, F_DeltaJointFriction) for tools that check the plan
// (tests/planning/test_toppra.py). --profile spline plans the torque-rate limited B-spline time
// scaling instead (FB_SplineTimeScaling, issue 12) and compares its T with the TOPP-RA bound
// (tools/deltaplc/toppra_bound.py). The PNG is drawn by matplotlib (tools/plot/deltaplc_plot.py)
// from a CSV this command writes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "args.hpp"
#include <cstdlib>
#include <filesystem>

#include "deltaplc/plot/python.hpp"
#include "command.hpp"
#include "output.hpp"
#include "plc_bridge.hpp"
#include "st_bridge.hpp"

namespace deltaplc::cli {

namespace {

using deltaplc_st::E_PlanBinding;
using deltaplc_st::E_PlanError;

void plan_help(std::FILE* out) {
  std::fputs(
      "usage: deltaplc plan --from X,Y,Z --to X,Y,Z --height H [options]\n"
      "\n"
      "Time-optimal pick-and-place motion of the thesis robot (section 3.4.2): the elliptical path\n"
      "from --from to --to with lift H (m, towards the base), the modified sine with jerk factor a,\n"
      "and the smallest duration T (with the best asymmetry Af in [0.1, 0.9]) for which every joint\n"
      "keeps |tau| <= 1.5 x 36.358 N·m, |qd| <= 39.27 rad/s and |qdd| <= 1937.5 rad/s² (eq. 3-65).\n"
      "Computed by the compiled Structured Text block FB_TimeOptimalPickPlace of st_lib/planning.\n"
      "  --profile P        modsine (default: the thesis's modified sine, above) or spline: the\n"
      "                     torque-rate limited C2 time scaling of st_lib FB_SplineTimeScaling (a\n"
      "                     quintic B-spline, 32 coefficients; frictionless; issue 12), printed with\n"
      "                     T, peak |tau|, peak |dtau/dt| and T / the TOPP-RA bound (needs the\n"
      "                     Python venv of `make deps`; --no-bound skips it)\n"
      "  --torque-rate R    spline: bound of |dtau/dt| per joint, N·m/s (default 2000)\n"
      "  --a A              jerk factor of the modified sine (default 0.125)\n"
      "  --Af AF            fix the asymmetry and find T only\n"
      "  --friction         model with the joint friction Kv = 2.3, Fc = 1.3 (table 3-2)\n"
      "  --csv FILE         the optimal motion sampled every 1 ms: t, u, X, Xd, Xdd, q, qd, qdd and\n"
      "                     tau (full dynamics, F_DeltaDynTask)\n"
      "  --png FILE         the three motor torques over the motion against the limit (fig. 3-11),\n"
      "                     and their rates (matplotlib, the venv of `make deps`)\n"
      "  --export-coef FILE the path coefficients of eq. 3-52..3-55 on --samples equal steps of s\n"
      "                     (default 1000): s, q, q', q'', Ms, Cs, Ns (gravity + Fc·sgn(q')),\n"
      "                     Ds (Kv·q', the viscous term per unit sd)\n"
      "  --json             one JSON object: a, Af, T, peak_torque, binding_constraint, ...\n"
      "                     (spline: T, peak_torque, peak_torque_rate, T_bound, ratio_to_bound,\n"
      "                     coefficients)\n"
      "\n"
      "A plan shorter than one cycle of the PLC's motion task is refused (BadInput, both profiles):\n"
      "the motion could not be executed; error messages name the parameter that is wrong.\n"
      "exit status: 0 ok, 1 the planner answered an E_PlanError (below), 2 malformed command line,\n"
      "             3 internal error, 4 stdout could not be written\n"
      "example: deltaplc plan --from 0.2,0.2,0.75 --to -0.2,-0.2,0.75 --height 0.025 --friction\n"
      "         deltaplc plan --from 0.2,0.2,0.75 --to -0.2,-0.2,0.75 --height 0.025 --profile spline\n",
      out);
  std::fprintf(out, "E_PlanError: %s\n", enum_list(deltaplc_st::stc_enum_E_PlanError, 1, plan_error_name_of).c_str());
}

const char* plan_error_text(E_PlanError e) {
  switch (e) {
    case E_PlanError::PlanBadInput: return "a parameter is not finite or out of range, or the path is degenerate";
    case E_PlanError::PlanUnreachable: return "a point of the path is outside the workspace";
    case E_PlanError::PlanSingular: return "a point of the path is at a singular pose";
    case E_PlanError::PlanInfeasible: return "gravity and friction alone exceed the torque limit";
    default: return "";
  }
}

const char* binding_name(E_PlanBinding b) {
  switch (b) {
    case E_PlanBinding::BindTorqueMax: return "torque_max";
    case E_PlanBinding::BindTorqueMin: return "torque_min";
    case E_PlanBinding::BindVelocity: return "velocity";
    case E_PlanBinding::BindAcceleration: return "acceleration";
    case E_PlanBinding::BindNone: break;
  }
  return "none";
}

// ---- which parameter is wrong ----

struct PlanInputs {
  Triple p1, p2;
  double height, a, af;
  bool fixed;
  bool spline;  // --profile spline: no --a/--Af, no friction
};

std::string triple_text(const Triple& t) { return format("%g,%g,%g", t[0], t[1], t[2]); }

// A point the path starts or ends at, when the compiled ST kinematics cannot reach it.
std::string end_point_problem(const char* option, const Triple& p) {
  const deltaplc_st::ST_IkResult ik = deltaplc_st::F_DeltaIk(deltaplc_st::F_DeltaGeometryThesis(1.0), p[0], p[1], p[2]);
  if (ik.Error == deltaplc_st::E_KinError::KinOk) return "";
  return std::string(option) + " " + triple_text(p) + ": " + error_name(ik.Error) + " (" + error_text(ik.Error) + ")";
}

// The planner's error code explained with the option(s) it comes from; every test is an st_lib
// function (the ones FB_TimeOptimalPickPlace and F_EllipsePathMake apply).
std::string plan_error_message(E_PlanError e, const PlanInputs& in) {
  const deltaplc_st::ST_Vec3 p1 = to_vec(in.p1), p2 = to_vec(in.p2);
  switch (e) {
    case E_PlanError::PlanBadInput:
      if (!deltaplc_st::F_PlanVecFinite(p1)) return "--from: not finite or beyond the sanity bound 1e6";
      if (!deltaplc_st::F_PlanVecFinite(p2)) return "--to: not finite or beyond the sanity bound 1e6";
      if (!(deltaplc_st::F_IsFiniteBounded(in.height, 1.0e6) && in.height >= 0.0))
        return format("--height %g: the lift must be finite and >= 0 m", in.height);
      if (in.p1 == in.p2 && in.height == 0.0) return "--from and --to are the same point and --height is 0: no path";
      if (!in.spline && !deltaplc_st::F_ModSineValid(in.a, 0.5))
        return format("--a %g: the jerk factor must be within 0.01 .. 0.99", in.a);
      if (!in.spline && in.fixed && !deltaplc_st::F_ModSineValid(in.a, in.af))
        return format("--Af %g: the asymmetry must be within 0.01 .. 0.99", in.af);
      return "a parameter is not finite or out of range";
    case E_PlanError::PlanUnreachable:
    case E_PlanError::PlanSingular: {
      for (const std::string& m : {end_point_problem("--from", in.p1), end_point_problem("--to", in.p2)})
        if (!m.empty()) return m;
      return format("the path from --from to --to with --height %g ", in.height) +
             (e == E_PlanError::PlanSingular ? "passes a (near-)singular pose" : "leaves the workspace");
    }
    case E_PlanError::PlanInfeasible:
      if (in.spline) return "gravity alone exceeds the torque limit on the path from --from to --to (--height)";
      return "gravity and friction alone exceed the torque limit on the path from --from to --to (--height, --friction)";
    default: return "";
  }
}

// The run/fault/error preamble of both planner branches, after the planner block ran: an IEC
// runtime fault is an internal error (fault = true, reported here); otherwise the planner's answer
// with the option it comes from, and a motion shorter than one cycle of the motion task that would
// execute it refused (issue 14), not silently stretched (its peaks would not hold).
struct PlanAnswer {
  bool fault = false;
  E_PlanError error = E_PlanError::PlanOk;
  std::string message;  // empty: plan_error_text(error)
};

template <class Planner>
PlanAnswer plan_answer(const Planner& fb, const PlanInputs& in) {
  PlanAnswer r;
  std::string fault;
  if (take_st_fault(fault)) {
    std::fprintf(stderr, "deltaplc plan: internal error: IEC runtime fault in the ST code: %s\n", fault.c_str());
    r.fault = true;
    return r;
  }
  r.error = fb.Error ? fb.ErrorID : E_PlanError::PlanOk;
  if (!fb.Error && !fb.Done) r.error = E_PlanError::PlanBadInput;  // cannot happen with StepsPerCall = 0
  r.message = plan_error_message(r.error, in);
  const double cycle = motion_task_cycle_s();
  if (r.error == E_PlanError::PlanOk && fb.MotionTime < cycle) {
    r.error = E_PlanError::PlanBadInput;
    const double d = std::sqrt(std::pow(in.p2[0] - in.p1[0], 2) + std::pow(in.p2[1] - in.p1[1], 2) +
                               std::pow(in.p2[2] - in.p1[2], 2));
    r.message = format("the motion would last %.3g ms, shorter than one %.3g ms cycle of the PLC's motion task: "
                       "--from and --to are %.3g m apart with --height %g",
                       fb.MotionTime * 1e3, cycle * 1e3, d, in.height);
  }
  return r;
}

const char* answer_text(const PlanAnswer& r) {
  return r.message.empty() ? plan_error_text(r.error) : r.message.c_str();
}

// ---- the sampled optimal motion ----

struct Sample {
  double t, u;
  deltaplc_st::ST_TrajPoint tp;
  deltaplc_st::ST_DeltaDynResult dyn;
};

std::vector<Sample> sample_motion(const deltaplc_st::ST_EllipsePath& path, const deltaplc_st::ST_DeltaMass& mass,
                                  double a, double af, double t_total, double dt,
                                  const deltaplc_st::ST_SplineProfile* spline = nullptr) {
  const deltaplc_st::ST_DeltaGeometry geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
  std::vector<Sample> out;
  const int n = int(std::ceil(t_total / dt - 1e-9));
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(k * dt, t_total);
    Sample s{t, t / t_total, {}, {}};
    s.tp = spline ? deltaplc_st::F_EllipseAtTimeSpline(path, *spline, t_total, t)
                  : deltaplc_st::F_EllipseAtTime(path, deltaplc_st::E_MotionLaw::LawModifiedSine, a, af, t_total, t);
    s.dyn = deltaplc_st::F_DeltaDynTask(geo, mass, s.tp.Pos, s.tp.Vel, s.tp.Acc);
    out.push_back(s);
  }
  return out;
}

bool write_csv(const std::string& file, const std::vector<Sample>& v) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) return false;
  std::fputs("t_s,u,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,ax_m_s2,ay_m_s2,az_m_s2,q1_rad,q2_rad,q3_rad,"
             "qd1_rad_s,qd2_rad_s,qd3_rad_s,qdd1_rad_s2,qdd2_rad_s2,qdd3_rad_s2,tau1_Nm,tau2_Nm,tau3_Nm\n",
             f);
  for (const Sample& s : v) {
    std::fprintf(f, "%.6f,%.9f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", s.t, s.u, s.tp.Pos.X, s.tp.Pos.Y,
                 s.tp.Pos.Z, s.tp.Vel.X, s.tp.Vel.Y, s.tp.Vel.Z, s.tp.Acc.X, s.tp.Acc.Y, s.tp.Acc.Z);
    for (int i = 1; i <= 3; ++i) std::fprintf(f, ",%.9g", s.dyn.Theta[i]);
    for (int i = 1; i <= 3; ++i) std::fprintf(f, ",%.9g", s.dyn.Qd[i]);
    for (int i = 1; i <= 3; ++i) std::fprintf(f, ",%.9g", s.dyn.Qdd[i]);
    for (int i = 1; i <= 3; ++i) std::fprintf(f, ",%.9g", s.dyn.Total[i]);
    std::fputc('\n', f);
  }
  return std::fclose(f) == 0;
}

// fig. 3-11: the three torques against the +-limit, and their rates (central differences of the
// 1 ms samples), drawn by tools/plot/deltaplc_plot.py from a CSV and a figure spec in a temporary folder.
std::string write_torque_png(const std::string& file, const std::vector<Sample>& v, double limit, double rate_limit,
                             const std::string& title) {
  char tmpl[] = "/tmp/deltaplc-plan-XXXXXX";
  if (!mkdtemp(tmpl)) return "cannot create a temporary folder";
  const std::string dir = tmpl;
  std::string err;
  {
    std::FILE* f = std::fopen((dir + "/motion.csv").c_str(), "w");
    if (!f) return "cannot write " + dir + "/motion.csv";
    std::fputs("t_s,tau1,tau2,tau3,rate1,rate2,rate3\n", f);
    for (std::size_t k = 0; k < v.size(); ++k) {
      std::fprintf(f, "%.6f", v[k].t);
      for (int i = 1; i <= 3; ++i) std::fprintf(f, ",%.9g", v[k].dyn.Total[i]);
      const std::size_t lo = k > 0 ? k - 1 : k, hi = k + 1 < v.size() ? k + 1 : k;
      for (int i = 1; i <= 3; ++i)
        std::fprintf(f, ",%.9g", hi > lo ? (v[hi].dyn.Total[i] - v[lo].dyn.Total[i]) / (v[hi].t - v[lo].t) : 0.0);
      std::fputc('\n', f);
    }
    std::fclose(f);
  }
  JsonObject torque, rate;
  std::string series_t, series_r;
  for (int i = 1; i <= 3; ++i) {
    JsonObject a, b;
    a.add("column", "tau" + std::to_string(i)).add("label", "joint " + std::to_string(i));
    b.add("column", "rate" + std::to_string(i)).add("label", "joint " + std::to_string(i));
    series_t += (i > 1 ? "," : "") + a.str();
    series_r += (i > 1 ? "," : "") + b.str();
  }
  JsonObject lim_hi, lim_lo, rate_hi, rate_lo;
  lim_hi.add("y", limit).add("label", "limit");
  lim_lo.add("y", -limit);
  torque.add("ylabel", "torque (N·m)").add_raw("series", "[" + series_t + "]")
      .add_raw("hlines", "[" + lim_hi.str() + "," + lim_lo.str() + "]");
  std::string rate_lines = "[]";
  if (rate_limit > 0) {
    rate_hi.add("y", rate_limit).add("label", "torque-rate bound");
    rate_lo.add("y", -rate_limit);
    rate_lines = "[" + rate_hi.str() + "," + rate_lo.str() + "]";
  }
  rate.add("ylabel", "torque rate (N·m/s)").add_raw("series", "[" + series_r + "]").add_raw("hlines", rate_lines);
  JsonObject spec;
  spec.add("out", std::filesystem::absolute(file).string()).add("csv", "motion.csv").add("title", title)
      .add("x", "t_s").add("xlabel", "time (s)").add_raw("panels", "[" + torque.str() + "," + rate.str() + "]");
  {
    std::FILE* f = std::fopen((dir + "/spec.json").c_str(), "w");
    if (!f) return "cannot write " + dir + "/spec.json";
    std::fprintf(f, "%s\n", spec.str().c_str());
    std::fclose(f);
  }
  err = plot::run_plot({"figure", dir + "/spec.json"});
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return err;
}

bool write_coef(const std::string& file, const deltaplc_st::ST_EllipsePath& path, const deltaplc_st::ST_DeltaMass& mass,
                int samples, const deltaplc_st::ST_PlanLimits& lim, E_PlanError& error) {
  const deltaplc_st::ST_DeltaGeometry geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
  deltaplc_st::ST_DeltaMass coulomb = mass, viscous = mass;  // friction parts of F_DeltaJointFriction
  coulomb.ViscousFriction = 0.0;
  viscous.CoulombFriction = 0.0;
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "# tau_max_Nm=%.17g qd_max_rad_s=%.17g qdd_max_rad_s2=%.17g\n", lim.TorqueMax, lim.VelMax,
               lim.AccMax);
  std::fputs("s,q1,q2,q3,dq1,dq2,dq3,ddq1,ddq2,ddq3,Ms1,Ms2,Ms3,Cs1,Cs2,Cs3,Ns1,Ns2,Ns3,Ds1,Ds2,Ds3\n", f);
  for (int k = 0; k <= samples; ++k) {
    const double s = double(k) / samples;
    const deltaplc_st::ST_PlanPathCoef c = deltaplc_st::F_PlanPathCoefAt(geo, mass, path, s);
    if (c.Error != E_PlanError::PlanOk) {
      error = c.Error;
      std::fclose(f);
      return true;
    }
    std::fprintf(f, "%.17g", s);
    for (int i = 1; i <= 3; ++i) std::fprintf(f, ",%.17g", c.Q[i]);
    for (int i = 1; i <= 3; ++i) std::fprintf(f, ",%.17g", c.Q1[i]);
    for (int i = 1; i <= 3; ++i) std::fprintf(f, ",%.17g", c.Q2[i]);
    for (int i = 1; i <= 3; ++i) std::fprintf(f, ",%.17g", c.Ms[i]);
    for (int i = 1; i <= 3; ++i) std::fprintf(f, ",%.17g", c.Cs[i]);
    for (int i = 1; i <= 3; ++i)  // eq. 3-55: gravity + Fc·sgn(q') (sgn smoothed as in st_lib)
      std::fprintf(f, ",%.17g", c.Ns[i] + deltaplc_st::F_DeltaJointFriction(coulomb, c.Q1[i]));
    for (int i = 1; i <= 3; ++i) std::fprintf(f, ",%.17g", deltaplc_st::F_DeltaJointFriction(viscous, c.Q1[i]));
    std::fputc('\n', f);
  }
  return std::fclose(f) == 0;
}

// --profile spline: FB_SplineTimeScaling, its peaks, and T against the TOPP-RA bound of the same path
// (frictionless model, the planner's limits).
int plan_spline(const ArgList& args, const Triple& p1, const Triple& p2, double height, double rate, bool json,
                int samples) {
  static deltaplc_st::FB_SplineTimeScaling fb;  // large tables: not on the stack
  fb.Execute = true;
  fb.P1 = to_vec(p1);
  fb.P2 = to_vec(p2);
  fb.Height = height;
  fb.Geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
  fb.Mass = deltaplc_st::F_DeltaMassRobot(9.81);
  fb.Limits = deltaplc_st::F_PlanLimitsSpline(1.5);
  fb.TorqueRateMax = rate;
  fb.StepsPerCall = 0;
  fb.body();
  const PlanInputs inputs{p1, p2, height, 0.0, 0.0, false, true};
  PlanAnswer answer = plan_answer(fb, inputs);
  if (answer.fault) return kExitInternal;
  deltaplc_st::ST_DeltaMass mass = deltaplc_st::F_DeltaMassRobot(9.81);
  mass.ViscousFriction = 0.0;
  mass.CoulombFriction = 0.0;
  const deltaplc_st::ST_EllipsePath path = deltaplc_st::F_EllipsePathMake(fb.P1, fb.P2, height);
  const deltaplc_st::ST_PlanLimits lim = fb.Limits;
  const deltaplc_st::ST_SplineProfile prof = fb.Profile;

  if (args.option("--export-coef") && path.Error == E_PlanError::PlanOk) {
    E_PlanError coef_error = E_PlanError::PlanOk;
    if (!write_coef(*args.option("--export-coef"), path, mass, samples, lim, coef_error))
      throw UsageError("plan: cannot write " + *args.option("--export-coef"));
    if (answer.error == E_PlanError::PlanOk && coef_error != E_PlanError::PlanOk)
      answer = {false, coef_error, plan_error_message(coef_error, inputs)};
  }
  if (answer.error != E_PlanError::PlanOk) {
    if (json) {
      JsonObject o;
      o.add("command", "plan").add("ok", false).add("error", plan_error_name(answer.error)).add("profile", "spline");
      o.add("from_m", p1).add("to_m", p2).add("height_m", height).add("message", answer_text(answer));
      std::printf("%s\n", o.str().c_str());
    } else {
      std::fprintf(stderr, "deltaplc plan: %s: %s\n", plan_error_name(answer.error).c_str(), answer_text(answer));
    }
    return kExitResult;
  }
  if (args.option("--csv") || args.option("--png")) {
    const std::vector<Sample> motion = sample_motion(path, mass, 0.0, 0.0, fb.MotionTime, 0.001, &prof);
    if (args.option("--csv") && !write_csv(*args.option("--csv"), motion))
      throw UsageError("plan: cannot write " + *args.option("--csv"));
    if (args.option("--png")) {
      const std::string e = write_torque_png(*args.option("--png"), motion, lim.TorqueMax, rate,
                                             "B-spline time scaling (torque-rate limited): joint torques and rates");
      if (!e.empty()) {
        std::fprintf(stderr, "deltaplc plan: cannot draw %s: %s\n", args.option("--png")->c_str(), e.c_str());
        return kExitInternal;
      }
    }
  }
  // the TOPP-RA bound on the same path, model and limits (torque, speed, acceleration; no torque rate)
  double bound = 0.0;
  std::string bound_error = "skipped (--no-bound)";
  if (!args.flag("--no-bound")) {
    char tmpl[] = "/tmp/deltaplc-bound-XXXXXX";
    if (!mkdtemp(tmpl)) {
      bound_error = "cannot create a temporary folder";
    } else {
      const std::string coef = std::string(tmpl) + "/coef.csv";
      E_PlanError coef_error = E_PlanError::PlanOk;
      std::string out;
      if (!write_coef(coef, path, mass, 1000, lim, coef_error) || coef_error != E_PlanError::PlanOk) {
        bound_error = "cannot write the path coefficients";
      } else {
        bound_error = plot::run_python(plot::tools_script("deltaplc/toppra_bound.py"), {coef}, &out);
        const std::size_t at = out.find("\"T_bound\":");
        if (bound_error.empty() && at != std::string::npos) bound = std::strtod(out.c_str() + at + 10, nullptr);
        if (bound_error.empty() && !(bound > 0.0)) bound_error = "toppra_bound.py gave no bound";
      }
      std::error_code ec;
      std::filesystem::remove_all(tmpl, ec);
    }
  }
  const bool have_bound = bound > 0.0 && bound_error.empty();
  const Triple peak = from_joint(fb.PeakTorque), peak_rate = from_joint(fb.PeakTorqueRate);
  if (json) {
    JsonObject o;
    o.add("command", "plan").add("ok", true).add("error", "Ok").add("profile", "spline");
    o.add("from_m", p1).add("to_m", p2).add("height_m", height).add("friction", false);
    o.add("T", fb.MotionTime).add("peak_torque", peak).add("peak_torque_rate", peak_rate);
    o.add("torque_limit_Nm", lim.TorqueMax).add("torque_rate_limit_Nm_s", rate).add("evaluations", double(fb.Evaluations));
    if (have_bound) {
      o.add("T_bound", bound).add("ratio_to_bound", fb.MotionTime / bound);
    } else {
      o.add_raw("T_bound", "null").add_raw("ratio_to_bound", "null").add("bound_message", bound_error);
    }
    std::string c = "[";
    char b[40];
    for (int k = 0; k < 32; ++k) {
      std::snprintf(b, sizeof b, "%s%.17g", k ? "," : "", prof.Coef[k]);
      c += b;
    }
    o.add_raw("coefficients", c + "]");
    std::printf("%s\n", o.str().c_str());
  } else {
    std::printf("torque-rate limited time scaling (ST FB_SplineTimeScaling, ellipse + quintic B-spline, "
                "without friction)\n");
    std::printf("  from %s m to %s m, height %.4f m\n", text_triple(p1, 4).c_str(), text_triple(p2, 4).c_str(), height);
    std::printf("  T  = %.4f s\n", fb.MotionTime);
    std::printf("  peak |tau|     %s N·m (limit %.3f)\n", text_triple(peak, 3).c_str(), lim.TorqueMax);
    std::printf("  peak |dtau/dt| %s N·m/s (limit %.1f)\n", text_triple(peak_rate, 1).c_str(), rate);
    if (have_bound)
      std::printf("  TOPP-RA bound %.4f s: T / bound = %.4f\n", bound, fb.MotionTime / bound);
    else
      std::printf("  TOPP-RA bound: not computed (%s)\n", bound_error.c_str());
    std::printf("  %d shape evaluations\n", fb.Evaluations);
  }
  return kExitOk;
}

int plan_run(const std::vector<std::string>& argv) {
  if (wants_help(argv)) {
    plan_help(stdout);
    return kExitOk;
  }
  const ArgList args(argv, {"--json", "--friction", "--no-bound"},
                     {"--from", "--to", "--height", "--a", "--Af", "--csv", "--png", "--export-coef", "--samples",
                      "--profile", "--torque-rate"});
  if (!args.positional().empty()) throw UsageError("plan: unexpected argument '" + args.positional()[0] + "'");
  if (!args.option("--from") || !args.option("--to") || !args.option("--height"))
    throw UsageError("plan: --from, --to and --height are required");
  const Triple p1 = parse_triple(*args.option("--from"), "plan: --from X,Y,Z (m)");
  const Triple p2 = parse_triple(*args.option("--to"), "plan: --to X,Y,Z (m)");
  const double height = parse_number(*args.option("--height"), "plan: --height (m)");
  const double a = args.option("--a") ? parse_number(*args.option("--a"), "plan: --a") : 0.125;
  const bool fixed = args.option("--Af").has_value();
  const double af_in = fixed ? parse_number(*args.option("--Af"), "plan: --Af") : 0.5;
  const bool friction = args.flag("--friction");
  const bool json = args.flag("--json");
  int samples = 1000;
  if (args.option("--samples")) {
    const double n = parse_number(*args.option("--samples"), "plan: --samples");
    if (!(n >= 10 && n <= 100000 && n == std::floor(n))) throw UsageError("plan: --samples must be an integer in [10, 100000]");
    samples = int(n);
  }

  const std::string profile = args.option("--profile") ? *args.option("--profile") : "modsine";
  if (profile != "modsine" && profile != "spline")
    throw UsageError("plan: --profile must be modsine or spline, not '" + profile + "'");
  if (profile == "spline") {
    if (friction) throw UsageError("plan: --profile spline plans without friction (drop --friction)");
    if (args.option("--a") || fixed) throw UsageError("plan: --a and --Af belong to --profile modsine");
    double rate = 2000.0;
    if (args.option("--torque-rate")) {
      rate = parse_number(*args.option("--torque-rate"), "plan: --torque-rate (N·m/s)");
      if (!(rate > 0.0 && rate <= 1e7)) throw UsageError("plan: --torque-rate must be in (0, 1e7] N·m/s");
    }
    return plan_spline(args, p1, p2, height, rate, json, samples);
  }
  if (args.option("--torque-rate") || args.flag("--no-bound"))
    throw UsageError("plan: --torque-rate and --no-bound belong to --profile spline");

  static deltaplc_st::FB_TimeOptimalPickPlace fb;  // large tables: not on the stack
  fb.Execute = true;
  fb.P1 = to_vec(p1);
  fb.P2 = to_vec(p2);
  fb.Height = height;
  fb.A = a;
  fb.FixedAf = fixed;
  fb.Af = af_in;
  fb.UseFriction = friction;
  fb.Geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
  fb.Mass = deltaplc_st::F_DeltaMassRobot(9.81);
  fb.Limits = deltaplc_st::F_PlanLimitsThesis(1.0e-3);
  fb.StepsPerCall = 0;
  fb.body();

  const PlanInputs inputs{p1, p2, height, a, af_in, fixed, false};
  const PlanAnswer answer = plan_answer(fb, inputs);
  if (answer.fault) return kExitInternal;
  E_PlanError error = answer.error;
  std::string message = answer.message;

  deltaplc_st::ST_DeltaMass mass = deltaplc_st::F_DeltaMassRobot(9.81);
  if (!friction) mass.ViscousFriction = 0.0, mass.CoulombFriction = 0.0;
  const deltaplc_st::ST_EllipsePath path = deltaplc_st::F_EllipsePathMake(fb.P1, fb.P2, height);
  const deltaplc_st::ST_PlanLimits lim = deltaplc_st::F_PlanLimitsThesis(1.0e-3);

  if (args.option("--export-coef") && path.Error == E_PlanError::PlanOk) {
    E_PlanError coef_error = E_PlanError::PlanOk;
    if (!write_coef(*args.option("--export-coef"), path, mass, samples, lim, coef_error))
      throw UsageError("plan: cannot write " + *args.option("--export-coef"));
    if (error == E_PlanError::PlanOk && coef_error != E_PlanError::PlanOk) {
      error = coef_error;
      message = plan_error_message(error, inputs);
    }
  }

  std::vector<Sample> motion;
  if (error == E_PlanError::PlanOk && (args.option("--csv") || args.option("--png"))) {
    motion = sample_motion(path, mass, a, fb.OptimalAf, fb.MotionTime, 0.001);
    if (args.option("--csv") && !write_csv(*args.option("--csv"), motion))
      throw UsageError("plan: cannot write " + *args.option("--csv"));
    if (args.option("--png")) {
      const std::string e = write_torque_png(*args.option("--png"), motion, lim.TorqueMax, 0.0,
                                             "time-optimal modified sine: joint torques against the limit");
      if (!e.empty()) {
        std::fprintf(stderr, "deltaplc plan: cannot draw %s: %s\n", args.option("--png")->c_str(), e.c_str());
        return kExitInternal;
      }
    }
  }

  const Triple peak = from_joint(fb.PeakTorque);
  if (json) {
    JsonObject o;
    o.add("command", "plan").add("ok", error == E_PlanError::PlanOk).add("error", plan_error_name(error));
    o.add("from_m", p1).add("to_m", p2).add("height_m", height).add("friction", friction).add("fixed_Af", fixed);
    if (error == E_PlanError::PlanOk) {
      o.add("a", a)
          .add("Af", fb.OptimalAf)
          .add("T", fb.MotionTime)
          .add("peak_torque", peak)
          .add("binding_constraint", binding_name(fb.Binding))
          .add("binding_axis", double(fb.BindingAxis))
          .add("binding_u", fb.BindingU)
          .add("T_rise", fb.TimeRise)
          .add("T_fall", fb.TimeFall)
          .add("evaluations", double(fb.Evaluations))
          .add("torque_limit_Nm", lim.TorqueMax)
          .add("margin", lim.Margin);
    } else {
      o.add("message", message.empty() ? plan_error_text(error) : message.c_str());
    }
    std::printf("%s\n", o.str().c_str());
  } else if (error == E_PlanError::PlanOk) {
    std::printf("time-optimal pick and place (ST FB_TimeOptimalPickPlace, ellipse + modified sine, %s)\n",
                friction ? "with friction Kv = 2.3, Fc = 1.3" : "without friction");
    std::printf("  from %s m to %s m, height %.4f m\n", text_triple(p1, 4).c_str(), text_triple(p2, 4).c_str(), height);
    std::printf("  a  = %.4f\n  Af = %.4f%s\n  T  = %.4f s\n", a, fb.OptimalAf, fixed ? " (fixed)" : "", fb.MotionTime);
    std::printf("  peak torque %s N·m (limit %.3f, margin %.1e at the samples)\n", text_triple(peak, 3).c_str(),
                lim.TorqueMax, lim.Margin);
    std::printf("  binding: %s, joint %d at u = %.4f (%d evaluations)\n", binding_name(fb.Binding), fb.BindingAxis,
                fb.BindingU, fb.Evaluations);
  } else {
    std::fprintf(stderr, "deltaplc plan: %s: %s\n", plan_error_name(error).c_str(),
                 message.empty() ? plan_error_text(error) : message.c_str());
  }
  return error == E_PlanError::PlanOk ? kExitOk : kExitResult;
}

}  // namespace

extern const Command kPlanCommand;
const Command kPlanCommand = {"plan", "time-optimal pick-and-place plan (ST FB_TimeOptimalPickPlace)", plan_run,
                              plan_help};

}  // namespace deltaplc::cli
