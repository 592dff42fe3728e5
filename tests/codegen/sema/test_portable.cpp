// Unit tests of the `--portable` pass (stage3_sema/portable.cpp): the full message with its portable
// spelling, warnings vs errors, and what is not checked (TEST blocks, the prelude, a project with errors).
// Each check's bad and good example is in tests/st/portable/.
#include <string>
#include <vector>

#include "sema_helpers.hpp"

namespace stc::test {
namespace {

Checked portable(const std::string& text, bool as_error = false, bool tests = false) {
  FrontEndOptions o;
  o.portable = true;
  o.portable_error = as_error;
  o.warn_unused = false;
  return check_sources({{"test.st", text}}, tests, o);
}

std::vector<std::string> warnings(const Checked& c) {
  std::vector<std::string> out;
  for (const Diagnostic* d : c.of(Severity::Warning)) out.push_back(d->message);
  return out;
}

const char* kTypedEnum =
    "TYPE E_Mode : (Idle, Run); END_TYPE\nPROGRAM P\nVAR e : E_Mode; END_VAR\ne := E_Mode#Run;\nEND_PROGRAM\n";

TEST(SemaPortable, FindingNamesTheConstructThePeerAndThePortableSpelling) {
  Checked c = portable(kTypedEnum);
  EXPECT_TRUE(c.ok);
  EXPECT_EQ(warnings(c), (std::vector<std::string>{
                             "typed enumeration literal 'E_Mode#Run' (STruC++ does not lex it); portable: the bare "
                             "value 'Run' [portable:typed-enum-literal]"}));
  ASSERT_EQ(c.of(Severity::Warning).size(), 1u);
  EXPECT_EQ(c.of(Severity::Warning)[0]->loc.line, 4u);
  EXPECT_EQ(c.of(Severity::Warning)[0]->loc.col, 6u);
}

TEST(SemaPortable, AsErrorFailsTheCheck) {
  Checked c = portable(kTypedEnum, true);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.error_messages().size(), 1u);
  EXPECT_TRUE(c.of(Severity::Warning).empty());
}

TEST(SemaPortable, OffByDefault) {
  Checked c = check_source(kTypedEnum);
  EXPECT_TRUE(c.ok);
  EXPECT_TRUE(c.of(Severity::Warning).empty()) << c.rendered();
}

TEST(SemaPortable, TestBlocksAndThePreludeAreNotChecked) {
  // TEST blocks are stc's own; the prelude declares CTU and TON, names that are standard by definition.
  Checked c = portable(std::string(kTypedEnum) + "TEST 't'\nVAR e : E_Mode; i : INT; END_VAR\ne := E_Mode#Idle;\n"
                                                 "FOR i := 1 TO 2 DO CONTINUE; END_FOR;\nEND_TEST\n",
                       false, true);
  EXPECT_EQ(c.of(Severity::Warning).size(), 1u) << c.rendered();
}

TEST(SemaPortable, NotRunOnAProjectWithErrors) {
  Checked c = portable("PROGRAM P\nVAR Move : INT; END_VAR\nMove := undefined;\nEND_PROGRAM\n");
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(c.of(Severity::Warning).empty()) << c.rendered();
}

TEST(SemaPortable, StandardNamesInAnyCaseWithATypedSuggestion) {
  Checked c = portable(
      "FUNCTION_BLOCK FB_X\nVAR mOvE : TON; Limit : LREAL; Int_To_Real : BOOL; END_VAR\nLimit := 1.0;\n"
      "mOvE(IN := Int_To_Real, PT := T#1s);\nEND_FUNCTION_BLOCK\n");
  std::vector<std::string> w = warnings(c);
  ASSERT_EQ(w.size(), 3u) << c.rendered();
  EXPECT_NE(w[0].find("'mOvE' is spelled like the standard or library function/function block MOVE"), std::string::npos);
  EXPECT_NE(w[0].find("portable: another name, e.g. 'fbMOvE'"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("e.g. 'fLimit'"), std::string::npos) << w[1];
  EXPECT_NE(w[2].find("INT_TO_REAL"), std::string::npos) << w[2];
}

TEST(SemaPortable, ConstantCaseLabelGivesItsValue) {
  Checked c = portable(
      "PROGRAM P\nVAR CONSTANT K : INT := 4; END_VAR\nVAR n : INT; END_VAR\nCASE n OF K: n := 1; END_CASE;\nEND_PROGRAM\n");
  std::vector<std::string> w = warnings(c);
  ASSERT_EQ(w.size(), 1u) << c.rendered();
  EXPECT_NE(w[0].find("portable: the literal 4"), std::string::npos) << w[0];
}

TEST(SemaPortable, ExplicitConversionsAndSameTypesAreQuiet) {
  Checked c = portable(
      "PROGRAM P\nVAR i : INT; d : DINT; r : LREAL; s : STRING[10]; t : STRING; END_VAR\n"
      "d := INT_TO_DINT(i) + 1;\nr := LREAL#2.0 * DINT_TO_LREAL(d);\nt := s;\ni := i * 2;\nr := EXPT(r, 2);\n"
      "END_PROGRAM\n");
  EXPECT_TRUE(warnings(c).empty()) << c.rendered();
}

TEST(SemaPortable, TypeOrderIsTheFileOrderWithTypesOnlyFilesFirst) {
  // A file of data types only may come anywhere on the command line (single-file tools put such files
  // first); a type declared in a file with POUs must come before the files that use it.
  FrontEndOptions o;
  o.portable = true;
  o.warn_unused = false;
  const char* user = "FUNCTION_BLOCK FB_A\nVAR_OUTPUT s : ST_S; END_VAR\ns.v := 1.0;\nEND_FUNCTION_BLOCK\n";
  const char* types = "TYPE ST_S : STRUCT v : LREAL; END_STRUCT; END_TYPE\n";
  std::string types_and_pou = std::string(types) + "FUNCTION_BLOCK FB_B\nVAR_OUTPUT s : ST_S; END_VAR\nEND_FUNCTION_BLOCK\n";
  Checked ok = check_sources({{"a.st", user}, {"types.st", types}}, false, o);
  EXPECT_TRUE(warnings(ok).empty()) << ok.rendered();
  Checked late = check_sources({{"a.st", user}, {"b.st", types_and_pou}}, false, o);
  ASSERT_EQ(warnings(late).size(), 1u) << late.rendered();
  EXPECT_NE(warnings(late)[0].find("type 'ST_S' is used before its declaration (in a later file)"), std::string::npos);
  EXPECT_EQ(late.of(Severity::Warning)[0]->loc.line, 2u);
  Checked first = check_sources({{"b.st", types_and_pou}, {"a.st", user}}, false, o);
  EXPECT_TRUE(warnings(first).empty()) << first.rendered();
}

TEST(SemaPortable, NotOfAChainIsReportedOnlyWhenEveryOperandIsACppBool) {
  // Verified with STruC++ 0.6.1 + g++: NOT (a AND b) and NOT (a AND (x < 1.0)) compile, NOT of an
  // AND/OR/XOR of comparisons (or of NOTs) calls NOT(int).
  auto finds = [](const std::string& e) {
    Checked c = portable("FUNCTION_BLOCK FB_A\nVAR_INPUT a : BOOL; b : BOOL; x : LREAL; END_VAR\nVAR_OUTPUT y : BOOL; "
                         "END_VAR\ny := " + e + ";\nEND_FUNCTION_BLOCK\n");
    EXPECT_TRUE(c.ok) << c.rendered();
    return warnings(c).size();
  };
  EXPECT_EQ(finds("NOT (a AND b)"), 0u);
  EXPECT_EQ(finds("NOT (a AND (x < 1.0))"), 0u);
  EXPECT_EQ(finds("NOT (x > 0.0)"), 0u);
  EXPECT_EQ(finds("NOT ((x > 0.0) AND (x < 1.0))"), 1u);
  EXPECT_EQ(finds("NOT ((x > 0.0) XOR (x < 1.0))"), 1u);
  EXPECT_EQ(finds("NOT (NOT a AND NOT b)"), 1u);
  EXPECT_EQ(finds("NOT ((a = b) AND (b = a) AND (x < 1.0))"), 1u);
}

}  // namespace
}  // namespace stc::test
