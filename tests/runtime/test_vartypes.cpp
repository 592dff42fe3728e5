// DATE, TOD, DT and WSTRING in the variable table (#13): the table stc emits for them, online read,
// write and force (text and typed), malformed values refused without a change, and RETAIN over a
// warm restart. The program is tests/loader/vartypes.st, the one the loader test runs as a .dplc.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "deltaplc/runtime/retain.hpp"
#include "deltaplc/runtime/runtime.hpp"
#include "runtime_vartypes.hpp"

namespace {

namespace rt = deltaplc::runtime;
namespace fx = runtime_vartypes;
using App = rt::StcApplication<fx::C_Shift>;
using iec::TypeCode;
constexpr std::int64_t kMs = 1'000'000;

// Globals of generated code live once per process: put them back between tests.
void reset_globals() {
  fx::G_Shift = iec::TOD{};
  fx::G_Day = iec::DATE{};
  fx::G_Batch = iec::WSTRING{};
  fx::G_Stamp = iec::DT{};
  fx::G_Cycles = 0;
}

struct Fixture : ::testing::Test {
  Fixture() { reset_globals(); }
  ~Fixture() override { reset_globals(); }
  rt::RuntimeOptions quiet() {
    rt::RuntimeOptions o;
    o.log = [](const std::string&) {};
    return o;
  }
  App app;
  rt::NullIoDriver drv;
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const rt::BadValue& e) {
    return e.what();
  }
  return "(no error)";
}

using RuntimeVarTypes = Fixture;

TEST_F(RuntimeVarTypes, TheTableCarriesTheNewTypes) {
  rt::Runtime r(app, drv, quiet());
  const rt::VariableTable& t = r.variables();
  struct Want {
    const char* name;
    TypeCode code;
    const char* iec_type;
    std::uint32_t capacity;
    std::size_t size;
    bool retain;
  };
  for (const Want& w : {Want{"G_Shift", TypeCode::TOD, "TOD", 0, 8, true},
                        Want{"G_Day", TypeCode::DATE, "DATE", 0, 8, true},
                        Want{"G_Batch", TypeCode::WSTRING, "WSTRING", 80, 8 + 2 * 81, true},
                        Want{"G_Stamp", TypeCode::DT, "DT", 0, 8, false}}) {
    const rt::Variable& v = t.at(w.name);
    EXPECT_EQ(v.code, w.code) << w.name;
    EXPECT_EQ(v.iec_type, w.iec_type) << w.name;
    EXPECT_EQ(v.capacity, w.capacity) << w.name;
    EXPECT_EQ(v.size(), w.size) << w.name;
    EXPECT_EQ(v.retain, w.retain) << w.name;
  }
  EXPECT_EQ(t.at("G_Shift").addr, static_cast<void*>(&fx::G_Shift));
  EXPECT_EQ(t.at("G_Batch").addr, static_cast<void*>(&fx::G_Batch));
  EXPECT_EQ(r.online().read_text("G_Stamp"), "DT#1970-01-01-00:00:00");
  EXPECT_EQ(r.online().read_text("G_Batch"), "\"\"");
}

