// The deltaplc-runtime command line as a subprocess: graceful shutdown on SIGTERM/SIGINT, the JSON
// summary, --watch, bad usage.
#include <algorithm>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

struct Result {
  int status = -1;  // exit status, or -signal
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Runs the CLI; if signal_after_ms >= 0 sends `sig` after that long. Gives up (SIGKILL) after 20 s.
Result run_cli(const std::vector<std::string>& args, int signal_after_ms = -1, int sig = SIGTERM) {
  static int n = 0;
  const std::string base = ::testing::TempDir() + "runtime_cli_" + std::to_string(getpid()) + "_" + std::to_string(n++);
  const std::string out_path = base + ".out", err_path = base + ".err";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  // These tests are about the front end with the fixture configuration; the default --app is delta.
  std::vector<std::string> full = {DELTAPLC_RUNTIME_EXE};
  if (std::find(args.begin(), args.end(), "--app") == args.end()) full.insert(full.end(), {"--app", "fixture"});
  full.insert(full.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : full) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  Result r;
  if (posix_spawn(&pid, DELTAPLC_RUNTIME_EXE, &fa, nullptr, argv.data(), environ) != 0) return r;
  posix_spawn_file_actions_destroy(&fa);
  const auto t0 = std::chrono::steady_clock::now();
  bool signalled = false;
  int wstatus = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &wstatus, WNOHANG);
    if (w == pid) break;
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count();
    if (signal_after_ms >= 0 && !signalled && ms >= signal_after_ms) {
      kill(pid, sig);
      signalled = true;
    }
    if (ms > 20000) {
      kill(pid, SIGKILL);
      waitpid(pid, &wstatus, 0);
      r.status = -SIGKILL;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (r.status != -SIGKILL) r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -WTERMSIG(wstatus);
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  unlink(out_path.c_str());
  unlink(err_path.c_str());
  return r;
}

long long json_task_field(const std::string& json, const std::string& task, const std::string& field) {
  const std::regex re("\"name\": \"" + task + "\"[^\\n]*?\"" + field + "\": (-?[0-9]+)");
  std::smatch m;
  if (!std::regex_search(json, m, re)) return -1;
  return std::stoll(m[1]);
}

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

}  // namespace

TEST(RuntimeCli, SigtermShutsDownGracefullyInSimulatedPacedMode) {
  const Result r = run_cli({"--pace", "--json", "--setpoint", "3"}, 400, SIGTERM);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"stop_reason\": \"SIGTERM\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"controlled_stop\": \"done\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"outputs_safe\": true")) << r.out;
  EXPECT_TRUE(has(r.out, "\"drives_disabled\": true")) << r.out;
  EXPECT_TRUE(has(r.out, "\"fault\": null")) << r.out;
  EXPECT_TRUE(has(r.err, "SIGTERM received, shutting down")) << r.err;
  const long long fast = json_task_field(r.out, "T_Fast", "cycles");
  const long long slow = json_task_field(r.out, "T_Slow", "cycles");
  EXPECT_GT(fast, 100);   // paced: about 400 ms of task time ...
  EXPECT_LT(fast, 5000);  // ... not as fast as possible
  EXPECT_GE(slow * 10, fast - 10);
  EXPECT_LE(slow * 10, fast + 10);
}

TEST(RuntimeCli, SigtermShutsDownGracefullyInRealtimeModeAndPrintsStatistics) {
  const Result r = run_cli({"--clock", "realtime", "--watchdog", "off"}, 400, SIGTERM);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "stopped by SIGTERM")) << r.out;
  EXPECT_TRUE(has(r.out, "controlled stop done")) << r.out;
  EXPECT_TRUE(has(r.out, "drives disabled yes")) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("T_Fast +[1-9][0-9]+ "))) << r.out;
  EXPECT_TRUE(has(r.out, "real-time: SCHED_FIFO")) << r.out;
}

