// `deltaplc plan` — time-optimal pick-and-place motion on the elliptical path (thesis section
// 3.4.2), computed by the compiled ST: FB_TimeOptimalPickPlace of st_lib/planning searches Af and T;
// the CSV and the torque plot sample the optimal motion with F_EllipseAtTime and evaluate the full
// task-space dynamics F_DeltaDynTask at every sample; --export-coef writes the path coefficients of
// eq. 3-52..3-55 (F_PlanPathCoefAt, F_DeltaJointFriction) for tools that check the plan
// (tests/planning/test_toppra.py). The PNG comes from deltaplc_plot (tools/plot).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "args.hpp"
#include "deltaplc/plot/png_plot.hpp"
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
      "  --a A              jerk factor of the modified sine (default 0.125)\n"
      "  --Af AF            fix the asymmetry and find T only\n"
      "  --friction         model with the joint friction Kv = 2.3, Fc = 1.3 (table 3-2)\n"
      "  --csv FILE         the optimal motion sampled every 1 ms: t, u, X, Xd, Xdd, q, qd, qdd and\n"
      "                     tau (full dynamics, F_DeltaDynTask)\n"
      "  --png FILE         the three motor torques over the motion against the limit (fig. 3-11)\n"
      "  --export-coef FILE the path coefficients of eq. 3-52..3-55 on --samples equal steps of s\n"
      "                     (default 1000): s, q, q', q'', Ms, Cs, Ns (gravity + Fc·sgn(q')),\n"
      "                     Ds (Kv·q', the viscous term per unit sd)\n"
      "  --json             one JSON object: a, Af, T, peak_torque, binding_constraint, ...\n"
      "\n"
      "A plan shorter than one cycle of the PLC's motion task is refused (BadInput): the motion\n"
      "could not be executed; error messages name the parameter that is wrong.\n"
      "exit status: 0 ok, 1 the planner answered an E_PlanError (below), 2 malformed command line,\n"
      "             3 internal error, 4 stdout could not be written\n"
      "example: deltaplc plan --from 0.2,0.2,0.75 --to -0.2,-0.2,0.75 --height 0.025 --friction\n",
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
      if (!deltaplc_st::F_ModSineValid(in.a, 0.5)) return format("--a %g: the jerk factor must be within 0.01 .. 0.99", in.a);
      if (in.fixed && !deltaplc_st::F_ModSineValid(in.a, in.af))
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
      return "gravity and friction alone exceed the torque limit on the path from --from to --to (--height, --friction)";
    default: return "";
  }
}

// ---- the sampled optimal motion ----

struct Sample {
  double t, u;
  deltaplc_st::ST_TrajPoint tp;
  deltaplc_st::ST_DeltaDynResult dyn;
};

std::vector<Sample> sample_motion(const deltaplc_st::ST_EllipsePath& path, const deltaplc_st::ST_DeltaMass& mass,
                                  double a, double af, double t_total, double dt) {
  const deltaplc_st::ST_DeltaGeometry geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
  std::vector<Sample> out;
  const int n = int(std::ceil(t_total / dt - 1e-9));
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(k * dt, t_total);
    Sample s{t, t / t_total, {}, {}};
    s.tp = deltaplc_st::F_EllipseAtTime(path, deltaplc_st::E_MotionLaw::LawModifiedSine, a, af, t_total, t);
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

// fig. 3-11: the three torques against the +-limit (dashed)
bool write_torque_png(const std::string& file, const std::vector<Sample>& v, double limit) {
  plot::Axes ax;
  ax.title = "time-optimal motion: joint torques (N*m) against the limit";
  ax.ylabel = "torque (N*m)";
  ax.xlabel = "time (s)";
  const double y_max = std::ceil(limit * 1.15 / 10.0) * 10.0;
  ax.ymin = -y_max;
  ax.ymax = y_max;
  for (int i = 1; i <= 3; ++i) {
    plot::Series s;
    s.name = "joint " + std::to_string(i);
    s.color = plot::kPalette[std::size_t(i - 1)];
    for (const Sample& p : v) s.x.push_back(p.t), s.y.push_back(p.dyn.Total[i]);
    ax.series.push_back(std::move(s));
  }
  for (double sgn : {1.0, -1.0}) {
    plot::Series s;
    s.name = sgn > 0 ? "limit" : "";
    s.color = plot::kRed;
    s.dashed = true;
    for (int k = 0; k <= 120; ++k) s.x.push_back(v.back().t * k / 120.0), s.y.push_back(sgn * limit);
    ax.series.push_back(std::move(s));
  }
  return plot::write_figure(file, {ax}, 900, 500);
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

int plan_run(const std::vector<std::string>& argv) {
  if (wants_help(argv)) {
    plan_help(stdout);
    return kExitOk;
  }
  const ArgList args(argv, {"--json", "--friction"},
                     {"--from", "--to", "--height", "--a", "--Af", "--csv", "--png", "--export-coef", "--samples"});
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

  std::string fault;
  if (take_st_fault(fault)) {
    std::fprintf(stderr, "deltaplc plan: internal error: IEC runtime fault in the ST code: %s\n", fault.c_str());
    return kExitInternal;
  }
  E_PlanError error = fb.Error ? fb.ErrorID : E_PlanError::PlanOk;
  if (!fb.Error && !fb.Done) error = E_PlanError::PlanBadInput;  // cannot happen with StepsPerCall = 0
  const PlanInputs inputs{p1, p2, height, a, af_in, fixed};
  std::string message = plan_error_message(error, inputs);
  // A motion must last at least one cycle of the motion task that executes it (issue 14): a
  // shorter plan is refused, not silently stretched (its Af and peak torques would not hold).
  const double cycle = motion_task_cycle_s();
  if (error == E_PlanError::PlanOk && fb.MotionTime < cycle) {
    error = E_PlanError::PlanBadInput;
    const double d = std::sqrt(std::pow(p2[0] - p1[0], 2) + std::pow(p2[1] - p1[1], 2) + std::pow(p2[2] - p1[2], 2));
    message = format("the motion would last %.3g ms, shorter than one %.3g ms cycle of the PLC's motion task: "
                     "--from and --to are %.3g m apart with --height %g",
                     fb.MotionTime * 1e3, cycle * 1e3, d, height);
  }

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
    if (args.option("--png") && !write_torque_png(*args.option("--png"), motion, lim.TorqueMax))
      throw UsageError("plan: cannot write " + *args.option("--png"));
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
