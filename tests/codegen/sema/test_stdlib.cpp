// Unit tests of stage 3, the standard library's signatures (stdlib.cpp): standard functions, type
// conversions, the assertions of `stc test` and the prelude of standard function blocks.
#include <string>
#include <vector>

#include "sema_helpers.hpp"
#include "stage3_sema/types.hpp"

namespace stc::test {
namespace {

// A program with variables `a : INT; r : LREAL; s : STRING; x : <target>` and the statement `x := <expr>;`.
Checked assign(const std::string& target, const std::string& expr) {
  return check_source("PROGRAM P\nVAR a : INT; r : LREAL; s : STRING; x : " + target + "; END_VAR\nx := " + expr +
                      ";\nEND_PROGRAM\n");
}

TEST(SemaStdlib, NumericFunctionsTakeTheirArgumentsType) {
  EXPECT_TRUE(assign("LREAL", "SQRT(r)").ok);
  EXPECT_TRUE(assign("LREAL", "SQRT(2.0)").ok);  // an untyped literal becomes LREAL
  EXPECT_TRUE(assign("INT", "ABS(a)").ok);
  Checked c = assign("INT", "SQRT(a)");
  EXPECT_EQ(c.single_error().message, "argument of 'SQRT' must be REAL or LREAL, found 'INT'");
}

TEST(SemaStdlib, ArityOfFixedArityFunctions) {
  EXPECT_EQ(assign("INT", "LIMIT(0, a)").single_error().message, "missing argument in call to 'LIMIT'");
  EXPECT_EQ(assign("INT", "SEL(TRUE, a, a, a)").single_error().message, "too many arguments in call to 'SEL'");
  EXPECT_TRUE(assign("INT", "MAX(a, 1, 2, 3, 4)").ok);  // extensible
}

TEST(SemaStdlib, SelectionFunctionsGiveTheCommonType) {
  Checked c = assign("LREAL", "MAX(a, r)");
  EXPECT_TRUE(c.ok) << c.rendered();
  EXPECT_EQ(assign("INT", "MAX(a, r)").single_error().message,
            "implicit conversion from 'LREAL' to 'INT' is not allowed");
  EXPECT_EQ(assign("INT", "MUX(r, a, a)").single_error().message, "argument of 'MUX' must be an integer, found 'LREAL'");
}

TEST(SemaStdlib, StringFunctions) {
  EXPECT_TRUE(assign("INT", "LEN(s)").ok);
  EXPECT_TRUE(assign("STRING", "CONCAT(s, 'x', LEFT(s, 2))").ok);
  EXPECT_EQ(assign("INT", "LEN(a)").single_error().message, "argument of 'LEN' must be a STRING or WSTRING, found 'INT'");
  EXPECT_EQ(assign("STRING", "MID(s, 1.5, 1)").single_error().message,
            "argument of 'MID' must be an integer, found 'LREAL'");
}

TEST(SemaStdlib, ConversionFunctions) {
  EXPECT_TRUE(assign("LREAL", "INT_TO_LREAL(a)").ok);
  EXPECT_TRUE(assign("INT", "TO_INT(r)").ok);
  EXPECT_TRUE(assign("DINT", "TRUNC(r)").ok);
  EXPECT_EQ(assign("INT", "LREAL_TO_INT(s)").single_error().message,
            "implicit conversion from 'STRING' to 'LREAL' is not allowed");
  EXPECT_EQ(assign("DINT", "INT_TO_DINT(a, a)").single_error().message, "too many arguments in call to 'INT_TO_DINT'");
  // not a conversion: an unknown type name after _TO_
  EXPECT_EQ(assign("INT", "INT_TO_FOO(a)").single_error().message, "undeclared identifier 'INT_TO_FOO'");
}

TEST(SemaStdlib, AssertionsExistOnlyInTests) {
  EXPECT_EQ(assign("INT", "a; ASSERT_TRUE(TRUE)").single_error().message, "undeclared identifier 'ASSERT_TRUE'");
  Checked t = check_source("TEST 't'\nVAR a : INT; END_VAR\nASSERT_EQ(a, 0);\nASSERT_NEAR(1.0, 1.0, 0.1);\nEND_TEST\n", true);
  EXPECT_TRUE(t.ok) << t.rendered();
}

TEST(SemaStdlib, PreludeDeclaresTheStandardFunctionBlocks) {
  Checked c = check_source(
      "PROGRAM P\nVAR t : TOF; p : TP; f : F_TRIG; s : SR; r : RS; d : CTD; ud : CTUD; q : BOOL; END_VAR\n"
      "t(IN := q, PT := T#1s);\np(IN := q, PT := T#1s);\nf(CLK := q);\ns(S1 := q, R := q);\nr(S := q, R1 := q);\n"
      "d(CD := q, LD := q, PV := 3);\nud(CU := q, CD := q, R := q, LD := q, PV := 3);\nq := ud.QU OR d.Q OR t.Q;\n"
      "END_PROGRAM\n");
  EXPECT_TRUE(c.ok) << c.rendered();
  EXPECT_EQ(assign("BOOL", "FALSE; t(IN := TRUE)").errors().size(), 1u);  // 't' is no TON here
}

}  // namespace
}  // namespace stc::test
