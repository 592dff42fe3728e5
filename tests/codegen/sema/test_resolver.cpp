// Unit tests of stage 3, name resolution (resolver.cpp): enumerations, order-independent resolution
// across sources, VAR_EXTERNAL binding.
#include <string>
#include <vector>

#include "sema_helpers.hpp"
#include "stage3_sema/types.hpp"

namespace stc::test {
namespace {

// ---------------------------------------------------------------- enumerations

const char* kEnums = R"(TYPE
  E_Mode : (Idle, Run, Stop);
  E_Coded : (Low := 1, High := 10);
  E_Other : (Start, Halt);
END_TYPE
)";

TEST(SemaEnums, ValuesResolveQualifiedAndUnqualified) {
  Checked c = check_sources({{"types.st", kEnums},
                             {"p.st", "PROGRAM P\nVAR m : E_Mode := Run; k : E_Coded; b : BOOL; END_VAR\n"
                                      "m := E_Mode#Stop;\nm := Idle;\nk := E_Coded#High;\nb := m = E_Mode#Run;\n"
                                      "CASE m OF Idle: b := TRUE; E_Mode#Run, Stop: b := FALSE; END_CASE;\n"
                                      "END_PROGRAM\n"}});
  EXPECT_TRUE(c.ok) << c.rendered();
  const Stmt* s = c.pou("P")->body[0];
  ASSERT_NE(s->rhs->sym, nullptr);
  EXPECT_EQ(s->rhs->sym->kind, SymKind::EnumValue);
  EXPECT_EQ(s->rhs->sym->enum_value, 2);
  const Stmt* k = c.pou("P")->body[2];
  ASSERT_NE(k->rhs->sym, nullptr);
  EXPECT_EQ(k->rhs->sym->enum_value, 10);
  EXPECT_EQ(c.pou("P")->body[1]->rhs->sym->enum_value, 0);
}

TEST(SemaEnums, EnumerationTypesInTheModel) {
  Checked c = check_source(std::string(kEnums) + "PROGRAM P\nVAR m : E_Mode; END_VAR\nm := Run;\nEND_PROGRAM\n");
  ASSERT_TRUE(c.ok) << c.rendered();
  const Type* mode = nullptr;
  const Type* coded = nullptr;
  for (const Type* t : c.project().enums) {
    if (t->name == "E_Mode") mode = t;
    if (t->name == "E_Coded") coded = t;
  }
  ASSERT_NE(mode, nullptr);
  ASSERT_NE(coded, nullptr);
  ASSERT_EQ(mode->values.size(), 3u);
  EXPECT_EQ(mode->values[0].name, "Idle");
  EXPECT_EQ(mode->values[2].value, 2);
  ASSERT_EQ(coded->values.size(), 2u);
  EXPECT_EQ(coded->values[0].value, 1);
  EXPECT_EQ(coded->values[1].value, 10);
  EXPECT_EQ(c.var("P", "m")->type, mode);
}

TEST(SemaEnums, UnknownValue) {
  Checked c = check_source(std::string(kEnums) + "PROGRAM P\nVAR m : E_Mode; END_VAR\nm := E_Mode#Fly;\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message, "no value 'Fly' in enumeration 'E_Mode'");
  EXPECT_EQ(c.single_error().loc.line, 8u);
  EXPECT_EQ(c.single_error().loc.col, 13u);
}

TEST(SemaEnums, ValueOfTheWrongEnumeration) {
  Checked c = check_source(std::string(kEnums) + "PROGRAM P\nVAR m : E_Mode; END_VAR\nm := Halt;\nEND_PROGRAM\n");
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.single_error().message, "implicit conversion from 'E_Other' to 'E_Mode' is not allowed");
}

TEST(SemaEnums, EnumIsNotAnInteger) {
  Checked c = check_source(std::string(kEnums) + "PROGRAM P\nVAR m : E_Mode; i : INT; END_VAR\ni := m;\nm := 1;\nEND_PROGRAM\n");
  EXPECT_EQ(c.errors().size(), 2u) << c.rendered();
}

TEST(SemaEnums, AmbiguousUnqualifiedValue) {
  Checked c = check_source(
      "TYPE\n  E_A : (Off, Active);\n  E_B : (Off, Auto);\nEND_TYPE\nPROGRAM P\nVAR a : E_A; END_VAR\na := Active;\n"
      "a := E_A#Off;\nIF Off = a THEN a := Active; END_IF;\nEND_PROGRAM\n");
  ASSERT_EQ(c.errors().size(), 1u) << c.rendered();
  EXPECT_NE(c.errors()[0]->message.find("ambiguous enumeration value 'Off'"), std::string::npos)
      << c.errors()[0]->message;
  EXPECT_EQ(c.errors()[0]->loc.line, 9u);
}

TEST(SemaEnums, ContextDisambiguatesAnUnqualifiedValue) {
  Checked c = check_source(
      "TYPE\n  E_A : (Off, Active);\n  E_B : (Off, Auto);\nEND_TYPE\nPROGRAM P\nVAR a : E_A; b : E_B; END_VAR\n"
      "a := Off;\nb := Off;\nEND_PROGRAM\n");
  EXPECT_TRUE(c.ok) << c.rendered();
}

TEST(SemaEnums, DuplicateValueInOneEnumeration) {
  Checked c = check_source("TYPE E : (A, B, A); END_TYPE\n");
  EXPECT_EQ(c.single_error().message, "duplicate declaration of 'A'");
}

TEST(SemaEnums, CaseLabelOfAnotherEnumeration) {
  Checked c = check_source(std::string(kEnums) +
                           "PROGRAM P\nVAR m : E_Mode; END_VAR\nCASE m OF E_Other#Start: m := Idle; END_CASE;\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message, "case label of type 'E_Other' does not match selector type 'E_Mode'");
}

// ---------------------------------------------------------------- order-independent resolution

const char* kUser = R"(PROGRAM P_Main
VAR fb : FB_Worker; pt : ST_Point; r : LREAL; m : E_State; END_VAR
fb(Gain := 2.0);
pt.x := F_Twice(fb.Out);
r := pt.x + G_Offset;
m := Busy;
END_PROGRAM
)";
const char* kProvider = R"(TYPE
  ST_Point : STRUCT x : LREAL; y : LREAL; END_STRUCT;
  E_State : (Ready, Busy);
END_TYPE
VAR_GLOBAL CONSTANT G_Offset : LREAL := 0.5; END_VAR
FUNCTION_BLOCK FB_Worker
VAR_INPUT Gain : LREAL; END_VAR
VAR_OUTPUT Out : LREAL; END_VAR
Out := Gain * F_Twice(1.0);
END_FUNCTION_BLOCK
FUNCTION F_Twice : LREAL
VAR_INPUT x : LREAL; END_VAR
F_Twice := 2.0 * x;
END_FUNCTION
)";

