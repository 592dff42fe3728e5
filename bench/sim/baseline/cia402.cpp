// FROZEN COPY for bench/sim/bench_plant_step.cpp only: sim/…/plant/cia402.cpp as of commit c165459 (before the
// speed work of issue 5), namespace renamed to plant_baseline, so that one benchmark run can compare
// the old and the current plant. Not used by anything else; do not edit.
#include "cia402.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace deltaplc::sim::plant_baseline {

using namespace cia402;

const char* to_string(DriveState s) {
  switch (s) {
    case DriveState::not_ready_to_switch_on: return "Not ready to switch on";
    case DriveState::switch_on_disabled: return "Switch on disabled";
    case DriveState::ready_to_switch_on: return "Ready to switch on";
    case DriveState::switched_on: return "Switched on";
    case DriveState::operation_enabled: return "Operation enabled";
    case DriveState::quick_stop_active: return "Quick stop active";
    case DriveState::fault_reaction_active: return "Fault reaction active";
    case DriveState::fault: return "Fault";
  }
  return "?";
}

std::uint16_t statusword_state_bits(DriveState s) {
  switch (s) {
    case DriveState::not_ready_to_switch_on: return 0x0000;  // x0xx 0000
    case DriveState::switch_on_disabled: return 0x0040;      // x1xx 0000
    case DriveState::ready_to_switch_on: return 0x0021;      // x01x 0001
    case DriveState::switched_on: return 0x0023;             // x01x 0011
    case DriveState::operation_enabled: return 0x0027;       // x01x 0111
    case DriveState::quick_stop_active: return 0x0007;       // x00x 0111
    case DriveState::fault_reaction_active: return 0x000F;   // x0xx 1111
    case DriveState::fault: return 0x0008;                   // x0xx 1000
  }
  return 0;
}

DriveState decode_statusword(std::uint16_t sw) {
  switch (sw & 0x004F) {
    case 0x0000: return DriveState::not_ready_to_switch_on;
    case 0x0040: return DriveState::switch_on_disabled;
    case 0x000F: return DriveState::fault_reaction_active;
    case 0x0008: return DriveState::fault;
    default: break;
  }
  switch (sw & 0x006F) {
    case 0x0021: return DriveState::ready_to_switch_on;
    case 0x0023: return DriveState::switched_on;
    case 0x0027: return DriveState::operation_enabled;
    case 0x0007: return DriveState::quick_stop_active;
    default: break;
  }
  return DriveState::not_ready_to_switch_on;
}

Cia402Drive::Cia402Drive(const DriveParams& params, double rated_torque, double rad_per_count)
    : p_(params), rated_torque_(rated_torque), rad_per_count_(rad_per_count) {
  if (p_.quick_stop_option_code != 0 && p_.quick_stop_option_code != 2 && p_.quick_stop_option_code != 6)
    throw std::invalid_argument("Cia402Drive: quick_stop_option_code must be 0, 2 or 6");
  if (!(rated_torque > 0.0) || !(rad_per_count > 0.0))
    throw std::invalid_argument("Cia402Drive: rated torque and resolution must be positive");
  if (p_.init_cycles < 0 || p_.fault_reaction_cycles < 0 || p_.max_torque > 32767)
    throw std::invalid_argument("Cia402Drive: bad cycle counts or max torque");
}

Cia402Drive::Command Cia402Drive::decode(std::uint16_t cw) {
  if (cw & kCwFaultReset) return Command::none;  // commands need bit 7 = 0
  if (!(cw & kCwEnableVoltage)) return Command::disable_voltage;   // 0xxx xx0x
  if (!(cw & kCwQuickStop)) return Command::quick_stop;            // 0xxx x01x
  if (!(cw & kCwSwitchOn)) return Command::shutdown;               // 0xxx x110
  if (!(cw & kCwEnableOperation)) return Command::switch_on;       // 0xxx 0111 (= disable operation)
  return Command::switch_on_enable_operation;                      // 0xxx 1111 (= enable operation)
}

