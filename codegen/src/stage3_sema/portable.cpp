#include "stage3_sema/portable.hpp"

#include <cctype>
#include <cfloat>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <unordered_set>

#include "stage3_sema/types.hpp"

namespace stc {

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
std::string q(const std::string& s) { return "'" + s + "'"; }

// The standard functions and function blocks of IEC 61131-3 (2nd and 3rd editions), and names that a
// peer's library declares as functions or FBs by default (STruC++'s intrinsics and Annex E blocks,
// OSCAT's SCALE): an identifier spelled like one of these, in any case, is resolved as that function
// by STruC++ (and shadows it in matiec).
const std::unordered_set<std::string>& standard_names() {
  static const std::unordered_set<std::string> names = {
      // numeric, arithmetic, bit-shift, bitwise, selection, comparison
      "ABS", "SQRT", "LN", "LOG", "EXP", "SIN", "COS", "TAN", "ASIN", "ACOS", "ATAN", "ATAN2", "EXPT", "ADD",
      "SUB", "MUL", "DIV", "MOD", "MOVE", "SHL", "SHR", "ROL", "ROR", "AND", "OR", "XOR", "NOT", "SEL", "MAX",
      "MIN", "LIMIT", "MUX", "GT", "GE", "EQ", "LE", "LT", "NE", "TRUNC",
      // strings
      "LEN", "LEFT", "RIGHT", "MID", "CONCAT", "INSERT", "DELETE", "REPLACE", "FIND",
      // time and date
      "ADD_TIME", "SUB_TIME", "MUL_TIME", "DIV_TIME", "ADD_TOD_TIME", "ADD_DT_TIME", "SUB_DATE_DATE",
      "SUB_TOD_TIME", "SUB_TOD_TOD", "SUB_DT_TIME", "SUB_DT_DT", "CONCAT_DATE_TOD", "CONCAT_DATE",
      "CONCAT_TOD", "CONCAT_DT", "SPLIT_DATE", "SPLIT_TOD", "SPLIT_DT", "DAY_OF_WEEK",
      // standard function blocks
      "SR", "RS", "R_TRIG", "F_TRIG", "CTU", "CTD", "CTUD", "TP", "TON", "TOF", "LTP", "LTON", "LTOF",
      "CTU_INT", "CTU_DINT", "CTU_LINT", "CTU_UDINT", "CTU_ULINT", "CTD_INT", "CTD_DINT", "CTD_LINT",
      "CTD_UDINT", "CTD_ULINT", "CTUD_INT", "CTUD_DINT", "CTUD_LINT", "CTUD_UDINT", "CTUD_ULINT",
      // Annex E / peers' default libraries
      "RTC", "INTEGRAL", "DERIVATIVE", "PID", "RAMP", "HYSTERESIS", "SEMA", "SCALE", "ROUND", "NEG", "ADR",
      "SIZEOF", "MEMCPY", "LOWER_BOUND", "UPPER_BOUND", "CURRENT_DT", "TIME_TO_MS", "TIME_TO_S",
      "TIME_FROM_MS", "TIME_FROM_S",
  };
  return names;
}

bool elementary_name(const std::string& up) {
  static const std::unordered_set<std::string> t = {
      "BOOL", "SINT", "INT", "DINT", "LINT", "USINT", "UINT", "UDINT", "ULINT", "BYTE", "WORD", "DWORD", "LWORD",
      "REAL", "LREAL", "TIME", "LTIME", "DATE", "TIME_OF_DAY", "TOD", "DATE_AND_TIME", "DT", "STRING", "WSTRING",
      "CHAR", "WCHAR", "BCD", "ANY"};
  return t.count(up) != 0;
}

// `INT_TO_REAL`, `TO_INT`, `TRUNC_DINT`, `BCD_TO_INT`, …: the standard's conversion functions.
bool conversion_name(const std::string& up) {
  auto pos = up.find("_TO_");
  if (pos != std::string::npos) return elementary_name(up.substr(0, pos)) && elementary_name(up.substr(pos + 4));
  if (up.rfind("TO_", 0) == 0) return elementary_name(up.substr(3));
  if (up.rfind("TRUNC_", 0) == 0) return elementary_name(up.substr(6));
  return false;
}

// Builtin ids of stc's standard functions (stage3_sema/sema.hpp) whose type is chosen by their arguments.
bool overloaded(int b) {
  switch (static_cast<Builtin>(b)) {
    case Builtin::Abs: case Builtin::Sqrt: case Builtin::Ln: case Builtin::Log: case Builtin::Exp:
    case Builtin::Sin: case Builtin::Cos: case Builtin::Tan: case Builtin::Asin: case Builtin::Acos:
    case Builtin::Atan: case Builtin::Expt: case Builtin::Min: case Builtin::Max: case Builtin::Limit:
    case Builtin::Sel: case Builtin::Mux: case Builtin::Move: case Builtin::Add: case Builtin::Sub:
    case Builtin::Mul: case Builtin::Div: case Builtin::Mod: case Builtin::Shl: case Builtin::Shr:
    case Builtin::Rol: case Builtin::Ror: case Builtin::Trunc: return true;
    default: return false;
  }
}

// Arguments that decide an overloaded function's type (SEL's and MUX's selector does not; SHL's count does not).
std::vector<const Expr*> typing_args(const Expr* e) {
  std::vector<const Expr*> out;
  auto b = static_cast<Builtin>(e->builtin);
  for (std::size_t i = 0; i < e->args.size(); ++i) {
    if ((b == Builtin::Sel || b == Builtin::Mux) && i == 0) continue;
    if ((b == Builtin::Shl || b == Builtin::Shr || b == Builtin::Rol || b == Builtin::Ror || b == Builtin::Expt) && i > 0)
      continue;
    out.push_back(e->args[i].value);
  }
  return out;
}

// A literal without a type prefix, possibly signed or parenthesised or combined with other such literals.
bool untyped_literal(const Expr* e) {
  if (!e) return false;
  switch (e->kind) {
    case ExprKind::IntLit: case ExprKind::RealLit: return true;
    case ExprKind::Paren: case ExprKind::Unary: return untyped_literal(e->lhs);
    case ExprKind::Binary: return untyped_literal(e->lhs) && untyped_literal(e->rhs);
    default: return false;
  }
}

const Type* vt(const Type* t) { return t ? value_type(t) : nullptr; }

// `prefix` + `n` with its first letter upper case: 'f' + "scale" -> "fScale".
std::string prefixed(const std::string& prefix, std::string n) {
  if (!n.empty()) n[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(n[0])));
  return prefix + n;
}

