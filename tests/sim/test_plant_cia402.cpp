// CiA 402 drive model: state machine (every standard transition, illegal commands ignored),
// statusword patterns, torque only in Operation enabled / CST, torque limits, quick stop, faults,
// touch probe.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "deltaplc/sim/plant/cia402.hpp"

namespace deltaplc::sim::plant {
namespace {

using S = DriveState;
namespace c4 = cia402;
constexpr double kRated = 36.358;
constexpr double kRes = 2.0 * 3.14159265358979323846 / (16.0 * 131072.0);
constexpr double kDt = 125e-6;

struct Rig {
  explicit Rig(DriveParams p = {}, BrakeParams b = BrakeParams{false}) : drive(p, kRated, kRes, b) {
    drive.publish(sensors);
  }
  DriveCommand cycle(std::uint16_t cw, std::int16_t torque = 0, std::int8_t mode = c4::kModeCyclicSyncTorque) {
    rx.controlword = cw;
    rx.target_torque = torque;
    rx.modes_of_operation = mode;
    last = drive.cycle(rx, sensors, kDt);
    drive.publish(sensors);
    return last;
  }
  [[nodiscard]] S state() const { return drive.state(); }
  [[nodiscard]] std::uint16_t sw() const { return drive.txpdo().statusword; }
  Cia402Drive drive;
  AxisSensors sensors{};
  RxPdo rx{};
  DriveCommand last{};
};

/// Drive `r` (fresh, init_cycles = 1) into state s with standard commands.
void reach(Rig& r, S s) {
  r.cycle(c4::kDisableVoltage);  // 1: Not ready → Switch on disabled
  ASSERT_EQ(r.state(), S::switch_on_disabled);
  if (s == S::switch_on_disabled) return;
  if (s == S::fault || s == S::fault_reaction_active) {
    r.drive.inject_fault(c4::kErrorOverCurrent);
    r.cycle(c4::kDisableVoltage);
    ASSERT_EQ(r.state(), S::fault_reaction_active);
    if (s == S::fault) {
      while (r.state() == S::fault_reaction_active) r.cycle(c4::kDisableVoltage);
      ASSERT_EQ(r.state(), S::fault);
    }
    return;
  }
  r.cycle(c4::kShutdown);
  ASSERT_EQ(r.state(), S::ready_to_switch_on);
  if (s == S::ready_to_switch_on) return;
  r.cycle(c4::kSwitchOn);
  ASSERT_EQ(r.state(), S::switched_on);
  if (s == S::switched_on) return;
  r.cycle(c4::kEnableOperation);
  ASSERT_EQ(r.state(), S::operation_enabled);
  if (s == S::operation_enabled) return;
  r.cycle(c4::kQuickStop);
  ASSERT_EQ(r.state(), S::quick_stop_active);
}

// Statusword patterns (CiA 402 table: masks 0x4F / 0x6F) and the full words this model sends:
// bit 4 voltage enabled and bit 9 remote after initialisation, bit 12 in CST while enabled.
TEST(Cia402, StatuswordPatterns) {
  EXPECT_EQ(c4::kShutdown, 0x06);
  EXPECT_EQ(c4::kSwitchOn, 0x07);
  EXPECT_EQ(c4::kEnableOperation, 0x0F);
  EXPECT_EQ(c4::kQuickStop, 0x02);
  EXPECT_EQ(c4::kDisableVoltage, 0x00);
  EXPECT_EQ(c4::kFaultReset, 0x80);
  const std::vector<std::tuple<S, std::uint16_t, std::uint16_t, std::uint16_t>> table = {
      // state, mask, value (standard), full word of this model
      {S::not_ready_to_switch_on, 0x4F, 0x00, 0x0000}, {S::switch_on_disabled, 0x4F, 0x40, 0x0250},
      {S::ready_to_switch_on, 0x6F, 0x21, 0x0231},     {S::switched_on, 0x6F, 0x23, 0x0233},
      {S::operation_enabled, 0x6F, 0x27, 0x1237},      {S::quick_stop_active, 0x6F, 0x07, 0x0217},
      {S::fault_reaction_active, 0x4F, 0x0F, 0x021F},  {S::fault, 0x4F, 0x08, 0x0218},
  };
  for (const auto& [state, mask, value, word] : table) {
    DriveParams p;
    p.quick_stop_option_code = 6;
    p.fault_reaction_cycles = 3;
    Rig r(p);
    if (state == S::not_ready_to_switch_on) {
      EXPECT_EQ(r.state(), state);  // power-on, before the first cycle
    } else {
      reach(r, state);
    }
    ASSERT_EQ(r.state(), state);
    EXPECT_EQ(r.sw() & mask, value) << to_string(state);
    EXPECT_EQ(r.sw(), word) << to_string(state);
    EXPECT_EQ(decode_statusword(r.sw()), state);
    EXPECT_EQ(statusword_state_bits(state) & mask, value);
  }
}

// Every (state, command) pair against the CiA 402 state table: the listed transitions happen
// (2–12, 15, 16 and the combined 3 + 4), everything else is ignored. QSA with option 6 (so that 16
// exists); bit 7 set masks every command ("0x86" is not a shutdown).
TEST(Cia402, TransitionTable) {
  const std::vector<std::pair<std::string, std::uint16_t>> cmds = {
      {"shutdown", 0x06}, {"switch on / disable operation", 0x07}, {"enable operation", 0x0F},
      {"disable voltage", 0x00}, {"quick stop", 0x02}, {"fault reset", 0x80}, {"shutdown+bit7", 0x86},
      {"enable+bit7", 0x8F}, {"disable voltage (other bits)", 0x0D}, {"quick stop (bit 0, 3)", 0x0B}};
  //                              0x06                    0x07               0x0F                  0x00                  0x02                 0x80                 0x86  0x8F 0x0D 0x0B
  const std::map<S, std::vector<S>> expect = {
      {S::switch_on_disabled, {S::ready_to_switch_on, S::switch_on_disabled, S::switch_on_disabled, S::switch_on_disabled, S::switch_on_disabled, S::switch_on_disabled, S::switch_on_disabled, S::switch_on_disabled, S::switch_on_disabled, S::switch_on_disabled}},
      {S::ready_to_switch_on, {S::ready_to_switch_on, S::switched_on, S::operation_enabled, S::switch_on_disabled, S::switch_on_disabled, S::ready_to_switch_on, S::ready_to_switch_on, S::ready_to_switch_on, S::switch_on_disabled, S::switch_on_disabled}},
      {S::switched_on, {S::ready_to_switch_on, S::switched_on, S::operation_enabled, S::switch_on_disabled, S::switch_on_disabled, S::switched_on, S::switched_on, S::switched_on, S::switch_on_disabled, S::switch_on_disabled}},
      {S::operation_enabled, {S::ready_to_switch_on, S::switched_on, S::operation_enabled, S::switch_on_disabled, S::quick_stop_active, S::operation_enabled, S::operation_enabled, S::operation_enabled, S::switch_on_disabled, S::quick_stop_active}},
      {S::quick_stop_active, {S::quick_stop_active, S::quick_stop_active, S::operation_enabled, S::switch_on_disabled, S::quick_stop_active, S::quick_stop_active, S::quick_stop_active, S::quick_stop_active, S::switch_on_disabled, S::quick_stop_active}},
      {S::fault, {S::fault, S::fault, S::fault, S::fault, S::fault, S::switch_on_disabled, S::switch_on_disabled, S::switch_on_disabled, S::fault, S::fault}},
  };
  int checked = 0;
  for (const auto& [from, results] : expect) {
    ASSERT_EQ(results.size(), cmds.size());
    for (std::size_t k = 0; k < cmds.size(); ++k) {
      DriveParams p;
      p.quick_stop_option_code = 6;
      Rig r(p);
      reach(r, from);
      ASSERT_EQ(r.state(), from);
      r.cycle(cmds[k].second);
      EXPECT_EQ(r.state(), results[k]) << "from " << to_string(from) << " with " << cmds[k].first << ": got "
                                       << to_string(r.state());
      EXPECT_EQ(decode_statusword(r.sw()), r.state());
      ++checked;
    }
  }
  EXPECT_EQ(checked, 60);
}

// Transitions 0, 1: Not ready to switch on at power-on, Switch on disabled after init_cycles; no
// command is obeyed meanwhile.
TEST(Cia402, PowerOnInitialisation) {
  DriveParams p;
  p.init_cycles = 3;
  Rig r(p);
  EXPECT_EQ(r.state(), S::not_ready_to_switch_on);
  EXPECT_EQ(r.sw(), 0x0000);
  r.cycle(c4::kShutdown);
  EXPECT_EQ(r.state(), S::not_ready_to_switch_on);
  r.cycle(c4::kEnableOperation, 500);
  EXPECT_EQ(r.state(), S::not_ready_to_switch_on);
  EXPECT_FALSE(r.last.power_stage);
  r.cycle(c4::kShutdown);
  EXPECT_EQ(r.state(), S::switch_on_disabled);
  r.cycle(c4::kShutdown);
  EXPECT_EQ(r.state(), S::ready_to_switch_on);
}

// Transitions 13, 14 from every state; Fault reaction active lasts fault_reaction_cycles; commands are
// ignored during it; 15 on the reset EDGE only; the error code is latched until the reset.
TEST(Cia402, FaultFromEveryStateAndReset) {
  for (S from : {S::not_ready_to_switch_on, S::switch_on_disabled, S::ready_to_switch_on, S::switched_on,
                 S::operation_enabled, S::quick_stop_active}) {
    DriveParams p;
    p.quick_stop_option_code = 6;
    p.fault_reaction_cycles = 2;
    p.init_cycles = from == S::not_ready_to_switch_on ? 100 : 1;
    Rig r(p);
    if (from != S::not_ready_to_switch_on) reach(r, from);
    ASSERT_EQ(r.state(), from);
    EXPECT_EQ(r.drive.txpdo().error_code, 0);
    r.drive.inject_fault(c4::kErrorDcLinkOverVoltage);
    r.cycle(c4::kEnableOperation, 800);  // 13
    EXPECT_EQ(r.state(), S::fault_reaction_active) << to_string(from);
    EXPECT_FALSE(r.last.power_stage);
    EXPECT_EQ(r.last.torque, 0.0);
    EXPECT_EQ(r.drive.txpdo().error_code, c4::kErrorDcLinkOverVoltage);
    r.cycle(c4::kFaultReset);  // ignored while reacting
    EXPECT_EQ(r.state(), S::fault_reaction_active);
    r.cycle(c4::kFaultReset);  // 14 after 2 cycles
    EXPECT_EQ(r.state(), S::fault);
    EXPECT_EQ(r.sw() & 0x4F, 0x08);
    r.cycle(c4::kFaultReset);  // bit 7 still high: no edge
    EXPECT_EQ(r.state(), S::fault);
    r.cycle(c4::kShutdown);
    EXPECT_EQ(r.state(), S::fault);
    r.cycle(c4::kFaultReset);  // 15 on the edge
    EXPECT_EQ(r.state(), S::switch_on_disabled);
    EXPECT_EQ(r.drive.txpdo().error_code, 0);
    r.cycle(c4::kFaultReset);  // held: nothing
    EXPECT_EQ(r.state(), S::switch_on_disabled);
    r.cycle(c4::kShutdown);
    EXPECT_EQ(r.state(), S::ready_to_switch_on);
  }
}

// A persistent fault condition cannot be reset until it clears; a fault while in Fault is ignored.
TEST(Cia402, PersistentFault) {
  Rig r;
  reach(r, S::operation_enabled);
  r.drive.inject_fault(c4::kErrorEncoder, true);
  r.cycle(c4::kEnableOperation);
  r.cycle(c4::kEnableOperation);
  ASSERT_EQ(r.state(), S::fault);
  EXPECT_EQ(r.drive.txpdo().error_code, c4::kErrorEncoder);
  r.cycle(0);
  r.cycle(c4::kFaultReset);
  EXPECT_EQ(r.state(), S::fault);
  r.drive.clear_fault_condition();
  r.cycle(0);
  r.cycle(c4::kFaultReset);
  EXPECT_EQ(r.state(), S::switch_on_disabled);
}

// Torque only in Operation enabled with CST displayed; the power stage is on only in Operation
// enabled and Quick stop active.
TEST(Cia402, TorqueOnlyInOperationEnabled) {
  for (S s : {S::switch_on_disabled, S::ready_to_switch_on, S::switched_on, S::operation_enabled,
              S::quick_stop_active, S::fault_reaction_active, S::fault}) {
    DriveParams p;
    p.quick_stop_option_code = 6;
    p.fault_reaction_cycles = 5;
    Rig r(p);
    reach(r, s);
    const std::uint16_t hold = s == S::quick_stop_active ? c4::kQuickStop
                               : s == S::operation_enabled ? c4::kEnableOperation
                               : s == S::switched_on ? c4::kSwitchOn
                               : s == S::ready_to_switch_on ? c4::kShutdown
                                                            : c4::kDisableVoltage;
    const DriveCommand c = r.cycle(hold, 500);
    ASSERT_EQ(r.state(), s);
    if (s == S::operation_enabled) {
      EXPECT_TRUE(c.power_stage);
      EXPECT_DOUBLE_EQ(c.torque, 0.5 * kRated);
      EXPECT_TRUE(r.sw() & c4::kSwCstTargetTorqueUsed);
    } else {
      EXPECT_EQ(c.power_stage, s == S::quick_stop_active) << to_string(s);
      EXPECT_EQ(c.torque, 0.0) << to_string(s);  // QSA at rest: zero braking torque
      EXPECT_FALSE(r.sw() & c4::kSwCstTargetTorqueUsed);
    }
  }
}

// Only CST (10) is implemented: other mode requests are not taken over (display unchanged), and
// without CST displayed Operation enabled gives zero torque.
TEST(Cia402, OnlyCyclicSynchronousTorqueMode) {
  Rig r;
  r.cycle(0, 0, 8);  // CSP requested
  r.cycle(c4::kShutdown, 0, 8);
  r.cycle(c4::kEnableOperation, 0, 8);
  ASSERT_EQ(r.state(), S::operation_enabled);
  EXPECT_EQ(r.drive.txpdo().modes_of_operation_display, 0);
  EXPECT_EQ(r.cycle(c4::kEnableOperation, 400, 8).torque, 0.0);
  EXPECT_TRUE(r.last.power_stage);
  EXPECT_EQ(r.cycle(c4::kEnableOperation, 400, 10).torque, 0.4 * kRated);
  EXPECT_EQ(r.drive.txpdo().modes_of_operation_display, 10);
  EXPECT_EQ(r.cycle(c4::kEnableOperation, 400, 9).torque, 0.4 * kRated);  // CSV not taken over
  EXPECT_EQ(r.drive.txpdo().modes_of_operation_display, 10);
}

// Target torque in ‰ of rated, clamped at 0x6072 max torque (1500 ‰ = 1.5 × rated) with the
// internal-limit bit; an injected saturation clamps lower.
TEST(Cia402, TorqueLimitAndSaturationInjection) {
  Rig r;
  reach(r, S::operation_enabled);
  EXPECT_DOUBLE_EQ(r.cycle(c4::kEnableOperation, -250).torque, -0.25 * kRated);
  EXPECT_FALSE(r.sw() & c4::kSwInternalLimitActive);
  EXPECT_DOUBLE_EQ(r.cycle(c4::kEnableOperation, 2000).torque, 1.5 * kRated);
  EXPECT_TRUE(r.sw() & c4::kSwInternalLimitActive);
  EXPECT_DOUBLE_EQ(r.cycle(c4::kEnableOperation, -32768).torque, -1.5 * kRated);
  r.drive.inject_torque_limit(300);
  EXPECT_EQ(r.drive.torque_limit(), 300);
  EXPECT_DOUBLE_EQ(r.cycle(c4::kEnableOperation, 1000).torque, 0.3 * kRated);
  EXPECT_TRUE(r.sw() & c4::kSwInternalLimitActive);
  EXPECT_DOUBLE_EQ(r.cycle(c4::kEnableOperation, -200).torque, -0.2 * kRated);
  EXPECT_FALSE(r.sw() & c4::kSwInternalLimitActive);
  r.drive.clear_torque_limit();
  EXPECT_DOUBLE_EQ(r.cycle(c4::kEnableOperation, 1000).torque, 1.0 * kRated);
}

// Quick stop brakes against the drive's own velocity (and holds position); option 2 goes to
// Switch on disabled at standstill or after the timeout; option 0 removes torque at once.
TEST(Cia402, QuickStopOptions) {
  {
    Rig r;  // option 2
    reach(r, S::operation_enabled);
    r.sensors.velocity_counts = 200000;  // ≈ 0.6 rad/s at the joint
    r.cycle(c4::kQuickStop);
    ASSERT_EQ(r.state(), S::quick_stop_active);
    const DriveCommand c = r.cycle(c4::kQuickStop);
    EXPECT_TRUE(c.power_stage);
    EXPECT_NEAR(c.torque, -50.0 * 200000 * kRes, 1e-9);
    r.sensors.position_counts = 10000;  // moved on: the hold term adds −D·ωh·Δq
    EXPECT_NEAR(r.cycle(c4::kQuickStop).torque, -50.0 * (200000 * kRes + 10.0 * 10000 * kRes), 1e-9);
    r.sensors.velocity_counts = 100000000;  // huge: the brake saturates at quick_stop_torque
    EXPECT_NEAR(r.cycle(c4::kQuickStop).torque, -1.5 * kRated, 1e-12);
    EXPECT_TRUE(r.sw() & c4::kSwInternalLimitActive);
    r.sensors.velocity_counts = 10;  // standstill (< 0.05 rad/s)
    r.cycle(c4::kQuickStop);
    EXPECT_EQ(r.state(), S::switch_on_disabled);  // 12
    EXPECT_FALSE(r.last.power_stage);
  }
  {
    DriveParams p;
    p.quick_stop_timeout = 10 * kDt;
    Rig r(p);  // option 2, never standing still: the timeout ends the stop
    reach(r, S::operation_enabled);
    r.sensors.velocity_counts = 1000000;
    int n = 0;
    r.cycle(c4::kQuickStop);
    while (r.state() == S::quick_stop_active && n < 100) {
      r.cycle(c4::kQuickStop);
      ++n;
    }
    EXPECT_EQ(r.state(), S::switch_on_disabled);
    EXPECT_EQ(n, 10);
  }
  {
    DriveParams p;
    p.quick_stop_option_code = 6;
    Rig r(p);
    reach(r, S::operation_enabled);
    r.cycle(c4::kQuickStop);
    for (int k = 0; k < 50; ++k) r.cycle(c4::kQuickStop);
    EXPECT_EQ(r.state(), S::quick_stop_active);  // stays
    r.cycle(c4::kEnableOperation, 100);  // 16
    EXPECT_EQ(r.state(), S::operation_enabled);
    EXPECT_DOUBLE_EQ(r.last.torque, 0.1 * kRated);
  }
  {
    DriveParams p;
    p.quick_stop_option_code = 0;
    Rig r(p);
    reach(r, S::operation_enabled);
    r.sensors.velocity_counts = 200000;
    r.cycle(c4::kQuickStop);
    EXPECT_EQ(r.state(), S::switch_on_disabled);
    EXPECT_FALSE(r.last.power_stage);
  }
  DriveParams bad;
  bad.quick_stop_option_code = 5;
  EXPECT_THROW(Cia402Drive(bad, kRated, kRes), std::invalid_argument);
}

// Holding brake (default BrakeParams: release 50 ms = 400 cycles, engage 30 ms = 240 cycles),
// as the drive switches it; statusword bit 14 shows it engaged.
TEST(Cia402Brake, EngagedFromPowerOnReleasedOnlyAfterTheReleaseDelay) {
  Rig r({}, BrakeParams{});
  EXPECT_TRUE(r.drive.brake_engaged());
  EXPECT_TRUE(r.sw() & c4::kSwBrakeEngaged);
  r.cycle(c4::kDisableVoltage);
  r.cycle(c4::kShutdown);
  r.cycle(c4::kSwitchOn);
  EXPECT_TRUE(r.drive.brake_engaged());
  int n = 0;
  while (r.cycle(c4::kEnableOperation, 500), r.state() != S::operation_enabled && n < 1000) {
    ++n;
    ASSERT_EQ(r.state(), S::switched_on);
    ASSERT_TRUE(r.last.brake_engaged);
    ASSERT_FALSE(r.last.power_stage);
    ASSERT_EQ(r.last.torque, 0.0);
    ASSERT_EQ(r.sw() & 0x6F, 0x23);  // shows Switched on
  }
  EXPECT_EQ(n, 400);
  EXPECT_FALSE(r.last.brake_engaged);   // open from the cycle that enters Operation enabled
  EXPECT_DOUBLE_EQ(r.last.torque, 0.5 * kRated);
  EXPECT_EQ(r.sw(), 0x1237);            // no bit 14
  // Ready → 0x000F (3 + 4): also waits in Switched on; a command in between cancels the release
  Rig q({}, BrakeParams{});
  reach(q, S::ready_to_switch_on);
  for (int k = 0; k < 200; ++k) q.cycle(c4::kEnableOperation);
  EXPECT_EQ(q.state(), S::switched_on);
  q.cycle(c4::kSwitchOn);  // disable operation: no longer enabling, the coil is off again
  for (int k = 0; k < 399; ++k) q.cycle(c4::kEnableOperation);
  EXPECT_EQ(q.state(), S::switched_on);  // the delay started afresh
  q.cycle(c4::kEnableOperation);
  q.cycle(c4::kEnableOperation);
  EXPECT_EQ(q.state(), S::operation_enabled);
}

TEST(Cia402Brake, ControlledStopHoldsUntilTheBrakeGripsFaultCutsThePowerAtOnce) {
  for (std::uint16_t cw : {c4::kDisableVoltage, c4::kShutdown, c4::kDisableOperation}) {
    Rig r({}, BrakeParams{});
    reach(r, S::switched_on);
    while (r.state() != S::operation_enabled) r.cycle(c4::kEnableOperation, 300);
    r.cycle(c4::kEnableOperation, 300);
    r.cycle(cw, 0);  // the state changes at once ...
    EXPECT_NE(r.state(), S::operation_enabled);
    for (int k = 0; k < 239; ++k) {  // ... but the last torque is held while the brake engages
      ASSERT_TRUE(r.last.power_stage);
      ASSERT_FALSE(r.last.brake_engaged);
      ASSERT_NEAR(r.last.torque, 0.3 * kRated, 1e-12);  // still, at the same count: feed-forward only
      r.cycle(cw, 0);
    }
    EXPECT_TRUE(r.last.power_stage);
    r.cycle(cw, 0);
    EXPECT_TRUE(r.last.brake_engaged);  // 240 cycles = 30 ms
    EXPECT_FALSE(r.last.power_stage);
    EXPECT_TRUE(r.sw() & c4::kSwBrakeEngaged);
  }
  // fault reaction: power off at once, the brake grips 30 ms later
  Rig f({}, BrakeParams{});
  reach(f, S::switched_on);
  while (f.state() != S::operation_enabled) f.cycle(c4::kEnableOperation, 300);
  f.drive.inject_fault(c4::kErrorOverCurrent);
  int n = 0;
  for (f.cycle(c4::kEnableOperation, 300); !f.last.brake_engaged && n < 1000; f.cycle(c4::kEnableOperation, 300)) {
    ++n;
    ASSERT_FALSE(f.last.power_stage);
  }
  EXPECT_EQ(n, 240);
  EXPECT_EQ(f.state(), S::fault);
}

// Quick stop option 2 with a brake: braking with the coil on; at standstill the coil goes off and
// the drive stays in Quick stop active, holding, until the brake grips; then Switch on disabled.
TEST(Cia402Brake, QuickStopEndsWhenTheBrakeGrips) {
  Rig r({}, BrakeParams{});
  reach(r, S::switched_on);
  while (r.state() != S::operation_enabled) r.cycle(c4::kEnableOperation);
  r.sensors.velocity_counts = 200000;
  r.cycle(c4::kQuickStop);
  for (int k = 0; k < 100; ++k) {
    r.cycle(c4::kQuickStop);
    ASSERT_EQ(r.state(), S::quick_stop_active);
    ASSERT_FALSE(r.last.brake_engaged);  // moving: the drive brakes, not the brake
  }
  r.sensors.velocity_counts = 10;  // standstill
  int n = 0;
  for (r.cycle(c4::kQuickStop); r.state() == S::quick_stop_active && n < 1000; r.cycle(c4::kQuickStop)) {
    ++n;
    ASSERT_TRUE(r.last.power_stage);
  }
  EXPECT_EQ(r.state(), S::switch_on_disabled);
  EXPECT_EQ(n, 240);  // the first cycle after the brake gripped (cycle 240 after standstill)
  EXPECT_TRUE(r.last.brake_engaged);
  EXPECT_FALSE(r.last.power_stage);
}

// TxPDO values: torque actual in ‰ (rounded), position/velocity copied from the encoder, digital
// inputs bit 0 / 1 / 2 from the switches and the index.
TEST(Cia402, TxPdoFromSensors) {
  Rig r;
  r.sensors.position_counts = -123456;
  r.sensors.velocity_counts = 987654;
  r.sensors.motor_torque = 0.6 * kRated + 0.0004 * kRated;  // 600.4 ‰
  r.sensors.negative_limit = true;
  r.sensors.index = true;
  r.cycle(0);
  EXPECT_EQ(r.drive.txpdo().position_actual_value, -123456);
  EXPECT_EQ(r.drive.txpdo().velocity_actual_value, 987654);
  EXPECT_EQ(r.drive.txpdo().torque_actual_value, 600);
  EXPECT_EQ(r.drive.txpdo().digital_inputs, c4::kDiNegativeLimit | c4::kDiHomeSwitch);
  r.sensors.negative_limit = false;
  r.sensors.positive_limit = true;
  r.sensors.index = false;
  r.sensors.motor_torque = -1.5 * kRated;
  r.cycle(0);
  EXPECT_EQ(r.drive.txpdo().digital_inputs, c4::kDiPositiveLimit);
  EXPECT_EQ(r.drive.txpdo().torque_actual_value, -1500);
}

// Touch probe 1 on the index: first-event mode keeps the first latch until re-armed, continuous mode
// takes every one; disabling clears the status.
TEST(Cia402, TouchProbeOnIndex) {
  Rig r;
  const auto latch = [&](std::int32_t count, std::uint16_t function) {
    r.sensors.index_latched = true;
    r.sensors.index_latch_count = count;
    r.rx.touch_probe_function = function;
    r.drive.cycle(r.rx, r.sensors, kDt);
    r.drive.publish(r.sensors);
    r.sensors.index_latched = false;
  };
  const std::uint16_t first = c4::kTpEnable | c4::kTpPositiveEdge;
  latch(111, 0);  // disabled: nothing stored
  EXPECT_EQ(r.drive.txpdo().touch_probe_status, 0);
  r.rx.touch_probe_function = first;
  r.drive.cycle(r.rx, r.sensors, kDt);
  r.drive.publish(r.sensors);
  EXPECT_EQ(r.drive.txpdo().touch_probe_status, c4::kTpsEnabled);
  latch(222, first);
  EXPECT_EQ(r.drive.txpdo().touch_probe_status, c4::kTpsEnabled | c4::kTpsPositiveEdgeStored);
  EXPECT_EQ(r.drive.txpdo().touch_probe_pos1_pos_value, 222);
  latch(333, first);  // first event only
  EXPECT_EQ(r.drive.txpdo().touch_probe_pos1_pos_value, 222);
  latch(444, c4::kTpEnable);  // edge sampling off: re-arm
  EXPECT_EQ(r.drive.txpdo().touch_probe_status, c4::kTpsEnabled);
  latch(555, first);
  EXPECT_EQ(r.drive.txpdo().touch_probe_pos1_pos_value, 555);
  latch(666, first | c4::kTpContinuous);
  EXPECT_EQ(r.drive.txpdo().touch_probe_pos1_pos_value, 666);
  latch(777, first | c4::kTpContinuous);
  EXPECT_EQ(r.drive.txpdo().touch_probe_pos1_pos_value, 777);
  latch(888, 0);
  EXPECT_EQ(r.drive.txpdo().touch_probe_status, 0);
}

}  // namespace
}  // namespace deltaplc::sim::plant
