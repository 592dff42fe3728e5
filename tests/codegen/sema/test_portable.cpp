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

}  // namespace
}  // namespace stc::test
