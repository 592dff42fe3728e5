// deltaplc — thin adapters between the command line and the compiled ST library (deltaplc_st).
//
// Only data conversion lives here (ST structs and arrays <-> triples, error-code names, parameter
// set names). Every kinematic and dynamic quantity the tool prints is computed by st_lib.
#pragma once

#include <optional>
#include <string>

#include "args.hpp"
#include "deltaplc_st.hpp"
#include "command.hpp"
#include "output.hpp"

namespace deltaplc::cli {

using Joint3 = iec::Array<iec::LREAL, 1, 3>;

/// "Ok", "Unreachable", "NotFinite", "Singular", "WrongAssemblyMode" (the ST enumerator names without
/// their "Kin" prefix; the JSON of `deltaplc kin/dyn` keeps these).
std::string error_name(deltaplc_st::E_KinError e);
/// Every enumerator of a compiled ST enumeration, "A, B, C" (from index `first` on), for the help
/// texts: they list what the compiled library can answer, not a hand-kept copy.
/// `name` maps an enumerator's value to the name the CLI answers (error_name, plan_error_name).
std::string enum_list(const stc::EnumType& t, std::size_t first, std::string (*name)(long long value));
/// The names of E_PlanError as `deltaplc plan` answers them ("Ok", "BadInput", "PathUnreachable", ...).
std::string plan_error_name(deltaplc_st::E_PlanError e);
/// error_name / plan_error_name of a raw enumerator value (for enum_list).
inline std::string kin_error_name(long long v) { return error_name(static_cast<deltaplc_st::E_KinError>(v)); }
inline std::string plan_error_name_of(long long v) { return plan_error_name(static_cast<deltaplc_st::E_PlanError>(v)); }
/// Near-singular (not only exactly singular) poses: the measures of F_DeltaJacobian below the
/// thresholds at which st_lib's computed-torque controller refuses (FB_ComputedTorque's
/// MinParallelMeasure / MinSerialMeasure defaults).
struct NearSingularLimits {
  double parallel, serial;
};
NearSingularLimits near_singular_limits();
/// One sentence for people.
std::string error_text(deltaplc_st::E_KinError e);

Joint3 to_joint(const Triple& t);
Triple from_joint(const Joint3& a);
deltaplc_st::ST_Vec3 to_vec(const Triple& t);
Triple from_vec(const deltaplc_st::ST_Vec3& v);
Matrix3 from_mat(const deltaplc_st::ST_Mat3& m);

/// The parameter sets of st_lib by their command-line names.
inline constexpr const char* kParamSetNames = "robot|sim-controller|sim-plant";
/// F_DeltaMassRobot / F_DeltaMassSimController / F_DeltaMassSimPlant, or nothing for a wrong name.
std::optional<deltaplc_st::ST_DeltaMass> mass_params(const std::string& name);

/// True (and the fault's description in `what`) when the ST code raised an IEC runtime fault
/// since the last call; clears the fault record.
bool take_st_fault(std::string& what);

}  // namespace deltaplc::cli

namespace deltaplc::cli {

/// What a subcommand computed, ready to print.
struct Outcome {
  std::string command;          ///< e.g. "kin ik" (the JSON "command" field)
  deltaplc_st::E_KinError error = deltaplc_st::E_KinError::KinOk;
  JsonObject inputs;            ///< echoed inputs (always printed)
  JsonObject results;           ///< computed values (printed only when error == Ok)
  std::string text;             ///< the human-readable result (printed only when error == Ok)
  std::string context;          ///< for the error message, e.g. "position [...] m"
  std::string message;          ///< when not empty: the error's explanation instead of the generic one
  JsonObject diagnostics;       ///< printed in JSON whether ok or not (e.g. the singularity measures)
};

/// Prints the outcome and returns the exit status. JSON mode: exactly one object
/// {"command", "ok", "error", inputs..., results... | "message"} on stdout. Text mode: `text` on
/// stdout, or "deltaplc <command>: <Error>: <context> <explanation>" on stderr. An IEC runtime
/// fault raised by the ST code since the last check overrides everything (stderr, exit 3).
int emit(const Outcome& o, bool json);

}  // namespace deltaplc::cli