TEST(RuntimeCli, SigintAlsoShutsDownGracefully) {
  const Result r = run_cli({"--pace", "--json"}, 300, SIGINT);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"stop_reason\": \"SIGINT\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"drives_disabled\": true")) << r.out;
}

TEST(RuntimeCli, RunForGivesExactCycleCountsInTheJsonSummary) {
  const Result r = run_cli({"--run-for", "2s", "--json", "--setpoint", "21"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"stop_reason\": \"run-for\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"clock\": \"simulated\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"exec_ns\": {\"count\":")) << r.out;
  // 2000 cycles, then 10 more while the fixture ramps down for the controlled stop.
  EXPECT_EQ(json_task_field(r.out, "T_Fast", "cycles"), 2010);
  EXPECT_EQ(json_task_field(r.out, "T_Slow", "cycles"), 201);
  EXPECT_EQ(json_task_field(r.out, "T_Fast", "overruns"), 0);
  EXPECT_TRUE(has(r.out, "\"controlled_stop_ns\": 10000000")) << r.out;
}

TEST(RuntimeCli, WatchPrintsLiveValuesAtTheWatchPeriod) {
  const Result r = run_cli({"--run-for", "300ms", "--watch", "Main.count", "--watch", "%QW1", "--watch-period", "100ms",
                            "--setpoint", "21"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "[     0.100 s]  Main.count = 100  G_Drive = 42\n")) << r.out;
  EXPECT_TRUE(has(r.out, "[     0.200 s]  Main.count = 200  G_Drive = 42\n")) << r.out;
  EXPECT_TRUE(has(r.out, "[     0.300 s]  Main.count = 300  G_Drive = 42\n")) << r.out;
  EXPECT_FALSE(has(r.out, "[     0.400 s]")) << r.out;
}

TEST(RuntimeCli, ForceAndWatchdogFaultFromTheCommandLine) {
  const Result f = run_cli({"--run-for", "50ms", "--force", "G_Setpoint=7", "--watch", "G_Drive", "--watch-period", "50ms"});
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_TRUE(has(f.out, "G_Drive = 14")) << f.out;
  // Every real cycle takes longer than 1 ns: the first one faults, exit status 1.
  const Result w = run_cli({"--clock", "realtime", "--watchdog", "1ns", "--run-for", "100ms", "--json"});
  EXPECT_EQ(w.status, 1) << w.err;
  EXPECT_TRUE(has(w.out, "\"cause\": \"cycle too long\"")) << w.out;
  EXPECT_TRUE(has(w.out, "\"controlled_stop\": \"skipped (fault)\"")) << w.out;
  EXPECT_TRUE(has(w.out, "\"outputs_safe\": true")) << w.out;
  EXPECT_TRUE(has(w.err, "FAULT: cycle too long in task")) << w.err;
  // Both tasks are released at 0; unpinned on two CPUs they may run their first cycles in parallel.
  const long long ran = json_task_field(w.out, "T_Fast", "cycles") + json_task_field(w.out, "T_Slow", "cycles");
  EXPECT_GE(ran, 1);
  EXPECT_LE(ran, 2);
}

// Enumerations by name: --watch lines, the JSON summary's "watched" (a JSON string), --force/--set
// by name, a value that is no enumerator refused with the valid ones.
TEST(RuntimeCli, EnumerationsAreWatchedAndForcedByName) {
  Result r = run_cli({"--run-for", "100ms", "--watch", "Main.state", "--watch-period", "100ms"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "[     0.100 s]  Main.state = S_Running\n")) << r.out;
  r = run_cli({"--run-for", "100ms", "--json", "--force", "Main.state=E_State#S_Idle", "--watch", "Main.state"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"watched\": {\"Main.state\": \"S_Idle\"}")) << r.out;  // forced through the stop
  r = run_cli({"--run-for", "50ms", "--set", "Main.state=s_stopping", "--watch", "Main.state", "--watch-period", "50ms"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "Main.state = S_Stopping\n")) << r.out;
  r = run_cli({"--run-for", "50ms", "--force", "Main.state=9"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "'9' is not a value of E_State (S_Idle = 0, S_Running = 1, S_Stopping = 2, S_Stopped = 3)"))
      << r.err;
  r = run_cli({"--list-vars"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("Main.state +E_State +S_Running\n"))) << r.out;
}