void Cia402Drive::enter(DriveState s) {
  state_ = s;
  cycles_in_state_ = 0;
  time_in_state_ = 0.0;
}

std::uint16_t Cia402Drive::torque_limit() const {
  return limit_injected_ ? std::min(injected_limit_, p_.max_torque) : p_.max_torque;
}

void Cia402Drive::inject_fault(std::uint16_t error_code, bool persistent) {
  fault_pending_ = true;
  pending_code_ = error_code;
  fault_persistent_ = persistent;
}

void Cia402Drive::clear_fault_condition() {
  fault_pending_ = false;
  fault_persistent_ = false;
}

void Cia402Drive::inject_torque_limit(std::uint16_t permille) {
  limit_injected_ = true;
  injected_limit_ = permille;
}

void Cia402Drive::clear_torque_limit() { limit_injected_ = false; }

DriveCommand Cia402Drive::cycle(const RxPdo& rx, const AxisSensors& s, double dt) {
  ++cycles_in_state_;
  time_in_state_ += dt;
  const std::uint16_t cw = rx.controlword;
  const bool reset_edge = (cw & kCwFaultReset) && !(last_controlword_ & kCwFaultReset);
  last_controlword_ = cw;
  tp_function_ = rx.touch_probe_function;
  if (rx.modes_of_operation == kModeCyclicSyncTorque) mode_display_ = kModeCyclicSyncTorque;
  // every other mode request is not taken over: the display keeps the last supported mode

  // transition 13: a fault in any state but Fault reaction active / Fault
  if (fault_pending_) {
    if (state_ != DriveState::fault_reaction_active && state_ != DriveState::fault) {
      error_code_ = pending_code_;
      enter(DriveState::fault_reaction_active);
      if (p_.fault_reaction_cycles == 0) enter(DriveState::fault);  // 14 at once
    }
    fault_pending_ = false;
  }

  const Command c = decode(cw);
  const double v = static_cast<double>(s.velocity_counts) * rad_per_count_;  // drive's own velocity
  switch (state_) {
    case DriveState::not_ready_to_switch_on:
      if (cycles_in_state_ >= p_.init_cycles) enter(DriveState::switch_on_disabled);  // 1
      break;
    case DriveState::switch_on_disabled:
      if (c == Command::shutdown) enter(DriveState::ready_to_switch_on);  // 2
      break;
    case DriveState::ready_to_switch_on:
      if (c == Command::switch_on) {
        enter(DriveState::switched_on);  // 3
      } else if (c == Command::switch_on_enable_operation) {
        enter(DriveState::switched_on);  // 3, then 4 at once
        enter(DriveState::operation_enabled);
      } else if (c == Command::disable_voltage || c == Command::quick_stop) {
        enter(DriveState::switch_on_disabled);  // 7
      }
      break;
    case DriveState::switched_on:
      if (c == Command::switch_on_enable_operation) enter(DriveState::operation_enabled);  // 4
      else if (c == Command::shutdown) enter(DriveState::ready_to_switch_on);             // 6
      else if (c == Command::disable_voltage || c == Command::quick_stop)
        enter(DriveState::switch_on_disabled);  // 10
      break;
    case DriveState::operation_enabled:
      if (c == Command::switch_on) enter(DriveState::switched_on);                // 5
      else if (c == Command::shutdown) enter(DriveState::ready_to_switch_on);     // 8
      else if (c == Command::disable_voltage) enter(DriveState::switch_on_disabled);  // 9
      else if (c == Command::quick_stop) {
        enter(DriveState::quick_stop_active);  // 11
        qs_count_ = s.position_counts;
        if (p_.quick_stop_option_code == 0) enter(DriveState::switch_on_disabled);  // 12 at once
      }
      break;
    case DriveState::quick_stop_active:
      if (c == Command::disable_voltage) {
        enter(DriveState::switch_on_disabled);  // 12
      } else if (p_.quick_stop_option_code == 6 && c == Command::switch_on_enable_operation) {
        enter(DriveState::operation_enabled);  // 16
      } else if (p_.quick_stop_option_code == 2 &&
                 (std::abs(v) < p_.standstill_velocity || time_in_state_ >= p_.quick_stop_timeout - 1e-9)) {
        enter(DriveState::switch_on_disabled);  // 12: the stop is finished
      }
      break;
    case DriveState::fault_reaction_active:
      if (cycles_in_state_ >= p_.fault_reaction_cycles) enter(DriveState::fault);  // 14
      break;
    case DriveState::fault:
      if (reset_edge && !fault_persistent_) {  // 15
        error_code_ = kErrorNone;
        enter(DriveState::switch_on_disabled);
      }
      break;
  }

  DriveCommand out;
  limiting_ = false;
  const double limit = static_cast<double>(torque_limit());
  if (state_ == DriveState::operation_enabled) {
    out.power_stage = true;
    if (mode_display_ == kModeCyclicSyncTorque) {
      const double t = static_cast<double>(rx.target_torque);
      limiting_ = std::abs(t) > limit;
      out.torque = std::clamp(t, -limit, limit) * 1e-3 * rated_torque_;
    }
  } else if (state_ == DriveState::quick_stop_active) {
    out.power_stage = true;
    const double brake_limit = std::min(limit, static_cast<double>(p_.quick_stop_torque)) * 1e-3 * rated_torque_;
    const double dq = static_cast<double>(wrap_to_int32(static_cast<std::int64_t>(s.position_counts) - qs_count_)) *
                      rad_per_count_;
    const double t = -p_.quick_stop_damping * (v + p_.quick_stop_hold_bandwidth * dq);
    limiting_ = std::abs(t) > brake_limit;
    out.torque = std::clamp(t, -brake_limit, brake_limit);
  }
  return out;
}

