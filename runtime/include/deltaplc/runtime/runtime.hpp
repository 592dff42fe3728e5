// deltaplc-runtime: runs a compiled CONFIGURATION by its task table.
//
// Cycle of a task (both clocks):
//   [I/O task]  driver.read_inputs(image); image -> located %I variables          (input latch)
//   [I/O task]  queued one-shot writes
//               forced values
//               iec::set_now(release time); configuration.run_task(task)         (program)
//               forced values
//   [I/O task]  located %Q and %M variables -> image; driver.write_outputs(image) (output write)
// The I/O task is the highest-priority cyclic task (ties: the shorter interval, then the first):
// it alone exchanges the image (like a CODESYS bus cycle task); the other tasks use the located
// variables as ordinary memory. %M variables are published to the memory area (for drivers and
// HMIs to read), never latched back: two variables at one %M address do not alias. iec::now() is the release time since start, so timers count task
// time, not jitter.
//
// SINGLE tasks without INTERVAL: the I/O task samples each trigger (TaskSpec::trigger) at the end of
// its cycle; a rising edge releases the task once at that time (an edge while the previous release
// has not run yet is counted as skipped). The trigger is not evaluated when an INTERVAL is given.
//
// Scheduling: task k is released at k * interval. A cycle that ends after its next release is an
// overrun: the missed releases are skipped and counted, the next cycle starts at the first release
// after the end — never back-to-back catch-up cycles.
//
// Watchdog (per task): a cycle longer than its limit, or `overrun_limit` overruns in a row, puts
// the runtime in the fault state: the application's safe_outputs() is applied to the output area
// and written, on_fault() is called, no program runs any more (the I/O task keeps exchanging the
// image with the frozen safe outputs) until acknowledge_fault().
//
// Clocks: Simulated (default) — deterministic, single thread (the caller's), releases interleave by
// release time then priority, a cycle takes zero simulated time unless inject_exec_time() says
// otherwise, the plant is advanced between cycles; optionally paced to the wall clock.
// Realtime — one thread per task sleeping with clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME),
// SCHED_FIFO and mlockall when permitted (otherwise a warning and a degraded mode), timer slack
// 1 ns, /dev/cpu_dma_latency held at 0, plus a watchdog thread that catches hung cycles; a
// simulated plant (virtual commissioning) is advanced to the wall clock by the I/O task before it
// reads the inputs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "deltaplc/runtime/application.hpp"
#include "deltaplc/runtime/configuration.hpp"
#include "deltaplc/runtime/io.hpp"
#include "deltaplc/runtime/online.hpp"
#include "deltaplc/runtime/stats.hpp"
#include "deltaplc/runtime/variables.hpp"

namespace deltaplc::runtime {

enum class Clock : std::uint8_t { Simulated, Realtime };

struct Watchdog {
  bool enabled = true;
  std::int64_t limit_ns = 0;  // 0: the task's interval
  int overrun_limit = 3;      // consecutive overruns that fault; 0: overruns never fault
};

struct RuntimeOptions {
  Clock clock = Clock::Simulated;
  bool pace = false;  // simulated clock: sleep so that simulated time follows the wall clock

  // Real-time clock.
  int rt_priority = 80;      // SCHED_FIFO priority of the highest-priority task (lower ones: -1 each)
  int cpu = -1;              // pin every task thread to this CPU; -1: no pinning
  bool lock_memory = true;   // mlockall(MCL_CURRENT | MCL_FUTURE)
  bool cpu_dma_latency = true;  // hold /dev/cpu_dma_latency at 0 us while running (no deep C-states)
  std::int64_t start_delay_ns = 10'000'000;     // first release after start()
  std::int64_t monitor_period_ns = 2'000'000;   // watchdog thread poll period
  std::size_t stack_bytes = 1 << 20;            // per task thread (locked with the rest)

