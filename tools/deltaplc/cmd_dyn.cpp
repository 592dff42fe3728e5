// `deltaplc dyn` — inverse dynamics of the thesis robot, computed by the compiled ST
// (F_DeltaDynJoint / F_DeltaDynTask, the non-simplified model of eq. 3-30 / 3-37, or
// F_DeltaDynSimpJoint / F_DeltaDynSimpTask, the simplified one, of st_lib/dynamics).
#include <cstdio>

#include "args.hpp"
#include "command.hpp"
#include "output.hpp"
#include "st_bridge.hpp"

namespace deltaplc::cli {

namespace {

using deltaplc_st::E_KinError;

void dyn_help(std::FILE* out) {
  std::fputs(
      "usage: deltaplc dyn --q T1,T2,T3 [--qd W1,W2,W3] [--qdd A1,A2,A3] [options]\n"
      "       deltaplc dyn --x X,Y,Z [--xd VX,VY,VZ] [--xdd AX,AY,AZ] [options]\n"
      "\n"
      "Inverse dynamics of the thesis Delta robot: the joint torques (N·m, output side of the 16:1\n"
      "reducers) for a motion, computed by the compiled Structured Text library st_lib.\n"
      "  --q, --qd, --qdd     joint angles (rad), velocities (rad/s), accelerations (rad/s²):\n"
      "                       joint-space form eq. 3-30 (F_DeltaDynJoint)\n"
      "  --x, --xd, --xdd     platform position (m), velocity (m/s), acceleration (m/s²):\n"
      "                       task-space form eq. 3-37 (F_DeltaDynTask)\n"
      "                       (velocities and accelerations default to zero: static torques)\n"
      "  --params SET         robot (default; tables 3-2, 5-1), sim-controller or sim-plant\n"
      "                       (table 3-1)\n"
      "  --friction           add joint friction Kv·q̇ + Fc·sgn_eps(q̇) of the set (robot: Kv = 2.3,\n"
      "                       Fc = 1.3, eps = 0.01 rad/s; the sim sets have none)\n"
      "  --simplified         the simplified model (1/3 of each passive arm on the platform, 2/3 on\n"
      "                       the elbow; F_DeltaDynSimpJoint / F_DeltaDynSimpTask)\n"
      "  --json               one JSON object: inputs, tau_Nm and its parts (inertial, bias, gravity,\n"
      "                       friction), the motion in both spaces, the mass matrix and the pose's\n"
      "                       singularity measures (parallel_measure, serial_measure)\n"
      "A near-singular pose (a measure of F_DeltaJacobian below the threshold at which st_lib's\n"
      "FB_ComputedTorque refuses) is answered Singular: the torques there have no useful meaning.\n"
      "\n"
      "exit status: 0 ok, 1 the ST library answered an E_KinError (below), 2 malformed command line,\n"
      "             4 stdout could not be written\n"
      "example: deltaplc dyn --q 0.3,0.3,0.3 --qd 1,0,-1 --qdd 50,0,0 --friction\n",
      out);
  std::fprintf(out, "E_KinError: %s\n", enum_list(deltaplc_st::stc_enum_E_KinError, 0, kin_error_name).c_str());
}

std::string param_note(const deltaplc_st::ST_DeltaMass& m, bool friction) {
  if (!friction) return "friction off";
  if (m.ViscousFriction == 0.0 && m.CoulombFriction == 0.0) return "friction on (this set has none)";
  return format("friction Kv = %g N·m·s/rad, Fc = %g N·m, eps = %g rad/s", m.ViscousFriction,
                m.CoulombFriction, m.FrictionEps);
}

// Near a singular pose the inverse dynamics has no useful answer (1e6 rad/s, 1e20 N·m at the
// workspace boundary): the pose's singularity measures (ST F_DeltaJacobian) below the thresholds at
// which st_lib's computed-torque controller refuses turn the answer into Singular, as kin and the
// planner report such poses.
void check_near_singular(const deltaplc_st::ST_DeltaGeometry& geo, const deltaplc_st::ST_DeltaDynResult& r, Outcome& o) {
  const deltaplc_st::ST_DeltaJacobian jac = deltaplc_st::F_DeltaJacobian(geo, r.Theta, r.Pos);
  const NearSingularLimits lim = near_singular_limits();
  o.diagnostics.add("parallel_measure", jac.ParallelMeasure).add("serial_measure", jac.SerialMeasure);
  if (jac.Error != E_KinError::KinOk) {
    o.error = jac.Error;
  } else if (!(jac.ParallelMeasure >= lim.parallel) || !(jac.SerialMeasure >= lim.serial)) {
    o.error = E_KinError::KinSingular;
    o.message = format("near-singular pose: singularity measures parallel %.3g, serial %.3g; st_lib's controller "
                       "(FB_ComputedTorque) refuses below %g / %g",
                       jac.ParallelMeasure, jac.SerialMeasure, lim.parallel, lim.serial);
  }
}

int dyn_run(const std::vector<std::string>& argv) {
  if (wants_help(argv)) {
    dyn_help(stdout);
    return kExitOk;
  }
  const ArgList args(argv, {"--json", "--friction", "--simplified"},
                     {"--q", "--qd", "--qdd", "--x", "--xd", "--xdd", "--params"});
  if (!args.positional().empty())
    throw UsageError("dyn: unexpected argument '" + args.positional()[0] +
                     "' (the motion is given with --q/--qd/--qdd or --x/--xd/--xdd)");
  const bool joint = args.option("--q").has_value();
  const bool task = args.option("--x").has_value();
  if (joint == task) throw UsageError("dyn: give exactly one of --q (joint space) or --x (task space)");
  if (joint && (args.option("--xd") || args.option("--xdd")))
    throw UsageError("dyn: --xd/--xdd go with --x, not with --q");
  if (task && (args.option("--qd") || args.option("--qdd")))
    throw UsageError("dyn: --qd/--qdd go with --q, not with --x");

  const std::string set = args.option("--params").value_or("robot");
  std::optional<deltaplc_st::ST_DeltaMass> mass = mass_params(set);
  if (!mass) throw UsageError("dyn: --params must be one of " + std::string(kParamSetNames) + ", not '" + set + "'");
  const bool friction = args.flag("--friction");
  const bool simplified = args.flag("--simplified");
  if (!friction) {  // parameter selection only: the ST adds Kv·q̇ + Fc·sgn(q̇) with zero coefficients
    mass->ViscousFriction = 0.0;
    mass->CoulombFriction = 0.0;
  }

  auto triple_or_zero = [&](const char* name, const char* what) {
    const auto v = args.option(name);
    return v ? parse_triple(*v, std::string("dyn: ") + name + " " + what) : Triple{0.0, 0.0, 0.0};
  };

  const deltaplc_st::ST_DeltaGeometry geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
  deltaplc_st::ST_DeltaDynResult r;
  Outcome o;
  o.command = "dyn";
  o.inputs.add("model", simplified ? "simplified" : "full")
      .add("space", joint ? "joint" : "task")
      .add("params", set)
      .add("friction", friction)
      .add("Kv_Nms_per_rad", mass->ViscousFriction)
      .add("Fc_Nm", mass->CoulombFriction);
  if (joint) {
    const Triple q = parse_triple(*args.option("--q"), "dyn: --q T1,T2,T3 (rad)");
    const Triple qd = triple_or_zero("--qd", "(rad/s)");
    const Triple qdd = triple_or_zero("--qdd", "(rad/s²)");
    o.inputs.add("theta_rad", q).add("qd_rad_s", qd).add("qdd_rad_s2", qdd);
    o.context = "angles " + text_triple(q, 6) + " rad";
    r = simplified ? deltaplc_st::F_DeltaDynSimpJoint(geo, *mass, to_joint(q), to_joint(qd), to_joint(qdd))
                   : deltaplc_st::F_DeltaDynJoint(geo, *mass, to_joint(q), to_joint(qd), to_joint(qdd));
  } else {
    const Triple x = parse_triple(*args.option("--x"), "dyn: --x X,Y,Z (m)");
    const Triple xd = triple_or_zero("--xd", "(m/s)");
    const Triple xdd = triple_or_zero("--xdd", "(m/s²)");
    o.inputs.add("position_m", x).add("velocity_m_s", xd).add("acceleration_m_s2", xdd);
    o.context = "position " + text_triple(x, 6) + " m";
    r = simplified ? deltaplc_st::F_DeltaDynSimpTask(geo, *mass, to_vec(x), to_vec(xd), to_vec(xdd))
                   : deltaplc_st::F_DeltaDynTask(geo, *mass, to_vec(x), to_vec(xd), to_vec(xdd));
  }
  o.error = r.Error;
  if (r.Error == E_KinError::KinOk) check_near_singular(geo, r, o);

  const Triple tau = from_joint(r.Total), inertial = from_joint(r.Inertial), bias = from_joint(r.Bias),
               gravity = from_joint(r.Gravity), fric = from_joint(r.Friction);
  const Triple theta = from_joint(r.Theta), qd = from_joint(r.Qd), qdd = from_joint(r.Qdd);
  const Triple pos = from_vec(r.Pos), vel = from_vec(r.Vel), acc = from_vec(r.Acc);
  if (joint)
    o.results.add("position_m", pos).add("velocity_m_s", vel).add("acceleration_m_s2", acc);
  else
    o.results.add("theta_rad", theta).add("qd_rad_s", qd).add("qdd_rad_s2", qdd);
  o.results.add("tau_Nm", tau)
      .add("inertial_Nm", inertial)
      .add("bias_Nm", bias)
      .add("gravity_Nm", gravity)
      .add("friction_Nm", fric)
      .add(joint ? "mass_matrix_kgm2" : "task_mass_matrix_kgm", from_mat(r.Mass));

  o.text = std::string("inverse dynamics (ST ") +
           (joint ? (simplified ? "F_DeltaDynSimpJoint" : "F_DeltaDynJoint")
                  : (simplified ? "F_DeltaDynSimpTask" : "F_DeltaDynTask")) +
           ", " + (simplified ? "simplified" : "full") + " model, " + (joint ? "joint" : "task") +
           " space, params " + set + ", " + param_note(*mass, friction) + ")\n";
  o.text += "  angles        θ = " + text_triple(theta, 6) + " rad\n";
  o.text += "  velocities    q̇ = " + text_triple(qd, 6) + " rad/s\n";
  o.text += "  accelerations q̈ = " + text_triple(qdd, 6) + " rad/s²\n";
  o.text += "  position      X = " + text_triple(pos, 6) + " m\n";
  o.text += "  velocity      Ẋ = " + text_triple(vel, 6) + " m/s\n";
  o.text += "  acceleration  Ẍ = " + text_triple(acc, 6) + " m/s²\n";
  o.text += "  torque        τ = " + text_triple(tau, 4) + " N·m\n";
  o.text += "    inertial      " + text_triple(inertial, 4) + "\n";
  o.text += "    bias          " + text_triple(bias, 4) + "\n";
  o.text += "    gravity       " + text_triple(gravity, 4) + "\n";
  o.text += "    friction      " + text_triple(fric, 4) + "\n";
  return emit(o, args.flag("--json"));
}

}  // namespace

extern const Command kDynCommand;
const Command kDynCommand = {"dyn", "inverse dynamics, full or simplified model (ST F_DeltaDynJoint, F_DeltaDynTask, ...)",
                             dyn_run, dyn_help};

}  // namespace deltaplc::cli
