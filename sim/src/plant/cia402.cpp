#include "deltaplc/sim/plant/cia402.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace deltaplc::sim::plant {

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

Cia402Drive::Cia402Drive(const DriveParams& params, double rated_torque, double rad_per_count,
                         const BrakeParams& brake)
    : p_(params), rated_torque_(rated_torque), rad_per_count_(rad_per_count), brake_(brake),
      brake_engaged_(brake.present) {
  if (p_.quick_stop_option_code != 0 && p_.quick_stop_option_code != 2 && p_.quick_stop_option_code != 6)
    throw std::invalid_argument("Cia402Drive: quick_stop_option_code must be 0, 2 or 6");
  if (!(rated_torque > 0.0) || !(rad_per_count > 0.0))
    throw std::invalid_argument("Cia402Drive: rated torque and resolution must be positive");
  if (p_.init_cycles < 0 || p_.fault_reaction_cycles < 0 || p_.max_torque > 32767)
    throw std::invalid_argument("Cia402Drive: bad cycle counts or max torque");
  if (brake_.present && !(brake_.engage_delay >= 0.0 && brake_.release_delay >= 0.0))
    throw std::invalid_argument("Cia402Drive: negative brake delays");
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
  if (s == DriveState::operation_enabled || s == DriveState::quick_stop_active) hold_on_engage_ = false;
  if (s == DriveState::quick_stop_active) qs_done_ = false;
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
      hold_on_engage_ = false;  // power stage off at once, the brake grips after its delay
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
        enter(DriveState::switched_on);  // 3, then 4 as soon as the brake is open (below)
      } else if (c == Command::disable_voltage || c == Command::quick_stop) {
        enter(DriveState::switch_on_disabled);  // 7
      }
      break;
    case DriveState::switched_on:
      // 4 (switch_on_enable_operation): below, once the brake is open
      if (c == Command::shutdown) enter(DriveState::ready_to_switch_on);             // 6
      else if (c == Command::disable_voltage || c == Command::quick_stop)
        enter(DriveState::switch_on_disabled);  // 10
      break;
    case DriveState::operation_enabled:
      if (c == Command::switch_on || c == Command::shutdown || c == Command::disable_voltage) {
        enter(c == Command::switch_on  ? DriveState::switched_on           // 5
              : c == Command::shutdown ? DriveState::ready_to_switch_on    // 8
                                       : DriveState::switch_on_disabled);  // 9
        hold_count_ = s.position_counts;  // controlled: hold here until the brake grips
        hold_on_engage_ = true;
      } else if (c == Command::quick_stop) {
        enter(DriveState::quick_stop_active);  // 11
        hold_count_ = s.position_counts;
        if (p_.quick_stop_option_code == 0) enter(DriveState::switch_on_disabled);  // 12 at once, torque off
      }
      break;
    case DriveState::quick_stop_active:
      if (c == Command::disable_voltage) {
        enter(DriveState::switch_on_disabled);  // 12
        hold_on_engage_ = true;
      } else if (p_.quick_stop_option_code == 6 && c == Command::switch_on_enable_operation) {
        enter(DriveState::operation_enabled);  // 16
      } else if (p_.quick_stop_option_code == 2) {
        if (std::abs(v) < p_.standstill_velocity || time_in_state_ >= p_.quick_stop_timeout - 1e-9)
          qs_done_ = true;  // the stop is finished: the brake engages (below), the loop holds meanwhile
        if (qs_done_ && !brake_.present) enter(DriveState::switch_on_disabled);  // 12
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

  // the brake coil, then transition 4 once the brake is open
  const bool enabling = state_ == DriveState::switched_on && c == Command::switch_on_enable_operation;
  update_brake(state_ == DriveState::operation_enabled || (state_ == DriveState::quick_stop_active && !qs_done_) ||
                   enabling,
               dt);
  if (enabling && !brake_engaged_) enter(DriveState::operation_enabled);  // 4
  if (state_ == DriveState::quick_stop_active && qs_done_ && brake_engaged_)
    enter(DriveState::switch_on_disabled);  // 12 on the cycle the brake grips
  if (brake_engaged_ || !brake_.present) hold_on_engage_ = false;

  DriveCommand out;
  out.brake_engaged = brake_engaged_;
  limiting_ = false;
  const double limit = static_cast<double>(torque_limit());
  if (state_ == DriveState::operation_enabled) {
    out.power_stage = true;
    if (mode_display_ == kModeCyclicSyncTorque) {
      const double t = static_cast<double>(rx.target_torque);
      limiting_ = std::abs(t) > limit;
      out.torque = std::clamp(t, -limit, limit) * 1e-3 * rated_torque_;
    }
    last_torque_ = out.torque;
  } else if (state_ == DriveState::quick_stop_active) {
    out.power_stage = true;
    out.torque = hold_torque(s, v, limit, 0.0);
  } else if (hold_on_engage_) {  // keeps the last torque (e.g. the gravity load) and holds the angle
    out.power_stage = true;
    out.torque = hold_torque(s, v, limit, last_torque_);
  }
  return out;
}

// The quick-stop velocity loop with its hold (integral) part about hold_count_, plus a feed-forward.
double Cia402Drive::hold_torque(const AxisSensors& s, double v, double limit, double feed_forward) {
  const double brake_limit = std::min(limit, static_cast<double>(p_.quick_stop_torque)) * 1e-3 * rated_torque_;
  const double dq = static_cast<double>(wrap_to_int32(static_cast<std::int64_t>(s.position_counts) - hold_count_)) *
                    rad_per_count_;
  const double t = feed_forward - p_.quick_stop_damping * (v + p_.quick_stop_hold_bandwidth * dq);
  limiting_ = std::abs(t) > brake_limit;
  return std::clamp(t, -brake_limit, brake_limit);
}

// coil_time_ is the time since the coil switched at the start of this cycle: the brake opens on the
// first cycle that begins release_delay after the coil was powered, grips engage_delay after it was cut.
void Cia402Drive::update_brake(bool coil_on, double dt) {
  if (!brake_.present) return;
  if (coil_on != coil_on_) {
    coil_on_ = coil_on;
    coil_time_ = 0.0;
  }
  const double delay = coil_on_ ? brake_.release_delay : brake_.engage_delay;
  if (brake_engaged_ == coil_on_ && coil_time_ >= delay - 1e-9) brake_engaged_ = !coil_on_;
  coil_time_ += dt;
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
  if (brake_engaged_) sw |= kSwBrakeEngaged;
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

}  // namespace deltaplc::sim::plant