// A declaration's type as written, for the suggested spelling.
std::string spelled(const TypeSpec* ts) {
  if (!ts) return "...";
  if (ts->kind == TypeSpecKind::Named) return ts->name;
  if (ts->kind == TypeSpecKind::String && !ts->length) return ts->wide ? "WSTRING" : "STRING";
  return "...";
}

bool comparable(const Type* t) {
  return t && t->kind != TypeKind::Error && t->kind != TypeKind::Void && t->is_elementary() && !t->is_untyped();
}

// The Beckhoff/CODESYS prefix of a variable of this type (st_lib's naming).
std::string var_prefix(const Type* t) {
  t = vt(t);
  if (!t) return "v";
  switch (t->kind) {
    case TypeKind::Bool: return "b";
    case TypeKind::Int: case TypeKind::Bits: return "n";
    case TypeKind::Real: return "f";
    case TypeKind::Time: return "t";
    case TypeKind::String: return "s";
    case TypeKind::Array: return "a";
    case TypeKind::Struct: return "st";
    case TypeKind::Enum: return "e";
    case TypeKind::FunctionBlock: return "fb";
    default: return "v";
  }
}

class Checker {
 public:
  Checker(const Ast& ast, const Project& proj, Diagnostics& d, const PortableOptions& o)
      : ast_(ast), proj_(proj), diags_(d), opts_(o) {
    for (const Type* t : proj_.enums)
      for (const EnumMember& m : t->values) enum_owners_[upper(m.name)].push_back(t->name);
  }

