// Checks that printing kept every comment in its place. Given an original text and its printed form:
//   * both hold the same comments (verbatim) in the same order, so the multisets are equal too;
//   * each comment stays next to the same code token:
//       - on its own line in the printed text: the token after it is the one that followed it in the
//         original (a leading comment still leads the same declaration or statement);
//       - after code: its printed line holds the word (identifier, keyword or literal) just before it in
//         the original (a trailing comment still trails the same code; one from inside a construct printed
//         on one line ends that line). When that word is not on the line of the token just before the
//         comment (`)` or `;` alone on a line), the word just after it may stand instead. A comment on the line after a trailing
//         `//` comment counts as trailing that code line (nothing may follow `//` on its line).
// Tokens compare by meaning (a number by value, `&` as AND), since the printer normalises spelling.
// The check is local: a trailing comment moved to another line that holds the same word (`a : INT; (* m *)`
// to `b : INT;`) would pass; the printer unit tests pin such layouts exactly.
#pragma once
#include <string>
#include <vector>

#include "common/diag.hpp"
#include "stage1_lexer/lexer.hpp"

namespace stc::test {

struct LexedComments {
  std::vector<Token> toks;
  std::vector<Comment> comments;
};

inline LexedComments lex_with_comments(const std::string& text) {
  SourceManager sm;
  Diagnostics diags(sm);
  LexedComments l;
  uint32_t id = sm.add("check.st", text);
  l.toks = lex(sm, id, diags, &l.comments);
  l.toks.pop_back();  // End
  return l;
}

inline bool loc_before(const Loc& a, const Loc& b) { return a.line < b.line || (a.line == b.line && a.col < b.col); }

inline bool is_word(const Token& t) {
  switch (t.kind) {
    case Tok::Identifier: case Tok::Keyword: case Tok::Integer: case Tok::Real: case Tok::String:
    case Tok::WString: case Tok::Time: case Tok::TypedPrefix: case Tok::DirectAddr: case Tok::Amp: return true;
    default: return false;
  }
}

inline std::string token_key(const Token& t) {
  switch (t.kind) {
    case Tok::Identifier: {
      std::string u = t.text;
      for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      return "id " + u;
    }
    case Tok::Keyword: return "kw " + t.text;
    case Tok::Amp: return "kw AND";
    case Tok::Integer:
    case Tok::Time: {
      std::string s;
      unsigned __int128 v = t.ivalue;
      do {
        s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(v % 10)));
        v /= 10;
      } while (v);
      return (t.kind == Tok::Time ? "time " : "int ") + s;
    }
    case Tok::Real: return "real " + std::to_string(t.rvalue);
    case Tok::String: case Tok::WString: return "str " + t.text;
    case Tok::TypedPrefix: return "typed " + t.text;
    case Tok::DirectAddr: return "at " + t.text;
    default: return tok_name(t.kind);
  }
}

// Index of the first token after `at` (toks.size() if none).
inline std::size_t token_after(const std::vector<Token>& toks, const Loc& at) {
  std::size_t lo = 0, hi = toks.size();
  while (lo < hi) {
    std::size_t mid = (lo + hi) / 2;
    if (loc_before(toks[mid].loc, at)) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

// Empty when the check passes, else a description of every violation.
inline std::string check_comments_kept(const std::string& original, const std::string& printed) {
  LexedComments a = lex_with_comments(original), b = lex_with_comments(printed);
  std::string err;
  std::vector<std::string> ta, tb;
  for (const Comment& c : a.comments) ta.push_back(c.text);
  for (const Comment& c : b.comments) tb.push_back(c.text);
  if (ta != tb) {
    err += "comments differ: " + std::to_string(ta.size()) + " in the original, " + std::to_string(tb.size()) +
           " printed\n";
    for (std::size_t i = 0; i < ta.size() || i < tb.size(); ++i)
      if (i >= ta.size() || i >= tb.size() || ta[i] != tb[i]) {
        err += "  first difference at comment " + std::to_string(i + 1) + ": " +
               (i < ta.size() ? ta[i] : "<none>") + " vs " + (i < tb.size() ? tb[i] : "<none>") + "\n";
        break;
      }
    return err;
  }
  for (std::size_t i = 0; i < a.comments.size(); ++i) {
    const Comment& o = a.comments[i];
    const Comment& p = b.comments[i];
    std::size_t on = token_after(a.toks, o.loc), pn = token_after(b.toks, p.loc);
    auto key_at = [](const std::vector<Token>& t, std::size_t k) { return k < t.size() ? token_key(t[k]) : "<eof>"; };
    bool ok = false;
    if (p.own_line) ok = key_at(a.toks, on) == key_at(b.toks, pn);
    uint32_t line = p.loc.line;
    bool trails = !p.own_line;
    if (!ok && p.own_line && i > 0) {  // on the line after a trailing `//` comment
      const Comment& q = b.comments[i - 1];
      if (q.line_comment && !q.own_line && q.loc.line + 1 == p.loc.line) {
        trails = true;
        line = q.loc.line;
      }
    }
    if (!ok && trails) {
      std::vector<std::string> near;
      bool prev_on_its_line = false;
      for (std::size_t k = on; k-- > 0;)
        if (is_word(a.toks[k])) {
          near.push_back(token_key(a.toks[k]));
          prev_on_its_line = a.toks[k].loc.line == a.toks[on - 1].loc.line;
          break;
        }
      for (std::size_t k = on; !prev_on_its_line && k < a.toks.size(); ++k)
        if (is_word(a.toks[k])) {
          near.push_back(token_key(a.toks[k]));
          break;
        }
      for (const Token& t : b.toks)
        if (t.loc.line == line)
          for (const std::string& n : near) ok = ok || token_key(t) == n;
    }
    if (!ok)
      err += "comment " + std::to_string(i + 1) + " at " + std::to_string(o.loc.line) + ":" +
             std::to_string(o.loc.col) + " moved away from its code (printed at line " +
             std::to_string(p.loc.line) + "): " + o.text + "\n";
  }
  return err;
}

}  // namespace stc::test