TEST(SemaResolution, UsesBeforeDeclarationsAcrossTwoSources) {
  Checked c = check_sources({{"main.st", kUser}, {"lib.st", kProvider}});
  // G_Offset is used without VAR_EXTERNAL: that is the one expected error.
  EXPECT_EQ(c.error_messages(),
            (std::vector<std::string>{
                "undeclared identifier 'G_Offset' (a global variable needs a VAR_EXTERNAL declaration)"}))
      << c.rendered();
}

// kUser with the VAR_EXTERNAL it needs for the global constant.
std::string with_external(const std::string& user) {
  return "PROGRAM P_Main\nVAR_EXTERNAL CONSTANT G_Offset : LREAL; END_VAR\n" + user.substr(user.find("VAR fb"));
}

TEST(SemaResolution, BothOrdersAreAccepted) {
  std::string user = with_external(kUser);
  Checked ab = check_sources({{"main.st", user}, {"lib.st", kProvider}});
  Checked ba = check_sources({{"lib.st", kProvider}, {"main.st", user}});
  EXPECT_TRUE(ab.ok) << ab.rendered();
  EXPECT_TRUE(ba.ok) << ba.rendered();
  // The same model either way.
  EXPECT_EQ(ab.project().functions.size(), ba.project().functions.size());
  EXPECT_EQ(ab.project().globals.size(), 1u);
  EXPECT_EQ(ba.project().globals.size(), 1u);
}