  int run() {
    auto order = [](const CompilationUnit* cu, int index) {
      bool types_only = cu->pous.empty() && cu->globals.empty() && cu->configs.empty();
      return types_only ? index : index + 1000000;
    };
    int index = 0;
    for (const CompilationUnit* cu : ast_.units) {
      ++index;
      for (const TypeDecl* td : cu->types) declared_at_[td] = Position{order(cu, index), td->loc.line, td->loc.col};
    }
    index = 0;
    for (const CompilationUnit* cu : ast_.units) {
      ++index;
      if (!cu->pous.empty() && cu->pous.front()->builtin) continue;  // the prelude
      unit_ = order(cu, index);
      unit(*cu);
    }
    return count_;
  }

 private:
  const Ast& ast_;
  const Project& proj_;
  Diagnostics& diags_;
  PortableOptions opts_;
  int count_ = 0;
  std::map<std::string, std::vector<std::string>> enum_owners_;  // upper-case value -> enumerations
  // Declaration order as a single-file compiler gets the sources: files that declare only data types
  // first (as scripts/portability-check.sh and Beremiz's PLCopen import put them), then the others, each
  // group in command-line order; then line and column.
  struct Position {
    int unit;  // types-only files: their place on the command line; others: that plus 1000000
    uint32_t line, col;
    bool operator<(const Position& o) const {
      return unit != o.unit ? unit < o.unit : line != o.line ? line < o.line : col < o.col;
    }
  };
  std::map<const TypeDecl*, Position> declared_at_;
  std::set<const TypeDecl*> reported_order_;
  int unit_ = 0;

  // A user type named before the TYPE that declares it, in the order the files are given: matiec reads
  // one file front to back (without -p every such use is an error; with -p still a TYPE naming a later
  // TYPE, 'invalid specification in structure element declaration'). Reported once per type.
  void type_order(const TypeSpec* ts) {
    if (!ts) return;
    if (ts->kind == TypeSpecKind::Named && ts->resolved && ts->resolved->decl) {
      const TypeDecl* td = ts->resolved->decl;
      auto it = declared_at_.find(td);
      if (it != declared_at_.end() && Position{unit_, ts->loc.line, ts->loc.col} < it->second &&
          reported_order_.insert(td).second)
        report(PortableCheck::TypeBeforeDecl, ts->loc,
               "type " + q(td->name) + " is used before its declaration" +
                   (it->second.unit == unit_ ? " (line " + std::to_string(it->second.line) + ")" : " (in a later file)") +
                   "; matiec reads one file front to back (a TYPE naming a later TYPE is rejected even with -p)",
               "declare " + q(td->name) + " first: its TYPE earlier, or its file (data types) earlier on the command line");
    }
    type_order(ts->elem);
    for (const VarDecl* m : ts->members) type_order(m->type);
  }

  void report(PortableCheck c, Loc loc, const std::string& what, const std::string& fix) {
    ++count_;
    std::string msg = what + "; portable: " + fix + " [portable:" + portable_check_name(c) + "]";
    if (opts_.as_error) diags_.error(loc, std::move(msg));
    else diags_.warning(loc, std::move(msg));
  }

  // ---------------------------------------------------------------- names
  void name(const std::string& n, Loc loc, const std::string& example) {
    std::string up = upper(n);
    if (!standard_names().count(up) && !conversion_name(up)) return;
    report(PortableCheck::StandardName, loc,
           q(n) + " is spelled like the standard or library function/function block " + up +
               " (names are case-insensitive; STruC++ resolves it as that function)",
           "another name, e.g. " + q(example));
  }

  void spec_names(const TypeSpec* ts) {
    if (!ts) return;
    for (const EnumValue& v : ts->values) {
      name(v.name, v.loc, v.name + "State");
      if (v.value)
        report(PortableCheck::EnumExplicitValue, v.value->loc,
               "enumeration value " + q(v.name) + " with an explicit value (3rd edition; matiec rejects it)",
               "an enumeration without values, or integer constants (VAR_GLOBAL CONSTANT)");
    }
    if (ts->kind == TypeSpecKind::Struct) {
      const VarDecl* prev = nullptr;
      for (const VarDecl* m : ts->members) {
        name(m->name, m->loc, m->name + "Value");
        if (prev && prev->type == m->type)
          shared_declaration(PortableCheck::StructSharedDecl, *prev, *m, "structure elements", "matiec rejects it",
                             "element");
        prev = m;
        spec_names(m->type);
      }
    }
    spec_names(ts->elem);
  }

