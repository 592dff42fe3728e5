// deltaplc — what the host tool needs from the compiled PLC application (plc/, deltaplc_plc):
// kept in its own translation unit so that its generated header never meets deltaplc_st's.
#pragma once

namespace deltaplc::cli {

/// The interval of the PLC's motion task (the fastest task of CONFIGURATION C_DeltaPlc), s: the
/// shortest motion the PLC can execute lasts one of its cycles.
double motion_task_cycle_s();

}  // namespace deltaplc::cli
