// tests/canopen: the CANopen layers on the in-process bus — SDO client against the drive
// simulator's server (every abort path, segmented transfers, out-of-order segments, timeouts,
// malformed frames), PDO packing, NMT, the master's start-up, heartbeat / TPDO supervision, EMCY.
#include <gtest/gtest.h>

#include <chrono>

#include "deltaplc/canopen/canopen_io.hpp"
#include "deltaplc/canopen/master.hpp"
#include "deltaplc/canopen/sdo.hpp"
#include "deltaplc/drive_sim/drive_sim.hpp"

using namespace deltaplc;
using namespace deltaplc::canopen;

namespace {

struct Bench {
  InProcessBus bus;
  std::unique_ptr<InProcessEndpoint> m = bus.attach(), s = bus.attach();
  drive_sim::DriveSim sim{*s};
  Bench() {
    m->set_wait_hook([this] { sim.pump(0); });
  }
  // Run the client until it is no longer busy (the simulator answers in this thread).
  SdoStatus run(SdoClient& c, std::int64_t now = 0) {
    for (int i = 0; i < 64 && c.busy(); ++i) {
      sim.pump(0);
      CanFrame f;
      while (m->receive(f)) c.on_frame(f, now);
    }
    return c.status();
  }
  // Frames the server sent since the last call.
  std::vector<CanFrame> answers() {
    sim.pump(0);
    std::vector<CanFrame> v;
    CanFrame f;
    while (m->receive(f)) v.push_back(f);
    return v;
  }
};

std::uint32_t abort_of(const CanFrame& f) {
  return static_cast<std::uint32_t>(f.data[4] | (f.data[5] << 8) | (f.data[6] << 16) | (f.data[7] << 24));
}

}  // namespace

TEST(Sdo, ExpeditedDownloadAndUploadRoundTrip) {
  Bench b;
  SdoClient c(*b.m, 1);
  ASSERT_TRUE(c.download_value(0x1017, 0, 77, 2, 0));
  EXPECT_EQ(b.run(c), SdoStatus::done);
  c.clear();
  ASSERT_TRUE(c.upload(0x1017, 0, 0));
  ASSERT_EQ(b.run(c), SdoStatus::done);
  ASSERT_EQ(c.data().size(), 2u);
  EXPECT_EQ(c.data()[0], 77);
  EXPECT_EQ(b.sim.node(0).od().get(0x1017, 0), 77);
}

TEST(Sdo, EveryServerAbortPathReachesTheClient) {
  Bench b;
  struct Case { bool upload; std::uint16_t index; std::uint8_t sub; std::int64_t value; std::size_t size; std::uint32_t code; };
  const Case cases[] = {
      {true, 0x2000, 0, 0, 0, sdo_abort::kNoObject},
      {true, 0x1018, 9, 0, 0, sdo_abort::kNoSubindex},
      {false, 0x6041, 0, 1, 2, sdo_abort::kReadOnly},
      {false, 0x1018, 0, 1, 1, sdo_abort::kReadOnly},          // const
      {false, 0x1017, 0, 1, 4, sdo_abort::kLengthHigh},
      {false, 0x1017, 0, 1, 1, sdo_abort::kLengthLow},
      {false, 0x1A00, 0, 9, 1, sdo_abort::kValueHigh},          // more than 8 mapped objects
      {false, 0x6060, 0, 8, 1, sdo_abort::kInvalidValue},       // only CST (10) is supported
      {false, 0x605A, 0, 3, 2, sdo_abort::kInvalidValue},
      {false, 0x1A00, 1, 0x20000010, 4, sdo_abort::kNoObject},  // maps a missing object
      {false, 0x1A00, 1, 0x10000020, 4, sdo_abort::kNotMappable},  // 0x1000 exists, not mappable
      {false, 0x1A00, 1, 0x60720010, 4, sdo_abort::kNotMappable},
      {false, 0x1A00, 1, 0x60410020, 4, sdo_abort::kLength},    // wrong length of 0x6041
      {false, 0x1600, 1, 0x60410010, 4, sdo_abort::kNotMappable},  // RPDO maps a read-only object
  };
  for (const Case& k : cases) {
    SdoClient c(*b.m, 1);
    ASSERT_TRUE(k.upload ? c.upload(k.index, k.sub, 0) : c.download_value(k.index, k.sub, k.value, k.size, 0));
    ASSERT_EQ(b.run(c), SdoStatus::aborted) << std::hex << k.index << ":" << int(k.sub);
    EXPECT_TRUE(c.aborted_by_server());
    EXPECT_EQ(c.abort_code(), k.code) << std::hex << k.index << ":" << int(k.sub) << " got " << c.abort_code();
  }
}

