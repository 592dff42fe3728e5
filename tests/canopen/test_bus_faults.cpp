// tests/canopen: bus faults with the whole controller — plc/ hosted by the runtime on the drives of
// the in-process bus (--io canopen-sim: CANopen master, bus, drive simulator). Each fault must end
// in GroupErrorStop (quick stop, zero torque to every drive that still listens) within its
// configured time, with the reason visible to the PLC (0x603F of the drive), and a host reset must
// recover once the fault is gone.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "delta_application.hpp"
#include "deltaplc/canopen/canopen_io.hpp"
#include "deltaplc/drive_sim/drive_sim.hpp"
#include "deltaplc/runtime/runtime.hpp"

using namespace deltaplc;
using runtime::cli::DeltaApplication;
using runtime::cli::DeltaOptions;

namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kS = 1'000'000'000;

int state(const char* name) {
  for (int i = 0; i < 64; ++i)
    if (std::string(DeltaApplication::state_name(i)) == name) return i;
  return -1;
}

struct BusRig {
  DeltaApplication app;
  std::unique_ptr<runtime::Runtime> rt;
  int nonzero_torque_in_error_stop = 0;
  explicit BusRig(DeltaOptions o = options()) : app(std::move(o)) {
    rt = std::make_unique<runtime::Runtime>(app, app.io_driver(), runtime::RuntimeOptions{});
    rt->set_plant(app.plant());
    app.prepare(*rt);
    app.on_cycle = [this](DeltaApplication& a, runtime::OnlineAccess&, std::int64_t) {
      if (a.status().state != state("GroupErrorStop")) return;
      for (std::size_t d = 0; d < 3; ++d)
        nonzero_torque_in_error_stop += master().output(d, canopen::OutputObject::target_torque) != 0;
    };
  }
  static DeltaOptions options() {
    DeltaOptions o;
    o.simulated_plant = false;
    o.bus_io = "canopen-sim";
    o.auto_sequence = true;
    return o;
  }
  canopen::Master& master() { return app.bus_io()->canopen_io().master(); }
  canopen::InProcessBus& bus() { return *app.bus_io()->inprocess_bus(); }
  drive_sim::DriveSim& sim() { return *app.bus_io()->simulator(); }
  bool run_until(const std::function<bool()>& pred, std::int64_t max_ns) {
    const std::int64_t end = rt->now_ns() + max_ns;
    while (rt->now_ns() < end) {
      if (pred()) return true;
      rt->run_for(kMs);
    }
    return pred();
  }
  bool in(const char* s) const { return app.status().state == state(s); }
  std::int64_t read(const std::string& v) { return rt->online().read(v).as_int() & 0xFFFF; }  // WORDs
  // Powered and moving: the automatic cycle is running.
  void to_auto() {
    ASSERT_TRUE(run_until([&] { return std::string(DeltaApplication::phase_name(app.status().phase)) == "PhaseAuto"; }, 30 * kS));
    rt->run_for(200 * kMs);
  }
  // Time from now until GroupErrorStop.
  std::int64_t time_to_error_stop(std::int64_t max_ns) {
    const std::int64_t t0 = rt->now_ns();
    if (!run_until([&] { return in("GroupErrorStop"); }, max_ns)) return -1;
    return rt->now_ns() - t0;
  }
  // Host reset (rising edge of G_HostCmd.Reset), true when back in GroupStandby.
  bool reset() {
    rt->online().set<bool>("G_HostCmd.Reset", false);
    rt->run_for(5 * kMs);
    rt->online().set<bool>("G_HostCmd.Reset", true);
    const bool ok = run_until([&] { return in("GroupStandby"); }, 3 * kS);
    rt->online().set<bool>("G_HostCmd.Reset", false);
    return ok;
  }
};

}  // namespace