  // `A, B : T;`: the parser gives both declarations the same TypeSpec.
  void shared_declaration(PortableCheck c, const VarDecl& prev, const VarDecl& v, const char* what, const char* peer,
                          const char* one) {
    report(c, v.loc, std::string(what) + " " + q(prev.name) + " and " + q(v.name) + " share one declaration (" + peer + ")",
           std::string("one ") + one + " per declaration, '" + prev.name + " : " + spelled(v.type) + "; " + v.name +
               " : " + spelled(v.type) + ";'");
  }

  void fb_array(const Type* t, Loc loc, const std::string& n) {
    if (t && t->kind == TypeKind::Array && t->elem && t->elem->is_pou_instance())
      report(PortableCheck::FbArray, loc, q(n) + " is an array of function block instances (matiec rejects it)",
             "separate instances, or a STRUCT of the data the instances hold");
  }

  void blocks(const std::vector<VarBlock*>& bs) {
    for (const VarBlock* b : bs) {
      const VarDecl* prev = nullptr;
      for (const VarDecl* v : b->vars) {
        const Type* t = v->sym ? v->sym->type : nullptr;
        name(v->name, v->loc, prefixed(var_prefix(t), v->name));
        spec_names(v->type);
        type_order(v->type);
        fb_array(t, v->loc, v->name);
        if (prev && prev->type == v->type && t && t->is_pou_instance())
          shared_declaration(PortableCheck::FbSharedDecl, *prev, *v, "function block instances", "matiec crashes on it",
                             "instance");
        prev = v;
        if (v->init && v->init->kind == InitKind::Expr && v->init->expr) {
          expr(v->init->expr);
          conversion(v->init->expr, t);
        }
      }
    }
  }

  void unit(const CompilationUnit& cu) {
    for (const Comment& c : cu.comments) comment(c);
    for (const TypeDecl* td : cu.types) {
      const Type* t = td->sym ? td->sym->type : nullptr;
      std::string prefix = t && t->kind == TypeKind::Enum ? "E_" : t && t->kind == TypeKind::Struct ? "ST_" : "T_";
      name(td->name, td->loc, prefix + td->name);
      spec_names(td->spec);
      type_order(td->spec);
      fb_array(t, td->loc, td->name);
    }
    for (const VarBlock* b : cu.globals)
      report(PortableCheck::GlobalList, b->loc,
             "VAR_GLOBAL outside a CONFIGURATION or RESOURCE (a CODESYS global variable list, not in the standard)",
             "declare the globals in the CONFIGURATION");
    blocks(cu.globals);
    for (const Configuration* c : cu.configs) {
      blocks(c->globals);
      for (const Resource* r : c->resources) blocks(r->globals);
    }
    for (const Pou* p : cu.pous) pou(*p);
  }

  void pou(const Pou& p) {
    const char* prefix = p.kind == PouKind::Function ? "F_" : p.kind == PouKind::FunctionBlock ? "FB_" : "PRG_";
    name(p.name, p.loc, prefix + p.name);
    blocks(p.blocks);
    if (p.kind == PouKind::Function) {
      bool constant_seen = false;
      for (const VarBlock* b : p.blocks) {
        if (b->section == VarSection::Var && b->constant) constant_seen = true;
        else if (b->section == VarSection::Var && constant_seen)
          report(PortableCheck::VarAfterConstant, b->loc,
                 "a VAR block after VAR CONSTANT in function " + q(p.name) +
                     " (matiec makes its variables constant too: 'Assignment to CONSTANT variables is not allowed')",
                 "the VAR CONSTANT block after the other blocks");
      }
    }
    if (p.kind == PouKind::Function) {
      bool has_input = false;
      for (const VarBlock* b : p.blocks)
        if ((b->section == VarSection::Input || b->section == VarSection::InOut) && !b->vars.empty()) has_input = true;
      if (!has_input)
        report(PortableCheck::ZeroInputFunction, p.loc,
               "function " + q(p.name) + " has no inputs (matiec rejects the call " + p.name + "())",
               "give it a VAR_INPUT, or make the value a constant or a FUNCTION_BLOCK output");
    }
    stmts(p.body);
  }