TEST(Sdo, PdoMappingRulesOfCia301) {
  Bench b;
  SdoClient c(*b.m, 2);
  auto write = [&](std::uint16_t i, std::uint8_t s, std::int64_t v, std::size_t n) {
    c.clear();
    EXPECT_TRUE(c.download_value(i, s, v, n, 0));
    return b.run(c) == SdoStatus::done ? 0u : c.abort_code();
  };
  // While the PDO is valid (COB-ID bit 31 clear) its mapping cannot change.
  EXPECT_EQ(write(0x1800, 1, 0x182, 4), 0u);
  EXPECT_EQ(write(0x1A00, 0, 0, 1), sdo_abort::kDeviceState);
  EXPECT_EQ(write(0x1800, 1, 0x183, 4), sdo_abort::kInvalidValue);  // a valid COB-ID cannot change
  EXPECT_EQ(write(0x1800, 1, 0x80000182, 4), 0u);
  EXPECT_EQ(write(0x1A00, 0, 0, 1), 0u);
  EXPECT_EQ(write(0x1A00, 1, 0x60640020, 4), 0u);
  EXPECT_EQ(write(0x1A00, 2, 0x606C0020, 4), 0u);
  EXPECT_EQ(write(0x1A00, 3, 0x60410010, 4), 0u);
  EXPECT_EQ(write(0x1A00, 0, 3, 1), sdo_abort::kPdoLength);  // 80 bits > 64
  EXPECT_EQ(write(0x1A00, 0, 2, 1), 0u);
  EXPECT_EQ(write(0x1A00, 1, 0x60410010, 4), sdo_abort::kDeviceState);  // sub 0 must be 0 first
  EXPECT_EQ(write(0x1800, 2, 241, 1), sdo_abort::kInvalidValue);
}

TEST(Sdo, SegmentedUploadOfAnIdentityAsManySegmentsAndServerToggleCheck) {
  // The drive's objects are at most 4 bytes: the segmented protocol runs against a server with a
  // larger object added for the test.
  InProcessBus bus;
  auto a = bus.attach(), b = bus.attach();
  ObjectDictionary od;
  od.add(0x2000, 0, "u32", 0x0007, Access::rw, 0);
  OdEntry* e = od.find(0x2000, 0);
  e->size = 20;
  e->value.assign(20, 0);
  for (int i = 0; i < 20; ++i) e->value[i] = static_cast<std::uint8_t>(i + 1);
  e->min = 1;
  e->max = 0;  // unchecked
  SdoServer server(*b, 5, od);
  SdoClient c(*a, 5);
  auto pump = [&] {
    CanFrame f;
    for (int i = 0; i < 50 && c.busy(); ++i) {
      while (b->receive(f)) server.on_frame(f, 0);
      while (a->receive(f)) c.on_frame(f, 0);
    }
  };
  ASSERT_TRUE(c.upload(0x2000, 0, 0));
  pump();
  ASSERT_EQ(c.status(), SdoStatus::done);
  ASSERT_EQ(c.data().size(), 20u);
  EXPECT_EQ(c.data()[19], 20);
  // Segmented download of 20 bytes, then the same value is read back.
  std::vector<std::uint8_t> d(20);
  for (int i = 0; i < 20; ++i) d[i] = static_cast<std::uint8_t>(100 + i);
  c.clear();
  ASSERT_TRUE(c.download(0x2000, 0, d, 0));
  pump();
  ASSERT_EQ(c.status(), SdoStatus::done);
  EXPECT_EQ(od.find(0x2000, 0)->value, d);

  // Out of order: the client repeats a segment with the same toggle bit → the server aborts 0x05030000.
  CanFrame f;
  a->send(make_frame(0x605, {0x21, 0x00, 0x20, 0x00, 14, 0, 0, 0}));  // initiate, 14 bytes
  while (b->receive(f)) server.on_frame(f, 0);
  a->send(make_frame(0x605, {0x00, 1, 2, 3, 4, 5, 6, 7}));  // segment, toggle 0
  while (b->receive(f)) server.on_frame(f, 0);
  a->send(make_frame(0x605, {0x00, 1, 2, 3, 4, 5, 6, 7}));  // toggle 0 again
  while (b->receive(f)) server.on_frame(f, 0);
  std::vector<CanFrame> got;
  while (a->receive(f)) got.push_back(f);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[2].data[0], 0x80);
  EXPECT_EQ(abort_of(got[2]), sdo_abort::kToggle);
  // A segment without a transfer → 0x05040001; block download (ccs 6) → 0x05040001.
  a->send(make_frame(0x605, {0x00, 1, 2, 3, 4, 5, 6, 7}));
  a->send(make_frame(0x605, {0xC6, 0x00, 0x20, 0x00, 0, 0, 0, 0}));
  while (b->receive(f)) server.on_frame(f, 0);
  got.clear();
  while (a->receive(f)) got.push_back(f);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(abort_of(got[0]), sdo_abort::kCommand);
  EXPECT_EQ(abort_of(got[1]), sdo_abort::kCommand);
}

