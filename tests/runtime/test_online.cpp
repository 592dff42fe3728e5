// Online access by name: read, one-shot write, force/release, typed access, bad input.
#include <gtest/gtest.h>

#include "support.hpp"

using namespace rtt;

TEST(RuntimeOnline, ReadsLiveValuesByName) {
  FixtureApp app;
  TestDriver drv;
  drv.setpoint = 21;
  rt::Runtime r(app, drv);
  rt::OnlineAccess& on = r.online();
  EXPECT_EQ(on.read_text("Main.ramp"), "10");
  EXPECT_EQ(on.read_text("G_Name"), "'fixture'");
  EXPECT_EQ(on.read_text("G_Period"), "T#1ms");
  EXPECT_EQ(on.read_text("Slow.axis.vel"), "0.5");
  r.run_for(3 * kMs);
  EXPECT_EQ(on.read_text("Main.count"), "3");
  EXPECT_EQ(on.read_text("%QW1"), "42");
  EXPECT_EQ(on.get<iec::DINT>("Main.count"), 3);
  EXPECT_EQ(on.get<iec::INT>("G_Drive"), 42);
  EXPECT_EQ(on.get<std::string>("Slow.label"), "slow");
  EXPECT_EQ(on.get<iec::TIME>("G_Period").ns, kMs);
  EXPECT_EQ(on.read("Main.state").as_int(), 1);  // an enumeration reads as its integer base
  EXPECT_EQ(on.read("Main.count").code(), iec::TypeCode::DINT);
}

TEST(RuntimeOnline, WriteIsAppliedAtTheStartOfTheNextCycleOnce) {
  FixtureApp app;
  rt::NullIoDriver drv;
  rt::Runtime r(app, drv);
  rt::OnlineAccess& on = r.online();
  r.run_for(5 * kMs);
  on.write("Main.count", "1000");
  on.set<iec::LREAL>("G_Speed", 2.5);
  on.set<std::string>("G_Name", "new name");
  EXPECT_EQ(on.get<iec::DINT>("Main.count"), 5);  // queued, not yet applied
  EXPECT_EQ(runtime_fixture::G_Speed, 1.5);
  r.step();
  EXPECT_EQ(on.get<iec::DINT>("Main.count"), 1001);  // applied before the program, which counted on
  EXPECT_EQ(runtime_fixture::G_Speed, 2.5);
  EXPECT_EQ(on.read_text("G_Name"), "'new name'");
  r.run_for(3 * kMs);  // now is 5 ms (the start of the last cycle): releases 6 and 7 ms
  EXPECT_EQ(on.get<iec::DINT>("Main.count"), 1003);  // once only
}

TEST(RuntimeOnline, ForcedValuesWinOverProgramInputsAndOutputsUntilReleased) {
  FixtureApp app;
  TestDriver drv;
  drv.setpoint = 10;
  rt::Runtime r(app, drv);
  rt::OnlineAccess& on = r.online();
  Trace trace;
  std::vector<iec::DINT> count_seen;
  trace.on_start = [&](const rt::CycleInfo& i) {
    if (i.task == 0) count_seen.push_back(app.program().Main.count);
  };
  r.set_observer(&trace);

  on.force("Main.count", "5");  // an internal variable the program increments
  on.force("G_Setpoint", "100");  // an input (%IW1): the program must see 100, not the driver's 10
  EXPECT_TRUE(on.is_forced("main.count"));
  r.run_for(10 * kMs);
  EXPECT_EQ(app.program().Main.count, 5);  // re-applied before the output write
  EXPECT_EQ(count_seen, std::vector<iec::DINT>(10, 5));  // and after the input latch
  EXPECT_EQ(drv.writes.back().drive, 200);
  EXPECT_EQ(app.program().Main.history[2], 100);  // count is 6 in the program: history[6 MOD 4]

  on.force("G_Drive", "-1");  // an output (%QW1): the driver gets -1 whatever the program computes
  r.run_for(5 * kMs);
  EXPECT_EQ(drv.writes.back().drive, -1);
  const auto listed = on.forced();
  ASSERT_EQ(listed.size(), 3u);

  on.force("Main.count", "7");  // re-forcing replaces the value
  r.step();
  EXPECT_EQ(app.program().Main.count, 7);
  EXPECT_EQ(on.forced().size(), 3u);

  on.release("G_Drive");
  on.release("G_Setpoint");
  on.release("Main.count");
  EXPECT_FALSE(on.is_forced("Main.count"));
  EXPECT_TRUE(on.forced().empty());
  r.step();
  EXPECT_EQ(app.program().Main.count, 8);  // counts on from the last forced value
  EXPECT_EQ(drv.writes.back().drive, 20);  // the driver's setpoint again
}

