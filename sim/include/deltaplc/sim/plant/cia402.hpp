// deltaplc::sim::plant — a CiA 402 (IEC 61800-7-201) servo drive in cyclic synchronous torque mode,
// modelled at the level of its object dictionary values. No bus code: the PDOs are plain structs that
// a fieldbus layer (the later SocketCAN issue) copies to and from the wire.
//
// Objects and units (as CiA 402 defines them; "‰" = per mille of the rated torque 0x6076):
//   RxPDO  0x6040 controlword, 0x6071 target torque (INTEGER16, ‰), 0x6060 modes of operation
//          (INTEGER8), 0x60B8 touch probe function (UNSIGNED16)
//   TxPDO  0x6041 statusword, 0x6061 modes of operation display, 0x6064 position actual value
//          (INTEGER32, encoder counts, motor shaft, 131072 per motor revolution), 0x606C velocity
//          actual value (INTEGER32, counts/s), 0x6077 torque actual value (INTEGER16, ‰),
//          0x60FD digital inputs (UNSIGNED32: bit 0 negative limit switch, bit 1 positive limit switch,
//          bit 2 home switch = the encoder's index signal), 0x603F error code (UNSIGNED16),
//          0x60B9 touch probe status, 0x60BA touch probe 1 positive-edge position (counts)
// The rated torque refers to the joint (output) side, 36.358 N·m: the reducer is ideal, so ‰ of the
// motor's rated torque and ‰ of the rated output torque are the same number.
//
// State machine: the standard one (transitions 0 … 16, see Cia402Drive::cycle). Commands are decoded
// from controlword bits 0–3 and 7 with the standard table; bit 7 = 1 masks every command except the
// fault reset, which acts on the 0 → 1 edge. A command with no transition from the current state is
// ignored. Torque is produced only in Operation enabled with modes of operation display = 10 (CST);
// in every other state the power stage is off (zero torque at once), except Quick stop active.
//
// Quick stop (decision, 0x605A): the drive BRAKES with its own velocity loop to zero speed rather than
// just removing torque, because a Delta robot falls under gravity when torque is removed:
//   τ = clamp(−D·(q̇ + ωh·(q − q_qs)), ± quick_stop_torque),
// q̇ and q from its own encoder (velocity actual value, counts since entering Quick stop active),
// i.e. a PI velocity loop that also holds the axis against gravity once stopped.
// quick_stop_option_code 2 (default, as in most drives): brake until |q̇| < standstill_velocity (or
// quick_stop_timeout), then Switch on disabled (torque off — without a brake the arms then fall).
// 6: brake and stay in Quick stop active (holding). 0: remove torque at once, Switch on disabled.
// Fault reaction (0x605E = 0): the power stage is switched off at once; the drive shows Fault reaction
// active for fault_reaction_cycles cycles, then Fault.
//
// Holding brake (BrakeParams, if present; decision, as drives with brake control do it): the drive
// powers the brake coil (releases the brake) only in Operation enabled, in Quick stop active while
// it brakes (and while it holds, option 6), and while transition 4 waits for the brake; the brake
// opens release_delay after the coil is powered and grips engage_delay after it is switched off
// (brake_engaged() is that mechanical state, the drive's timing model of the brake).
//  * Enable (4): the drive stays in Switched on, power stage off, until the brake is open, then enters
//    Operation enabled: torque is never commanded into a closed brake, and a controller that waits
//    for Operation enabled (as it must) needs no other change.
//  * Controlled stop (5, 8, 9 from Operation enabled; the end of a quick stop, 12): the new state is
//    shown at once (option 2: Quick stop active until the brake grips, then 12), but the power stage
//    stays on with the quick-stop hold loop at the angle where the stop began until the brake grips
//    (after 5, 8, 9 with the last applied torque as feed-forward, so the gravity load stays carried).
//  * Fault reaction (13) and quick stop option 0: power stage off at once; the arm is free during the
//    engage delay, then the brake catches it (slipping at its kinetic torque if it still moves).
// Statusword bit 14 (manufacturer-specific) = the holding brake is engaged. Without a brake
// (present = false) the drive behaves exactly as without this paragraph.
#pragma once

