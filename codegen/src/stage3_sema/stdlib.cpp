// Stage 3, the standard library's signatures: standard functions (numeric, selection, bit-shift,
// string), type conversions `<A>_TO_<B>`/`TRUNC`, the test assertions, and the prelude of standard FBs.
#include "stage3_sema/checker.hpp"

#include <algorithm>


namespace stc::sema_detail {

namespace {

struct BuiltinInfo {
  const char* name;
  Builtin id;
};

const BuiltinInfo kBuiltins[] = {
    {"ABS", Builtin::Abs},       {"SQRT", Builtin::Sqrt},     {"LN", Builtin::Ln},
    {"LOG", Builtin::Log},       {"EXP", Builtin::Exp},       {"SIN", Builtin::Sin},
    {"COS", Builtin::Cos},       {"TAN", Builtin::Tan},       {"ASIN", Builtin::Asin},
    {"ACOS", Builtin::Acos},     {"ATAN", Builtin::Atan},     {"EXPT", Builtin::Expt},
    {"MIN", Builtin::Min},       {"MAX", Builtin::Max},       {"LIMIT", Builtin::Limit},
    {"SEL", Builtin::Sel},       {"MUX", Builtin::Mux},       {"MOVE", Builtin::Move},
    {"ADD", Builtin::Add},       {"SUB", Builtin::Sub},       {"MUL", Builtin::Mul},
    {"DIV", Builtin::Div},       {"MOD", Builtin::Mod},       {"SHL", Builtin::Shl},
    {"SHR", Builtin::Shr},       {"ROL", Builtin::Rol},       {"ROR", Builtin::Ror},
    {"TRUNC", Builtin::Trunc},   {"LEN", Builtin::Len},       {"LEFT", Builtin::Left},
    {"RIGHT", Builtin::Right},   {"MID", Builtin::Mid},       {"CONCAT", Builtin::Concat},
    {"FIND", Builtin::Find},     {"INSERT", Builtin::Insert}, {"DELETE", Builtin::Delete},
    {"REPLACE", Builtin::Replace},
    {"ADD_TOD_TIME", Builtin::DateArith}, {"ADD_DT_TIME", Builtin::DateArith}, {"SUB_TOD_TIME", Builtin::DateArith},
    {"SUB_DT_TIME", Builtin::DateArith},  {"SUB_DATE_DATE", Builtin::DateArith}, {"SUB_TOD_TOD", Builtin::DateArith},
    {"SUB_DT_DT", Builtin::DateArith},    {"CONCAT_DATE_TOD", Builtin::ConcatDateTod},
    {"TIME_TO_NS", Builtin::TimeUnit},    {"TIME_TO_US", Builtin::TimeUnit},     {"TIME_TO_MS", Builtin::TimeUnit},
    {"TIME_TO_S", Builtin::TimeUnit},
};

// The named date and time functions of the 2nd edition's Table 30: operand types, operator.
struct DateSig {
  const char* name;
  TypeKind a, b;
  BinOp op;
};
const DateSig kDateSigs[] = {
    {"ADD_TOD_TIME", TypeKind::Tod, TypeKind::Time, BinOp::Add}, {"ADD_DT_TIME", TypeKind::Dt, TypeKind::Time, BinOp::Add},
    {"SUB_TOD_TIME", TypeKind::Tod, TypeKind::Time, BinOp::Sub}, {"SUB_DT_TIME", TypeKind::Dt, TypeKind::Time, BinOp::Sub},
    {"SUB_DATE_DATE", TypeKind::Date, TypeKind::Date, BinOp::Sub}, {"SUB_TOD_TOD", TypeKind::Tod, TypeKind::Tod, BinOp::Sub},
    {"SUB_DT_DT", TypeKind::Dt, TypeKind::Dt, BinOp::Sub},       {"CONCAT_DATE_TOD", TypeKind::Date, TypeKind::Tod, BinOp::Add},
};
const char* kind_name(TypeKind k) {
  return k == TypeKind::Date ? "a DATE" : k == TypeKind::Tod ? "a TIME_OF_DAY" : k == TypeKind::Dt ? "a DATE_AND_TIME" : "a TIME";
}
const BuiltinInfo kTestBuiltins[] = {
    {"ADVANCE_TIME", Builtin::AdvanceTime}, {"ASSERT_EQ", Builtin::AssertEq},
    {"ASSERT_NEQ", Builtin::AssertNeq},     {"ASSERT_TRUE", Builtin::AssertTrue},
    {"ASSERT_FALSE", Builtin::AssertFalse}, {"ASSERT_GT", Builtin::AssertGt},
    {"ASSERT_LT", Builtin::AssertLt},       {"ASSERT_GE", Builtin::AssertGe},
    {"ASSERT_LE", Builtin::AssertLe},       {"ASSERT_NEAR", Builtin::AssertNear},
};

}  // namespace

Builtin Sema::find_builtin(const std::string& up) {
  for (const auto& b : kBuiltins)
    if (up == b.name) return b.id;
  if (in_test_)
    for (const auto& b : kTestBuiltins)
      if (up == b.name) return b.id;
  return Builtin::None;
}

const Type* Sema::conversion_target(const std::string& up, Expr* e) {
  std::string from_name, to_name;
  bool trunc = false;
  auto pos = up.find("_TO_");
  if (up.rfind("TO_", 0) == 0) {
    to_name = up.substr(3);
  } else if (pos != std::string::npos) {
    from_name = up.substr(0, pos);
    to_name = up.substr(pos + 4);
  } else if ((pos = up.find("_TRUNC_")) != std::string::npos) {
    from_name = up.substr(0, pos);
    to_name = up.substr(pos + 7);
    trunc = true;
  } else if (up.rfind("TRUNC_", 0) == 0) {
    to_name = up.substr(6);
    trunc = true;
  } else {
    return nullptr;
  }
  const Type* to = T.elementary(to_name);
  const Type* from = from_name.empty() ? nullptr : T.elementary(from_name);
  if (!to || (!from_name.empty() && !from)) return nullptr;
  if (trunc && to->kind != TypeKind::Int) return nullptr;
  if (trunc && from && from->kind != TypeKind::Real) return nullptr;
  e->builtin = static_cast<int>(trunc ? Builtin::Trunc : Builtin::Convert);
  if (e->args.size() != 1) {
    error(e->lhs->loc, (e->args.size() > 1 ? "too many arguments in call to " : "missing argument in call to ") +
                           q(e->lhs->text));
    for (auto& a : e->args) check_expr(a.value, nullptr);
    return set(e, to);
  }
  Arg& a = e->args[0];
  if (!a.name.empty() && upper(a.name) != "IN") {
    error(a.name_loc, "no parameter named " + q(a.name) + " in " + q(e->lhs->text));
  }
  const Type* at = check_expr(a.value, from);
  if (at->kind == TypeKind::Error) return set(e, to);
  if (from) {
    convert_to(a.value, at, from);
  } else {
    if (at->is_untyped()) settle(a.value);
    from = value_type(a.value->type);
    if (trunc && from->kind != TypeKind::Real) {
      error(a.value->loc, "TRUNC needs a REAL or LREAL argument, found " + q(from->name));
    }
  }
  const Type* vf = value_type(from);
  if (vf->kind == TypeKind::Enum || !vf->is_elementary()) {
    error(a.value->loc, "cannot convert " + q(from->name));
  } else if ((vf->is_date() || to->is_date()) && vf != to) {
    // DT_TO_DATE, DT_TO_TOD; DATE/TOD/DT to an integer (days / ms / ms since 1970) or a string; a string
    // (the literal form) to DATE/TOD/DT
    bool ok = (vf->kind == TypeKind::Dt && (to->kind == TypeKind::Date || to->kind == TypeKind::Tod)) ||
              (vf->is_date() && (to->kind == TypeKind::Int || to->kind == TypeKind::Bits || to->kind == TypeKind::String)) ||
              (vf->kind == TypeKind::String && to->is_date());
    if (!ok) error(a.value->loc, "cannot convert " + q(vf->name) + " to " + q(to->name));
  }
  e->conv_from = value_type(from);
  return set(e, to);
}

const Type* Sema::check_builtin(Expr* e, Builtin b, const std::string& up) {
  e->builtin = static_cast<int>(b);
  std::vector<Expr*> args;
  for (auto& a : e->args) {
    if (a.is_output) {
      error(a.name_loc, q(up) + " has no outputs");
      return set(e, T.error());
    }
    args.push_back(a.value);
  }
  auto arity = [&](std::size_t lo, std::size_t hi) {
    if (args.size() < lo) {
      error(e->lhs->loc, "missing argument in call to " + q(e->lhs->text));
      return false;
    }
    if (args.size() > hi) {
      error(e->lhs->loc, "too many arguments in call to " + q(e->lhs->text));
      return false;
    }
    return true;
  };
  auto bad_arg = [&](Expr* a, const char* need) {
    error(a->loc, std::string("argument of ") + q(up) + " must be " + need + ", found " + q(value_type(a->type)->name));
    return set(e, T.error());
  };
  // The result of a string function: STRING or WSTRING as its string arguments, which must agree.
  auto str_result = [&](bool ok, std::initializer_list<Expr*> strs, const Type* result) -> const Type* {
    if (!ok) return set(e, T.error());
    const Type* first = value_type((*strs.begin())->type);
    for (Expr* a : strs)
      if (value_type(a->type)->wide != first->wide) {
        error(a->loc, "arguments of different types: " + q(first->name) + " and " + q(value_type(a->type)->name) +
                          " (STRING_TO_WSTRING / WSTRING_TO_STRING convert)");
        return set(e, T.error());
      }
    return set(e, result ? result : T.string_like(first, 254));
  };
  switch (b) {
    case Builtin::Abs:
    case Builtin::Sqrt: case Builtin::Ln: case Builtin::Log: case Builtin::Exp: case Builtin::Sin:
    case Builtin::Cos: case Builtin::Tan: case Builtin::Asin: case Builtin::Acos: case Builtin::Atan: {
      if (!arity(1, 1)) return set(e, T.error());
      const Type* t = check_expr(args[0], nullptr);
      if (t->kind == TypeKind::Error) return set(e, t);
      if (t->is_untyped()) {
        if (b == Builtin::Abs && t->kind == TypeKind::UntypedInt) settle(args[0]);
        else coerce(args[0], T.lreal());
      }
      const Type* vt = value_type(args[0]->type);
      if (b == Builtin::Abs ? !vt->is_numeric() : vt->kind != TypeKind::Real)
        return bad_arg(args[0], b == Builtin::Abs ? "a number" : "REAL or LREAL");
      return set(e, vt);
    }
    case Builtin::Expt: {
      if (!arity(2, 2)) return set(e, T.error());
      const Type* t = check_expr(args[0], nullptr);
      const Type* n = check_expr(args[1], nullptr);
      if (t->kind == TypeKind::Error || n->kind == TypeKind::Error) return set(e, T.error());
      if (t->is_untyped()) coerce(args[0], T.lreal());
      if (n->is_untyped()) settle(args[1]);
      const Type* vt = value_type(args[0]->type);
      if (vt->kind != TypeKind::Real) return bad_arg(args[0], "REAL or LREAL");
      if (!value_type(args[1]->type)->is_numeric()) return bad_arg(args[1], "a number");
      return set(e, vt);
    }
    case Builtin::Min: case Builtin::Max: case Builtin::Add: case Builtin::Mul: case Builtin::Sub:
    case Builtin::Div: case Builtin::Mod: case Builtin::Move: case Builtin::Limit: {
      std::size_t lo = b == Builtin::Move ? 1 : b == Builtin::Limit ? 3 : 2;
      std::size_t hi = (b == Builtin::Min || b == Builtin::Max || b == Builtin::Add || b == Builtin::Mul)
                           ? 64 : lo;
      if (!arity(lo, hi)) return set(e, T.error());
      const Type* c = common_of(args, nullptr);
      if (!c) return set(e, T.error());
      bool numeric_only = b == Builtin::Add || b == Builtin::Mul || b == Builtin::Sub || b == Builtin::Div;
      if (b == Builtin::Mod && !c->is_integer()) return bad_arg(args[0], "an integer");
      if (numeric_only && !c->is_numeric() && c->kind != TypeKind::Time) return bad_arg(args[0], "a number");
      if (!c->is_elementary() && c->kind != TypeKind::Enum && b != Builtin::Move)
        return bad_arg(args[0], "an elementary value");
      return set(e, c);
    }
    case Builtin::Sel: {
      if (!arity(3, 3)) return set(e, T.error());
      check_value(args[0], T.boolean());
      std::vector<Expr*> rest(args.begin() + 1, args.end());
      const Type* c = common_of(rest, nullptr);
      return set(e, c ? c : T.error());
    }
    case Builtin::Mux: {
      if (!arity(2, 64)) return set(e, T.error());
      const Type* k = check_expr(args[0], nullptr);
      if (k->is_untyped()) settle(args[0]);
      if (!value_type(args[0]->type)->is_integer() && k->kind != TypeKind::Error) return bad_arg(args[0], "an integer");
      std::vector<Expr*> rest(args.begin() + 1, args.end());
      const Type* c = common_of(rest, nullptr);
      return set(e, c ? c : T.error());
    }
    case Builtin::Shl: case Builtin::Shr: case Builtin::Rol: case Builtin::Ror: {
      if (!arity(2, 2)) return set(e, T.error());
      const Type* t = check_expr(args[0], nullptr);
      const Type* n = check_expr(args[1], nullptr);
      if (t->kind == TypeKind::Error || n->kind == TypeKind::Error) return set(e, T.error());
      if (t->is_untyped()) settle(args[0]);
      if (n->is_untyped()) settle(args[1]);
      const Type* vt = value_type(args[0]->type);
      if (vt->kind != TypeKind::Bits && vt->kind != TypeKind::Int) return bad_arg(args[0], "a bit string");
      if (!value_type(args[1]->type)->is_integer()) return bad_arg(args[1], "an integer");
      return set(e, vt);
    }
    case Builtin::Trunc: {
      if (!arity(1, 1)) return set(e, T.error());
      const Type* t = check_expr(args[0], nullptr);
      if (t->kind == TypeKind::Error) return set(e, t);
      if (t->is_untyped()) coerce(args[0], T.lreal());
      if (value_type(args[0]->type)->kind != TypeKind::Real) return bad_arg(args[0], "REAL or LREAL");
      e->conv_from = value_type(args[0]->type);
      return set(e, T.dint());
    }
    case Builtin::Len: {
      if (!arity(1, 1)) return set(e, T.error());
      if (!string_arg(args[0], up)) return set(e, T.error());
      return set(e, T.int16());
    }
    case Builtin::Left: case Builtin::Right: {
      if (!arity(2, 2)) return set(e, T.error());
      bool ok = string_arg(args[0], up);
      ok = int_arg(args[1], up) && ok;
      return str_result(ok, {args[0]}, nullptr);
    }
    case Builtin::Mid: case Builtin::Delete: {
      if (!arity(3, 3)) return set(e, T.error());
      bool ok = string_arg(args[0], up);
      ok = int_arg(args[1], up) && ok;
      ok = int_arg(args[2], up) && ok;
      return str_result(ok, {args[0]}, nullptr);
    }
    case Builtin::Concat: {
      if (!arity(2, 64)) return set(e, T.error());
      bool ok = true;
      for (Expr* a : args) ok = string_arg(a, up) && ok;
      if (!ok) return set(e, T.error());
      for (Expr* a : args)
        if (const Type* r = str_result(true, {args[0], a}, nullptr); r->kind == TypeKind::Error) return r;
      return set(e, T.string_like(value_type(args[0]->type), 254));
    }
    case Builtin::Find: {
      if (!arity(2, 2)) return set(e, T.error());
      bool ok = string_arg(args[0], up);
      ok = string_arg(args[1], up) && ok;
      return str_result(ok, {args[0], args[1]}, T.int16());
    }
    case Builtin::Insert: {
      if (!arity(3, 3)) return set(e, T.error());
      bool ok = string_arg(args[0], up);
      ok = string_arg(args[1], up) && ok;
      ok = int_arg(args[2], up) && ok;
      return str_result(ok, {args[0], args[1]}, nullptr);
    }
    case Builtin::Replace: {
      if (!arity(4, 4)) return set(e, T.error());
      bool ok = string_arg(args[0], up);
      ok = string_arg(args[1], up) && ok;
      ok = int_arg(args[2], up) && ok;
      ok = int_arg(args[3], up) && ok;
      return str_result(ok, {args[0], args[1]}, nullptr);
    }
    case Builtin::DateArith:
    case Builtin::ConcatDateTod: {
      if (!arity(2, 2)) return set(e, T.error());
      const DateSig* sig = nullptr;
      for (const auto& d : kDateSigs)
        if (up == d.name) sig = &d;
      const Type* ta = value_type(check_expr(args[0], nullptr));
      const Type* tb = value_type(check_expr(args[1], nullptr));
      if (ta->kind == TypeKind::Error || tb->kind == TypeKind::Error) return set(e, T.error());
      if (ta->kind != sig->a) return bad_arg(args[0], kind_name(sig->a));
      if (tb->kind != sig->b) return bad_arg(args[1], kind_name(sig->b));
      if (b == Builtin::ConcatDateTod) return set(e, T.dt());
      // The call becomes the operator it names (a parenthesis around it), so the emitter needs no new case.
      Expr* bin = ast_.make<Expr>();
      bin->kind = ExprKind::Binary;
      bin->loc = args[0]->loc;
      bin->op_loc = e->lhs->loc;
      bin->binop = sig->op;
      bin->lhs = args[0];
      bin->rhs = args[1];
      bin->depth = std::max(args[0]->depth, args[1]->depth) + 1;
      bin->op_type = ta;
      set(bin, sig->a == sig->b ? T.time() : ta);
      e->kind = ExprKind::Paren;
      e->builtin = -1;
      e->lhs = bin;
      e->args.clear();
      return set(e, bin->type);
    }
    case Builtin::TimeUnit: {
      if (!arity(1, 1)) return set(e, T.error());
      const Type* t = check_expr(args[0], T.time());
      if (t->kind == TypeKind::Error) return set(e, t);
      if (value_type(t)->kind != TypeKind::Time) return bad_arg(args[0], "a TIME");
      return set(e, up == "TIME_TO_S" ? T.lreal() : T.lint());
    }
    case Builtin::AdvanceTime: {
      if (!arity(1, 1)) return set(e, T.error());
      const Type* t = check_expr(args[0], nullptr);
      if (t->is_untyped()) coerce(args[0], T.lint());
      const Type* vt = value_type(args[0]->type);
      if (vt->kind != TypeKind::Time && vt->kind != TypeKind::Int && t->kind != TypeKind::Error)
        return bad_arg(args[0], "TIME or an integer number of nanoseconds");
      return set(e, T.void_type());
    }
    case Builtin::AssertTrue: case Builtin::AssertFalse: {
      if (!arity(1, 2)) return set(e, T.error());
      check_value(args[0], T.boolean());
      if (args.size() == 2) string_arg(args[1], up);
      return set(e, T.void_type());
    }
    case Builtin::AssertEq: case Builtin::AssertNeq: case Builtin::AssertGt: case Builtin::AssertLt:
    case Builtin::AssertGe: case Builtin::AssertLe: {
      if (!arity(2, 3)) return set(e, T.error());
      std::vector<Expr*> two(args.begin(), args.begin() + 2);
      const Type* c = common_of(two, nullptr);
      if (c && !(c->is_elementary() || c->kind == TypeKind::Enum)) {
        error(args[0]->loc, q(up) + " compares elementary values, not " + q(c->name));
      }
      if (args.size() == 3) string_arg(args[2], up);
      e->op_type = c;
      return set(e, T.void_type());
    }
    case Builtin::AssertNear: {
      if (!arity(3, 4)) return set(e, T.error());
      std::vector<Expr*> three(args.begin(), args.begin() + 3);
      const Type* c = common_of(three, nullptr);
      if (c && c->is_untyped()) c = T.lreal();
      if (c && c->kind == TypeKind::Int) c = T.lreal();
      if (c && !c->is_numeric()) error(args[0]->loc, "ASSERT_NEAR compares numbers, not " + q(c->name));
      if (c) for (Expr* a : three) if (a->type && a->type->is_untyped()) coerce(a, T.lreal());
      if (args.size() == 4) string_arg(args[3], up);
      e->op_type = c;
      return set(e, T.void_type());
    }
    case Builtin::Convert:
    case Builtin::None: break;
  }
  return set(e, T.error());
}

const Type* Sema::check_operator_call(Expr* e, const std::string& up) {
  std::vector<Expr*> args;
  for (std::size_t i = 0; i < e->args.size(); ++i) {
    const Arg& a = e->args[i];
    if (a.is_output || (!a.name.empty() && upper(a.name) != "IN" + std::to_string(i + 1))) {
      error(a.name_loc, "no parameter named " + q(a.name) + " in " + q(up) + " (its inputs are IN1, IN2, ...)");
      return set(e, T.error());
    }
    args.push_back(a.value);
  }
  if (args.size() < 2) {
    error(e->lhs->loc, "missing argument in call to " + q(up));
    for (Expr* a : args) check_expr(a, nullptr);
    return set(e, T.error());
  }
  BinOp op = up == "AND" ? BinOp::And : up == "OR" ? BinOp::Or : BinOp::Xor;
  Expr* chain = args[0];
  for (std::size_t i = 1; i < args.size(); ++i) {
    Expr* b = ast_.make<Expr>();
    b->kind = ExprKind::Binary;
    b->loc = chain->loc;
    b->op_loc = e->lhs->loc;
    b->binop = op;
    b->lhs = chain;
    b->rhs = args[i];
    b->depth = std::max(chain->depth, args[i]->depth) + 1;
    chain = b;
  }
  // The call node becomes a parenthesis around the chain, so that the emitter needs no new case.
  e->kind = ExprKind::Paren;
  e->lhs = chain;
  e->args.clear();
  return check_expr(e, nullptr);
}

bool Sema::string_arg(Expr* a, const std::string& fn) {
  const Type* t = check_expr(a, nullptr);
  if (t->kind == TypeKind::Error) return false;
  if (t->kind != TypeKind::String) {
    error(a->loc, "argument of " + q(fn) + " must be a STRING or WSTRING, found " + q(value_type(t)->name));
    return false;
  }
  return true;
}

bool Sema::int_arg(Expr* a, const std::string& fn) {
  const Type* t = check_expr(a, T.int16());
  if (t->kind == TypeKind::Error) return false;
  if (t->is_untyped()) settle(a);
  if (!value_type(a->type)->is_integer()) {
    error(a->loc, "argument of " + q(fn) + " must be an integer, found " + q(value_type(a->type)->name));
    return false;
  }
  return true;
}

const Type* Sema::common_of(const std::vector<Expr*>& args, const Type* hint) {
  std::vector<const Type*> ts;
  for (Expr* a : args) ts.push_back(check_expr(a, hint));
  for (const Type* t : ts)
    if (t->kind == TypeKind::Error) return nullptr;
  const Type* c = value_type(ts[0]);
  for (std::size_t i = 1; i < ts.size(); ++i) {
    const Type* n = common_type(c, value_type(ts[i]));
    if (!n) {
      error(args[i]->loc, "arguments of different types: " + q(c->name) + " and " + q(value_type(ts[i])->name));
      return nullptr;
    }
    c = n;
  }
  if (c->is_untyped()) {
    bool all_const = true;
    for (Expr* a : args) all_const = all_const && a->constant;
    c = c->kind == TypeKind::UntypedReal ? T.lreal() : T.dint();
    if (c == T.dint() && all_const)
      for (Expr* a : args)
        if (!int_fits(a->cval, T.dint())) c = T.lint();
  }
  for (Expr* a : args) coerce(a, c);
  return c;
}

}  // namespace stc::sema_detail