TEST(RuntimeOnline, ForcedStringAndTime) {
  FixtureApp app;
  rt::NullIoDriver drv;
  rt::Runtime r(app, drv);
  rt::OnlineAccess& on = r.online();
  on.force("G_Name", "'forced $'name$''");
  on.force_value<iec::TIME>("G_Period", iec::ms(7));
  r.step();
  EXPECT_EQ(on.read_text("G_Name"), "'forced $'name$''");
  EXPECT_EQ(runtime_fixture::G_Period.ns, 7 * kMs);
  const auto listed = on.forced();
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_EQ(listed[0].name, "G_Name");
  EXPECT_EQ(listed[0].value.text(), "forced 'name'");
  on.release_all();
  EXPECT_TRUE(on.forced().empty());
}

TEST(RuntimeOnline, BadInputGivesAClearErrorAndChangesNothing) {
  FixtureApp app;
  rt::NullIoDriver drv;
  rt::Runtime r(app, drv);
  rt::OnlineAccess& on = r.online();
  r.run_for(2 * kMs);
  auto snapshot = [&] {
    std::vector<std::string> s;
    for (const rt::Variable& v : r.variables()) s.push_back(v.load().to_string());
    return s;
  };
  const auto before = snapshot();
  EXPECT_THROW(on.read("Main.cont"), rt::UnknownVariable);
  EXPECT_THROW(on.write("Main.cont", "1"), rt::UnknownVariable);
  EXPECT_THROW(on.force("Nope", "1"), rt::UnknownVariable);
  EXPECT_THROW(on.release("Nope"), rt::UnknownVariable);
  EXPECT_THROW(on.write("Main.count", "abc"), rt::BadValue);
  EXPECT_THROW(on.write("Main.grid[1,1]", "300"), rt::BadValue);  // SINT
  EXPECT_THROW(on.force("Main.ramp", "1.5"), rt::BadValue);
  EXPECT_THROW(on.force("G_Name", "'seventeen chars!!'"), rt::BadValue);  // capacity 16
  EXPECT_THROW(on.force("G_Period", "5"), rt::BadValue);                   // a TIME needs a unit
  EXPECT_THROW(on.release("Main.count"), std::invalid_argument);           // not forced
  EXPECT_THROW(on.get<iec::INT>("Main.count"), rt::BadValue);              // DINT, not INT
  EXPECT_THROW(on.set<iec::INT>("Main.count", 1), rt::BadValue);
  EXPECT_THROW(on.set<std::string>("Slow.label", "more than 8"), rt::BadValue);
  EXPECT_THROW(on.write("Main.count", rt::Value::from_bits(iec::TypeCode::INT, 1)), rt::BadValue);
  try {
    on.write("Main.grid[1,1]", "300");
  } catch (const rt::BadValue& e) {
    EXPECT_NE(std::string(e.what()).find("out of range for SINT"), std::string::npos) << e.what();
  }
  EXPECT_EQ(snapshot(), before);
  EXPECT_TRUE(on.forced().empty());
  r.step();  // nothing was queued either: the program's own result
  EXPECT_EQ(app.program().Main.count, 3);
  EXPECT_EQ(app.program().Main.grid[1][1], 0);
}