TEST(BusFault, HeartbeatLossStopsTheRobotWithinTheConsumerTimeAndResetRecovers) {
  BusRig r;
  r.to_auto();
  r.sim().node(1).set_silent(true);  // drive 2 stops answering (cable of one node pulled)
  const std::int64_t t = r.time_to_error_stop(2 * kS);
  ASSERT_GE(t, 0);
  // Either its missing TPDOs (10 cycles) or its heartbeat (200 ms) is seen first; the TPDOs here.
  EXPECT_LE(t, 200 * kMs + 50 * kMs + 5 * kMs);
  EXPECT_EQ(std::string(DeltaApplication::error_name(r.app.status().error_id)), "ErrDriveFault");
  const std::int64_t code = r.read("G_Drive2ErrorCode");
  EXPECT_TRUE(code == canopen::emcy::kCommunication || code == canopen::emcy::kHeartbeat) << std::hex << code;
  r.rt->run_for(300 * kMs);
  EXPECT_EQ(r.read("G_Drive2ErrorCode"), code);
  EXPECT_EQ(r.nonzero_torque_in_error_stop, 0);
  EXPECT_FALSE(r.reset());  // still silent: the reset cannot succeed
  r.sim().node(1).set_silent(false);
  r.rt->run_for(100 * kMs);
  const bool ok = r.reset();
  EXPECT_TRUE(ok) << DeltaApplication::phase_name(r.app.status().phase) << " " << DeltaApplication::error_name(r.app.status().error_id)
                  << " fault 0x" << std::hex << r.master().node(1).comm_fault << " phase " << canopen::to_string(r.master().node(1).phase)
                  << " missed " << std::dec << r.master().node(1).missed_cycles << " sw 0x" << std::hex << r.read("G_Drive2Statusword")
                  << " drive " << sim::plant::to_string(r.sim().plant().drive(1).state());
  EXPECT_EQ(r.master().node(1).comm_fault, 0);
}

TEST(BusFault, PureHeartbeatTimeoutIsMeasuredInTaskTime) {
  DeltaOptions o = BusRig::options();
  o.bus.tpdo_missing_limit = 100000;  // only the heartbeat consumer
  o.bus.heartbeat_timeout_ns = 120 * kMs;
  BusRig r(o);
  r.to_auto();
  // The silent node's position stands in its last TPDO while the arm moves: the PLC's own
  // standing-count check (ErrEncoderImplausible, issue 14) would stop first (next test). Off here,
  // so that the heartbeat consumer's timing is what is measured.
  r.rt->online().set<double>("Motion.Group.Config.FrozenTravelMax", 1e3);
  r.rt->online().set<double>("Motion.Group.Config.StillTorqueTime", 1e3);
  r.sim().node(2).set_silent(true);
  const std::int64_t t = r.time_to_error_stop(2 * kS);
  ASSERT_GE(t, 0);
  EXPECT_GE(t, 120 * kMs - 50 * kMs);
  EXPECT_LE(t, 120 * kMs + 3 * kMs);
  EXPECT_EQ(r.read("G_Drive3ErrorCode"), canopen::emcy::kHeartbeat);
}

// With the PLC's checks on, a silent node's stale position (its last TPDO) is seen by the PLC
// before the 120 ms heartbeat consumer: ErrEncoderImplausible on that axis, torque 0.
TEST(BusFault, StalePositionOfASilentNodeIsSeenByThePlcBeforeTheHeartbeatTimeout) {
  DeltaOptions o = BusRig::options();
  o.bus.tpdo_missing_limit = 100000;
  o.bus.heartbeat_timeout_ns = 120 * kMs;
  BusRig r(o);
  r.to_auto();
  r.sim().node(2).set_silent(true);
  const std::int64_t t = r.time_to_error_stop(2 * kS);
  ASSERT_GE(t, 0);
  EXPECT_LT(t, 120 * kMs);
  EXPECT_STREQ(DeltaApplication::error_name(r.app.status().error_id), "ErrEncoderImplausible");
  EXPECT_EQ(r.rt->online().read("Motion.Group.ErrorAxis").as_int(), 3);
  EXPECT_FALSE(r.app.status().homed);
  r.rt->run_for(200 * kMs);
  EXPECT_EQ(r.nonzero_torque_in_error_stop, 0);
}