void Cia402Drive::update_touch_probe(std::uint16_t f, const AxisSensors& s) {
  if (!(f & kTpEnable)) {
    tp_status_ = 0;
    return;
  }
  tp_status_ |= kTpsEnabled;
  if (!(f & kTpPositiveEdge)) {
    tp_status_ &= static_cast<std::uint16_t>(~kTpsPositiveEdgeStored);
    return;
  }
  if (s.index_latched && ((f & kTpContinuous) || !(tp_status_ & kTpsPositiveEdgeStored))) {
    tp_value_ = s.index_latch_count;
    tp_status_ |= kTpsPositiveEdgeStored;
  }
}

void Cia402Drive::publish(const AxisSensors& s) {
  std::uint16_t sw = statusword_state_bits(state_);
  if (state_ != DriveState::not_ready_to_switch_on) sw |= kSwVoltageEnabled | kSwRemote;
  if (state_ == DriveState::operation_enabled || state_ == DriveState::quick_stop_active) {
    if (limiting_ || s.saturated) sw |= kSwInternalLimitActive;
  }
  if (state_ == DriveState::operation_enabled && mode_display_ == kModeCyclicSyncTorque)
    sw |= kSwCstTargetTorqueUsed;
  update_touch_probe(tp_function_, s);

  tx_.statusword = sw;
  tx_.modes_of_operation_display = mode_display_;
  tx_.position_actual_value = s.position_counts;
  tx_.velocity_actual_value = s.velocity_counts;
  const double permille = std::nearbyint(s.motor_torque / rated_torque_ * 1e3);
  tx_.torque_actual_value = static_cast<std::int16_t>(std::clamp(permille, -32768.0, 32767.0));
  tx_.digital_inputs = (s.negative_limit ? kDiNegativeLimit : 0u) | (s.positive_limit ? kDiPositiveLimit : 0u) |
                       (s.index ? kDiHomeSwitch : 0u);
  tx_.error_code = error_code_;
  tx_.touch_probe_status = tp_status_;
  tx_.touch_probe_pos1_pos_value = tp_value_;
}

}  // namespace deltaplc::sim::plant_baseline