TEST(Sdo, ClientAbortsOnWrongToggleFromServerAndOnMalformedResponse) {
  InProcessBus bus;
  auto a = bus.attach(), srv = bus.attach();
  SdoClient c(*a, 7);
  CanFrame f;
  ASSERT_TRUE(c.upload(0x2000, 0, 0));
  srv->send(make_frame(0x587, {0x41, 0x00, 0x20, 0x00, 14, 0, 0, 0}));  // segmented, 14 bytes
  while (a->receive(f)) c.on_frame(f, 0);
  ASSERT_TRUE(c.busy());
  srv->send(make_frame(0x587, {0x10, 1, 2, 3, 4, 5, 6, 7}));  // toggle 1 where 0 is due
  while (a->receive(f)) c.on_frame(f, 0);
  EXPECT_EQ(c.status(), SdoStatus::aborted);
  EXPECT_EQ(c.abort_code(), sdo_abort::kToggle);
  EXPECT_FALSE(c.aborted_by_server());
  ASSERT_TRUE(srv->receive(f));  // initiate upload request
  ASSERT_TRUE(srv->receive(f));  // upload-segment request
  ASSERT_TRUE(srv->receive(f));  // the client's abort to the server
  EXPECT_EQ(f.data[0], 0x80);
  EXPECT_EQ(abort_of(f), sdo_abort::kToggle);

  c.clear();
  ASSERT_TRUE(c.upload(0x2000, 0, 0));
  srv->send(make_frame(0x587, {0x43, 0x00, 0x20}));  // DLC 3: malformed
  while (a->receive(f)) c.on_frame(f, 0);
  EXPECT_EQ(c.abort_code(), sdo_abort::kCommand);
  EXPECT_EQ(c.stats().malformed, 1u);

  c.clear();
  ASSERT_TRUE(c.upload(0x2000, 0, 0));
  srv->send(make_frame(0x587, {0x4F, 0x01, 0x20, 0x00, 1, 0, 0, 0}));  // answer for another index
  while (a->receive(f)) c.on_frame(f, 0);
  EXPECT_EQ(c.abort_code(), sdo_abort::kGeneral);

  // Segmented upload whose data exceed the indicated size.
  c.clear();
  ASSERT_TRUE(c.upload(0x2000, 0, 0));
  srv->send(make_frame(0x587, {0x41, 0x00, 0x20, 0x00, 3, 0, 0, 0}));
  while (a->receive(f)) c.on_frame(f, 0);
  srv->send(make_frame(0x587, {0x01, 1, 2, 3, 4, 5, 6, 7}));  // 7 bytes, last
  while (a->receive(f)) c.on_frame(f, 0);
  EXPECT_EQ(c.abort_code(), sdo_abort::kLengthHigh);
}