TEST(RuntimeOnline, ForceSlotsAndWriteQueueAreBounded) {
  FixtureApp app;
  rt::NullIoDriver drv;
  rt::RuntimeOptions o;
  o.max_forces = 2;
  o.write_queue_capacity = 2;
  rt::Runtime r(app, drv, o);
  rt::OnlineAccess& on = r.online();
  on.force("Main.count", "1");
  on.force("Main.ramp", "2");
  EXPECT_THROW(on.force("Main.done", "TRUE"), std::runtime_error);
  EXPECT_FALSE(on.is_forced("Main.done"));
  on.write("G_Speed", "1");
  on.write("G_Speed", "2");
  EXPECT_THROW(on.write("G_Speed", "3"), std::runtime_error);
  r.run_for(kMs);  // the writes are applied by the I/O task (T_Fast)
  EXPECT_EQ(runtime_fixture::G_Speed, 2.0);  // in order, the refused one dropped
  on.write("G_Speed", "3");  // room again
  r.run_for(kMs);
  EXPECT_EQ(runtime_fixture::G_Speed, 3.0);
}

// Enumerated variables by name: read, write and force as Name, Type#Name or one of the values.
TEST(RuntimeOnline, EnumerationsReadAndWriteByName) {
  FixtureApp app;
  rt::NullIoDriver drv;
  rt::Runtime r(app, drv);
  rt::OnlineAccess& on = r.online();
  using runtime_fixture::E_State;
  EXPECT_EQ(on.read_text("Main.state"), "S_Running");
  const rt::Value v = on.read("Main.state");
  ASSERT_NE(v.enumeration(), nullptr);
  EXPECT_STREQ(v.enumeration()->name, "E_State");
  EXPECT_EQ(v.code(), iec::TypeCode::DINT);  // still its integer base
  EXPECT_EQ(v, rt::Value::from_bits(iec::TypeCode::DINT, 1));

  on.write("Main.state", "S_Stopping");
  r.run_for(kMs);  // T_Fast, the I/O task, applies the write
  EXPECT_EQ(app.program().Main.state, E_State::S_Stopping);
  EXPECT_EQ(on.read_text("Main.state"), "S_Stopping");
  on.write("Main.state", "E_State#S_Idle");  // the IEC typed literal
  r.run_for(kMs);
  EXPECT_EQ(app.program().Main.state, E_State::S_Idle);
  on.write("Main.state", " e_state # s_stopped ");  // ST names are case-insensitive
  r.run_for(kMs);
  EXPECT_EQ(app.program().Main.state, E_State::S_Stopped);
  on.write("Main.state", "1");  // an integer that is one of the values
  r.run_for(kMs);
  EXPECT_EQ(app.program().Main.state, E_State::S_Running);
  on.set<iec::DINT>("Main.state", 2);  // typed access to the base
  r.run_for(kMs);
  EXPECT_EQ(app.program().Main.state, E_State::S_Stopping);

  // The program writes S_Stopping only when a stop is requested: a force must win over it.
  on.force("Main.state", "S_Idle");
  runtime_fixture::G_StopRequest = true;
  r.run_for(3 * kMs);
  EXPECT_EQ(app.program().Main.state, E_State::S_Idle);
  const auto listed = on.forced();
  ASSERT_EQ(listed.size(), 1u);
  EXPECT_EQ(listed[0].value.to_string(), "S_Idle");
  on.force("Main.state", "E_State#S_Stopped");
  r.run_for(kMs);
  EXPECT_EQ(app.program().Main.state, E_State::S_Stopped);
  EXPECT_EQ(on.read_text("Main.state"), "S_Stopped");
}

