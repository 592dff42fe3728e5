// deltaplc-runtime front end: the deltaplc controller (plc/, CONFIGURATION C_DeltaPlc) on the
// simulated Delta robot (PlantIo), with the host side an HMI would be: it writes G_HostCmd and
// reads G_HostStatus (and the PLCopen blocks' answers) through online access, once per I/O cycle,
// and measures what the PLC cannot see (tracking error against the plant's true platform
// position, the motors' true torque). It never computes control itself.
//
// Host sequence with --auto: Power → (PowerOn, Standby) Home → (Home.Done) Auto with P1/P2/
// height/period/dwell/cycles → (MoveCmd.Done) done. A command the PLC refuses ends the sequence
// (exit status 3). Shutdown: Stop (FB_GroupStop, on the path) → at rest: Power off → drives
// disabled by the PLC → the runtime writes the safe (all-zero) outputs.
//
// The globals of the generated code are process-wide: building a DeltaApplication resets them to
// their initial values, so one may follow another in the same process (never two at a time).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "deltaplc/canopen/cli_io.hpp"
#include "deltaplc/runtime/plant_io.hpp"
#include "hosted_application.hpp"

namespace deltaplc::runtime::cli {

using Vec3 = std::array<double, 3>;

struct DeltaOptions {
  bool simulated_plant = true;  // --io sim; false: --io none (no I/O: drives never answer)
  bool auto_sequence = false;   // --auto: power up, home, pick-and-place
  Vec3 pick{0.15, 0.0, 0.75};   // P1, m
  Vec3 place{-0.15, 0.0, 0.75}; // P2, m
  double height = 0.025;        // lift, m
  double motion_time = 0.0;     // stroke time, s (0 = time-optimal)
  double dwell = 0.05;          // at each end, s
  int cycles = 0;               // round trips (0 = until stopped)
  double stop_time = 0.0;       // controlled stop (0 = the PLC's default)
  std::optional<Vec3> initial_joints;  // plant start pose, rad (default: the origin's)
  bool friction = true;                // plant joint friction
  std::int64_t estop_at_ns = -1;       // open the e-stop circuit at this task time (-1: never)
  std::string bus_io;                  // --io socketcan:IFACE | canopen-sim (runtime/canopen/cli_io.hpp)
  canopen::BusCliOptions bus;          // --can-* options
};

// Host sequencer steps.
enum class HostStep : std::uint8_t { Idle, PowerUp, Homing, Auto, Done, Refused, Aborted, Stopping, PoweringOff, Off };
const char* to_string(HostStep s) noexcept;

// The parameters of FB_MovePickPlace in G_HostCmd, resolved once. write() — P1/P2 in m (null: keep
// the taught ones), lift in m, stroke time in s (0 = time-optimal), dwell in s, cycles (0 = endless)
// — stores them at once (Variable::store): only from the I/O task's thread between two cycles
// (io_cycle_done), where the runtime applies queued online writes itself, so it is the same as a
// queued write without the queue's lock or a lookup by name. The runtime's own --auto sequence and
// the LCM bridge's AUTO command, before the Auto edge.
struct AutoRequestVars {
  explicit AutoRequestVars(const VariableTable& vars);
  void write(const double* p1, const double* p2, double height, double motion_time, double dwell,
             std::int32_t cycles) const;
  const Variable *p1[3], *p2[3], *height, *motion_time, *dwell, *cycles;
};

// What the host last read from G_HostStatus (enumerations as their integer values).
struct GroupStatus {
  int state = 0;   // E_GroupState
  int phase = 0;   // E_RobotPhase
  bool power_on = false, homed = false, ready = false, estop = false;
  int error_id = 0;      // E_MotionError of the group
  int cmd_error_id = 0;  // last refused / failed host command
  Vec3 pos{}, cmd_pos{}; // PLC's measured and commanded platform position, m
  Vec3 torque{};         // joint torques the PLC sent, N·m
  int cycles_done = 0;
  std::uint32_t motion_cycles = 0;
  double plan_t = 0.0, plan_af = 0.0;
};

struct Transition {
  std::int64_t t_ns;  // task time of the cycle that reported it
  int state;          // E_GroupState
  int phase;          // E_RobotPhase
};

struct CommandError {
  std::int64_t t_ns;
  std::string block;  // "Home", "Move", "Jog", "Stop", "Reset"
  int error_id;       // E_MotionError
};

struct DeltaMetrics {
  // |commanded − true platform position| in PhaseAuto, sampled at every I/O cycle (m).
  double track_max = 0.0, track_sum = 0.0;
  std::uint64_t track_samples = 0;
  double peak_torque = 0.0;       // largest |joint torque| the motors applied (plant), N·m
  double peak_torque_auto = 0.0;  // the same in PhaseAuto only
  std::uint64_t error_stops = 0;  // entries into GroupErrorStop
  std::vector<CommandError> command_errors;  // rising edges of any block's Error
  std::uint64_t nonfinite_torque = 0;  // cycles with a non-finite G_HostStatus.Torque (must stay 0)
  std::int64_t ready_at_ns = -1;       // first PhaseReady
  double track_mean() const noexcept { return track_samples ? track_sum / static_cast<double>(track_samples) : 0.0; }
};

class DeltaApplication final : public HostedApplication {
 public:
  static constexpr double kRatedTorque = 36.358;  // N·m at the joint (sim drive: 1000 ‰)

