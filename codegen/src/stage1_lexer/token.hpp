// Tokens of IEC 61131-3 Structured Text (stage 1: lexical analysis).
#pragma once
#include <cstdint>
#include <string>

#include "common/source.hpp"

namespace stc {

enum class Tok : uint8_t {
  End,
  Identifier,
  Keyword,       // text holds the upper-case keyword
  Integer,       // decimal or based integer; ivalue holds the magnitude
  Real,          // rvalue
  String,        // text holds the decoded value
  WString,
  Time,          // T#…, TIME#…; ivalue holds nanoseconds (signed)
  TypedPrefix,   // `INT#`, `E_Mode#`: text holds the name before '#'
  DirectAddr,    // %IX0.1 etc.; text holds it without '%'
  // punctuation and operators
  Assign,      // :=
  OutAssign,   // =>
  Colon, Semicolon, Comma, Dot, DotDot, LParen, RParen, LBracket, RBracket,
  Plus, Minus, Star, Slash, Power, Amp, Eq, Neq, Lt, Le, Gt, Ge, Caret, Hash,
};

struct Token {
  Tok kind = Tok::End;
  Loc loc;
  uint32_t length = 0;  // bytes in the source
  std::string text;     // identifier spelling / keyword (upper) / string value
  unsigned __int128 ivalue = 0;
  double rvalue = 0.0;
  std::string spelling;  // the literal as written (for reals and the printer)

  bool is_kw(const char* kw) const { return kind == Tok::Keyword && text == kw; }
};

// A comment or pragma as written (collected only on request, for `stc --fmt`). The token stream does not
// change; the printer re-attaches comments by position: `next` is the first token after the comment.
struct Comment {
  Loc loc;                    // the opening delimiter
  Loc next;                   // the first token after it; line 0 at the end of the file
  std::string text;           // verbatim, delimiters included (a block comment may span lines)
  bool own_line = false;      // no token before it on its line (else it trails code)
  bool joined = false;        // own_line, and starts on the line where the previous comment ends
  bool blank_before = false;  // own_line, and the line above it is empty
  bool blank_after = false;   // an empty line separates it from the token that follows
  bool line_comment = false;  // `// ...`: nothing may follow it on its line
};

const char* tok_name(Tok t);
std::string describe(const Token& t);  // for "expected X, found Y"

// True for words reserved by any edition of IEC 61131-3 (the portable rule for st_lib).
bool is_keyword(const std::string& upper);

}  // namespace stc
