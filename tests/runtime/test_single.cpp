// SINGLE tasks (fixtures/single.st): one run per rising edge of the trigger, sampled at the end of
// each I/O task cycle, in simulated time (exact) and in real time (counts only).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "deltaplc/runtime/runtime.hpp"
#include "runtime_single.hpp"

namespace {

namespace rt = deltaplc::runtime;
namespace fx = runtime_single;
using App = rt::StcApplication<fx::C_Single>;
constexpr std::int64_t kMs = 1'000'000;

// Globals of generated code live once per process: put them back between tests.
void reset_globals() {
  fx::G_Trigger = fx::G_Pulse = fx::G_Button = fx::G_FollowButton = false;
  fx::G_IoCycles = fx::G_OnceRuns = fx::G_OnceSawIoCycles = fx::G_PulseRuns = 0;
}

struct ButtonDriver : rt::IoDriver {
  std::atomic<bool> button{false};
  void read_inputs(rt::IoImage& img) override { img.write(rt::parse_io_address("IX0.0"), button.load()); }
  void write_outputs(const rt::IoImage&) override {}
};

struct Order : rt::CycleObserver {
  std::vector<rt::CycleInfo> started;
  void cycle_started(const rt::CycleInfo& i) override { started.push_back(i); }
};

rt::RuntimeOptions quiet() {
  rt::RuntimeOptions o;
  o.log = [](const std::string&) {};
  return o;
}

TEST(RuntimeSingle, TheTaskTableCarriesTheTrigger) {
  static_assert(fx::C_Single::task_count == 3, "three tasks");
  ASSERT_NE(fx::C_Single::tasks[1].trigger, nullptr);
  EXPECT_EQ(fx::C_Single::tasks[0].trigger, nullptr);  // cyclic
  reset_globals();
  EXPECT_FALSE(fx::C_Single::tasks[1].trigger());
  fx::G_Trigger = true;
  EXPECT_TRUE(fx::C_Single::tasks[1].trigger());
  EXPECT_FALSE(fx::C_Single::tasks[2].trigger());  // G_Pulse
  reset_globals();
}

TEST(RuntimeSingle, RunsOncePerRisingEdgeRightAfterTheIoCycleThatSawIt) {
  reset_globals();
  App app;
  ButtonDriver drv;
  std::vector<std::string> log;
  rt::RuntimeOptions o = quiet();
  o.log = [&](const std::string& s) { log.push_back(s); };
  rt::Runtime r(app, drv, o);
  Order order;
  r.set_observer(&order);
  ASSERT_EQ(r.io_task(), 0u);
  EXPECT_FALSE(r.scheduled(1));
  EXPECT_TRUE(r.triggered(1));
  EXPECT_TRUE(r.triggered(2));
  EXPECT_FALSE(r.triggered(0));
  EXPECT_EQ(r.watchdog(1).limit_ns, 1 * kMs);  // the I/O task's interval
  EXPECT_EQ(std::count_if(log.begin(), log.end(),
                          [](const std::string& s) { return s.find("rising edge of its SINGLE trigger") != std::string::npos; }),
            2);

  r.run_for(10 * kMs);
  EXPECT_EQ(fx::G_OnceRuns, 0);  // trigger FALSE: never
  fx::G_Trigger = true;
  r.run_for(10 * kMs);
  EXPECT_EQ(fx::G_OnceRuns, 1);  // one edge, one run, although the trigger stays TRUE
  EXPECT_EQ(fx::G_OnceSawIoCycles, 11);  // right after the I/O cycle at 10 ms
  fx::G_Trigger = false;
  r.run_for(1 * kMs);
  fx::G_Trigger = true;
  r.run_for(1 * kMs);
  EXPECT_EQ(fx::G_OnceRuns, 2);
  EXPECT_EQ(r.statistics(1).cycles, 2u);

  // A pulse shorter than one I/O cycle is not seen: the trigger is sampled at the cycle boundary.
  fx::G_Trigger = false;
  r.run_for(1 * kMs);
  fx::G_Trigger = true;
  fx::G_Trigger = false;
  r.run_for(5 * kMs);
  EXPECT_EQ(fx::G_OnceRuns, 2);

  // Its release time is the end of that I/O cycle (zero simulated exec time: the cycle's release).
  const auto once = std::find_if(order.started.begin(), order.started.end(), [](const rt::CycleInfo& c) { return c.task == 1; });
  ASSERT_NE(once, order.started.end());
  EXPECT_EQ(once->release_ns, 10 * kMs);
  ASSERT_NE(once, order.started.begin());
  EXPECT_EQ(std::prev(once)->task, 0u);
  EXPECT_EQ(std::prev(once)->release_ns, 10 * kMs);
}

TEST(RuntimeSingle, ATriggerSetByAProgramAndOneFromAnInput) {
  reset_globals();
  App app;
  ButtonDriver drv;
  rt::Runtime r(app, drv, quiet());
  r.run_for(100 * kMs);  // G_Pulse is TRUE in I/O cycles 5, 10, ... 100
  EXPECT_EQ(fx::G_PulseRuns, 20);
  EXPECT_EQ(r.statistics(2).cycles, 20u);
  EXPECT_EQ(r.statistics(2).skipped_releases, 0u);

  fx::G_FollowButton = true;  // P_Io copies %IX0.0 to G_Trigger
  r.run_for(5 * kMs);
  EXPECT_EQ(fx::G_OnceRuns, 0);
  drv.button = true;
  r.run_for(5 * kMs);
  EXPECT_EQ(fx::G_OnceRuns, 1);
  drv.button = false;
  r.run_for(5 * kMs);
  r.online().write("G_FollowButton", "FALSE");  // applied at the next I/O cycle
  r.run_for(1 * kMs);
  r.online().write("G_Trigger", "TRUE");
  r.run_for(5 * kMs);
  EXPECT_EQ(fx::G_OnceRuns, 2);
}

TEST(RuntimeSingle, NoRunsInTheFaultState) {
  reset_globals();
  App app;
  ButtonDriver drv;
  rt::RuntimeOptions o = quiet();
  rt::Runtime r(app, drv, o);
  r.run_for(2 * kMs);
  r.inject_exec_time(0, 5 * kMs);  // the I/O cycle overruns its watchdog limit
  r.run_for(1 * kMs);
  ASSERT_TRUE(r.faulted());
  fx::G_Trigger = true;
  r.run_for(5 * kMs);
  EXPECT_EQ(fx::G_OnceRuns, 0);  // released, but no program runs in the fault state
  EXPECT_GE(r.statistics(1).idle_cycles, 1u);
  r.acknowledge_fault();
  fx::G_Trigger = false;
  r.run_for(1 * kMs);
  fx::G_Trigger = true;
  r.run_for(1 * kMs);
  EXPECT_EQ(fx::G_OnceRuns, 1);
}

TEST(RuntimeSingle, RealtimeRunsOncePerEdge) {
  reset_globals();
  App app;
  ButtonDriver drv;
  rt::RuntimeOptions o = quiet();
  o.clock = rt::Clock::Realtime;
  o.watchdog.enabled = false;  // an OS hiccup on a shared machine must not fault the test
  rt::Runtime r(app, drv, o);
  auto wait_for = [&](const std::function<bool()>& done) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!done() && std::chrono::steady_clock::now() < give_up) std::this_thread::sleep_for(std::chrono::microseconds(500));
    return done();
  };
  r.start();
  ASSERT_TRUE(wait_for([&] { return r.statistics(0).cycles >= 5; }));
  EXPECT_EQ(r.statistics(1).cycles, 0u);
  r.online().write("G_Trigger", "TRUE");
  ASSERT_TRUE(wait_for([&] { return r.statistics(1).cycles >= 1; }));
  const std::uint64_t io_then = r.statistics(0).cycles;
  ASSERT_TRUE(wait_for([&] { return r.statistics(0).cycles >= io_then + 20; }));
  EXPECT_EQ(r.statistics(1).cycles, 1u);  // the trigger stayed TRUE: no second run
  r.online().write("G_Trigger", "FALSE");
  ASSERT_TRUE(wait_for([&] { return !r.online().get<bool>("G_Trigger"); }));
  const std::uint64_t io_false = r.statistics(0).cycles;
  ASSERT_TRUE(wait_for([&] { return r.statistics(0).cycles >= io_false + 2; }));  // a boundary saw FALSE
  r.online().write("G_Trigger", "TRUE");
  ASSERT_TRUE(wait_for([&] { return r.statistics(1).cycles >= 2; }));
  r.stop();  // wakes the SINGLE task threads waiting for a release
  EXPECT_FALSE(r.running());
  EXPECT_EQ(r.statistics(1).cycles, 2u);
  EXPECT_EQ(fx::G_OnceRuns, 2);
  EXPECT_GT(fx::G_PulseRuns, 0);
}

}  // namespace
