// Stage 3, name resolution: collecting the declared names, integer constants known before types,
// types as written -> semantic types, variable declarations and scopes, VAR_EXTERNAL binding, lookup.
#include "stage3_sema/checker.hpp"

#include <algorithm>
#include <set>

namespace stc::sema_detail {

void Sema::declare_type_name(const std::string& name, Loc loc, Symbol* s) {
  std::string up = upper(name);
  auto it = type_syms_.find(up);
  if (it != type_syms_.end()) {
    error(loc, "duplicate declaration of " + q(name));
    return;
  }
  type_syms_[up] = s;
}

void Sema::prescan_constants(const std::vector<VarBlock*>& blocks, std::unordered_map<std::string, __int128>& out) {
  // Iterate to a fixed point so that constants may refer to constants declared after them.
  for (int round = 0; round < 8; ++round) {
    bool changed = false;
    for (VarBlock* b : blocks) {
      if (!b->constant) continue;
      for (VarDecl* v : b->vars) {
        if (!v->type || v->type->kind != TypeSpecKind::Named || !v->init || v->init->kind != InitKind::Expr) continue;
        const Type* t = T.elementary(upper(v->type->name));
        if (!t || (t->kind != TypeKind::Int && t->kind != TypeKind::Bits)) continue;
        std::string up = upper(v->name);
        if (out.count(up)) continue;
        auto cv = const_int(v->init->expr);
        if (cv) {
          out[up] = *cv;
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
}

void Sema::collect() {
  for (CompilationUnit* cu : ast_.units) {
    for (TypeDecl* td : cu->types) {
      Symbol* s = proj_.new_symbol();
      s->kind = SymKind::Type;
      s->name = td->name;
      s->cpp = proj_.names.outer(td->name);
      s->loc = td->loc;
      s->type_decl = td;
      td->sym = s;
      declare_type_name(td->name, td->loc, s);
    }
    for (Pou* p : cu->pous) {
      Symbol* s = proj_.new_symbol();
      s->kind = SymKind::Pou;
      s->name = p->name;
      s->cpp = p->builtin ? "iec::" + upper(p->name) : proj_.names.outer(p->name);
      s->loc = p->loc;
      s->pou = p;
      p->sym = s;
      if (p->kind != PouKind::Function) {
        Type* t = T.make(p->kind == PouKind::FunctionBlock ? TypeKind::FunctionBlock : TypeKind::Program);
        t->name = p->name;
        t->cpp = s->cpp;
        t->pou = p;
        t->builtin_fb = p->builtin;
        s->type = t;
      }
      declare_type_name(p->name, p->loc, s);
      pous_.push_back(p);
    }
    for (VarBlock* b : cu->globals) global_blocks_.push_back(b);
    for (Configuration* c : cu->configs) {
      configs_.push_back(c);
      for (VarBlock* b : c->globals) global_blocks_.push_back(b);
      for (Resource* r : c->resources)
        for (VarBlock* b : r->globals) global_blocks_.push_back(b);
    }
  }
  prescan_constants(global_blocks_, global_consts_);
  for (Pou* p : pous_) {
    prescan_pou_ = p;
    prescan_constants(p->blocks, local_consts_[p]);
  }
  prescan_pou_ = nullptr;
}

std::optional<__int128> Sema::const_int(Expr* e) {
  if (!e) return std::nullopt;
  switch (e->kind) {
    case ExprKind::IntLit: return static_cast<__int128>(e->ival);
    case ExprKind::Paren: return const_int(e->lhs);
    case ExprKind::TypedLit: {
      if (e->lhs && (e->lhs->kind == ExprKind::IntLit || e->lhs->kind == ExprKind::Unary)) return const_int(e->lhs);
      if (e->lhs && e->lhs->kind == ExprKind::Name) {
        Symbol* s = enum_member(e->text, e->lhs->text);
        if (s) return s->enum_value;
      }
      return std::nullopt;
    }
    case ExprKind::Unary: {
      auto v = const_int(e->lhs);
      if (!v) return std::nullopt;
      if (e->unop == UnOp::Neg) return -*v;
      if (e->unop == UnOp::Plus) return *v;
      return std::nullopt;
    }
    case ExprKind::Binary: {
      auto a = const_int(e->lhs);
      auto b = const_int(e->rhs);
      if (!a || !b) return std::nullopt;
      const __int128 lim = static_cast<__int128>(1) << 100;
      if (*a > lim || *a < -lim || *b > lim || *b < -lim) return std::nullopt;
      switch (e->binop) {
        case BinOp::Add: return *a + *b;
        case BinOp::Sub: return *a - *b;
        case BinOp::Mul: {
          const __int128 m = static_cast<__int128>(1) << 62;
          if (*a > m || *a < -m || *b > m || *b < -m) return std::nullopt;
          return *a * *b;
        }
        case BinOp::Div: if (*b == 0) return std::nullopt; return *a / *b;
        case BinOp::Mod: if (*b == 0) return std::nullopt; return *a % *b;
        default: return std::nullopt;
      }
    }
    case ExprKind::Name: {
      Symbol* s = scope_ ? scope_->find(upper(e->text)) : nullptr;
      if (!s) {
        auto it = global_syms_.find(upper(e->text));
        if (it != global_syms_.end()) s = it->second;
      }
      if (s && s->kind == SymKind::Var && s->global) s = s->global;
      if (s && s->kind == SymKind::Var && s->constant && s->has_const_value) {
        s->used = true;
        return s->const_value;
      }
      if (s && s->kind == SymKind::Var && s->section == VarSection::External && !s->global) {
        auto gc = global_consts_.find(upper(e->text));  // VAR_EXTERNAL CONSTANT before binding
        if (gc != global_consts_.end()) {
          s->used = true;
          return gc->second;
        }
      }
      if (!s) {
        const Pou* owner = prescan_pou_ ? prescan_pou_ : pou_ ? pou_ : declaring_pou_;
        if (owner) {
          auto lc = local_consts_.find(owner);
          if (lc != local_consts_.end()) {
            auto v = lc->second.find(upper(e->text));
            if (v != lc->second.end()) {
              used_consts_[owner].insert(upper(e->text));
              return v->second;
            }
          }
        }
        auto gc = global_consts_.find(upper(e->text));
        if (gc != global_consts_.end() && (!owner || has_external(owner, upper(e->text)))) return gc->second;
        auto it = enum_values_.find(upper(e->text));
        if (it != enum_values_.end() && it->second.size() == 1) return it->second[0]->enum_value;
      }
      return std::nullopt;
    }
    default: return std::nullopt;
  }
}

int64_t Sema::require_const_int(Expr* e, const char* what) {
  auto v = const_int(e);
  if (!v) {
    if (e) error(e->loc, std::string(what) + " must be a constant integer expression");
    return 0;
  }
  if (*v > INT64_MAX || *v < INT64_MIN) {
    error(e->loc, std::string(what) + " is out of range");
    return 0;
  }
  return static_cast<int64_t>(*v);
}

Symbol* Sema::enum_member(const std::string& type_name, const std::string& member) {
  auto it = type_syms_.find(upper(type_name));
  if (it == type_syms_.end()) return nullptr;
  const Type* t = resolve_type_decl(it->second);
  if (!t || t->kind != TypeKind::Enum) return nullptr;
  auto vit = enum_values_.find(upper(member));
  if (vit == enum_values_.end()) return nullptr;
  for (Symbol* s : vit->second)
    if (s->type == t) return s;
  return nullptr;
}

const Type* Sema::resolve_type_decl(Symbol* s) {
  if (s->kind == SymKind::Pou) return s->type;
  if (s->type) return s->type;
  if (resolving_.count(s)) {
    error(s->loc, "recursive type " + q(s->name));
    s->type = T.error();
    return s->type;
  }
  resolving_.insert(s);
  const Type* t = resolve_spec(s->type_decl->spec, s->type_decl);
  resolving_.erase(s);
  s->type = t;
  if (s->type_decl->init) {
    Scope* saved = scope_;
    scope_ = &global_scope_;
    check_initializer(s->type_decl->init, t);
    scope_ = saved;
  }
  return t;
}

const Type* Sema::resolve_spec(TypeSpec* ts, TypeDecl* decl) {
  if (!ts) return T.error();
  if (ts->resolved && !decl) return ts->resolved;
  const Type* r = T.error();
  switch (ts->kind) {
    case TypeSpecKind::Named: {
      std::string up = upper(ts->name);
      if (const Type* e = T.elementary(up)) {
        r = e;
        break;
      }
      if (up == "LTIME" || up == "CHAR" || up == "WCHAR" || up == "LDATE" || up == "LTOD" ||
          up == "LDT") {
        error(ts->loc, "type " + q(up) + " is not supported by stc");
        break;
      }
      auto it = type_syms_.find(up);
      if (it == type_syms_.end()) {
        error(ts->loc, "unknown type " + q(ts->name));
        break;
      }
      Symbol* s = it->second;
      if (s->kind == SymKind::Pou && s->pou->kind == PouKind::Function) {
        error(ts->loc, q(ts->name) + " is a function, not a type");
        break;
      }
      r = resolve_type_decl(s);
      break;
    }
    case TypeSpecKind::String: {
      int64_t n = ts->length ? require_const_int(ts->length, "string length") : 80;
      if (n < 1 || n > 65535) {
        error(ts->length ? ts->length->loc : ts->loc, "string length must be between 1 and 65535");
        n = 80;
      }
      r = ts->wide ? T.wstring_of(n) : T.string_of(n);
      break;
    }
    case TypeSpecKind::Array: {
      std::vector<ArrayBounds> dims;
      for (auto& d : ts->dims) {
        int64_t lo = require_const_int(d.lo, "array bound");
        int64_t hi = require_const_int(d.hi, "array bound");
        if (hi < lo) {
          error(d.lo->loc, "array upper bound " + std::to_string(hi) + " is below its lower bound " +
                               std::to_string(lo));
          hi = lo;
        }
        if (static_cast<__int128>(hi) - lo > 100000000) {
          error(d.lo->loc, "array is too large");
          hi = lo;
        }
        dims.push_back({lo, hi});
      }
      __int128 elements = 1;
      for (auto& d : dims) elements *= static_cast<__int128>(d.hi) - d.lo + 1;
      if (elements > 100000000) {
        error(ts->loc, "array is too large");
        for (auto& d : dims) d.hi = d.lo;
      }
      const Type* elem = resolve_spec(ts->elem);
      if (elem->kind == TypeKind::Program) error(ts->elem->loc, "arrays of programs are not allowed");
      if (elem->kind == TypeKind::Error) break;
      // ARRAY[..] OF ARRAY[..] OF T is the same as a multi-dimensional array for C++ purposes
      r = T.array_of(elem, dims);
      break;
    }
    case TypeSpecKind::Subrange: {
      const Type* base = T.elementary(upper(ts->name));
      if (!base || base->kind != TypeKind::Int) {
        if (!base && type_syms_.count(upper(ts->name)) == 0)
          error(ts->loc, "unknown type " + q(ts->name));
        else
          error(ts->loc, "a subrange needs an integer base type");
        break;
      }
      Type* t = T.make(TypeKind::Subrange);
      t->base = base;
      t->lo = require_const_int(ts->lo, "subrange bound");
      t->hi = require_const_int(ts->hi, "subrange bound");
      if (!int_fits(t->lo, base) || !int_fits(t->hi, base) || t->hi < t->lo)
        error(ts->lo->loc, "invalid subrange bounds for " + q(base->name));
      t->name = decl ? decl->name : base->name + "(" + std::to_string(t->lo) + ".." + std::to_string(t->hi) + ")";
      t->cpp = base->cpp;
      t->decl = decl;
      r = t;
      break;
    }
    case TypeSpecKind::Enum: {
      Type* t = T.make(TypeKind::Enum);
      t->decl = decl;
      t->base = T.dint();
      if (!ts->name.empty()) {
        const Type* base = T.elementary(upper(ts->name));
        if (!base || (base->kind != TypeKind::Int && base->kind != TypeKind::Bits)) {
          error(ts->loc, "the base type of an enumeration must be an integer type");
        } else {
          t->base = base;
        }
      }
      if (decl) {
        t->name = decl->name;
        t->cpp = proj_.names.outer(decl->name);
      } else {
        t->name = "enumeration";
        t->cpp = "stc_enum" + std::to_string(++anon_enum_counter_);
      }
      int64_t next = 0;
      std::set<std::string> seen;
      for (auto& v : ts->values) {
        int64_t val = v.value ? require_const_int(v.value, "enumeration value") : next;
        if (!seen.insert(upper(v.name)).second) error(v.loc, "duplicate declaration of " + q(v.name));
        t->values.push_back({v.name, val, v.loc});
        if (val == INT64_MAX) {
          next = val;  // a following implicit value would overflow; it is reported as out of range
        } else {
          next = val + 1;
        }
        if (!int_fits(val, t->base)) error(v.loc, "enumeration value " + std::to_string(val) + " out of range for " + q(t->base->name));
      }
      for (auto& m : t->values) {
        Symbol* s = proj_.new_symbol();
        s->kind = SymKind::EnumValue;
        s->name = m.name;
        s->cpp = t->cpp + "::" + proj_.names.inner(m.name);
        s->loc = m.loc;
        s->type = t;
        s->enum_value = m.value;
        enum_values_[upper(m.name)].push_back(s);
      }
      proj_.enums.push_back(t);
      r = t;
      break;
    }
    case TypeSpecKind::Struct: {
      if (!decl) {
        error(ts->loc, "a STRUCT must be declared in a TYPE block");
        break;
      }
      Type* t = T.make(TypeKind::Struct);
      t->name = decl->name;
      t->cpp = proj_.names.outer(decl->name);
      t->decl = decl;
      // Register before resolving members so that a self-reference is reported as recursive.
      std::set<std::string> seen;
      for (VarDecl* m : ts->members) {
        if (!seen.insert(upper(m->name)).second) error(m->loc, "duplicate declaration of " + q(m->name));
        const Type* mt = resolve_spec(m->type);
        if (mt->is_pou_instance()) error(m->type->loc, "a STRUCT cannot contain function block instances");
        t->members.push_back({m->name, mt, m, m->init ? m->init : type_default_init(m->type)});
      }
      r = t;
      for (auto& m : t->members)
        if (m.decl->init) {
          Scope* saved = scope_;
          scope_ = &global_scope_;
          check_initializer(m.decl->init, m.type);
          scope_ = saved;
        }
      break;
    }
  }
  if (!decl) ts->resolved = r;
  return r;
}

Initializer* Sema::type_default_init(TypeSpec* ts) {
  for (int guard = 0; ts && ts->kind == TypeSpecKind::Named && guard < 64; ++guard) {
    auto it = type_syms_.find(upper(ts->name));
    if (it == type_syms_.end() || it->second->kind != SymKind::Type) return nullptr;
    TypeDecl* td = it->second->type_decl;
    if (td->init) return td->init;
    ts = td->spec;
  }
  return nullptr;
}

Symbol* Sema::declare_var(Scope& scope, VarDecl* v, Pou* owner, Storage storage) {
  std::string up = upper(v->name);
  if (scope.names.count(up)) {
    error(v->loc, "duplicate declaration of " + q(v->name));
    return nullptr;
  }
  Symbol* s = proj_.new_symbol();
  s->kind = SymKind::Var;
  s->name = v->name;
  s->cpp = storage == Storage::Global ? proj_.names.outer(v->name) : proj_.names.inner(v->name);
  s->loc = v->loc;
  s->decl = v;
  s->section = v->section;
  s->constant = v->constant;
  s->pou = owner;
  s->storage = storage;
  s->type = resolve_spec(v->type);
  s->init = v->init ? v->init : type_default_init(v->type);
  v->sym = s;
  scope.names[up] = s;
  if (s->type->kind == TypeKind::Program && owner && v->section != VarSection::External)
    error(v->type->loc, "a program cannot be instantiated inside a POU");
  return s;
}

bool Sema::has_external(const Pou* p, const std::string& up) {
  for (VarBlock* b : p->blocks)
    if (b->section == VarSection::External)
      for (VarDecl* v : b->vars)
        if (upper(v->name) == up) return true;
  return false;
}

void Sema::declare_pou_vars(Pou* p) {
  declaring_pou_ = p;
  Scope& sc = pou_scopes_[p];
  sc.parent = nullptr;
  scope_ = &sc;  // earlier CONSTANTs may size later arrays
  auto& list = proj_.pou_vars[p];
  for (VarBlock* b : p->blocks) {
    for (VarDecl* v : b->vars) {
      Storage st = Storage::Member;
      if (p->kind == PouKind::Function) {
        st = (v->section == VarSection::InOut || v->section == VarSection::Output) ? Storage::RefParam
                                                                                   : Storage::Local;
      } else if (v->section == VarSection::InOut) {
        st = Storage::InOutMember;
      } else if (v->section == VarSection::Temp) {
        st = Storage::Local;
      }
      if (v->section == VarSection::External) st = Storage::Global;
      if (v->section == VarSection::Global) {
        error(b->loc, "VAR_GLOBAL is only allowed in a CONFIGURATION, a RESOURCE or a global variable list");
        continue;
      }
      if (p->kind == PouKind::Function && v->section == VarSection::External && false) continue;
      Symbol* s = declare_var(sc, v, p, st);
      if (!s) continue;
      list.push_back(s);
      if (!v->located.empty() && p->kind != PouKind::Program && v->section != VarSection::External)
        error(v->loc, "located variables (AT %…) are only allowed in programs and global variable lists");
      if (s->constant && s->type->is_integer() && s->init && s->init->kind == InitKind::Expr) {
        auto cv = const_int(s->init->expr);
        if (cv) {
          s->has_const_value = true;
          s->const_value = *cv;
        }
      }
    }
  }
  if (p->kind == PouKind::Function) {
    const Type* rt = p->result ? resolve_spec(p->result) : T.error();
    if (rt->is_pou_instance()) error(p->result->loc, "a function cannot return a function block instance");
    if (sc.names.count(upper(p->name))) error(p->loc, "duplicate declaration of " + q(p->name));
    Symbol* res = proj_.new_symbol();
    res->kind = SymKind::Var;
    res->name = p->name;
    res->cpp = "stc_result";
    res->loc = p->loc;
    res->type = rt;
    res->storage = Storage::Result;
    res->pou = p;
    res->used = true;
    sc.names[upper(p->name)] = res;
  }
  scope_ = nullptr;
  declaring_pou_ = nullptr;
}

void Sema::declare_globals(VarBlock* b) {
  for (VarDecl* v : b->vars) {
    std::string up = upper(v->name);
    if (global_syms_.count(up)) {
      error(v->loc, "duplicate declaration of " + q(v->name));
      continue;
    }
    Scope tmp;
    scope_ = &global_scope_;
    Symbol* s = declare_var(tmp, v, nullptr, Storage::Global);
    scope_ = nullptr;
    if (!s) continue;
    s->section = VarSection::Global;
    s->used = true;  // globals belong to the whole configuration
    global_syms_[up] = s;
    global_scope_.names[up] = s;
    proj_.globals.push_back(s);
    if (s->constant && s->type->is_integer() && s->init && s->init->kind == InitKind::Expr) {
      scope_ = &global_scope_;
      auto cv = const_int(s->init->expr);
      scope_ = nullptr;
      if (cv) {
        s->has_const_value = true;
        s->const_value = *cv;
      }
    }
  }
  scope_ = &global_scope_;
  for (VarDecl* v : b->vars)
    if (v->sym && v->sym->init) check_initializer(v->sym->init, v->sym->type);
  scope_ = nullptr;
}

void Sema::bind_externals(Pou* p) {
  for (Symbol* s : proj_.pou_vars[p]) {
    if (s->section != VarSection::External) continue;
    auto it = global_syms_.find(upper(s->name));
    if (it == global_syms_.end()) {
      error(s->loc, "VAR_EXTERNAL " + q(s->name) + " has no matching VAR_GLOBAL");
      continue;
    }
    Symbol* g = it->second;
    if (!same_type(value_type(g->type), value_type(s->type)) && s->type->kind != TypeKind::Error)
 error(s->loc, "type of VAR_EXTERNAL " + q(s->name) + " does not match its VAR_GLOBAL");
    s->global = g;
    s->cpp = g->cpp;
    s->constant = s->constant || g->constant;
    s->has_const_value = g->has_const_value;
    s->const_value = g->const_value;
  }
}

Symbol* Sema::pou_member(const Pou* p, const std::string& name) {
  auto it = pou_scopes_.find(p);
  if (it == pou_scopes_.end()) return nullptr;
  auto m = it->second.names.find(upper(name));
  if (m == it->second.names.end() || m->second->storage == Storage::Result) return nullptr;
  return m->second;
}

Symbol* Sema::lookup_var(const std::string& up) {
  if (scope_) {
    if (Symbol* s = scope_->find(up)) return s;
  }
  if (in_test_ || (!pou_ && scope_ == &global_scope_)) {
    auto it = global_syms_.find(up);
    if (it != global_syms_.end()) return it->second;
  }
  return nullptr;
}

}  // namespace stc::sema_detail