  // ---------------------------------------------------------------- statements
  void stmts(const std::vector<Stmt*>& body) {
    for (const Stmt* s : body) stmt(*s);
  }

  void stmt(const Stmt& s) {
    switch (s.kind) {
      case StmtKind::Assign:
        expr(s.lhs);
        expr(s.rhs);
        if (s.lhs) conversion(s.rhs, s.lhs->type);
        return;
      case StmtKind::Call: call_statement(s); return;
      case StmtKind::If:
        for (const IfBranch& b : s.branches) {
          expr(b.cond);
          stmts(b.body);
        }
        stmts(s.else_body);
        return;
      case StmtKind::Case:
        expr(s.selector);
        for (const CaseBranch& br : s.cases) {
          for (const CaseLabel& l : br.labels) {
            case_label(l.lo);
            case_label(l.hi);
          }
          stmts(br.body);
        }
        stmts(s.else_body);
        return;
      case StmtKind::For:
        expr(s.from);
        expr(s.to);
        expr(s.by);
        if (s.var) {
          conversion(s.from, s.var->type);
          conversion(s.to, s.var->type);
          conversion(s.by, s.var->type);
        }
        stmts(s.body);
        return;
      case StmtKind::While:
      case StmtKind::Repeat:
        expr(s.cond);
        stmts(s.body);
        return;
      case StmtKind::Continue:
        report(PortableCheck::Continue, s.loc, "CONTINUE (3rd edition; matiec rejects it)",
               "an IF around the rest of the loop body");
        return;
      case StmtKind::Exit:
      case StmtKind::Return:
      case StmtKind::Empty: return;
    }
  }

  void call_statement(const Stmt& s) {
    const Expr* e = s.call;
    if (!e) return;
    expr(e);
    bool function = (e->sym && e->sym->kind == SymKind::Pou && e->sym->pou &&
                     e->sym->pou->kind == PouKind::Function) ||
                    (e->builtin >= 0 && static_cast<Builtin>(e->builtin) < Builtin::AdvanceTime);
    std::string callee = e->lhs && e->lhs->kind == ExprKind::Name ? e->lhs->text : "fb";
    if (function && e->type && e->type->kind != TypeKind::Void)
      report(PortableCheck::CallStatement, e->loc,
             "the result of " + q(callee) + " is dropped: a function called as a statement (matiec rejects it)",
             "assign the result, 'x := " + callee + "(...);'");
    const Type* t = e->lhs ? e->lhs->type : nullptr;
    if (t && t->is_pou_instance()) {
      for (const Arg& a : e->args)
        if (a.name.empty()) {
          report(PortableCheck::PositionalFbCall, a.value->loc,
                 "positional argument in a call of function block instance " + q(callee) +
                     " (function blocks take formal arguments)",
                 "name each input, '" + callee + "(IN := value, ...)'");
          break;
        }
    }
  }

  void case_label(const Expr* e) {
    if (!e) return;
    if (e->kind == ExprKind::Name && e->sym && e->sym->kind == SymKind::Var) {
      std::string value = e->constant ? int128_to_string(e->cval) : std::string("its value");
      report(PortableCheck::ConstCaseLabel, e->loc,
             "named constant " + q(e->text) + " as a CASE label (matiec rejects it)",
             "the literal " + value + " (with the constant's name in a comment), or an enumeration");
      return;
    }
    case_label(e->lhs);
    case_label(e->rhs);
    if (e->kind == ExprKind::TypedLit) expr(e);
  }

  // ---------------------------------------------------------------- expressions
  // matiec accepts a real literal only of magnitude 0 or within REAL's normal range, even as LREAL#.
  void real_literal(const Expr* e) {
    double m = std::fabs(e->rval);
    if (m == 0.0 || (m >= static_cast<double>(FLT_MIN) && m <= static_cast<double>(FLT_MAX))) return;
    report(PortableCheck::RealLiteralRange, e->loc,
           "real literal " + e->text + " outside +-1.18E-38 .. +-3.40E38, the range matiec accepts for a literal " +
               "(also for LREAL: 'Numerical value exceeds range')",
           "a literal in that range (e.g. a threshold of 1.0E-30), or 0.0");
  }

