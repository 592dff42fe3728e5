#include "stage3_sema/sema.hpp"

#include <algorithm>
#include <cctype>
#include <functional>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace stc {

namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string q(const std::string& s) { return "'" + s + "'"; }

struct Scope {
  Scope* parent = nullptr;
  std::unordered_map<std::string, Symbol*> names;  // upper-case key
  Symbol* find(const std::string& up) const {
    for (const Scope* s = this; s; s = s->parent) {
      auto it = s->names.find(up);
      if (it != s->names.end()) return it->second;
    }
    return nullptr;
  }
};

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
};
const BuiltinInfo kTestBuiltins[] = {
    {"ADVANCE_TIME", Builtin::AdvanceTime}, {"ASSERT_EQ", Builtin::AssertEq},
    {"ASSERT_NEQ", Builtin::AssertNeq},     {"ASSERT_TRUE", Builtin::AssertTrue},
    {"ASSERT_FALSE", Builtin::AssertFalse}, {"ASSERT_GT", Builtin::AssertGt},
    {"ASSERT_LT", Builtin::AssertLt},       {"ASSERT_GE", Builtin::AssertGe},
    {"ASSERT_LE", Builtin::AssertLe},       {"ASSERT_NEAR", Builtin::AssertNear},
};

class Sema {
 public:
  Sema(Ast& ast, Diagnostics& d, Project& p, const SemaOptions& o) : ast_(ast), diags_(d), proj_(p), opts_(o) {}

  bool run() {
    declare_names();
    collect();
    for (auto& [name, sym] : type_syms_)
      if (sym->kind == SymKind::Type) resolve_type_decl(sym);
    for (Pou* p : pous_) declare_pou_vars(p);
    for (VarBlock* b : global_blocks_) declare_globals(b);
    for (Pou* p : pous_) bind_externals(p);
    for (Pou* p : pous_)
      if (!p->builtin) check_pou(p);
    for (Configuration* c : configs_) check_config(c);
    check_tests();
    check_recursion();
    order_aggregates();
    if (opts_.warn_unused) warn_unused();
    return diags_.error_count() == 0;
  }

 private:
  // Every identifier the project declares, so that a mangled C++ name can avoid all of them.
  void declare_names() {
    CppNames& n = proj_.names;
    std::function<void(const TypeSpec*)> spec = [&](const TypeSpec* ts) {
      if (!ts) return;
      for (const EnumValue& v : ts->values) n.declare(v.name);
      for (const VarDecl* m : ts->members) {
        n.declare(m->name);
        spec(m->type);
      }
      spec(ts->elem);
    };
    auto blocks = [&](const std::vector<VarBlock*>& bs) {
      for (const VarBlock* b : bs)
        for (const VarDecl* v : b->vars) {
          n.declare(v->name);
          spec(v->type);
        }
    };
    for (const CompilationUnit* cu : ast_.units) {
      for (const TypeDecl* td : cu->types) {
        n.declare(td->name);
        spec(td->spec);
      }
      for (const Pou* p : cu->pous) {
        n.declare(p->name);
        spec(p->result);
        blocks(p->blocks);
      }
      blocks(cu->globals);
      for (const Configuration* c : cu->configs) {
        n.declare(c->name);
        blocks(c->globals);
        for (const Resource* r : c->resources) {
          n.declare(r->name);
          blocks(r->globals);
          for (const TaskDecl* t : r->tasks) n.declare(t->name);
          for (const ProgramConfig* pc : r->programs) n.declare(pc->name);
        }
      }
      for (const TestBlock* t : cu->tests) blocks(t->blocks);
    }
  }

  Ast& ast_;
  Diagnostics& diags_;
  Project& proj_;
  SemaOptions opts_;
  TypeTable& T = proj_.types;

  std::unordered_map<std::string, Symbol*> type_syms_;  // types and POUs (one namespace), upper-case key
  std::unordered_map<std::string, Symbol*> global_syms_;
  std::unordered_map<std::string, std::vector<Symbol*>> enum_values_;
  std::vector<Pou*> pous_;
  std::vector<VarBlock*> global_blocks_;
  std::vector<Configuration*> configs_;
  std::unordered_set<Symbol*> resolving_;
  std::unordered_map<const Pou*, Scope> pou_scopes_;
  Scope global_scope_;
  int anon_enum_counter_ = 0;

