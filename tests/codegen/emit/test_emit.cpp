// Unit tests of stage 4: the shape of the generated C++ (no heap, no virtuals, one struct per FB/PROGRAM,
// #line directives into the .st files, task and variable tables) and, above all, that it compiles
// warnings-clean: each project's header is written to a temporary directory and compiled with the system
// C++ compiler and -std=c++17 -Wall -Wextra -Werror.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "driver/pipeline.hpp"
#include "stage4_cpp/emitter.hpp"

namespace fs = std::filesystem;

namespace stc::test {
namespace {

const char* const kExecFiles[] = {
#include "exec_files.inc"
    nullptr,
};
const char* const kStLibFiles[] = {
#include "st_lib_files.inc"
    nullptr,
};
const char* const kStLibTestFiles[] = {
#include "st_lib_test_files.inc"
    nullptr,
};

std::vector<std::string> list(const char* const* files) {
  std::vector<std::string> out;
  for (; *files; ++files) out.emplace_back(*files);
  return out;
}

const std::string kFixture = STC_EMIT_FIXTURE_DIR "/every_construct.st";

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A checked and emitted project.
struct Emitted {
  std::unique_ptr<FrontEnd> fe = std::make_unique<FrontEnd>();
  bool ok = false;
  std::vector<EmittedFile> files;
  EmittedFile test_main;
  std::string header;

  std::string diagnostics() const {
    std::string s;
    for (const Diagnostic& d : fe->diags.all()) s += fe->diags.render(d);
    return s;
  }
};

Emitted emit_files(const std::vector<std::string>& paths, bool tests, EmitOptions eo = {}) {
  Emitted e;
  FrontEndOptions fo;
  fo.tests = tests;
  add_files(*e.fe, paths, fo);
  e.ok = check(*e.fe, fo);
  if (!e.ok) return e;
  e.files = emit_cpp(e.fe->project, e.fe->sm, eo);
  if (tests && !e.fe->project.tests.tests.empty()) e.test_main = emit_test_main(e.fe->project, e.fe->sm, eo);
  for (const EmittedFile& f : e.files)
    if (f.name == eo.header_name) e.header = f.text;
  return e;
}

Emitted emit_source(const std::string& text, const std::string& path = "mem.st", EmitOptions eo = {}) {
  Emitted e;
  FrontEndOptions fo;
  add_source(*e.fe, path, text, fo);
  e.ok = check(*e.fe, fo);
  if (!e.ok) return e;
  e.files = emit_cpp(e.fe->project, e.fe->sm, eo);
  for (const EmittedFile& f : e.files)
    if (f.name == eo.header_name) e.header = f.text;
  return e;
}

// A fresh directory under the system temp dir, removed when the test passes.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::string name = "stc-emit-" + tag + "-" + std::to_string(getpid());
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
    path_ = fs::temp_directory_path() / name;
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    if (!::testing::Test::HasFailure()) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  const fs::path& path() const { return path_; }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream out(path_ / name, std::ios::binary);
    out << text;
  }

 private:
  fs::path path_;
};

struct RunResult {
  int status = -1;
  std::string output;
};

RunResult run(const std::string& cmd, const fs::path& log) {
  RunResult r;
  int rc = std::system((cmd + " > '" + log.string() + "' 2>&1").c_str());
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
  r.output = read_file(log);
  return r;
}

const std::string kStrict = "-std=c++17 -Wall -Wextra -Werror";

// Compiles `file` (in dir) with the system compiler (STC_EMIT_TEST_CXX, default c++) or another one.
RunResult compile(const TempDir& dir, const std::string& file, const std::string& mode = "-fsyntax-only",
                  const std::string& out = "", const std::string& cxx = STC_TEST_CXX) {
  std::string cmd = cxx + " " + kStrict + " " + mode + " -I'" + STC_SUPPORT_INCLUDE +
                    "' -I'" + dir.path().string() + "' '" + (dir.path() / file).string() + "'";
  if (!out.empty()) cmd += " -o '" + (dir.path() / out).string() + "'";
  return run(cmd, dir.path() / (file + ".log"));
}

bool have_clang() { return std::system("command -v clang++ > /dev/null 2>&1") == 0; }

// Writes the emitted files and compiles the .cpp, which includes the header.
void expect_compiles_warnings_clean(const Emitted& e, const std::string& tag, const std::string& cxx = STC_TEST_CXX) {
  ASSERT_TRUE(e.ok) << e.diagnostics();
  ASSERT_EQ(e.files.size(), 2u);
  TempDir dir(tag);
  for (const EmittedFile& f : e.files) dir.write(f.name, f.text);
  const std::string& cpp = e.files[1].name;
  RunResult r = compile(dir, cpp, "-fsyntax-only", "", cxx);
  EXPECT_EQ(r.status, 0) << "the generated code does not compile warnings-clean (kept in " << dir.path().string()
                         << "):\n"
                         << r.output.substr(0, 8000);
}