TEST_F(RuntimeVarTypes, ReadWriteAndForceEachType) {
  rt::Runtime r(app, drv, quiet());
  rt::OnlineAccess& on = r.online();
  on.write("G_Shift", "TOD#12:30:15.25");
  on.write("G_Day", "D#2024-02-29");
  on.write("G_Batch", "\"Lot $00E4 7\"");
  on.write("G_Stamp", "DT#2000-01-01-00:00:00");  // overwritten by the program in the same cycle
  r.step();  // the write lands before the program, which adds 1 ms and stamps
  EXPECT_EQ(on.read_text("G_Shift"), "TOD#12:30:15.251");
  EXPECT_EQ(on.read_text("G_Day"), "D#2024-02-29");
  EXPECT_EQ(on.read_text("G_Batch"), "\"Lot $00E4 7\"");
  EXPECT_EQ(on.read_text("G_Stamp"), "DT#2024-02-29-12:30:15.251");
  EXPECT_EQ(std::u16string(fx::G_Batch.data(), fx::G_Batch.len()), u"Lot \u00e4 7");
  // typed access
  EXPECT_EQ(on.get<iec::TOD>("G_Shift").ns, ((12 * 60 + 30) * 60 + 15) * 1000 * kMs + 251 * kMs);
  EXPECT_EQ(on.get<std::u16string>("G_Batch"), u"Lot \u00e4 7");
  on.set<iec::DATE>("G_Day", iec::DATE{86400000000000});
  on.set<std::u16string>("G_Batch", u"\u00c5");
  r.step();
  EXPECT_EQ(on.get<iec::DATE>("G_Day").ns, 86400000000000);
  EXPECT_EQ(on.read_text("G_Batch"), "\"$00C5\"");
  EXPECT_EQ(on.read_text("G_Stamp"), "DT#1970-01-02-12:30:15.252");
  // a force wins over the program in every cycle until released
  on.force("G_Stamp", "DT#2024-12-24-18:00:00");
  on.force("G_Shift", "TOD#23:59:59.999");
  on.force("G_Batch", "\"forced $\"\"");
  on.force_value<iec::DATE>("G_Day", iec::DATE{0});
  r.run_for(5 * kMs);
  EXPECT_EQ(on.read_text("G_Stamp"), "DT#2024-12-24-18:00:00");
  EXPECT_EQ(on.read_text("G_Shift"), "TOD#23:59:59.999");  // forced again after the program's + 1 ms
  EXPECT_EQ(on.read_text("G_Batch"), "\"forced $\"\"");
  EXPECT_EQ(on.read_text("G_Day"), "D#1970-01-01");
  std::vector<std::string> listed;
  for (const auto& f : on.forced()) listed.push_back(f.name + "=" + f.value.to_string());
  EXPECT_EQ(listed, (std::vector<std::string>{"G_Stamp=DT#2024-12-24-18:00:00", "G_Shift=TOD#23:59:59.999",
                                              "G_Batch=\"forced $\"\"", "G_Day=D#1970-01-01"}));
  on.release_all();
  r.step();
  EXPECT_EQ(on.read_text("G_Shift"), "TOD#00:00:00");  // the program runs again: + 1 ms wraps at midnight
  EXPECT_EQ(on.read_text("G_Stamp"), "DT#1970-01-01-00:00:00");
}

TEST_F(RuntimeVarTypes, MalformedValuesAreRefusedAndChangeNothing) {
  rt::Runtime r(app, drv, quiet());
  rt::OnlineAccess& on = r.online();
  on.write("G_Batch", "\"keep\"");
  on.write("G_Day", "D#2024-02-29");
  r.step();
  auto snapshot = [&] {
    std::vector<std::string> s;
    for (const rt::Variable& v : r.variables()) s.push_back(v.load().to_string());
    return s;
  };
  const auto before = snapshot();
  EXPECT_EQ(error_of([&] { on.write("G_Shift", "TOD#24:00:00"); }),
            "'TOD#24:00:00' is not a valid TOD: the hour must be 0..23");
  EXPECT_EQ(error_of([&] { on.force("G_Day", "D#2023-02-29"); }),
            "'D#2023-02-29' is not a valid DATE: the day must be 1..28 in 2023-02");
  EXPECT_EQ(error_of([&] { on.write("G_Stamp", "DT#2024-02-29 12:00:00"); }),
            "'DT#2024-02-29 12:00:00' is not a valid DT: expected YYYY-MM-DD-hh:mm:ss");
  EXPECT_EQ(error_of([&] { on.write("G_Day", "T#1s"); }),
            "'T#1s' is not a valid DATE: the literal is typed T#, the variable is DATE");
  EXPECT_EQ(error_of([&] { on.write("G_Batch", "\"bad $G\""); }),
            "'\"bad $G\"' is not a valid WSTRING: unknown escape '$G' (a code unit is $ and four hex digits)");
  EXPECT_EQ(error_of([&] { on.force("G_Batch", std::string(81, 'x')); }),
            "'" + std::string(81, 'x') + "' has 81 characters, more than the capacity 80");
  EXPECT_EQ(error_of([&] { on.write("G_Batch", rt::Value::from_string("narrow")); }),
            "G_Batch is WSTRING, the value is STRING");
  EXPECT_EQ(error_of([&] { on.get<iec::DT>("G_Shift"); }),
            "G_Shift is TOD (stored as TOD), which the requested C++ type does not match");
  EXPECT_EQ(error_of([&] { on.set<std::string>("G_Batch", "x"); }),
            "G_Batch is WSTRING (stored as WSTRING), which std::string does not match");
  r.step();
  auto after = snapshot();
  // only the program's own changes: G_Shift + 1 ms, G_Stamp, G_Cycles
  for (std::size_t i = 0; i < after.size(); ++i) {
    const std::string& n = r.variables()[i].name;
    if (n == "G_Day" || n == "G_Batch") {
      EXPECT_EQ(after[i], before[i]) << n;
    }
  }
  EXPECT_EQ(on.read_text("G_Shift"), "TOD#00:00:00.002");
  EXPECT_TRUE(on.forced().empty());
}

