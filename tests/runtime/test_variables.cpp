// The variable table built from the generated describe(): names, types, located addresses, lookup.
#include <gtest/gtest.h>

#include <map>

#include "support.hpp"

using namespace rtt;
using iec::TypeCode;

TEST(RuntimeVariables, TableHoldsEveryFixtureVariableWithTypeAndAddress) {
  FixtureApp app;
  rt::NullIoDriver drv;
  rt::Runtime r(app, drv);
  struct Expect {
    TypeCode code;
    const char* iec_type;
    const char* located;
  };
  const std::map<std::string, Expect> expected = {
      {"Main.count", {TypeCode::DINT, "DINT", ""}},
      {"Main.timer.IN", {TypeCode::BOOL, "BOOL", ""}},
      {"Main.timer.PT", {TypeCode::TIME, "TIME", ""}},
      {"Main.timer.Q", {TypeCode::BOOL, "BOOL", ""}},
      {"Main.timer.ET", {TypeCode::TIME, "TIME", ""}},
      {"Main.done", {TypeCode::BOOL, "BOOL", ""}},
      {"Main.enable", {TypeCode::BOOL, "BOOL", "IX0.1"}},
      {"Main.motor_on", {TypeCode::BOOL, "BOOL", "QX0.1"}},
      {"Main.history[0]", {TypeCode::INT, "INT", ""}},
      {"Main.history[3]", {TypeCode::INT, "INT", ""}},
      {"Main.grid[1,1]", {TypeCode::SINT, "SINT", ""}},
      {"Main.grid[2,2]", {TypeCode::SINT, "SINT", ""}},
      {"Main.state", {TypeCode::DINT, "E_State", ""}},
      {"Main.ramp", {TypeCode::INT, "INT", ""}},
      {"Main.stopped", {TypeCode::BOOL, "BOOL", ""}},
      {"Slow.count", {TypeCode::DINT, "DINT", ""}},
      {"Slow.ticks_seen", {TypeCode::UDINT, "UDINT", ""}},
      {"Slow.axis.pos", {TypeCode::LREAL, "LREAL", ""}},
      {"Slow.axis.vel", {TypeCode::LREAL, "LREAL", ""}},
      {"Slow.level", {TypeCode::UINT, "UINT", "IW2"}},
      {"Slow.level_out", {TypeCode::UINT, "UINT", "QW2"}},
      {"Slow.label", {TypeCode::STRING, "STRING[8]", ""}},
      {"Slow.gain", {TypeCode::REAL, "REAL", ""}},
      {"G_Ticks", {TypeCode::UDINT, "UDINT", ""}},
      {"G_Speed", {TypeCode::LREAL, "LREAL", ""}},
      {"G_Name", {TypeCode::STRING, "STRING[16]", ""}},
      {"G_Period", {TypeCode::TIME, "TIME", ""}},
      {"G_StopRequest", {TypeCode::BOOL, "BOOL", ""}},
      {"G_Start", {TypeCode::BOOL, "BOOL", "IX0.0"}},
      {"G_Lamp", {TypeCode::BOOL, "BOOL", "QX0.0"}},
      {"G_Setpoint", {TypeCode::INT, "INT", "IW1"}},
      {"G_Drive", {TypeCode::INT, "INT", "QW1"}},
  };
  const rt::VariableTable& t = r.variables();
  EXPECT_EQ(t.size(), 36u);  // 4 history + 4 grid elements among them
  for (const auto& [name, e] : expected) {
    const rt::Variable* v = t.find(name);
    ASSERT_NE(v, nullptr) << name;
    EXPECT_EQ(v->name, name);
    EXPECT_EQ(v->code, e.code) << name;
    EXPECT_EQ(v->iec_type, e.iec_type) << name;
    EXPECT_EQ(v->located, e.located) << name;
    EXPECT_EQ(v->address.has_value(), *e.located != '\0') << name;
    // only the enumerated variable carries the generated table of names
    EXPECT_EQ(v->enumeration, name == "Main.state" ? &runtime_fixture::stc_enum_E_State : nullptr) << name;
  }
  EXPECT_EQ(t.at("Slow.label").capacity, 8u);
  EXPECT_EQ(t.at("G_Name").capacity, 16u);
  // The addresses point at the live variables.
  EXPECT_EQ(t.at("Main.count").addr, &app.program().Main.count);
  EXPECT_EQ(t.at("Main.grid[2,1]").addr, &app.program().Main.grid[2][1]);
  EXPECT_EQ(t.at("G_Drive").addr, &runtime_fixture::G_Drive);
  const rt::IoAddress a = *t.at("G_Setpoint").address;
  EXPECT_EQ(a.area, rt::IoArea::Input);
  EXPECT_EQ(a.size, rt::IoSize::Word);
  EXPECT_EQ(a.byte_offset(), 2u);  // %IW1: the second word
  EXPECT_EQ(t.at("Main.enable").address->bit, 1);
}

