#include "stage2_parser/printer.hpp"

#include "common/utf8.hpp"

#include <algorithm>
#include <cstdio>

namespace stc {

namespace {

std::string u128_to_string(unsigned __int128 v) {
  if (v == 0) return "0";
  std::string s;
  while (v > 0) {
    s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(v % 10)));
    v /= 10;
  }
  return s;
}

std::string quote(const std::string& s, bool wide) {
  char q = wide ? '"' : '\'';
  std::string out(1, q);
  if (wide) {
    // a WSTRING's value is UTF-8 (stage 1): printable ASCII as it is, the rest as $XXXX code units
    for (char16_t c : utf8_to_utf16(s)) {
      if (c == u'$') out += "$$";
      else if (c == u'"') out += "$\"";
      else if (c >= 0x20 && c < 0x7f) out += static_cast<char>(c);
      else {
        char buf[8];
        std::snprintf(buf, sizeof buf, "$%04X", static_cast<unsigned>(c));
        out += buf;
      }
    }
    return out + q;
  }
  for (char c : s) {
    unsigned char uc = static_cast<unsigned char>(c);
    if (c == '$') out += "$$";
    else if (c == q) out += std::string("$") + q;
    else if (c == '\n') out += "$N";
    else if (c == '\t') out += "$T";
    else if (c == '\r') out += "$R";
    else if (c == '\f') out += "$P";
    else if (uc < 0x20 || uc >= 0x7f) {
      char buf[4];
      std::snprintf(buf, sizeof buf, "$%02X", uc);
      out += buf;
    } else out += c;
  }
  out += q;
  return out;
}

std::string args_text(const std::vector<Arg>& args) {
  std::string s;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i) s += ", ";
    const Arg& a = args[i];
    if (!a.name.empty()) {
      if (a.negated) s += "NOT ";
      s += a.name + (a.is_output ? " => " : " := ");
    }
    s += print_expr(a.value);
  }
  return s;
}

bool before(const Loc& a, const Loc& b) { return a.line < b.line || (a.line == b.line && a.col < b.col); }
bool same(const Loc& a, const Loc& b) { return a.line == b.line && a.col == b.col; }

// Comments are re-attached by position. Every code line is tagged with the location of its first
// source token; the lines of a unit cover its tokens in source order. Before a line tagged `at` is
// written, each comment located before `at` is placed:
//   * a comment that stood on its own line and is directly followed by the token `at` leads that line
//     (own line, same indentation; one level deeper before END_…/ELSE/ELSIF/UNTIL, as it closes a body);
//   * any other (it trailed code, or stood inside a construct that prints on one line, such as a
//     multi-line call) goes at the end of the previous code line, after the smallest enclosing statement
//     or declaration. Nothing may follow a `//` comment on its line, so a later one goes on the next line.
// Every comment is placed exactly once and in source order; what is left at the end follows the last line.
class Printer {
 public:
  explicit Printer(const std::vector<Comment>& comments) : comments_(comments) {}

  std::string out;
  int indent = 0;

  // A code line whose first token is at `at` (line 0: a line with no source token of its own).
  void line(const std::string& s, Loc at = {}, bool closer = false) {
    if (at.line) place_comments_before(at, indent + (closer ? 1 : 0));
    if (rows_) rows_->push_back({out.size(), static_cast<std::size_t>(indent) * 4 + s.size()});
    spaces(indent);
    out += s;
    out += '\n';
    code_end_ = out.size() - 1;
    code_has_line_comment_ = false;
    own_comment_last_ = false;
  }
  void blank() {
    out += '\n';
    own_comment_last_ = false;
  }
  void finish() {
    while (next_ < comments_.size()) {
      const Comment& c = comments_[next_++];
      place(c, c.own_line && c.next.line == 0, 0);
    }
  }

