#include "st_bridge.hpp"

namespace deltaplc::cli {

using deltaplc_st::E_KinError;

std::string error_name(E_KinError e) {
  switch (e) {
    case E_KinError::KinOk: return "Ok";
    case E_KinError::KinUnreachable: return "Unreachable";
    case E_KinError::KinNotFinite: return "NotFinite";
    case E_KinError::KinSingular: return "Singular";
    case E_KinError::KinWrongAssemblyMode: return "WrongAssemblyMode";
  }
  return "Unknown(" + std::to_string(static_cast<long long>(e)) + ")";
}

std::string enum_list(const stc::EnumType& t, std::size_t first, std::string (*name)(long long value)) {
  std::string s;
  for (std::size_t i = first; i < t.count; ++i) s += (s.empty() ? "" : ", ") + name(t.values[i].value);
  return s;
}

std::string plan_error_name(deltaplc_st::E_PlanError e) {
  using deltaplc_st::E_PlanError;
  switch (e) {
    case E_PlanError::PlanOk: return "Ok";
    case E_PlanError::PlanBadInput: return "BadInput";
    case E_PlanError::PlanUnreachable: return "PathUnreachable";
    case E_PlanError::PlanSingular: return "PathSingular";
    case E_PlanError::PlanInfeasible: return "Infeasible";
    case E_PlanError::PlanTableFull: return "TableFull";
  }
  return "Unknown";
}

NearSingularLimits near_singular_limits() {
  static const deltaplc_st::FB_ComputedTorque defaults{};  // the FB's declared input defaults
  return {defaults.MinParallelMeasure, defaults.MinSerialMeasure};
}

std::string error_text(E_KinError e) {
  switch (e) {
    case E_KinError::KinOk: return "ok";
    case E_KinError::KinUnreachable: return "outside the workspace (no real solution)";
    case E_KinError::KinNotFinite: return "an input is NaN, infinite or beyond the sanity bound 1e6";
    case E_KinError::KinSingular: return "singular pose (a matrix that must be inverted is singular)";
    case E_KinError::KinWrongAssemblyMode: return "reachable only with the platform above the elbows (other assembly mode)";
  }
  return "unknown error code";
}

Joint3 to_joint(const Triple& t) {
  Joint3 a{};
  a[1] = t[0];
  a[2] = t[1];
  a[3] = t[2];
  return a;
}

Triple from_joint(const Joint3& a) { return {a[1], a[2], a[3]}; }

deltaplc_st::ST_Vec3 to_vec(const Triple& t) { return deltaplc_st::F_Vec3(t[0], t[1], t[2]); }

Triple from_vec(const deltaplc_st::ST_Vec3& v) { return {v.X, v.Y, v.Z}; }

Matrix3 from_mat(const deltaplc_st::ST_Mat3& m) {
  Matrix3 r{};
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j)
      r[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(j - 1)] = m.M[i][j];
  return r;
}

std::optional<deltaplc_st::ST_DeltaMass> mass_params(const std::string& name) {
  if (name == "robot") return deltaplc_st::F_DeltaMassRobot(9.81);
  if (name == "sim-controller") return deltaplc_st::F_DeltaMassSimController(9.81);
  if (name == "sim-plant") return deltaplc_st::F_DeltaMassSimPlant(9.81);
  return std::nullopt;
}

bool take_st_fault(std::string& what) {
  const iec::FaultState f = iec::fault_state();
  if (f.count == 0) return false;
  what = "IEC runtime fault " + std::to_string(static_cast<unsigned>(f.first)) + " at " +
         (f.file ? f.file : "?") + ":" + std::to_string(f.line) + " (" + std::to_string(f.count) +
         " in total)";
  iec::clear_faults();
  return true;
}

}  // namespace deltaplc::cli

#include <cstdio>

namespace deltaplc::cli {

namespace {
std::string merge(const JsonObject& a, const JsonObject& b) {
  std::string sa = a.str(), sb = b.str();
  sa = sa.substr(1, sa.size() - 2);
  sb = sb.substr(1, sb.size() - 2);
  if (!sa.empty() && !sb.empty()) return sa + "," + sb;
  return sa + sb;
}
}  // namespace

int emit(const Outcome& o, bool json) {
  std::string fault;
  if (take_st_fault(fault)) {
    std::fprintf(stderr, "deltaplc %s: internal error: the ST code raised %s\n", o.command.c_str(),
                 fault.c_str());
    return kExitInternal;
  }
  const bool ok = o.error == deltaplc_st::E_KinError::KinOk;
  if (json) {
    JsonObject head;
    head.add("command", o.command).add("ok", ok).add("error", error_name(o.error));
    std::string body = merge(head, o.inputs);
    const std::string diag = merge(JsonObject{}, o.diagnostics);
    if (!diag.empty()) body += "," + diag;
    if (ok) {
      const std::string r = merge(JsonObject{}, o.results);
      if (!r.empty()) body += "," + r;
    } else {
      body += "," + json_string("message") + ":" + json_string(o.message.empty() ? error_text(o.error) : o.message);
    }
    std::printf("{%s}\n", body.c_str());
  } else if (ok) {
    std::fputs(o.text.c_str(), stdout);
  } else {
    std::fprintf(stderr, "deltaplc %s: %s: %s%s%s\n", o.command.c_str(), error_name(o.error).c_str(),
                 o.context.c_str(), o.context.empty() ? "" : ": ",
                 (o.message.empty() ? error_text(o.error) : o.message).c_str());
  }
  return ok ? kExitOk : kExitResult;
}

}  // namespace deltaplc::cli
