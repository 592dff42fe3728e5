// deltaplc-runtime: what a PLC application plugs into the runtime — its configuration and the
// hooks for the safe state, faults and the graceful shutdown.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <stc/iec_runtime.hpp>

#include "deltaplc/runtime/configuration.hpp"
#include "deltaplc/runtime/io.hpp"
#include "deltaplc/runtime/online.hpp"

namespace deltaplc::runtime {

enum class FaultCause : std::uint8_t {
  None,
  CycleTooLong,         // a cycle ended after running longer than the task's watchdog limit
  CycleHung,            // the watchdog thread found a cycle still running past the limit
  ConsecutiveOverruns,  // N cycles in a row ended after their next release
  ProgramFault          // the program raised a fault (only with stop_on_program_fault)
};
const char* to_string(FaultCause c) noexcept;

struct FaultReport {
  FaultCause cause = FaultCause::None;
  std::size_t task = 0;
  const char* task_name = "";
  std::uint64_t cycle = 0;       // program cycle number of the task (0-based)
  std::int64_t release_ns = 0;   // task clock of the faulting cycle
  std::int64_t exec_ns = 0;      // its duration (simulated clock: simulated duration)
  std::int64_t limit_ns = 0;     // the watchdog limit
  int overruns = 0;              // consecutive overruns (ConsecutiveOverruns)
  iec::Fault program_fault = iec::Fault::None;  // ProgramFault
  const char* file = nullptr;
  int line = 0;
};
std::string describe(const FaultReport& r);  // one line for logs

class Application {
 public:
  virtual ~Application() = default;
  virtual Configuration& configuration() = 0;

  // The safe state of the outputs — safe stop / torque off. Applied to the output area once per
  // fault (the area then stays frozen, the program does not run) and at shutdown. Called from the
  // thread that found the fault (a task, or the watchdog thread when a cycle hangs): no blocking.
  // Default: every output bit and word 0.
  virtual void safe_outputs(IoImage& image) { image.clear(IoArea::Output); }
  // After the safe outputs of a fault were written (same thread, same rules).
  virtual void on_fault(const FaultReport&) {}
  // After acknowledge_fault() left the fault state (the caller's thread): programs run again.
  virtual void on_fault_acknowledged() {}

  // Graceful shutdown: 1. ask the program to bring the machine to a controlled stop (e.g. set a
  // stop request); 2. the runtime keeps cycling until controlled_stop_done() (polled between
  // cycles) or the timeout; 3. tasks stop, the safe outputs are written; 4. drives_disabled().
  virtual void begin_controlled_stop(OnlineAccess&) {}
  virtual bool controlled_stop_done(OnlineAccess&) { return true; }
  virtual void drives_disabled() {}

  // The host side of the application (an HMI sequencer, measurements): called after every cycle
  // of the I/O task, after its output write — also in the fault state — from the I/O task's thread
  // (simulated clock: before the plant is advanced to the next release). `release_ns` is the
  // cycle's task clock. Part of the cycle's time budget on the real-time clock: keep it short;
  // talk to the program through OnlineAccess (writes reach it at the next cycle, like an HMI's).
  virtual void io_cycle_done(OnlineAccess&, std::int64_t /*release_ns*/) {}
};

// An application around an stc-generated configuration struct C. Base lets a front end add its
// own virtuals (the CLI's HostedApplication).
template <class C, class Base = Application>
class StcApplication : public Base {
 public:
  Configuration& configuration() override { return config_; }
  C& program() noexcept { return config_.instance(); }

 private:
  StcConfiguration<C> config_;
};

}  // namespace deltaplc::runtime