  std::string init_text(const Initializer* in) {
    if (!in) return "";
    switch (in->kind) {
      case InitKind::Expr: return print_expr(in->expr);
      case InitKind::Array: {
        std::string s = "[";
        for (std::size_t i = 0; i < in->items.size(); ++i) {
          if (i) s += ", ";
          const auto& it = in->items[i];
          if (it.repeat) s += print_expr(it.repeat) + "(" + init_text(it.value) + ")";
          else s += init_text(it.value);
        }
        return s + "]";
      }
      case InitKind::Struct: {
        std::string s = "(";
        for (std::size_t i = 0; i < in->fields.size(); ++i) {
          if (i) s += ", ";
          s += in->fields[i].name + " := " + init_text(in->fields[i].value);
        }
        return s + ")";
      }
    }
    return "";
  }

  void var_decl(const VarDecl* v) {
    std::string s = v->name;
    if (!v->located.empty()) s += " AT %" + v->located;
    if (v->type->kind == TypeSpecKind::Struct) {
      line(s + " :", v->loc);
      ++indent;
      struct_spec(v->type, ";");
      --indent;
      return;
    }
    s += " : " + print_type_spec(v->type);
    if (v->init) s += " := " + init_text(v->init);
    line(s + ";", v->loc);
  }

  void struct_spec(const TypeSpec* t, const std::string& after_end) {
    line("STRUCT", t->loc);
    ++indent;
    Rows rows, *outer = rows_;
    rows_ = &rows;
    for (const VarDecl* m : t->members) var_decl(m);
    --indent;
    rows_ = outer;
    line("END_STRUCT" + after_end, t->end_loc, true);
    align(rows);
  }

  void var_block(const VarBlock* b) {
    std::string head = section_keyword(b->section);
    if (b->constant) head += " CONSTANT";
    if (b->retain) head += " RETAIN";
    if (b->non_retain) head += " NON_RETAIN";
    line(head, b->loc);
    ++indent;
    Rows rows, *outer = rows_;
    rows_ = &rows;
    for (const VarDecl* v : b->vars) var_decl(v);
    --indent;
    rows_ = outer;
    line("END_VAR", b->end_loc, true);
    align(rows);
  }

  void body(const std::vector<Stmt*>& stmts) {
    ++indent;
    for (const Stmt* s : stmts) stmt(s);
    --indent;
  }

  void stmt(const Stmt* s) {
    switch (s->kind) {
      case StmtKind::Assign: line(print_expr(s->lhs) + " := " + print_expr(s->rhs) + ";", s->loc); break;
      case StmtKind::Call: line(print_expr(s->call) + ";", s->loc); break;
      case StmtKind::If:
        for (std::size_t i = 0; i < s->branches.size(); ++i) {
          line(std::string(i == 0 ? "IF " : "ELSIF ") + print_expr(s->branches[i].cond) + " THEN",
               s->branches[i].loc, i > 0);
          body(s->branches[i].body);
        }
        if (s->has_else) {
          line("ELSE", s->else_loc, true);
          body(s->else_body);
        }
        line("END_IF;", s->end_loc, true);
        break;
      case StmtKind::Case:
        line("CASE " + print_expr(s->selector) + " OF", s->loc);
        ++indent;
        for (const CaseBranch& b : s->cases) {
          std::string labels;
          for (std::size_t i = 0; i < b.labels.size(); ++i) {
            if (i) labels += ", ";
            labels += print_expr(b.labels[i].lo);
            if (b.labels[i].hi) labels += ".." + print_expr(b.labels[i].hi);
          }
          line(labels + ":", b.loc);
          body(b.body);
        }
        --indent;
        if (s->has_else) {
          line("ELSE", s->else_loc, true);
          body(s->else_body);
        }
        line("END_CASE;", s->end_loc, true);
        break;
      case StmtKind::For: {
        std::string h = "FOR " + print_expr(s->var) + " := " + print_expr(s->from) + " TO " + print_expr(s->to);
        if (s->by) h += " BY " + print_expr(s->by);
        line(h + " DO", s->loc);
        body(s->body);
        line("END_FOR;", s->end_loc, true);
        break;
      }
      case StmtKind::While:
        line("WHILE " + print_expr(s->cond) + " DO", s->loc);
        body(s->body);
        line("END_WHILE;", s->end_loc, true);
        break;
      case StmtKind::Repeat:
        line("REPEAT", s->loc);
        body(s->body);
        line("UNTIL " + print_expr(s->cond), s->else_loc, true);
        line("END_REPEAT;", s->end_loc, true);
        break;
      case StmtKind::Exit: line("EXIT;", s->loc); break;
      case StmtKind::Continue: line("CONTINUE;", s->loc); break;
      case StmtKind::Return: line("RETURN;", s->loc); break;
      case StmtKind::Empty: line(";", s->loc); break;
    }
  }