TEST(Sdo, TimeoutAbortsAndTellsTheServer) {
  InProcessBus bus;
  auto a = bus.attach(), srv = bus.attach();
  SdoClient c(*a, 9, 100'000'000);
  ASSERT_TRUE(c.download_value(0x6040, 0, 6, 2, 1'000));
  c.poll(50'000'000);
  EXPECT_TRUE(c.busy());
  c.poll(100'001'000);
  EXPECT_EQ(c.status(), SdoStatus::aborted);
  EXPECT_EQ(c.abort_code(), sdo_abort::kTimeout);
  EXPECT_EQ(c.stats().timeouts, 1u);
  CanFrame f;
  ASSERT_TRUE(srv->receive(f));  // request
  ASSERT_TRUE(srv->receive(f));  // abort
  EXPECT_EQ(f.id, 0x609u);
  EXPECT_EQ(abort_of(f), sdo_abort::kTimeout);
  // A response arriving after the abort is counted as unexpected and changes nothing.
  srv->send(make_frame(0x589, {0x60, 0x40, 0x60, 0, 0, 0, 0, 0}));
  while (a->receive(f)) c.on_frame(f, 0);
  EXPECT_EQ(c.stats().unexpected, 1u);
  EXPECT_EQ(c.status(), SdoStatus::aborted);
}

TEST(Pdo, PackUnpackSignedAndLengthCheck) {
  const std::vector<PdoEntry> m = {{0x6041, 0, 16, false}, {0x6064, 0, 32, true}, {0x6077, 0, 16, true}};
  const std::int64_t v[3] = {0x1237, -123456789, -1500};
  CanFrame f;
  f.id = 0x181;
  pack_pdo(m, v, f);
  EXPECT_EQ(f.dlc, 8);
  EXPECT_EQ(f.data[0], 0x37);
  std::int64_t out[3] = {};
  ASSERT_TRUE(unpack_pdo(m, f, out));
  EXPECT_EQ(out[0], 0x1237);
  EXPECT_EQ(out[1], -123456789);
  EXPECT_EQ(out[2], -1500);
  f.dlc = 6;  // wrong DLC: refused, values untouched
  std::int64_t keep[3] = {1, 2, 3};
  EXPECT_FALSE(unpack_pdo(m, f, keep));
  EXPECT_EQ(keep[1], 2);
  EXPECT_EQ(mapping_value(m[1]), 0x60640020u);
  EXPECT_EQ(entry_from_mapping(0x60770010).index, 0x6077);
}

namespace {

// The master and the drive simulator on one in-process bus, stepped cycle by cycle as the runtime would.
struct System {
  InProcessBus bus;
  std::unique_ptr<InProcessEndpoint> m = bus.attach(), s = bus.attach();
  drive_sim::DriveSim sim{*s};
  CanopenIo io;
  runtime::IoImage image{97, 48, 0};
  explicit System(MasterConfig cfg = {}) : io(*m, options(cfg)) {
    m->set_wait_hook([this] { sim.pump(0); });
  }
  static CanopenIoOptions options(MasterConfig cfg) {
    CanopenIoOptions o;
    o.master = std::move(cfg);
    o.lockstep_wait_ns = 20'000'000;
    return o;
  }
  void cycle() {
    io.read_inputs(image);
    io.write_outputs(image);
    io.advance(1'000'000);
  }
  std::uint16_t statusword(int d) const { return static_cast<std::uint16_t>(image.data(runtime::IoArea::Input)[32 * d] | (image.data(runtime::IoArea::Input)[32 * d + 1] << 8)); }
  std::int32_t input32(int d, int at) const {
    const std::uint8_t* p = image.data(runtime::IoArea::Input) + 32 * d + at;
    return static_cast<std::int32_t>(p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24));
  }
  std::int32_t position(int d) const { return input32(d, 4); }
  std::int32_t velocity(int d) const { return input32(d, 8); }
  void enable_all() {
    for (std::uint16_t cw : {0x06, 0x07, 0x0F}) {
      for (int d = 0; d < 3; ++d) controlword(d, cw);
      for (int k = 0; k < 200; ++k) cycle();  // enable waits for the holding brake to open
    }
  }
  std::uint16_t error_code(int d) const { return static_cast<std::uint16_t>(image.data(runtime::IoArea::Input)[32 * d + 14] | (image.data(runtime::IoArea::Input)[32 * d + 15] << 8)); }
  void controlword(int d, std::uint16_t cw) {
    image.data(runtime::IoArea::Output)[16 * d] = static_cast<std::uint8_t>(cw);
    image.data(runtime::IoArea::Output)[16 * d + 1] = static_cast<std::uint8_t>(cw >> 8);
    image.data(runtime::IoArea::Output)[16 * d + 2] = 10;
  }
};

}  // namespace

TEST(Master, StartupConfiguresEveryNodeAndTheDrivesAnswerEverySync) {
  System s;
  ASSERT_TRUE(s.io.start()) << s.io.error();
  s.cycle();
  s.cycle();  // the simulator has taken the NMT start (it answers when the master waits)
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(s.sim.node(d).nmt_state(), NmtState::operational);
    EXPECT_EQ(s.sim.node(d).od().get(0x1A00, 0), 3);
    EXPECT_EQ(s.sim.node(d).od().get(0x1A00, 1), 0x60410010);
    EXPECT_EQ(s.sim.node(d).od().get(0x1800, 1), 0x181 + d);
    EXPECT_EQ(s.sim.node(d).od().get(0x1801, 1), kCobIdInvalid | (0x281 + d));  // compact: no TPDO2
    EXPECT_EQ(s.sim.node(d).od().get(0x1017, 0), 50);
    EXPECT_EQ(s.sim.node(d).od().get(0x6060, 0), 10);
  }
  for (int k = 0; k < 50; ++k) s.cycle();
  for (int d = 0; d < 3; ++d) {
    EXPECT_TRUE(s.io.master().node(d).mode_confirmed);
    EXPECT_EQ(s.io.master().node(d).comm_fault, 0);
    EXPECT_GE(s.io.master().node(d).tpdo_received, 49u);
    EXPECT_EQ(s.statusword(d) & 0x4F, 0x40);  // switch on disabled
  }
  s.enable_all();  // CiA 402 through the bus: shutdown → switch on → enable operation
  for (int d = 0; d < 3; ++d) EXPECT_EQ(s.statusword(d) & 0x6F, 0x27) << d;  // operation enabled
  EXPECT_EQ(s.io.master().stats().unknown_cob, 0u);
}

TEST(Master, StartupRefusedByADriveIsReportedWithTheAbortCode) {
  MasterConfig cfg;
  cfg.extra_steps.push_back(SdoStep{false, 0x6060, 0, 3, 1});  // profile velocity: not supported
  System s(cfg);
  EXPECT_FALSE(s.io.start());
  EXPECT_NE(s.io.error().find("0x06090030"), std::string::npos) << s.io.error();
  s.cycle();
  EXPECT_EQ(s.statusword(0), 0x0008);  // reads as a faulted drive
  EXPECT_EQ(s.error_code(0), emcy::kParameter);
}

TEST(Master, WrongScalingIsRefusedAtStartup) {
  MasterConfig cfg;
  System s(cfg);
  s.sim.node(1).od().set(0x6091, 1, 20);  // a 20:1 gear where the PLC assumes 16:1
  EXPECT_FALSE(s.io.start());
  EXPECT_NE(s.io.error().find("0x6091:01 is 20, expected 16"), std::string::npos) << s.io.error();
}

