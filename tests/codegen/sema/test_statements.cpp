// Unit tests of stage 3, statements (statements.cpp) and checks through the whole front end.
#include <string>
#include <vector>

#include "sema_helpers.hpp"
#include "stage3_sema/types.hpp"

namespace stc::test {
namespace {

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

TEST(SemaChecks, NoUnusedVariableWarningsAfterASyntaxError) {
  // The variable is used in the statement after the one that did not parse (issue 14).
  Checked c = check_source("PROGRAM P\nVAR used_later : INT; x : INT; END_VAR\nx := ;\nx := used_later;\nEND_PROGRAM\n");
  EXPECT_EQ(c.errors().size(), 1u) << c.rendered();
  EXPECT_TRUE(c.of(Severity::Warning).empty()) << c.rendered();
  Checked ok = check_source("PROGRAM P\nVAR unused : INT; END_VAR\nEND_PROGRAM\n");
  EXPECT_EQ(ok.of(Severity::Warning).size(), 1u) << ok.rendered();  // without the error it is reported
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