TEST(BusFault, DriveFaultArrivesByStatuswordAndEmcyAndResets) {
  BusRig r;
  r.to_auto();
  r.sim().plant().inject_drive_fault(0, 0x2310);
  const std::int64_t t = r.time_to_error_stop(1 * kS);
  ASSERT_GE(t, 0);
  EXPECT_LE(t, 5 * kMs);
  EXPECT_EQ(r.read("G_Drive1ErrorCode"), 0x2310);
  EXPECT_EQ(r.master().node(0).last_emcy, 0x2310);
  EXPECT_EQ(r.nonzero_torque_in_error_stop, 0);
  EXPECT_TRUE(r.reset());  // transient: cleared by the fault reset
  EXPECT_EQ(r.master().node(0).last_emcy, 0x0000);  // error reset EMCY
}

TEST(BusFault, InterfaceDownStopsAtOnceAndResetAfterItIsUp) {
  BusRig r;
  r.to_auto();
  r.bus().set_link_down(true);
  const std::int64_t t = r.time_to_error_stop(1 * kS);
  ASSERT_GE(t, 0);
  EXPECT_LE(t, 3 * kMs);
  EXPECT_EQ(r.read("G_Drive1ErrorCode"), canopen::emcy::kBusOff);
  r.rt->run_for(100 * kMs);
  EXPECT_FALSE(r.reset());
  r.bus().set_link_down(false);
  r.rt->run_for(50 * kMs);
  EXPECT_TRUE(r.reset());
}

TEST(BusFault, GarbageBurstIsCountedAndTheRobotKeepsRunning) {
  BusRig r;
  r.to_auto();
  auto g = r.bus().attach();
  const int picks = r.app.status().cycles_done;
  for (int k = 0; k < 100; ++k) {  // 100 ms of garbage, 30 frames per cycle
    for (int j = 0; j < 10; ++j) {
      g->send(canopen::make_frame(0x7E0 + j, {0xDE, 0xAD}));          // unknown COB-IDs
      g->send(canopen::make_frame(0x181 + j % 3, {1, 2, 3}));         // TPDO COB-IDs, wrong DLC
      g->send(canopen::make_frame(0x581 + j % 3, {0x60, 0, 0, 0, 0, 0, 0, 0}));  // SDO answers nobody asked for
    }
    r.rt->run_for(kMs);
  }
  r.rt->run_for(2 * kS);
  EXPECT_TRUE(r.in("GroupMoving"));
  EXPECT_GT(r.app.status().cycles_done, picks) << DeltaApplication::phase_name(r.app.status().phase);
  EXPECT_GE(r.master().stats().unknown_cob, 1000u);
  EXPECT_GE(r.master().stats().malformed, 1000u);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(r.master().node(d).comm_fault, 0);
}

TEST(BusFault, LostRpdoFaultsTheDriveItselfWithinItsDeadlineAndResetRecovers) {
  BusRig r;
  r.to_auto();
  r.bus().set_wire_filter([](const canopen::CanFrame& f) { return f.id != 0x202; });  // RPDO1 of drive 2 lost
  const std::int64_t t = r.time_to_error_stop(1 * kS);
  ASSERT_GE(t, 0);
  // The drive's deadline (0x1400:5 = 10 ms, plant time), its fault reaction, the TPDO to the PLC.
  EXPECT_GE(t, 10 * kMs);
  EXPECT_LE(t, 10 * kMs + 4 * kMs);
  EXPECT_EQ(std::string(DeltaApplication::error_name(r.app.status().error_id)), "ErrDriveFault");
  EXPECT_EQ(r.read("G_Drive2ErrorCode"), canopen::emcy::kRpdoTimeout);
  EXPECT_EQ(r.master().node(1).last_emcy, canopen::emcy::kRpdoTimeout);
  EXPECT_EQ(r.master().node(1).comm_fault, 0);  // the master still hears the drive
  EXPECT_EQ(r.sim().plant().drive(1).state(), sim::plant::DriveState::fault);
  EXPECT_EQ(r.nonzero_torque_in_error_stop, 0);
  r.bus().set_wire_filter(nullptr);
  r.rt->run_for(20 * kMs);
  EXPECT_TRUE(r.reset());
  EXPECT_EQ(r.sim().node(1).counters().rpdo_timeouts, 1u);
}
