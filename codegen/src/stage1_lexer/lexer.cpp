#include "stage1_lexer/lexer.hpp"

#include "common/utf8.hpp"

#include <stc/iec_date.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <unordered_set>

namespace stc {

namespace {

const std::unordered_set<std::string>& keyword_set() {
  static const std::unordered_set<std::string> kw = {
      // POUs, declarations, configuration
      "PROGRAM", "END_PROGRAM", "FUNCTION", "END_FUNCTION", "FUNCTION_BLOCK", "END_FUNCTION_BLOCK", "TYPE",
      "END_TYPE", "STRUCT", "END_STRUCT", "VAR", "VAR_INPUT", "VAR_OUTPUT", "VAR_IN_OUT", "VAR_TEMP",
      "VAR_GLOBAL", "VAR_EXTERNAL", "VAR_ACCESS", "VAR_CONFIG", "END_VAR", "CONSTANT", "RETAIN", "NON_RETAIN",
      "AT", "ARRAY", "OF", "CONFIGURATION", "END_CONFIGURATION", "RESOURCE", "END_RESOURCE", "ON", "TASK",
      "WITH", "INTERVAL", "PRIORITY", "SINGLE", "READ_WRITE", "READ_ONLY", "R_EDGE", "F_EDGE", "EN", "ENO",
      // statements and operators
      "IF", "THEN", "ELSIF", "ELSE", "END_IF", "CASE", "END_CASE", "FOR", "TO", "BY", "DO", "END_FOR",
      "WHILE", "END_WHILE", "REPEAT", "UNTIL", "END_REPEAT", "EXIT", "CONTINUE", "RETURN", "AND", "OR", "XOR",
      "NOT", "MOD", "TRUE", "FALSE",
      // SFC
      "STEP", "END_STEP", "INITIAL_STEP", "TRANSITION", "END_TRANSITION", "FROM", "ACTION", "END_ACTION",
      // elementary and generic types
      "BOOL", "SINT", "INT", "DINT", "LINT", "USINT", "UINT", "UDINT", "ULINT", "BYTE", "WORD", "DWORD",
      "LWORD", "REAL", "LREAL", "TIME", "LTIME", "DATE", "LDATE", "TIME_OF_DAY", "TOD", "LTOD",
      "DATE_AND_TIME", "DT", "LDT", "STRING", "WSTRING", "CHAR", "WCHAR", "ANY", "ANY_DERIVED",
      "ANY_ELEMENTARY", "ANY_MAGNITUDE", "ANY_NUM", "ANY_REAL", "ANY_INT", "ANY_UNSIGNED", "ANY_SIGNED",
      "ANY_BIT", "ANY_STRING", "ANY_DATE", "ANY_DURATION", "ANY_CHAR", "ANY_CHARS",
      // 3rd edition object orientation and references (reserved even though stc does not implement them)
      "CLASS", "END_CLASS", "METHOD", "END_METHOD", "INTERFACE", "END_INTERFACE", "EXTENDS", "IMPLEMENTS",
      "THIS", "SUPER", "ABSTRACT", "FINAL", "OVERRIDE", "PUBLIC", "PRIVATE", "PROTECTED", "INTERNAL",
      "NAMESPACE", "END_NAMESPACE", "USING", "REF", "REF_TO", "NULL", "OVERLAP",
  };
  return kw;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool is_time_prefix(const std::string& u) {
  return u == "T" || u == "TIME" || u == "LT" || u == "LTIME";
}
bool is_date_prefix(const std::string& u) {
  return u == "D" || u == "DATE" || u == "TOD" || u == "TIME_OF_DAY" || u == "DT" || u == "DATE_AND_TIME" ||
         u == "LDATE" || u == "LTOD" || u == "LDT" || u == "LD";
}

class Lexer {
 public:
  Lexer(const SourceManager& sm, uint32_t file, Diagnostics& d, std::vector<Comment>* comments)
      : src_(sm.file(file).text), file_(file), diags_(d), comments_(comments) {
    // A UTF-8 byte-order mark (as some Windows editors write) is no text: skip it, columns start after it.
    if (src_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
  }

  std::vector<Token> run() {
    std::vector<Token> out;
    for (;;) {
      skip_space_and_comments();
      if (diags_.error_count() >= Diagnostics::kMaxErrors) pos_ = src_.size();
      Token t;
      t.loc = here();
      if (pos_ >= src_.size()) {
        t.kind = Tok::End;
        if (unterminated_) t.text = "unterminated";  // the parser reports no cascade at this end
        out.push_back(t);
        return out;
      }
      std::size_t start = pos_;
      if (lex_one(t)) {
        t.length = static_cast<uint32_t>(pos_ - start);
        if (t.spelling.empty()) t.spelling = src_.substr(start, pos_ - start);
        if (comments_) token_seen(t, start);
        out.push_back(std::move(t));
      }
    }
  }

 private:
  const std::string& src_;
  uint32_t file_;
  Diagnostics& diags_;
  std::size_t pos_ = 0;
  uint32_t line_ = 1, col_ = 1;
  bool unterminated_ = false;  // the file ends inside a comment or pragma
  // Comment collection (only when comments_ is set).
  std::vector<Comment>* comments_;
  std::size_t unanchored_ = 0;         // comments_[unanchored_..] still wait for their next token
  uint32_t last_token_line_ = 0;       // the line of the last token (tokens never span lines)
  bool comment_since_token_ = false;
  uint32_t last_comment_end_line_ = 0;

  void token_seen(const Token& t, std::size_t start) {
    if (comment_since_token_ && t.loc.line > last_comment_end_line_ + 1 && line_above_is_blank(start))
      comments_->back().blank_after = true;
    for (; unanchored_ < comments_->size(); ++unanchored_) (*comments_)[unanchored_].next = t.loc;
    last_token_line_ = t.loc.line;
    comment_since_token_ = false;
  }

  // True when the line above the one holding `at` consists of blanks only.
  bool line_above_is_blank(std::size_t at) const {
    std::size_t ls = src_.rfind('\n', at == 0 ? 0 : at - 1);
    if (ls == std::string::npos || ls == 0) return false;
    for (std::size_t i = ls; i-- > 0;) {
      char c = src_[i];
      if (c == '\n') return true;
      if (c != ' ' && c != '\t' && c != '\r') return false;
    }
    return true;
  }

  // Called after a comment or pragma [start, end) has been skipped.
  void record(std::size_t start, std::size_t end, Loc at) {
    if (!comments_) return;
    Comment c;
    c.loc = at;
    c.text = src_.substr(start, end - start);
    c.own_line = last_token_line_ < at.line;
    c.joined = c.own_line && comment_since_token_ && last_comment_end_line_ == at.line;
    c.blank_before = c.own_line && !c.joined && line_above_is_blank(start);
    c.line_comment = c.text.compare(0, 2, "//") == 0;
    comments_->push_back(std::move(c));
    comment_since_token_ = true;
    last_comment_end_line_ = line_;
  }

  Loc here() const { return Loc{file_, line_, col_}; }
  char peek(std::size_t k = 0) const { return pos_ + k < src_.size() ? src_[pos_ + k] : '\0'; }
  void advance(std::size_t n = 1) {
    for (std::size_t i = 0; i < n && pos_ < src_.size(); ++i) {
      if (src_[pos_] == '\n') {
        ++line_;
        col_ = 1;
      } else {
        ++col_;
      }
      ++pos_;
    }
  }

  void skip_space_and_comments() {
    for (;;) {
      char c = peek();
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
        advance();
      } else if (c == '(' && peek(1) == '*') {
        std::size_t start = pos_;
        Loc at = here();
        block_comment("(*", "*)");
        record(start, pos_, at);
      } else if (c == '/' && peek(1) == '*') {
        std::size_t start = pos_;
        Loc at = here();
        block_comment("/*", "*/");
        record(start, pos_, at);
      } else if (c == '/' && peek(1) == '/') {
        std::size_t start = pos_;
        Loc at = here();
        while (pos_ < src_.size() && peek() != '\n') advance();
        // A trailing '\r' of a CRLF line is line-ending, not comment text.
        std::size_t end = pos_;
        while (end > start && src_[end - 1] == '\r') --end;
        record(start, end, at);
      } else if (c == '{') {
        std::size_t start = pos_;
        Loc at = here();
        std::size_t depth = 0;
        do {
          if (peek() == '{') ++depth;
          if (peek() == '}') --depth;
          advance();
        } while (pos_ < src_.size() && depth > 0);
        if (depth > 0) {
          diags_.error(at, "unterminated pragma");
          unterminated_ = true;
        } else {
          diags_.warning(at, "unknown pragma ignored");
        }
        record(start, pos_, at);  // kept by --fmt like a comment
      } else {
        return;
      }
    }
  }

  // Comments nest (IEC 61131-3 3rd ed. allows nesting as an option; stc nests).
  void block_comment(const char* open, const char* close) {
    Loc at = here();
    int depth = 0;
    while (pos_ < src_.size()) {
      if (peek() == open[0] && peek(1) == open[1]) {
        ++depth;
        advance(2);
      } else if (peek() == close[0] && peek(1) == close[1]) {
        --depth;
        advance(2);
        if (depth == 0) return;
      } else {
        advance();
      }
    }
    diags_.error(at, "unterminated comment");
    unterminated_ = true;
  }

  bool lex_one(Token& t) {
    char c = peek();
    if (is_ident_start(c)) return lex_word(t);
    if (std::isdigit(static_cast<unsigned char>(c))) return lex_number(t, false);
    if (c == '\'' || c == '"') return lex_string(t, c);
    if (c == '%') return lex_direct(t);
    switch (c) {
      case ':':
        if (peek(1) == '=') { t.kind = Tok::Assign; advance(2); return true; }
        t.kind = Tok::Colon; advance(); return true;
      case '=':
        if (peek(1) == '>') { t.kind = Tok::OutAssign; advance(2); return true; }
        t.kind = Tok::Eq; advance(); return true;
      case ';': t.kind = Tok::Semicolon; advance(); return true;
      case ',': t.kind = Tok::Comma; advance(); return true;
      case '.':
        if (peek(1) == '.') { t.kind = Tok::DotDot; advance(2); return true; }
        t.kind = Tok::Dot; advance(); return true;
      case '(': t.kind = Tok::LParen; advance(); return true;
      case ')': t.kind = Tok::RParen; advance(); return true;
      case '[': t.kind = Tok::LBracket; advance(); return true;
      case ']': t.kind = Tok::RBracket; advance(); return true;
      case '+': t.kind = Tok::Plus; advance(); return true;
      case '-': t.kind = Tok::Minus; advance(); return true;
      case '*':
        if (peek(1) == '*') { t.kind = Tok::Power; advance(2); return true; }
        t.kind = Tok::Star; advance(); return true;
      case '/': t.kind = Tok::Slash; advance(); return true;
      case '&': t.kind = Tok::Amp; advance(); return true;
      case '<':
        if (peek(1) == '=') { t.kind = Tok::Le; advance(2); return true; }
        if (peek(1) == '>') { t.kind = Tok::Neq; advance(2); return true; }
        t.kind = Tok::Lt; advance(); return true;
      case '>':
        if (peek(1) == '=') { t.kind = Tok::Ge; advance(2); return true; }
        t.kind = Tok::Gt; advance(); return true;
      case '^': t.kind = Tok::Caret; advance(); return true;
      case '#': t.kind = Tok::Hash; advance(); return true;
      default: break;
    }
    std::string shown;
    unsigned char uc = static_cast<unsigned char>(c);
    if (uc >= 0x20 && uc < 0x7f) {
      shown = std::string(1, c);
    } else {
      static const char* hex = "0123456789ABCDEF";
      shown = std::string("\\x") + hex[uc >> 4] + hex[uc & 15];
    }
    diags_.error(here(), "invalid character '" + shown + "'");
    advance();
    return false;
  }

  bool lex_word(Token& t) {
    std::size_t start = pos_;
    while (is_ident_char(peek())) advance();
    std::string word = src_.substr(start, pos_ - start);
    std::string up = upper(word);
    if (peek() == '#') {
      if (is_time_prefix(up)) return lex_time(t, start);
      if (is_date_prefix(up)) return lex_date(t, start, up);
      advance();  // '#'
      t.kind = Tok::TypedPrefix;
      t.text = word;
      return true;
    }
    if (keyword_set().count(up)) {
      t.kind = Tok::Keyword;
      t.text = up;
    } else {
      t.kind = Tok::Identifier;
      t.text = word;
    }
    return true;
  }

  bool lex_time(Token& t, std::size_t start) {
    advance();  // '#'
    std::size_t body_start = pos_;
    if (peek() == '-' || peek() == '+') advance();
    while (is_ident_char(peek()) || peek() == '.') {
      // A '.' belongs to the literal only when a digit follows (T#1.5s), not for `..` or a member access.
      if (peek() == '.' && !std::isdigit(static_cast<unsigned char>(peek(1)))) break;
      advance();
    }
    std::string body = src_.substr(body_start, pos_ - body_start);
    int64_t ns = 0;
    if (!parse_duration(body, ns)) {
      diags_.error(t.loc, "invalid time literal");
      ns = 0;
    }
    t.kind = Tok::Time;
    t.ivalue = static_cast<unsigned __int128>(static_cast<__int128>(ns));
    t.spelling = src_.substr(start, pos_ - start);
    return true;
  }

  // D#2024-01-31, TOD#12:30:15.5, DT#2024-01-31-12:30:15 and the long prefixes DATE#, TIME_OF_DAY#,
  // DATE_AND_TIME#. A token carries ns in ivalue and "DATE"/"TOD"/"DT" in text.
  bool lex_date(Token& t, std::size_t start, const std::string& up) {
    advance();  // '#'
    char kind = 0;
    for (char k : {'D', 'T', 'X'})
      if (iec::is_date_prefix(k, up.data(), up.size())) kind = k;
    if (!kind) {
      while (is_ident_char(peek()) || peek() == '-' || peek() == ':' || peek() == '.') advance();
      diags_.error(t.loc, "the long date and time types of the 3rd edition (LDATE, LTOD, LDT) are not supported");
      return false;
    }
    int64_t ns = 0;
    std::string why;
    std::size_t n = parse_date_literal(kind, src_, pos_, ns, why);
    advance(n);
    const char* what = kind == 'D' ? "date" : kind == 'T' ? "time-of-day" : "date-and-time";
    if (!why.empty()) {
      while (is_ident_char(peek())) advance();  // the rest of a malformed literal, reported once
      diags_.error(t.loc, std::string("invalid ") + what + " literal '" + src_.substr(start, pos_ - start) + "': " + why);
      ns = 0;
    }
    t.kind = Tok::Time;
    t.text = kind == 'D' ? "DATE" : kind == 'T' ? "TOD" : "DT";
    t.ivalue = static_cast<unsigned __int128>(static_cast<__int128>(ns));
    t.spelling = src_.substr(start, pos_ - start);
    return true;
  }

  // Numbers: 123, 1_000, 1.5, 1.0E-3, 2#1010, 8#17, 16#FF.
  bool lex_number(Token& t, bool) {
    std::size_t start = pos_;
    Loc at = here();
    std::string digits;
    while (std::isdigit(static_cast<unsigned char>(peek())) || peek() == '_') {
      if (peek() != '_') digits += peek();
      advance();
    }
    if (peek() == '#') {
      unsigned base = static_cast<unsigned>(std::strtoul(digits.c_str(), nullptr, 10));
      advance();
      if (base != 2 && base != 8 && base != 16) {
        while (is_ident_char(peek())) advance();
        return bad_number(t, at);
      }
      unsigned __int128 v = 0;
      bool ok = true, any = false;
      while (is_ident_char(peek())) {
        char c = peek();
        advance();
        if (c == '_') continue;
        int d = std::isdigit(static_cast<unsigned char>(c)) ? c - '0'
                : std::isxdigit(static_cast<unsigned char>(c)) ? std::toupper(c) - 'A' + 10
                                                               : 99;
        if (d >= static_cast<int>(base)) ok = false;
        v = v * base + static_cast<unsigned>(d < 99 ? d : 0);
        if (v > (static_cast<unsigned __int128>(1) << 64)) ok = false;
        any = true;
      }
      if (!ok || !any) return bad_number(t, at);
      t.kind = Tok::Integer;
      t.ivalue = v;
      t.spelling = src_.substr(start, pos_ - start);
      return true;
    }
    bool real = false;
    std::string text = digits;
    if (peek() == '.' && std::isdigit(static_cast<unsigned char>(peek(1)))) {
      real = true;
      text += '.';
      advance();
      while (std::isdigit(static_cast<unsigned char>(peek())) || peek() == '_') {
        if (peek() != '_') text += peek();
        advance();
      }
    }
    if ((peek() == 'E' || peek() == 'e') &&
        (std::isdigit(static_cast<unsigned char>(peek(1))) ||
         ((peek(1) == '-' || peek(1) == '+') && std::isdigit(static_cast<unsigned char>(peek(2)))))) {
      real = true;
      text += 'e';
      advance();
      if (peek() == '-' || peek() == '+') {
        text += peek();
        advance();
      }
      while (std::isdigit(static_cast<unsigned char>(peek())) || peek() == '_') {
        if (peek() != '_') text += peek();
        advance();
      }
    }
    if (is_ident_char(peek())) {
      while (is_ident_char(peek())) advance();
      return bad_number(t, at);
    }
    t.spelling = src_.substr(start, pos_ - start);
    if (real) {
      t.kind = Tok::Real;
      t.rvalue = std::strtod(text.c_str(), nullptr);
      if (!std::isfinite(t.rvalue)) return bad_number(t, at);
      return true;
    }
    unsigned __int128 v = 0;
    for (char c : digits) {
      v = v * 10 + static_cast<unsigned>(c - '0');
      if (v > (static_cast<unsigned __int128>(1) << 64)) return bad_number(t, at);
    }
    t.kind = Tok::Integer;
    t.ivalue = v;
    return true;
  }

  // A malformed number is reported once and still becomes a token (0), so the parser goes on quietly.
  bool bad_number(Token& t, Loc at) {
    diags_.error(at, "invalid numeric literal");
    t.kind = Tok::Integer;
    t.ivalue = 0;
    t.spelling = "0";
    return true;
  }

  bool lex_string(Token& t, char quote) {
    Loc at = here();
    advance();
    std::string value;
    for (;;) {
      if (pos_ >= src_.size() || peek() == '\n') {
        diags_.error(at, "unterminated string literal");
        break;  // the token still stands, so the parser reports nothing more about it
      }
      char c = peek();
      if (c == quote && peek(1) == quote) {
        // SQL/Pascal's doubled quote: read as the quote it means, reported with the standard spelling.
        diags_.error(here(), std::string("a doubled quote inside a string is not IEC 61131-3; write $") + quote +
                                 " (e.g. 'it$'s')");
        value += quote;
        advance(2);
        continue;
      }
      if (c == quote) {
        advance();
        break;
      }
      if (c == '$') {
        char e = peek(1);
        advance(2);
        switch (std::toupper(static_cast<unsigned char>(e))) {
          case '$': value += '$'; break;
          case '\'': value += '\''; break;
          case '"': value += '"'; break;
          case 'L': case 'N': value += '\n'; break;
          case 'P': value += '\f'; break;
          case 'R': value += '\r'; break;
          case 'T': value += '\t'; break;
          default:
            if (quote == '"' && std::isxdigit(static_cast<unsigned char>(e)) &&
                std::isxdigit(static_cast<unsigned char>(peek())) && std::isxdigit(static_cast<unsigned char>(peek(1))) &&
                std::isxdigit(static_cast<unsigned char>(peek(2)))) {
              // WSTRING: $ and four hex digits, one UTF-16 code unit (kept as UTF-8 in the token)
              char h[5] = {e, peek(), peek(1), peek(2), 0};
              append_utf8(value, static_cast<uint32_t>(std::strtol(h, nullptr, 16)));
              advance(3);
            } else if (quote == '\'' && std::isxdigit(static_cast<unsigned char>(e)) &&
                       std::isxdigit(static_cast<unsigned char>(peek()))) {
              char h[3] = {e, peek(), 0};
              value += static_cast<char>(std::strtol(h, nullptr, 16));
              advance();
            } else {
              diags_.error(Loc{file_, line_, col_ > 2 ? col_ - 2 : 1}, "invalid escape sequence in string");
            }
        }
        continue;
      }
      value += c;
      advance();
    }
    t.kind = quote == '\'' ? Tok::String : Tok::WString;
    t.text = value;
    return true;
  }

  bool lex_direct(Token& t) {
    Loc at = here();
    advance();
    std::size_t start = pos_;
    char area = static_cast<char>(std::toupper(static_cast<unsigned char>(peek())));
    if (area != 'I' && area != 'Q' && area != 'M') {
      diags_.error(at, "invalid character '%'");
      return false;
    }
    advance();
    while (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '.' || peek() == '*') advance();
    t.kind = Tok::DirectAddr;
    t.text = upper(src_.substr(start, pos_ - start));
    return true;
  }
};

}  // namespace

bool is_keyword(const std::string& up) { return keyword_set().count(up) != 0; }

bool parse_duration(const std::string& body_in, int64_t& ns) {
  std::string body;
  for (char c : body_in)
    if (c != '_') body += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  bool neg = false;
  std::size_t i = 0;
  if (i < body.size() && (body[i] == '-' || body[i] == '+')) {
    neg = body[i] == '-';
    ++i;
  }
  if (i >= body.size()) return false;
  // Whole numbers of a unit add up exactly; only a fractional part (T#1.5s) goes through long double.
  __int128 whole = 0;
  long double frac = 0;
  // Units must appear in decreasing order: d h m s ms us ns.
  int last_rank = -1;
  while (i < body.size()) {
    std::size_t j = i;
    while (j < body.size() && (std::isdigit(static_cast<unsigned char>(body[j])) || body[j] == '.')) ++j;
    if (j == i) return false;
    std::string num = body.substr(i, j - i);
    if (num.find('.') != num.rfind('.')) return false;
    std::size_t k = j;
    while (k < body.size() && std::isalpha(static_cast<unsigned char>(body[k]))) ++k;
    std::string unit = body.substr(j, k - j);
    static const struct { const char* u; int64_t scale; int rank; } units[] = {
        {"d", 86400000000000LL, 0}, {"h", 3600000000000LL, 1}, {"m", 60000000000LL, 2}, {"s", 1000000000LL, 3},
        {"ms", 1000000LL, 4},       {"us", 1000LL, 5},         {"ns", 1LL, 6}};
    bool found = false;
    for (const auto& u : units) {
      if (unit == u.u) {
        if (u.rank <= last_rank) return false;
        last_rank = u.rank;
        std::size_t dot = num.find('.');
        std::string ip = num.substr(0, dot);
        if (ip.size() > 20) return false;
        __int128 iv = 0;
        for (char c : ip) iv = iv * 10 + (c - '0');
        whole += iv * u.scale;
        if (whole > static_cast<__int128>(INT64_MAX)) return false;
        if (dot != std::string::npos) frac += std::strtold(("0" + num.substr(dot)).c_str(), nullptr) * u.scale;
        found = true;
      }
    }
    if (!found) return false;
    i = k;
  }
  __int128 total = whole + static_cast<__int128>(std::llround(static_cast<double>(frac)));
  if (total > static_cast<__int128>(INT64_MAX)) return false;
  ns = static_cast<int64_t>(total);
  if (neg) ns = -ns;
  return true;
}

// The parser is the support library's (deltaplc-runtime reads typed values with the same one).
std::size_t parse_date_literal(char kind, const std::string& s, std::size_t at, int64_t& ns, std::string& why) {
  const iec::DateText r = iec::parse_date_text(kind, s.data() + at, at <= s.size() ? s.size() - at : 0);
  if (r.error == iec::DateTextError::Day) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "the day must be 1..%u in %04lld-%02u", r.days_in_month,
                  static_cast<long long>(r.year), r.month);
    why = buf;
  } else if (r.error != iec::DateTextError::None) {
    why = iec::date_text_error(r.error);
  } else {
    ns = r.ns;
  }
  return r.used;
}

