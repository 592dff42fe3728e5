// Unit tests of stage 1: tokens, literal values, comments and pragmas, positions and lexical errors.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "stage1_lexer/lexer.hpp"

namespace stc {
namespace {

// A lexed source with its diagnostics. Diagnostics refer to the SourceManager, so the whole thing
// lives on the heap and is never moved.
struct Lexed {
  SourceManager sm;
  Diagnostics diags{sm};
  std::vector<Token> toks;

  // Tokens without the trailing End.
  std::size_t count() const { return toks.size() - 1; }
  const Token& operator[](std::size_t i) const { return toks.at(i); }
  std::vector<std::string> errors() const { return messages(Severity::Error); }
  std::vector<std::string> warnings() const { return messages(Severity::Warning); }
  std::vector<std::string> messages(Severity s) const {
    std::vector<std::string> out;
    for (const Diagnostic& d : diags.all())
      if (d.severity == s) out.push_back(d.message);
    return out;
  }
  const Diagnostic& first_error() const {
    for (const Diagnostic& d : diags.all())
      if (d.severity == Severity::Error) return d;
    ADD_FAILURE() << "no error reported";
    static const Diagnostic none{Severity::Error, {}, ""};
    return none;
  }
};

std::unique_ptr<Lexed> lex_text(const std::string& text, const std::string& path = "test.st") {
  auto l = std::make_unique<Lexed>();
  uint32_t id = l->sm.add(path, text);
  l->toks = lex(l->sm, id, l->diags);
  return l;
}

std::vector<Tok> kinds(const Lexed& l) {
  std::vector<Tok> out;
  for (const Token& t : l.toks) out.push_back(t.kind);
  return out;
}

__int128 signed_value(const Token& t) { return static_cast<__int128>(t.ivalue); }

// A single token of the given kind (and nothing else, no diagnostics).
const Token& only(const Lexed& l, Tok kind) {
  EXPECT_EQ(l.diags.all().size(), 0u) << (l.diags.all().empty() ? "" : l.diags.all()[0].message);
  EXPECT_EQ(l.count(), 1u);
  EXPECT_EQ(l[0].kind, kind) << tok_name(l[0].kind);
  return l[0];
}

// ---------------------------------------------------------------- structure of the token stream

TEST(Lexer, EmptyInputIsJustEnd) {
  auto l = lex_text("");
  ASSERT_EQ(l->toks.size(), 1u);
  EXPECT_EQ(l->toks[0].kind, Tok::End);
  EXPECT_TRUE(l->diags.all().empty());
}

TEST(Lexer, WhitespaceOnlyIsJustEnd) {
  auto l = lex_text(" \t\r\n\f\v \n");
  ASSERT_EQ(l->toks.size(), 1u);
  EXPECT_EQ(l->toks[0].kind, Tok::End);
}

TEST(Lexer, EndTokenIsAlwaysLast) {
  for (const char* src : {"x", "x := 1;", "(* c *)", "'unterminated", "@", "16#"}) {
    auto l = lex_text(src);
    ASSERT_FALSE(l->toks.empty()) << src;
    EXPECT_EQ(l->toks.back().kind, Tok::End) << src;
    for (std::size_t i = 0; i + 1 < l->toks.size(); ++i) EXPECT_NE(l->toks[i].kind, Tok::End) << src;
  }
}

// ---------------------------------------------------------------- keywords and identifiers

TEST(Lexer, KeywordsAreCaseInsensitiveAndNormalisedToUpperCase) {
  auto l = lex_text("if If iF IF end_if End_If function_block VAR_input Mod and TRUE false");
  ASSERT_TRUE(l->diags.all().empty());
  const char* expected[] = {"IF", "IF", "IF", "IF", "END_IF", "END_IF", "FUNCTION_BLOCK", "VAR_INPUT",
                            "MOD", "AND", "TRUE", "FALSE"};
  ASSERT_EQ(l->count(), std::size(expected));
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    EXPECT_EQ(l->toks[i].kind, Tok::Keyword) << i;
    EXPECT_EQ(l->toks[i].text, expected[i]) << i;
    EXPECT_TRUE(l->toks[i].is_kw(expected[i]));
  }
  // The spelling keeps what was written.
  EXPECT_EQ(l->toks[1].spelling, "If");
}

TEST(Lexer, TypeNamesAreKeywords) {
  auto l = lex_text("bool Int lreal String wstring time");
  for (std::size_t i = 0; i < l->count(); ++i) EXPECT_EQ(l->toks[i].kind, Tok::Keyword) << i;
  EXPECT_EQ(l->toks[2].text, "LREAL");
  EXPECT_EQ(l->toks[3].text, "STRING");
}

TEST(Lexer, IdentifiersKeepTheirSpelling) {
  auto l = lex_text("myVar _x a1_b FB_Motor xIF IFx END_IFX");
  ASSERT_TRUE(l->diags.all().empty());
  const char* expected[] = {"myVar", "_x", "a1_b", "FB_Motor", "xIF", "IFx", "END_IFX"};
  ASSERT_EQ(l->count(), std::size(expected));
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    EXPECT_EQ(l->toks[i].kind, Tok::Identifier) << expected[i];
    EXPECT_EQ(l->toks[i].text, expected[i]);
  }
}

