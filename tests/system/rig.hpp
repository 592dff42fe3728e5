// tests/system: the deltaplc controller (plc/) hosted by the runtime on the simulated robot,
// driven like an HMI would (online writes of G_HostCmd), on the simulated clock.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "delta_application.hpp"
#include "deltaplc/runtime/runtime.hpp"

namespace deltaplc::system_test {

using runtime::cli::DeltaApplication;
using runtime::cli::DeltaOptions;
using runtime::cli::HostStep;

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kS = 1'000'000'000;

// E_GroupState / E_RobotPhase / E_MotionError by name (the names are the PLC's, the values come
// from DeltaApplication's tables, which static_assert against the generated enums).
inline int state(const char* name) {
  for (int i = 0; i < 64; ++i)
    if (std::string(DeltaApplication::state_name(i)) == name) return i;
  ADD_FAILURE() << "no group state " << name;
  return -1;
}
inline int phase(const char* name) {
  for (int i = 0; i < 64; ++i)
    if (std::string(DeltaApplication::phase_name(i)) == name) return i;
  ADD_FAILURE() << "no phase " << name;
  return -1;
}
inline int error(const char* name) {
  for (int i = 0; i < 64; ++i)
    if (std::string(DeltaApplication::error_name(i)) == name) return i;
  ADD_FAILURE() << "no error " << name;
  return -1;
}

// One runtime + application + plant.
struct Rig {
  explicit Rig(DeltaOptions o = {}, runtime::RuntimeOptions ro = {}) : app(std::move(o)) {
    rt = std::make_unique<runtime::Runtime>(app, app.io_driver(), ro);
    rt->set_plant(app.plant());
    app.prepare(*rt);
  }
  runtime::OnlineAccess& online() { return rt->online(); }
  runtime::PlantIo& io() { return *app.plant_io(); }
  const runtime::cli::GroupStatus& st() const { return app.status(); }

  // Runs 1 ms at a time until pred() or `max_ns` more task time; returns pred().
  bool run_until(const std::function<bool()>& pred, std::int64_t max_ns) {
    const std::int64_t end = rt->now_ns() + max_ns;
    while (rt->now_ns() < end) {
      if (pred()) return true;
      rt->run_for(kMs);
    }
    return pred();
  }
  void run(std::int64_t ns) { rt->run_for(ns); }

  // HMI-style commands: written online, applied at the next MotionTask cycle.
  void set(const std::string& name, bool v) { online().set<bool>(name, v); }
  void set(const std::string& name, double v) { online().set<double>(name, v); }
  void set_vec(const std::string& name, double x, double y, double z) {
    set(name + ".X", x);
    set(name + ".Y", y);
    set(name + ".Z", z);
  }
  bool get_bool(const std::string& name) { return online().read(name).as_bool(); }
  int get_int(const std::string& name) { return static_cast<int>(online().read(name).as_int()); }

  // Power on and home through G_HostCmd; true when Ready at the origin.
  bool power_and_home(std::int64_t max_ns = 40 * kS) {
    set("G_HostCmd.Power", true);
    if (!run_until([&] { return st().power_on && st().state == state("GroupStandby"); }, 3 * kS)) return false;
    set("G_HostCmd.Home", true);
    const bool ok = run_until([&] { return get_bool("Motion.Home.Done"); }, max_ns);
    set("G_HostCmd.Home", false);
    run(2 * kMs);
    return ok && st().phase == phase("PhaseReady");
  }

  Eigen::Vector3d truth() { return io().plant().platform_position(); }

  DeltaApplication app;
  std::unique_ptr<runtime::Runtime> rt;
};

// The sequence of distinct phases in a transition log.
inline std::vector<std::string> phases_of(const std::vector<runtime::cli::Transition>& log) {
  std::vector<std::string> r;
  for (const auto& t : log) {
    const std::string p = DeltaApplication::phase_name(t.phase);
    if (r.empty() || r.back() != p) r.push_back(p);
  }
  return r;
}

inline std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

}  // namespace deltaplc::system_test