TEST_F(RuntimeVarTypes, RetainedOverAWarmRestart) {
  rt::RetainCopy saved;
  {
    rt::Runtime r(app, drv, quiet());
    r.online().write("G_Shift", "TOD#06:00:00");
    r.online().write("G_Day", "D#2024-02-29");
    r.online().write("G_Batch", "\"Nacht$00DFchicht\"");
    r.run_for(3 * kMs);
    const std::string encoded = rt::encode_retain(rt::capture_retain(r.variables(), "hash-1", 3 * kMs));
    std::string why;
    ASSERT_TRUE(rt::decode_retain(encoded, saved, why)) << why;
  }
  ASSERT_EQ(saved.records.size(), 3u);  // G_Shift, G_Day, G_Batch (G_Stamp is not RETAIN)
  reset_globals();                      // a restart: the program's initial values
  rt::Runtime r(app, drv, quiet());
  EXPECT_EQ(r.online().read_text("G_Shift"), "TOD#00:00:00");
  const rt::RestoreResult res = rt::restore_retain(saved, r.variables());
  EXPECT_EQ(res.restored, 3u);
  EXPECT_EQ(res.missing, 0u);
  EXPECT_EQ(res.dropped, 0u);
  EXPECT_EQ(r.online().read_text("G_Shift"), "TOD#06:00:00.003");
  EXPECT_EQ(r.online().read_text("G_Day"), "D#2024-02-29");
  EXPECT_EQ(r.online().read_text("G_Batch"), "\"Nacht$00DFchicht\"");
  r.step();
  EXPECT_EQ(r.online().read_text("G_Stamp"), "DT#2024-02-29-06:00:00.004");
  // another shape (the WSTRING's capacity changed): that record is not restored, the rest is
  reset_globals();
  rt::RetainCopy other = saved;
  for (rt::RetainRecord& rec : other.records)
    if (rec.name == "G_Batch") {
      rec.iec_type = "WSTRING[40]";
      rec.bytes.resize(8 + 2 * 41);
    }
  const rt::RestoreResult res2 = rt::restore_retain(other, r.variables());
  EXPECT_EQ(res2.restored, 2u);
  EXPECT_EQ(res2.missing, 1u);
  EXPECT_EQ(res2.dropped, 1u);
  EXPECT_EQ(r.online().read_text("G_Batch"), "\"\"");
  // a copy whose WSTRING length exceeds the capacity (CRC-valid, forged) is cut to the capacity
  rt::RetainCopy forged = saved;
  for (rt::RetainRecord& rec : forged.records)
    if (rec.name == "G_Batch") {
      const std::uint64_t n = 1000;
      std::memcpy(&rec.bytes[0], &n, sizeof n);
    }
  EXPECT_EQ(rt::restore_retain(forged, r.variables()).restored, 3u);
  EXPECT_EQ(fx::G_Batch.len(), 80u);
  EXPECT_EQ(fx::G_Batch.data()[80], u'\0');
}

}  // namespace