TEST(Lexer, TestBlockWordsAreNotKeywords) {
  // SETUP, TEST, ASSERT_EQ ... are contextual: ordinary identifiers for the lexer.
  auto l = lex_text("SETUP TEARDOWN TEST END_TEST ASSERT_EQ");
  for (std::size_t i = 0; i < l->count(); ++i) EXPECT_EQ(l->toks[i].kind, Tok::Identifier) << i;
}

TEST(Lexer, IsKeywordCoversEveryEdition) {
  for (const char* k : {"IF", "END_IF", "VAR_GLOBAL", "CONFIGURATION", "LREAL", "REF_TO", "METHOD", "INTERFACE",
                        "THIS", "DT", "ANY_NUM", "OVERLAP"})
    EXPECT_TRUE(is_keyword(k)) << k;
  for (const char* k : {"FOO", "if", "SETUP", "TEST", "X"}) EXPECT_FALSE(is_keyword(k)) << k;
}

// ---------------------------------------------------------------- integer literals

TEST(Lexer, DecimalIntegers) {
  EXPECT_EQ(only(*lex_text("0"), Tok::Integer).ivalue, 0u);
  EXPECT_EQ(only(*lex_text("123"), Tok::Integer).ivalue, 123u);
  auto lexed = lex_text("1_000_000");
  const Token& t = only(*lexed, Tok::Integer);
  EXPECT_EQ(t.ivalue, 1000000u);
  EXPECT_EQ(t.spelling, "1_000_000");
  // The largest magnitude that the 64-bit types can hold.
  EXPECT_EQ(only(*lex_text("18446744073709551615"), Tok::Integer).ivalue,
            static_cast<unsigned __int128>(UINT64_MAX));
}

TEST(Lexer, BasedIntegers) {
  EXPECT_EQ(only(*lex_text("2#1010"), Tok::Integer).ivalue, 10u);
  EXPECT_EQ(only(*lex_text("2#1111_0000"), Tok::Integer).ivalue, 0xF0u);
  EXPECT_EQ(only(*lex_text("8#17"), Tok::Integer).ivalue, 15u);
  EXPECT_EQ(only(*lex_text("8#777"), Tok::Integer).ivalue, 511u);
  EXPECT_EQ(only(*lex_text("16#FF"), Tok::Integer).ivalue, 255u);
  EXPECT_EQ(only(*lex_text("16#ff"), Tok::Integer).ivalue, 255u);
  EXPECT_EQ(only(*lex_text("16#DEAD_BEEF"), Tok::Integer).ivalue, 0xDEADBEEFu);
  EXPECT_EQ(only(*lex_text("16#FFFFFFFFFFFFFFFF"), Tok::Integer).ivalue,
            static_cast<unsigned __int128>(UINT64_MAX));
  auto lexed = lex_text("16#0A");
  const Token& t = only(*lexed, Tok::Integer);
  EXPECT_EQ(t.spelling, "16#0A");
  EXPECT_EQ(t.length, 5u);
}

TEST(Lexer, IntegerRangeFollowedByDotDot) {
  auto l = lex_text("1..10");
  ASSERT_TRUE(l->diags.all().empty());
  EXPECT_EQ(kinds(*l), (std::vector<Tok>{Tok::Integer, Tok::DotDot, Tok::Integer, Tok::End}));
  EXPECT_EQ(l->toks[0].ivalue, 1u);
  EXPECT_EQ(l->toks[2].ivalue, 10u);
}

TEST(Lexer, NegativeNumbersAreAMinusAndALiteral) {
  auto l = lex_text("-5");
  EXPECT_EQ(kinds(*l), (std::vector<Tok>{Tok::Minus, Tok::Integer, Tok::End}));
}

// ---------------------------------------------------------------- typed literals

TEST(Lexer, TypedLiteralPrefix) {
  auto l = lex_text("INT#5");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(kinds(*l), (std::vector<Tok>{Tok::TypedPrefix, Tok::Integer, Tok::End}));
  EXPECT_EQ(l->toks[0].text, "INT");
  EXPECT_EQ(l->toks[1].ivalue, 5u);
}

TEST(Lexer, TypedLiteralKeepsThePrefixSpelling) {
  auto l = lex_text("lreal#-1.5");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(kinds(*l), (std::vector<Tok>{Tok::TypedPrefix, Tok::Minus, Tok::Real, Tok::End}));
  EXPECT_EQ(l->toks[0].text, "lreal");
  EXPECT_DOUBLE_EQ(l->toks[2].rvalue, 1.5);
}

TEST(Lexer, TypedBasedLiteral) {
  auto l = lex_text("WORD#16#FFFF BYTE#2#1010");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(kinds(*l), (std::vector<Tok>{Tok::TypedPrefix, Tok::Integer, Tok::TypedPrefix, Tok::Integer, Tok::End}));
  EXPECT_EQ(l->toks[0].text, "WORD");
  EXPECT_EQ(l->toks[1].ivalue, 0xFFFFu);
  EXPECT_EQ(l->toks[2].text, "BYTE");
  EXPECT_EQ(l->toks[3].ivalue, 10u);
}

