// Shared helpers of the parser tests: parse a source held in memory, and render an expression tree as
// an S-expression so that tests can check its shape independently of the printer.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "stage2_parser/parser.hpp"
#include "stage2_parser/printer.hpp"

namespace stc::test {

// Diagnostics refer to the SourceManager, so a parse result lives on the heap and never moves.
struct Parsed {
  SourceManager sm;
  Diagnostics diags{sm};
  Ast ast;
  CompilationUnit* cu = nullptr;

  std::vector<const Diagnostic*> of(Severity s) const {
    std::vector<const Diagnostic*> out;
    for (const Diagnostic& d : diags.all())
      if (d.severity == s) out.push_back(&d);
    return out;
  }
  std::vector<const Diagnostic*> errors() const { return of(Severity::Error); }
  std::vector<uint32_t> error_lines() const {
    std::vector<uint32_t> out;
    for (const Diagnostic* d : errors()) out.push_back(d->loc.line);
    return out;
  }
  std::string all_messages() const {
    std::string s;
    for (const Diagnostic& d : diags.all()) s += diags.render(d);
    return s;
  }
};

inline std::unique_ptr<Parsed> parse_text(const std::string& text, bool tests = false,
                                          const std::string& path = "test.st", bool comments = false) {
  auto p = std::make_unique<Parsed>();
  uint32_t id = p->sm.add(path, text);
  ParseOptions o;
  o.allow_tests = tests;
  o.keep_comments = comments;
  p->cu = parse(p->ast, p->sm, id, p->diags, o);
  return p;
}

// `x := <expr>;` inside a program; returns the right-hand side (nullptr on a parse error).
struct ParsedExpr {
  std::unique_ptr<Parsed> parsed;
  const Expr* expr = nullptr;
};
inline ParsedExpr parse_expr(const std::string& expr) {
  ParsedExpr r;
  r.parsed = parse_text("PROGRAM P\nx := " + expr + ";\nEND_PROGRAM\n");
  const CompilationUnit* cu = r.parsed->cu;
  if (cu && cu->pous.size() == 1 && cu->pous[0]->body.size() == 1 && cu->pous[0]->body[0]->kind == StmtKind::Assign)
    r.expr = cu->pous[0]->body[0]->rhs;
  return r;
}

inline std::string sx(const Expr* e);

inline std::string sx_args(const std::vector<Arg>& args) {
  std::string s;
  for (const Arg& a : args) {
    s += " ";
    if (!a.name.empty()) s += std::string(a.negated ? "NOT " : "") + a.name + (a.is_output ? "=>" : ":=");
    s += sx(a.value);
  }
  return s;
}

// Fully parenthesised prefix form: (+ 1 (* 2 3)), (neg x), (. a b), ([] a i), (call f 1 n:=2), (() x) for
// explicit parentheses.
inline std::string sx(const Expr* e) {
  if (!e) return "<null>";
  switch (e->kind) {
    case ExprKind::IntLit: {
      std::string s;
      unsigned __int128 v = e->ival;
      do {
        s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(v % 10)));
        v /= 10;
      } while (v);
      return s;
    }
    case ExprKind::RealLit: return e->text;
    case ExprKind::BoolLit: return e->bval ? "TRUE" : "FALSE";
    case ExprKind::StringLit: return (e->wide ? "\"" : "'") + e->text + (e->wide ? "\"" : "'");
    case ExprKind::TimeLit: return e->text;
    case ExprKind::TypedLit: return "(# " + e->text + " " + sx(e->lhs) + ")";
    case ExprKind::Name: return e->text;
    case ExprKind::Member: return "(. " + sx(e->lhs) + " " + e->text + ")";
    case ExprKind::Index: {
      std::string s = "([] " + sx(e->lhs);
      for (const Expr* i : e->indices) s += " " + sx(i);
      return s + ")";
    }
    case ExprKind::Call: return "(call " + sx(e->lhs) + sx_args(e->args) + ")";
    case ExprKind::Unary:
      return std::string("(") + (e->unop == UnOp::Neg ? "neg" : e->unop == UnOp::Plus ? "plus" : "not") + " " +
             sx(e->lhs) + ")";
    case ExprKind::Binary: return std::string("(") + binop_text(e->binop) + " " + sx(e->lhs) + " " + sx(e->rhs) + ")";
    case ExprKind::Paren: return "(() " + sx(e->lhs) + ")";
  }
  return "<?>";
}

}  // namespace stc::test