TEST(RuntimeVariables, LookupIsCaseInsensitiveIgnoresBlanksAndTakesAddresses) {
  FixtureApp app;
  rt::NullIoDriver drv;
  rt::Runtime r(app, drv);
  const rt::VariableTable& t = r.variables();
  EXPECT_EQ(t.find("main.COUNT"), t.find("Main.count"));
  EXPECT_EQ(t.find("Main.grid[ 1 , 2 ]"), t.find("Main.grid[1,2]"));
  EXPECT_EQ(t.find("%QW1"), t.find("G_Drive"));
  EXPECT_EQ(t.find("%qx0.1"), t.find("Main.motor_on"));
  EXPECT_EQ(t.find("%I0.1"), t.find("Main.enable"));  // X implied
  EXPECT_EQ(t.find("%IW7"), nullptr);
  EXPECT_EQ(t.find("Main.history[4]"), nullptr);
  EXPECT_EQ(t.find("Main"), nullptr);  // a program instance is not a variable
}

TEST(RuntimeVariables, UnknownNamesGiveAClearErrorWithASuggestion) {
  FixtureApp app;
  rt::NullIoDriver drv;
  rt::Runtime r(app, drv);
  try {
    r.variables().at("Main.cont");
    FAIL() << "no exception";
  } catch (const rt::UnknownVariable& e) {
    EXPECT_NE(std::string(e.what()).find("unknown variable 'Main.cont'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'Main.count'"), std::string::npos) << e.what();
  }
  try {
    r.variables().at("Completely.Else");
    FAIL() << "no exception";
  } catch (const rt::UnknownVariable& e) {
    EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
  EXPECT_THROW(r.variables().at("%QW9"), rt::UnknownVariable);
}

TEST(RuntimeVariables, LocatedVariableThatDoesNotFitItsAddressIsRejected) {
  auto build = [](stc::VarRef ref) {
    FakeApp app;
    app.config.specs = {{"T", kMs, 1, false}};
    app.config.refs = {ref};
    rt::NullIoDriver drv;
    rt::Runtime r(app, drv);
  };
  bool b = false;
  iec::DINT d = 0;
  iec::LREAL l = 0;
  EXPECT_NO_THROW(build({"b", TypeCode::BOOL, &b, 0, "BOOL", "QX3.7"}));
  EXPECT_NO_THROW(build({"d", TypeCode::DINT, &d, 0, "DINT", "ID1"}));
  EXPECT_NO_THROW(build({"l", TypeCode::LREAL, &l, 0, "LREAL", "QL0"}));
  try {
    build({"b", TypeCode::BOOL, &b, 0, "BOOL", "IW0"});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Fake.b AT %IW0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(build({"d", TypeCode::DINT, &d, 0, "DINT", "QW0"}), std::invalid_argument);
  EXPECT_THROW(build({"d", TypeCode::DINT, &d, 0, "DINT", "IX0.0"}), std::invalid_argument);
  EXPECT_THROW(build({"d", TypeCode::DINT, &d, 0, "DINT", "I*"}), std::invalid_argument);
  EXPECT_THROW(build({"d", TypeCode::DINT, &d, 0, "DINT", "ID1.2"}), std::invalid_argument);
}

TEST(RuntimeVariables, BuilderNamesNestedArraysAndStructs) {
  rt::VariableTableBuilder b;
  int x = 0;
  b.enter("P");
  b.enter_index("m", {1});
  b.enter_index("", {2});
  b.var({"", TypeCode::DINT, &x, 0, "DINT", ""});
  b.leave();
  b.leave();
  b.enter_index("recs", {3});
  b.enter("pos");
  b.var({"z", TypeCode::DINT, &x, 0, "DINT", ""});
  b.leave();
  b.leave();
  b.leave();
  b.var({"G", TypeCode::DINT, &x, 0, "DINT", ""});
  const auto vars = b.take();
  ASSERT_EQ(vars.size(), 3u);
  EXPECT_EQ(vars[0].name, "P.m[1][2]");
  EXPECT_EQ(vars[1].name, "P.recs[3].pos.z");
  EXPECT_EQ(vars[2].name, "G");
}

// A type code from a newer stc (appended after this runtime's last) is left out, counted and
// reported, never read with a wrong size; DATE/TOD/DT fit 8-byte addresses, a WSTRING none.
TEST(RuntimeVariables, UnknownTypeCodesAreLeftOutAndDateTypesFitEightByteAddresses) {
  std::int64_t x = 0;
  FakeApp app;
  app.config.specs = {{"T", kMs, 1, false}};
  app.config.refs = {{"future", static_cast<TypeCode>(static_cast<int>(iec::kLastTypeCode) + 1), &x, 0, "LTOD", ""},
                     {"day", TypeCode::DATE, &x, 0, "DATE", "ML1"}};
  rt::NullIoDriver drv;
  std::vector<std::string> log;
  rt::RuntimeOptions o;
  o.log = [&log](const std::string& m) { log.push_back(m); };
  rt::Runtime r(app, drv, o);
  ASSERT_EQ(r.variables().size(), 1u);
  EXPECT_EQ(r.variables()[0].name, "Fake.day");
  EXPECT_EQ(r.variables()[0].address->to_string(), "%ML1");
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log[0], "warning: 1 variables have a type this runtime does not know (built by a newer stc?): they are not online");
  iec::WSTRING w;
  FakeApp bad;
  bad.config.specs = {{"T", kMs, 1, false}};
  bad.config.refs = {{"w", TypeCode::WSTRING, &w, 80, "WSTRING", "MD0"}};
  EXPECT_THROW(rt::Runtime(bad, drv), std::invalid_argument);
}