TEST(Lexer, EnumerationTypedLiteral) {
  auto l = lex_text("E_Mode#Auto");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(kinds(*l), (std::vector<Tok>{Tok::TypedPrefix, Tok::Identifier, Tok::End}));
  EXPECT_EQ(l->toks[0].text, "E_Mode");
  EXPECT_EQ(l->toks[1].text, "Auto");
}

TEST(Lexer, BoolTypedLiteral) {
  auto l = lex_text("BOOL#TRUE BOOL#0");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(kinds(*l), (std::vector<Tok>{Tok::TypedPrefix, Tok::Keyword, Tok::TypedPrefix, Tok::Integer, Tok::End}));
}

// ---------------------------------------------------------------- real literals

TEST(Lexer, RealLiterals) {
  EXPECT_DOUBLE_EQ(only(*lex_text("1.5"), Tok::Real).rvalue, 1.5);
  EXPECT_DOUBLE_EQ(only(*lex_text("0.125"), Tok::Real).rvalue, 0.125);
  EXPECT_DOUBLE_EQ(only(*lex_text("1.0E-3"), Tok::Real).rvalue, 1.0e-3);
  EXPECT_DOUBLE_EQ(only(*lex_text("1.5e+2"), Tok::Real).rvalue, 150.0);
  EXPECT_DOUBLE_EQ(only(*lex_text("2E3"), Tok::Real).rvalue, 2000.0);
  EXPECT_DOUBLE_EQ(only(*lex_text("1_000.000_5"), Tok::Real).rvalue, 1000.0005);
  EXPECT_DOUBLE_EQ(only(*lex_text("3.14159265358979"), Tok::Real).rvalue, 3.14159265358979);
}

TEST(Lexer, RealKeepsItsSpelling) {
  auto lexed = lex_text("1.50E3");
  const Token& t = only(*lexed, Tok::Real);
  EXPECT_EQ(t.spelling, "1.50E3");
  EXPECT_EQ(t.length, 6u);
}

TEST(Lexer, DotWithoutDigitIsNotPartOfTheNumber) {
  auto l = lex_text("a[1].x");
  ASSERT_TRUE(l->diags.all().empty());
  EXPECT_EQ(kinds(*l), (std::vector<Tok>{Tok::Identifier, Tok::LBracket, Tok::Integer, Tok::RBracket, Tok::Dot,
                                         Tok::Identifier, Tok::End}));
}

// ---------------------------------------------------------------- time literals

__int128 time_of(const std::string& src) {
  auto l = lex_text(src);
  const Token& t = only(*l, Tok::Time);
  return signed_value(t);
}

TEST(Lexer, TimeLiteralWithEveryUnit) {
  EXPECT_EQ(time_of("T#1h2m3s4ms"), static_cast<__int128>(3723004000000LL));
  EXPECT_EQ(time_of("T#1d2h3m4s5ms6us7ns"), static_cast<__int128>(93784005006007LL));
  EXPECT_EQ(time_of("T#100ms"), static_cast<__int128>(100000000LL));
  EXPECT_EQ(time_of("T#5us"), static_cast<__int128>(5000LL));
  EXPECT_EQ(time_of("T#7ns"), static_cast<__int128>(7LL));
  EXPECT_EQ(time_of("T#2d"), static_cast<__int128>(172800000000000LL));
  EXPECT_EQ(time_of("T#0s"), static_cast<__int128>(0));
}

TEST(Lexer, TimeLiteralPrefixesAndCase) {
  EXPECT_EQ(time_of("TIME#5s"), static_cast<__int128>(5000000000LL));
  EXPECT_EQ(time_of("t#5s"), static_cast<__int128>(5000000000LL));
  EXPECT_EQ(time_of("time#5S"), static_cast<__int128>(5000000000LL));
  EXPECT_EQ(time_of("LTIME#1m"), static_cast<__int128>(60000000000LL));
  EXPECT_EQ(time_of("T#1H30M"), static_cast<__int128>(5400000000000LL));
}

TEST(Lexer, NegativeTimeLiteral) {
  EXPECT_EQ(time_of("TIME#-5s"), static_cast<__int128>(-5000000000LL));
  EXPECT_EQ(time_of("T#-1h2m"), static_cast<__int128>(-3720000000000LL));
  EXPECT_EQ(time_of("T#+3ms"), static_cast<__int128>(3000000LL));
}

TEST(Lexer, FractionalTimeLiteral) {
  EXPECT_EQ(time_of("T#1.5s"), static_cast<__int128>(1500000000LL));
  EXPECT_EQ(time_of("T#0.25ms"), static_cast<__int128>(250000LL));
  EXPECT_EQ(time_of("T#1.5h"), static_cast<__int128>(5400000000000LL));
  EXPECT_EQ(time_of("T#2.5d"), static_cast<__int128>(216000000000000LL));
}

TEST(Lexer, TimeLiteralWithUnderscores) {
  EXPECT_EQ(time_of("T#1_000ms"), static_cast<__int128>(1000000000LL));
  EXPECT_EQ(time_of("T#1h_30m"), static_cast<__int128>(5400000000000LL));
}

TEST(Lexer, TimeLiteralKeepsItsSpelling) {
  auto l = lex_text("TIME#-5s");
  EXPECT_EQ(l->toks[0].spelling, "TIME#-5s");
  EXPECT_EQ(l->toks[0].length, 8u);
}