  void pou(const Pou* p) {
    const char* kw = p->kind == PouKind::Function ? "FUNCTION" : p->kind == PouKind::FunctionBlock
                                                                     ? "FUNCTION_BLOCK"
                                                                     : "PROGRAM";
    std::string head = std::string(kw) + " " + p->name;
    if (p->result) head += " : " + print_type_spec(p->result);
    line(head, p->kw_loc);
    for (const VarBlock* b : p->blocks) var_block(b);
    body(p->body);
    line(std::string("END_") + kw, p->end_loc, true);
    blank();
  }

  void type_decl(const TypeDecl* t) {
    if (t->opens_block) line("TYPE", t->block_loc);
    ++indent;
    std::string init = t->init ? " := " + init_text(t->init) : "";
    if (t->spec->kind == TypeSpecKind::Struct) {
      line(t->name + " :", t->loc);
      ++indent;
      struct_spec(t->spec, init + ";");
      --indent;
    } else if (t->spec->kind == TypeSpecKind::Enum && has_comment_inside(t->spec->loc, t->spec->end_loc)) {
      // An enumeration with comments among its values prints one value per line, so that each
      // value keeps its comment.
      line(t->name + " : " + (t->spec->name.empty() ? "" : t->spec->name + " ") + "(", t->loc);
      ++indent;
      for (std::size_t i = 0; i < t->spec->values.size(); ++i) {
        const EnumValue& v = t->spec->values[i];
        std::string s = v.name;
        if (v.value) s += " := " + print_expr(v.value);
        line(s + (i + 1 < t->spec->values.size() ? "," : ""), v.loc);
      }
      --indent;
      line(")" + init + ";", t->spec->end_loc, true);
    } else {
      line(t->name + " : " + print_type_spec(t->spec) + init + ";", t->loc);
    }
    --indent;
    if (t->closes_block) {
      line("END_TYPE", t->block_end_loc, true);
      blank();
    }
  }

  void resource_body(const Resource* r) {
    for (const VarBlock* b : r->globals) var_block(b);
    for (const TaskDecl* t : r->tasks) {
      std::string s = "TASK " + t->name + "(";
      bool first = true;
      auto add = [&](const char* k, const Expr* e) {
        if (!e) return;
        if (!first) s += ", ";
        s += std::string(k) + " := " + print_expr(e);
        first = false;
      };
      add("SINGLE", t->single);
      add("INTERVAL", t->interval);
      add("PRIORITY", t->priority);
      line(s + ");", t->kw_loc);
    }
    for (const ProgramConfig* p : r->programs) {
      std::string s = std::string("PROGRAM ") + (p->retain ? "RETAIN " : "") + p->name;
      if (!p->task.empty()) s += " WITH " + p->task;
      s += " : " + p->type;
      if (!p->args.empty()) s += "(" + args_text(p->args) + ")";
      line(s + ";", p->kw_loc);
    }
  }

  void config(const Configuration* c) {
    line("CONFIGURATION " + c->name, c->kw_loc);
    ++indent;
    for (const VarBlock* b : c->globals) var_block(b);
    bool single = c->resources.size() == 1 && c->resources[0]->name.empty();
    for (const Resource* r : c->resources) {
      if (single) {
        resource_body(r);
        continue;
      }
      line("RESOURCE " + r->name + (r->on.empty() ? "" : " ON " + r->on), r->kw_loc);
      ++indent;
      resource_body(r);
      --indent;
      line("END_RESOURCE", r->end_loc, true);
    }
    --indent;
    line("END_CONFIGURATION", c->end_loc, true);
    blank();
  }

