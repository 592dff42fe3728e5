#include "deltaplc/runtime/runtime.hpp"

#include <pthread.h>
#include <semaphore.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include "forcing.hpp"
#include "os.hpp"

namespace deltaplc::runtime {

namespace {

struct IoBinding {
  void* var;
  std::uint32_t offset;
  std::uint8_t bytes;
  std::int8_t bit;  // -1: not a bit
};

void latch(const IoBinding& b, const std::uint8_t* area) noexcept {
  if (b.bit >= 0) *static_cast<bool*>(b.var) = ((area[b.offset] >> b.bit) & 1u) != 0;
  else std::memcpy(b.var, area + b.offset, b.bytes);
}

void publish(const IoBinding& b, std::uint8_t* area) noexcept {
  if (b.bit >= 0) {
    const std::uint8_t m = static_cast<std::uint8_t>(1u << b.bit);
    area[b.offset] = static_cast<std::uint8_t>(*static_cast<const bool*>(b.var) ? (area[b.offset] | m) : (area[b.offset] & ~m));
  } else {
    std::memcpy(area + b.offset, b.var, b.bytes);
  }
}

void default_log(const std::string& s) { std::fprintf(stderr, "deltaplc-runtime: %s\n", s.c_str()); }

}  // namespace

const char* to_string(FaultCause c) noexcept {
  switch (c) {
    case FaultCause::None: return "none";
    case FaultCause::CycleTooLong: return "cycle too long";
    case FaultCause::CycleHung: return "cycle hung";
    case FaultCause::ConsecutiveOverruns: return "consecutive overruns";
    case FaultCause::ProgramFault: return "program fault";
  }
  return "?";
}

std::string describe(const FaultReport& r) {
  std::string s = std::string(to_string(r.cause)) + " in task " + r.task_name + " (cycle " + std::to_string(r.cycle) +
                  ", released at " + format_duration(r.release_ns) + ")";
  switch (r.cause) {
    case FaultCause::CycleTooLong:
      s += ": ran " + format_duration(r.exec_ns) + ", limit " + format_duration(r.limit_ns);
      break;
    case FaultCause::CycleHung:
      s += ": still running after " + format_duration(r.exec_ns) + ", limit " + format_duration(r.limit_ns);
      break;
    case FaultCause::ConsecutiveOverruns: s += ": " + std::to_string(r.overruns) + " overruns in a row"; break;
    case FaultCause::ProgramFault:
      s += std::string(": ") + iec::to_string(r.program_fault);
      if (r.file) s += std::string(" at ") + r.file + ":" + std::to_string(r.line);
      break;
    case FaultCause::None: break;
  }
  return s;
}

// ================================================================================= Impl
struct Runtime::Impl {
  struct Task {
    std::size_t index = 0;
    TaskSpec spec;
    bool scheduled = false;  // cyclic: released every `period`
    std::int64_t period = 0;
    // SINGLE without INTERVAL: released once per rising edge of spec.trigger, which the I/O task
    // samples at the end of each of its cycles (last_trigger is the I/O task's previous sample).
    bool triggered = false;
    bool last_trigger = false;
    std::atomic<bool> pending{false};  // released, not yet run
    sem_t wake{};                      // real-time: posted on each release (and by stop())
    bool wake_init = false;
    Watchdog wd;
    int fifo_priority = 0;

    std::atomic<std::uint64_t> cycles{0}, overruns{0}, skipped{0}, idle{0}, program_faults{0};
    iec::Fault first_fault = iec::Fault::None;
    const char* first_fault_file = nullptr;
    int first_fault_line = 0;
    LatencyHistogram exec, jitter;

    std::int64_t next_release = 0;
    int consecutive = 0;
    std::int64_t injected = 0;

    // real-time
    pthread_t thread{};
    bool thread_started = false;
    std::atomic<std::int64_t> busy_since{0};  // monotonic start of the running cycle, 0 when idle
    std::atomic<std::int64_t> busy_release{0};
    std::string fifo_error, slack_error, pin_error;
    Impl* owner = nullptr;
  };

  Application& app;
  Configuration& config;
  IoDriver& driver;
  RuntimeOptions opt;
  std::vector<TaskSpec> specs;
  std::size_t unknown_type_entries = 0;  // table entries left out: a type code from a newer stc
  VariableTable vars;
  IoImage image;
  detail::ForceTable forces;
  detail::WriteQueue writes;
  OnlineAccess online;
  std::vector<IoBinding> in_bindings, out_bindings, mem_bindings;
  std::vector<std::unique_ptr<Task>> tasks;
  std::size_t io_task = std::numeric_limits<std::size_t>::max();
  CycleObserver* observer = nullptr;
  SimulatedPlant* plant = nullptr;

