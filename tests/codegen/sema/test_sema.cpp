// Unit tests of stage 3, the whole-project model (sema.cpp): C++ names, recursion, the variable tables.
#include <string>
#include <vector>

#include "sema_helpers.hpp"
#include "stage3_sema/types.hpp"

namespace stc::test {
namespace {

// ---------------------------------------------------------------- C++ names

TEST(SemaCppNames, UnreservedNamesKeepTheirSpelling) {
  CppNames n;
  n.declare("Motor");
  EXPECT_EQ(n.inner("Motor"), "Motor");
  EXPECT_EQ(n.outer("x_1"), "x_1");
  EXPECT_EQ(n.inner("stc_x_"), "stc_x_");    // no generated name ends in '_' ...
  EXPECT_EQ(n.inner("stc_x_12"), "stc_x_12");  // ... or in '_<digits>'
}

TEST(SemaCppNames, MangledNamesAvoidEveryDeclaredName) {
  CppNames n;
  for (const char* d : {"new", "NEW_", "new_1", "auto", "stc_v", "body", "body_"}) n.declare(d);
  EXPECT_EQ(n.inner("auto"), "auto_");
  EXPECT_EQ(n.inner("new"), "new_2");  // new_ and new_1 are taken (case-insensitively)
  EXPECT_EQ(n.inner("new_"), "new_");
  EXPECT_EQ(n.inner("stc_v"), "stc_v_");
  EXPECT_EQ(n.inner("stc"), "stc_");  // would hide namespace stc
  EXPECT_EQ(n.inner("body"), "body_1");
}

TEST(SemaCppNames, ConfigurationMembersAreReservedOnlyAtNamespaceScope) {
  CppNames n;
  for (const char* d : {"tasks", "task_count", "run_task", "describe"}) n.declare(d);
  for (const char* d : {"tasks", "task_count", "run_task", "describe"}) {
    EXPECT_EQ(n.inner(d), d);
    EXPECT_EQ(n.outer(d), std::string(d) + "_");
  }
}

TEST(SemaCppNames, SymbolsOfOneScopeGetDistinctNames) {
  Checked c = check_source(
      "VAR_GLOBAL tasks : INT; tasks_ : INT; END_VAR\n"
      "FUNCTION_BLOCK FB\nVAR_INPUT new : INT; new_ : INT; new_1 : INT; tasks : INT; END_VAR\nEND_FUNCTION_BLOCK\n");
  ASSERT_TRUE(c.ok) << c.rendered();
  EXPECT_EQ(c.var("FB", "new")->cpp, "new_2");
  EXPECT_EQ(c.var("FB", "new_")->cpp, "new_");
  EXPECT_EQ(c.var("FB", "new_1")->cpp, "new_1");
  EXPECT_EQ(c.var("FB", "tasks")->cpp, "tasks");  // a member: only namespace-scope names avoid `tasks`
  EXPECT_EQ(c.global("tasks")->cpp, "tasks_1");
  EXPECT_EQ(c.global("tasks_")->cpp, "tasks_");
}

// ---------------------------------------------------------------- recursion

TEST(SemaRecursion, DirectRecursion) {
  Checked c = check_source(
      "FUNCTION F : INT\nVAR_INPUT n : INT; END_VAR\nIF n > 0 THEN F := F(n - 1); ELSE F := 0; END_IF;\nEND_FUNCTION\n");
  EXPECT_EQ(c.single_error().message, "recursive call of 'F'");
  EXPECT_EQ(c.single_error().loc.line, 3u);
  EXPECT_EQ(c.single_error().loc.col, 20u);
}

TEST(SemaRecursion, MutualRecursionAcrossSources) {
  Checked c = check_sources({{"a.st", "FUNCTION A : INT\nVAR_INPUT n : INT; END_VAR\nA := B(n);\nEND_FUNCTION\n"},
                             {"b.st", "FUNCTION B : INT\nVAR_INPUT n : INT; END_VAR\nB := C(n);\nEND_FUNCTION\n"
                                      "FUNCTION C : INT\nVAR_INPUT n : INT; END_VAR\nC := A(n);\nEND_FUNCTION\n"}});
  EXPECT_FALSE(c.ok);
  ASSERT_EQ(c.errors().size(), 1u) << c.rendered();
  EXPECT_EQ(c.errors()[0]->message.rfind("recursive call of '", 0), 0u) << c.errors()[0]->message;
}

TEST(SemaRecursion, FunctionBlockCallingItselfThroughAnotherFb) {
  Checked c = check_source(
      "FUNCTION F : INT\nVAR fb : FB; END_VAR\nfb();\nF := fb.o;\nEND_FUNCTION\n"
      "FUNCTION_BLOCK FB\nVAR_OUTPUT o : INT; END_VAR\no := F();\nEND_FUNCTION_BLOCK\n");
  EXPECT_FALSE(c.ok);
  ASSERT_EQ(c.errors().size(), 1u) << c.rendered();
  EXPECT_EQ(c.errors()[0]->message.rfind("recursive call of '", 0), 0u) << c.errors()[0]->message;
}

TEST(SemaRecursion, NoFalsePositiveForADiamond) {
  Checked c = check_source(
      "FUNCTION D : INT\nD := 1;\nEND_FUNCTION\nFUNCTION B : INT\nB := D();\nEND_FUNCTION\n"
      "FUNCTION C : INT\nC := D();\nEND_FUNCTION\nFUNCTION A : INT\nA := B() + C() + D();\nEND_FUNCTION\n");
  EXPECT_TRUE(c.ok) << c.rendered();
}

TEST(SemaRecursion, FunctionBlockContainingItself) {
  Checked c = check_source("FUNCTION_BLOCK FB\nVAR inner : FB; END_VAR\nEND_FUNCTION_BLOCK\n");
  EXPECT_FALSE(c.ok);
  ASSERT_EQ(c.errors().size(), 1u) << c.rendered();
  EXPECT_EQ(c.errors()[0]->message.rfind("recursive type 'FB'", 0), 0u) << c.errors()[0]->message;
}

TEST(SemaRecursion, StructContainingItselfThroughAnArray) {
  Checked c = check_source(
      "TYPE\n  ST_A : STRUCT b : ST_B; END_STRUCT;\n  ST_B : STRUCT a : ARRAY[1..2] OF ST_A; END_STRUCT;\nEND_TYPE\n");
  EXPECT_FALSE(c.ok);
  ASSERT_GE(c.errors().size(), 1u);
  EXPECT_EQ(c.errors()[0]->message.rfind("recursive type '", 0), 0u) << c.rendered();
}

// ---------------------------------------------------------------- variable tables

const char* kVars = R"(TYPE ST_Pair : STRUCT a : INT; b : LREAL := 1.5; END_STRUCT; END_TYPE
VAR_GLOBAL
  g_speed : LREAL := 2.0;
  g_in AT %IX0.1 : BOOL;
END_VAR
VAR_GLOBAL CONSTANT g_max : DINT := 100; END_VAR
FUNCTION F : INT
VAR_INPUT x : INT; END_VAR
VAR_IN_OUT io : INT; END_VAR
VAR_OUTPUT o : INT; END_VAR
VAR t : INT; END_VAR
t := x;
io := t;
o := t;
F := t;
END_FUNCTION
FUNCTION_BLOCK FB
VAR_INPUT i : BOOL; END_VAR
VAR_OUTPUT q : BOOL; END_VAR
VAR_IN_OUT cnt : DINT; END_VAR
VAR state : ARRAY[0..3] OF INT; pair : ST_Pair; END_VAR
VAR_TEMP tmp : INT; END_VAR
VAR CONSTANT k : INT := 7; END_VAR
tmp := k;
state[0] := tmp;
q := i;
cnt := cnt + 1;
pair.a := 1;
END_FUNCTION_BLOCK
PROGRAM P
VAR_EXTERNAL g_speed : LREAL; END_VAR
VAR RETAIN count : UDINT := 5; END_VAR
VAR out AT %QX1.0 : BOOL; fb : FB; n : DINT; r : INT; o : INT; END_VAR
count := count + 1;
fb(i := TRUE, cnt := n);
out := fb.q;
r := F(1, r, o);
g_speed := 1.0;
END_PROGRAM
)";

struct VarRow {
  std::string name;
  VarSection section;
  Storage storage;
  std::string type;
};
bool operator==(const VarRow& a, const VarRow& b) {
  return a.name == b.name && a.section == b.section && a.storage == b.storage && a.type == b.type;
}
std::ostream& operator<<(std::ostream& os, const VarRow& r) {
  return os << r.name << " " << section_keyword(r.section) << " storage=" << static_cast<int>(r.storage) << " "
            << r.type;
}

std::vector<VarRow> rows(const Checked& c, const std::string& pou) {
  std::vector<VarRow> out;
  for (const Symbol* s : c.project().pou_vars.at(c.pou(pou)))
    out.push_back({s->name, s->section, s->storage, s->type ? s->type->name : "<null>"});
  return out;
}

TEST(SemaVariables, FunctionVariableTable) {
  Checked c = check_source(kVars);
  ASSERT_TRUE(c.ok) << c.rendered();
  EXPECT_EQ(rows(c, "F"), (std::vector<VarRow>{{"x", VarSection::Input, Storage::Local, "INT"},
                                              {"io", VarSection::InOut, Storage::RefParam, "INT"},
                                              {"o", VarSection::Output, Storage::RefParam, "INT"},
                                              {"t", VarSection::Var, Storage::Local, "INT"}}));
}

TEST(SemaVariables, FunctionBlockVariableTable) {
  Checked c = check_source(kVars);
  ASSERT_TRUE(c.ok) << c.rendered();
  EXPECT_EQ(rows(c, "FB"), (std::vector<VarRow>{{"i", VarSection::Input, Storage::Member, "BOOL"},
                                               {"q", VarSection::Output, Storage::Member, "BOOL"},
                                               {"cnt", VarSection::InOut, Storage::InOutMember, "DINT"},
                                               {"state", VarSection::Var, Storage::Member, "ARRAY[0..3] OF INT"},
                                               {"pair", VarSection::Var, Storage::Member, "ST_Pair"},
                                               {"tmp", VarSection::Temp, Storage::Local, "INT"},
                                               {"k", VarSection::Var, Storage::Member, "INT"}}));
  const Symbol* k = c.var("FB", "k");
  EXPECT_TRUE(k->constant);
  EXPECT_TRUE(k->has_const_value);
  EXPECT_EQ(static_cast<int64_t>(k->const_value), 7);
  const Symbol* state = c.var("FB", "state");
  ASSERT_EQ(state->type->kind, TypeKind::Array);
  ASSERT_EQ(state->type->dims.size(), 1u);
  EXPECT_EQ(state->type->dims[0].lo, 0);
  EXPECT_EQ(state->type->dims[0].hi, 3);
  EXPECT_EQ(state->type->elem->name, "INT");
  EXPECT_EQ(state->pou, c.pou("FB"));
}

TEST(SemaVariables, ProgramVariableTable) {
  Checked c = check_source(kVars);
  ASSERT_TRUE(c.ok) << c.rendered();
  EXPECT_EQ(rows(c, "P"), (std::vector<VarRow>{{"g_speed", VarSection::External, Storage::Global, "LREAL"},
                                              {"count", VarSection::Var, Storage::Member, "UDINT"},
                                              {"out", VarSection::Var, Storage::Member, "BOOL"},
                                              {"fb", VarSection::Var, Storage::Member, "FB"},
                                              {"n", VarSection::Var, Storage::Member, "DINT"},
                                              {"r", VarSection::Var, Storage::Member, "INT"},
                                              {"o", VarSection::Var, Storage::Member, "INT"}}));
  const Symbol* count = c.var("P", "count");
  ASSERT_NE(count->decl, nullptr);
  EXPECT_TRUE(count->decl->retain);
  ASSERT_NE(count->init, nullptr);
  EXPECT_EQ(count->decl->located, "");
  EXPECT_EQ(c.var("P", "out")->decl->located, "QX1.0");
  EXPECT_EQ(c.var("P", "fb")->type->kind, TypeKind::FunctionBlock);
  EXPECT_EQ(c.var("P", "fb")->type->pou, c.pou("FB"));
  EXPECT_TRUE(c.var("P", "count")->used);
  EXPECT_TRUE(c.var("P", "count")->assigned);
}

TEST(SemaVariables, GlobalTable) {
  Checked c = check_source(kVars);
  ASSERT_TRUE(c.ok) << c.rendered();
  const auto& g = c.project().globals;
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0]->name, "g_speed");
  EXPECT_EQ(g[0]->type->name, "LREAL");
  EXPECT_EQ(g[0]->storage, Storage::Global);
  EXPECT_EQ(g[0]->section, VarSection::Global);
  ASSERT_NE(g[0]->init, nullptr);
  EXPECT_EQ(g[1]->name, "g_in");
  EXPECT_EQ(g[1]->decl->located, "IX0.1");
  EXPECT_EQ(g[2]->name, "g_max");
  EXPECT_TRUE(g[2]->constant);
  EXPECT_TRUE(g[2]->has_const_value);
  EXPECT_EQ(static_cast<int64_t>(g[2]->const_value), 100);
}