TEST(Master, HeartbeatLossFaultsTheNodeWithinTheTimeoutAndResetRecovers) {
  MasterConfig cfg;
  cfg.heartbeat_timeout_ns = 150'000'000;
  cfg.tpdo_missing_limit = 1000;  // only the heartbeat here
  System s(cfg);
  ASSERT_TRUE(s.io.start());
  for (int k = 0; k < 100; ++k) s.cycle();
  s.sim.node(1).set_silent(true);
  int faulted_after = -1;
  for (int k = 0; k < 400 && faulted_after < 0; ++k) {
    s.cycle();
    if (s.statusword(1) == 0x0008) faulted_after = k;
  }
  ASSERT_GE(faulted_after, 0);
  EXPECT_LE(faulted_after, 150 + 50 + 2);  // timeout + one heartbeat period + a cycle
  EXPECT_EQ(s.error_code(1), emcy::kHeartbeat);
  EXPECT_EQ(s.statusword(0) & 0x4F, 0x40);  // the others unaffected
  // Reset while the node is still silent: stays faulted.
  s.controlword(1, 0x80);
  s.cycle();
  s.controlword(1, 0x00);
  for (int k = 0; k < 5; ++k) s.cycle();
  EXPECT_EQ(s.statusword(1), 0x0008);
  // Back on the bus, then a reset edge: recovered.
  s.sim.node(1).set_silent(false);
  for (int k = 0; k < 100; ++k) s.cycle();
  s.controlword(1, 0x80);
  s.cycle();
  s.controlword(1, 0x00);
  for (int k = 0; k < 3; ++k) s.cycle();
  EXPECT_EQ(s.io.master().node(1).comm_fault, 0);
  EXPECT_NE(s.statusword(1), 0x0008);
}

TEST(Master, MissingTpdosLinkDownAndGarbage) {
  System s;
  ASSERT_TRUE(s.io.start());
  for (int k = 0; k < 20; ++k) s.cycle();
  // Garbage: unknown COB-IDs, a TPDO with the wrong DLC, an error frame — counted, ignored.
  auto g = s.bus.attach();
  g->send(make_frame(0x7F0, {1, 2, 3}));
  g->send(make_frame(0x181, {1, 2, 3}));  // TPDO1 of node 1 with DLC 3
  CanFrame err;
  err.err = true;
  err.id = 0x004;
  g->send(err);
  for (int k = 0; k < 5; ++k) s.cycle();
  EXPECT_GE(s.io.master().stats().unknown_cob, 1u);
  EXPECT_EQ(s.io.master().node(0).tpdo_malformed, 1u);
  EXPECT_EQ(s.io.master().stats().error_frames, 1u);
  EXPECT_EQ(s.io.master().node(0).comm_fault, 0);  // one bad frame is not a fault
  // TPDOs of node 3 lost on the wire: faulted after tpdo_missing_limit cycles with 0x8100.
  s.bus.set_wire_filter([](const CanFrame& f) { return f.id != 0x183 && f.id != 0x283; });
  int n = 0;
  while (s.statusword(2) != 0x0008 && n < 100) { s.cycle(); ++n; }
  EXPECT_LE(n, s.io.master().config().tpdo_missing_limit + 2);
  EXPECT_EQ(s.error_code(2), emcy::kCommunication);
  s.bus.set_wire_filter(nullptr);
  // Interface down: every node faulted with 0x8140 at the next cycle.
  s.bus.set_link_down(true);
  s.cycle();
  s.cycle();
  EXPECT_EQ(s.error_code(0), emcy::kBusOff);
  EXPECT_EQ(s.error_code(1), emcy::kBusOff);
  s.bus.set_link_down(false);
  for (int k = 0; k < 5; ++k) s.cycle();
  for (int d = 0; d < 3; ++d) {
    s.controlword(d, 0x80);
  }
  s.cycle();
  for (int k = 0; k < 3; ++k) s.cycle();
  for (int d = 0; d < 3; ++d) EXPECT_EQ(s.io.master().node(d).comm_fault, 0) << d;
}

TEST(Master, DriveFaultArrivesAsStatuswordAndEmcy) {
  System s;
  ASSERT_TRUE(s.io.start());
  for (int k = 0; k < 20; ++k) s.cycle();
  s.sim.plant().inject_drive_fault(0, 0x2310);
  for (int k = 0; k < 5; ++k) s.cycle();
  EXPECT_EQ(s.statusword(0) & 0x4F, 0x08);
  EXPECT_EQ(s.error_code(0), 0x2310);  // TPDO4 0x603F
  EXPECT_EQ(s.io.master().node(0).last_emcy, 0x2310);
  EXPECT_EQ(s.io.master().node(0).emcy_count, 1u);
  EXPECT_EQ(s.io.master().node(0).comm_fault, 0);  // a drive fault, not a bus fault
}

// The default (compact) mapping: 0x606C is not on the bus, the image's velocity is the master's
// 1 ms difference of 0x6064; the full mapping carries the drive's own 0x606C in TPDO2.
TEST(Master, CompactMappingDerivesVelocityFullMappingCarriesTheDrives) {
  for (bool compact : {true, false}) {
    MasterConfig cfg;
    cfg.derive_velocity = compact;
    System s(cfg);
    ASSERT_TRUE(s.io.start()) << s.io.error();
    s.enable_all();  // the arms hang on the motors at zero torque: they move
    int moving = 0;
    std::int32_t prev[3] = {s.position(0), s.position(1), s.position(2)};
    for (int k = 0; k < 100; ++k) {
      s.cycle();
      for (int d = 0; d < 3; ++d) {
        const std::int32_t p = s.position(d), v = s.velocity(d);
        if (compact) EXPECT_EQ(v, (p - prev[d]) * 1000) << d << " " << k;  // counts per 1 ms SYNC period
        else EXPECT_EQ(v, s.sim.node(d).od().get(0x606C, 0)) << d << " " << k;
        moving += v != 0;
        prev[d] = p;
      }
    }
    EXPECT_GT(moving, 100) << compact;
    for (int d = 0; d < 3; ++d) EXPECT_EQ((s.sim.node(d).od().get(0x1801, 1) & kCobIdInvalid) != 0, compact);
  }
}