TEST(Lexer, TimeLiteralStopsBeforeDotDotAndPunctuation) {
  auto l = lex_text("T#1s..T#2s");
  ASSERT_TRUE(l->diags.all().empty());
  EXPECT_EQ(kinds(*l), (std::vector<Tok>{Tok::Time, Tok::DotDot, Tok::Time, Tok::End}));
  auto m = lex_text("x := T#5s;");
  ASSERT_TRUE(m->diags.all().empty());
  EXPECT_EQ(kinds(*m), (std::vector<Tok>{Tok::Identifier, Tok::Assign, Tok::Time, Tok::Semicolon, Tok::End}));
  EXPECT_EQ(signed_value(m->toks[2]), static_cast<__int128>(5000000000LL));
}

TEST(Lexer, ParseDurationDirectly) {
  int64_t ns = 0;
  EXPECT_TRUE(parse_duration("1h2m3s4ms", ns));
  EXPECT_EQ(ns, 3723004000000LL);
  EXPECT_TRUE(parse_duration("-5s", ns));
  EXPECT_EQ(ns, -5000000000LL);
  EXPECT_TRUE(parse_duration("1.5s", ns));
  EXPECT_EQ(ns, 1500000000LL);
  EXPECT_TRUE(parse_duration("1MS", ns));
  EXPECT_EQ(ns, 1000000LL);
  // A unit is required, units go from large to small, each at most once.
  EXPECT_FALSE(parse_duration("", ns));
  EXPECT_FALSE(parse_duration("-", ns));
  EXPECT_FALSE(parse_duration("5", ns));
  EXPECT_FALSE(parse_duration("1s1h", ns));
  EXPECT_FALSE(parse_duration("1s1s", ns));
  EXPECT_FALSE(parse_duration("1x", ns));
  EXPECT_FALSE(parse_duration("1.2.3s", ns));
  EXPECT_FALSE(parse_duration("s", ns));
  // Beyond the 64-bit nanosecond range.
  EXPECT_FALSE(parse_duration("200000d", ns));
}

TEST(Lexer, InvalidTimeLiterals) {
  for (const char* src : {"T#5", "T#1s1h", "T#1x", "T#", "TIME#-", "T#1.2.3s", "T#200000d"}) {
    auto l = lex_text(src);
    ASSERT_EQ(l->errors().size(), 1u) << src;
    EXPECT_EQ(l->errors()[0], "invalid time literal") << src;
    EXPECT_EQ(l->first_error().loc.line, 1u);
    EXPECT_EQ(l->first_error().loc.col, 1u);
  }
}

TEST(Lexer, DateLiterals) {
  struct Case {
    const char* src;
    const char* kind;
    int64_t ns;
  };
  for (const Case& c : {Case{"D#2024-01-31", "DATE", 19753LL * 86400000000000LL},
                        Case{"DATE#1970-01-01", "DATE", 0},
                        Case{"D#1969-12-31", "DATE", -86400000000000LL},
                        Case{"TOD#12:30:15.5", "TOD", 45015500000000LL},
                        Case{"TIME_OF_DAY#00:00:00.000000001", "TOD", 1},
                        Case{"DT#2024-01-31-12:30:15", "DT", 1706704215000000000LL},
                        Case{"DATE_AND_TIME#2000-02-29-23:59:59", "DT", 951868799000000000LL}}) {
    auto l = lex_text(c.src);
    ASSERT_EQ(l->errors().size(), 0u) << c.src;
    ASSERT_EQ(l->count(), 1u) << c.src;
    EXPECT_EQ(l->toks[0].kind, Tok::Time) << c.src;
    EXPECT_EQ(l->toks[0].text, c.kind) << c.src;
    EXPECT_EQ(static_cast<int64_t>(l->toks[0].ivalue), c.ns) << c.src;
  }
}

TEST(Lexer, InvalidDateLiterals) {
  struct Case {
    const char* src;
    const char* why;
  };
  for (const Case& c : {Case{"D#2024-02-30", "the day must be 1..29 in 2024-02"},
                        Case{"D#2023-02-29", "the day must be 1..28 in 2023-02"},
                        Case{"D#2024-13-01", "the month must be 1..12"},
                        Case{"D#2024-01", "expected YYYY-MM-DD"},
                        Case{"TOD#25:00:00", "the hour must be 0..23"},
                        Case{"TOD#12:60:00", "the minute must be 0..59"},
                        Case{"TOD#12:30", "expected hh:mm:ss"},
                        Case{"DT#2024-01-31", "expected YYYY-MM-DD-hh:mm:ss"},
                        Case{"D#2300-01-01", "outside the years 1678..2262"},
                        Case{"LDATE#2024-01-01", "3rd edition"}}) {
    auto l = lex_text(c.src);
    ASSERT_EQ(l->errors().size(), 1u) << c.src;
    EXPECT_NE(l->errors()[0].find(c.why), std::string::npos) << c.src << ": " << l->errors()[0];
    EXPECT_EQ(l->first_error().loc.col, 1u);
  }
}

// ---------------------------------------------------------------- strings

std::string string_value(const std::string& src) {
  auto l = lex_text(src);
  const Token& t = only(*l, Tok::String);
  return t.text;
}