TEST(SemaVariables, StructTypeModel) {
  Checked c = check_source(kVars);
  ASSERT_TRUE(c.ok) << c.rendered();
  const Type* pair = c.var("FB", "pair")->type;
  ASSERT_EQ(pair->kind, TypeKind::Struct);
  ASSERT_EQ(pair->members.size(), 2u);
  EXPECT_EQ(pair->members[0].name, "a");
  EXPECT_EQ(pair->members[0].type->name, "INT");
  EXPECT_EQ(pair->members[1].type->name, "LREAL");
}

TEST(SemaVariables, UnusedVariableWarning) {
  Checked c = check_source("PROGRAM P\nVAR used : INT; spare : INT; END_VAR\nused := 1;\nEND_PROGRAM\n");
  EXPECT_TRUE(c.ok);
  auto w = c.of(Severity::Warning);
  ASSERT_EQ(w.size(), 1u) << c.rendered();
  EXPECT_EQ(w[0]->message, "unused variable 'spare'");
  EXPECT_EQ(w[0]->loc.line, 2u);
  EXPECT_EQ(w[0]->loc.col, 17u);
}

TEST(SemaVariables, LocatedVariablesOnlyInPrograms) {
  Checked c = check_source("FUNCTION_BLOCK FB\nVAR x AT %IX0.0 : BOOL; END_VAR\nx := TRUE;\nEND_FUNCTION_BLOCK\n");
  EXPECT_EQ(c.single_error().message,
            "located variables (AT %\xE2\x80\xA6) are only allowed in programs and global variable lists");
}

}  // namespace
}  // namespace stc::test
