// Stage 3, statements: POU bodies, IF/CASE/FOR/WHILE/REPEAT rules, and the TEST blocks of `stc test`.
#include "stage3_sema/checker.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <set>

namespace stc::sema_detail {

void Sema::check_pou(Pou* p) {
  pou_ = p;
  scope_ = &pou_scopes_[p];
  for (Symbol* s : proj_.pou_vars[p])
    if (s->init && s->section != VarSection::External) {
      if (s->section == VarSection::InOut) {
        error(s->decl->loc, "a VAR_IN_OUT cannot have an initial value");
        continue;
      }
      check_initializer(s->init, s->type);
    }
  check_block(p->body);
  pou_ = nullptr;
  scope_ = nullptr;
}

void Sema::check_block(const std::vector<Stmt*>& stmts) {
  for (Stmt* s : stmts) check_stmt(s);
}

void Sema::check_condition(Expr* c) {
  if (!c) return;
  const Type* t = check_expr(c, T.boolean());
  if (t->kind != TypeKind::Bool && t->kind != TypeKind::Error)
    error(c->loc, "condition must be BOOL, found " + q(t->name));
}

void Sema::check_stmt(Stmt* s) {
  switch (s->kind) {
    case StmtKind::Assign: {
      const Type* lt = check_lvalue(s->lhs, false);
      if (lt) check_value(s->rhs, lt);
      else check_expr(s->rhs, nullptr);
      return;
    }
    case StmtKind::Call: check_call(s->call, true); return;
    case StmtKind::If:
      for (auto& b : s->branches) {
        check_condition(b.cond);
        check_block(b.body);
      }
      check_block(s->else_body);
      return;
    case StmtKind::Case: check_case(s); return;
    case StmtKind::For: check_for(s); return;
    case StmtKind::While:
      check_condition(s->cond);
      ++loop_depth_;
      check_block(s->body);
      --loop_depth_;
      return;
    case StmtKind::Repeat:
      ++loop_depth_;
      check_block(s->body);
      --loop_depth_;
      check_condition(s->cond);
      return;
    case StmtKind::Exit:
      if (loop_depth_ == 0) error(s->loc, "EXIT outside a loop");
      return;
    case StmtKind::Continue:
      if (loop_depth_ == 0) error(s->loc, "CONTINUE outside a loop");
      return;
    case StmtKind::Return:
    case StmtKind::Empty: return;
  }
}

void Sema::check_for(Stmt* s) {
  Symbol* var = nullptr;
  const Type* vt = check_lvalue(s->var, false);
  if (s->var->kind == ExprKind::Name) var = s->var->sym;
  if (vt && vt->kind != TypeKind::Error && !value_type(vt)->is_integer()) {
    error(s->var->loc, "FOR loop variable must be an integer variable");
    vt = nullptr;
  }
  if (vt && vt->kind == TypeKind::Error) vt = nullptr;
  const Type* ct = vt ? value_type(vt) : nullptr;
  if (ct) {
    check_value(s->from, ct);
    check_value(s->to, ct);
    if (s->by) check_value(s->by, ct);
  } else {
    check_expr(s->from, nullptr);
    check_expr(s->to, nullptr);
    if (s->by) check_expr(s->by, nullptr);
  }
  if (s->by) {
    auto b = const_int(s->by);
    if (b && *b == 0) error(s->by->loc, "FOR loop step must not be zero");
  }
  if (var) for_vars_.push_back(var);
  ++loop_depth_;
  check_block(s->body);
  --loop_depth_;
  if (var) for_vars_.pop_back();
}

void Sema::check_case(Stmt* s) {
  const Type* st = check_expr(s->selector, nullptr);
  if (st->is_untyped()) coerce(s->selector, st->kind == TypeKind::UntypedInt ? T.dint() : T.lreal());
  st = value_type(s->selector->type);
  bool ok_sel = st->kind == TypeKind::Int || st->kind == TypeKind::Enum || st->kind == TypeKind::Bits ||
                st->kind == TypeKind::Error;
  if (!ok_sel) error(s->selector->loc, "CASE selector must be an integer or enumeration, found " + q(st->name));
  // The union of the labels so far, as disjoint ranges lo -> hi: a label overlaps an earlier one if
  // the range starting at or before its end reaches its start. O(log n) a label (50,000 labels).
  std::map<__int128, __int128> seen;
  for (auto& br : s->cases) {
    for (auto& lab : br.labels) {
      __int128 lo = 0, hi = 0;
      bool ok = case_label(lab.lo, st, ok_sel, lo);
      if (lab.hi) {
        bool ok2 = case_label(lab.hi, st, ok_sel, hi);
        ok = ok && ok2;
        if (ok && hi < lo) error(lab.lo->loc, "empty CASE range");
      } else {
        hi = lo;
      }
      if (ok && lo <= hi) {
        auto it = seen.upper_bound(hi);
        if (it != seen.begin() && std::prev(it)->second >= lo) error(lab.lo->loc, "duplicate case label");
        // merge [lo, hi] with every range it touches
        __int128 nlo = lo, nhi = hi;
        it = seen.upper_bound(lo);
        if (it != seen.begin() && std::prev(it)->second >= lo) --it;
        while (it != seen.end() && it->first <= hi) {
          nlo = std::min(nlo, it->first);
          nhi = std::max(nhi, it->second);
          it = seen.erase(it);
        }
        seen[nlo] = nhi;
      }
    }
    check_block(br.body);
  }
  check_block(s->else_body);
}

bool Sema::case_label(Expr* e, const Type* sel, bool sel_ok, __int128& value) {
  const Type* lt = check_expr(e, sel_ok ? sel : nullptr);
  if (lt->kind == TypeKind::Error) return false;
  if (!sel_ok || sel->kind == TypeKind::Error) return false;
  bool match;
  if (sel->kind == TypeKind::Enum) match = lt == sel;
  else if (lt->kind == TypeKind::UntypedInt) match = true;
  else match = implicitly_converts(lt, sel) && value_type(lt)->kind == sel->kind;
  if (!match) {
    error(e->loc, "case label of type " + q(lt->name) + " does not match selector type " + q(sel->name));
    return false;
  }
  auto v = const_int(e);
  if (!v) {
    if (e->kind == ExprKind::Name && e->sym && e->sym->kind == SymKind::EnumValue) {
      value = e->sym->enum_value;
    } else if (e->kind == ExprKind::TypedLit && e->sym && e->sym->kind == SymKind::EnumValue) {
      value = e->sym->enum_value;
    } else {
      error(e->loc, "case label must be a constant");
      return false;
    }
  } else {
    value = *v;
    if (lt->kind == TypeKind::UntypedInt && !int_fits(*v, sel)) {
      error(e->loc, "integer literal " + int128_to_string(*v) + " out of range for " + q(sel->name));
      return false;
    }
  }
  if (lt->is_untyped()) coerce(e, sel);
  return true;
}

void Sema::check_tests() {
  std::vector<TestBlock*> all;
  for (CompilationUnit* cu : ast_.units)
    for (TestBlock* t : cu->tests) all.push_back(t);
  if (all.empty()) return;
  TestModel& tm = proj_.tests;
  for (TestBlock* t : all) {
    if (t->kind == TestBlockKind::Setup) {
      if (tm.setup) error(t->loc, "only one SETUP block is allowed");
      tm.setup = t;
    } else if (t->kind == TestBlockKind::Teardown) {
      if (tm.teardown) error(t->loc, "only one TEARDOWN block is allowed");
      tm.teardown = t;
    } else {
      tm.tests.push_back(t);
    }
  }
  in_test_ = true;
  Scope setup_scope;
  setup_scope.parent = &global_scope_;
  if (tm.setup) declare_test_vars(tm.setup, setup_scope);
  scope_ = &setup_scope;
  if (tm.setup) check_block(tm.setup->body);
  if (tm.teardown) {
    Scope s;
    s.parent = &setup_scope;
    declare_test_vars(tm.teardown, s);
    scope_ = &s;
    check_block(tm.teardown->body);
  }
  std::set<std::string> names;
  for (TestBlock* t : tm.tests) {
    if (!names.insert(t->name).second) error(t->loc, "duplicate test name " + q(t->name));
    Scope s;
    s.parent = &setup_scope;
    declare_test_vars(t, s);
    scope_ = &s;
    check_block(t->body);
  }
  scope_ = nullptr;
  in_test_ = false;
}

void Sema::declare_test_vars(TestBlock* t, Scope& s) {
  auto& list = proj_.test_vars[t];
  for (VarBlock* b : t->blocks) {
    if (b->section != VarSection::Var && b->section != VarSection::Temp) {
      error(b->loc, "test blocks declare VAR only");
      continue;
    }
    for (VarDecl* v : b->vars) {
      scope_ = &s;
      Symbol* sym = declare_var(s, v, nullptr, Storage::Local);
      if (!sym) continue;
      sym->used = true;
      list.push_back(sym);
      if (sym->type->kind == TypeKind::Program) {
        // programs may be instantiated in tests (white-box)
      }
      if (sym->init) check_initializer(sym->init, sym->type);
    }
  }
  scope_ = nullptr;
}

}  // namespace stc::sema_detail