  // A C++ bool expression in STruC++'s output: a comparison, NOT of something, or AND/OR/XOR of two such.
  static bool cpp_bool(const Expr* e) {
    while (e && e->kind == ExprKind::Paren) e = e->lhs;
    if (!e) return false;
    if (e->kind == ExprKind::Unary) return e->unop == UnOp::Not;
    if (e->kind != ExprKind::Binary) return false;
    switch (e->binop) {
      case BinOp::Eq: case BinOp::Neq: case BinOp::Lt: case BinOp::Le: case BinOp::Gt: case BinOp::Ge: return true;
      case BinOp::And: case BinOp::Or: case BinOp::Xor: return cpp_bool(e->lhs) && cpp_bool(e->rhs);
      default: return false;
    }
  }

  void not_of_comparisons(const Expr* e) {
    const Expr* x = e->lhs;
    while (x && x->kind == ExprKind::Paren) x = x->lhs;
    if (!x || x->kind != ExprKind::Binary || !(x->binop == BinOp::And || x->binop == BinOp::Or || x->binop == BinOp::Xor))
      return;
    if (!x->type || vt(x->type)->kind != TypeKind::Bool || !cpp_bool(x)) return;
    report(PortableCheck::NotOfComparisons, e->loc,
           std::string("NOT of an ") + binop_text(x->binop) + " of comparisons (STruC++ emits C++ NOT(bool " +
               (x->binop == BinOp::And ? "&" : x->binop == BinOp::Or ? "|" : "^") +
               " bool), a call of NOT(int) that does not compile)",
           "assign the " + std::string(binop_text(x->binop)) + " to a BOOL first ('InRange := (a > 0.0) AND (b > 0.0);'), then 'NOT InRange'");
  }

  void expr(const Expr* e) {
    if (!e) return;
    switch (e->kind) {
      case ExprKind::RealLit: real_literal(e); return;
      case ExprKind::Unary:
        if (e->unop == UnOp::Not) not_of_comparisons(e);
        expr(e->lhs);
        return;
      case ExprKind::TypedLit:
        if (e->lhs && e->lhs->kind == ExprKind::RealLit) real_literal(e->lhs);
        if (e->lhs && e->lhs->kind == ExprKind::Unary && e->lhs->lhs && e->lhs->lhs->kind == ExprKind::RealLit)
          real_literal(e->lhs->lhs);
        if (e->sym && e->sym->kind == SymKind::EnumValue && e->lhs) {
          const std::string& v = e->lhs->text;
          auto it = enum_owners_.find(upper(v));
          std::string fix = "the bare value " + q(v);
          if (it != enum_owners_.end() && it->second.size() > 1) {
            fix += " (it is also a value of ";
            bool first = true;
            for (const std::string& o : it->second)
              if (upper(o) != upper(e->text)) {
                fix += (first ? "" : ", ") + q(o);
                first = false;
              }
            fix += ": rename one so the bare value is unambiguous)";
          }
          report(PortableCheck::TypedEnumLiteral, e->loc,
                 "typed enumeration literal " + q(e->text + "#" + v) + " (STruC++ does not lex it)", fix);
        }
        return;
      case ExprKind::Call: call(e); return;
      case ExprKind::Binary: {
        expr(e->lhs);
        expr(e->rhs);
        if (e->binop == BinOp::Pow) return;
        const Type* a = vt(e->lhs->type);
        const Type* b = vt(e->rhs->type);
        if (comparable(a) && comparable(b) && !same_type(a, b) &&
            !(a->kind == TypeKind::String && b->kind == TypeKind::String) &&
            (a->kind != TypeKind::Time && b->kind != TypeKind::Time)) {
          const Expr* narrow = implicitly_converts(a, b) ? e->lhs : e->rhs;
          const Type* from = vt(narrow->type);
          const Type* to = narrow == e->lhs ? b : a;
          report(PortableCheck::ImplicitConversion, narrow->loc,
                 "operand of type " + q(from->name) + " converted implicitly to " + q(to->name) +
                     " for '" + binop_text(e->binop) + "' (matiec rejects it)",
                 "an explicit conversion, " + from->name + "_TO_" + to->name + "(...)");
        }
        return;
      }
      default:
        expr(e->lhs);
        expr(e->rhs);
        for (const Expr* ix : e->indices) expr(ix);
        return;
    }
  }