TEST(Nmt, StopSilencesPdosAndBootupAfterResetIsSeen) {
  System s;
  ASSERT_TRUE(s.io.start());
  for (int k = 0; k < 10; ++k) s.cycle();
  const std::uint64_t before = s.io.master().node(1).tpdo_received;
  s.io.master().nmt(NmtCommand::stop, 2);
  for (int k = 0; k < 5; ++k) s.cycle();
  EXPECT_EQ(s.sim.node(1).nmt_state(), NmtState::stopped);
  EXPECT_LE(s.io.master().node(1).tpdo_received, before + 2);
  s.io.master().nmt(NmtCommand::reset_communication, 2);
  for (int k = 0; k < 3; ++k) s.cycle();
  EXPECT_EQ(s.io.master().node(1).bootups, 2u);  // power-on and this reset
  EXPECT_EQ(s.error_code(1), emcy::kHeartbeat);   // it lost its configuration: faulted
  EXPECT_EQ(s.sim.node(1).od().get(0x1A00, 0), 0);
}

TEST(Eds, CommittedFileIsTheSimulatorsObjectDictionary) {
  InProcessBus bus;
  auto ep = bus.attach();
  drive_sim::DriveSim sim(*ep);
  const std::string eds = drive_sim::write_eds(sim.node(0).od());
  FILE* f = std::fopen(DELTAPLC_EDS_FILE, "rb");
  ASSERT_NE(f, nullptr) << DELTAPLC_EDS_FILE;
  std::string committed;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) committed.append(buf, n);
  std::fclose(f);
  EXPECT_EQ(committed, eds) << "regenerate: deltaplc-drive-sim --write-eds sim/drive_sim/deltaplc_drive.eds";
  EXPECT_NE(eds.find("[1A00sub1]"), std::string::npos);
  EXPECT_NE(eds.find("DefaultValue=$NODEID+0x80000180"), std::string::npos);
}

// The master and the drive simulator with a third node flooding the bus (100 frames of flood_id per
// cycle, from the master's wait hook, ahead of the drives' answers); small queues overflow.
struct FloodRig {
  InProcessBus bus;
  std::unique_ptr<InProcessEndpoint> m, s, flood;
  drive_sim::DriveSim sim;
  CanopenIo io;
  runtime::IoImage image{97, 48, 0};
  bool flooding = false;
  FloodRig(std::size_t master_queue, std::size_t drive_queue, std::uint32_t flood_id)
      : m(bus.attach(master_queue)), s(bus.attach(drive_queue)), flood(bus.attach()), sim(*s), io(*m, options()) {
    m->set_wait_hook([this, flood_id] {
      if (flooding)
        for (int j = 0; j < 100; ++j) flood->send(make_frame(flood_id, {0, 0, 0, 0, 0, 0, 0, 0}));
      sim.pump(0);
    });
  }
  static CanopenIoOptions options() {
    CanopenIoOptions o;
    o.lockstep_wait_ns = 20'000'000;
    return o;
  }
  void cycle() { io.read_inputs(image); io.write_outputs(image); io.advance(1'000'000); }
};

TEST(Master, OverloadThatLosesTpdosFaultsWithCanOverrunAndRecovers) {
  // A saturated bus: more frames arrive than the master's receive queue holds, ahead of the drives'
  // answers, so TPDOs are lost (counted as dropped) — after tpdo_missing_limit cycles: 0x8110.
  FloodRig r(64, 4096, 0x001);
  ASSERT_TRUE(r.io.start());
  for (int k = 0; k < 20; ++k) r.cycle();
  ASSERT_EQ(r.io.master().node(0).comm_fault, 0);
  r.flooding = true;
  int n = 0;
  while (r.io.master().node(0).comm_fault == 0 && n < 50) { r.cycle(); ++n; }
  EXPECT_LE(n, r.io.master().config().tpdo_missing_limit + 2);
  EXPECT_EQ(r.io.master().node(0).comm_fault, emcy::kCanOverrun);
  EXPECT_GT(r.m->stats().rx_dropped, 0u);
  r.io.read_inputs(r.image);
  EXPECT_EQ(r.image.data(runtime::IoArea::Input)[0], 0x08);  // reads as Fault
  r.flooding = false;
  for (int k = 0; k < 5; ++k) r.cycle();
  for (int d = 0; d < 3; ++d) r.image.data(runtime::IoArea::Output)[16 * d] = 0x80;  // fault reset edge
  r.cycle();
  for (int d = 0; d < 3; ++d) EXPECT_EQ(r.io.master().node(d).comm_fault, 0) << d;
}