  // simulated clock
  std::int64_t sim_now = 0;
  std::int64_t plant_time = 0;
  bool pace_started = false;
  std::int64_t pace_epoch = 0;

  // real-time clock
  std::atomic<bool> stop_flag{false};
  std::atomic<int> ready{0};
  bool running = false;
  std::int64_t epoch = 0;
  std::int64_t stopped_at = 0;
  bool memory_locked = false;
  int dma_latency_fd = -1;
  RealtimeStatus status;
  pthread_t monitor{};
  bool monitor_started = false;
  std::string monitor_fifo_error;

  // faults and the I/O arbitration
  std::atomic<int> fault_state{0};  // 0 running, 1 being recorded, 2 faulted
  FaultReport fault_report;
  std::atomic<bool> safe_pending{false};
  std::atomic<bool> io_busy{false};
  std::atomic<std::uint64_t> safe_writes{0};
  bool shut_down = false;

  static std::vector<Variable> describe_all(Configuration& c, std::size_t& unknown) {
    VariableTableBuilder b;
    c.describe(b);
    unknown = b.unknown_types();
    return b.take();
  }
  static std::size_t area_bytes(const VariableTable& vars, IoArea area, std::size_t min_bytes) {
    std::size_t n = min_bytes;
    for (const Variable& v : vars)
      if (v.address && v.address->area == area)
        n = std::max<std::size_t>(n, static_cast<std::size_t>(v.address->byte_offset()) + v.address->byte_count());
    return n;
  }

  Impl(Application& a, IoDriver& d, RuntimeOptions o)
      : app(a),
        config(a.configuration()),
        driver(d),
        opt(std::move(o)),
        specs(config.tasks()),
        vars(describe_all(config, unknown_type_entries)),
        image(area_bytes(vars, IoArea::Input, opt.min_image_bytes), area_bytes(vars, IoArea::Output, opt.min_image_bytes),
              area_bytes(vars, IoArea::Memory, opt.min_image_bytes)),
        forces(std::max<std::size_t>(1, opt.max_forces)),
        writes(std::max<std::size_t>(1, opt.write_queue_capacity)),
        online(vars, forces, writes) {
    if (!opt.log) opt.log = default_log;
    if (unknown_type_entries > 0)
      opt.log("warning: " + std::to_string(unknown_type_entries) +
              " variables have a type this runtime does not know (built by a newer stc?): they are not online");
    if (opt.free_running_interval_ns <= 0) throw std::invalid_argument("free_running_interval_ns must be > 0");
    for (const Variable& v : vars) {
      if (!v.address) continue;
      const IoBinding b{v.addr, v.address->byte_offset(), static_cast<std::uint8_t>(v.address->byte_count()),
                        static_cast<std::int8_t>(v.address->size == IoSize::Bit ? v.address->bit : -1)};
      (v.address->area == IoArea::Input ? in_bindings : v.address->area == IoArea::Output ? out_bindings : mem_bindings)
          .push_back(b);
    }
    build_tasks();
  }

