// Stage 3: the order of the passes, the whole-project checks (recursion, aggregate order, unused
// variables), and the C++ spellings of ST names.
#include "stage3_sema/checker.hpp"

#include <algorithm>
#include <cctype>
#include <functional>
#include <unordered_set>

namespace stc::sema_detail {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool Sema::run() {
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

void Sema::declare_names() {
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

void Sema::check_recursion() {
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

void Sema::order_aggregates() {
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

void Sema::warn_unused() {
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

}  // namespace stc::sema_detail

namespace stc {

bool analyze(Ast& ast, Diagnostics& diags, Project& project, const SemaOptions& opts) {
  return sema_detail::Sema(ast, diags, project, opts).run();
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

void CppNames::declare(const std::string& st_name) { declared_.insert(sema_detail::upper(st_name)); }

std::string CppNames::mangle(const std::string& n) const {
  std::string c = n + "_";
  for (int k = 1; declared_.count(sema_detail::upper(c)); ++k) c = n + "_" + std::to_string(k);
  return c;
}

std::string CppNames::inner(const std::string& n) const { return cpp_reserved(n) ? mangle(n) : n; }

std::string CppNames::outer(const std::string& n) const {
  // The members of the generated CONFIGURATION struct (emit_configs).
  static const std::unordered_set<std::string> config_members = {"tasks", "task_count", "run_task", "describe"};
  return cpp_reserved(n) || config_members.count(n) ? mangle(n) : n;
}

}  // namespace stc