  explicit DeltaApplication(DeltaOptions options = {});
  ~DeltaApplication() override;

  // runtime::Application / HostedApplication
  Configuration& configuration() override;
  bool adopt_configuration(std::unique_ptr<Configuration>& c) override;  // --app delta --app-file
  // Downloads only with the group disabled or at rest in standby (GroupDisabled, GroupStandby).
  std::optional<std::string> download_refusal(OnlineAccess& online) override;
  void add_options(CommandLine& cl) override;
  IoDriver& io_driver() override;
  SimulatedPlant* plant() override;
  void check_options() override;
  void prepare(Runtime& rt) override;
  void begin_controlled_stop(OnlineAccess& online) override;
  bool controlled_stop_done(OnlineAccess& online) override;
  void on_fault(const FaultReport& r) override;
  void on_fault_acknowledged() override;  // the host side runs again (heartbeat, sequence)
  void io_cycle_done(OnlineAccess& online, std::int64_t release_ns) override;
  std::string status_line(const Runtime& rt) override;
  std::string summary_json(const Runtime& rt) override;
  std::string summary_text(const Runtime& rt) override;
  bool finished() const override;
  std::string controlled_stop_problem() const override;
  int exit_status() const override;

  // For tests and tools.
  const DeltaOptions& options() const noexcept { return opt_; }
  PlantIo* plant_io() noexcept { return io_.get(); }  // nullptr with --io none (until io_driver())
  canopen::BusIo* bus_io() noexcept { return bus_.get(); }  // --io socketcan:IFACE / canopen-sim, else nullptr
  HostStep host_step() const noexcept { return step_.load(); }
  const GroupStatus& status() const noexcept { return st_; }
  const DeltaMetrics& metrics() const noexcept { return m_; }
  const std::vector<Transition>& transitions() const noexcept { return transitions_; }
  // Called at the end of every io_cycle_done (after the host's own work): tests inject faults or
  // check the outputs just written (plant_io()->last_outputs()).
  std::function<void(DeltaApplication&, OnlineAccess&, std::int64_t release_ns)> on_cycle;

  static const char* state_name(int e_group_state) noexcept;
  static const char* phase_name(int e_robot_phase) noexcept;
  static const char* error_name(int e_motion_error) noexcept;

 private:
  struct Plc;   // the generated configuration and the resolved online variables
  void make_driver();
  const sim::plant::Plant* truth_plant() const;  // the simulated plant (--io sim, canopen-sim), else nullptr
  void read_status(OnlineAccess& online);
  void sequence(OnlineAccess& online, std::int64_t t);
  void watch_answers(std::int64_t t);

  DeltaOptions opt_;
  std::unique_ptr<Plc> plc_;
  std::unique_ptr<PlantIo> io_;
  std::unique_ptr<canopen::BusIo> bus_;  // --io socketcan:IFACE / canopen-sim
  NullIoDriver null_io_;
  // Written by the I/O task's thread (and begin_controlled_stop between cycles), read by the
  // front end's thread on the real-time clock.
  std::atomic<HostStep> step_{HostStep::Idle};
  std::atomic<bool> stop_requested_{false};
  bool cmd_busy_seen_ = false;  // the running command was seen Busy (else an Error is a refusal)
  GroupStatus st_;
  std::array<std::atomic<double>, 3> truth_{};  // the plant's platform position at the last I/O cycle, m
  DeltaMetrics m_;
  std::vector<Transition> transitions_;
  std::array<bool, 5> error_seen_{};  // last Error output per block
  std::int64_t now_ns_ = 0;
  std::uint32_t heartbeat_ = 0;
  std::atomic<bool> faulted_{false};  // set by the faulting thread, cleared by acknowledge_fault()'s
  int refused_error_ = 0;
  int stop_error_ = 0;  // ErrorID of a Stop the PLC refused while the robot moved
};

std::unique_ptr<HostedApplication> make_delta_application();

}  // namespace deltaplc::runtime::cli
