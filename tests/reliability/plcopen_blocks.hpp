// tests/reliability: property test of the PLCopen group blocks of plc/ (compiled by stc into
// deltaplc_plc) on their own. A seeded random walk drives FB_GroupPower, FB_GroupHome,
// FB_MovePickPlace, FB_Jog, FB_GroupStop and FB_GroupReset on one shared ST_AxesGroup, in
// PRG_Motion's call order, and plays the kernel (FB_DeltaGroup's mailbox side) at random: it takes
// or rejects posted commands, finishes, fails or aborts the active one, and moves the group through
// consistent states. An oracle written from the PLCopen rules (not from FB_GroupCmdTracker)
// predicts every output after every call:
//   - the rising edge of Execute starts: Busy when the state and the inputs allow it, else Error with
//     the reason of the standard state diagram / input check (nothing posted then);
//   - Busy / Done / Error / CommandAborted are mutually exclusive;
//   - Busy lasts until the kernel's answer for that command: Done, Error (rejected or failed, with its
//     reason) or CommandAborted (another command taken, or dropped);
//   - Done / Error / CommandAborted are held while Execute stays TRUE and for exactly one call after
//     Execute is seen FALSE (one call only when Execute was already FALSE);
//   - no output without a rising edge; ErrorID non-zero exactly with Error.
// FB_GroupPower is level-controlled (MC_Power): Valid = Enable, Status = powered, Busy only while
// enabling, never together with Status or Error.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "deltaplc_plc.hpp"

