// Unit tests of stage 3 on small in-memory sources: implicit conversions, literal ranges, enumerations,
// order-independent name resolution, VAR_EXTERNAL, recursion, the task table and the variable tables.
#include <string>

#include "sema_helpers.hpp"
#include "stage3_sema/types.hpp"

namespace stc::test {
namespace {

// ---------------------------------------------------------------- implicit conversions

struct Conv {
  const char* from;
  const char* to;
};
std::ostream& operator<<(std::ostream& os, const Conv& c) { return os << c.from << "->" << c.to; }

std::string assign_program(const Conv& c) {
  return std::string("PROGRAM P\nVAR a : ") + c.from + "; b : " + c.to + "; END_VAR\nb := a;\nEND_PROGRAM\n";
}

class AllowedConversion : public ::testing::TestWithParam<Conv> {};
class ForbiddenConversion : public ::testing::TestWithParam<Conv> {};

TEST_P(AllowedConversion, InAssignment) {
  Checked c = check_source(assign_program(GetParam()));
  EXPECT_TRUE(c.ok) << c.rendered();
  EXPECT_TRUE(c.errors().empty());
}

TEST_P(AllowedConversion, AsFunctionArgument) {
  const Conv& cv = GetParam();
  Checked c = check_source(std::string("FUNCTION F : BOOL\nVAR_INPUT x : ") + cv.to +
                           "; END_VAR\nF := TRUE;\nEND_FUNCTION\nPROGRAM P\nVAR a : " + cv.from +
                           "; r : BOOL; END_VAR\nr := F(x := a);\nr := F(a);\nEND_PROGRAM\n");
  EXPECT_TRUE(c.ok) << c.rendered();
}

TEST_P(AllowedConversion, TypeModel) {
  TypeTable t;
  const Type* from = t.elementary(GetParam().from);
  const Type* to = t.elementary(GetParam().to);
  ASSERT_NE(from, nullptr);
  ASSERT_NE(to, nullptr);
  EXPECT_TRUE(implicitly_converts(from, to));
  EXPECT_EQ(common_type(from, to), to);
  EXPECT_EQ(common_type(to, from), to);
}

TEST_P(ForbiddenConversion, InAssignment) {
  const Conv& cv = GetParam();
  Checked c = check_source(assign_program(cv));
  EXPECT_FALSE(c.ok);
  const Diagnostic& d = c.single_error();
  EXPECT_EQ(d.message, std::string("implicit conversion from '") + cv.from + "' to '" + cv.to + "' is not allowed");
  EXPECT_EQ(d.loc.line, 3u);
  EXPECT_EQ(d.loc.col, 6u);
}

TEST_P(ForbiddenConversion, AsFunctionArgument) {
  const Conv& cv = GetParam();
  Checked c = check_source(std::string("FUNCTION F : BOOL\nVAR_INPUT x : ") + cv.to +
                           "; END_VAR\nF := TRUE;\nEND_FUNCTION\nPROGRAM P\nVAR a : " + cv.from +
                           "; r : BOOL; END_VAR\nr := F(x := a);\nEND_PROGRAM\n");
  EXPECT_FALSE(c.ok);
  const Diagnostic& d = c.single_error();
  EXPECT_EQ(d.loc.line, 7u);
  EXPECT_EQ(d.loc.col, 13u);
  EXPECT_NE(d.message.find("implicit conversion from '" + std::string(cv.from) + "' to '" + cv.to + "'"),
            std::string::npos)
      << d.message;
}

TEST_P(ForbiddenConversion, TypeModel) {
  TypeTable t;
  EXPECT_FALSE(implicitly_converts(t.elementary(GetParam().from), t.elementary(GetParam().to)));
}

INSTANTIATE_TEST_SUITE_P(Widening, AllowedConversion,
                         ::testing::Values(Conv{"INT", "DINT"}, Conv{"REAL", "LREAL"}, Conv{"USINT", "INT"},
                                           Conv{"INT", "REAL"}, Conv{"SINT", "INT"}, Conv{"SINT", "LINT"},
                                           Conv{"DINT", "LINT"}, Conv{"USINT", "UINT"}, Conv{"UINT", "UDINT"},
                                           Conv{"UDINT", "ULINT"}, Conv{"UINT", "DINT"}, Conv{"UDINT", "LINT"},
                                           Conv{"DINT", "LREAL"}, Conv{"INT", "LREAL"}, Conv{"USINT", "REAL"},
                                           Conv{"BYTE", "WORD"}, Conv{"WORD", "DWORD"}, Conv{"DWORD", "LWORD"}),
                         [](const auto& info) { return std::string(info.param.from) + "_to_" + info.param.to; });

INSTANTIATE_TEST_SUITE_P(Narrowing, ForbiddenConversion,
                         ::testing::Values(Conv{"LREAL", "REAL"}, Conv{"DINT", "INT"}, Conv{"INT", "UINT"},
                                           Conv{"BOOL", "INT"}, Conv{"UINT", "INT"}, Conv{"INT", "SINT"},
                                           Conv{"LINT", "DINT"}, Conv{"DINT", "UDINT"}, Conv{"UDINT", "DINT"},
                                           Conv{"ULINT", "LINT"}, Conv{"DINT", "REAL"}, Conv{"LINT", "LREAL"},
                                           Conv{"REAL", "DINT"}, Conv{"LREAL", "LINT"}, Conv{"INT", "BOOL"},
                                           Conv{"BOOL", "BYTE"}, Conv{"INT", "WORD"}, Conv{"WORD", "INT"},
                                           Conv{"WORD", "BYTE"}, Conv{"TIME", "DINT"}, Conv{"DINT", "TIME"},
                                           Conv{"LREAL", "TIME"}, Conv{"STRING", "INT"}, Conv{"INT", "STRING"}),
                         [](const auto& info) { return std::string(info.param.from) + "_to_" + info.param.to; });

TEST(SemaConversions, MixedArithmeticWidensToTheCommonType) {
  Checked c = check_source(
      "PROGRAM P\nVAR i : INT; d : DINT; r : REAL; l : LREAL; u : USINT; END_VAR\n"
      "d := i + d;\nd := d * i;\nl := r + l;\nl := i * l;\nr := i + r;\ni := u + i;\nEND_PROGRAM\n");
  EXPECT_TRUE(c.ok) << c.rendered();
  // The operation happens in the common type.
  const Stmt* s = c.pou("P")->body[0];
  ASSERT_NE(s->rhs->type, nullptr);
  EXPECT_EQ(s->rhs->type->name, "DINT");
}

TEST(SemaConversions, ResultOfMixedArithmeticIsNotNarrowed) {
  Checked c = check_source("PROGRAM P\nVAR i : INT; d : DINT; END_VAR\ni := i + d;\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message, "implicit conversion from 'DINT' to 'INT' is not allowed");
}

TEST(SemaConversions, IncompatibleOperands) {
  Checked c = check_source("PROGRAM P\nVAR b : BOOL; i : INT; END_VAR\ni := b + i;\nEND_PROGRAM\n");
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.single_error().message, "invalid operands to '+': 'BOOL' and 'INT'");
  EXPECT_EQ(c.single_error().loc.col, 8u);
}

TEST(SemaConversions, ExplicitConversionFunctions) {
  Checked c = check_source(
      "PROGRAM P\nVAR i : INT; d : DINT; r : REAL; l : LREAL; END_VAR\n"
      "i := DINT_TO_INT(d);\nr := LREAL_TO_REAL(l);\ni := TO_INT(l);\nd := TRUNC(l);\nEND_PROGRAM\n");
  EXPECT_TRUE(c.ok) << c.rendered();
}

TEST(SemaConversions, RealLiteralIntoIntegerIsRejected) {
  Checked c = check_source("PROGRAM P\nVAR i : INT; END_VAR\ni := 1.5;\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message, "implicit conversion from 'LREAL' to 'INT' is not allowed");
}

TEST(SemaConversions, IntegerLiteralIntoRealIsFine) {
  Checked c = check_source("PROGRAM P\nVAR r : REAL; l : LREAL; END_VAR\nr := 1;\nl := 2 * r;\nEND_PROGRAM\n");
  EXPECT_TRUE(c.ok) << c.rendered();
}

TEST(SemaConversions, ConditionsMustBeBool) {
  Checked c = check_source(
      "PROGRAM P\nVAR i : INT; END_VAR\nIF i THEN i := 1; END_IF;\nWHILE i DO i := 0; END_WHILE;\nEND_PROGRAM\n");
  EXPECT_EQ(c.error_messages(), (std::vector<std::string>{"condition must be BOOL, found 'INT'",
                                                          "condition must be BOOL, found 'INT'"}));
}

// ---------------------------------------------------------------- literal ranges

struct Lit {
  const char* type;
  const char* literal;
  bool ok;
};
std::ostream& operator<<(std::ostream& os, const Lit& l) { return os << l.type << " := " << l.literal; }

class LiteralRange : public ::testing::TestWithParam<Lit> {};

TEST_P(LiteralRange, Initialiser) {
  const Lit& l = GetParam();
  Checked c = check_source(std::string("PROGRAM P\nVAR v : ") + l.type + " := " + l.literal +
                           "; END_VAR\nv := v;\nEND_PROGRAM\n");
  EXPECT_EQ(c.ok, l.ok) << c.rendered();
  if (!l.ok) {
    const Diagnostic& d = c.single_error();
    EXPECT_NE(d.message.find("out of range for '" + std::string(l.type) + "'"), std::string::npos) << d.message;
    EXPECT_EQ(d.loc.line, 2u);
  }
}

TEST_P(LiteralRange, Assignment) {
  const Lit& l = GetParam();
  Checked c = check_source(std::string("PROGRAM P\nVAR v : ") + l.type + "; END_VAR\nv := " + l.literal +
                           ";\nEND_PROGRAM\n");
  EXPECT_EQ(c.ok, l.ok) << c.rendered();
  if (!l.ok) {
    const Diagnostic& d = c.single_error();
    EXPECT_NE(d.message.find("out of range for '" + std::string(l.type) + "'"), std::string::npos) << d.message;
    EXPECT_EQ(d.loc.line, 3u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Bounds, LiteralRange,
    ::testing::Values(Lit{"SINT", "127", true}, Lit{"SINT", "128", false}, Lit{"SINT", "-128", true},
                      Lit{"SINT", "-129", false}, Lit{"USINT", "255", true}, Lit{"USINT", "256", false},
                      Lit{"USINT", "-1", false}, Lit{"INT", "32767", true}, Lit{"INT", "32768", false},
                      Lit{"INT", "-32768", true}, Lit{"INT", "-32769", false}, Lit{"UINT", "65535", true},
                      Lit{"UINT", "65536", false}, Lit{"DINT", "2147483647", true}, Lit{"DINT", "2147483648", false},
                      Lit{"DINT", "-2147483648", true}, Lit{"UDINT", "4294967295", true},
                      Lit{"UDINT", "4294967296", false}, Lit{"LINT", "9223372036854775807", true},
                      Lit{"LINT", "9223372036854775808", false}, Lit{"LINT", "-9223372036854775808", true},
                      Lit{"ULINT", "18446744073709551615", true}, Lit{"ULINT", "-1", false},
                      Lit{"BYTE", "16#FF", true}, Lit{"BYTE", "16#100", false}, Lit{"WORD", "16#FFFF", true},
                      Lit{"WORD", "65536", false}, Lit{"DWORD", "16#FFFF_FFFF", true},
                      Lit{"LWORD", "16#FFFF_FFFF_FFFF_FFFF", true}, Lit{"SINT", "2#1000_0000", false},
                      Lit{"INT", "16#7FFF", true}, Lit{"INT", "8#100000", false}),
    [](const auto& info) {
      std::string n = std::string(info.param.type) + "_" + info.param.literal;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(SemaLiterals, TypedLiteralOutOfRange) {
  Checked c = check_source("PROGRAM P\nVAR d : DINT; END_VAR\nd := INT#40000;\nEND_PROGRAM\n");
  EXPECT_FALSE(c.ok);
  ASSERT_FALSE(c.errors().empty());
  EXPECT_EQ(c.errors()[0]->message, "integer literal 40000 out of range for 'INT'");
  EXPECT_EQ(c.errors()[0]->loc.line, 3u);
  EXPECT_EQ(c.errors()[0]->loc.col, 6u);
}

TEST(SemaLiterals, TypedLiteralsGiveTheirType) {
  Checked c = check_source(
      "PROGRAM P\nVAR d : DINT; r : LREAL; b : BOOL; END_VAR\nd := INT#5;\nr := REAL#1.5;\nb := BOOL#1;\n"
      "d := SINT#-128;\nEND_PROGRAM\n");
  EXPECT_TRUE(c.ok) << c.rendered();
  EXPECT_EQ(c.pou("P")->body[0]->rhs->type->name, "INT");
  EXPECT_EQ(c.pou("P")->body[1]->rhs->type->name, "REAL");
}

TEST(SemaLiterals, InvalidTypedLiteral) {
  Checked c = check_source("PROGRAM P\nVAR b : BOOL; END_VAR\nb := BOOL#2;\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message, "invalid literal for type 'BOOL'");
}

TEST(SemaLiterals, ConstantExpressionsAreFolded) {
  Checked c = check_source("PROGRAM P\nVAR s : SINT; END_VAR\ns := 100 + 27;\ns := -(100 + 29);\nEND_PROGRAM\n");
  EXPECT_EQ(c.error_messages(), (std::vector<std::string>{"integer literal -129 out of range for 'SINT'"}))
      << c.rendered();
}

TEST(SemaLiterals, SubrangeBounds) {
  Checked c = check_source(
      "TYPE R_Pct : INT (0..100); END_TYPE\nPROGRAM P\nVAR a : R_Pct := 50; b : R_Pct := 101; END_VAR\n"
      "a := -1;\na := b;\nEND_PROGRAM\n");
  EXPECT_EQ(c.error_messages(), (std::vector<std::string>{"value 101 is outside the subrange 0..100",
                                                          "value -1 is outside the subrange 0..100"}))
      << c.rendered();
}

TEST(SemaLiterals, CaseLabelOutOfRangeOfSelector) {
  Checked c = check_source("PROGRAM P\nVAR s : SINT; END_VAR\nCASE s OF 1: s := 0; 200: s := 1; END_CASE;\nEND_PROGRAM\n");
  EXPECT_EQ(c.single_error().message, "integer literal 200 out of range for 'SINT'");
}

TEST(SemaLiterals, ArrayBoundsMustBeConstant) {
  Checked c = check_source("PROGRAM P\nVAR n : INT; a : ARRAY[1..n] OF INT; END_VAR\na[1] := n;\nEND_PROGRAM\n");
  EXPECT_FALSE(c.ok);
  ASSERT_FALSE(c.errors().empty());
  EXPECT_EQ(c.errors()[0]->message, "array bound must be a constant integer expression");
  EXPECT_EQ(c.errors()[0]->loc.col, 27u);
}

TEST(SemaLiterals, ConstantsCanBoundArrays) {
  Checked c = check_source(
      "VAR_GLOBAL CONSTANT N : INT := 4; END_VAR\nPROGRAM P\nVAR CONSTANT M : INT := 2 * 3; END_VAR\n"
      "VAR a : ARRAY[1..M] OF INT; END_VAR\na[M] := 1;\nEND_PROGRAM\n");
  EXPECT_TRUE(c.ok) << c.rendered();
  ASSERT_NE(c.var("P", "a"), nullptr);
  EXPECT_EQ(c.var("P", "a")->type->dims.at(0).hi, 6);
}

TEST(SemaLiterals, ConstantIndexOutOfBounds) {
  Checked c = check_source("PROGRAM P\nVAR a : ARRAY[1..3] OF INT; END_VAR\na[4] := 1;\nEND_PROGRAM\n");
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.single_error().message.find("array index 4 is outside the bounds"), std::string::npos);
}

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

// ---------------------------------------------------------------- the task table

const char* kProgramTypes = R"(PROGRAM P_Main
VAR_INPUT In : INT; END_VAR
VAR_OUTPUT Out : INT; END_VAR
Out := In + 1;
END_PROGRAM
PROGRAM P_Aux
VAR n : INT; END_VAR
n := n + 1;
END_PROGRAM
)";

const char* kConfig = R"(CONFIGURATION Cfg
  VAR_GLOBAL g_in : INT; g_out : INT; g_trig : BOOL; END_VAR
  RESOURCE Res ON PLC
    TASK Fast(INTERVAL := T#1ms, PRIORITY := 1);
    TASK Slow(PRIORITY := 5, INTERVAL := T#100ms);
    TASK Event(SINGLE := g_trig, PRIORITY := 3);
    PROGRAM Main WITH Fast : P_Main(In := g_in, Out => g_out);
    PROGRAM Aux WITH Slow : P_Aux;
    PROGRAM Free : P_Aux;
    PROGRAM OnEvent WITH Event : P_Aux;
  END_RESOURCE
END_CONFIGURATION
)";

TEST(SemaTasks, TaskTableModel) {
  Checked c = check_sources({{"progs.st", kProgramTypes}, {"cfg.st", kConfig}});
  ASSERT_TRUE(c.ok) << c.rendered();
  ASSERT_EQ(c.project().configs.size(), 1u);
  const ConfigModel& m = c.project().configs[0];
  EXPECT_EQ(m.decl->name, "Cfg");
  ASSERT_EQ(m.tasks.size(), 3u);
  EXPECT_EQ(m.tasks[0].name, "Fast");
  EXPECT_EQ(m.tasks[0].interval_ns, 1000000);
  EXPECT_EQ(m.tasks[0].priority, 1);
  EXPECT_EQ(m.tasks[0].single, nullptr);
  EXPECT_EQ(m.tasks[1].name, "Slow");
  EXPECT_EQ(m.tasks[1].interval_ns, 100000000);
  EXPECT_EQ(m.tasks[1].priority, 5);
  EXPECT_EQ(m.tasks[2].name, "Event");
  EXPECT_EQ(m.tasks[2].interval_ns, 0);
  EXPECT_EQ(m.tasks[2].priority, 3);
  ASSERT_NE(m.tasks[2].single, nullptr);
  EXPECT_EQ(m.tasks[2].single, c.global("g_trig"));
}

TEST(SemaTasks, ProgramInstances) {
  Checked c = check_sources({{"progs.st", kProgramTypes}, {"cfg.st", kConfig}});
  ASSERT_TRUE(c.ok) << c.rendered();
  const ConfigModel& m = c.project().configs[0];
  ASSERT_EQ(m.programs.size(), 4u);
  EXPECT_EQ(m.programs[0].decl->name, "Main");
  EXPECT_EQ(m.programs[0].type, c.pou("P_Main"));
  EXPECT_EQ(m.programs[0].task, 0);
  EXPECT_EQ(m.programs[1].type, c.pou("P_Aux"));
  EXPECT_EQ(m.programs[1].task, 1);
  EXPECT_EQ(m.programs[2].task, -1);  // no WITH: the default free-running task
  EXPECT_EQ(m.programs[3].task, 2);
  // Connections: parameter and argument, both directions.
  ASSERT_EQ(m.programs[0].connections.size(), 2u);
  EXPECT_EQ(m.programs[0].connections[0].first->name, "In");
  EXPECT_EQ(m.programs[0].connections[0].second->value->sym, c.global("g_in"));
  EXPECT_EQ(m.programs[0].connections[1].first->name, "Out");
  EXPECT_TRUE(m.programs[0].connections[1].second->is_output);
  EXPECT_EQ(m.programs[0].connections[1].second->value->sym, c.global("g_out"));
  EXPECT_TRUE(m.programs[1].connections.empty());
}

TEST(SemaTasks, TaskErrors) {
  Checked c = check_sources({{"progs.st", kProgramTypes},
                             {"cfg.st", R"(CONFIGURATION Cfg
  VAR_GLOBAL n : INT; END_VAR
  TASK NoPrio(INTERVAL := T#1ms);
  TASK NoTrigger(PRIORITY := 1);
  TASK BadInterval(INTERVAL := 5, PRIORITY := 1);
  TASK Negative(INTERVAL := T#-1s, PRIORITY := 1);
  TASK BadSingle(SINGLE := n, PRIORITY := 1);
  TASK NoPrio(INTERVAL := T#2ms, PRIORITY := 2);
  PROGRAM A WITH Missing : P_Aux;
  PROGRAM B : P_Nope;
  PROGRAM A : P_Aux;
END_CONFIGURATION
)"}});
  EXPECT_FALSE(c.ok);
  std::vector<std::pair<uint32_t, std::string>> got;
  for (const Diagnostic* d : c.errors()) got.push_back({d->loc.line, d->message});
  std::vector<std::pair<uint32_t, std::string>> want = {
      {3, "TASK 'NoPrio' needs a PRIORITY"},
      {4, "TASK 'NoTrigger' needs an INTERVAL or a SINGLE trigger"},
      {5, "INTERVAL must be a TIME literal"},
      {6, "INTERVAL must be positive"},
      {7, "SINGLE must be a BOOL variable"},
      {8, "duplicate declaration of 'NoPrio'"},
      {9, "unknown task 'Missing'"},
      {10, "unknown program type 'P_Nope'"},
      {11, "duplicate declaration of 'A'"},
  };
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want) << c.rendered();
}

TEST(SemaTasks, ProgramsCannotBeInstantiatedInPous) {
  Checked c = check_sources({{"progs.st", kProgramTypes},
                             {"fb.st", "FUNCTION_BLOCK FB\nVAR p : P_Aux; END_VAR\nEND_FUNCTION_BLOCK\n"}});
  EXPECT_EQ(c.single_error().message, "a program cannot be instantiated inside a POU");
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

// ---------------------------------------------------------------- other checks through the whole front end

TEST(SemaChecks, AssignmentTargets) {
  Checked c = check_source(
      "FUNCTION_BLOCK FB\nVAR_INPUT i : INT; END_VAR\nVAR_OUTPUT o : INT; END_VAR\nEND_FUNCTION_BLOCK\n"
      "PROGRAM P\nVAR fb : FB; CONSTANT_LIKE : INT; END_VAR\nVAR CONSTANT k : INT := 1; END_VAR\n"
      "k := 2;\nfb.o := 1;\nCONSTANT_LIKE := fb.o + k;\nEND_PROGRAM\n");
  EXPECT_EQ(c.error_messages().size(), 2u) << c.rendered();
  EXPECT_TRUE(c.has_error("cannot assign to constant 'k'")) << c.rendered();
}

TEST(SemaChecks, ExitAndContinueOutsideLoops) {
  Checked c = check_source("PROGRAM P\nEXIT;\nCONTINUE;\nWHILE TRUE DO EXIT; END_WHILE;\nEND_PROGRAM\n");
  EXPECT_EQ(c.error_messages(), (std::vector<std::string>{"EXIT outside a loop", "CONTINUE outside a loop"}));
}

TEST(SemaChecks, ForLoopRules) {
  Checked c = check_source(
      "PROGRAM P\nVAR i : INT; r : LREAL; END_VAR\nFOR r := 1 TO 2 DO END_FOR;\nFOR i := 1 TO 5 BY 0 DO END_FOR;\n"
      "FOR i := 1 TO 5 DO i := 2; END_FOR;\nEND_PROGRAM\n");
  EXPECT_EQ(c.error_messages(),
            (std::vector<std::string>{"FOR loop variable must be an integer variable", "FOR loop step must not be zero",
                                      "control variable 'i' must not be assigned inside its FOR loop"}))
      << c.rendered();
}

TEST(SemaChecks, FunctionBlockCallRules) {
  Checked c = check_source(
      "FUNCTION_BLOCK FB\nVAR_INPUT i : INT; END_VAR\nVAR_OUTPUT o : INT; END_VAR\nVAR_IN_OUT io : INT; END_VAR\n"
      "o := i + io;\nEND_FUNCTION_BLOCK\n"
      "PROGRAM P\nVAR fb : FB; x : INT; END_VAR\nfb(i := 1, io := x, o => x);\nfb(i := 1, o := x, io := x);\n"
      "fb(i := 1);\nfb(i := 1, io := 3);\nEND_PROGRAM\n");
  EXPECT_EQ(c.error_messages(), (std::vector<std::string>{"output 'o' must be bound with '=>'",
                                                          "missing argument for VAR_IN_OUT 'io'",
                                                          "argument for VAR_IN_OUT 'io' must be a variable"}))
      << c.rendered();
}

TEST(SemaChecks, AnalysisContinuesAfterSyntaxErrors) {
  // One run reports the syntax error and the semantic error of another POU.
  Checked c = check_source(
      "PROGRAM A\nx := ;\nEND_PROGRAM\nPROGRAM B\nVAR i : INT; END_VAR\ni := undefined_thing;\nEND_PROGRAM\n");
  std::vector<uint32_t> lines;
  for (const Diagnostic* d : c.errors()) lines.push_back(d->loc.line);
  EXPECT_EQ(lines, (std::vector<uint32_t>{2, 6})) << c.rendered();
}

TEST(SemaChecks, StandardFunctionBlocksAreKnown) {
  Checked c = check_source(
      "PROGRAM P\nVAR t : TON; r : R_TRIG; c : CTU; q : BOOL; e : TIME; END_VAR\n"
      "t(IN := TRUE, PT := T#1s, Q => q, ET => e);\nr(CLK := q);\nc(CU := r.Q, R := FALSE, PV := 3);\nEND_PROGRAM\n");
  EXPECT_TRUE(c.ok) << c.rendered();
}

TEST(SemaChecks, DeepParenthesesAreReportedNotFatal) {
  Checked c = check_source("PROGRAM P\nVAR x : INT; END_VAR\nx := " + std::string(100000, '(') + "1" +
                           std::string(100000, ')') + ";\nEND_PROGRAM\n");
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(c.has_error("nesting too deep")) << c.rendered().substr(0, 1000);
}

TEST(SemaChecks, NestingJustBelowTheLimitIsChecked) {
  Checked c = check_source("PROGRAM P\nVAR x : INT; END_VAR\nx := " + std::string(100, '(') + "1 + x" +
                           std::string(100, ')') + ";\nEND_PROGRAM\n");
  EXPECT_TRUE(c.ok) << c.rendered().substr(0, 1000);
}

}  // namespace
}  // namespace stc::test