TEST(Lexer, SimpleStrings) {
  EXPECT_EQ(string_value("'hello'"), "hello");
  EXPECT_EQ(string_value("''"), "");
  EXPECT_EQ(string_value("'say \"hi\"'"), "say \"hi\"");
  EXPECT_EQ(string_value("'(* not a comment *)'"), "(* not a comment *)");
  EXPECT_EQ(string_value("'// nor this'"), "// nor this");
}

TEST(Lexer, StringDollarEscapes) {
  EXPECT_EQ(string_value("'$$'"), "$");
  EXPECT_EQ(string_value("'it$'s'"), "it's");
  EXPECT_EQ(string_value("'a$Lb'"), "a\nb");
  EXPECT_EQ(string_value("'a$lb'"), "a\nb");
  EXPECT_EQ(string_value("'a$Nb'"), "a\nb");
  EXPECT_EQ(string_value("'a$Pb'"), "a\fb");
  EXPECT_EQ(string_value("'a$Rb'"), "a\rb");
  EXPECT_EQ(string_value("'a$Tb'"), "a\tb");
  EXPECT_EQ(string_value("'a$tb'"), "a\tb");
  EXPECT_EQ(string_value("'$41$42'"), "AB");
  EXPECT_EQ(string_value("'$0a'"), "\n");
  EXPECT_EQ(string_value("'$7E'"), "~");
}

TEST(Lexer, WideStrings) {
  auto l = lex_text("\"wide\" \"it$\"s\"");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(kinds(*l), (std::vector<Tok>{Tok::WString, Tok::WString, Tok::End}));
  EXPECT_EQ(l->toks[0].text, "wide");
  EXPECT_EQ(l->toks[1].text, "it\"s");
}

TEST(Lexer, InvalidEscapeIsReportedAtTheDollar) {
  auto l = lex_text("x := 'ab$Qc';");
  ASSERT_EQ(l->errors().size(), 1u);
  EXPECT_EQ(l->errors()[0], "invalid escape sequence in string");
  EXPECT_EQ(l->first_error().loc.line, 1u);
  EXPECT_EQ(l->first_error().loc.col, 9u);
}

TEST(Lexer, UnterminatedString) {
  auto l = lex_text("x := 'abc");
  ASSERT_EQ(l->errors().size(), 1u);
  EXPECT_EQ(l->errors()[0], "unterminated string literal");
  EXPECT_EQ(l->first_error().loc.line, 1u);
  EXPECT_EQ(l->first_error().loc.col, 6u);
}

TEST(Lexer, StringEndsAtTheEndOfTheLine) {
  auto l = lex_text("x := 'abc\ny := 1;");
  ASSERT_EQ(l->errors().size(), 1u);
  EXPECT_EQ(l->errors()[0], "unterminated string literal");
  // Lexing goes on after the bad string: the next line is tokenised normally.
  bool saw_y = false;
  for (const Token& t : l->toks)
    if (t.kind == Tok::Identifier && t.text == "y") {
      saw_y = true;
      EXPECT_EQ(t.loc.line, 2u);
      EXPECT_EQ(t.loc.col, 1u);
    }
  EXPECT_TRUE(saw_y);
}

TEST(Lexer, UnterminatedWideString) {
  auto l = lex_text("\"abc");
  ASSERT_EQ(l->errors().size(), 1u);
  EXPECT_EQ(l->errors()[0], "unterminated string literal");
}

// ---------------------------------------------------------------- comments and pragmas

TEST(Lexer, BlockCommentsAreSkipped) {
  auto l = lex_text("a (* comment *) b");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(l->count(), 2u);
  EXPECT_EQ(l->toks[0].text, "a");
  EXPECT_EQ(l->toks[1].text, "b");
}

TEST(Lexer, NestedCommentsAreSkippedAsAWhole) {
  auto l = lex_text("a (* outer (* inner *) still a comment *) b");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(l->count(), 2u);
  EXPECT_EQ(l->toks[1].text, "b");
  auto deep = lex_text("(* 1 (* 2 (* 3 *) 2 *) 1 *) c");
  ASSERT_TRUE(deep->diags.all().empty());
  ASSERT_EQ(deep->count(), 1u);
  EXPECT_EQ(deep->toks[0].text, "c");
}

TEST(Lexer, SlashStarCommentsNest) {
  auto l = lex_text("a /* x /* y */ z */ b");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(l->count(), 2u);
  EXPECT_EQ(l->toks[1].text, "b");
}

TEST(Lexer, LineComments) {
  auto l = lex_text("a // the rest (* is ignored\nb // and here too");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(l->count(), 2u);
  EXPECT_EQ(l->toks[1].text, "b");
  EXPECT_EQ(l->toks[1].loc.line, 2u);
}

TEST(Lexer, CommentAtEndOfFileWithoutNewline) {
  auto l = lex_text("a // last");
  ASSERT_TRUE(l->diags.all().empty());
  EXPECT_EQ(l->count(), 1u);
}

TEST(Lexer, MultiLineCommentMovesPositions) {
  auto l = lex_text("(* line 1\n line 2\n*) x");
  ASSERT_EQ(l->count(), 1u);
  EXPECT_EQ(l->toks[0].loc.line, 3u);
  EXPECT_EQ(l->toks[0].loc.col, 4u);
}