  void test(const TestBlock* t) {
    const char* kw = t->kind == TestBlockKind::Test ? "TEST" : t->kind == TestBlockKind::Setup ? "SETUP" : "TEARDOWN";
    line(std::string(kw) + (t->kind == TestBlockKind::Test ? " " + quote(t->name, false) : ""), t->loc);
    ++indent;
    for (const VarBlock* b : t->blocks) var_block(b);
    --indent;
    body(t->body);
    line(std::string("END_") + kw, t->end_loc, true);
    blank();
  }

 private:
  static constexpr std::size_t kTrailGap = 2;  // spaces between code and a trailing comment
  // The lines of a VAR block or STRUCT (offset in `out`, length of the code) whose trailing comments
  // are aligned in one column, as st_lib writes its unit comments. Collected while printing the block;
  // aligned once the closing line has placed the last of them.
  using Rows = std::vector<std::pair<std::size_t, std::size_t>>;
  Rows* rows_ = nullptr;

  void align(const Rows& rows) {
    auto trails = [&](const std::pair<std::size_t, std::size_t>& r) { return out[r.first + r.second] == ' '; };
    std::size_t width = 0;
    for (const auto& r : rows)
      if (trails(r)) width = std::max(width, r.second);
    std::size_t added = 0;
    for (auto r = rows.rbegin(); r != rows.rend(); ++r) {
      if (!trails(*r) || r->second == width) continue;
      out.insert(r->first + r->second, width - r->second, ' ');
      added += width - r->second;
    }
    if (code_end_ != std::string::npos) code_end_ += added;
  }
  const std::vector<Comment>& comments_;
  std::size_t next_ = 0;                        // the first comment not placed yet
  std::size_t code_end_ = std::string::npos;    // the '\n' that ends the last code line in `out`
  bool code_has_line_comment_ = false;          // that line ends with a `//` comment
  bool own_comment_last_ = false;               // `out` ends with a comment on its own line

  void spaces(int n) { out.append(static_cast<std::size_t>(n) * 4, ' '); }

  void place_comments_before(const Loc& at, int own_indent) {
    while (next_ < comments_.size() && before(comments_[next_].loc, at)) {
      const Comment& c = comments_[next_++];
      place(c, c.own_line && same(c.next, at), own_indent);
    }
  }

  void place(const Comment& c, bool leading, int own_indent) {
    if (!leading && code_end_ != std::string::npos) {
      std::string ins = code_has_line_comment_ ? "\n" + std::string(static_cast<std::size_t>(own_indent) * 4, ' ')
                                               : std::string(kTrailGap, ' ');
      ins += c.text;
      out.insert(code_end_, ins);
      code_end_ += ins.size();
      code_has_line_comment_ = c.line_comment;
      return;
    }
    if (c.joined && own_comment_last_) {  // `(* a *) (* b *)` on one line stays so
      out.pop_back();
      out += ' ';
    } else {
      if (c.blank_before && !out.empty() && out.compare(out.size() - std::min<std::size_t>(2, out.size()),
                                                        std::string::npos, "\n\n") != 0)
        out += '\n';
      spaces(own_indent);
    }
    out += c.text;
    out += '\n';
    own_comment_last_ = true;
    if (c.blank_after) blank();
  }

  bool has_comment_inside(const Loc& from, const Loc& to) const {
    for (std::size_t i = next_; i < comments_.size() && before(comments_[i].loc, to); ++i)
      if (before(from, comments_[i].loc)) return true;
    return false;
  }
};

}  // namespace

