// deltaplc-runtime: command-line front end of the soft-PLC runtime.
#include "front_end.hpp"

#include <sched.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "deltaplc/runtime/runtime.hpp"
#include "hosted_application.hpp"
#include "session.hpp"
#include "cli_hook.hpp"  // runtime/lcm_bridge: --lcm
#include "download_hook.hpp"  // runtime/lcm_bridge: --lcm-download
#include "summary.hpp"
#include "terminal.hpp"

namespace deltaplc::runtime::cli {

namespace {

std::int64_t monotonic_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

struct Settings {
  std::string app;
  RuntimeOptions rt;
  std::int64_t run_for = 0;
  std::vector<std::string> watch;
  std::int64_t watch_period = 100'000'000;
  std::int64_t status_period = 0;  // 0: no live status line
  std::vector<std::pair<std::string, std::string>> force, set;
  bool json = false;
  bool list_vars = false;
  bool help = false;
  std::int64_t stop_timeout = 2'000'000'000;
};

// Bounds of the duration options (a value outside them is refused before anything starts).
constexpr std::int64_t kMaxRun = 365LL * 24 * 3600 * 1'000'000'000LL;  // --run-for
constexpr std::int64_t kMinPeriod = 1'000'000;                         // 1 ms: --watch-period, --status-period, --stop-timeout
constexpr std::int64_t kMaxPeriod = 3600LL * 1'000'000'000LL;          // 1 h
constexpr std::int64_t kMaxWatchdog = 60LL * 1'000'000'000LL;          // --watchdog
constexpr std::int64_t kMaxStopTimeout = 60LL * 1'000'000'000LL;       // --stop-timeout

std::pair<std::string, std::string> assignment(const std::string& v) {
  const std::size_t eq = v.find('=');
  if (eq == std::string::npos || eq == 0) throw UsageError("expected VAR=VALUE, got '" + v + "'");
  return {v.substr(0, eq), v.substr(eq + 1)};
}

int parse_int(const std::string& v, int lo, int hi) {
  const Value x = parse_value(iec::TypeCode::DINT, 0, v);
  if (x.as_int() < lo || x.as_int() > hi)
    throw UsageError(v + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<int>(x.as_int());
}

// --cpu N is checked before anything runs: a CPU this process may not use would otherwise only
// give a warning once the tasks start, unpinned.
int allowed_cpu(int cpu) {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpu;
  if (cpu < CPU_SETSIZE && CPU_ISSET(cpu, &set)) return cpu;
  std::string have;
  for (int i = 0; i < CPU_SETSIZE; ++i)
    if (CPU_ISSET(i, &set)) have += (have.empty() ? "" : ",") + std::to_string(i);
  throw UsageError("--cpu " + std::to_string(cpu) + ": this process may run on CPU " + have + " only");
}

void add_generic_options(CommandLine& cl, Settings& s) {
  cl.add_section("general");
  cl.add_option("app", "NAME", "application to host (default: the first of --list-apps)", [&s](const std::string& v) { s.app = v; });
  cl.add_flag("list-apps", "list the hosted applications and exit", [&s] { s.app = "?"; });
  cl.add_option("clock", "simulated|realtime", "task clock (default simulated)", [&s](const std::string& v) {
    if (v == "simulated") s.rt.clock = Clock::Simulated;
    else if (v == "realtime") s.rt.clock = Clock::Realtime;
    else throw UsageError("--clock must be simulated or realtime, not '" + v + "'");
  });
  cl.add_option("run-for", "DURATION",
                "stop after this much task time (20s, 500ms, T#1m; 1ns .. 365d); default: until SIGINT/SIGTERM/SIGHUP",
                [&s](const std::string& v) {
                  s.run_for = duration_in(v, 0, kMaxRun);
                  if (s.run_for == 0) throw UsageError("a run of no time runs no cycle; omit --run-for to run until a signal");
                });
  cl.add_flag("pace", "simulated clock: pace simulated time to the wall clock", [&s] { s.rt.pace = true; });
  cl.add_flag("json", "print the summary as JSON on stdout", [&s] { s.json = true; });
  cl.add_flag("help", "this text", [&s] { s.help = true; });
  cl.add_section("online");
  cl.add_option("watch", "VAR", "print VAR's value live (repeatable)", [&s](const std::string& v) { s.watch.push_back(v); });
  cl.add_option("watch-period", "DURATION", "--watch period (default 100ms; task time; 1ms .. 1h)",
                [&s](const std::string& v) { s.watch_period = duration_in(v, kMinPeriod, kMaxPeriod); });
  cl.add_option("status-period", "DURATION",
                "print the application's live status line every DURATION of task time (e.g. 250ms; 1ms .. 1h;\n"
                "default off); on a terminal it is redrawn in place and fits the terminal's width",
                [&s](const std::string& v) { s.status_period = duration_in(v, kMinPeriod, kMaxPeriod); });
  cl.add_option("force", "VAR=VALUE", "force VAR from the first cycle on (repeatable)",
                [&s](const std::string& v) { s.force.push_back(assignment(v)); });
  cl.add_option("set", "VAR=VALUE", "write VAR once at the first cycle (repeatable)",
                [&s](const std::string& v) { s.set.push_back(assignment(v)); });
  cl.add_flag("list-vars", "print the variable table (name, type, address, value) and exit", [&s] { s.list_vars = true; });
  cl.add_section("real-time and watchdog");
  cl.add_option("cpu", "N",
                "pin the task threads to CPU N (default: not pinned); the watchdog and the LCM bridge\n"
                "run on the other CPUs",
                [&s](const std::string& v) { s.rt.cpu = allowed_cpu(parse_int(v, 0, 1023)); });
  cl.add_option("priority", "N", "SCHED_FIFO priority of the highest-priority task (default 80)",
                [&s](const std::string& v) { s.rt.rt_priority = parse_int(v, 1, 98); });
  cl.add_flag("no-mlock", "do not lock memory", [&s] { s.rt.lock_memory = false; });
  cl.add_option("watchdog", "DURATION|off", "cycle time limit of every task (default: its interval)",
                [&s](const std::string& v) {
                  if (v == "off") {
                    s.rt.watchdog.enabled = false;
                    return;
                  }
                  s.rt.watchdog.limit_ns = duration_in(v, 1, kMaxWatchdog);
                });
  cl.add_option("overrun-limit", "N", "consecutive overruns that fault (default 3, 0: never)",
                [&s](const std::string& v) { s.rt.watchdog.overrun_limit = parse_int(v, 0, 1000000); });
  cl.add_flag("stop-on-program-fault", "a program fault (division by zero ...) stops the program",
              [&s] { s.rt.stop_on_program_fault = true; });
  cl.add_option("stop-timeout", "DURATION", "time allowed for the controlled stop at shutdown (default 2s; 1ms .. 60s)",
                [&s](const std::string& v) { s.stop_timeout = duration_in(v, kMinPeriod, kMaxStopTimeout); });
}

const ApplicationEntry* find_app(const std::string& name) {
  for (const ApplicationEntry& e : hosted_applications())
    if (name == e.name) return &e;
  return nullptr;
}

// The --app value, looked up before the full parse (the application adds its own options).
std::string preselect_app(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--app" && i + 1 < argc) return argv[i + 1];
    if (a.rfind("--app=", 0) == 0) return a.substr(6);
  }
  return hosted_applications().front().name;
}

std::string watch_line(Runtime& rt, const std::vector<std::string>& names) {
  char head[32];
  std::snprintf(head, sizeof head, "[%10.3f s]", static_cast<double>(rt.now_ns()) / 1e9);
  std::string s = head;
  for (const std::string& n : names) s += "  " + rt.variables().at(n).name + " = " + rt.online().read_text(n);
  return s;
}

// `status`, unless what was written to stdout was lost: then a message on stderr and exit 4.
int exit_after_output(int status) {
  const std::string e = flush_stdout();
  if (e.empty()) return status;
  std::cerr << "deltaplc-runtime: cannot write to stdout: " << e << "\n";
  return status ? status : kExitOutput;
}
}  // namespace

int run_front_end(int argc, char** argv) {
  // A closed stdout (`--watch ... | head`) is a write error to handle, not a signal that kills the
  // soft PLC in the middle of a motion.
  signal(SIGPIPE, SIG_IGN);
  // The stop signals are taken synchronously by this thread (sigtimedwait, in the run loop); blocked
  // from the start, so that one sent while the runtime is being built is not lost, and inherited
  // blocked by the task threads, which are never interrupted.
  sigset_t stop_signals = stop_signal_set();
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  Settings s;
  const std::string app_name = preselect_app(argc, argv);
  const bool from_file = !preselect_app_file(argc, argv).empty();  // --app-file (session.hpp)
  const bool hosted_file = from_file && app_option_given(argc, argv);  // --app NAME --app-file FILE
  const ApplicationEntry* entry = from_file && !hosted_file ? nullptr : find_app(app_name);
  std::unique_ptr<HostedApplication> app = entry ? entry->make() : nullptr;

  CommandLine cl;
  add_generic_options(cl, s);
  SessionOptions session_options;
  add_session_options(cl, session_options);
  if (app) app->add_options(cl);
  LcmHook lcm;  // issue 15: the LCM host interface (--lcm URL)
  lcm.add_options(cl);
  DownloadHook lcm_download;  // issue 11: downloads over LCM
  lcm_download.add_options(cl);
  try {
    cl.parse(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "deltaplc-runtime: " << e.what() << "\n";
    return 2;
  }
  if (s.app == "?") {
    for (const ApplicationEntry& e : hosted_applications()) std::cout << e.name << "  " << e.summary << "\n";
    return exit_after_output(0);
  }
  if (s.help) {
    std::cout << "usage: deltaplc-runtime [options]\n"
                 "Runs a compiled IEC 61131-3 CONFIGURATION by its task table (the soft PLC of deltaplc).\n"
                 "Every option is checked before anything starts. SIGINT, SIGTERM and SIGHUP end the run with\n"
                 "the controlled stop and the summary; SIGPIPE is ignored (a closed stdout ends the run the same way).\n"
                 "Exit status: 0 normal stop, 1 the run ended in the fault state, 2 bad usage or configuration,\n"
                 "3 the application failed (e.g. the PLC refused the requested command or the stop),\n"
                 "4 stdout could not be written (closed pipe, full disk; the summary then goes to stderr).\n"
              << cl.help();
    return exit_after_output(0);
  }
  std::unique_ptr<Session> session = std::make_unique<Session>(session_options, s.rt, s.stop_timeout);
  struct StopDownloads {  // the download service calls the session: it ends first, on every path
    DownloadHook& d;
    ~StopDownloads() { d.stop(); }
  } stop_downloads{lcm_download};
  if (from_file) {
    try {
      if (!hosted_file) app = session->load_initial();
      else if (app) session->adopt_into(*app);
    } catch (const std::exception& e) {
      std::cerr << "deltaplc-runtime: " << session_options.app_file << ": refused: " << e.what() << "\n";
      return 2;
    }
  }
  if (!app) {
    std::cerr << "deltaplc-runtime: unknown application '" << app_name << "' (see --list-apps)\n";
    return 2;
  }
  try {
    app->check_options();
  } catch (const UsageError& e) {
    std::cerr << "deltaplc-runtime: " << e.what() << "\n";
    return 2;
  }

  std::unique_ptr<Runtime> rt;
  try {
    rt = std::make_unique<Runtime>(*app, app->io_driver(), s.rt);
    rt->set_plant(app->plant());
    for (const std::string& w : s.watch) rt->variables().at(w);
    for (const auto& f : s.force) rt->online().force(f.first, f.second);
    for (const auto& w : s.set) rt->online().write(w.first, w.second);
    app->prepare(*rt);
    if (!s.list_vars) session->attach(*rt, *app);  // RETAIN warm/cold start, control socket
    if (!s.list_vars) lcm_download.start(lcm, *session);
    if (!s.list_vars) lcm.start(*app, *rt);
    if (!lcm.describe().empty()) std::cerr << "deltaplc-runtime: " << lcm.describe() << "\n";
    if (!lcm_download.describe().empty()) std::cerr << "deltaplc-runtime: " << lcm_download.describe() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "deltaplc-runtime: " << e.what() << "\n";
    return 2;
  }

  if (s.list_vars) {
    for (const Variable& v : rt->variables())
      std::printf("%-32s %-12s %-8s %s\n", v.name.c_str(), v.iec_type.c_str(),
                  v.address ? v.address->to_string().c_str() : "", v.load().to_string().c_str());
    return exit_after_output(0);
  }

  int stop_signal = 0;
  auto wait_signal = [&](std::int64_t timeout_ns) {
    if (timeout_ns < 0) timeout_ns = 0;
    timespec ts{static_cast<time_t>(timeout_ns / 1000000000LL), static_cast<long>(timeout_ns % 1000000000LL)};
    const int sig = sigtimedwait(&stop_signals, nullptr, &ts);
    if (sig > 0) stop_signal = sig;
    return sig > 0;
  };
  bool fault_noted = false;
  auto note_fault = [&] {
    if (fault_noted || !rt->faulted()) return;
    if (const auto f = rt->fault()) {
      std::cerr << "deltaplc-runtime: FAULT: " << describe(*f) << "; outputs in the safe state, programs stopped\n";
      fault_noted = true;
    }
  };

  std::string output_error;  // the first failed write to stdout (or the status stream): ends the run
  StatusPrinter status(s.json);
  std::int64_t next_status = 0;
  auto show_status = [&] {
    if (s.status_period <= 0 || rt->now_ns() < next_status) return;
    if (!status.show(app->status_line(*rt)) && output_error.empty())
      output_error = std::string("the status line: ") + std::strerror(errno ? errno : EIO);
    next_status = rt->now_ns() - rt->now_ns() % s.status_period + s.status_period;
  };
  auto print_watch = [&] {
    std::cout << watch_line(*rt, s.watch) << "\n";
    const std::string e = flush_stdout();
    if (!e.empty() && output_error.empty()) output_error = "--watch: " + e;
  };
  // A download or rollback (session) replaces the runtime and may replace the application: the LCM
  // bridge holds references to both, so it is restarted on the new pair.
  bool lcm_released = false;
  session->before_swap = [&] {
    lcm.stop();
    lcm_released = true;
  };
  auto poll_session = [&] {
    session->poll(app, rt);
    if (lcm_released) {
      lcm_released = false;
      lcm.start(*app, *rt);
    }
  };
  const std::int64_t wall0 = monotonic_ns();
  try {
    if (s.rt.clock == Clock::Simulated) {
      std::int64_t slice = s.watch.empty() ? 10'000'000 : s.watch_period;
      if (s.status_period > 0) slice = std::min(slice, s.status_period);
      std::int64_t next_watch = s.watch_period;
      for (;;) {
        poll_session();
        if (session->stopped()) {  // a stopped program: no cycles until 'start' or a signal
          if (wait_signal(10'000'000)) break;
          continue;
        }
        if (s.run_for > 0 && rt->now_ns() >= s.run_for) break;
        std::int64_t d = slice;
        if (s.run_for > 0) d = std::min(d, s.run_for - rt->now_ns());
        rt->run_for(d);
        if (!s.watch.empty() && rt->now_ns() >= next_watch) {
          print_watch();
          next_watch += s.watch_period;
        }
        show_status();
        note_fault();
        if (!output_error.empty() || wait_signal(0) || app->finished()) break;
      }
    } else {
      rt->start();
      // --run-for and --watch count task time (since the first release), as on the simulated clock.
      std::int64_t next_watch = s.watch_period;
      for (;;) {
        const std::int64_t now = rt->now_ns();
        if (s.run_for > 0 && now >= s.run_for) break;
        std::int64_t wait = 100'000'000;
        if (s.run_for > 0) wait = std::min(wait, s.run_for - now);
        if (!s.watch.empty()) wait = std::min(wait, next_watch - now);
        if (s.status_period > 0) wait = std::min(wait, std::max<std::int64_t>(0, next_status - now));
        if (!session_options.control_socket.empty() || lcm_download.active())
          wait = std::min<std::int64_t>(wait, 10'000'000);
        if (wait_signal(wait)) break;
        poll_session();
        if (session->stopped()) continue;
        if (!s.watch.empty() && rt->now_ns() >= next_watch) {
          print_watch();
          next_watch += s.watch_period;
        }
        show_status();
        note_fault();
        if (!output_error.empty() || app->finished()) break;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "deltaplc-runtime: " << e.what() << "\n";
    rt->stop();
    lcm.stop();
    return 2;
  }
  note_fault();
  status.end();

  RunInfo info;
  info.application = entry ? entry->name : session_options.app_file;
  info.has_drives = app->has_drives();
  info.paced = s.rt.pace;
  info.run_for_ns = s.run_for;
  info.stop_reason = stop_signal                ? signal_name(stop_signal)
                     : !output_error.empty()    ? "output error"
                     : app->finished()          ? "application finished"
                                                : "run-for";
  if (stop_signal) std::cerr << "deltaplc-runtime: " << info.stop_reason << " received, shutting down\n";
  if (!output_error.empty())
    std::cerr << "deltaplc-runtime: cannot write " << output_error << "; shutting down (the summary goes to stderr)\n";
  info.shutdown = session->stopped() ? session->stop_report() : rt->shutdown(s.stop_timeout);
  session->finish(*rt);  // the final RETAIN save
  lcm.stop();  // after the controlled stop: the hosts see it, then the final status
  info.wall_ns = monotonic_ns() - wall0;
  info.stop_problem = app->controlled_stop_problem();
  std::cerr << "deltaplc-runtime: controlled stop " << controlled_stop_text(info)
            << (info.stop_problem.empty() ? "" : ": " + info.stop_problem) << ", tasks stopped, outputs "
            << (info.shutdown.outputs_safe ? "safe" : "NOT SAFE")
            << (!info.has_drives ? ", no drives" : info.shutdown.drives_disabled ? ", drives disabled" : ", drives NOT DISABLED")
            << "\n";
  for (const std::string& w : s.watch) info.watched.push_back({rt->variables().at(w).name, rt->online().read_text(w)});
  info.application_json = app->summary_json(*rt);
  info.application_text = app->summary_text(*rt);
  info.retain_json = session->retain_json();
  std::ostream& summary_out = output_error.empty() ? std::cout : std::cerr;
  if (s.json) write_summary_json(summary_out, *rt, info);
  else write_summary_text(summary_out, *rt, info);
  const int status_code = rt->faulted() ? 1 : app->exit_status();
  if (!output_error.empty()) return status_code ? status_code : kExitOutput;
  return exit_after_output(status_code);
}

}  // namespace deltaplc::runtime::cli