TEST(RuntimeCli, ListVarsPrintsTheVariableTable) {
  const Result r = run_cli({"--list-vars"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("G_Setpoint +INT +%IW1 +0\n"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("Slow.label +STRING\\[8\\] +'slow'\n"))) << r.out;
}

TEST(RuntimeCli, BadUsageExitsWith2AndAClearMessage) {
  Result r = run_cli({"--clock", "fast"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "--clock must be simulated or realtime")) << r.err;
  r = run_cli({"--watch", "Main.cont", "--run-for", "1s"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "did you mean 'Main.count'")) << r.err;
  r = run_cli({"--force", "Main.count=abc"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "not a valid DINT")) << r.err;
  r = run_cli({"--run-for", "20"});
  EXPECT_EQ(r.status, 2);
  r = run_cli({"--frobnicate"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "unknown option --frobnicate")) << r.err;
  r = run_cli({"--app", "nope"});
  EXPECT_EQ(r.status, 2);
  r = run_cli({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(has(r.out, "--clock simulated|realtime")) << r.out;
  EXPECT_TRUE(has(r.out, "--setpoint")) << r.out;  // the application's own options
}

// Issue 14: SIGHUP (the terminal closed) ends the run like SIGTERM, with the controlled stop.
TEST(RuntimeCli, SighupShutsDownGracefullyWithTheSummary) {
  const Result r = run_cli({"--pace", "--json"}, 300, SIGHUP);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"stop_reason\": \"SIGHUP\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"controlled_stop\": \"done\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"drives_disabled\": true")) << r.out;
  EXPECT_TRUE(has(r.err, "SIGHUP received, shutting down")) << r.err;
}

// Issue 14: every duration option refuses 0 (where it means nothing), negative, NaN, inf, huge and
// malformed values before anything starts: exit 2, the option named, nothing on stdout.
TEST(RuntimeCli, EveryDurationOptionIsRangeCheckedBeforeAnythingStarts) {
  const std::vector<std::string> options = {"--run-for", "--watch-period", "--status-period", "--watchdog", "--stop-timeout"};
  const std::vector<std::string> values = {"0s", "-1s", "nan", "inf", "1000d", "1e9s", "garbage", "10"};
  for (const std::string& o : options)
    for (const std::string& v : values) {
      if (o == "--watchdog" && v == "0s") continue;  // checked below: the smallest limit is 1 ns
      const Result r = run_cli({o, v});
      EXPECT_EQ(r.status, 2) << o << " " << v << ": " << r.err;
      EXPECT_TRUE(has(r.err, "deltaplc-runtime: " + o + " " + v + ": ")) << o << " " << v << ": " << r.err;
      EXPECT_EQ(r.out, "") << o << " " << v;
    }
  Result r = run_cli({"--watchdog", "0s"});
  EXPECT_EQ(r.status, 2) << r.err;
  r = run_cli({"--run-for", "0s"});
  EXPECT_TRUE(has(r.err, "a run of no time runs no cycle")) << r.err;
  r = run_cli({"--watch-period", "1000d"});
  EXPECT_TRUE(has(r.err, "outside 1.000 ms .. 3600.000 s")) << r.err;
  r = run_cli({"--run-for", "1ms", "--json"});  // the smallest useful values still run
  EXPECT_EQ(r.status, 0) << r.err;
}

// Issue 15: --cpu names a CPU this process may run on, checked before anything starts (it used to
// warn once the tasks ran, unpinned).
TEST(RuntimeCli, CpuOptionIsCheckedAgainstTheAllowedCpusBeforeAnythingStarts) {
  cpu_set_t set;
  ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  int allowed = -1, refused = -1;
  for (int i = 0; i < 1024 && (allowed < 0 || refused < 0); ++i) {
    const bool in = i < CPU_SETSIZE && CPU_ISSET(i, &set);
    if (in && allowed < 0) allowed = i;
    if (!in && refused < 0) refused = i;
  }
  ASSERT_GE(refused, 0);
  Result r = run_cli({"--cpu", std::to_string(refused)});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(has(r.err, "--cpu " + std::to_string(refused) + ": this process may run on CPU ")) << r.err;
  EXPECT_EQ(r.out, "");
  r = run_cli({"--cpu", std::to_string(allowed), "--run-for", "10ms", "--json"});
  EXPECT_EQ(r.status, 0) << r.err;
}

// Issue 14: the delta application's --auto request is checked at start, before homing, by the PLC's
// own compiled ST (F_CheckPickPlace, FB_TimeOptimalPickPlace, the configuration's limits): exit 2
// with the option and the PLC's ErrorID named, nothing on stdout, nothing moved.
TEST(RuntimeCli, DeltaAutoRequestIsCheckedByThePlcsOwnStBeforeHoming) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--stop-time", "-1"}, "--stop-time -1: ErrInvalidParameter: FB_GroupStop takes 0 .. 2 s"},
      {{"--stop-time", "1e9"}, "--stop-time 1e+09: ErrInvalidParameter"},
      {{"--stop-time", "nan"}, "--stop-time: 'nan' is not a finite number"},
      {{"--pick", "0.1,0,1.3"}, "--pick 0.1,0,1.3: ErrTargetUnreachable"},
      {{"--pick", "nan,0,0.75"}, "--pick: 'nan' is not a finite number"},
      {{"--place", "0,0,0.95"}, "--place 0,0,0.95: ErrOutsideWorkspace"},
      {{"--place", "0.15,0,0.751"}, "ErrPointsTooClose: the points must be at least 0.005 m apart"},
      {{"--height", "0.5"}, "--height 0.5: ErrHeightOutOfRange: the lift must be within 0.005 .. 0.1 m"},
      {{"--height", "inf"}, "--height: 'inf' is not a finite number"},
      {{"--period", "0.05"}, "--period 0.05: ErrPeriodOutOfRange"},
      {{"--period", "0.15"}, "--period 0.15: ErrPeriodTooShort: the torque, velocity and acceleration limits need at least"},
      {{"--period", "0"}, "--period 0: a stroke takes time"},
      {{"--period", "-1s"}, "--period: '-1s': a duration must not be negative"},
      {{"--dwell", "-1"}, "--dwell -1: ErrDwellOutOfRange"},
      {{"--dwell", "1e300"}, "--dwell: ErrNotFinite"},
      {{"--cycles", "-1"}, "--cycles: '-1' is not a whole number of round trips"},
      {{"--cycles", "1.5"}, "--cycles: '1.5' is not a whole number"},
      {{"--cycles", "1e12"}, "--cycles: '1e12' is not a whole number"},
      {{"--estop-at", "-1s"}, "--estop-at -1s"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"--app", "delta", "--run-for", "30s", "--auto", "--json"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto t0 = std::chrono::steady_clock::now();
    const Result r = run_cli(args);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.status, 2) << c.args[0] << " " << c.args[1] << ": " << r.err;
    EXPECT_TRUE(has(r.err, c.message)) << r.err;
    EXPECT_EQ(r.out, "") << c.args[0];  // no summary: the runtime never started
    EXPECT_LT(wall, 5.0) << c.args[0];  // refused at start, not after 12 s of homing
  }
  // What the PLC accepts passes (a fixed period above the time-optimal one, the workspace edge).
  const Result ok = run_cli({"--app", "delta", "--run-for", "100ms", "--auto", "--period", "0.5", "--pick", "0.3,0,0.75"});
  EXPECT_EQ(ok.status, 0) << ok.err;
}