TEST(SemaResolution, DiagnosticsDoNotDependOnSourceOrder) {
  std::string bad_user = "PROGRAM P\nVAR fb : FB_Worker; i : INT; END_VAR\ni := F_Twice(1.0);\nfb(Gain := i, Nope := 1);\nEND_PROGRAM\n";
  Checked ab = check_sources({{"main.st", bad_user}, {"lib.st", kProvider}});
  Checked ba = check_sources({{"lib.st", kProvider}, {"main.st", bad_user}});
  EXPECT_EQ(ab.error_messages().size(), 2u) << ab.rendered();
  auto sorted = [](std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(sorted(ab.error_messages()), sorted(ba.error_messages()));
}

TEST(SemaResolution, FunctionBlockTypeUsedBeforeItsDeclarationInOneFile) {
  Checked c = check_source(
      "FUNCTION_BLOCK A\nVAR b : B; END_VAR\nb(x := 1);\nEND_FUNCTION_BLOCK\n"
      "FUNCTION_BLOCK B\nVAR_INPUT x : INT; END_VAR\nEND_FUNCTION_BLOCK\n");
  EXPECT_TRUE(c.ok) << c.rendered();
  // B comes before A in the emission order (A contains a B).
  const auto& agg = c.project().aggregates;
  auto pos = [&](const std::string& n) {
    for (std::size_t i = 0; i < agg.size(); ++i)
      if (agg[i]->name == n) return static_cast<int>(i);
    return -1;
  };
  ASSERT_GE(pos("A"), 0);
  ASSERT_GE(pos("B"), 0);
  EXPECT_LT(pos("B"), pos("A"));
}

TEST(SemaResolution, NamesAreCaseInsensitive) {
  Checked c = check_source(
      "FUNCTION f_sq : DINT\nVAR_INPUT X : DINT; END_VAR\nF_SQ := x * X;\nEND_FUNCTION\n"
      "PROGRAM P\nVAR Counter : DINT; END_VAR\nCOUNTER := F_Sq(x := counter);\nEND_PROGRAM\n");
  EXPECT_TRUE(c.ok) << c.rendered();
}

TEST(SemaResolution, UndeclaredIdentifier) {
  Checked c = check_source("PROGRAM P\nVAR i : INT; END_VAR\ni := j + 1;\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message, "undeclared identifier 'j'");
  EXPECT_EQ(c.single_error().loc.line, 3u);
  EXPECT_EQ(c.single_error().loc.col, 6u);
}

TEST(SemaResolution, DuplicateDeclarationsAcrossSources) {
  Checked c = check_sources({{"a.st", "FUNCTION_BLOCK Dup\nEND_FUNCTION_BLOCK\n"},
                             {"b.st", "FUNCTION Dup : INT\nDup := 1;\nEND_FUNCTION\n"}});
  EXPECT_EQ(c.single_error().message, "duplicate declaration of 'Dup'");
}

TEST(SemaResolution, DuplicateVariable) {
  Checked c = check_source("PROGRAM P\nVAR x : INT; END_VAR\nVAR X : BOOL; END_VAR\nx := 1;\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message, "duplicate declaration of 'X'");
  EXPECT_EQ(c.single_error().loc.line, 3u);
}

TEST(SemaResolution, UnknownType) {
  Checked c = check_source("PROGRAM P\nVAR x : T_Missing; END_VAR\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message, "unknown type 'T_Missing'");
}

TEST(SemaResolution, UnknownMemberAndParameter) {
  Checked c = check_sources({{"lib.st", kProvider},
                             {"p.st", "PROGRAM P\nVAR fb : FB_Worker; pt : ST_Point; END_VAR\npt.z := 1.0;\n"
                                      "fb(Gain := 1.0, Speed := 2.0);\nEND_PROGRAM\n"}});
  EXPECT_EQ(c.error_messages(), (std::vector<std::string>{"no member 'z' in 'ST_Point'",
                                                          "no parameter named 'Speed' in 'fb'"}))
      << c.rendered();
}

// ---------------------------------------------------------------- VAR_EXTERNAL

TEST(SemaExternals, BindsToTheGlobalOfAnotherSource) {
  Checked c = check_sources(
      {{"p.st", "PROGRAM P\nVAR_EXTERNAL g_count : DINT; g_limit : DINT; END_VAR\ng_count := g_count + g_limit;\nEND_PROGRAM\n"},
       {"gvl.st", "VAR_GLOBAL\n  g_count : DINT;\n  g_limit : DINT := 10;\nEND_VAR\n"}});
  ASSERT_TRUE(c.ok) << c.rendered();
  const Symbol* ext = c.var("P", "g_count");
  const Symbol* glob = c.global("g_count");
  ASSERT_NE(ext, nullptr);
  ASSERT_NE(glob, nullptr);
  EXPECT_EQ(ext->section, VarSection::External);
  EXPECT_EQ(ext->global, glob);
  EXPECT_EQ(ext->cpp, glob->cpp);
  EXPECT_EQ(ext->storage, Storage::Global);
  EXPECT_EQ(c.var("P", "g_limit")->global, c.global("g_limit"));
  // The body refers to the bound symbol.
  const Stmt* s = c.pou("P")->body[0];
  EXPECT_EQ(s->lhs->sym, ext);
}

TEST(SemaExternals, BindsToAConfigurationGlobal) {
  Checked c = check_source(
      "PROGRAM P\nVAR_EXTERNAL g : BOOL; END_VAR\ng := NOT g;\nEND_PROGRAM\n"
      "CONFIGURATION C\nVAR_GLOBAL g : BOOL; END_VAR\nTASK t(INTERVAL := T#10ms, PRIORITY := 1);\n"
      "PROGRAM p1 WITH t : P;\nEND_CONFIGURATION\n");
  ASSERT_TRUE(c.ok) << c.rendered();
  EXPECT_EQ(c.var("P", "g")->global, c.global("g"));
}

TEST(SemaExternals, ConstantnessComesFromTheGlobal) {
  Checked c = check_source(
      "VAR_GLOBAL CONSTANT K : INT := 3; END_VAR\nPROGRAM P\nVAR_EXTERNAL K : INT; END_VAR\nK := 4;\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message, "cannot assign to constant 'K'");
}

TEST(SemaExternals, MissingGlobal) {
  Checked c = check_source("PROGRAM P\nVAR_EXTERNAL nowhere : INT; END_VAR\nnowhere := 1;\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message, "VAR_EXTERNAL 'nowhere' has no matching VAR_GLOBAL");
  EXPECT_EQ(c.single_error().loc.line, 2u);
  EXPECT_EQ(c.single_error().loc.col, 14u);
}

TEST(SemaExternals, TypeMismatch) {
  Checked c = check_sources({{"gvl.st", "VAR_GLOBAL g : DINT; END_VAR\n"},
                             {"p.st", "PROGRAM P\nVAR_EXTERNAL g : INT; END_VAR\ng := 1;\nEND_PROGRAM\n"}});
  EXPECT_EQ(c.single_error().message, "type of VAR_EXTERNAL 'g' does not match its VAR_GLOBAL");
}

TEST(SemaExternals, GlobalWithoutExternalIsNotVisible) {
  Checked c = check_sources({{"gvl.st", "VAR_GLOBAL g : DINT; END_VAR\n"},
                             {"p.st", "FUNCTION_BLOCK FB\ng := 1;\nEND_FUNCTION_BLOCK\n"}});
  EXPECT_EQ(c.single_error().message,
            "undeclared identifier 'g' (a global variable needs a VAR_EXTERNAL declaration)");
}

TEST(SemaExternals, TestsSeeGlobalsDirectly) {
  Checked c = check_source("VAR_GLOBAL g : DINT; END_VAR\nTEST 't'\ng := 2;\nASSERT_EQ(g, 2);\nEND_TEST\n", true);
  EXPECT_TRUE(c.ok) << c.rendered();
}

TEST(SemaExternals, VarGlobalInsideAPouIsRejected) {
  Checked c = check_source("PROGRAM P\nVAR_GLOBAL g : INT; END_VAR\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message,
            "VAR_GLOBAL is only allowed in a CONFIGURATION, a RESOURCE or a global variable list");
}

}  // namespace
}  // namespace stc::test