  // A value of `e`'s type used where `target` is expected.
  void conversion(const Expr* e, const Type* target) {
    if (!e) return;
    const Type* from = vt(e->type);
    const Type* to = vt(target);
    if (!comparable(from) || !comparable(to) || same_type(from, to)) return;
    if (from->kind == TypeKind::String && to->kind == TypeKind::String) return;
    report(PortableCheck::ImplicitConversion, e->loc,
           "implicit conversion from " + q(from->name) + " to " + q(to->name) + " (matiec rejects it)",
           "an explicit conversion, " + from->name + "_TO_" + to->name + "(...)");
  }

  std::vector<const Symbol*> params_of(const Pou* p) {
    std::vector<const Symbol*> out;
    auto it = proj_.pou_vars.find(p);
    if (it == proj_.pou_vars.end()) return out;
    for (const Symbol* s : it->second)
      if (s->section == VarSection::Input || s->section == VarSection::Output || s->section == VarSection::InOut)
        out.push_back(s);
    return out;
  }

  void call(const Expr* e) {
    expr(e->lhs);
    for (const Arg& a : e->args) expr(a.value);
    std::string callee = e->lhs && e->lhs->kind == ExprKind::Name ? e->lhs->text : "";
    std::string up = upper(callee);
    if (e->builtin >= 0) {
      auto b = static_cast<Builtin>(e->builtin);
      if (b == Builtin::TimeUnit)
        report(PortableCheck::LibraryFunction, e->lhs->loc,
               q(callee) + " is a function of STruC++'s library, not of IEC 61131-3 (matiec and CODESYS lack it)",
               "TIME_TO_LINT / TIME_TO_LREAL, whose unit the implementation defines (ms in stc), scaled explicitly");
      if ((b == Builtin::Convert || b == Builtin::Trunc) &&
          (up.rfind("TO_", 0) == 0 || up.rfind("TRUNC_", 0) == 0 || up.find("_TRUNC_") != std::string::npos) &&
          e->conv_from && e->type) {
        std::string fix = b == Builtin::Trunc ? std::string("TRUNC(...)") + (e->type->name == "DINT" ? "" : " and a conversion")
                                              : e->conv_from->name + "_TO_" + e->type->name + "(...)";
        report(PortableCheck::GenericConversion, e->lhs->loc,
               "generic conversion " + q(callee) + " (3rd edition; matiec rejects it)", fix);
      }
      if (b == Builtin::Convert && e->conv_from && e->args.size() == 1)
        conversion(e->args[0].value, e->conv_from);
      if (overloaded(e->builtin) && e->type) {
        std::vector<const Expr*> ta = typing_args(e);
        bool all_literal = !ta.empty();
        for (const Expr* a : ta) all_literal = all_literal && untyped_literal(a);
        if (all_literal) {
          const Expr* a = ta.front();
          const Type* t = vt(a->type);
          std::string shown = a->kind == ExprKind::Unary && a->lhs ? "-" + a->lhs->text : a->text;
          if (t && t->is_elementary() && !t->is_untyped())
            report(PortableCheck::OverloadLiteral, a->loc,
                   "only untyped literals choose the type of the overloaded standard function " + q(callee) +
                       " (peers type such a literal differently)",
                   "a typed literal, " + t->name + "#" + (shown.empty() ? "..." : shown));
        } else {
          const Type* common = nullptr;
          for (const Expr* a : ta) {
            const Type* t = vt(a->type);
            if (!comparable(t) || untyped_literal(a)) continue;
            if (!common || implicitly_converts(common, t)) common = t;
          }
          for (const Expr* a : ta) {
            const Type* t = vt(a->type);
            if (!common || !comparable(t) || untyped_literal(a) || same_type(t, common)) continue;
            if (t->kind == TypeKind::String && common->kind == TypeKind::String) continue;
            report(PortableCheck::ImplicitConversion, a->loc,
                   "argument of type " + q(t->name) + " converted implicitly to " + q(common->name) +
                       " in a call of the overloaded standard function " + q(callee) + " (matiec rejects it)",
                   "an explicit conversion, " + t->name + "_TO_" + common->name + "(...)");
          }
        }
      }
      return;
    }
    const Pou* p = nullptr;
    if (e->sym && e->sym->kind == SymKind::Pou) p = e->sym->pou;
    else if (e->lhs && e->lhs->type && e->lhs->type->is_pou_instance()) p = e->lhs->type->pou;
    if (!p || e->bound.empty()) return;
    std::vector<const Symbol*> params = params_of(p);
    for (std::size_t i = 0; i < params.size() && i < e->bound.size(); ++i) {
      const Arg* a = e->bound[i];
      if (!a || !a->value) continue;
      if (params[i]->section == VarSection::Input) conversion(a->value, params[i]->type);
      else if (params[i]->section == VarSection::Output) {
        const Type* from = vt(params[i]->type);
        const Type* to = vt(a->value->type);
        if (comparable(from) && comparable(to) && !same_type(from, to) &&
            !(from->kind == TypeKind::String && to->kind == TypeKind::String))
          report(PortableCheck::ImplicitConversion, a->value->loc,
                 "output " + q(params[i]->name) + " of type " + q(from->name) + " bound to a variable of type " +
                     q(to->name) + " (matiec rejects it)",
                 "a variable of type " + from->name + ", then an explicit conversion");
      }
    }
  }