  void build_tasks() {
    for (std::size_t i = 0; i < specs.size(); ++i) {
      auto t = std::make_unique<Task>();
      t->index = i;
      t->spec = specs[i];
      t->owner = this;
      if (t->spec.interval_ns < 0) throw std::invalid_argument("task " + t->spec.name + ": negative interval");
      if (t->spec.interval_ns > 0) {
        t->scheduled = true;
        t->period = t->spec.interval_ns;
        if (t->spec.single)
          opt.log("task " + t->spec.name + " has SINGLE and INTERVAL: it runs every " + format_duration(t->period) +
                  "; the SINGLE trigger is not evaluated");
      } else if (!t->spec.single) {
        t->scheduled = true;
        t->period = opt.free_running_interval_ns;
        opt.log("task " + t->spec.name + " (programs without a task) runs every " + format_duration(t->period));
      } else if (t->spec.trigger) {
        t->triggered = true;
      } else {
        opt.log("warning: task " + t->spec.name +
                " is SINGLE-triggered without an interval and its trigger is not in the task table; it never runs");
      }
      t->wd = opt.watchdog;
      tasks.push_back(std::move(t));
    }
    if (!opt.io_task.empty()) {
      bool found = false;
      for (auto& t : tasks)
        if (normalise_name(t->spec.name) == normalise_name(opt.io_task)) {
          if (!t->scheduled) throw std::invalid_argument("I/O task " + opt.io_task + " is never scheduled");
          io_task = t->index;
          found = true;
        }
      if (!found) throw std::invalid_argument("unknown I/O task '" + opt.io_task + "'");
    } else {
      for (auto& t : tasks) {
        if (!t->scheduled) continue;
        if (io_task == std::numeric_limits<std::size_t>::max()) {
          io_task = t->index;
          continue;
        }
        const Task& best = *tasks[io_task];
        if (t->spec.priority < best.spec.priority ||
            (t->spec.priority == best.spec.priority && t->period < best.period))
          io_task = t->index;
      }
    }
    const bool have_io = io_task != std::numeric_limits<std::size_t>::max();
    for (auto& t : tasks) {
      if (t->wd.limit_ns <= 0) t->wd.limit_ns = default_limit(*t);
      if (!t->triggered) continue;
      if (have_io)
        opt.log("task " + t->spec.name + " runs once per rising edge of its SINGLE trigger, sampled after each cycle of " +
                tasks[io_task]->spec.name);
      else
        opt.log("warning: task " + t->spec.name + " is SINGLE-triggered but no cyclic task samples its trigger; it never runs");
    }
    std::set<int> prios;
    for (auto& t : tasks)
      if (t->scheduled || t->triggered) prios.insert(t->spec.priority);
    for (auto& t : tasks) {
      const int rank = static_cast<int>(std::distance(prios.begin(), prios.find(t->spec.priority)));
      t->fifo_priority = std::max(1, opt.rt_priority - rank);
    }
  }

  // The watchdog limit when none is set: the interval; for a SINGLE task the I/O task's interval.
  std::int64_t default_limit(const Task& t) const noexcept {
    if (t.triggered && io_task < tasks.size()) return tasks[io_task]->period;
    return t.period;
  }

  bool faulted() const noexcept { return fault_state.load(std::memory_order_acquire) != 0; }

