// The registry of applications deltaplc-runtime hosts. To host another one: implement a
// HostedApplication (usually StcApplication<Config, HostedApplication>), add one line below, and
// link its library to deltaplc_runtime_cli in runtime/CMakeLists.txt. The first entry is the
// default of --app.
#include "delta_application.hpp"
#include "fixture_application.hpp"
#include "hosted_application.hpp"

namespace deltaplc::runtime::cli {

const std::vector<ApplicationEntry>& hosted_applications() {
  static const std::vector<ApplicationEntry> apps = {
      {"delta", "the deltaplc controller (plc/, C_DeltaPlc: 1 ms MotionTask, 10 ms PlanningTask) on the simulated robot",
       &make_delta_application},
      {"fixture", "the runtime's test CONFIGURATION (tests/runtime/fixtures/fixture.st): 1 ms and 10 ms tasks",
       &make_fixture_application},
  };
  return apps;
}

}  // namespace deltaplc::runtime::cli