TEST(Lexer, UnterminatedComment) {
  auto l = lex_text("x := 1;\n(* never closed\n y := 2;");
  ASSERT_EQ(l->errors().size(), 1u);
  EXPECT_EQ(l->errors()[0], "unterminated comment");
  EXPECT_EQ(l->first_error().loc.line, 2u);
  EXPECT_EQ(l->first_error().loc.col, 1u);
}

TEST(Lexer, UnterminatedNestedComment) {
  auto l = lex_text("(* a (* b *) c");
  ASSERT_EQ(l->errors().size(), 1u);
  EXPECT_EQ(l->errors()[0], "unterminated comment");
}

TEST(Lexer, UnterminatedSlashStarComment) {
  auto l = lex_text("a /* b");
  ASSERT_EQ(l->errors().size(), 1u);
  EXPECT_EQ(l->errors()[0], "unterminated comment");
  EXPECT_EQ(l->first_error().loc.col, 3u);
}

TEST(Lexer, PragmaIsSkippedWithAWarning) {
  auto l = lex_text("{attribute 'hide'}\nx");
  EXPECT_TRUE(l->errors().empty());
  ASSERT_EQ(l->warnings().size(), 1u);
  EXPECT_EQ(l->warnings()[0], "unknown pragma ignored");
  EXPECT_EQ(l->diags.all()[0].loc.line, 1u);
  EXPECT_EQ(l->diags.all()[0].loc.col, 1u);
  ASSERT_EQ(l->count(), 1u);
  EXPECT_EQ(l->toks[0].text, "x");
  EXPECT_EQ(l->toks[0].loc.line, 2u);
}

TEST(Lexer, NestedBracesInAPragma) {
  auto l = lex_text("a {outer {inner} outer} b");
  EXPECT_TRUE(l->errors().empty());
  EXPECT_EQ(l->warnings().size(), 1u);
  ASSERT_EQ(l->count(), 2u);
  EXPECT_EQ(l->toks[1].text, "b");
}

TEST(Lexer, UnterminatedPragma) {
  auto l = lex_text("a {never closed");
  ASSERT_EQ(l->errors().size(), 1u);
  EXPECT_EQ(l->errors()[0], "unterminated pragma");
  EXPECT_EQ(l->first_error().loc.col, 3u);
}

// ---------------------------------------------------------------- punctuation and operators

TEST(Lexer, EveryOperatorAndPunctuation) {
  auto l = lex_text(":= => : ; , . .. ( ) [ ] + - * / ** & = <> < <= > >= ^ #");
  ASSERT_TRUE(l->diags.all().empty());
  std::vector<Tok> expected = {Tok::Assign, Tok::OutAssign, Tok::Colon, Tok::Semicolon, Tok::Comma, Tok::Dot,
                               Tok::DotDot, Tok::LParen, Tok::RParen, Tok::LBracket, Tok::RBracket, Tok::Plus,
                               Tok::Minus, Tok::Star, Tok::Slash, Tok::Power, Tok::Amp, Tok::Eq, Tok::Neq,
                               Tok::Lt, Tok::Le, Tok::Gt, Tok::Ge, Tok::Caret, Tok::Hash, Tok::End};
  EXPECT_EQ(kinds(*l), expected);
}

TEST(Lexer, OperatorsWithoutSpaces) {
  auto l = lex_text("a:=b**2<=c;d=>e");
  ASSERT_TRUE(l->diags.all().empty());
  EXPECT_EQ(kinds(*l), (std::vector<Tok>{Tok::Identifier, Tok::Assign, Tok::Identifier, Tok::Power, Tok::Integer,
                                         Tok::Le, Tok::Identifier, Tok::Semicolon, Tok::Identifier, Tok::OutAssign,
                                         Tok::Identifier, Tok::End}));
}

TEST(Lexer, DirectAddresses) {
  auto l = lex_text("%IX0.1 %qw4 %MD10 %I* %Q*");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(l->count(), 5u);
  const char* expected[] = {"IX0.1", "QW4", "MD10", "I*", "Q*"};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(l->toks[i].kind, Tok::DirectAddr);
    EXPECT_EQ(l->toks[i].text, expected[i]);
  }
}

TEST(Lexer, InvalidDirectAddress) {
  auto l = lex_text("%XW1");
  ASSERT_GE(l->errors().size(), 1u);
  EXPECT_EQ(l->errors()[0], "invalid character '%'");
}

// ---------------------------------------------------------------- positions