#include <cstdint>

#include "deltaplc/sim/plant/delta_robot.hpp"

namespace deltaplc::sim::plant {

namespace cia402 {

// 0x6040 controlword bits
inline constexpr std::uint16_t kCwSwitchOn = 1u << 0;
inline constexpr std::uint16_t kCwEnableVoltage = 1u << 1;
inline constexpr std::uint16_t kCwQuickStop = 1u << 2;  ///< active LOW: 0 requests a quick stop
inline constexpr std::uint16_t kCwEnableOperation = 1u << 3;
inline constexpr std::uint16_t kCwFaultReset = 1u << 7;

// Controlword values of the standard commands (bits not listed are 0).
inline constexpr std::uint16_t kShutdown = 0x0006;
inline constexpr std::uint16_t kSwitchOn = 0x0007;
inline constexpr std::uint16_t kSwitchOnEnableOperation = 0x000F;
inline constexpr std::uint16_t kDisableVoltage = 0x0000;
inline constexpr std::uint16_t kQuickStop = 0x0002;
inline constexpr std::uint16_t kDisableOperation = 0x0007;
inline constexpr std::uint16_t kEnableOperation = 0x000F;
inline constexpr std::uint16_t kFaultReset = 0x0080;  ///< acts on the 0 → 1 edge of bit 7

// 0x6041 statusword bits
inline constexpr std::uint16_t kSwReadyToSwitchOn = 1u << 0;
inline constexpr std::uint16_t kSwSwitchedOn = 1u << 1;
inline constexpr std::uint16_t kSwOperationEnabled = 1u << 2;
inline constexpr std::uint16_t kSwFault = 1u << 3;
inline constexpr std::uint16_t kSwVoltageEnabled = 1u << 4;
inline constexpr std::uint16_t kSwQuickStop = 1u << 5;  ///< active LOW: 0 while a quick stop is active
inline constexpr std::uint16_t kSwSwitchOnDisabled = 1u << 6;
inline constexpr std::uint16_t kSwWarning = 1u << 7;
inline constexpr std::uint16_t kSwRemote = 1u << 9;
inline constexpr std::uint16_t kSwTargetReached = 1u << 10;
inline constexpr std::uint16_t kSwInternalLimitActive = 1u << 11;  ///< the torque is being limited
inline constexpr std::uint16_t kSwCstTargetTorqueUsed = 1u << 12;  ///< CST: target torque is the input
inline constexpr std::uint16_t kSwBrakeEngaged = 1u << 14;  ///< manufacturer-specific: holding brake engaged

// 0x6060 / 0x6061
inline constexpr std::int8_t kModeNone = 0;
inline constexpr std::int8_t kModeCyclicSyncTorque = 10;

// 0x60FD digital inputs
inline constexpr std::uint32_t kDiNegativeLimit = 1u << 0;
inline constexpr std::uint32_t kDiPositiveLimit = 1u << 1;
inline constexpr std::uint32_t kDiHomeSwitch = 1u << 2;  ///< here: the encoder's index signal

// 0x60B8 touch probe function / 0x60B9 touch probe status (touch probe 1, trigger = index)
inline constexpr std::uint16_t kTpEnable = 1u << 0;
inline constexpr std::uint16_t kTpContinuous = 1u << 1;  ///< 0: first event only, 1: every event
inline constexpr std::uint16_t kTpPositiveEdge = 1u << 4;
inline constexpr std::uint16_t kTpsEnabled = 1u << 0;
inline constexpr std::uint16_t kTpsPositiveEdgeStored = 1u << 1;

// 0x603F error codes used by the model (CiA 301 / 402 emergency codes)
inline constexpr std::uint16_t kErrorNone = 0x0000;
inline constexpr std::uint16_t kErrorGeneric = 0x1000;
inline constexpr std::uint16_t kErrorOverCurrent = 0x2310;        ///< continuous over-current
inline constexpr std::uint16_t kErrorDcLinkOverVoltage = 0x3210;
inline constexpr std::uint16_t kErrorDeviceTemperature = 0x4210;  ///< excess temperature, device
inline constexpr std::uint16_t kErrorEncoder = 0x7305;            ///< incremental sensor 1 fault

}  // namespace cia402

enum class DriveState : std::uint8_t {
  not_ready_to_switch_on,
  switch_on_disabled,
  ready_to_switch_on,
  switched_on,
  operation_enabled,
  quick_stop_active,
  fault_reaction_active,
  fault,
};

[[nodiscard]] const char* to_string(DriveState s);
/// The state a statusword shows (standard masks 0x4F / 0x6F); not_ready_to_switch_on if none matches.
[[nodiscard]] DriveState decode_statusword(std::uint16_t statusword);
/// Bits 0, 1, 2, 3, 5, 6 of the statusword for a state (the other bits are 0).
[[nodiscard]] std::uint16_t statusword_state_bits(DriveState s);

/// Received by the drive each cycle (from the controller).
struct RxPdo {
  std::uint16_t controlword = 0;         ///< 0x6040
  std::int16_t target_torque = 0;        ///< 0x6071, ‰ of rated torque
  std::int8_t modes_of_operation = 0;    ///< 0x6060
  std::uint16_t touch_probe_function = 0;///< 0x60B8
};

/// Transmitted by the drive each cycle (to the controller).
struct TxPdo {
  std::uint16_t statusword = 0;                  ///< 0x6041
  std::int8_t modes_of_operation_display = 0;    ///< 0x6061
  std::int32_t position_actual_value = 0;        ///< 0x6064, counts
  std::int32_t velocity_actual_value = 0;        ///< 0x606C, counts/s
  std::int16_t torque_actual_value = 0;          ///< 0x6077, ‰ of rated torque
  std::uint32_t digital_inputs = 0;              ///< 0x60FD
  std::uint16_t error_code = 0;                  ///< 0x603F
  std::uint16_t touch_probe_status = 0;          ///< 0x60B9
  std::int32_t touch_probe_pos1_pos_value = 0;   ///< 0x60BA, counts
};

/// Drive configuration (SDO-configured objects in a real drive).
struct DriveParams {
  std::uint16_t max_torque = 1500;          ///< 0x6072, ‰: clamps the target torque
  std::int16_t quick_stop_option_code = 2;  ///< 0x605A: 0, 2 or 6 (see the header comment)
  double quick_stop_damping = 50.0;         ///< D of the quick-stop velocity loop (N·m·s/rad at the joint)
  double quick_stop_hold_bandwidth = 10.0;  ///< ωh of its integral (hold) part (1/s)
  std::uint16_t quick_stop_torque = 1500;   ///< limit of the quick-stop braking torque (‰)
  double standstill_velocity = 0.05;        ///< option 2: the stop is finished below this |q̇| (rad/s)
  double quick_stop_timeout = 1.0;          ///< option 2: finished after this long in any case (s, to 1 ns)
  int init_cycles = 1;                      ///< cycles in Not ready to switch on after power-on
  int fault_reaction_cycles = 1;            ///< cycles in Fault reaction active
};

/// What the drive tells its power stage for this cycle.
struct DriveCommand {
  double torque = 0.0;        ///< N·m at the joint
  bool power_stage = false;   ///< false: no torque at all
  bool brake_engaged = false; ///< the holding brake grips during this cycle (always false without one)
};

class Cia402Drive {
 public:
  /// rated_torque: N·m at the joint (0x6076 scaled by the gear ratio); rad_per_count: joint radians
  /// per encoder count (IncrementalEncoder::resolution()). Throws std::invalid_argument on a
  /// quick-stop option code other than 0, 2, 6 or non-positive scales. brake: the motor's holding
  /// brake (default: none); engaged from power-on.
  Cia402Drive(const DriveParams& params, double rated_torque, double rad_per_count,
              const BrakeParams& brake = BrakeParams{false});