std::string print_type_spec(const TypeSpec* t) {
  if (!t) return "?";
  switch (t->kind) {
    case TypeSpecKind::Named: return t->name;
    case TypeSpecKind::String: return t->length ? t->name + "[" + print_expr(t->length) + "]" : t->name;
    case TypeSpecKind::Array: {
      std::string s = "ARRAY[";
      for (std::size_t i = 0; i < t->dims.size(); ++i) {
        if (i) s += ", ";
        s += print_expr(t->dims[i].lo) + ".." + print_expr(t->dims[i].hi);
      }
      return s + "] OF " + print_type_spec(t->elem);
    }
    case TypeSpecKind::Subrange: return t->name + "(" + print_expr(t->lo) + ".." + print_expr(t->hi) + ")";
    case TypeSpecKind::Enum: {
      std::string s = t->name.empty() ? "(" : t->name + " (";
      for (std::size_t i = 0; i < t->values.size(); ++i) {
        if (i) s += ", ";
        s += t->values[i].name;
        if (t->values[i].value) s += " := " + print_expr(t->values[i].value);
      }
      return s + ")";
    }
    case TypeSpecKind::Struct: return "STRUCT ... END_STRUCT";
  }
  return "?";
}

std::string print_expr(const Expr* e) {
  if (!e) return "?";
  switch (e->kind) {
    case ExprKind::IntLit: return u128_to_string(e->ival);
    case ExprKind::RealLit: return e->text;
    case ExprKind::BoolLit: return e->bval ? "TRUE" : "FALSE";
    case ExprKind::StringLit: return quote(e->text, e->wide);
    case ExprKind::TimeLit: return e->text;
    case ExprKind::TypedLit: return e->text + "#" + print_expr(e->lhs);
    case ExprKind::Name: return e->text;
    case ExprKind::Member: return print_expr(e->lhs) + "." + e->text;
    case ExprKind::Index: {
      std::string s = print_expr(e->lhs) + "[";
      for (std::size_t i = 0; i < e->indices.size(); ++i) {
        if (i) s += ", ";
        s += print_expr(e->indices[i]);
      }
      return s + "]";
    }
    case ExprKind::Call: return print_expr(e->lhs) + "(" + args_text(e->args) + ")";
    case ExprKind::Unary: {
      // Unary operands that are themselves binary are parenthesised by the parser (Paren nodes).
      const char* op = e->unop == UnOp::Neg ? "-" : e->unop == UnOp::Plus ? "+" : "NOT ";
      std::string inner = print_expr(e->lhs);
      // `- -x` must not print as `--x`
      if (e->unop != UnOp::Not && e->lhs->kind == ExprKind::Unary) return std::string(op) + " " + inner;
      return op + inner;
    }
    case ExprKind::Binary:
      // Binary trees print without parentheses: the parser keeps explicit parentheses as Paren nodes,
      // and precedence/left-associativity reproduce the same tree. Right operands of equal precedence
      // can only come from Paren nodes, so no parentheses need adding.
      return print_expr(e->lhs) + " " + binop_text(e->binop) + " " + print_expr(e->rhs);
    case ExprKind::Paren: return "(" + print_expr(e->lhs) + ")";
  }
  return "?";
}

std::string print_unit(const CompilationUnit& cu) {
  Printer p(cu.comments);
  for (const auto& item : cu.items) {
    switch (item.kind) {
      case CompilationUnit::ItemKind::Type: p.type_decl(static_cast<const TypeDecl*>(item.ptr)); break;
      case CompilationUnit::ItemKind::Pou: p.pou(static_cast<const Pou*>(item.ptr)); break;
      case CompilationUnit::ItemKind::Globals:
        p.var_block(static_cast<const VarBlock*>(item.ptr));
        p.blank();
        break;
      case CompilationUnit::ItemKind::Config: p.config(static_cast<const Configuration*>(item.ptr)); break;
      case CompilationUnit::ItemKind::Test: p.test(static_cast<const TestBlock*>(item.ptr)); break;
    }
  }
  p.finish();
  return p.out;
}

}  // namespace stc
