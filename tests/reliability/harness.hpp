// tests/reliability: the deltaplc controller (plc/ C_DeltaPlc) hosted by the runtime library on the
// simulated robot through PlantIo, as deltaplc-runtime hosts it (DeltaApplication, the `delta`
// application), on the simulated clock: deterministic, as fast as it runs.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <unistd.h>

#include "delta_application.hpp"
#include "deltaplc/runtime/runtime.hpp"

namespace deltaplc::reliability {

using runtime::cli::DeltaApplication;
using runtime::cli::DeltaOptions;

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kS = 1'000'000'000;

// E_GroupState / E_RobotPhase / E_MotionError values by name (DeltaApplication's tables are
// static_asserted against the generated enumerations).
inline int id_of(const char* (*name_of)(int) noexcept, const std::string& name) {
  for (int i = 0; i < 64; ++i)
    if (name == name_of(i)) return i;
  return -1;
}
inline int state_id(const std::string& n) { return id_of(&DeltaApplication::state_name, n); }
inline int phase_id(const std::string& n) { return id_of(&DeltaApplication::phase_name, n); }
inline int error_id(const std::string& n) { return id_of(&DeltaApplication::error_name, n); }

// Resident set size of this process (bytes), from /proc/self/statm.
inline std::int64_t rss_bytes() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return static_cast<std::int64_t>(resident) * sysconf(_SC_PAGESIZE);
}

// One runtime + the delta application + its plant (one at a time per process: the generated
// globals are process-wide).
struct Harness {
  explicit Harness(DeltaOptions o = {}, runtime::RuntimeOptions ro = {}) : app(std::move(o)) {
    rt = std::make_unique<runtime::Runtime>(app, app.io_driver(), ro);
    rt->set_plant(app.plant());
    app.prepare(*rt);
  }
  runtime::OnlineAccess& online() { return rt->online(); }
  runtime::PlantIo& io() { return *app.plant_io(); }
  sim::plant::Plant& plant() { return io().plant(); }
  const runtime::Variable& var(const std::string& name) const { return rt->variables().at(name); }
  void run(std::int64_t ns) { rt->run_for(ns); }

  DeltaApplication app;
  std::unique_ptr<runtime::Runtime> rt;
};

}  // namespace deltaplc::reliability