TEST(Lexer, LineAndColumnOfEveryToken) {
  auto l = lex_text("PROGRAM P\n  x := 1;\nEND_PROGRAM\n");
  ASSERT_TRUE(l->diags.all().empty());
  struct Want {
    Tok kind;
    uint32_t line, col, length;
  };
  std::vector<Want> want = {{Tok::Keyword, 1, 1, 7},    {Tok::Identifier, 1, 9, 1}, {Tok::Identifier, 2, 3, 1},
                            {Tok::Assign, 2, 5, 2},     {Tok::Integer, 2, 8, 1},    {Tok::Semicolon, 2, 9, 1},
                            {Tok::Keyword, 3, 1, 11}};
  ASSERT_EQ(l->count(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(l->toks[i].kind, want[i].kind) << i;
    EXPECT_EQ(l->toks[i].loc.line, want[i].line) << i;
    EXPECT_EQ(l->toks[i].loc.col, want[i].col) << i;
    EXPECT_EQ(l->toks[i].length, want[i].length) << i;
    EXPECT_EQ(l->toks[i].loc.file, 0u);
  }
  // End sits just after the last newline.
  EXPECT_EQ(l->toks.back().loc.line, 4u);
  EXPECT_EQ(l->toks.back().loc.col, 1u);
}

TEST(Lexer, TabCountsAsOneColumn) {
  auto l = lex_text("\tx\t:= 1;");
  ASSERT_GE(l->count(), 2u);
  EXPECT_EQ(l->toks[0].loc.col, 2u);
  EXPECT_EQ(l->toks[1].loc.col, 4u);
}

TEST(Lexer, CrLfLineEndings) {
  auto l = lex_text("a\r\nb\r\n  c");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(l->count(), 3u);
  EXPECT_EQ(l->toks[1].loc.line, 2u);
  EXPECT_EQ(l->toks[1].loc.col, 1u);
  EXPECT_EQ(l->toks[2].loc.line, 3u);
  EXPECT_EQ(l->toks[2].loc.col, 3u);
}

TEST(Lexer, PositionsAfterStringsAndLiterals) {
  auto l = lex_text("s := 'a$$b'; t := T#1s; u := 16#FF;");
  ASSERT_TRUE(l->diags.all().empty());
  ASSERT_EQ(l->count(), 12u);
  EXPECT_EQ(l->toks[2].loc.col, 6u);   // the string
  EXPECT_EQ(l->toks[2].length, 6u);
  EXPECT_EQ(l->toks[3].loc.col, 12u);  // ';'
  EXPECT_EQ(l->toks[6].loc.col, 19u);  // T#1s
  EXPECT_EQ(l->toks[10].loc.col, 30u);  // 16#FF
}

TEST(Lexer, FileIndexIsCarriedInLocations) {
  auto l = std::make_unique<Lexed>();
  l->sm.add("first.st", "a");
  uint32_t second = l->sm.add("second.st", "\n  b");
  l->toks = lex(l->sm, second, l->diags);
  ASSERT_EQ(l->count(), 1u);
  EXPECT_EQ(l->toks[0].loc.file, second);
  EXPECT_EQ(l->toks[0].loc.line, 2u);
  EXPECT_EQ(l->toks[0].loc.col, 3u);
}

// ---------------------------------------------------------------- lexical errors

TEST(Lexer, InvalidCharacterIsReportedAndSkipped) {
  auto l = lex_text("a @ b");
  ASSERT_EQ(l->errors().size(), 1u);
  EXPECT_EQ(l->errors()[0], "invalid character '@'");
  EXPECT_EQ(l->first_error().loc.line, 1u);
  EXPECT_EQ(l->first_error().loc.col, 3u);
  ASSERT_EQ(l->count(), 2u);
  EXPECT_EQ(l->toks[0].text, "a");
  EXPECT_EQ(l->toks[1].text, "b");
}

TEST(Lexer, EveryInvalidCharacterIsReported) {
  auto l = lex_text("x := 1 $ 2 ? 3 ! 4 ~ 5 `;");
  EXPECT_EQ(l->errors(), (std::vector<std::string>{"invalid character '$'", "invalid character '?'",
                                                   "invalid character '!'", "invalid character '~'",
                                                   "invalid character '`'"}));
}

TEST(Lexer, NonAsciiBytesAreShownInHex) {
  auto l = lex_text("x := \xC3\xA9;");
  ASSERT_EQ(l->errors().size(), 2u);
  EXPECT_EQ(l->errors()[0], "invalid character '\\xC3'");
  EXPECT_EQ(l->errors()[1], "invalid character '\\xA9'");
  EXPECT_EQ(l->first_error().loc.col, 6u);
}

TEST(Lexer, ControlCharactersAreInvalid) {
  auto l = lex_text(std::string("a\x01") + "b" + std::string(1, '\0') + "c");
  EXPECT_EQ(l->errors(), (std::vector<std::string>{"invalid character '\\x01'", "invalid character '\\x00'"}));
  EXPECT_EQ(l->count(), 3u);
}

TEST(Lexer, BadNumbers) {
  struct Case {
    const char* src;
    uint32_t col;
  };
  for (Case c : {Case{"16#", 1}, Case{"16#_", 1}, Case{"16#G1", 1}, Case{"8#9", 1}, Case{"2#102", 1},
                 Case{"3#12", 1}, Case{"10#99", 1}, Case{"x := 123abc", 6}, Case{"1.5x", 1}, Case{"1e5q", 1},
                 Case{"18446744073709551617", 1}, Case{"99999999999999999999999", 1}, Case{"16#1_0000_0000_0000_0001", 1},
                 Case{"1.0E999", 1}}) {
    auto l = lex_text(c.src);
    ASSERT_EQ(l->errors().size(), 1u) << c.src;
    EXPECT_EQ(l->errors()[0], "invalid numeric literal") << c.src;
    EXPECT_EQ(l->first_error().loc.col, c.col) << c.src;
    // The bad literal is consumed as a whole and stands as one placeholder number (0): no stray
    // identifier or second number after it, so the parser has nothing more to complain about.
    std::size_t numbers = 0, idents = 0;
    for (const Token& t : l->toks) {
      if (t.kind == Tok::Integer || t.kind == Tok::Real) {
        ++numbers;
        EXPECT_EQ(t.ivalue, 0u) << c.src;
      }
      if (t.kind == Tok::Identifier) ++idents;
    }
    EXPECT_EQ(numbers, 1u) << c.src;
    EXPECT_EQ(idents, c.col == 1 ? 0u : 1u) << c.src;
  }
}

TEST(Lexer, LexingContinuesAfterErrors) {
  auto l = lex_text("a := 16#; b := 'x$Q'; c := @; d := 1;");
  EXPECT_EQ(l->errors().size(), 3u);
  std::vector<std::string> idents;
  for (const Token& t : l->toks)
    if (t.kind == Tok::Identifier) idents.push_back(t.text);
  EXPECT_EQ(idents, (std::vector<std::string>{"a", "b", "c", "d"}));
}

TEST(Lexer, ErrorFloodIsCapped) {
  auto l = lex_text(std::string(5000, '@'));
  EXPECT_EQ(l->diags.error_count(), Diagnostics::kMaxErrors);
  EXPECT_EQ(l->toks.back().kind, Tok::End);
}

TEST(Lexer, DiagnosticRendersFileLineColAndCaret) {
  auto l = lex_text("x := 1;\n  y := @;\n", "dir/prog.st");
  ASSERT_EQ(l->errors().size(), 1u);
  std::string r = l->diags.render(l->diags.all()[0]);
  EXPECT_EQ(r, "dir/prog.st:2:8: error: invalid character '@'\n   y := @;\n        ^\n");
}

// ---------------------------------------------------------------- token helpers

TEST(Lexer, DescribeNamesTheToken) {
  auto l = lex_text("foo IF 42 1.5 T#1s ; 'str'");
  ASSERT_EQ(l->count(), 7u);
  EXPECT_EQ(describe(l->toks[0]), "identifier 'foo'");
  EXPECT_EQ(describe(l->toks[1]), "'IF'");
  EXPECT_EQ(describe(l->toks[2]), "'42'");
  EXPECT_EQ(describe(l->toks[3]), "'1.5'");
  EXPECT_EQ(describe(l->toks[4]), "'T#1s'");
  EXPECT_EQ(describe(l->toks[5]), "';'");
  EXPECT_EQ(describe(l->toks[6]), "string literal");
  EXPECT_EQ(describe(l->toks[7]), "end of file");
  EXPECT_STREQ(tok_name(Tok::Assign), "':='");
}

}  // namespace
}  // namespace stc

