// tests/reliability: the soak and the fault campaign (issue 14). The deltaplc controller (plc/) runs
// on the runtime library with the simulated robot (harness.hpp) on the simulated clock; an HMI-like
// host (this file) drives it only through online access (G_HostCmd writes, G_HostStatus and the
// PLCopen blocks' outputs read back), exactly as deltaplc-runtime's host side does:
//   power on, home, then pick-and-place moves to random (seeded) targets across the workspace, each
//   stroke planned time-optimally (MotionTime = 0), a new target pair after every move;
//   with faults: on a seeded random schedule one of the fault kinds below is injected, the host waits
//   for the safe state, removes the cause (as an operator or technician would), resets, homes and
//   goes on with the next move.
// Checked every 1 ms cycle: torque outputs within the PLC's clamp (1500 ‰ = 54.537 N·m), the motors'
// true torque within it, no non-finite value in the plant state, the host status or the plan, the
// PLCopen rules on the real blocks (plcopen_monitor below), and per fault: the safe state within its
// bound, the reason the PLC (or the runtime) reports, the recovery.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "harness.hpp"

namespace deltaplc::reliability {

// The fault kinds of the campaign.
enum class FaultKind : std::uint8_t {
  EStop,                 // e-stop circuit opened (%IX96.0 FALSE), released after 0.3 s
  DriveFault,            // a drive's fault bit (0x2310 over-current): Fault reaction → Fault
  DriveFaultPersistent,  // the same, still present at the first reset (→ ErrResetFailed), then repaired
  EncoderDropout,        // the drive detects the encoder lost (0x7305): Fault, the reference is lost
  EncoderFreeze,         // the count the PLC reads stops (forced at its input): signal lost undetected by the drive
  EncoderJump,           // lost pulses: the count jumps by 20000 (60 mrad) and stays offset
  EncoderGlitch,         // one corrupted sample: +20000 counts for a single cycle
  TorqueSaturation,      // a drive limits its torque to 30 % of rated
  WatchdogOverrun,       // the motion task's cycle takes 1.5 ms (> the 1 ms watchdog limit)
  CommandFlood,          // 0.5 s of random host writes, more per cycle than the write queue holds
  HostSilentJog,         // the host stops writing (heartbeat frozen) while it holds a jog
  HostSilentAuto,        // the host stops writing during an automatic cycle
  kCount
};
const char* to_string(FaultKind k);

struct CampaignOptions {
  std::uint32_t seed = 14;
  std::int64_t duration_ns = 60 * kS;   // simulated
  bool faults = false;                  // inject faults (else: the clean soak)
  std::int64_t fault_gap_min_ns = 4 * kS, fault_gap_max_ns = 12 * kS;  // after the last recovery
  std::int64_t warmup_ns = 30 * kS;     // RSS reference after this much simulated time
  double bound_scale = 1.0;             // × every safe-state bound (tests of the checker itself)
};

struct FaultRecord {
  FaultKind kind;
  std::int64_t t_inject = 0;
  std::string phase_at_inject;
  bool needs_safe_state = true;    // false: a fault the PLC may ride through (glitch, saturation, host silent)
  std::int64_t bound_ns = 0;       // safe state (or, host silent, rest) within this
  std::int64_t t_safe = -1;        // first cycle in the safe state (or at rest)
  std::string reason;              // ErrorID the PLC reported / runtime fault cause
  bool reason_ok = false;
  double deviation_mm = 0.0;       // max |true − commanded| platform position until safe (m → mm)
  std::int64_t t_recovered = -1;   // next move Done after the fault
  bool origin_ok = true;           // at Ready after recovery: within 0.2 mm of the origin (reference intact)
  std::string note;
  std::string gap;                 // behaviour as designed, but a safety gap the PLC should close (reported)
  bool recovery_cut_off = false;   // the run ended before the next move after this fault
};

struct CampaignResult {
  std::int64_t simulated_ns = 0;
  double wall_s = 0.0;
  std::uint64_t motion_cycles = 0;
  std::uint64_t overruns = 0, program_faults = 0, failed_plant_steps = 0;
  std::uint64_t moves_done = 0, strokes_timeopt = 0, moves_refused = 0, moves_failed = 0;
  std::map<std::string, std::uint64_t> refusals;  // ErrorID → count (random targets the PLC refused)
  double track_max_m = 0.0, track_mean_m = 0.0;
  std::uint64_t track_samples = 0;
  int max_permille = 0;            // largest |target torque| the PLC sent
  double max_motor_torque = 0.0;   // largest true motor torque (N·m)
  std::uint64_t torque_violations = 0, nonfinite = 0;
  std::uint64_t real_variables = 0, real_scans = 0, nonfinite_variables = 0;  // every REAL/LREAL of the PLC, every 10 ms (soak)
  std::uint64_t nonzero_torque_in_safe_state = 0;
  std::uint64_t plcopen_checks = 0, plcopen_violations = 0;
  std::string first_plcopen_violation;
  std::uint64_t writes_refused = 0;  // online writes refused (queue full) during floods
  std::uint64_t heartbeats_frozen = 0;
  std::int64_t rss_warm = 0, rss_end = 0;
  std::vector<FaultRecord> faults;
  std::string cut_off;   // the fault still running when the run ended (not judged), "" if none
  double cpu_s = 0.0;    // CPU time of the run (this thread)
  std::vector<std::string> problems;  // every failed invariant, one line each
  bool ok() const { return problems.empty(); }
};

CampaignResult run_campaign(const CampaignOptions& o);

}  // namespace deltaplc::reliability