namespace stc {

const char* prelude_source() {
  static const char* fixed_part = R"ST(
FUNCTION_BLOCK R_TRIG
  VAR_INPUT CLK : BOOL; END_VAR
  VAR_OUTPUT Q : BOOL; END_VAR
END_FUNCTION_BLOCK
FUNCTION_BLOCK F_TRIG
  VAR_INPUT CLK : BOOL; END_VAR
  VAR_OUTPUT Q : BOOL; END_VAR
END_FUNCTION_BLOCK
FUNCTION_BLOCK SR
  VAR_INPUT S1 : BOOL; R : BOOL; END_VAR
  VAR_OUTPUT Q1 : BOOL; END_VAR
END_FUNCTION_BLOCK
FUNCTION_BLOCK RS
  VAR_INPUT S : BOOL; R1 : BOOL; END_VAR
  VAR_OUTPUT Q1 : BOOL; END_VAR
END_FUNCTION_BLOCK
FUNCTION_BLOCK TON
  VAR_INPUT IN : BOOL; PT : TIME; END_VAR
  VAR_OUTPUT Q : BOOL; ET : TIME; END_VAR
END_FUNCTION_BLOCK
FUNCTION_BLOCK TOF
  VAR_INPUT IN : BOOL; PT : TIME; END_VAR
  VAR_OUTPUT Q : BOOL; ET : TIME; END_VAR
END_FUNCTION_BLOCK
FUNCTION_BLOCK TP
  VAR_INPUT IN : BOOL; PT : TIME; END_VAR
  VAR_OUTPUT Q : BOOL; ET : TIME; END_VAR
END_FUNCTION_BLOCK
)ST";
  // The counters for each integer type of IEC 61131-3 (2nd ed. table 35; 3rd ed. table 45): CTU is
  // CTU_INT, and CTU_DINT, … count in their type (the support library's CTU_T<T>).
  static const std::string all = [] {
    std::string s = fixed_part;
    for (const char* t : {"", "_INT", "_DINT", "_LINT", "_UDINT", "_ULINT"}) {
      std::string pv = *t ? std::string(t + 1) : std::string("INT");
      s += std::string("FUNCTION_BLOCK CTU") + t + "\n  VAR_INPUT CU : BOOL; R : BOOL; PV : " + pv +
           "; END_VAR\n  VAR_OUTPUT Q : BOOL; CV : " + pv + "; END_VAR\nEND_FUNCTION_BLOCK\n";
      s += std::string("FUNCTION_BLOCK CTD") + t + "\n  VAR_INPUT CD : BOOL; LD : BOOL; PV : " + pv +
           "; END_VAR\n  VAR_OUTPUT Q : BOOL; CV : " + pv + "; END_VAR\nEND_FUNCTION_BLOCK\n";
      s += std::string("FUNCTION_BLOCK CTUD") + t +
           "\n  VAR_INPUT CU : BOOL; CD : BOOL; R : BOOL; LD : BOOL; PV : " + pv +
           "; END_VAR\n  VAR_OUTPUT QU : BOOL; QD : BOOL; CV : " + pv + "; END_VAR\nEND_FUNCTION_BLOCK\n";
    }
    return s;
  }();
  return all.c_str();
}

}  // namespace stc
