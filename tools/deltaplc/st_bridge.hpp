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

/// "Ok", "Unreachable", "NotFinite", "Singular" (the ST enumerator names without their "Kin" prefix;
/// the JSON of `deltaplc kin/dyn` keeps these).
std::string error_name(deltaplc_st::E_KinError e);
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
};

/// Prints the outcome and returns the exit status. JSON mode: exactly one object
/// {"command", "ok", "error", inputs..., results... | "message"} on stdout. Text mode: `text` on
/// stdout, or "deltaplc <command>: <Error>: <context> <explanation>" on stderr. An IEC runtime
/// fault raised by the ST code since the last check overrides everything (stderr, exit 3).
int emit(const Outcome& o, bool json);

}  // namespace deltaplc::cli