  /// Start of a drive cycle: take the RxPDO (state machine, mode, touch probe set-up), given the
  /// sensors sampled at the end of the previous cycle; returns the command for the power stage.
  ///
  /// Transitions: 0 power-on → Not ready to switch on; 1 → Switch on disabled after init_cycles;
  /// 2 Shutdown: SOD → Ready; 3 Switch on: Ready → Switched on (with bit 3 set, 3 then 4 at once);
  /// 4 Enable operation: Switched on → Operation enabled; 5 Disable operation: OE → Switched on;
  /// 6 Shutdown: Switched on → Ready; 7 Disable voltage / Quick stop: Ready → SOD;
  /// 8 Shutdown: OE → Ready; 9 Disable voltage: OE → SOD; 10 Disable voltage / Quick stop:
  /// Switched on → SOD; 11 Quick stop: OE → Quick stop active; 12 Disable voltage, or the stop is
  /// finished (option 2; at once with option 0): QSA → SOD; 13 fault (any state but Fault) → Fault
  /// reaction active; 14 → Fault after fault_reaction_cycles; 15 Fault reset edge: Fault → SOD (only
  /// once the fault condition is gone); 16 Enable operation: QSA → OE (option 6 only).
  DriveCommand cycle(const RxPdo& rx, const AxisSensors& sensors, double dt);

