// Unit tests of the printer's comment placement (`stc --fmt`): each placement rule of printer.cpp on a
// small source, with the exact expected text. Every case is also checked to be a fixed point, to parse
// to the same tree, and to pass the comment check that the repository round trip uses.
#include <string>

#include "ast_dump.hpp"
#include "comment_check.hpp"

namespace stc::test {
namespace {

std::string fmt(const std::string& text) {
  auto p = parse_text(text, true, "t.st", true);
  EXPECT_EQ(p->diags.error_count(), 0) << p->all_messages();
  return print_unit(*p->cu);
}

// fmt(text), after checking that it is stable, keeps the tree and keeps every comment in place.
std::string fmt_checked(const std::string& text) {
  std::string once = fmt(text);
  EXPECT_EQ(fmt(once), once) << "not a fixed point:\n" << once;
  auto a = parse_text(text, true), b = parse_text(once, true);
  EXPECT_EQ(dump_unit(*a->cu), dump_unit(*b->cu));
  EXPECT_EQ(check_comments_kept(text, once), "") << once;
  return once;
}

TEST(FmtComments, LeadingCommentsKeepTheirOwnLineAndIndentation) {
  EXPECT_EQ(fmt_checked("PROGRAM P\nVAR x : INT; END_VAR\n(* first *)\n  x := 1;\n      (* second *)\nx := 2;\n"
                        "END_PROGRAM\n"),
            "PROGRAM P\nVAR\n    x : INT;\nEND_VAR\n    (* first *)\n    x := 1;\n    (* second *)\n    x := 2;\n"
            "END_PROGRAM\n\n");
}

TEST(FmtComments, TrailingCommentsStayOnTheLineOfTheirCode) {
  EXPECT_EQ(fmt_checked("PROGRAM P (* the program *)\nIF a THEN (* when a *)\nx := 1; // one\nEND_IF; (* done *)\n"
                        "END_PROGRAM (* end *)\n"),
            "PROGRAM P  (* the program *)\n    IF a THEN  (* when a *)\n        x := 1;  // one\n"
            "    END_IF;  (* done *)\nEND_PROGRAM  (* end *)\n\n");
}

TEST(FmtComments, UnitCommentsOfVariablesStayOnTheirLineAligned) {
  // st_lib convention: every input/output has a trailing unit comment; multi-name lines split.
  EXPECT_EQ(fmt_checked("FUNCTION_BLOCK FB\nVAR_INPUT\n  Speed : LREAL; (* m/s *)\n  Go : BOOL;   (* - *)\n"
                        "  Limit : LREAL := 1.0;\nEND_VAR\nVAR_OUTPUT a, b : INT; (* counts *)\nEND_VAR\n"
                        "END_FUNCTION_BLOCK\n"),
            "FUNCTION_BLOCK FB\nVAR_INPUT\n    Speed : LREAL;  (* m/s *)\n    Go : BOOL;      (* - *)\n"
            "    Limit : LREAL := 1.0;\nEND_VAR\nVAR_OUTPUT\n    a : INT;\n    b : INT;  (* counts *)\nEND_VAR\n"
            "END_FUNCTION_BLOCK\n\n");
}

TEST(FmtComments, HeaderCommentsAndCommentsBetweenPous) {
  EXPECT_EQ(fmt_checked("(* file header *)\n\n(* header of F *)\nFUNCTION F : INT\nF := 1;\nEND_FUNCTION\n"
                        "(* between *)\n\n(* header of P *)\nPROGRAM P\nEND_PROGRAM\n(* end of file *)\n"),
            "(* file header *)\n\n(* header of F *)\nFUNCTION F : INT\n    F := 1;\nEND_FUNCTION\n\n"
            "(* between *)\n\n(* header of P *)\nPROGRAM P\nEND_PROGRAM\n\n(* end of file *)\n");
}

TEST(FmtComments, CommentsAtTheEndOfABlockStayInsideIt) {
  EXPECT_EQ(fmt_checked("FUNCTION_BLOCK FB\nVAR x : INT;\n(* end of vars *)\nEND_VAR\nIF a THEN x := 1;\n"
                        "(* end of then *)\nELSE x := 2;\n(* end of else *)\nEND_IF;\nREPEAT x := 3;\n(* r *)\n"
                        "UNTIL a END_REPEAT;\n(* end of body *)\nEND_FUNCTION_BLOCK\n"),
            "FUNCTION_BLOCK FB\nVAR\n    x : INT;\n    (* end of vars *)\nEND_VAR\n    IF a THEN\n        x := 1;\n"
            "        (* end of then *)\n    ELSE\n        x := 2;\n        (* end of else *)\n    END_IF;\n"
            "    REPEAT\n        x := 3;\n        (* r *)\n    UNTIL a\n    END_REPEAT;\n    (* end of body *)\n"
            "END_FUNCTION_BLOCK\n\n");
}

TEST(FmtComments, CaseBranchesAndLoops) {
  EXPECT_EQ(fmt_checked("PROGRAM P\nCASE m OF\n(* idle *)\n0: x := 0; (* stop *)\n1, 2: (* run *)\n x := 1;\n"
                        "ELSE (* other *)\n x := 2;\n(* last *)\nEND_CASE;\nFOR i := 1 TO 3 DO (* each *)\n"
                        "  x := i;\nEND_FOR;\nEND_PROGRAM\n"),
            "PROGRAM P\n    CASE m OF\n        (* idle *)\n        0:\n            x := 0;  (* stop *)\n"
            "        1, 2:  (* run *)\n            x := 1;\n    ELSE  (* other *)\n        x := 2;\n"
            "        (* last *)\n    END_CASE;\n    FOR i := 1 TO 3 DO  (* each *)\n        x := i;\n    END_FOR;\n"
            "END_PROGRAM\n\n");
}

TEST(FmtComments, ACommentInsideAnExpressionGoesAfterItsStatement) {
  EXPECT_EQ(fmt_checked("PROGRAM P\nx := a + (* inside *) b;\ny := f(a, (* first *)\n       b,\n"
                        "       (* own line inside *)\n       c);\nz := 1;\nEND_PROGRAM\n"),
            "PROGRAM P\n    x := a + b;  (* inside *)\n    y := f(a, b, c);  (* first *)  (* own line inside *)\n"
            "    z := 1;\nEND_PROGRAM\n\n");
}

TEST(FmtComments, NothingFollowsALineCommentOnItsLine) {
  // The second comment cannot go after `// a`, so it takes the next line.
  EXPECT_EQ(fmt_checked("PROGRAM P\nIF x AND // a\n y (* b *) THEN\nz := 1;\nEND_IF;\nEND_PROGRAM\n"),
            "PROGRAM P\n    IF x AND y THEN  // a\n        (* b *)\n        z := 1;\n    END_IF;\nEND_PROGRAM\n\n");
}

TEST(FmtComments, TypesEnumsAndStructs) {
  EXPECT_EQ(fmt_checked("(* types *)\nTYPE\n(* mode *)\nE_Mode : (Idle, (* waits *)\n  Run (* runs *)\n);\n"
                        "T_A : INT; (* alias *)\nST_P : STRUCT\n  x : LREAL; (* m *)\n  (* last *)\nEND_STRUCT;\n"
                        "(* end of types *)\nEND_TYPE\n"),
            "(* types *)\nTYPE\n    (* mode *)\n    E_Mode : (\n        Idle,  (* waits *)\n        Run  (* runs *)\n"
            "    );\n    T_A : INT;  (* alias *)\n    ST_P :\n        STRUCT\n            x : LREAL;  (* m *)\n"
            "            (* last *)\n        END_STRUCT;\n    (* end of types *)\nEND_TYPE\n\n");
  // Without comments inside, an enumeration stays on one line, and a TYPE block keeps its declarations.
  EXPECT_EQ(fmt_checked("TYPE E : (A, B); T : INT; END_TYPE\n"), "TYPE\n    E : (A, B);\n    T : INT;\nEND_TYPE\n\n");
}

TEST(FmtComments, NestedCommentsPragmasAndMultiLineCommentsAreVerbatim) {
  EXPECT_EQ(fmt_checked("PROGRAM P\n(* outer (* nested *) still *)\n{ pragma }\n/* c\n   style */ x := 1;\n"
                        "END_PROGRAM\n"),
            "PROGRAM P\n    (* outer (* nested *) still *)\n    { pragma }\n    /* c\n   style */\n    x := 1;\n"
            "END_PROGRAM\n\n");
}

TEST(FmtComments, CommentsOnOneLineStayTogetherAndBlankLinesAroundCommentsStay) {
  EXPECT_EQ(fmt_checked("PROGRAM P\nx := 1;\n\n(* a *) (* b *)\n\ny := 2;\nEND_PROGRAM\n"),
            "PROGRAM P\n    x := 1;\n\n    (* a *) (* b *)\n\n    y := 2;\nEND_PROGRAM\n\n");
}

TEST(FmtComments, ConfigurationsAndTests) {
  EXPECT_EQ(fmt_checked("CONFIGURATION C (* cfg *)\nRESOURCE R ON CPU\n(* fast *)\nTASK T(INTERVAL := T#1ms);\n"
                        "PROGRAM I WITH T : P; (* main *)\n(* end *)\nEND_RESOURCE\nEND_CONFIGURATION\n"
                        "TEST 't' (* a test *)\nASSERT_TRUE(TRUE);\n(* done *)\nEND_TEST\n"),
            "CONFIGURATION C  (* cfg *)\n    RESOURCE R ON CPU\n        (* fast *)\n        TASK T(INTERVAL := T#1ms);\n"
            "        PROGRAM I WITH T : P;  (* main *)\n        (* end *)\n    END_RESOURCE\nEND_CONFIGURATION\n\n"
            "TEST 't'  (* a test *)\n    ASSERT_TRUE(TRUE);\n    (* done *)\nEND_TEST\n\n");
}

TEST(FmtComments, WithoutKeepCommentsNothingIsCollected) {
  auto p = parse_text("PROGRAM P (* c *)\nEND_PROGRAM\n", false, "t.st", false);
  EXPECT_TRUE(p->cu->comments.empty());
  EXPECT_EQ(print_unit(*p->cu), "PROGRAM P\nEND_PROGRAM\n\n");
}

// The check of the repository round trip must be able to fail.
TEST(FmtComments, TheCommentCheckDetectsLostAndMovedComments) {
  const std::string src = "PROGRAM P\nVAR\n  a : INT; (* m *)\n  b : REAL;\nEND_VAR\n(* lead *)\nx := 1;\nEND_PROGRAM\n";
  EXPECT_EQ(check_comments_kept(src, src), "");
  // lost
  EXPECT_NE(check_comments_kept(src, "PROGRAM P\nVAR\n  a : INT;\n  b : REAL;\nEND_VAR\n(* lead *)\nx := 1;\nEND_PROGRAM\n"),
            "");
  // the unit comment moved to the other variable
  EXPECT_NE(check_comments_kept(src, "PROGRAM P\nVAR\n  a : INT;\n  b : REAL; (* m *)\nEND_VAR\n(* lead *)\nx := 1;\n"
                                     "END_PROGRAM\n"),
            "");
  // the leading comment moved before END_VAR
  EXPECT_NE(check_comments_kept(src, "PROGRAM P\nVAR\n  a : INT; (* m *)\n  b : REAL;\n(* lead *)\nEND_VAR\nx := 1;\n"
                                     "END_PROGRAM\n"),
            "");
  // reordered
  EXPECT_NE(check_comments_kept("(* 1 *)\n(* 2 *)\nPROGRAM P\nEND_PROGRAM\n", "(* 2 *)\n(* 1 *)\nPROGRAM P\nEND_PROGRAM\n"),
            "");
}

}  // namespace
}  // namespace stc::test