  // At the end of each I/O task cycle (both clocks, in the I/O task's thread): a rising edge of a
  // SINGLE task's trigger releases it once, at `now`. An edge while the previous release has not run
  // yet is lost (counted as a skipped release): one execution per edge, no queue.
  void sample_triggers(std::int64_t now) noexcept {
    for (auto& p : tasks) {
      Task& t = *p;
      if (!t.triggered) continue;
      const bool v = t.spec.trigger();
      const bool rising = v && !t.last_trigger;
      t.last_trigger = v;
      if (!rising) continue;
      if (t.pending.load(std::memory_order_acquire)) {
        t.skipped.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      t.next_release = now;
      t.pending.store(true, std::memory_order_release);
      if (t.wake_init) sem_post(&t.wake);
    }
  }

  // ------------------------------------------------------------------ I/O arbitration
  // Every driver call and every change of the output area by the fault path happens while holding
  // io_busy; nobody waits for it: the holder finishes a pending safe-output request on release.
  bool io_acquire() noexcept { return !io_busy.exchange(true, std::memory_order_acquire); }
  void io_release() noexcept {
    io_busy.store(false, std::memory_order_release);
    if (safe_pending.load()) apply_safe_outputs();
  }
  void apply_safe_outputs() noexcept {
    while (safe_pending.load()) {
      if (io_busy.exchange(true, std::memory_order_acquire)) return;  // the holder will do it
      if (safe_pending.exchange(false)) {
        app.safe_outputs(image);
        driver.write_outputs(image);
        safe_writes.fetch_add(1);
      }
      io_busy.store(false, std::memory_order_release);
    }
  }

  void raise_fault(const FaultReport& r) noexcept {
    int expected = 0;
    if (!fault_state.compare_exchange_strong(expected, 1)) return;  // already faulted
    fault_report = r;
    fault_state.store(2, std::memory_order_release);
    safe_pending.store(true);
    apply_safe_outputs();
    app.on_fault(r);
  }

  // ------------------------------------------------------------------ the cycle
  // Input latch, writes, forces, program, forces. Returns whether the program ran.
  bool program_part(Task& t, std::int64_t release, std::int64_t start) noexcept {
    const bool io = t.index == io_task;
    if (io && io_acquire()) {
      driver.read_inputs(image);
      const std::uint8_t* in = image.data(IoArea::Input);
      for (const IoBinding& b : in_bindings) latch(b, in);
      io_release();
    }
    if (io) writes.drain(vars);
    forces.apply(vars);
    if (faulted()) {
      t.idle.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    const CycleInfo info{t.index, t.cycles.load(std::memory_order_relaxed), release, start};
    iec::set_now(iec::TIME{release});
    iec::clear_faults();
    if (observer) observer->cycle_started(info);
    config.run_task(t.index);
    const iec::FaultState fs = iec::fault_state();
    if (fs.count != 0) {
      t.program_faults.fetch_add(fs.count, std::memory_order_relaxed);
      if (t.first_fault == iec::Fault::None) {
        t.first_fault = fs.first;
        t.first_fault_file = fs.file;
        t.first_fault_line = fs.line;
      }
      iec::clear_faults();
      if (opt.stop_on_program_fault) {
        FaultReport r;
        r.cause = FaultCause::ProgramFault;
        r.task = t.index;
        r.task_name = t.spec.name.c_str();
        r.cycle = info.cycle;
        r.release_ns = release;
        r.program_fault = fs.first;
        r.file = fs.file;
        r.line = fs.line;
        raise_fault(r);
      }
    }
    if (observer) observer->cycle_finished(info);
    t.cycles.fetch_add(1, std::memory_order_relaxed);
    forces.apply(vars);
    return true;
  }

  void output_part(Task& t) noexcept {
    if (t.index != io_task || !io_acquire()) return;
    if (!faulted()) {
      std::uint8_t* out = image.data(IoArea::Output);
      for (const IoBinding& b : out_bindings) publish(b, out);
      std::uint8_t* mem = image.data(IoArea::Memory);
      for (const IoBinding& b : mem_bindings) publish(b, mem);
    }
    driver.write_outputs(image);
    io_release();
  }

  // Watchdog and the next release. `finish` on the task clock.
  void after_cycle(Task& t, std::int64_t release, std::int64_t exec, std::int64_t finish, bool ran) noexcept {
    const std::uint64_t cycle = t.cycles.load(std::memory_order_relaxed) - (ran ? 1 : 0);
    if (ran && t.wd.enabled && exec > t.wd.limit_ns) {
      FaultReport r;
      r.cause = FaultCause::CycleTooLong;
      r.task = t.index;
      r.task_name = t.spec.name.c_str();
      r.cycle = cycle;
      r.release_ns = release;
      r.exec_ns = exec;
      r.limit_ns = t.wd.limit_ns;
      raise_fault(r);
    }
    if (t.triggered) {  // no period: nothing to overrun; ready for the next edge
      t.pending.store(false, std::memory_order_release);
      return;
    }
    std::int64_t next = release + t.period;
    if (finish > next) {
      const std::int64_t missed = (finish - next + t.period - 1) / t.period;
      t.overruns.fetch_add(1, std::memory_order_relaxed);
      t.skipped.fetch_add(static_cast<std::uint64_t>(missed), std::memory_order_relaxed);
      next += missed * t.period;
      ++t.consecutive;
      if (ran && t.wd.enabled && t.wd.overrun_limit > 0 && t.consecutive >= t.wd.overrun_limit) {
        FaultReport r;
        r.cause = FaultCause::ConsecutiveOverruns;
        r.task = t.index;
        r.task_name = t.spec.name.c_str();
        r.cycle = cycle;
        r.release_ns = release;
        r.exec_ns = exec;
        r.limit_ns = t.wd.limit_ns;
        r.overruns = t.consecutive;
        raise_fault(r);
      }
    } else {
      t.consecutive = 0;
    }
    t.next_release = next;
  }

  // ------------------------------------------------------------------ simulated clock
  Task* next_task() noexcept {
    Task* best = nullptr;
    for (auto& p : tasks) {
      Task* t = p.get();
      if (!t->scheduled && !t->pending.load(std::memory_order_relaxed)) continue;
      if (!best || t->next_release < best->next_release ||
          (t->next_release == best->next_release && t->spec.priority < best->spec.priority))
        best = t;
    }
    return best;
  }
  void advance_plant(std::int64_t t) {
    if (t <= plant_time) return;
    if (plant) plant->advance(t - plant_time);
    plant_time = t;
  }
  void pace_to(std::int64_t t) {
    if (!opt.pace) return;
    if (!pace_started) {
      pace_started = true;
      pace_epoch = os::monotonic_ns() - t;
    }
    os::sleep_until(pace_epoch + t);
  }
  void check_simulated(const char* what) const {
    if (opt.clock != Clock::Simulated)
      throw std::logic_error(std::string(what) + " needs the simulated clock");
    if (shut_down) throw std::logic_error(std::string(what) + ": the runtime was shut down");
  }
  bool step() {
    Task* t = next_task();
    if (!t) return false;
    const std::int64_t release = t->next_release;
    const std::int64_t start = std::max(sim_now, release);
    advance_plant(start);
    sim_now = start;
    pace_to(start);
    const std::int64_t w0 = os::monotonic_ns();
    const bool ran = program_part(*t, release, start);
    const std::int64_t exec = std::exchange(t->injected, 0);
    if (exec > 0) {
      sim_now += exec;
      advance_plant(sim_now);
    }
    output_part(*t);
    const std::int64_t w1 = os::monotonic_ns();
    if (ran) {
      t->exec.record(w1 - w0);
      t->jitter.record(start - release);
    }
    if (t->index == io_task) {
      app.io_cycle_done(online, release);
      sample_triggers(sim_now);
    }
    after_cycle(*t, release, exec, sim_now, ran);
    return true;
  }
  void run_for(std::int64_t ns) {
    const std::int64_t end = sim_now + ns;
    for (;;) {
      Task* t = next_task();
      if (!t || t->next_release >= end) break;
      step();
    }
    if (end > sim_now) {
      advance_plant(end);
      pace_to(end);
      sim_now = end;
    }
  }

  // ------------------------------------------------------------------ real-time clock
  static void* task_entry(void* p) {
    Task& t = *static_cast<Task*>(p);
    t.owner->task_main(t);
    return nullptr;
  }
  static void* monitor_entry(void* p) {
    static_cast<Impl*>(p)->monitor_main();
    return nullptr;
  }

  void sleep_or_stop(std::int64_t deadline) noexcept {
    constexpr std::int64_t slice = 50'000'000;  // long periods: look at the stop flag now and then
    while (!stop_flag.load(std::memory_order_relaxed) && deadline - os::monotonic_ns() > slice)
      os::sleep_until(os::monotonic_ns() + slice);
    os::sleep_until(deadline);
  }

  void task_main(Task& t) {
    t.slack_error = os::set_timer_slack_min();
    if (opt.cpu >= 0) t.pin_error = os::pin_to_cpu(opt.cpu);
    t.fifo_error = os::set_fifo(t.fifo_priority);
    os::set_thread_name("plc:" + t.spec.name);
    os::prefault_stack();
    ready.fetch_add(1);
    if (t.triggered) {
      triggered_main(t);
      return;
    }
    for (;;) {
      const std::int64_t release = t.next_release;
      sleep_or_stop(epoch + release);
      if (stop_flag.load(std::memory_order_relaxed)) break;
      realtime_cycle(t, release);
    }
  }

  // A SINGLE task's thread: one cycle per release by sample_triggers().
  void triggered_main(Task& t) {
    for (;;) {
      while (sem_wait(&t.wake) != 0 && errno == EINTR) {
      }
      if (stop_flag.load(std::memory_order_relaxed)) break;
      realtime_cycle(t, t.next_release);
    }
  }

  // One cycle on the real-time clock, released at `release` (task time since the epoch).
  void realtime_cycle(Task& t, std::int64_t release) {
    const std::int64_t start = os::monotonic_ns();
    t.busy_release.store(release, std::memory_order_relaxed);
    t.busy_since.store(start, std::memory_order_release);
    const bool io = t.index == io_task;
    if (io) advance_plant_to_wall(start - epoch);
    const bool ran = program_part(t, release, start - epoch);
    output_part(t);
    const std::int64_t end = os::monotonic_ns();
    t.busy_since.store(0, std::memory_order_release);
    if (ran) {
      t.exec.record(end - start);
      t.jitter.record(start - (epoch + release));
    }
    if (io) {
      app.io_cycle_done(online, release);
      sample_triggers(end - epoch);
    }
    after_cycle(t, release, end - start, end - epoch, ran);
  }

  // Real-time clock with a simulated plant (virtual commissioning): nothing steps it between cycles,
  // so the I/O task brings it to the wall-clock time before reading its inputs. Its cost is part of
  // the cycle; a gap longer than kMaxPlantGapNs (a stopped process, a debugger) is simulated as
  // kMaxPlantGapNs and counted.
  static constexpr std::int64_t kMaxPlantGapNs = 100'000'000;
  void advance_plant_to_wall(std::int64_t now) {
    if (!plant) return;
    if (now - plant_time > kMaxPlantGapNs) {
      plant_time = now - kMaxPlantGapNs;
      ++status.plant_gaps_clamped;
    }
    advance_plant(now);
  }

  void monitor_main() {
    os::set_timer_slack_min();
    if (opt.cpu >= 0 && os::cpu_count() > 1) os::pin_to_all_but(opt.cpu);
    monitor_fifo_error = os::set_fifo(std::min(99, opt.rt_priority + 1));
    os::set_thread_name("plc:watchdog");
    ready.fetch_add(1);
    const std::int64_t period = std::max<std::int64_t>(100'000, opt.monitor_period_ns);
    // Out of phase with the task releases (which are on multiples of their intervals).
    std::int64_t next = epoch + period * 3 / 4;
    while (!stop_flag.load(std::memory_order_relaxed)) {
      os::sleep_until(next);
      next += period;
      const std::int64_t now = os::monotonic_ns();
      if (next < now) next = now + period;
      if (faulted()) continue;
      for (auto& p : tasks) {
        Task& t = *p;
        if (!(t.scheduled || t.triggered) || !t.wd.enabled) continue;
        const std::int64_t since = t.busy_since.load(std::memory_order_acquire);
        if (since == 0 || now - since <= t.wd.limit_ns) continue;
        FaultReport r;
        r.cause = FaultCause::CycleHung;
        r.task = t.index;
        r.task_name = t.spec.name.c_str();
        r.cycle = t.cycles.load(std::memory_order_relaxed);
        r.release_ns = t.busy_release.load(std::memory_order_relaxed);
        r.exec_ns = now - since;
        r.limit_ns = t.wd.limit_ns;
        raise_fault(r);
        break;
      }
    }
  }

  void start() {
    if (opt.clock != Clock::Realtime) throw std::logic_error("start() needs the real-time clock");
    if (running) throw std::logic_error("start(): already running");
    if (shut_down) throw std::logic_error("start(): the runtime was shut down");
    status = RealtimeStatus{};
    if (opt.lock_memory) {
      const std::string err = os::lock_memory();
      memory_locked = err.empty();
      if (!memory_locked)
        status.warnings.push_back("mlockall failed (" + err +
                                  "): memory is not locked, page faults can delay cycles (degraded real-time mode; "
                                  "needs CAP_IPC_LOCK or a larger RLIMIT_MEMLOCK)");
    } else {
      status.warnings.push_back("memory locking disabled (degraded real-time mode)");
    }
    status.memory_locked = memory_locked;
    if (opt.cpu_dma_latency) {
      std::string err;
      dma_latency_fd = os::hold_cpu_dma_latency_zero(err);
      status.cpu_dma_latency = dma_latency_fd >= 0;
      if (dma_latency_fd < 0)
        status.warnings.push_back("cannot hold /dev/cpu_dma_latency at 0 (" + err +
                                  "): CPUs may sleep in deep idle states, wake-ups take longer");
    }
    stop_flag.store(false);
    ready.store(0);
    for (auto& t : tasks) {
      t->next_release = 0;
      t->consecutive = 0;
      t->pending.store(false);
      if (t->triggered && !t->wake_init) t->wake_init = sem_init(&t->wake, 0, 0) == 0;
    }
    epoch = os::monotonic_ns() + std::max<std::int64_t>(1'000'000, opt.start_delay_ns);
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, std::max<std::size_t>(opt.stack_bytes, 256 * 1024));
    int expected = 0;
    std::string create_error;
    for (auto& t : tasks) {
      if (!t->scheduled && !t->triggered) continue;
      if (t->triggered && !t->wake_init) {
        create_error = "cannot create the semaphore of task " + t->spec.name + ": " + std::strerror(errno);
        break;
      }
      const int rc = pthread_create(&t->thread, &attr, &Impl::task_entry, t.get());
      if (rc != 0) {
        create_error = "cannot create the thread of task " + t->spec.name + ": " + std::strerror(rc);
        break;
      }
      t->thread_started = true;
      ++expected;
    }
    if (create_error.empty()) {
      const int rc = pthread_create(&monitor, &attr, &Impl::monitor_entry, this);
      if (rc == 0) {
        monitor_started = true;
        ++expected;
      } else {
        create_error = std::string("cannot create the watchdog thread: ") + std::strerror(rc);
      }
    }
    pthread_attr_destroy(&attr);
    running = true;
    if (!create_error.empty()) {
      stop();
      throw std::runtime_error(create_error);
    }
    const std::int64_t give_up = os::monotonic_ns() + 2'000'000'000;
    while (ready.load() < expected && os::monotonic_ns() < give_up) os::sleep_until(os::monotonic_ns() + 100'000);

    status.sched_fifo = status.timer_slack = true;
    status.pinned = opt.cpu >= 0;
    std::string fifo_err, slack_err, pin_err;
    for (auto& t : tasks) {
      if (!t->thread_started) continue;
      if (!t->fifo_error.empty()) status.sched_fifo = false, fifo_err = t->fifo_error;
      if (!t->slack_error.empty()) status.timer_slack = false, slack_err = t->slack_error;
      if (!t->pin_error.empty()) status.pinned = false, pin_err = t->pin_error;
    }
    if (!fifo_err.empty())
      status.warnings.push_back("SCHED_FIFO not permitted (" + fifo_err +
                                "): task threads run under SCHED_OTHER, expect millisecond jitter and watchdog faults "
                                "on a busy machine (degraded real-time mode; needs CAP_SYS_NICE or RLIMIT_RTPRIO >= " +
                                std::to_string(opt.rt_priority + 1) + ")");
    if (!slack_err.empty())
      status.warnings.push_back("PR_SET_TIMERSLACK failed (" + slack_err + "): the default 50 us timer slack applies");
    if (!pin_err.empty())
      status.warnings.push_back("cannot pin the task threads to CPU " + std::to_string(opt.cpu) + " (" + pin_err + ")");
    for (const std::string& w : status.warnings) opt.log("warning: " + w);
  }

  void stop() {
    if (!running) return;
    stop_flag.store(true);
    for (auto& t : tasks)
      if (t->thread_started && t->wake_init) sem_post(&t->wake);  // a SINGLE task waits for a release
    for (auto& t : tasks) {
      if (t->thread_started) {
        pthread_join(t->thread, nullptr);
        t->thread_started = false;
      }
      if (t->wake_init) {
        sem_destroy(&t->wake);
        t->wake_init = false;
      }
    }
    if (monitor_started) {
      pthread_join(monitor, nullptr);
      monitor_started = false;
    }
    stopped_at = os::monotonic_ns() - epoch;
    if (memory_locked) os::unlock_memory();
    memory_locked = false;
    os::release_fd(dma_latency_fd);
    dma_latency_fd = -1;
    running = false;
  }

  std::int64_t now() const noexcept {
    if (opt.clock == Clock::Simulated) return sim_now;
    return running ? os::monotonic_ns() - epoch : stopped_at;
  }

  ShutdownReport shutdown(std::int64_t timeout) {
    ShutdownReport r;
    if (shut_down) throw std::logic_error("shutdown(): already shut down");
    if (faulted()) {
      r.skipped_for_fault = true;
    } else if (opt.clock == Clock::Simulated) {
      app.begin_controlled_stop(online);
      std::int64_t step_ns = std::numeric_limits<std::int64_t>::max();
      for (auto& t : tasks)
        if (t->scheduled) step_ns = std::min(step_ns, t->period);
      if (step_ns == std::numeric_limits<std::int64_t>::max()) step_ns = 1'000'000;
      const std::int64_t t0 = sim_now;
      for (;;) {
        if (app.controlled_stop_done(online)) {
          r.controlled_stop_done = true;
          break;
        }
        if (sim_now - t0 >= timeout || faulted()) break;
        run_for(step_ns);
      }
      r.controlled_stop_ns = sim_now - t0;
    } else {
      app.begin_controlled_stop(online);
      const std::int64_t t0 = os::monotonic_ns();
      for (;;) {
        if (app.controlled_stop_done(online)) {
          r.controlled_stop_done = true;
          break;
        }
        if (!running || os::monotonic_ns() - t0 >= timeout || faulted()) break;
        os::sleep_until(os::monotonic_ns() + 1'000'000);
      }
      r.controlled_stop_ns = os::monotonic_ns() - t0;
    }
    stop();
    safe_pending.store(true);
    apply_safe_outputs();
    r.outputs_safe = true;
    app.drives_disabled();
    r.drives_disabled = true;
    shut_down = true;
    return r;
  }

  Task& task_at(std::size_t i) const {
    if (i >= tasks.size()) throw std::out_of_range("task index " + std::to_string(i) + " out of range");
    return *tasks[i];
  }
};

// ================================================================================= Runtime
Runtime::Runtime(Application& app, IoDriver& driver, RuntimeOptions options)
    : impl_(std::make_unique<Impl>(app, driver, std::move(options))) {}

Runtime::~Runtime() { impl_->stop(); }

std::size_t Runtime::task_count() const noexcept { return impl_->tasks.size(); }
const TaskSpec& Runtime::task(std::size_t i) const { return impl_->task_at(i).spec; }
std::optional<std::size_t> Runtime::find_task(std::string_view name) const {
  for (auto& t : impl_->tasks)
    if (normalise_name(t->spec.name) == normalise_name(name)) return t->index;
  return std::nullopt;
}
std::size_t Runtime::io_task() const noexcept { return impl_->io_task; }
bool Runtime::scheduled(std::size_t i) const { return impl_->task_at(i).scheduled; }
bool Runtime::triggered(std::size_t i) const { return impl_->task_at(i).triggered; }
std::int64_t Runtime::period_ns(std::size_t i) const { return impl_->task_at(i).period; }

void Runtime::set_watchdog(std::size_t i, const Watchdog& w) {
  if (impl_->running) throw std::logic_error("set_watchdog(): not while the task threads run");
  if (w.limit_ns < 0 || w.overrun_limit < 0) throw std::invalid_argument("watchdog limits must be >= 0");
  Impl::Task& t = impl_->task_at(i);
  t.wd = w;
  if (t.wd.limit_ns == 0) t.wd.limit_ns = impl_->default_limit(t);
}
Watchdog Runtime::watchdog(std::size_t i) const { return impl_->task_at(i).wd; }

TaskStatistics Runtime::statistics(std::size_t i) const {
  const Impl::Task& t = impl_->task_at(i);
  TaskStatistics s;
  s.cycles = t.cycles.load();
  s.overruns = t.overruns.load();
  s.skipped_releases = t.skipped.load();
  s.idle_cycles = t.idle.load();
  s.program_faults = t.program_faults.load();
  s.first_program_fault = t.first_fault;
  s.first_fault_file = t.first_fault_file;
  s.first_fault_line = t.first_fault_line;
  s.exec = t.exec;
  s.jitter = t.jitter;
  return s;
}

void Runtime::run_for(std::int64_t ns) {
  impl_->check_simulated("run_for()");
  if (ns < 0) throw std::invalid_argument("run_for(): negative duration");
  impl_->run_for(ns);
}
bool Runtime::step() {
  impl_->check_simulated("step()");
  return impl_->step();
}
std::int64_t Runtime::now_ns() const noexcept { return impl_->now(); }
void Runtime::set_plant(SimulatedPlant* plant) noexcept { impl_->plant = plant; }
void Runtime::inject_exec_time(std::size_t task, std::int64_t ns) {
  impl_->check_simulated("inject_exec_time()");
  if (ns < 0) throw std::invalid_argument("inject_exec_time(): negative duration");
  impl_->task_at(task).injected = ns;
}

void Runtime::start() { impl_->start(); }
void Runtime::stop() { impl_->stop(); }
bool Runtime::running() const noexcept { return impl_->running; }
const RealtimeStatus& Runtime::realtime_status() const noexcept { return impl_->status; }

ShutdownReport Runtime::shutdown(std::int64_t timeout) { return impl_->shutdown(timeout); }

bool Runtime::faulted() const noexcept { return impl_->faulted(); }
std::optional<FaultReport> Runtime::fault() const {
  if (impl_->fault_state.load(std::memory_order_acquire) != 2) return std::nullopt;
  return impl_->fault_report;
}
std::uint64_t Runtime::safe_output_writes() const noexcept { return impl_->safe_writes.load(); }
void Runtime::acknowledge_fault() {
  int expected = 2;
  const bool left = impl_->fault_state.compare_exchange_strong(expected, 0);
  if (!impl_->running)
    for (auto& t : impl_->tasks) t->consecutive = 0;
  if (left) impl_->app.on_fault_acknowledged();
}

const VariableTable& Runtime::variables() const noexcept { return impl_->vars; }
OnlineAccess& Runtime::online() noexcept { return impl_->online; }
const IoImage& Runtime::image() const noexcept { return impl_->image; }
const RuntimeOptions& Runtime::options() const noexcept { return impl_->opt; }
void Runtime::set_observer(CycleObserver* observer) noexcept { impl_->observer = observer; }

}  // namespace deltaplc::runtime