TEST(RuntimeOnline, EnumerationsRefuseWhatIsNoEnumerator) {
  FixtureApp app;
  rt::NullIoDriver drv;
  rt::Runtime r(app, drv);
  rt::OnlineAccess& on = r.online();
  auto message = [&](auto&& f) -> std::string {
    try {
      f();
    } catch (const rt::BadValue& e) {
      return e.what();
    }
    return "no BadValue";
  };
  const std::string valid = "E_State (S_Idle = 0, S_Running = 1, S_Stopping = 2, S_Stopped = 3)";
  std::string m = message([&] { on.write("Main.state", "S_Walking"); });
  EXPECT_NE(m.find("'S_Walking' is not an enumerator of " + valid), std::string::npos) << m;
  m = message([&] { on.write("Main.state", "4"); });
  EXPECT_NE(m.find("'4' is not a value of " + valid), std::string::npos) << m;
  m = message([&] { on.force("Main.state", "-1"); });
  EXPECT_NE(m.find("is not a value of E_State"), std::string::npos) << m;
  m = message([&] { on.write("Main.state", "99999999999"); });  // beyond DINT too
  EXPECT_NE(m.find("is not a value of E_State"), std::string::npos) << m;
  m = message([&] { on.write("Main.state", "E_Other#S_Idle"); });
  EXPECT_NE(m.find("the literal is typed E_Other#, the variable is E_State"), std::string::npos) << m;
  m = message([&] { on.write("Main.state", "DINT#1"); });
  EXPECT_NE(m.find("typed DINT#"), std::string::npos) << m;
  m = message([&] { on.write("Main.state", ""); });
  EXPECT_NE(m.find("is not an enumerator"), std::string::npos) << m;
  m = message([&] { on.set<iec::DINT>("Main.state", 7); });
  EXPECT_NE(m.find("Main.state: 7 is not a value of " + valid), std::string::npos) << m;
  m = message([&] { on.force_value<iec::DINT>("Main.state", 4); });
  EXPECT_NE(m.find("is not a value of E_State"), std::string::npos) << m;
  EXPECT_TRUE(on.forced().empty());
  r.run_for(kMs);
  EXPECT_EQ(on.read_text("Main.state"), "S_Running");  // nothing was written
}

// A value no enumerator has (written by a bug, e.g. through memory) prints as its number; signed and
// unsigned bases compare by their value.
TEST(RuntimeOnline, EnumerationValuesOutsideTheTypePrintAsNumbers) {
  static constexpr stc::EnumValue kSmall[] = {{"Neg", -128}, {"Zero", 0}, {"Top", 127}};
  static constexpr stc::EnumType kSmallType{"E_Small", kSmall, 3};
  static constexpr stc::EnumValue kWide[] = {{"Low", 1}, {"High", 40000}};
  static constexpr stc::EnumType kWideType{"E_Wide", kWide, 2};
  FakeApp app;
  app.config.specs = {{"T", kMs, 1, false}};
  iec::SINT small = -128;
  iec::UINT wide = 40000;
  app.config.refs = {{"small", iec::TypeCode::SINT, &small, 0, "E_Small", "", &kSmallType},
                     {"wide", iec::TypeCode::UINT, &wide, 0, "E_Alias", "", &kWideType}};
  rt::NullIoDriver drv;
  rt::Runtime r(app, drv);
  rt::OnlineAccess& on = r.online();
  EXPECT_EQ(on.read_text("Fake.small"), "Neg");
  EXPECT_EQ(on.read_text("Fake.wide"), "High");
  small = 5;
  wide = 2;
  EXPECT_EQ(on.read_text("Fake.small"), "5");
  EXPECT_EQ(on.read_text("Fake.wide"), "2");
  EXPECT_EQ(on.read("Fake.small").enumerator(), nullptr);
  on.write("Fake.small", "-128");
  on.write("Fake.wide", "E_Alias#Low");  // the declared name of an alias is accepted too
  r.run_for(kMs);
  EXPECT_EQ(small, -128);
  EXPECT_EQ(wide, 1);
  on.write("Fake.wide", "16#9C40");  // 40000 as a based literal
  r.run_for(kMs);
  EXPECT_EQ(on.read_text("Fake.wide"), "High");
  EXPECT_THROW(on.write("Fake.small", "128"), rt::BadValue);
  EXPECT_THROW(on.write("Fake.wide", "-1"), rt::BadValue);
}