// The drive's side of the communication supervision (CiA 301 RPDO deadline 0x1400:5, SYNC timeout
// armed by 0x1006) and its reaction per 0x6007 (CiA 402 abort connection option code), written by
// the master's SDO start-up like any other parameter.
TEST(DriveSim, RpdoLossReactsPer6007AndTheFaultResets) {
  using sim::plant::DriveState;
  const DriveState expect[4] = {DriveState::operation_enabled, DriveState::fault, DriveState::switch_on_disabled,
                                DriveState::quick_stop_active};
  for (std::int16_t option = 0; option <= 3; ++option) {
    MasterConfig cfg;
    cfg.extra_steps.push_back(SdoStep{false, 0x6007, 0, option, 2});
    System s(cfg);
    ASSERT_TRUE(s.io.start()) << s.io.error();
    EXPECT_EQ(s.sim.node(1).od().get(0x1400, 5), 10);    // the master's deadline, ms
    EXPECT_EQ(s.sim.node(1).od().get(0x1006, 0), 1000);  // SYNC period, us
    s.enable_all();
    ASSERT_EQ(s.sim.plant().drive(1).state(), DriveState::operation_enabled);
    s.bus.set_wire_filter([](const CanFrame& f) { return f.id != 0x202; });  // drive 2's RPDO1 lost
    int n = 0;
    while (s.sim.node(1).counters().rpdo_timeouts == 0 && n < 100) { s.cycle(); ++n; }
    EXPECT_GE(n, 10) << option;  // the deadline, not earlier
    EXPECT_LE(n, 12) << option;
    s.cycle();
    s.cycle();
    EXPECT_EQ(s.io.master().node(1).last_emcy, emcy::kRpdoTimeout) << option;
    EXPECT_EQ(s.sim.plant().drive(1).state(), expect[option]) << option << " " << sim::plant::to_string(s.sim.plant().drive(1).state());
    EXPECT_EQ(s.sim.plant().drive(0).state(), DriveState::operation_enabled);  // the others unaffected
    EXPECT_EQ(s.io.master().node(1).comm_fault, 0);  // its TPDOs keep coming: not a master-side fault
    for (int k = 0; k < 30; ++k) s.cycle();
    EXPECT_EQ(s.sim.node(1).counters().rpdo_timeouts, 1u) << "one reaction per loss";
    if (option == 1) {
      EXPECT_EQ(s.statusword(1) & 0x4F, 0x08);
      EXPECT_EQ(s.error_code(1), emcy::kRpdoTimeout);
      s.bus.set_wire_filter(nullptr);
      s.controlword(1, 0x80);  // fault reset edge
      for (int k = 0; k < 5; ++k) s.cycle();
      EXPECT_EQ(s.statusword(1) & 0x4F, 0x40);  // switch on disabled
      EXPECT_EQ(s.io.master().node(1).last_emcy, 0x0000);  // error reset
    }
  }
}

TEST(Master, DriveWithoutTheOptionalSupervisionObjectsIsConfiguredWithoutThem) {
  System s;
  // Node 2 as an older CiA 301 drive: no 0x1006, no RPDO deadline (sub 5 of 0x1400).
  s.sim.node(1).od().find(0x1006, 0)->on_write = [](const std::vector<std::uint8_t>&) { return sdo_abort::kNoObject; };
  s.sim.node(1).od().find(0x1400, 5)->on_write = [](const std::vector<std::uint8_t>&) { return sdo_abort::kNoSubindex; };
  ASSERT_TRUE(s.io.start()) << s.io.error();
  EXPECT_EQ(s.io.master().node(1).skipped_optional, 2u);
  EXPECT_EQ(s.io.master().node(0).skipped_optional, 0u);
  EXPECT_EQ(s.sim.node(1).od().get(0x1400, 5), 0);
  EXPECT_EQ(s.sim.node(0).od().get(0x1400, 5), 10);
  // Another refusal of the same objects is still a start-up error.
  System t;
  t.sim.node(2).od().find(0x1006, 0)->on_write = [](const std::vector<std::uint8_t>&) { return sdo_abort::kInvalidValue; };
  EXPECT_FALSE(t.io.start());
  EXPECT_NE(t.io.error().find("node 3: SDO abort 0x06090030"), std::string::npos) << t.io.error();
}

TEST(DriveSim, SyncLossAfterItsTimeoutFaultsEveryDriveOnlyWhenArmed) {
  for (bool armed : {true, false}) {
    System s;
    ASSERT_TRUE(s.io.start());
    s.enable_all();  // the drive simulator's wall clock is 0 at every SYNC here
    if (!armed)
      for (int d = 0; d < 3; ++d) s.sim.node(d).od().set(0x1006, 0, 0);
    s.sim.tick(190'000'000);  // the master stopped: no SYNC for 190 ms (timeout 200 ms)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(s.sim.node(d).counters().sync_timeouts, 0u);
    s.sim.tick(210'000'000);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(s.sim.node(d).counters().sync_timeouts, armed ? 1u : 0u) << d;
    s.sim.tick(400'000'000);
    s.io.master().poll(0);
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(s.sim.node(d).counters().sync_timeouts, armed ? 1u : 0u) << d;
      EXPECT_EQ(s.io.master().node(d).last_emcy, armed ? emcy::kSyncLost : 0) << d;
    }
    s.cycle();  // SYNC again: the fault reaction (0x6007 = 1) before any new torque is applied
    s.cycle();
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(s.sim.plant().drive(d).state(), armed ? sim::plant::DriveState::fault : sim::plant::DriveState::operation_enabled) << d;
  }
}