  // ---------------------------------------------------------------- comments
  void comment(const Comment& c) {
    const std::string& t = c.text;
    if (t.compare(0, 1, "{") == 0) {
      report(PortableCheck::Pragma, c.loc, "pragma " + (t.size() > 40 ? t.substr(0, 37) + "..." : t) +
                                                " (vendor-specific)",
             "no pragma; a note for the reader goes in a (* comment *)");
    } else if (t.compare(0, 2, "//") == 0 || t.compare(0, 2, "/*") == 0) {
      report(PortableCheck::CommentStyle, c.loc,
             std::string("'") + t.substr(0, 2) + "' comment (3rd edition; the 2nd edition has only (* *))",
             "(* comment *)");
    } else if (t.compare(0, 2, "(*") == 0 && t.find("(*", 2) != std::string::npos) {
      report(PortableCheck::NestedComment, c.loc, "nested comment (comments do not nest in the 2nd edition or matiec)",
             "no '(*' inside a comment");
    }
  }
};

}  // namespace

const char* portable_check_name(PortableCheck c) {
  switch (c) {
    case PortableCheck::StructSharedDecl: return "struct-shared-declaration";
    case PortableCheck::CallStatement: return "function-call-statement";
    case PortableCheck::ZeroInputFunction: return "function-without-inputs";
    case PortableCheck::ConstCaseLabel: return "constant-case-label";
    case PortableCheck::StandardName: return "standard-name";
    case PortableCheck::TypedEnumLiteral: return "typed-enum-literal";
    case PortableCheck::EnumExplicitValue: return "enum-explicit-value";
    case PortableCheck::OverloadLiteral: return "overload-untyped-literal";
    case PortableCheck::ImplicitConversion: return "implicit-conversion";
    case PortableCheck::GenericConversion: return "generic-conversion";
    case PortableCheck::Continue: return "continue";
    case PortableCheck::CommentStyle: return "comment-style";
    case PortableCheck::NestedComment: return "nested-comment";
    case PortableCheck::Pragma: return "pragma";
    case PortableCheck::FbArray: return "fb-array";
    case PortableCheck::PositionalFbCall: return "positional-fb-call";
    case PortableCheck::GlobalList: return "global-variable-list";
    case PortableCheck::VarAfterConstant: return "var-after-constant";
    case PortableCheck::FbSharedDecl: return "fb-shared-declaration";
    case PortableCheck::NotOfComparisons: return "not-of-comparisons";
    case PortableCheck::TypeBeforeDecl: return "type-before-declaration";
    case PortableCheck::RealLiteralRange: return "real-literal-range";
    case PortableCheck::LibraryFunction: return "library-function";
  }
  return "?";
}

int check_portable(const Ast& ast, const Project& project, Diagnostics& diags, const PortableOptions& opts) {
  return Checker(ast, project, diags, opts).run();
}

}  // namespace stc
