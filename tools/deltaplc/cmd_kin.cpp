// `deltaplc kin ik|fk|jacobian` — kinematics of the thesis robot, computed by the compiled ST
// (F_DeltaIk, F_DeltaFk, F_DeltaJacobian of st_lib/kinematics).
#include <cstdio>

#include "args.hpp"
#include "command.hpp"
#include "output.hpp"
#include "st_bridge.hpp"

namespace deltaplc::cli {

namespace {

using deltaplc_st::E_KinError;

void kin_help(std::FILE* out) {
  std::fputs(
      "usage: deltaplc kin ik X,Y,Z [--json]\n"
      "       deltaplc kin fk T1,T2,T3 [--json]\n"
      "       deltaplc kin jacobian X,Y,Z [--json]\n"
      "\n"
      "Kinematics of the thesis Delta robot (R = 0.200, a = 0.347, b = 0.806, r = 0.050 m), computed\n"
      "by the compiled Structured Text library st_lib (F_DeltaIk, F_DeltaFk, F_DeltaJacobian).\n"
      "Base frame at the fixed-platform centre, z pointing DOWN (the origin pose is 0,0,0.700).\n"
      "Angles in rad, measured from the horizontal, positive downward; positions in m.\n"
      "\n"
      "  ik X,Y,Z        platform centre -> actuated angles (elbow-out root)\n"
      "  fk T1,T2,T3     actuated angles -> platform centre (the solution below the base)\n"
      "  jacobian X,Y,Z  J = Jx^-1 * Jq with Xdot = J * qdot (m/rad), Jx, Jq and the singularity\n"
      "                  measures |det Jx|/b^3 and min|Jq_ii|/(a b) (0 = singular)\n"
      "\n"
      "A triple is one argument X,Y,Z or three arguments X Y Z; negative values need no quoting.\n"
      "  --json          print one JSON object (numbers %.17g): command, ok, error, the inputs and,\n"
      "                  when ok, the results (keys carry their unit: position_m, theta_rad, ...)\n"
      "\n"
      "exit status: 0 ok, 1 the ST library answered an E_KinError (below), 2 malformed command line,\n"
      "             4 stdout could not be written\n"
      "example: deltaplc kin ik 0.15,0,0.75   deltaplc kin fk 0.3,0.3,0.3 --json\n",
      out);
  std::fprintf(out, "E_KinError: %s\n", enum_list(deltaplc_st::stc_enum_E_KinError, 0, kin_error_name).c_str());
}

int kin_ik(const ArgList& args) {
  const Triple X = positional_triple(args.positional(), "kin ik: position X,Y,Z (m)");
  const deltaplc_st::ST_DeltaGeometry geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
  const deltaplc_st::ST_IkResult ik = deltaplc_st::F_DeltaIk(geo, X[0], X[1], X[2]);

  Outcome o;
  o.command = "kin ik";
  o.error = ik.Error;
  o.inputs.add("position_m", X);
  const Triple theta = from_joint(ik.Theta);
  o.results.add("theta_rad", theta);
  o.text = "inverse kinematics (ST F_DeltaIk, elbow-out root)\n"
           "  position  X = " + text_triple(X, 6) + " m\n"
           "  angles    θ = " + text_triple(theta, 9) + " rad\n"
           "              = " + text_triple(degrees(theta), 4) + " °\n";
  o.context = "position " + text_triple(X, 6) + " m";
  return emit(o, args.flag("--json"));
}

int kin_fk(const ArgList& args) {
  const Triple theta = positional_triple(args.positional(), "kin fk: angles T1,T2,T3 (rad)");
  const deltaplc_st::ST_DeltaGeometry geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
  const deltaplc_st::ST_FkResult fk = deltaplc_st::F_DeltaFk(geo, to_joint(theta));

  Outcome o;
  o.command = "kin fk";
  o.error = fk.Error;
  o.inputs.add("theta_rad", theta);
  const Triple X = from_vec(fk.Pos);
  o.results.add("position_m", X);
  o.text = "forward kinematics (ST F_DeltaFk, solution below the base)\n"
           "  angles    θ = " + text_triple(theta, 9) + " rad\n"
           "              = " + text_triple(degrees(theta), 4) + " °\n"
           "  position  X = " + text_triple(X, 9) + " m\n";
  o.context = "angles " + text_triple(theta, 6) + " rad";
  return emit(o, args.flag("--json"));
}

int kin_jacobian(const ArgList& args) {
  const Triple X = positional_triple(args.positional(), "kin jacobian: position X,Y,Z (m)");
  const deltaplc_st::ST_DeltaGeometry geo = deltaplc_st::F_DeltaGeometryThesis(1.0);
  const deltaplc_st::ST_IkResult ik = deltaplc_st::F_DeltaIk(geo, X[0], X[1], X[2]);

  Outcome o;
  o.command = "kin jacobian";
  o.inputs.add("position_m", X);
  o.context = "position " + text_triple(X, 6) + " m";
  o.error = ik.Error;
  if (ik.Error != E_KinError::KinOk) return emit(o, args.flag("--json"));

  const deltaplc_st::ST_DeltaJacobian jac = deltaplc_st::F_DeltaJacobian(geo, ik.Theta, to_vec(X));
  o.error = jac.Error;
  const Triple theta = from_joint(ik.Theta);
  const Matrix3 J = from_mat(jac.J), Jx = from_mat(jac.Jx), JxInv = from_mat(jac.JxInv);
  const Triple jq = from_joint(jac.Jq);
  o.results.add("theta_rad", theta)
      .add("J_m_per_rad", J)
      .add("Jx_m", Jx)
      .add("Jx_inv_per_m", JxInv)
      .add("Jq_m2", jq)
      .add("det_Jx_m3", jac.DetJx)
      .add("parallel_measure", jac.ParallelMeasure)
      .add("serial_measure", jac.SerialMeasure);
  o.text = "Jacobian (ST F_DeltaJacobian, eq. 3-15 ... 3-20)\n"
           "  position  X = " + text_triple(X, 6) + " m\n"
           "  angles    θ = " + text_triple(theta, 9) + " rad\n"
           "  J = Jx⁻¹·Jq   (Ẋ = J·q̇, m/rad)\n";
  for (std::size_t r = 0; r < 3; ++r) o.text += "      " + text_triple({J[r][0], J[r][1], J[r][2]}, 6) + "\n";
  o.text += "  Jx (rows X − Bi, m)\n";
  for (std::size_t r = 0; r < 3; ++r) o.text += "      " + text_triple({Jx[r][0], Jx[r][1], Jx[r][2]}, 6) + "\n";
  o.text += "  Jq = diag" + text_triple(jq, 6) + " m²   det Jx = " + format("%.6g", jac.DetJx) + " m³\n";
  o.text += "  singularity measures: parallel " + format("%.4f", jac.ParallelMeasure) + ", serial " +
            format("%.4f", jac.SerialMeasure) + "   (0 = singular)\n";
  return emit(o, args.flag("--json"));
}

int kin_run(const std::vector<std::string>& argv) {
  if (argv.empty()) {
    throw UsageError("kin: missing ik, fk or jacobian");
  }
  if (argv[0] == "-h" || argv[0] == "--help" || argv[0] == "help") {
    kin_help(stdout);
    return kExitOk;
  }
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (wants_help(rest)) {
    kin_help(stdout);
    return kExitOk;
  }
  const ArgList args(rest, {"--json"}, {});
  if (argv[0] == "ik") return kin_ik(args);
  if (argv[0] == "fk") return kin_fk(args);
  if (argv[0] == "jacobian" || argv[0] == "jac") return kin_jacobian(args);
  throw UsageError("kin: unknown subcommand '" + argv[0] + "' (expected ik, fk or jacobian)");
}

}  // namespace

extern const Command kKinCommand;
const Command kKinCommand = {"kin", "inverse / forward kinematics and the Jacobian (ST F_DeltaIk, F_DeltaFk, F_DeltaJacobian)",
                             kin_run, kin_help};

}  // namespace deltaplc::cli