// The generated code without comments and string literals (so that names in them cannot match).
std::string code_only(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') ++i;
      out += '\n';
    } else if (s[i] == '"') {
      ++i;
      while (i < s.size() && s[i] != '"') {
        if (s[i] == '\\') ++i;
        ++i;
      }
      out += "\"\"";
    } else {
      out += s[i];
    }
  }
  return out;
}

std::size_t count_matches(const std::string& text, const std::regex& re) {
  return static_cast<std::size_t>(std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

// ---------------------------------------------------------------- compiles warnings-clean

TEST(EmitCompiles, EveryConstructFixture) {
  Emitted e = emit_files({kFixture}, true);
  expect_compiles_warnings_clean(e, "fixture");
}

// clang warns about things gcc does not (e.g. -Wparentheses-equality on `if ((a == b))`).
TEST(EmitCompiles, EveryConstructFixtureWithClang) {
  ASSERT_TRUE(have_clang()) << "clang++ is a dependency (scripts/install-deps.sh)";
  Emitted e = emit_files({kFixture}, true);
  expect_compiles_warnings_clean(e, "fixture-clang", "clang++");
}

TEST(EmitCompiles, StLibraryWithClang) {
  ASSERT_TRUE(have_clang()) << "clang++ is a dependency (scripts/install-deps.sh)";
  Emitted e = emit_files(list(kStLibFiles), false);
  expect_compiles_warnings_clean(e, "st_lib-clang", "clang++");
}

TEST(EmitCompiles, EveryConstructFixtureWithoutLineDirectives) {
  EmitOptions eo;
  eo.line_directives = false;
  eo.ns = "deltaplc::generated";
  eo.header_name = "motion.hpp";
  Emitted e = emit_files({kFixture}, true, eo);
  ASSERT_TRUE(e.ok) << e.diagnostics();
  EXPECT_EQ(e.files[0].name, "motion.hpp");
  EXPECT_EQ(e.files[1].name, "motion.cpp");
  EXPECT_EQ(e.header.find("#line"), std::string::npos);
  EXPECT_NE(e.header.find("namespace deltaplc::generated {"), std::string::npos);
  expect_compiles_warnings_clean(e, "fixture-noline");
}

TEST(EmitCompiles, StLibrary) {
  Emitted e = emit_files(list(kStLibFiles), false);
  expect_compiles_warnings_clean(e, "st_lib");
}

TEST(EmitCompiles, StLibraryWithItsTests) {
  std::vector<std::string> files = list(kStLibFiles);
  for (const std::string& f : list(kStLibTestFiles)) files.push_back(f);
  Emitted e = emit_files(files, true);
  expect_compiles_warnings_clean(e, "st_lib_tests");
}

TEST(EmitCompiles, EmptyProject) {
  Emitted e = emit_source("");
  expect_compiles_warnings_clean(e, "empty");
}

TEST(EmitCompiles, TwoProjectsInOneTranslationUnit) {
  // Different namespaces keep two generated projects apart.
  EmitOptions a, b;
  a.ns = "proj_a";
  a.header_name = "a.hpp";
  b.ns = "proj_b";
  b.header_name = "b.hpp";
  Emitted ea = emit_files({kFixture}, true, a);
  Emitted eb = emit_files({kFixture}, true, b);
  ASSERT_TRUE(ea.ok && eb.ok);
  TempDir dir("two");
  dir.write("a.hpp", ea.header);
  dir.write("b.hpp", eb.header);
  dir.write("both.cpp", "#include \"a.hpp\"\n#include \"b.hpp\"\n#include \"a.hpp\"\n");
  RunResult r = compile(dir, "both.cpp");
  EXPECT_EQ(r.status, 0) << r.output.substr(0, 8000);
}

TEST(EmitCompiles, CppKeywordsAndReservedNamesAreMangled) {
  // ST names that are C++ keywords or names the generated code and the standard headers use.
  Emitted e = emit_source(R"(FUNCTION_BLOCK body
VAR_INPUT new : INT; auto : INT; template : INT; END_VAR
VAR_OUTPUT delete : INT; iec : INT; std : INT; END_VAR
VAR main : INT; stc_x : INT; signed : BOOL; END_VAR
delete := new + auto + template;
iec := delete; std := iec; main := std; stc_x := main;
signed := stc_x > 0;
END_FUNCTION_BLOCK
FUNCTION assert : INT
VAR_INPUT errno : INT; END_VAR
assert := errno;
END_FUNCTION
PROGRAM P
VAR b : body; r : INT; END_VAR
b(new := 1, auto := 2, template := 3);
r := assert(b.delete) + b.iec + b.std;
END_PROGRAM
)");
  ASSERT_TRUE(e.ok) << e.diagnostics();
  EXPECT_NE(e.header.find("struct body_ {"), std::string::npos);
  EXPECT_NE(e.header.find("iec::INT new_ = 0;"), std::string::npos);
  expect_compiles_warnings_clean(e, "keywords");
}

class EmitExecFile : public ::testing::TestWithParam<std::string> {};

TEST_P(EmitExecFile, HeaderCompilesWarningsClean) {
  Emitted e = emit_files({GetParam()}, true);
  expect_compiles_warnings_clean(e, fs::path(GetParam()).stem().string());
}

TEST_P(EmitExecFile, HeaderCompilesWarningsCleanWithClang) {
  ASSERT_TRUE(have_clang()) << "clang++ is a dependency (scripts/install-deps.sh)";
  Emitted e = emit_files({GetParam()}, true);
  expect_compiles_warnings_clean(e, fs::path(GetParam()).stem().string() + "-clang", "clang++");
}

INSTANTIATE_TEST_SUITE_P(StExec, EmitExecFile, ::testing::ValuesIn(list(kExecFiles)),
                         [](const auto& info) { return fs::path(info.param).stem().string(); });

// ---------------------------------------------------------------- the generated code runs

TEST(EmitRuns, ConfigurationTaskTableAndVariableTable) {
  Emitted e = emit_files({kFixture}, true);
  ASSERT_TRUE(e.ok) << e.diagnostics();
  TempDir dir("run");
  for (const EmittedFile& f : e.files) dir.write(f.name, f.text);
  dir.write("driver.cpp", R"(#include "plc.hpp"
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

struct Collect {
  std::vector<std::string> path, vars;
  void enter(const char* n) { path.push_back(n); }
  void enter_index(const char* n, std::initializer_list<long long> idx) {
    std::string s = n;
    for (long long i : idx) s += "[" + std::to_string(i) + "]";
    path.push_back(s);
  }
  void leave() { path.pop_back(); }
  // Path components joined with '.'; array elements and struct elements inside arrays have empty names.
  void var(const stc::VarRef& r) {
    std::string s;
    for (auto& p : path)
      if (!p.empty()) s += (s.empty() ? "" : ".") + p;
    if (*r.name) s += (s.empty() ? "" : ".") + std::string(r.name);
    s += std::string(" ") + r.iec_type;
    if (*r.located) s += std::string(" @") + r.located;
    vars.push_back(s);
  }
};

static int fails = 0;
#define CHECK(c) do { if (!(c)) { std::printf("CHECK failed: %s\n", #c); ++fails; } } while (0)

static bool has(const std::vector<std::string>& v, const std::string& s) {
  for (auto& x : v) if (x == s) return true;
  std::printf("missing: %s\n", s.c_str());
  return false;
}

int main() {
  static plc::Cfg cfg;
  CHECK(plc::Cfg::task_count == 4);
  CHECK(std::strcmp(plc::Cfg::tasks[0].name, "Fast") == 0);
  CHECK(plc::Cfg::tasks[0].interval_ns == 1000000LL);
  CHECK(plc::Cfg::tasks[0].priority == 1);
  CHECK(!plc::Cfg::tasks[0].single);
  CHECK(plc::Cfg::tasks[1].interval_ns == 100000000LL);
  CHECK(plc::Cfg::tasks[1].priority == 10);
  CHECK(plc::Cfg::tasks[2].single);
  CHECK(plc::Cfg::tasks[2].priority == 5);
  CHECK(std::strcmp(plc::Cfg::tasks[3].name, "<default>") == 0);
  CHECK(plc::Cfg::tasks[0].trigger == nullptr);
  CHECK(plc::Cfg::tasks[3].trigger == nullptr);
  CHECK(plc::Cfg::tasks[2].trigger != nullptr);
  plc::g_trigger = false;
  CHECK(!plc::Cfg::tasks[2].trigger());
  plc::g_trigger = true;
  CHECK(plc::Cfg::tasks[2].trigger());  // the live value of the SINGLE variable
  plc::g_trigger = false;

  plc::g_in = 3;
  cfg.run_task(0);  // Main: Out := In + G_SIZE + grid[1, 1], connected In := g_in, Out => g_out
  CHECK(plc::g_out == 8);
  CHECK(cfg.Main.cycles == 1);
  CHECK(plc::g_counter == 2);  // P_Main counts once, its FB_Axis (total := g_counter) once more
  cfg.run_task(0);
  CHECK(cfg.Main.cycles == 2);
  cfg.run_task(3);  // the default task runs Free
  cfg.run_task(99);  // out of range: nothing

  Collect c;
  cfg.describe(c);
  CHECK(has(c.vars, "Main.In INT"));
  CHECK(has(c.vars, "Main.cycles UDINT"));
  CHECK(has(c.vars, "Main.local_in BOOL @IX1.0"));
  CHECK(has(c.vars, "Main.table[0] DINT"));
  CHECK(has(c.vars, "Main.grid[2][3] INT"));
  CHECK(has(c.vars, "Main.pair.left.position LREAL"));
  CHECK(has(c.vars, "Main.recs[1].pos.z LREAL"));
  CHECK(has(c.vars, "Blink.t.Q BOOL"));
  CHECK(has(c.vars, "g_counter DINT"));
  CHECK(has(c.vars, "g_start BOOL @IX0.0"));
  CHECK(has(c.vars, "g_word WORD @IW2"));
  CHECK(has(c.vars, "g_record.mode E_Mode"));
  CHECK(has(c.vars, "g_record.samples[3] INT"));
  return fails == 0 ? 0 : 1;
}
)");
  RunResult r = compile(dir, "driver.cpp", "-O0", "driver");
  ASSERT_EQ(r.status, 0) << r.output.substr(0, 8000);
  RunResult out = run("'" + (dir.path() / "driver").string() + "'", dir.path() / "driver.log");
  EXPECT_EQ(out.status, 0) << out.output;
}

// Enumerated variables carry their type's enumerator table: in a global, a struct, an array, an FB
// instance inside a program; one table per type, shared by every entry (pointer identity).
const char* const kEnumSource = R"(TYPE
  E_Mode : (Idle, Running := 5, Stopped);
  E_Small : SINT (Neg := -128, delete := 3, Top := 127);
  E_Unused : (U1, U2);
  ST_Rec : STRUCT
    mode : E_Mode := Running;
    modes : ARRAY[1..2] OF E_Mode;
    count : INT;
  END_STRUCT;
END_TYPE
VAR_GLOBAL
  g_mode : E_Mode;
  g_small : E_Small := delete;
  g_rec : ST_Rec;
  g_arr : ARRAY[0..2] OF E_Mode;
  g_int : DINT;
END_VAR
FUNCTION_BLOCK FB_A
  VAR m : E_Mode := Stopped; r : ST_Rec; END_VAR
  r.mode := m;
END_FUNCTION_BLOCK
PROGRAM P
  VAR a : FB_A; END_VAR
  VAR_EXTERNAL g_arr : ARRAY[0..2] OF E_Mode; END_VAR
  a();
  g_arr[1] := E_Mode#Stopped;
END_PROGRAM
CONFIGURATION C
  RESOURCE R ON PLC
    TASK T(INTERVAL := T#1ms, PRIORITY := 1);
    PROGRAM Main WITH T : P;
  END_RESOURCE
END_CONFIGURATION
)";

TEST(EmitRuns, EnumeratedVariablesCarryTheirEnumeratorTable) {
  Emitted e = emit_source(kEnumSource);
  ASSERT_TRUE(e.ok) << e.diagnostics();
  TempDir dir("enum-table");
  for (const EmittedFile& f : e.files) dir.write(f.name, f.text);
  dir.write("driver.cpp", R"(#include "plc.hpp"
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

// Per variable: "<type>: name=value ... | current" from its table, or "-" without one.
struct Collect {
  std::vector<std::string> path;
  std::map<std::string, std::string> text;
  std::map<std::string, const stc::EnumType*> table;
  void enter(const char* n) { path.push_back(n); }
  void enter_index(const char* n, std::initializer_list<long long> idx) {
    std::string s = n;
    for (long long i : idx) s += "[" + std::to_string(i) + "]";
    path.push_back(s);
  }
  void leave() { path.pop_back(); }
  void var(const stc::VarRef& r) {
    std::string s;
    for (auto& p : path)
      if (!p.empty()) s += (s.empty() ? "" : ".") + p;
    if (*r.name) s += (s.empty() ? "" : ".") + std::string(r.name);
    table[s] = r.enumeration;
    if (!r.enumeration) {
      text[s] = "-";
      return;
    }
    long long cur = r.code == iec::TypeCode::SINT ? *static_cast<const iec::SINT*>(r.addr)
                                                   : *static_cast<const iec::DINT*>(r.addr);
    std::string t = std::string(r.enumeration->name) + ":";
    for (std::size_t i = 0; i < r.enumeration->count; ++i)
      t += std::string(" ") + r.enumeration->values[i].name + "=" + std::to_string(r.enumeration->values[i].value);
    t += " | ";
    for (std::size_t i = 0; i < r.enumeration->count; ++i)
      if (r.enumeration->values[i].value == cur) t += r.enumeration->values[i].name;
    text[s] = t;
  }
};

int main() {
  static plc::C cfg;
  cfg.run_task(0);
  Collect c;
  cfg.describe(c);
  int fails = 0;
  auto check = [&](const std::string& name, const std::string& want) {
    if (c.text[name] != want) {
      std::printf("%s: '%s', want '%s'\n", name.c_str(), c.text[name].c_str(), want.c_str());
      ++fails;
    }
  };
  const std::string mode = "E_Mode: Idle=0 Running=5 Stopped=6 | ";
  check("g_mode", mode + "Idle");
  check("g_small", "E_Small: Neg=-128 delete=3 Top=127 | delete");
  check("g_rec.mode", mode + "Running");
  check("g_rec.modes[1]", mode + "Idle");
  check("g_arr[0]", mode + "Idle");
  check("g_arr[1]", mode + "Stopped");
  check("Main.a.m", mode + "Stopped");
  check("Main.a.r.mode", mode + "Stopped");
  check("Main.a.r.modes[2]", mode + "Idle");
  check("g_rec.count", "-");
  check("g_int", "-");
  // one table per type: every E_Mode entry points at the same one
  if (c.table["g_mode"] != &plc::stc_enum_E_Mode || c.table["Main.a.r.modes[2]"] != &plc::stc_enum_E_Mode) ++fails;
  static_assert(plc::stc_enum_E_Unused.count == 2, "a table for every enumerated type");
  return fails == 0 ? 0 : 1;
}
)");
  std::vector<std::string> compilers = {STC_TEST_CXX};
  if (have_clang()) compilers.push_back("clang++");
  for (const std::string& cxx : compilers) {
    RunResult r = compile(dir, "driver.cpp", "-O0", "driver", cxx);
    ASSERT_EQ(r.status, 0) << cxx << ": " << r.output.substr(0, 8000);
    RunResult out = run("'" + (dir.path() / "driver").string() + "'", dir.path() / "driver.log");
    EXPECT_EQ(out.status, 0) << cxx << ": " << out.output;
  }
}

// Program instances and globals named like the members of the generated CONFIGURATION struct.
TEST(EmitRuns, InstancesAndGlobalsNamedLikeConfigurationMembers) {
  Emitted e = emit_source(R"(VAR_GLOBAL tasks : INT; describe : INT := 5; task_count_ : INT; END_VAR
PROGRAM P
  VAR_INPUT In : INT; END_VAR
  VAR_OUTPUT Out : INT; END_VAR
  VAR_EXTERNAL tasks : INT; END_VAR
  VAR n : INT; END_VAR
  n := n + 1;
  Out := In + n;
  tasks := tasks + 1;
END_PROGRAM
CONFIGURATION tasks_1
  RESOURCE R ON PLC
    TASK run_task(INTERVAL := T#1ms, PRIORITY := 1);
    PROGRAM tasks WITH run_task : P(In := describe, Out => task_count_);
    PROGRAM task_count WITH run_task : P;
    PROGRAM run_task_ WITH run_task : P;
    PROGRAM describe_ WITH run_task : P(In := tasks);
    PROGRAM describe WITH run_task : P;
    PROGRAM P WITH run_task : P;
  END_RESOURCE
END_CONFIGURATION
)");
  ASSERT_TRUE(e.ok) << e.diagnostics();
  TempDir dir("config-names");
  for (const EmittedFile& f : e.files) dir.write(f.name, f.text);
  // The C++ spellings are in the header; the driver finds them through the variable table.
  dir.write("driver.cpp", R"(#include "plc.hpp"
#include <cstdio>
#include <map>
#include <string>
#include <vector>

struct Collect {
  std::vector<std::string> path;
  std::map<std::string, int> ints;
  void enter(const char* n) { path.push_back(n); }
  void enter_index(const char*, std::initializer_list<long long>) { path.push_back("?"); }
  void leave() { path.pop_back(); }
  void var(const stc::VarRef& r) {
    std::string s;
    for (auto& p : path) s += p + ".";
    ints[s + r.name] = *static_cast<const iec::INT*>(r.addr);
  }
};

int main() {
  static plc::tasks_1 cfg;
  static_assert(plc::tasks_1::task_count == 1, "one task");
  cfg.run_task(0);
  cfg.run_task(0);
  Collect c;
  cfg.describe(c);
  int fails = 0;
  auto check = [&](const char* name, int want) {
    if (c.ints[name] != want) { std::printf("%s = %d, want %d\n", name, c.ints[name], want); ++fails; }
  };
  check("tasks.n", 2);
  check("tasks.In", 5);
  check("tasks.Out", 7);
  check("task_count.n", 2);
  check("run_task_.n", 2);
  check("describe.n", 2);
  check("describe_.In", 9);  // connected to the global `tasks`, read before the fourth instance's second cycle
  check("P.n", 2);
  check("tasks", 12);         // six instances, two cycles
  check("describe", 5);
  check("task_count_", 7);
  return fails;
}
)");
  RunResult r = compile(dir, "driver.cpp", "-O0", "driver");
  ASSERT_EQ(r.status, 0) << r.output.substr(0, 8000);
  RunResult out = run("'" + (dir.path() / "driver").string() + "'", dir.path() / "driver.log");
  EXPECT_EQ(out.status, 0) << out.output;
}

// ---------------------------------------------------------------- shape of the generated code

TEST(EmitShape, NoHeapNoVirtualsNoRtti) {
  Emitted e = emit_files({kFixture}, true);
  ASSERT_TRUE(e.ok) << e.diagnostics();
  std::string code = code_only(e.header);
  for (const char* word : {"new", "delete", "virtual", "malloc", "calloc", "realloc", "free", "typeid",
                           "dynamic_cast", "throw", "try", "catch"}) {
    std::regex re(std::string("\\b") + word + "\\b");
    EXPECT_EQ(count_matches(code, re), 0u) << "the generated code uses '" << word << "'";
  }
  for (const char* type : {"std::vector", "std::string", "std::function", "std::map", "std::unique_ptr",
                           "std::shared_ptr", "std::list", "std::deque"})
    EXPECT_EQ(code.find(type), std::string::npos) << "the generated code uses " << type;
}

TEST(EmitShape, OneStructPerFunctionBlockAndProgram) {
  Emitted e = emit_files({kFixture}, true);
  ASSERT_TRUE(e.ok) << e.diagnostics();
  const std::string code = code_only(e.header);
  for (const char* name : {"FB_Axis", "FB_Pair", "P_Main", "P_Blink", "ST_Vec", "ST_Record", "Cfg"}) {
    std::regex def(std::string("\\bstruct ") + name + " \\{");
    EXPECT_EQ(count_matches(code, def), 1u) << name;
  }
  for (const char* name : {"FB_Axis", "FB_Pair", "P_Main", "P_Blink"}) {
    std::regex body(std::string("\\bvoid ") + name + "::body\\(\\) \\{");
    EXPECT_EQ(count_matches(code, body), 1u) << name;
  }
  // Functions are free functions, not structs; the standard FBs come from the support library.
  for (const char* name : {"F_Scale", "F_Classify", "F_Strings", "F_Numbers", "TON", "R_TRIG", "CTU"}) {
    std::regex def(std::string("\\bstruct ") + name + "\\b");
    EXPECT_EQ(count_matches(code, def), 0u) << name;
  }
  EXPECT_NE(code.find("iec::TON timer"), std::string::npos);
  // A struct is defined before any struct that contains it by value.
  EXPECT_LT(code.find("struct ST_Vec {"), code.find("struct ST_Record {"));
  EXPECT_LT(code.find("struct FB_Axis {"), code.find("struct FB_Pair {"));
  EXPECT_LT(code.find("struct FB_Pair {"), code.find("struct P_Main {"));
  // Every struct of the project is generated exactly once in total.
  std::regex any_struct("\\bstruct [A-Za-z_][A-Za-z0-9_]* \\{");
  EXPECT_EQ(count_matches(code, any_struct), 7u);
}

TEST(EmitShape, StructPerFbForOrderIndependentSources) {
  Emitted e = emit_source(
      "PROGRAM P\nVAR a : FB_A; END_VAR\na();\nEND_PROGRAM\n"
      "FUNCTION_BLOCK FB_A\nVAR b : FB_B; END_VAR\nb(x := 1);\nEND_FUNCTION_BLOCK\n"
      "FUNCTION_BLOCK FB_B\nVAR_INPUT x : INT; END_VAR\nEND_FUNCTION_BLOCK\n");
  ASSERT_TRUE(e.ok) << e.diagnostics();
  std::string code = code_only(e.header);
  for (const char* name : {"FB_A", "FB_B", "P"})
    EXPECT_EQ(count_matches(code, std::regex(std::string("\\bstruct ") + name + " \\{")), 1u) << name;
  EXPECT_LT(code.find("struct FB_B {"), code.find("struct FB_A {"));
  EXPECT_LT(code.find("struct FB_A {"), code.find("struct P {"));
  expect_compiles_warnings_clean(e, "order");
}

// Every statement's line, recursively.
void statement_lines(const std::vector<Stmt*>& body, std::set<uint32_t>& out) {
  for (const Stmt* s : body) {
    if (s->kind != StmtKind::Empty) out.insert(s->loc.line);  // `;` generates no code
    for (const IfBranch& b : s->branches) statement_lines(b.body, out);
    for (const CaseBranch& b : s->cases) statement_lines(b.body, out);
    statement_lines(s->else_body, out);
    statement_lines(s->body, out);
  }
}

// Where the C++ compiler places each line of `code` (as it reads #line directives): the presumed file and
// line of every physical line; directive lines themselves get an empty file name.
struct Presumed {
  std::string file;
  uint32_t line = 0;
  std::string text;
};
std::vector<Presumed> presumed_lines(const std::string& code, const std::string& name) {
  static const std::regex directive("^#line ([0-9]+) \"([^\"]*)\"$");
  std::vector<Presumed> out;
  std::string file = name;
  uint32_t next = 1;
  std::istringstream in(code);
  std::string l;
  while (std::getline(in, l)) {
    std::smatch m;
    if (std::regex_match(l, m, directive)) {
      out.push_back({"", 0, l});
      next = static_cast<uint32_t>(std::stoul(m[1].str()));
      file = m[2].str();
      continue;
    }
    out.push_back({file, next++, l});
  }
  return out;
}

TEST(EmitShape, LineDirectivesPointAtTheStFile) {
  Emitted e = emit_files({kFixture}, true);
  ASSERT_TRUE(e.ok) << e.diagnostics();
  std::regex directive("#line ([0-9]+) \"([^\"]*)\"");
  std::set<std::string> files;
  for (auto it = std::sregex_iterator(e.header.begin(), e.header.end(), directive); it != std::sregex_iterator(); ++it)
    files.insert((*it)[2].str());
  EXPECT_EQ(files, (std::set<std::string>{kFixture}));
  // Every statement of every FUNCTION, FB and PROGRAM has generated code that the C++ compiler places on
  // the statement's line of the .st file (faults and compiler messages then point there).
  std::set<uint32_t> placed;
  const std::string text = read_file(kFixture);
  const uint32_t file_lines = static_cast<uint32_t>(std::count(text.begin(), text.end(), '\n'));
  bool in_body = false;  // from a directive to the closing brace of its function
  for (const Presumed& p : presumed_lines(e.header, "plc.hpp")) {
    if (p.file.empty()) in_body = true;
    if (p.text == "}") in_body = false;
    if (p.file != kFixture) continue;
    if (in_body) {
      EXPECT_LE(p.line, file_lines) << "a function body maps past the end of the file: " << p.text;
    }
    if (p.text.find_first_not_of(" {}") != std::string::npos) placed.insert(p.line);
  }
  std::set<uint32_t> wanted;
  for (const CompilationUnit* cu : e.fe->ast.units) {
    if (e.fe->sm.file(cu->file).path != kFixture) continue;
    for (const Pou* p : cu->pous) statement_lines(p->body, wanted);
  }
  ASSERT_GT(wanted.size(), 100u);
  for (uint32_t l : wanted) EXPECT_TRUE(placed.count(l)) << "no generated code on line " << l;
}

TEST(EmitShape, StatementCodeIsPlacedOnItsStLine) {
  Emitted e = emit_source("PROGRAM P\nVAR x : INT; b : BOOL; END_VAR\n\n\nx := x + 1;\nIF b THEN\n  x := 0;\n\n  b := FALSE;\n"
                          "END_IF;\nEND_PROGRAM\n",
                          "dir/prog.st");
  ASSERT_TRUE(e.ok) << e.diagnostics();
  auto where = [&](const std::string& code) {
    for (const Presumed& p : presumed_lines(e.header, "plc.hpp")) {
      std::size_t b = p.text.find_first_not_of(' ');
      if (b != std::string::npos && p.text.substr(b) == code) return p.file + ":" + std::to_string(p.line);
    }
    return std::string("<not found>");
  };
  EXPECT_EQ(where("x = iec::add<iec::INT>(x, 1);"), "dir/prog.st:5") << e.header;
  EXPECT_EQ(where("if (b) {"), "dir/prog.st:6") << e.header;
  EXPECT_EQ(where("x = 0;"), "dir/prog.st:7") << e.header;
  EXPECT_EQ(where("b = false;"), "dir/prog.st:9") << e.header;
}

TEST(EmitShape, HeaderListsItsSources) {
  Emitted e = emit_files({kFixture}, true);
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.header.rfind("// Generated by stc", 0), 0u);
  EXPECT_NE(e.header.find("//   " + kFixture + "\n"), std::string::npos);
  EXPECT_EQ(e.header.find("<prelude>"), std::string::npos);
  EXPECT_NE(e.header.find("#pragma once"), std::string::npos);
  EXPECT_EQ(e.files[1].text, "// Generated by stc; do not edit.\n#include \"plc.hpp\"\n");
}

TEST(EmitShape, TaskTableInTheHeader) {
  Emitted e = emit_files({kFixture}, true);
  ASSERT_TRUE(e.ok);
  EXPECT_NE(e.header.find("static constexpr stc::TaskInfo tasks[4] = {{\"Fast\", 1000000LL, 1, false, nullptr}, "
                          "{\"Slow\", 100000000LL, 10, false, nullptr}, {\"OnTrigger\", 0LL, 5, true, &stc_single2}, "
                          "{\"<default>\", 0LL, 2147483647, false, nullptr}};"),
            std::string::npos);
  // The SINGLE trigger is read at namespace scope, where no program instance can hide the global.
  EXPECT_NE(e.header.find("inline bool stc_trigger2(const Cfg*) { return g_trigger; }"), std::string::npos);
}

TEST(EmitShape, VariableTableEntries) {
  Emitted e = emit_files({kFixture}, true);
  ASSERT_TRUE(e.ok);
  for (const char* entry : {"stc_v.var(stc::VarRef{\"g_start\", iec::TypeCode::BOOL, &g_start, 0, \"BOOL\", \"IX0.0\"});",
                            "stc_v.var(stc::VarRef{\"g_counter\", iec::TypeCode::DINT, &g_counter, 0, \"DINT\", \"\"});",
                            "stc_v.var(stc::VarRef{\"name\", iec::TypeCode::STRING, &stc_x.name, 16, \"STRING[16]\", \"\"});"})
    EXPECT_NE(e.header.find(entry), std::string::npos) << entry;
}

TEST(EmitShape, DateTimeAndWideStringVariablesAreInTheTable) {
  Emitted e = emit_source(R"(VAR_GLOBAL
  g_day : DATE;
  g_shift : TIME_OF_DAY;
  g_stamp : DATE_AND_TIME;
  g_label : WSTRING[12];
  g_note : WSTRING;
  g_days : ARRAY[1..2] OF DT;
END_VAR
)");
  ASSERT_TRUE(e.ok) << e.diagnostics();
  for (const char* entry : {"stc_v.var(stc::VarRef{\"g_day\", iec::TypeCode::DATE, &g_day, 0, \"DATE\", \"\"});",
                            "stc_v.var(stc::VarRef{\"g_shift\", iec::TypeCode::TOD, &g_shift, 0, \"TOD\", \"\"});",
                            "stc_v.var(stc::VarRef{\"g_stamp\", iec::TypeCode::DT, &g_stamp, 0, \"DT\", \"\"});",
                            "stc_v.var(stc::VarRef{\"g_label\", iec::TypeCode::WSTRING, &g_label, 12, \"WSTRING[12]\", \"\"});",
                            "stc_v.var(stc::VarRef{\"g_note\", iec::TypeCode::WSTRING, &g_note, 80, \"WSTRING\", \"\"});",
                            "iec::TypeCode::DT, &g_days[stc_i0], 0, \"DT\""})
    EXPECT_NE(e.header.find(entry), std::string::npos) << entry << "\n" << e.header;
}

TEST(EmitShape, OneEnumeratorTablePerEnumeratedType) {
  Emitted e = emit_source(kEnumSource);
  ASSERT_TRUE(e.ok) << e.diagnostics();
  auto count = [&](const std::string& s) {
    std::size_t n = 0;
    for (std::size_t p = e.header.find(s); p != std::string::npos; p = e.header.find(s, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("inline constexpr stc::EnumType stc_enum_E_Mode{\"E_Mode\", stc_enumv_E_Mode, 3};"), 1u);
  // the ST spelling of a mangled enumerator; the C++ one in the cast
  EXPECT_EQ(count("{\"delete\", static_cast<long long>(E_Small::delete_)}"), 1u);
  EXPECT_EQ(count("inline constexpr stc::EnumValue stc_enumv_"), 3u);
  // entries point at the table; others keep the six fields
  EXPECT_NE(e.header.find("stc_v.var(stc::VarRef{\"g_mode\", iec::TypeCode::DINT, &g_mode, 0, \"E_Mode\", \"\", &stc_enum_E_Mode});"),
            std::string::npos);
  EXPECT_NE(e.header.find("stc_v.var(stc::VarRef{\"g_int\", iec::TypeCode::DINT, &g_int, 0, \"DINT\", \"\"});"),
            std::string::npos);
}

TEST(EmitShape, NothingIsEmittedForTestBlocksInTheHeader) {
  Emitted e = emit_files({kFixture}, true);
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.header.find("stc_test"), std::string::npos);
  EXPECT_NE(e.test_main.text.find("stc_test0"), std::string::npos);
  EXPECT_NE(e.test_main.text.find("#include \"plc.hpp\""), std::string::npos);
  EXPECT_NE(e.test_main.text.find("t.run(\"F_Scale scales, clips and counts its calls\""), std::string::npos);
}

}  // namespace
}  // namespace stc::test