namespace {
std::int64_t g_clock_ns = 0, g_clock_step_ns = 1'000'000;
std::int64_t fake_clock() { return g_clock_ns += g_clock_step_ns; }  // each reading g_clock_step_ns later
}  // namespace

TEST(DriveSim, ASyncTakenLateInALongBurstIsDatedWhenTakenNotAtTheBurstsStart) {
  // The UML masterloss scenario under hypervisor steal: wait() returned, the clock was read, then the
  // drive simulator worked through SYNCs for milliseconds while the last SYNC arrived; dated to the
  // burst's start, its SYNC timeout fired 198 ms after that SYNC instead of >= 200 ms.
  System s;
  ASSERT_TRUE(s.io.start());
  s.enable_all();
  s.sim.pump(0);  // the last cycle's RPDOs
  for (int k = 0; k < 8; ++k) ASSERT_TRUE(s.m->send(make_frame(kCobSync, {})));
  g_clock_ns = 0;
  g_clock_step_ns = 1'000'000;  // a frame takes 1 ms
  // 5 ms of work per call, the rest left for the next call (tick() must not wait for a long stream)
  EXPECT_EQ(s.sim.pump(0, fake_clock), 5u);
  EXPECT_FALSE(s.sim.drained());
  const std::uint64_t before = s.sim.syncs();
  g_clock_ns = 0;
  EXPECT_EQ(s.sim.pump(0, fake_clock), 3u);  // the last SYNC read at 3 ms
  EXPECT_TRUE(s.sim.drained());
  EXPECT_EQ(s.sim.syncs(), before + 3);
  s.sim.tick(202'000'000);  // 199 ms after it (dated at the burst's start: 202 ms, a timeout)
  for (int d = 0; d < 3; ++d) EXPECT_EQ(s.sim.node(d).counters().sync_timeouts, 0u) << d;
  s.sim.tick(204'000'000);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(s.sim.node(d).counters().sync_timeouts, 1u) << d;
  EXPECT_EQ(s.sim.longest_tick_gap_ns(), 2'000'000);  // between the two ticks: what a test allows for a late detection
}

namespace {
// A clock whose 5th reading comes after a 300 ms stall of the simulator, during which the master sent
// three SYNCs (they wait in the simulator's queue).
int g_stall_reads = 0;
InProcessEndpoint* g_stall_master = nullptr;
std::int64_t stalling_clock() {
  if (++g_stall_reads == 5) {
    g_clock_ns += 300'000'000;
    for (int k = 0; k < 3; ++k) (void)g_stall_master->send(make_frame(kCobSync, {}));
  }
  return g_clock_ns += 10'000;
}
}  // namespace

TEST(DriveSim, AStallOfTheSimulatorWithSyncsQueuedIsNoSyncLoss) {
  // serve() reads the time before the queue and judges the timeout only once the queue is empty: a
  // stall after the pump (longer than the 200 ms SYNC timeout) is not taken for a silence. With the
  // time read after the pump, the 5th reading would have judged 300 ms without SYNC.
  System s;
  ASSERT_TRUE(s.io.start());
  s.enable_all();
  s.sim.pump(0);
  g_clock_ns = 0;
  g_stall_reads = 0;
  g_stall_master = s.m.get();
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(s.m->send(make_frame(kCobSync, {})));
  s.sim.serve(stalling_clock);  // reads 1..4: the time, then one per frame
  EXPECT_EQ(g_stall_reads, 4);
  s.sim.serve(stalling_clock);  // read 5: after the stall, the three SYNCs queued
  s.sim.serve(stalling_clock);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(s.sim.node(d).counters().sync_timeouts, 0u) << d;
  EXPECT_GE(s.sim.longest_tick_gap_ns(), 300'000'000);  // the stall is reported
  g_clock_ns += 250'000'000;  // a real silence
  s.sim.serve(stalling_clock);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(s.sim.node(d).counters().sync_timeouts, 1u) << d;
}

TEST(DriveSim, ReceiveQueueOverflowIsReportedByEmcy8110OncePerEpisode) {
  // Overload seen from the drives: their receive queue overflows (frames lost, SO_RXQ_OVFL on a
  // real socket); each drive sends EMCY 0x8110 once per episode — a warning, the robot runs on.
  FloodRig r(4096, 64, 0x7E0);
  ASSERT_TRUE(r.io.start());
  for (int k = 0; k < 20; ++k) r.cycle();
  for (int d = 0; d < 3; ++d) ASSERT_EQ(r.sim.node(d).counters().overruns, 0u);
  for (int episode = 1; episode <= 2; ++episode) {
    r.flooding = true;
    for (int k = 0; k < 20; ++k) r.cycle();
    r.flooding = false;
    for (int k = 0; k < 5; ++k) r.cycle();
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(r.sim.node(d).counters().overruns, static_cast<std::uint64_t>(episode)) << d;
      EXPECT_EQ(r.io.master().node(d).last_emcy, emcy::kCanOverrun) << d;
      EXPECT_EQ(r.io.master().node(d).comm_fault, 0) << d;  // its RPDOs and SYNC came first: no loss
    }
  }
  EXPECT_GT(r.s->stats().rx_dropped, 0u);
  EXPECT_EQ(r.m->stats().rx_dropped, 0u);
}