  // checking context
  Pou* pou_ = nullptr;
  Scope* scope_ = nullptr;
  bool in_test_ = false;
  int loop_depth_ = 0;
  std::vector<Symbol*> for_vars_;
  std::map<const Pou*, std::set<const Pou*>> calls_;  // call graph for recursion
  std::map<const Pou*, Loc> first_call_loc_;

  void error(Loc l, const std::string& m) { diags_.error(l, m); }

  // ------------------------------------------------------------ collection
  void declare_type_name(const std::string& name, Loc loc, Symbol* s) {
    std::string up = upper(name);
    auto it = type_syms_.find(up);
    if (it != type_syms_.end()) {
      error(loc, "duplicate declaration of " + q(name));
      return;
    }
    type_syms_[up] = s;
  }

  // Integer CONSTANTs known before any type is resolved: array bounds and string lengths may use a
  // global constant or a local one declared further down.
  std::unordered_map<std::string, __int128> global_consts_;
  std::unordered_map<const Pou*, std::unordered_map<std::string, __int128>> local_consts_;
  const Pou* prescan_pou_ = nullptr;
  std::map<const Pou*, std::set<std::string>> used_consts_;  // constants used in bounds before declaration

  void prescan_constants(const std::vector<VarBlock*>& blocks, std::unordered_map<std::string, __int128>& out) {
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

  void collect() {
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

  // ------------------------------------------------------------ constants
  std::optional<__int128> const_int(Expr* e) {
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

  int64_t require_const_int(Expr* e, const char* what) {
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

  // ------------------------------------------------------------ types
  Symbol* enum_member(const std::string& type_name, const std::string& member) {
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

  const Type* resolve_type_decl(Symbol* s) {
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

  // Resolve a type as written. `decl` names the TYPE declaration when the spec is its right-hand side.
  const Type* resolve_spec(TypeSpec* ts, TypeDecl* decl = nullptr) {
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
        if (up == "WSTRING" || up == "DATE" || up == "TIME_OF_DAY" || up == "TOD" || up == "DATE_AND_TIME" ||
            up == "DT" || up == "LTIME" || up == "CHAR" || up == "WCHAR" || up == "LDATE" || up == "LTOD" ||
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
        if (ts->wide) {
          error(ts->loc, "type 'WSTRING' is not supported by stc");
          break;
        }
        int64_t n = ts->length ? require_const_int(ts->length, "string length") : 80;
        if (n < 1 || n > 65535) {
          error(ts->length ? ts->length->loc : ts->loc, "string length must be between 1 and 65535");
          n = 80;
        }
        r = T.string_of(n);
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

  // The initial value a variable of this spec gets from its declared type (TYPE x : LREAL := 0.7).
  Initializer* type_default_init(TypeSpec* ts) {
    for (int guard = 0; ts && ts->kind == TypeSpecKind::Named && guard < 64; ++guard) {
      auto it = type_syms_.find(upper(ts->name));
      if (it == type_syms_.end() || it->second->kind != SymKind::Type) return nullptr;
      TypeDecl* td = it->second->type_decl;
      if (td->init) return td->init;
      ts = td->spec;
    }
    return nullptr;
  }

  // ------------------------------------------------------------ declarations
  Symbol* declare_var(Scope& scope, VarDecl* v, Pou* owner, Storage storage) {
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

  const Pou* declaring_pou_ = nullptr;
  static bool has_external(const Pou* p, const std::string& up) {
    for (VarBlock* b : p->blocks)
      if (b->section == VarSection::External)
        for (VarDecl* v : b->vars)
          if (upper(v->name) == up) return true;
    return false;
  }

  void declare_pou_vars(Pou* p) {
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

  void declare_globals(VarBlock* b) {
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

  void bind_externals(Pou* p) {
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

  // ------------------------------------------------------------ initial values
  void check_initializer(Initializer* in, const Type* t) {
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

  Symbol* pou_member(const Pou* p, const std::string& name) {
    auto it = pou_scopes_.find(p);
    if (it == pou_scopes_.end()) return nullptr;
    auto m = it->second.names.find(upper(name));
    if (m == it->second.names.end() || m->second->storage == Storage::Result) return nullptr;
    return m->second;
  }

  // ------------------------------------------------------------ POU bodies
  void check_pou(Pou* p) {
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

  void check_block(const std::vector<Stmt*>& stmts) {
    for (Stmt* s : stmts) check_stmt(s);
  }

  void check_condition(Expr* c) {
    if (!c) return;
    const Type* t = check_expr(c, T.boolean());
    if (t->kind != TypeKind::Bool && t->kind != TypeKind::Error)
      error(c->loc, "condition must be BOOL, found " + q(t->name));
  }

  void check_stmt(Stmt* s) {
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

  void check_for(Stmt* s) {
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

  void check_case(Stmt* s) {
    const Type* st = check_expr(s->selector, nullptr);
    if (st->is_untyped()) coerce(s->selector, st->kind == TypeKind::UntypedInt ? T.dint() : T.lreal());
    st = value_type(s->selector->type);
    bool ok_sel = st->kind == TypeKind::Int || st->kind == TypeKind::Enum || st->kind == TypeKind::Bits ||
                  st->kind == TypeKind::Error;
    if (!ok_sel) error(s->selector->loc, "CASE selector must be an integer or enumeration, found " + q(st->name));
    std::vector<std::pair<__int128, __int128>> seen;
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
        if (ok) {
          for (auto& [a, b] : seen)
            if (lo <= b && a <= hi) {
              error(lab.lo->loc, "duplicate case label");
              break;
            }
          seen.push_back({lo, hi});
        }
      }
      check_block(br.body);
    }
    check_block(s->else_body);
  }

  bool case_label(Expr* e, const Type* sel, bool sel_ok, __int128& value) {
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

  // ------------------------------------------------------------ values and coercion
  // Check `e` as a value for a target of type `t` (assignment, argument, initial value).
  void check_value(Expr* e, const Type* t) {
    if (!e) return;
    const Type* et = check_expr(e, t);
    convert_to(e, et, t);
  }

  void convert_to(Expr* e, const Type* et, const Type* t) {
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
    if (!implicitly_converts(et, t)) {
      if (t->kind == TypeKind::String && et->kind == TypeKind::String) return;
      error(e->loc, "implicit conversion from " + q(et->name) + " to " + q(t->name) + " is not allowed");
    } else if (t->kind == TypeKind::Subrange && e->constant && !int_fits(e->cval, t)) {
      error(e->loc, "value " + int128_to_string(e->cval) + " is outside the subrange " + std::to_string(t->lo) +
                        ".." + std::to_string(t->hi));
    }
  }

  // Give untyped literals (and constant expressions of them) a concrete type.
  void coerce(Expr* e, const Type* t, bool range_check = true) {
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

  const Type* default_type(const Type* t) {
    if (t->kind == TypeKind::UntypedInt) return T.dint();
    if (t->kind == TypeKind::UntypedReal) return T.lreal();
    return t;
  }
  // For contexts without a target type: untyped literals become DINT (or LINT if needed) / LREAL.
  void settle(Expr* e) {
    if (!e || !e->type || !e->type->is_untyped()) return;
    if (e->type->kind == TypeKind::UntypedInt && e->constant && !int_fits(e->cval, T.dint()))
      coerce(e, int_fits(e->cval, T.lint()) ? T.lint() : T.ulint());
    else
      coerce(e, default_type(e->type));
  }

  // ------------------------------------------------------------ expressions
  const Type* set(Expr* e, const Type* t) {
    e->type = t;
    return t;
  }

  const Type* check_expr(Expr* e, const Type* hint) {
    if (!e) return T.error();
    switch (e->kind) {
      case ExprKind::IntLit:
        e->constant = true;
        e->cval = static_cast<__int128>(e->ival);
        return set(e, T.untyped_int());
      case ExprKind::RealLit: return set(e, T.untyped_real());
      case ExprKind::BoolLit: return set(e, T.boolean());
      case ExprKind::StringLit:
        if (e->wide) {
          error(e->loc, "type 'WSTRING' is not supported by stc");
          return set(e, T.error());
        }
        return set(e, T.string_of(std::max<int64_t>(1, static_cast<int64_t>(e->text.size()))));
      case ExprKind::TimeLit: return set(e, T.time());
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

  const Type* check_typed_literal(Expr* e) {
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
      if (inner->kind == TypeKind::String) return set(e, inner);
    }
    error(e->loc, "invalid literal for type " + q(t->name));
    return set(e, T.error());
  }

  Symbol* lookup_var(const std::string& up) {
    if (scope_) {
      if (Symbol* s = scope_->find(up)) return s;
    }
    if (in_test_ || (!pou_ && scope_ == &global_scope_)) {
      auto it = global_syms_.find(up);
      if (it != global_syms_.end()) return it->second;
    }
    return nullptr;
  }

  const Type* check_name(Expr* e, const Type* hint, bool as_lvalue) {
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

  // Is `base` an instance whose internals the current code may touch?
  bool is_outside_access(Expr* base) {
    if (in_test_) return false;
    (void)base;
    return true;
  }

  const Type* check_member(Expr* e, bool as_lvalue) {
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

  const Type* check_index(Expr* e) {
    const Type* bt = check_expr(e->lhs, nullptr);
    return finish_index(e, bt);
  }

  const Type* finish_index(Expr* e, const Type* bt) {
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

  static std::string print_name(const Expr* e) {
    if (!e) return "?";
    if (e->kind == ExprKind::Name) return e->text;
    if (e->kind == ExprKind::Member) return print_name(e->lhs) + "." + e->text;
    if (e->kind == ExprKind::Index) return print_name(e->lhs) + "[...]";
    return "expression";
  }

  // An lvalue: a variable, a member, an array element. Returns its type or nullptr when not assignable.
  const Type* check_lvalue(Expr* e, bool for_output) {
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

  // The base of a member/index lvalue: constants may not be changed through it either.
  const Type* check_lvalue_base(Expr* e) {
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

  const Type* check_unary(Expr* e, const Type* hint) {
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

  const Type* bad_operands(Expr* e, const Type* a, const Type* b) {
    auto show = [](const Type* t) {
      return t->kind == TypeKind::UntypedInt ? std::string("DINT") : t->kind == TypeKind::UntypedReal ? std::string("LREAL") : t->name;
    };
    error(e->op_loc, std::string("invalid operands to '") + binop_text(e->binop) + "': " + q(show(a)) + " and " +
                         q(show(b)));
    return set(e, T.error());
  }

  const Type* check_binary(Expr* e, const Type* hint) {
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

  // ------------------------------------------------------------ calls
  Builtin find_builtin(const std::string& up) {
    for (const auto& b : kBuiltins)
      if (up == b.name) return b.id;
    if (in_test_)
      for (const auto& b : kTestBuiltins)
        if (up == b.name) return b.id;
    return Builtin::None;
  }

  const Type* check_call(Expr* e, bool as_statement) {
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

  void record_call(Pou* callee, Loc loc) {
    if (!pou_) return;
    calls_[pou_].insert(callee);
    if (!first_call_loc_.count(callee) || pou_ == callee) first_call_loc_[callee] = loc;
  }

  struct Param {
    Symbol* sym;
  };

  std::vector<Symbol*> params_of(Pou* p) {
    std::vector<Symbol*> out;
    for (Symbol* s : proj_.pou_vars[p])
      if (s->section == VarSection::Input || s->section == VarSection::Output || s->section == VarSection::InOut)
        out.push_back(s);
    return out;
  }

  // Binds arguments to parameters (formal or positional) and checks each.
  void bind_args(Expr* e, Pou* p, const std::string& shown_name, bool is_fb) {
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
    for (std::size_t i = 0; i < params.size(); ++i)
      if (!e->bound[i] && params[i]->section == VarSection::InOut)
        error(e->lhs->loc, "missing argument for VAR_IN_OUT " + q(params[i]->name));
    (void)is_fb;
  }

  static bool is_variable(Expr* e) {
    while (e->kind == ExprKind::Paren) e = e->lhs;
    return e->kind == ExprKind::Name || e->kind == ExprKind::Member || e->kind == ExprKind::Index;
  }

  const Type* check_function_call(Expr* e, Pou* p) {
    e->sym = p->sym;
    record_call(p, e->lhs->loc);
    bind_args(e, p, p->name, false);
    const Type* rt = pou_scopes_[p].find(upper(p->name)) ? pou_scopes_[p].find(upper(p->name))->type : T.error();
    return set(e, rt);
  }

  const Type* check_fb_call(Expr* e, bool as_statement) {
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

  // `<A>_TO_<B>`, `TO_<B>`, `TRUNC_<B>`, `<A>_TRUNC_<B>`
  const Type* conversion_target(const std::string& up, Expr* e) {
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
    if (value_type(from)->kind == TypeKind::Enum || !value_type(from)->is_elementary())
      error(a.value->loc, "cannot convert " + q(from->name));
    e->conv_from = value_type(from);
    return set(e, to);
  }

  // Checks arguments of a standard function. Names of formal parameters follow the standard (IN, IN1, …).
  const Type* check_builtin(Expr* e, Builtin b, const std::string& up) {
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
        return set(e, ok ? T.string_of(254) : T.error());
      }
      case Builtin::Mid: case Builtin::Delete: {
        if (!arity(3, 3)) return set(e, T.error());
        bool ok = string_arg(args[0], up);
        ok = int_arg(args[1], up) && ok;
        ok = int_arg(args[2], up) && ok;
        return set(e, ok ? T.string_of(254) : T.error());
      }
      case Builtin::Concat: {
        if (!arity(2, 64)) return set(e, T.error());
        bool ok = true;
        for (Expr* a : args) ok = string_arg(a, up) && ok;
        return set(e, ok ? T.string_of(254) : T.error());
      }
      case Builtin::Find: {
        if (!arity(2, 2)) return set(e, T.error());
        bool ok = string_arg(args[0], up);
        ok = string_arg(args[1], up) && ok;
        return set(e, ok ? T.int16() : T.error());
      }
      case Builtin::Insert: {
        if (!arity(3, 3)) return set(e, T.error());
        bool ok = string_arg(args[0], up);
        ok = string_arg(args[1], up) && ok;
        ok = int_arg(args[2], up) && ok;
        return set(e, ok ? T.string_of(254) : T.error());
      }
      case Builtin::Replace: {
        if (!arity(4, 4)) return set(e, T.error());
        bool ok = string_arg(args[0], up);
        ok = string_arg(args[1], up) && ok;
        ok = int_arg(args[2], up) && ok;
        ok = int_arg(args[3], up) && ok;
        return set(e, ok ? T.string_of(254) : T.error());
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

  bool string_arg(Expr* a, const std::string& fn) {
    const Type* t = check_expr(a, nullptr);
    if (t->kind == TypeKind::Error) return false;
    if (t->kind != TypeKind::String) {
      error(a->loc, "argument of " + q(fn) + " must be a STRING, found " + q(value_type(t)->name));
      return false;
    }
    return true;
  }
  bool int_arg(Expr* a, const std::string& fn) {
    const Type* t = check_expr(a, T.int16());
    if (t->kind == TypeKind::Error) return false;
    if (t->is_untyped()) settle(a);
    if (!value_type(a->type)->is_integer()) {
      error(a->loc, "argument of " + q(fn) + " must be an integer, found " + q(value_type(a->type)->name));
      return false;
    }
    return true;
  }

  // The common type of several arguments of an overloaded standard function.
  const Type* common_of(const std::vector<Expr*>& args, const Type* hint) {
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

  // ------------------------------------------------------------ configuration
  void check_config(Configuration* c) {
    ConfigModel m;
    m.decl = c;
    scope_ = &global_scope_;
    std::set<std::string> task_names, inst_names;
    for (Resource* r : c->resources) {
      for (TaskDecl* t : r->tasks) {
        TaskInfoModel tm;
        tm.decl = t;
        tm.name = t->name;
        if (!task_names.insert(upper(t->name)).second) error(t->loc, "duplicate declaration of " + q(t->name));
        if (t->interval) {
          const Type* it = check_expr(t->interval, T.time());
          if (it->kind != TypeKind::Time || t->interval->kind != ExprKind::TimeLit) {
            if (it->kind != TypeKind::Error) error(t->interval->loc, "INTERVAL must be a TIME literal");
          } else {
            tm.interval_ns = static_cast<int64_t>(static_cast<__int128>(t->interval->ival));
            if (tm.interval_ns <= 0) error(t->interval->loc, "INTERVAL must be positive");
          }
        }
        if (t->priority) {
          auto p = const_int(t->priority);
          if (!p) error(t->priority->loc, "PRIORITY must be a constant integer");
          else if (*p < 0 || *p > 2147483647) error(t->priority->loc, "PRIORITY must be between 0 and 2147483647");
          else tm.priority = static_cast<int64_t>(*p);
          check_expr(t->priority, T.dint());
          settle(t->priority);
        } else {
          error(t->loc, "TASK " + q(t->name) + " needs a PRIORITY");
        }
        if (t->single) {
          const Type* st = check_expr(t->single, T.boolean());
          if (st->kind != TypeKind::Bool && st->kind != TypeKind::Error) error(t->single->loc, "SINGLE must be a BOOL variable");
          if (t->single->kind == ExprKind::Name) tm.single = t->single->sym;
        }
        if (!t->interval && !t->single) error(t->loc, "TASK " + q(t->name) + " needs an INTERVAL or a SINGLE trigger");
        m.tasks.push_back(tm);
      }
    }
    for (Resource* r : c->resources) {
      for (ProgramConfig* pc : r->programs) {
        ProgramInstanceModel pm;
        pm.decl = pc;
        pm.cpp = proj_.names.outer(pc->name);
        if (!inst_names.insert(upper(pc->name)).second) error(pc->loc, "duplicate declaration of " + q(pc->name));
        auto it = type_syms_.find(upper(pc->type));
        if (it == type_syms_.end() || it->second->kind != SymKind::Pou || it->second->pou->kind != PouKind::Program) {
          error(pc->type_loc, "unknown program type " + q(pc->type));
        } else {
          pm.type = it->second->pou;
        }
        if (!pc->task.empty()) {
          for (std::size_t i = 0; i < m.tasks.size(); ++i)
            if (upper(m.tasks[i].name) == upper(pc->task)) pm.task = static_cast<int>(i);
          if (pm.task < 0) error(pc->task_loc, "unknown task " + q(pc->task));
        }
        if (pm.type && !pc->args.empty()) {
          Expr fake;
          fake.kind = ExprKind::Call;
          fake.loc = pc->type_loc;
          Expr callee;
          callee.kind = ExprKind::Name;
          callee.text = pc->name;
          callee.loc = pc->loc;
          fake.lhs = &callee;
          fake.args = pc->args;
          in_test_ = true;  // connections may read/write globals directly
          bind_args(&fake, pm.type, pc->name, true);
          in_test_ = false;
          pc->args = fake.args;
          auto params = params_of(pm.type);
          for (std::size_t i = 0; i < fake.bound.size(); ++i) {
            if (!fake.bound[i]) continue;
            std::size_t idx = static_cast<std::size_t>(fake.bound[i] - fake.args.data());
            pm.connections.push_back({params[i], &pc->args[idx]});
          }
        }
        m.programs.push_back(pm);
      }
    }
    scope_ = nullptr;
    proj_.configs.push_back(m);
  }

  // ------------------------------------------------------------ tests
  void check_tests() {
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

  void declare_test_vars(TestBlock* t, Scope& s) {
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

  // ------------------------------------------------------------ whole-project checks
  void check_recursion() {
    // IEC 61131-3 forbids recursion: report the first call on any cycle.
    std::map<const Pou*, int> state;
    std::function<void(const Pou*)> dfs = [&](const Pou* p) {
      state[p] = 1;
      for (const Pou* c : calls_[p]) {
        if (state[c] == 1) {
          error(first_call_loc_[c], "recursive call of " + q(c->name));
        } else if (state[c] == 0) {
          dfs(c);
        }
      }
      state[p] = 2;
    };
    for (Pou* p : pous_)
      if (state[p] == 0) dfs(p);
  }

  // Structs, FBs and programs in an order where each type comes after the types it contains by value.
  void order_aggregates() {
    std::map<const Type*, int> state;
    std::function<void(const Type*, Loc)> visit = [&](const Type* t, Loc loc) {
      while (t && t->kind == TypeKind::Array) t = t->elem;
      if (!t || (t->kind != TypeKind::Struct && !t->is_pou_instance())) return;
      if (t->builtin_fb) return;
      int& st = state[t];
      if (st == 2) return;
      if (st == 1) {
        error(loc, "recursive type " + q(t->name) + ": it contains itself");
        return;
      }
      st = 1;
      if (t->kind == TypeKind::Struct) {
        for (auto& m : t->members) visit(m.type, m.decl->loc);
      } else {
        for (Symbol* s : proj_.pou_vars[t->pou])
          if (s->storage == Storage::Member) visit(s->type, s->loc);
      }
      state[t] = 2;
      proj_.aggregates.push_back(t);
    };
    for (CompilationUnit* cu : ast_.units)
      for (TypeDecl* td : cu->types)
        if (td->sym && td->sym->type) visit(td->sym->type, td->loc);
    for (Pou* p : pous_) {
      if (p->builtin) continue;
      if (p->kind == PouKind::Function) {
        proj_.functions.push_back(p);
      } else {
        visit(p->sym->type, p->loc);
      }
    }
  }

  void warn_unused() {
    for (Pou* p : pous_) {
      if (p->builtin) continue;
      for (Symbol* s : proj_.pou_vars[p]) {
        if (s->used || used_consts_[p].count(upper(s->name))) continue;
        if (s->section == VarSection::Var || s->section == VarSection::Temp) {
          if (p->kind == PouKind::Program && !s->decl->located.empty()) continue;  // I/O image
          diags_.warning(s->loc, "unused variable " + q(s->name));
        }
      }
    }
  }
};

}  // namespace

bool analyze(Ast& ast, Diagnostics& diags, Project& project, const SemaOptions& opts) {
  return Sema(ast, diags, project, opts).run();
}

bool cpp_reserved(const std::string& n) {
  static const std::unordered_set<std::string> reserved = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
      "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
      "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
      "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
      "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
      "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
      "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
      "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
      "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
      // names the generated code or common headers use
      "body", "iec", "stc", "std", "main", "assert", "errno", "EOF", "NAN", "INFINITY", "NULL", "stdin", "stdout",
      "stderr", "BUFSIZ", "CHAR_BIT", "INT_MAX", "INT_MIN", "M_PI", "TRUE", "FALSE", "unix", "linux",
  };
  std::string low;
  for (char c : n) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // The generated code's own names start with `stc_` and never end in `_` or `_<digits>`.
  std::size_t tail = n.find_last_not_of("0123456789");
  bool generated_like = low.rfind("stc_", 0) == 0 && !(tail != std::string::npos && n[tail] == '_');
  bool clash = reserved.count(n) || generated_like ||
               (n.size() > 1 && n[0] == '_' && (n[1] == '_' || std::isupper(static_cast<unsigned char>(n[1])))) ||
               n.find("__") != std::string::npos;
  return clash;
}

void CppNames::declare(const std::string& st_name) { declared_.insert(upper(st_name)); }

std::string CppNames::mangle(const std::string& n) const {
  std::string c = n + "_";
  for (int k = 1; declared_.count(upper(c)); ++k) c = n + "_" + std::to_string(k);
  return c;
}

std::string CppNames::inner(const std::string& n) const { return cpp_reserved(n) ? mangle(n) : n; }

std::string CppNames::outer(const std::string& n) const {
  // The members of the generated CONFIGURATION struct (emit_configs).
  static const std::unordered_set<std::string> config_members = {"tasks", "task_count", "run_task", "describe"};
  return cpp_reserved(n) || config_members.count(n) ? mangle(n) : n;
}



const char* prelude_source() {
  return R"ST(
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
FUNCTION_BLOCK CTU
  VAR_INPUT CU : BOOL; R : BOOL; PV : INT; END_VAR
  VAR_OUTPUT Q : BOOL; CV : INT; END_VAR
END_FUNCTION_BLOCK
FUNCTION_BLOCK CTD
  VAR_INPUT CD : BOOL; LD : BOOL; PV : INT; END_VAR
  VAR_OUTPUT Q : BOOL; CV : INT; END_VAR
END_FUNCTION_BLOCK
FUNCTION_BLOCK CTUD
  VAR_INPUT CU : BOOL; CD : BOOL; R : BOOL; LD : BOOL; PV : INT; END_VAR
  VAR_OUTPUT QU : BOOL; QD : BOOL; CV : INT; END_VAR
END_FUNCTION_BLOCK
)ST";
}

}  // namespace stc