  Watchdog watchdog;                        // default for every task (set_watchdog for one)
  bool stop_on_program_fault = false;       // a program fault (DIV by 0 ...) is a fault, not a count
  std::int64_t free_running_interval_ns = 10'000'000;  // the default task (programs without WITH)
  std::string io_task;                      // name of the I/O task; "" = highest priority
  std::size_t min_image_bytes = 0;          // each area at least this big (drivers may need more)
  std::size_t max_forces = 64;
  std::size_t write_queue_capacity = 64;
  std::function<void(const std::string&)> log;  // warnings and notices; default: stderr
};

// What start() obtained from the OS.
struct RealtimeStatus {
  bool memory_locked = false;
  bool sched_fifo = false;   // every task thread runs under SCHED_FIFO
  bool timer_slack = false;  // PR_SET_TIMERSLACK 1 accepted by every task thread
  bool pinned = false;
  bool cpu_dma_latency = false;  // deep idle states held off
  // With a simulated plant: I/O cycles that found the plant more than 100 ms behind the wall clock
  // (simulated as 100 ms).
  std::uint64_t plant_gaps_clamped = 0;
  bool degraded() const noexcept { return !memory_locked || !sched_fifo; }
  std::vector<std::string> warnings;
};

struct CycleInfo {
  std::size_t task;
  std::uint64_t cycle;       // program cycle number of the task (0-based)
  std::int64_t release_ns;   // task clock (since start)
  std::int64_t start_ns;     // actual start on the same clock
};

// Test and measurement hook, called in the cycle (keep it short unless you mean to be late).
class CycleObserver {
 public:
  virtual ~CycleObserver() = default;
  virtual void cycle_started(const CycleInfo&) {}   // after the input latch and the forces
  virtual void cycle_finished(const CycleInfo&) {}  // after the program, before the output write
};

struct ShutdownReport {
  bool controlled_stop_done = false;  // the application confirmed the stop before the timeout
  bool skipped_for_fault = false;     // the runtime was in the fault state: no controlled stop
  std::int64_t controlled_stop_ns = 0;
  bool outputs_safe = false;
  bool drives_disabled = false;
};

class Runtime {
 public:
  // Builds the variable table, the I/O map and the task table. Throws std::invalid_argument for a
  // configuration the runtime cannot host (a located variable whose type does not fit its address).
  Runtime(Application& app, IoDriver& driver, RuntimeOptions options = {});
  ~Runtime();  // stops the task threads
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  // --- task table
  std::size_t task_count() const noexcept;
  const TaskSpec& task(std::size_t i) const;
  std::optional<std::size_t> find_task(std::string_view name) const;
  std::size_t io_task() const noexcept;
  bool scheduled(std::size_t task) const;      // cyclic (false: a SINGLE task without interval)
  bool triggered(std::size_t task) const;      // a SINGLE task without interval, run per rising edge
  std::int64_t period_ns(std::size_t task) const;  // as scheduled (the default task: free-running interval)
  void set_watchdog(std::size_t task, const Watchdog& w);  // before start() (or between sim steps)
  Watchdog watchdog(std::size_t task) const;  // limit_ns resolved
  TaskStatistics statistics(std::size_t task) const;  // a copy; consistent when not running

  // --- simulated clock
  void run_for(std::int64_t ns);  // every release in [now, now + ns), then now += ns
  bool step();                    // the next release only (now = its start); false if nothing is scheduled
  std::int64_t now_ns() const noexcept;  // simulated: the simulated time; real-time: since the epoch
  void set_plant(SimulatedPlant* plant) noexcept;
  void inject_exec_time(std::size_t task, std::int64_t ns);  // the task's next cycle lasts ns (simulated)

  // --- real-time clock
  void start();
  void stop();  // joins the threads (each wakes at its next release)
  bool running() const noexcept;
  const RealtimeStatus& realtime_status() const noexcept;

  // --- graceful shutdown (both clocks): controlled stop, stop, safe outputs, drives disabled
  ShutdownReport shutdown(std::int64_t controlled_stop_timeout_ns);

  // --- faults
  bool faulted() const noexcept;
  std::optional<FaultReport> fault() const;
  std::uint64_t safe_output_writes() const noexcept;  // times the safe outputs were applied
  void acknowledge_fault();  // leave the fault state: programs run again from their current state

  const VariableTable& variables() const noexcept;
  OnlineAccess& online() noexcept;
  const IoImage& image() const noexcept;
  const RuntimeOptions& options() const noexcept;
  void set_observer(CycleObserver* observer) noexcept;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// Durations for options and the CLI: "20s", "1.5s", "500ms", "250us", "100ns", "2m", "1h" or an
// IEC literal T#1s500ms. Throws BadValue.
std::int64_t parse_duration(std::string_view text);
std::string format_duration(std::int64_t ns);  // "1.500 s", "250.0 us" ...

}  // namespace deltaplc::runtime
