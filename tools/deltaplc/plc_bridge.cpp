#include "plc_bridge.hpp"

#include "deltaplc_plc.hpp"

namespace deltaplc::cli {

double motion_task_cycle_s() {
  long long fastest = 0;
  for (const stc::TaskInfo& t : deltaplc_plc::C_DeltaPlc::tasks)
    if (!t.single && (fastest == 0 || t.interval_ns < fastest)) fastest = t.interval_ns;
  return static_cast<double>(fastest) * 1e-9;
}

}  // namespace deltaplc::cli