namespace deltaplc::reliability {

namespace plc = deltaplc_plc;
using plc::E_GroupCmd;
using plc::E_GroupState;
using plc::E_JogMode;
using plc::E_MotionError;

struct BlockPropertyResult {
  std::uint64_t steps = 0;           // random cycles run
  std::uint64_t checks = 0;          // output predictions compared
  std::uint64_t edges = 0;           // rising edges of Execute (commands started)
  std::uint64_t accepted = 0, refused = 0, done = 0, failed = 0, aborted = 0;
  std::uint64_t violations = 0;
  std::string first_violation;       // seed, step, block, expected vs got
};

// What the kernel did with a posted command (by mailbox number).
enum class Outcome : std::uint8_t { Pending, Active, Done, Rejected, Failed, Aborted };

namespace detail {

inline int state_error(E_GroupState s) {  // PLCopen state diagram: motion needs Standby
  switch (s) {
    case E_GroupState::GroupStandby: return 0;
    case E_GroupState::GroupDisabled: return static_cast<int>(E_MotionError::ErrNotPowered);
    case E_GroupState::GroupErrorStop: return static_cast<int>(E_MotionError::ErrGroupErrorStop);
    default: return static_cast<int>(E_MotionError::ErrGroupBusy);
  }
}

// Oracle of one Execute block.
struct Oracle {
  enum Res { Idle, Busy, Done, Error, Aborted } res = Idle;
  std::uint32_t seq = 0;
  int error_id = 0;
  bool shown_low = false;  // the result was shown once with Execute FALSE
  bool prev_execute = false;
};

struct Outputs {
  bool busy, done, error, aborted;
  int error_id;
};

}  // namespace detail

// A defect the test can plant in FB_GroupHome's outputs (after its call) to show the oracle catches it.
enum class Defect : std::uint8_t { None, DropHeldResult, BusyWithError };

// Runs `steps` random cycles with seed `seed`; `config` is the PLC's ST_GroupConfig (the one
// PRG_Motion installs: the caller reads it from the running application, so that this test does
// not depend on how the configuration function is called).
inline BlockPropertyResult run_block_properties(std::uint32_t seed, int steps, const plc::ST_GroupConfig& config,
                                                Defect defect = Defect::None) {
  using detail::Oracle;
  BlockPropertyResult r;
  std::mt19937 rng(seed);
  auto chance = [&](double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  const double nan = std::numeric_limits<double>::quiet_NaN();

  plc::ST_AxesGroup g{};
  g.Config = config;
  g.CmdPos = plc::ST_Vec3{0.0, 0.0, 0.7};
  plc::FB_GroupPower power{};
  plc::FB_GroupHome home{};
  plc::FB_MovePickPlace move{};
  plc::FB_Jog jog{};
  plc::FB_GroupStop stop{};
  plc::FB_GroupReset reset{};
  power.AxesGroup = home.AxesGroup = move.AxesGroup = jog.AxesGroup = stop.AxesGroup = reset.AxesGroup = &g;

  std::map<std::uint32_t, Outcome> outcome;  // the kernel's record, by mailbox number
  std::map<std::uint32_t, int> outcome_id;
  std::map<std::uint32_t, E_GroupCmd> kind_of;  // a reset is never aborted: FB_GroupReset has no CommandAborted
                                                // (FB_DeltaGroup takes nothing else in GroupErrorStop)
  Oracle o[5];  // home, move, jog, stop, reset
  const char* names[5] = {"FB_GroupHome", "FB_MovePickPlace", "FB_Jog", "FB_GroupStop", "FB_GroupReset"};
  bool enable = false;

  auto fail = [&](int step, const std::string& what) {
    ++r.violations;
    if (r.first_violation.empty()) {
      std::ostringstream s;
      s << "seed " << seed << " step " << step << ": " << what;
      r.first_violation = s.str();
    }
  };

  // Expected refusal of a rising edge (0 = accepted), from the state diagram and the input ranges.
  auto expected_refusal = [&](int b) -> int {
    const auto st = g.State;
    switch (b) {
      case 0: return detail::state_error(st);
      case 1: {
        int e = detail::state_error(st);
        if (e == 0 && !g.Homed) e = static_cast<int>(E_MotionError::ErrNotHomed);
        if (e == 0 && !g.Ready) e = static_cast<int>(E_MotionError::ErrNotReady);
        if (e != 0) return e;
        // inputs, in the documented order: NaN, height, period, dwell, cycles, point distance
        const auto fin = [](double v) { return std::isfinite(v) && std::fabs(v) <= 1e6; };
        if (!fin(move.P1.X) || !fin(move.P1.Y) || !fin(move.P1.Z) || !fin(move.P2.X) || !fin(move.P2.Y) ||
            !fin(move.P2.Z) || !fin(move.Height) || !fin(move.MotionTime) || !fin(move.Dwell))
          return static_cast<int>(E_MotionError::ErrNotFinite);
        if (move.Height < config.HeightMin || move.Height > config.HeightMax)
          return static_cast<int>(E_MotionError::ErrHeightOutOfRange);
        if (move.MotionTime != 0.0 && (move.MotionTime < config.MotionTimeMin || move.MotionTime > config.MotionTimeMax))
          return static_cast<int>(E_MotionError::ErrPeriodOutOfRange);
        if (move.Dwell < 0.0 || move.Dwell > config.DwellMax) return static_cast<int>(E_MotionError::ErrDwellOutOfRange);
        if (move.Cycles < 0) return static_cast<int>(E_MotionError::ErrInvalidParameter);
        const double dx = move.P1.X - move.P2.X, dy = move.P1.Y - move.P2.Y, dz = move.P1.Z - move.P2.Z;
        if (std::sqrt(dx * dx + dy * dy + dz * dz) < config.PointDistMin)
          return static_cast<int>(E_MotionError::ErrPointsTooClose);
        return 0;  // the two requests used below are inside the workspace
      }
      case 2: {
        int e = detail::state_error(st);
        if (e == 0 && jog.Mode == E_JogMode::JogCartesian) {
          if (!g.Homed) e = static_cast<int>(E_MotionError::ErrNotHomed);
          else if (!g.Ready) e = static_cast<int>(E_MotionError::ErrNotReady);
        }
        if (e != 0) return e;
        if (jog.Axis < 1 || jog.Axis > 3) return static_cast<int>(E_MotionError::ErrInvalidAxis);
        if (!std::isfinite(jog.Velocity) || std::fabs(jog.Velocity) > 1e6) return static_cast<int>(E_MotionError::ErrNotFinite);
        const double vmax = jog.Mode == E_JogMode::JogCartesian ? config.JogCartVelMax : config.JogJointVelMax;
        if (jog.Velocity == 0.0 || std::fabs(jog.Velocity) > vmax) return static_cast<int>(E_MotionError::ErrVelocityOutOfRange);
        return 0;
      }
      case 3:
        if (st == E_GroupState::GroupDisabled) return static_cast<int>(E_MotionError::ErrNotPowered);
        if (st == E_GroupState::GroupErrorStop) return static_cast<int>(E_MotionError::ErrGroupErrorStop);
        if (!(std::isfinite(stop.StopTime) && stop.StopTime >= 0.0 && stop.StopTime <= config.StopTimeMax))
          return static_cast<int>(E_MotionError::ErrInvalidParameter);
        return 0;
      default:
        if (st != E_GroupState::GroupErrorStop) return static_cast<int>(E_MotionError::ErrWrongState);
        if (g.EStop) return static_cast<int>(E_MotionError::ErrEStopActive);
        return 0;
    }
  };
  const E_GroupCmd kinds[5] = {E_GroupCmd::CmdHome, E_GroupCmd::CmdMovePickPlace, E_GroupCmd::CmdJog, E_GroupCmd::CmdStop,
                               E_GroupCmd::CmdReset};

  // Calls block b with Execute e, then compares its outputs with the oracle.
  auto call = [&](int step, int b, bool e) {
    Oracle& m = o[b];
    const bool edge = e && !m.prev_execute;
    const std::uint32_t seq_before = g.CmdSeq;
    detail::Outputs out{};
    switch (b) {
      case 0:
        home.Execute = e;
        home.body();
        out = {home.Busy, home.Done, home.Error, home.CommandAborted, static_cast<int>(home.ErrorID)};
        if (defect == Defect::DropHeldResult && !e && m.prev_execute) out.done = out.error = out.aborted = false, out.error_id = 0;
        if (defect == Defect::BusyWithError && out.busy && step % 7 == 0) out.error = true;
        break;
      case 1: move.Execute = e; move.body(); out = {move.Busy, move.Done, move.Error, move.CommandAborted, static_cast<int>(move.ErrorID)}; break;
      case 2: jog.Execute = e; jog.body(); out = {jog.Busy, jog.Done, jog.Error, jog.CommandAborted, static_cast<int>(jog.ErrorID)}; break;
      case 3: stop.Execute = e; stop.body(); out = {stop.Busy, stop.Done, stop.Error, stop.CommandAborted, static_cast<int>(stop.ErrorID)}; break;
      default: reset.Execute = e; reset.body(); out = {reset.Busy, reset.Done, reset.Error, false, static_cast<int>(reset.ErrorID)}; break;
    }
    // the oracle's step
    if (edge) {
      ++r.edges;
      // the refusal is judged on the state the block saw (the kernel moves only between cycles)
      const int why = expected_refusal(b);
      if (why == 0) {
        m.res = Oracle::Busy;
        m.seq = seq_before + 1 == 0 ? 1 : seq_before + 1;
        m.error_id = 0;
        ++r.accepted;
        if (g.CmdSeq != m.seq || g.Cmd.Kind != kinds[b]) fail(step, std::string(names[b]) + ": accepted command not posted");
        outcome[m.seq] = Outcome::Pending;
        kind_of[m.seq] = kinds[b];
      } else {
        m.res = Oracle::Error;
        m.error_id = why;
        m.shown_low = false;
        ++r.refused;
        if (g.CmdSeq != seq_before) fail(step, std::string(names[b]) + ": refused command was posted");
      }
    } else if (m.res == Oracle::Busy) {
      const Outcome k = outcome[m.seq];
      if (k == Outcome::Done) m.res = Oracle::Done, ++r.done;
      else if (k == Outcome::Rejected || k == Outcome::Failed) m.res = Oracle::Error, m.error_id = outcome_id[m.seq], ++r.failed;
      else if (k == Outcome::Aborted) m.res = Oracle::Aborted, ++r.aborted;
      if (m.res != Oracle::Busy) m.shown_low = !e;
    } else if (m.res != Oracle::Idle && !e) {
      if (m.shown_low) m.res = Oracle::Idle;
      else m.shown_low = true;
    }
    m.prev_execute = e;
    ++r.checks;
    const int n = out.busy + out.done + out.error + out.aborted;
    const bool match = out.busy == (m.res == Oracle::Busy) && out.done == (m.res == Oracle::Done) &&
                       out.error == (m.res == Oracle::Error) && out.aborted == (m.res == Oracle::Aborted) &&
                       out.error_id == (m.res == Oracle::Error ? m.error_id : 0);
    if (n > 1 || !match) {
      std::ostringstream s;
      s << names[b] << " Execute " << e << (edge ? " (rising)" : "") << ": expected "
        << "Busy/Done/Error/Aborted/ErrorID = " << (m.res == Oracle::Busy) << (m.res == Oracle::Done)
        << (m.res == Oracle::Error) << (m.res == Oracle::Aborted) << "/" << (m.res == Oracle::Error ? m.error_id : 0)
        << ", got " << out.busy << out.done << out.error << out.aborted << "/" << out.error_id;
      fail(step, s.str());
      // resynchronise the oracle with the block, so that one defect is reported once
      m.res = out.busy ? Oracle::Busy : out.done ? Oracle::Done : out.error ? Oracle::Error : out.aborted ? Oracle::Aborted : Oracle::Idle;
      m.error_id = out.error_id;
    }
    if (b == 2 && out.busy && g.JogHold != e) fail(step, "FB_Jog: JogHold does not follow Execute while busy");
    if (b == 3 && (out.busy || out.done) && g.StopHold != e) fail(step, "FB_GroupStop: StopHold does not follow Execute");
  };

  // A consistent group state (what FB_DeltaGroup could show between two cycles).
  auto random_state = [&] {
    const int s = pick(6);
    g.State = static_cast<E_GroupState>(s);
    g.EStop = g.State == E_GroupState::GroupErrorStop && chance(0.4);
    g.PowerOn = g.State != E_GroupState::GroupDisabled && g.State != E_GroupState::GroupErrorStop;
    g.Homed = chance(0.7);
    g.Ready = g.Homed && chance(0.7);
    g.ErrorID = g.State == E_GroupState::GroupErrorStop
                    ? (chance(0.5) ? E_MotionError::ErrDriveFault : E_MotionError::ErrFollowingError)
                    : E_MotionError::MotionOk;
  };
  // Random inputs latched at a rising edge: mostly valid, sometimes each kind of invalid value.
  auto random_inputs = [&] {
    const bool a = chance(0.5);
    move.P1 = {a ? 0.15 : 0.0, 0.0, a ? 0.75 : 0.70};
    move.P2 = {a ? -0.15 : 0.10, a ? 0.0 : 0.10, 0.75};
    move.Height = 0.025;
    move.MotionTime = 0.0;
    move.Dwell = 0.05;
    move.Cycles = 1;
    switch (pick(8)) {
      case 0: move.P1.X = nan; break;
      case 1: move.Height = 0.5; break;
      case 2: move.MotionTime = 20.0; break;
      case 3: move.Dwell = -1.0; break;
      case 4: move.Cycles = -1; break;
      case 5: move.P2 = move.P1; break;
      default: break;
    }
    jog.Mode = chance(0.5) ? E_JogMode::JogJoint : E_JogMode::JogCartesian;
    jog.Axis = static_cast<iec::INT>(pick(5));  // 0 and 4 are invalid
    const double v[] = {0.1, -0.2, 0.0, 1.0, nan};
    jog.Velocity = v[pick(5)];
    const double t[] = {0.0, 0.3, -1.0, 5.0, nan};
    stop.StopTime = t[pick(5)];
    home.ForceSearch = chance(0.5);
  };

  random_state();
  bool exec[5] = {};
  for (int step = 0; step < steps; ++step) {
    ++r.steps;
    // host: toggle Execute inputs (a new edge sometimes comes with new inputs)
    if (chance(0.3)) random_inputs();
    for (bool& e : exec)
      if (chance(0.15)) e = !e;
    if (chance(0.05)) enable = !enable;
    // the blocks, in PRG_Motion's order
    power.Enable = enable;
    power.body();
    ++r.checks;
    {
      const bool powered = g.PowerOn;
      const bool ok = power.Valid == enable && power.Status == powered && g.PowerRequest == enable &&
                      !(power.Busy && (power.Status || power.Error)) && (power.Error == (power.ErrorID != E_MotionError::MotionOk)) &&
                      (power.Busy == (enable && !powered && g.State == E_GroupState::GroupDisabled));
      if (!ok) fail(step, "FB_GroupPower outputs inconsistent with Enable and the group");
    }
    for (int b = 0; b < 5; ++b) call(step, b, exec[b]);

    // kernel: take the posted command (the mailbox holds one: an older untaken one is overwritten)
    // (FB_DeltaGroup takes the mailbox every cycle; two posts in one cycle: the older one is superseded)
    if (g.CmdSeq != g.TakenSeq) {
      for (auto& [seq, k] : outcome)  // commands posted but never taken are superseded
        if (k == Outcome::Pending && seq != g.CmdSeq) k = Outcome::Aborted;
      g.TakenSeq = g.CmdSeq;
      if (g.ActiveSeq != 0 && kind_of[g.ActiveSeq] != E_GroupCmd::CmdReset && chance(0.5)) {  // taken over
        outcome[g.ActiveSeq] = Outcome::Aborted;
        g.ActiveSeq = 0;
      }
      if (g.ActiveSeq == 0 && chance(0.75)) {
        g.ActiveSeq = g.CmdSeq;
        outcome[g.CmdSeq] = Outcome::Active;
      } else {
        g.RejectSeq = g.CmdSeq;
        g.RejectID = chance(0.5) ? E_MotionError::ErrGroupBusy : E_MotionError::ErrPlanFailed;
        outcome[g.CmdSeq] = Outcome::Rejected;
        outcome_id[g.CmdSeq] = static_cast<int>(g.RejectID);
      }
    }
    if (g.ActiveSeq != 0) {
      if (chance(0.08)) {
        g.DoneSeq = g.ActiveSeq;
        outcome[g.ActiveSeq] = Outcome::Done;
        g.ActiveSeq = 0;
      } else if (chance(0.03)) {
        g.FailSeq = g.ActiveSeq;
        g.FailID = chance(0.5) ? E_MotionError::ErrFollowingError : E_MotionError::ErrEStop;
        outcome[g.ActiveSeq] = Outcome::Failed;
        outcome_id[g.ActiveSeq] = static_cast<int>(g.FailID);
        g.ActiveSeq = 0;
      } else if (kind_of[g.ActiveSeq] != E_GroupCmd::CmdReset && chance(0.02)) {  // dropped (power off)
        outcome[g.ActiveSeq] = Outcome::Aborted;
        g.ActiveSeq = 0;
      }
    }
    if (chance(0.05)) random_state();
  }
  return r;
}

}  // namespace deltaplc::reliability