std::vector<Token> lex(const SourceManager& sm, uint32_t file, Diagnostics& diags,
                       std::vector<Comment>* comments) {
  return Lexer(sm, file, diags, comments).run();
}

const char* tok_name(Tok t) {
  switch (t) {
    case Tok::End: return "end of file";
    case Tok::Identifier: return "identifier";
    case Tok::Keyword: return "keyword";
    case Tok::Integer: return "integer literal";
    case Tok::Real: return "real literal";
    case Tok::String: return "string literal";
    case Tok::WString: return "wide string literal";
    case Tok::Time: return "time literal";
    case Tok::TypedPrefix: return "typed literal";
    case Tok::DirectAddr: return "direct address";
    case Tok::Assign: return "':='";
    case Tok::OutAssign: return "'=>'";
    case Tok::Colon: return "':'";
    case Tok::Semicolon: return "';'";
    case Tok::Comma: return "','";
    case Tok::Dot: return "'.'";
    case Tok::DotDot: return "'..'";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::LBracket: return "'['";
    case Tok::RBracket: return "']'";
    case Tok::Plus: return "'+'";
    case Tok::Minus: return "'-'";
    case Tok::Star: return "'*'";
    case Tok::Slash: return "'/'";
    case Tok::Power: return "'**'";
    case Tok::Amp: return "'&'";
    case Tok::Eq: return "'='";
    case Tok::Neq: return "'<>'";
    case Tok::Lt: return "'<'";
    case Tok::Le: return "'<='";
    case Tok::Gt: return "'>'";
    case Tok::Ge: return "'>='";
    case Tok::Caret: return "'^'";
    case Tok::Hash: return "'#'";
  }
  return "token";
}

std::string describe(const Token& t) {
  switch (t.kind) {
    case Tok::Identifier: return "identifier '" + t.text + "'";
    case Tok::Keyword: return "'" + t.text + "'";
    case Tok::Integer:
    case Tok::Real:
    case Tok::Time: return "'" + t.spelling + "'";
    default: return tok_name(t.kind);
  }
}

}  // namespace stc
