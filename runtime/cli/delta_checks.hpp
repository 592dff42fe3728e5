// deltaplc-runtime front end: the checks of the delta application's options that can be made
// before anything moves — by the PLC's own compiled ST (plc/, namespace deltaplc_plc), never by a
// C++ copy of it: the PLC configuration F_GroupConfigThesis, the command check F_CheckPickPlace
// (finiteness, ranges, reachability, workspace, singularity of both points and of the paths) with
// the approach from the origin where homing leaves the robot, and the time-optimal plan of both
// strokes (FB_TimeOptimalPickPlace, called as PRG_Planning calls it) for plan feasibility and a
// fixed --period that is too short.
#pragma once

#include <string>

#include "delta_application.hpp"

namespace deltaplc::runtime::cli {

// "" when the PLC would accept the request, else the reason, naming the option (and the PLC's
// ErrorID, e.g. "--pick 0.1,0,1.3: ErrTargetUnreachable: ...").
std::string check_stop_time(const DeltaOptions& o);
std::string check_auto_request(const DeltaOptions& o);

}  // namespace deltaplc::runtime::cli