  /// End of the cycle: the TxPDO from the sensors sampled after the step.
  void publish(const AxisSensors& sensors);

  [[nodiscard]] const TxPdo& txpdo() const { return tx_; }
  [[nodiscard]] DriveState state() const { return state_; }
  [[nodiscard]] const DriveParams& params() const { return p_; }
  /// The holding brake grips (mechanically, after its delays); false without a brake.
  [[nodiscard]] bool brake_engaged() const { return brake_engaged_; }
  /// The torque limit in force (‰): max_torque, or lower while a saturation fault is injected.
  [[nodiscard]] std::uint16_t torque_limit() const;

  // ---- fault injection ----
  /// A drive fault with this 0x603F code, taken at the next cycle. A persistent fault cannot be reset
  /// until clear_fault_condition(); a transient one is cleared by the fault reset.
  void inject_fault(std::uint16_t error_code, bool persistent = false);
  void clear_fault_condition();
  /// The drive saturates at `permille` (< max_torque) until clear_torque_limit().
  void inject_torque_limit(std::uint16_t permille);
  void clear_torque_limit();

 private:
  enum class Command : std::uint8_t {
    none, shutdown, switch_on, switch_on_enable_operation, disable_voltage, quick_stop,
  };
  static Command decode(std::uint16_t controlword);
  void enter(DriveState s);
  void update_touch_probe(std::uint16_t function, const AxisSensors& s);
  void update_brake(bool coil_on, double dt);  // the brake's mechanical state for this cycle
  [[nodiscard]] double hold_torque(const AxisSensors& s, double v, double limit, double feed_forward);

  DriveParams p_;
  double rated_torque_;
  double rad_per_count_;
  DriveState state_ = DriveState::not_ready_to_switch_on;
  int cycles_in_state_ = 0;
  double time_in_state_ = 0.0;
  std::uint16_t last_controlword_ = 0;
  std::int8_t mode_display_ = cia402::kModeNone;
  std::int32_t hold_count_ = 0;  // position actual value where the quick stop / controlled stop began
  BrakeParams brake_;
  bool brake_engaged_ = false;  // mechanical state
  bool coil_on_ = false;        // brake coil powered (release requested)
  double coil_time_ = 0.0;      // s since the coil last switched, at the start of this cycle
  bool qs_done_ = false;        // option 2: the quick stop has finished braking, the brake engages
  bool hold_on_engage_ = false; // controlled stop: hold with the power stage until the brake grips
  double last_torque_ = 0.0;    // N·m applied in the last Operation enabled cycle (the hold's feed-forward)
  bool limiting_ = false;
  std::uint16_t error_code_ = 0;
  bool fault_pending_ = false;
  std::uint16_t pending_code_ = 0;
  bool fault_persistent_ = false;
  std::uint16_t injected_limit_ = 0;
  bool limit_injected_ = false;
  std::uint16_t tp_function_ = 0;
  std::uint16_t tp_status_ = 0;
  std::int32_t tp_value_ = 0;
  TxPdo tx_{};
};

}  // namespace deltaplc::sim::plant