namespace stc {
namespace {

// ---------------------------------------------------------------- comment records (stc --fmt)

TEST(LexerComments, RecordsTextPositionAndPlacement) {
  const std::string src = "(* head *)\n\nx := 1; // tail\n  (* a *) (* b *)\n\ny\n{ p }";
  SourceManager sm;
  Diagnostics diags(sm);
  uint32_t id = sm.add("t.st", src);
  std::vector<Comment> c;
  std::vector<Token> with = lex(sm, id, diags, &c);
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].text, "(* head *)");
  EXPECT_TRUE(c[0].own_line);
  EXPECT_TRUE(c[0].blank_after);
  EXPECT_EQ(c[0].next.line, 3u);
  EXPECT_EQ(c[1].text, "// tail");
  EXPECT_FALSE(c[1].own_line);
  EXPECT_TRUE(c[1].line_comment);
  EXPECT_EQ((c[1].loc.line), 3u);
  EXPECT_EQ((c[1].loc.col), 9u);
  EXPECT_TRUE(c[2].own_line);
  EXPECT_FALSE(c[2].joined);
  EXPECT_TRUE(c[3].own_line);
  EXPECT_TRUE(c[3].joined);  // on the line where (* a *) ends
  EXPECT_TRUE(c[3].blank_after);
  EXPECT_EQ(c[3].next.line, 6u);
  EXPECT_EQ(c[4].text, "{ p }");  // pragmas are kept like comments
  EXPECT_EQ(c[4].next.line, 0u);  // nothing follows
  // Collecting changes nothing in the token stream.
  std::vector<Token> without = lex(sm, id, diags);
  ASSERT_EQ(with.size(), without.size());
  for (std::size_t i = 0; i < with.size(); ++i) {
    EXPECT_EQ(with[i].kind, without[i].kind);
    EXPECT_EQ(with[i].loc.line, without[i].loc.line);
    EXPECT_EQ(with[i].loc.col, without[i].loc.col);
  }
}

TEST(LexerComments, NestedAndMultiLineCommentsAreOneRecord) {
  SourceManager sm;
  Diagnostics diags(sm);
  uint32_t id = sm.add("t.st", "a (* x (* y *)\n z *) b\r\n// crlf\r\nc\n\n(* blank above *)\nd");
  std::vector<Comment> c;
  lex(sm, id, diags, &c);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].text, "(* x (* y *)\n z *)");
  EXPECT_FALSE(c[0].own_line);
  EXPECT_EQ(c[0].next.line, 2u);
  EXPECT_EQ(c[1].text, "// crlf");  // without the '\r'
  EXPECT_TRUE(c[2].blank_before);
  EXPECT_FALSE(c[1].blank_before);
}

}  // namespace
}  // namespace stc
