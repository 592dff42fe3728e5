// Stage 3, expressions: initial values, implicit conversions and the coercion of untyped literals,
// names, members, indexing, lvalues, operators, and calls of user functions and function blocks.
#include "stage3_sema/checker.hpp"

#include "common/utf8.hpp"

#include <algorithm>

namespace stc::sema_detail {

void Sema::check_initializer(Initializer* in, const Type* t) {
  if (!in || !t || t->kind == TypeKind::Error) return;
  switch (in->kind) {
    case InitKind::Expr:
      if (t->kind == TypeKind::Array && in->expr) {
        // a single value for an array initialises the first element (accept only the [...] form)
        error(in->loc, "an array is initialised with [...]");
        return;
      }
      if (t->kind == TypeKind::Struct || t->is_pou_instance()) {
        error(in->loc, "a structure is initialised with (member := value, ...)");
        return;
      }
      check_value(in->expr, t);
      return;
    case InitKind::Array: {
      if (t->kind != TypeKind::Array) {
        error(in->loc, "an array initialiser needs an array type, not " + q(t->name));
        return;
      }
      __int128 total = 1;
      for (auto& d : t->dims) total *= static_cast<__int128>(d.hi) - d.lo + 1;
      __int128 count = 0;
      // A multi-dimensional array is initialised row-major by a flat list (the standard's form);
      // nested lists for an ARRAY OF ARRAY are checked against the element type.
      const Type* elem = t->elem;
      for (auto& item : in->items) {
        int64_t n = 1;
        if (item.repeat) {
          n = require_const_int(item.repeat, "repeat count");
          if (n < 0) {
            error(item.repeat->loc, "repeat count must not be negative");
            n = 0;
          }
        }
        if (item.value) check_initializer(item.value, elem);
        count += n;
        if (count > total) break;
      }
      if (count > total)
        error(in->loc, "too many initial values: the array has " + int128_to_string(total) + " elements");
      return;
    }
    case InitKind::Struct: {
      if (t->kind == TypeKind::Struct) {
        for (auto& f : in->fields) {
          auto m = std::find_if(t->members.begin(), t->members.end(),
                                [&](const StructMember& sm) { return upper(sm.name) == upper(f.name); });
          if (m == t->members.end()) {
            error(f.loc, "no member " + q(f.name) + " in " + q(t->name));
            continue;
          }
          check_initializer(f.value, m->type);
        }
        return;
      }
      if (t->kind == TypeKind::FunctionBlock) {
        for (auto& f : in->fields) {
          Symbol* m = pou_member(t->pou, f.name);
          if (!m || m->storage == Storage::Local) {
            error(f.loc, "no member " + q(f.name) + " in " + q(t->name));
            continue;
          }
          if (m->section == VarSection::InOut) {
            error(f.loc, "a VAR_IN_OUT cannot have an initial value");
            continue;
          }
          check_initializer(f.value, m->type);
        }
        return;
      }
      error(in->loc, "a structure initialiser needs a structure type, not " + q(t->name));
      return;
    }
  }
}

void Sema::check_value(Expr* e, const Type* t) {
  if (!e) return;
  const Type* et = check_expr(e, t);
  convert_to(e, et, t);
}

void Sema::convert_to(Expr* e, const Type* et, const Type* t) {
  if (et->kind == TypeKind::Error || t->kind == TypeKind::Error) return;
  if (et->is_untyped()) {
    if (!implicitly_converts(et, t)) {
      error(e->loc, "implicit conversion from " + q(et->kind == TypeKind::UntypedReal ? "LREAL" : "DINT") +
                        " to " + q(t->name) + " is not allowed");
      return;
    }
    coerce(e, t);
    return;
  }
  if (t->kind == TypeKind::String && et->kind == TypeKind::String && e->kind == ExprKind::StringLit &&
      t->wide == et->wide && et->length > t->length && !e->text.empty())
    diags_.warning(e->loc, "string literal of " + std::to_string(et->length) + " characters is truncated to " +
                               q(t->name) + " (" + std::to_string(t->length) + " characters)");
  if (!implicitly_converts(et, t)) {
    if (t->kind == TypeKind::String && et->kind == TypeKind::String && t->wide == et->wide) return;
    error(e->loc, "implicit conversion from " + q(et->name) + " to " + q(t->name) + " is not allowed");
  } else if (t->kind == TypeKind::Subrange && e->constant && !int_fits(e->cval, t)) {
    error(e->loc, "value " + int128_to_string(e->cval) + " is outside the subrange " + std::to_string(t->lo) +
                      ".." + std::to_string(t->hi));
  }
}

void Sema::coerce(Expr* e, const Type* t, bool range_check) {
  if (!e || !e->type || !e->type->is_untyped()) return;
  const Type* vt = value_type(t);
  if (vt->kind == TypeKind::Enum || vt->kind == TypeKind::Error) return;
  if (range_check && e->type->kind == TypeKind::UntypedInt && (vt->kind == TypeKind::Int || vt->kind == TypeKind::Bits)) {
    if (e->constant && !int_fits(e->cval, t)) {
      if (t->kind == TypeKind::Subrange)
        error(e->loc, "value " + int128_to_string(e->cval) + " is outside the subrange " + std::to_string(t->lo) +
                          ".." + std::to_string(t->hi));
      else
        error(e->loc, "integer literal " + int128_to_string(e->cval) + " out of range for " + q(t->name));
    }
  }
  if (range_check && e->kind == ExprKind::RealLit && vt->kind == TypeKind::Real && vt->bits == 32) {
    double m = e->rval < 0 ? -e->rval : e->rval;
    if (m > 3.4028234663852886e38 || (m != 0.0 && m < 1.401298464324817e-45))
      error(e->loc, "real literal " + e->text + " out of range for 'REAL'");
  }
  e->type = vt;
  switch (e->kind) {
    case ExprKind::Unary:  // the operand of a folded `-32768` need not fit on its own
    case ExprKind::Paren: coerce(e->lhs, vt, !e->constant); break;
    case ExprKind::Binary:
      if (e->binop == BinOp::Pow) {
        coerce(e->lhs, vt);
        if (e->rhs->type && e->rhs->type->is_untyped()) coerce(e->rhs, e->rhs->type->kind == TypeKind::UntypedInt ? T.dint() : T.lreal());
      } else {
        coerce(e->lhs, vt);
        coerce(e->rhs, vt);
        e->op_type = vt;
      }
      break;
    default: break;
  }
}

const Type* Sema::default_type(const Type* t) {
  if (t->kind == TypeKind::UntypedInt) return T.dint();
  if (t->kind == TypeKind::UntypedReal) return T.lreal();
  return t;
}

void Sema::settle(Expr* e) {
  if (!e || !e->type || !e->type->is_untyped()) return;
  if (e->type->kind == TypeKind::UntypedInt && e->constant && !int_fits(e->cval, T.dint()))
    coerce(e, int_fits(e->cval, T.lint()) ? T.lint() : T.ulint());
  else
    coerce(e, default_type(e->type));
}

const Type* Sema::set(Expr* e, const Type* t) {
  e->type = t;
  return t;
}

const Type* Sema::check_expr(Expr* e, const Type* hint) {
  if (!e) return T.error();
  switch (e->kind) {
    case ExprKind::IntLit:
      e->constant = true;
      e->cval = static_cast<__int128>(e->ival);
      return set(e, T.untyped_int());
    case ExprKind::RealLit: return set(e, T.untyped_real());
    case ExprKind::BoolLit: return set(e, T.boolean());
    case ExprKind::StringLit:
      if (e->wide) return set(e, T.wstring_of(std::max<int64_t>(1, static_cast<int64_t>(utf16_length(e->text)))));
      return set(e, T.string_of(std::max<int64_t>(1, static_cast<int64_t>(e->text.size()))));
    case ExprKind::TimeLit:
      return set(e, e->time_kind == 'D' ? T.date() : e->time_kind == 'T' ? T.tod() : e->time_kind == 'X' ? T.dt() : T.time());
    case ExprKind::TypedLit: return check_typed_literal(e);
    case ExprKind::Paren: {
      const Type* t = check_expr(e->lhs, hint);
      e->constant = e->lhs->constant;
      e->cval = e->lhs->cval;
      return set(e, t);
    }
    case ExprKind::Name: return check_name(e, hint, false);
    case ExprKind::Member: return check_member(e, false);
    case ExprKind::Index: return check_index(e);
    case ExprKind::Call: return check_call(e, false);
    case ExprKind::Unary: return check_unary(e, hint);
    case ExprKind::Binary: return check_binary(e, hint);
  }
  return set(e, T.error());
}

const Type* Sema::check_typed_literal(Expr* e) {
  std::string up = upper(e->text);
  const Type* t = T.elementary(up);
  if (!t) {
    auto it = type_syms_.find(up);
    const Type* ut = it != type_syms_.end() ? resolve_type_decl(it->second) : nullptr;
    if (ut && ut->kind == TypeKind::Enum) {
      if (!e->lhs || e->lhs->kind != ExprKind::Name) {
        error(e->loc, "expected an enumeration value after " + q(e->text + "#"));
        return set(e, T.error());
      }
      Symbol* s = enum_member(e->text, e->lhs->text);
      if (!s) {
        error(e->lhs->loc, "no value " + q(e->lhs->text) + " in enumeration " + q(ut->name));
        return set(e, T.error());
      }
      e->sym = s;
      return set(e, ut);
    }
    if (ut && ut->kind == TypeKind::Subrange) {
      t = ut;
    } else {
      error(e->loc, "unknown type " + q(e->text));
      return set(e, T.error());
    }
  }
  const Type* vt = value_type(t);
  const Type* inner = check_expr(e->lhs, t);
  if (vt->kind == TypeKind::Bool) {
    if (inner->kind == TypeKind::Bool) return set(e, t);
    if (inner->kind == TypeKind::UntypedInt && e->lhs->constant && (e->lhs->cval == 0 || e->lhs->cval == 1)) {
      e->lhs->type = T.boolean();
      return set(e, t);
    }
  } else if (vt->kind == TypeKind::Int || vt->kind == TypeKind::Bits) {
    if (inner->kind == TypeKind::UntypedInt) {
      if (!int_fits(e->lhs->cval, t)) {
        if (t->kind == TypeKind::Subrange)
          error(e->loc, "value " + int128_to_string(e->lhs->cval) + " is outside the subrange " +
                            std::to_string(t->lo) + ".." + std::to_string(t->hi));
        else
          error(e->loc, "integer literal " + int128_to_string(e->lhs->cval) + " out of range for " + q(t->name));
      }
      coerce(e->lhs, vt);
      e->constant = true;
      e->cval = e->lhs->cval;
      return set(e, t);
    }
  } else if (vt->kind == TypeKind::Real) {
    if (inner->is_numeric() && inner->is_untyped()) {
      coerce(e->lhs, vt);
      return set(e, t);
    }
  } else if (vt->kind == TypeKind::String) {
    if (inner->kind == TypeKind::String && inner->wide == vt->wide) return set(e, inner);
  }
  error(e->loc, "invalid literal for type " + q(t->name));
  return set(e, T.error());
}

const Type* Sema::check_name(Expr* e, const Type* hint, bool as_lvalue) {
  std::string up = upper(e->text);
  Symbol* s = lookup_var(up);
  if (s) {
    e->sym = s;
    s->used = true;
    if (!as_lvalue && s->kind == SymKind::Var && s->constant && s->has_const_value) {
      e->constant = true;
      e->cval = s->const_value;
    }
    return set(e, s->type);
  }
  // a bare enumeration value
  auto it = enum_values_.find(up);
  if (it != enum_values_.end()) {
    const Type* ht = hint ? value_type(hint) : nullptr;
    for (Symbol* v : it->second)
      if (ht && v->type == ht) {
        e->sym = v;
        return set(e, v->type);
      }
    if (it->second.size() == 1) {
      e->sym = it->second[0];
      return set(e, e->sym->type);
    }
    error(e->loc, "ambiguous enumeration value " + q(e->text) + "; qualify it as " +
                      it->second[0]->type->name + "#" + e->text);
    return set(e, T.error());
  }
  auto ts = type_syms_.find(up);
  if (ts != type_syms_.end()) {
    if (ts->second->kind == SymKind::Pou && ts->second->pou->kind == PouKind::Function)
      error(e->loc, q(e->text) + " is a function; call it with ()");
    else
      error(e->loc, q(e->text) + " is a type, not a variable");
    return set(e, T.error());
  }
  if (pou_ && !in_test_ && global_syms_.count(up))
    error(e->loc, "undeclared identifier " + q(e->text) + " (a global variable needs a VAR_EXTERNAL declaration)");
  else
    error(e->loc, "undeclared identifier " + q(e->text));
  return set(e, T.error());
}

bool Sema::is_outside_access(Expr* base) {
  if (in_test_) return false;
  (void)base;
  return true;
}

const Type* Sema::check_member(Expr* e, bool as_lvalue) {
  // `E_Color.Green` (CODESYS' qualified enumeration value) is spelled `E_Color#Green` in the standard.
  if (e->lhs && e->lhs->kind == ExprKind::Name && !lookup_var(upper(e->lhs->text))) {
    auto ts = type_syms_.find(upper(e->lhs->text));
    if (ts != type_syms_.end() && ts->second->kind == SymKind::Type) {
      const Type* et = resolve_type_decl(ts->second);
      if (et && et->kind == TypeKind::Enum) {
        Symbol* v = enum_member(e->lhs->text, e->text);
        if (v) {
          error(e->lhs->loc, q(e->lhs->text + "." + e->text) + " is not IEC 61131-3; write " +
                               q(e->lhs->text + "#" + e->text) + " (or " + q(e->text) + ")");
          e->lhs->type = et;
          e->sym = v;
          return set(e, et);
        }
      }
    }
  }
  const Type* bt = as_lvalue ? check_lvalue_base(e->lhs) : check_expr(e->lhs, nullptr);
  if (bt->kind == TypeKind::Error) return set(e, T.error());
  if (bt->kind == TypeKind::Struct) {
    for (auto& m : bt->members)
      if (upper(m.name) == upper(e->text)) {
        e->sym = m.decl->sym;
        if (!e->sym) {
          Symbol* s = proj_.new_symbol();
          s->kind = SymKind::Var;
          s->name = m.name;
          s->cpp = proj_.names.inner(m.name);
          s->type = m.type;
          s->decl = m.decl;
          m.decl->sym = s;
          e->sym = s;
        }
        return set(e, m.type);
      }
    error(e->op_loc, "no member " + q(e->text) + " in " + q(bt->name));
    return set(e, T.error());
  }
  if (bt->is_pou_instance()) {
    Symbol* m = pou_member(bt->pou, e->text);
    if (!m) {
      error(e->op_loc, "no member " + q(e->text) + " in " + q(bt->name));
      return set(e, T.error());
    }
    bool visible = m->section == VarSection::Input || m->section == VarSection::Output ||
                   m->section == VarSection::InOut;
    if (!visible && is_outside_access(e->lhs)) {
      error(e->op_loc, q(e->text) + " is not accessible from outside " + q(bt->name));
      return set(e, T.error());
    }
    if (m->storage == Storage::Local && in_test_ && m->section == VarSection::Temp) {
      error(e->op_loc, "VAR_TEMP " + q(e->text) + " exists only while " + q(bt->name) + " runs");
      return set(e, T.error());
    }
    e->sym = m;
    return set(e, m->type);
  }
  error(e->op_loc, "no member " + q(e->text) + " in " + q(bt->name));
  return set(e, T.error());
}

const Type* Sema::check_index(Expr* e) {
  const Type* bt = check_expr(e->lhs, nullptr);
  return finish_index(e, bt);
}

const Type* Sema::finish_index(Expr* e, const Type* bt) {
  for (Expr* ix : e->indices) {
    const Type* it = check_expr(ix, T.dint());
    if (it->is_untyped()) settle(ix);
    it = value_type(ix->type);
    if (it->kind != TypeKind::Int && it->kind != TypeKind::Error)
      error(ix->loc, "array index must be an integer, found " + q(it->name));
  }
  if (bt->kind == TypeKind::Error) return set(e, T.error());
  if (bt->kind != TypeKind::Array) {
 error(e->lhs->loc, "cannot index " + q(print_name(e->lhs)) + ": not an array");
    return set(e, T.error());
  }
  if (e->indices.size() != bt->dims.size()) {
 error(e->lhs->loc, "wrong number of indices for " + q(print_name(e->lhs)) + ": expected " +
                                  std::to_string(bt->dims.size()) + ", got " + std::to_string(e->indices.size()));
    return set(e, T.error());
  }
  for (std::size_t i = 0; i < e->indices.size(); ++i) {
    auto v = const_int(e->indices[i]);
    if (v && (*v < bt->dims[i].lo || *v > bt->dims[i].hi))
      error(e->indices[i]->loc, "array index " + int128_to_string(*v) + " is outside the bounds [" +
                                    std::to_string(bt->dims[i].lo) + ".." + std::to_string(bt->dims[i].hi) + "]");
  }
  return set(e, bt->elem);
}

std::string Sema::print_name(const Expr* e) {
  if (!e) return "?";
  if (e->kind == ExprKind::Name) return e->text;
  if (e->kind == ExprKind::Member) return print_name(e->lhs) + "." + e->text;
  if (e->kind == ExprKind::Index) return print_name(e->lhs) + "[...]";
  return "expression";
}

const Type* Sema::check_lvalue(Expr* e, bool for_output) {
  (void)for_output;
  switch (e->kind) {
    case ExprKind::Name: {
      if (!lookup_var(upper(e->text))) {
        auto ts = type_syms_.find(upper(e->text));
        if (ts != type_syms_.end() && ts->second->kind == SymKind::Pou) {
          error(e->loc, "cannot assign to " + q(e->text) + ": not a variable");
          return nullptr;
        }
      }
      const Type* t = check_name(e, nullptr, true);
      Symbol* s = e->sym;
      if (!s) return t->kind == TypeKind::Error ? nullptr : t;
      if (s->kind != SymKind::Var) {
        error(e->loc, "cannot assign to " + q(e->text) + ": not a variable");
        return nullptr;
      }
      if (s->constant) {
        error(e->loc, "cannot assign to constant " + q(e->text));
        return nullptr;
      }
      if (std::find(for_vars_.begin(), for_vars_.end(), s) != for_vars_.end()) {
        error(e->loc, "control variable " + q(e->text) + " must not be assigned inside its FOR loop");
        return nullptr;
      }
      if (s->storage == Storage::Result && pou_ != s->pou) {
        error(e->loc, "cannot assign to " + q(e->text) + ": not a variable");
        return nullptr;
      }
      s->assigned = true;
      return t;
    }
    case ExprKind::Member: {
      const Type* t = check_member(e, true);
      if (t->kind == TypeKind::Error) return nullptr;
      const Type* bt = e->lhs->type;
      if (bt && bt->is_pou_instance() && e->sym && !in_test_) {
        if (e->sym->section == VarSection::Input) {
          error(e->loc, "cannot assign to input " + q(e->text) + " of " + q(print_name(e->lhs)) +
                               " from outside the block");
          return nullptr;
        }
        if (e->sym->section == VarSection::Output) {
          error(e->loc, "cannot assign to output " + q(e->text) + " of " + q(print_name(e->lhs)) +
                               " from outside the block");
          return nullptr;
        }
      }
      if (e->sym && e->sym->constant) {
        error(e->op_loc, "cannot assign to constant " + q(e->text));
        return nullptr;
      }
      return t;
    }
    case ExprKind::Index: {
      const Type* bt = check_lvalue_base(e->lhs);
      const Type* t = finish_index(e, bt);
      return t->kind == TypeKind::Error ? nullptr : t;
    }
    case ExprKind::Paren: return check_lvalue(e->lhs, for_output);
    default: {
      check_expr(e, nullptr);
      error(e->loc, "cannot assign to this expression: not a variable");
      return nullptr;
    }
  }
}

const Type* Sema::check_lvalue_base(Expr* e) {
  const Type* t = check_expr(e, nullptr);
  const Expr* root = e;
  while (root->kind == ExprKind::Member || root->kind == ExprKind::Index || root->kind == ExprKind::Paren)
    root = root->lhs;
  if (root->kind == ExprKind::Name && root->sym && root->sym->kind == SymKind::Var && root->sym->constant &&
      t->kind != TypeKind::FunctionBlock) {
    error(root->loc, "cannot assign to constant " + q(root->text));
    return T.error();
  }
  if (root->kind == ExprKind::Name && root->sym) root->sym->assigned = true;
  return t;
}

const Type* Sema::check_unary(Expr* e, const Type* hint) {
  const Type* t = check_expr(e->lhs, hint);
  if (t->kind == TypeKind::Error) return set(e, t);
  const Type* vt = value_type(t);
  switch (e->unop) {
    case UnOp::Neg:
    case UnOp::Plus:
      if (vt->is_untyped()) {
        e->constant = e->lhs->constant;
        e->cval = e->unop == UnOp::Neg ? -e->lhs->cval : e->lhs->cval;
        return set(e, vt);
      }
      if ((vt->kind == TypeKind::Int && (vt->is_signed || e->unop == UnOp::Plus)) || vt->kind == TypeKind::Real ||
          vt->kind == TypeKind::Time) {
        return set(e, vt);
      }
      error(e->loc, std::string("invalid operand to '") + (e->unop == UnOp::Neg ? "-" : "+") + "': " + q(t->name));
      return set(e, T.error());
    case UnOp::Not:
      if (vt->kind == TypeKind::Bool || vt->kind == TypeKind::Bits) return set(e, vt);
      if (vt->kind == TypeKind::UntypedInt && hint && value_type(hint)->kind == TypeKind::Bits) {
        coerce(e->lhs, value_type(hint));
        return set(e, value_type(hint));
      }
      error(e->loc, "invalid operand to 'NOT': " + q(t->name));
      return set(e, T.error());
  }
  return set(e, T.error());
}

const Type* Sema::bad_operands(Expr* e, const Type* a, const Type* b) {
  auto show = [](const Type* t) {
    return t->kind == TypeKind::UntypedInt ? std::string("DINT") : t->kind == TypeKind::UntypedReal ? std::string("LREAL") : t->name;
  };
  error(e->op_loc, std::string("invalid operands to '") + binop_text(e->binop) + "': " + q(show(a)) + " and " +
                       q(show(b)));
  return set(e, T.error());
}

const Type* Sema::check_binary(Expr* e, const Type* hint) {
  BinOp op = e->binop;
  bool cmp = op == BinOp::Eq || op == BinOp::Neq || op == BinOp::Lt || op == BinOp::Le || op == BinOp::Gt ||
             op == BinOp::Ge;
  const Type* operand_hint = cmp ? nullptr : hint;
  const Type* a = check_expr(e->lhs, operand_hint);
  const Type* b = check_expr(e->rhs, cmp ? value_type(a) : operand_hint);
  if (cmp && a->is_untyped() && !b->is_untyped()) {
    // re-check an enum name on the left against the right's type is not needed: literals only
  }
  if (a->kind == TypeKind::Error || b->kind == TypeKind::Error) return set(e, T.error());
  const Type* va = value_type(a);
  const Type* vb = value_type(b);

  if (op == BinOp::Pow) {
    if (!va->is_numeric() || !vb->is_numeric()) return bad_operands(e, a, b);
    const Type* base = va;
    if (va->kind == TypeKind::UntypedInt || va->kind == TypeKind::UntypedReal) {
      if (hint && value_type(hint)->kind == TypeKind::Real) base = value_type(hint);
      else if (!va->is_untyped()) base = va;
      else base = T.lreal();
      coerce(e->lhs, base);
    }
    if (base->kind != TypeKind::Real) {
      error(e->op_loc, "'**' needs a REAL or LREAL base, found " + q(base->name));
      return set(e, T.error());
    }
    if (vb->is_untyped()) coerce(e->rhs, vb->kind == TypeKind::UntypedInt ? T.dint() : base);
    e->op_type = base;
    return set(e, base);
  }

  // DATE, TOD, DT (2nd ed. Table 30): comparisons of one type; TOD/DT +- TIME; the difference of two
  if (va->is_date() || vb->is_date()) {
    if (cmp && va == vb) {
      e->op_type = va;
      return set(e, T.boolean());
    }
    if ((op == BinOp::Add || op == BinOp::Sub) && (va->kind == TypeKind::Tod || va->kind == TypeKind::Dt) &&
        vb->kind == TypeKind::Time) {
      e->op_type = va;
      return set(e, va);
    }
    if (op == BinOp::Sub && va == vb) {
      e->op_type = va;
      return set(e, T.time());
    }
    return bad_operands(e, a, b);
  }

  // TIME arithmetic
  if (va->kind == TypeKind::Time || vb->kind == TypeKind::Time) {
    if ((op == BinOp::Add || op == BinOp::Sub) && va->kind == TypeKind::Time && vb->kind == TypeKind::Time) {
      e->op_type = T.time();
      return set(e, T.time());
    }
    if ((op == BinOp::Mul || op == BinOp::Div) && va->kind == TypeKind::Time && vb->is_numeric()) {
      if (vb->is_untyped()) coerce(e->rhs, vb->kind == TypeKind::UntypedInt ? T.lint() : T.lreal());
      e->op_type = T.time();
      return set(e, T.time());
    }
    if (op == BinOp::Mul && vb->kind == TypeKind::Time && va->is_numeric()) {
      if (va->is_untyped()) coerce(e->lhs, va->kind == TypeKind::UntypedInt ? T.lint() : T.lreal());
      e->op_type = T.time();
      return set(e, T.time());
    }
    if (cmp && va->kind == TypeKind::Time && vb->kind == TypeKind::Time) {
      e->op_type = T.time();
      return set(e, T.boolean());
    }
    return bad_operands(e, a, b);
  }

  const Type* c = common_type(va, vb);
  if (!c) return bad_operands(e, a, b);

  switch (op) {
    case BinOp::Or:
    case BinOp::Xor:
    case BinOp::And:
      if (c->kind == TypeKind::UntypedInt && hint && value_type(hint)->kind == TypeKind::Bits) c = value_type(hint);
      if (c->kind != TypeKind::Bool && c->kind != TypeKind::Bits) return bad_operands(e, a, b);
      break;
    case BinOp::Add:
    case BinOp::Sub:
    case BinOp::Mul:
    case BinOp::Div:
      if (!c->is_numeric()) return bad_operands(e, a, b);
      break;
    case BinOp::Mod:
      if (!c->is_integer()) return bad_operands(e, a, b);
      break;
    default:  // comparisons
      if (!(c->is_elementary() || c->is_untyped() || c->kind == TypeKind::Enum)) return bad_operands(e, a, b);
      if (c->kind == TypeKind::Enum && op != BinOp::Eq && op != BinOp::Neq) {
        // ordering of enumeration values is allowed (by their values)
      }
      break;
  }

  if (c->is_untyped()) {
    // both operands untyped: fold integer constants for bounds and labels
    if (c->kind == TypeKind::UntypedInt && !cmp && op != BinOp::And && op != BinOp::Or && op != BinOp::Xor &&
        e->lhs->constant && e->rhs->constant) {
      // fold from the children's values (already folded): linear in the length of a chain
      const __int128 a = e->lhs->cval, b = e->rhs->cval;
      const __int128 lim = static_cast<__int128>(1) << 100;
      const __int128 mlim = static_cast<__int128>(1) << 62;
      bool ok = a < lim && a > -lim && b < lim && b > -lim;
      __int128 v = 0;
      switch (op) {
        case BinOp::Add: v = a + b; break;
        case BinOp::Sub: v = a - b; break;
        case BinOp::Mul: ok = ok && a < mlim && a > -mlim && b < mlim && b > -mlim; v = ok ? a * b : 0; break;
        case BinOp::Div: ok = ok && b != 0; v = ok ? a / b : 0; break;
        case BinOp::Mod: ok = ok && b != 0; v = ok ? a % b : 0; break;
        default: ok = false;
      }
      if (ok) {
        e->constant = true;
        e->cval = v;
      }
    }
    if (cmp) {
      settle(e->lhs);
      settle(e->rhs);
      const Type* cc = common_type(e->lhs->type, e->rhs->type);
      if (cc) {
        coerce(e->lhs, cc);
        coerce(e->rhs, cc);
      }
      e->op_type = cc ? cc : e->lhs->type;
      return set(e, T.boolean());
    }
    e->op_type = c;
    return set(e, c);
  }
  coerce(e->lhs, c);
  coerce(e->rhs, c);
  e->op_type = c;
  if (cmp) return set(e, T.boolean());
  return set(e, c);
}

const Type* Sema::check_call(Expr* e, bool as_statement) {
  Expr* callee = e->lhs;
  if (callee->kind == ExprKind::Name) {
    std::string up = upper(callee->text);
    // a variable (FB instance) shadows a function of the same name
    Symbol* v = lookup_var(up);
    if (v && v->kind == SymKind::Var && v->storage != Storage::Result) {
      return check_fb_call(e, as_statement);
    }
    auto it = type_syms_.find(up);
    if (it != type_syms_.end() && it->second->kind == SymKind::Pou) {
      Pou* p = it->second->pou;
      if (p->kind != PouKind::Function) {
        error(callee->loc, q(callee->text) + " is not a function block instance (it is a function block type)");
        return set(e, T.error());
      }
      return check_function_call(e, p);
    }
    if (up == "AND" || up == "OR" || up == "XOR") return check_operator_call(e, up);
    Builtin b = find_builtin(up);
    if (b != Builtin::None) return check_builtin(e, b, up);
    if (const Type* conv = conversion_target(up, e)) return conv;
    if (v && v->storage == Storage::Result) {
      return check_function_call(e, v->pou);  // reported as recursion
    }
    if (it != type_syms_.end()) {
      error(callee->loc, q(callee->text) + " is not a function");
      return set(e, T.error());
    }
    if (enum_values_.count(up) || global_syms_.count(up)) {
      error(callee->loc, q(callee->text) + " is not a function");
      return set(e, T.error());
    }
    error(callee->loc, "undeclared identifier " + q(callee->text));
    for (auto& a : e->args) check_expr(a.value, nullptr);
    return set(e, T.error());
  }
  return check_fb_call(e, as_statement);
}

void Sema::record_call(Pou* callee, Loc loc) {
  if (!pou_) return;
  calls_[pou_].insert(callee);
  if (!first_call_loc_.count(callee) || pou_ == callee) first_call_loc_[callee] = loc;
}

std::vector<Symbol*> Sema::params_of(Pou* p) {
  std::vector<Symbol*> out;
  for (Symbol* s : proj_.pou_vars[p])
    if (s->section == VarSection::Input || s->section == VarSection::Output || s->section == VarSection::InOut)
      out.push_back(s);
  return out;
}

void Sema::bind_args(Expr* e, Pou* p, const std::string& shown_name, bool is_fb) {
  std::vector<Symbol*> params = params_of(p);
  e->bound.assign(params.size(), nullptr);
  bool any_formal = false, any_positional = false;
  for (auto& a : e->args) (a.name.empty() ? any_positional : any_formal) = true;
  if (any_formal && any_positional) {
    error(e->args[0].value->loc, "cannot mix formal (name := value) and positional arguments in a call to " +
                                     q(shown_name));
  }
  std::size_t pos = 0;
  for (auto& a : e->args) {
    int idx = -1;
    if (a.name.empty()) {
      if (pos >= params.size()) {
        error(e->lhs->loc, "too many arguments in call to " + q(shown_name));
        check_expr(a.value, nullptr);
        continue;
      }
      idx = static_cast<int>(pos++);
    } else {
      std::string up = upper(a.name);
      if (up == "EN" || up == "ENO") {
        error(a.name_loc, "EN/ENO are not supported");
        continue;
      }
      for (std::size_t i = 0; i < params.size(); ++i)
        if (upper(params[i]->name) == up) idx = static_cast<int>(i);
      if (idx < 0) {
        error(a.name_loc, "no parameter named " + q(a.name) + " in " + q(shown_name));
        check_expr(a.value, nullptr);
        continue;
      }
    }
    Symbol* prm = params[static_cast<std::size_t>(idx)];
    if (e->bound[static_cast<std::size_t>(idx)]) {
      error(a.name.empty() ? a.value->loc : a.name_loc, "parameter " + q(prm->name) + " is given twice");
      continue;
    }
    e->bound[static_cast<std::size_t>(idx)] = &a;
    if (prm->section == VarSection::Output) {
      if (!a.name.empty() && !a.is_output) {
        error(a.name_loc, "output " + q(prm->name) + " must be bound with '=>'");
        check_expr(a.value, nullptr);
        continue;
      }
      const Type* t = check_lvalue(a.value, true);
      if (t && !implicitly_converts(prm->type, t))
        error(a.value->loc, "implicit conversion from " + q(prm->type->name) + " to " + q(t->name) +
                                " is not allowed");
      if (a.negated && t && value_type(t)->kind != TypeKind::Bool)
        error(a.value->loc, "NOT => needs a BOOL output");
    } else {
      if (a.is_output) {
        error(a.name_loc, q(prm->name) + " is not an output; use ':='");
        check_expr(a.value, nullptr);
        continue;
      }
      if (prm->section == VarSection::InOut) {
        if (!is_variable(a.value)) {
          error(a.value->loc, "argument for VAR_IN_OUT " + q(prm->name) + " must be a variable");
          check_expr(a.value, nullptr);
          continue;
        }
        const Type* t = check_lvalue(a.value, false);
        if (t && !same_type(value_type(t), value_type(prm->type)) && t->cpp != prm->type->cpp)
          error(a.value->loc, "argument for VAR_IN_OUT " + q(prm->name) + " must have type " +
                                  q(prm->type->name) + ", found " + q(t->name));
      } else {
        check_value(a.value, prm->type);
      }
    }
  }
  // A non-formal call lists every input in order (IEC 61131-3 6.6.1.4); the missing input would
  // silently be 0.
  if (any_positional && !any_formal && !is_fb) {
    std::size_t inputs = 0;
    for (Symbol* prm : params)
      if (prm->section == VarSection::Input || prm->section == VarSection::InOut) ++inputs;
    std::size_t given = 0;
    for (std::size_t i = 0; i < pos && i < params.size(); ++i)
      if (params[i]->section == VarSection::Input || params[i]->section == VarSection::InOut) ++given;
    if (given < inputs) {
      for (std::size_t i = pos; i < params.size(); ++i)
        if (params[i]->section == VarSection::Input) {
          error(e->lhs->loc, "missing argument for input " + q(params[i]->name) + " in call to " + q(shown_name) +
                                 ": a positional call gives every input (" + std::to_string(inputs) + " expected, " +
                                 std::to_string(given) + " given)");
          break;
        }
    }
  }
  for (std::size_t i = 0; i < params.size(); ++i)
    if (!e->bound[i] && params[i]->section == VarSection::InOut)
      error(e->lhs->loc, "missing argument for VAR_IN_OUT " + q(params[i]->name));
}

bool Sema::is_variable(Expr* e) {
  while (e->kind == ExprKind::Paren) e = e->lhs;
  return e->kind == ExprKind::Name || e->kind == ExprKind::Member || e->kind == ExprKind::Index;
}

const Type* Sema::check_function_call(Expr* e, Pou* p) {
  e->sym = p->sym;
  record_call(p, e->lhs->loc);
  bind_args(e, p, p->name, false);
  const Type* rt = pou_scopes_[p].find(upper(p->name)) ? pou_scopes_[p].find(upper(p->name))->type : T.error();
  return set(e, rt);
}

const Type* Sema::check_fb_call(Expr* e, bool as_statement) {
  const Type* t = check_expr(e->lhs, nullptr);
  if (t->kind == TypeKind::Error) {
    for (auto& a : e->args) check_expr(a.value, nullptr);
    return set(e, T.error());
  }
  if (!t->is_pou_instance()) {
    error(e->lhs->loc, q(print_name(e->lhs)) + " is not a function block instance");
    for (auto& a : e->args) check_expr(a.value, nullptr);
    return set(e, T.error());
  }
  if (t->kind == TypeKind::Program && !in_test_) {
    error(e->lhs->loc, "programs are called by tasks, not by other POUs");
    return set(e, T.error());
  }
  if (!as_statement) {
    error(e->lhs->loc, q(print_name(e->lhs)) + " is not a function (a function block call is a statement)");
    return set(e, T.error());
  }
  record_call(t->pou, e->lhs->loc);
  bind_args(e, t->pou, print_name(e->lhs), true);
  return set(e, T.void_type());
}

}  // namespace stc::sema_detail
