// Unit tests of stage 3, expressions (expressions.cpp): implicit conversions, literal ranges and
// constant folding.
#include <string>
#include <vector>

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

}  // namespace
}  // namespace stc::test
