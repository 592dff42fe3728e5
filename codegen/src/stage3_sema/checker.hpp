// Stage 3's checker, shared by its parts (not a public interface: include stage3_sema/sema.hpp).
// One class, its member functions defined by concern as PLC-lang/rusty keeps resolver and validation
// apart: resolver.cpp (collection, constants, types, declarations, name lookup), expressions.cpp
// (values, coercion, expressions, calls of user POUs), statements.cpp (POU bodies, statements, TEST
// blocks), stdlib.cpp (the standard functions' signatures and conversions, the prelude), config.cpp
// (CONFIGURATION, tasks, program instances) and sema.cpp (the run and the whole-project checks).
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "stage3_sema/sema.hpp"

namespace stc::sema_detail {

std::string upper(std::string s);
inline std::string q(const std::string& s) { return "'" + s + "'"; }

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

class Sema {
 public:
  Sema(Ast& ast, Diagnostics& d, Project& p, const SemaOptions& o) : ast_(ast), diags_(d), proj_(p), opts_(o) {}

  bool run();

 private:
  // Every identifier the project declares, so that a mangled C++ name can avoid all of them.
  void declare_names();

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

  // ------------------------------------------------------------ collection (resolver.cpp)
  void declare_type_name(const std::string& name, Loc loc, Symbol* s);

  // Integer CONSTANTs known before any type is resolved: array bounds and string lengths may use a
  // global constant or a local one declared further down.
  std::unordered_map<std::string, __int128> global_consts_;
  std::unordered_map<const Pou*, std::unordered_map<std::string, __int128>> local_consts_;
  const Pou* prescan_pou_ = nullptr;
  std::map<const Pou*, std::set<std::string>> used_consts_;  // constants used in bounds before declaration

  void prescan_constants(const std::vector<VarBlock*>& blocks, std::unordered_map<std::string, __int128>& out);

  void collect();

  // ------------------------------------------------------------ constants (resolver.cpp)
  std::optional<__int128> const_int(Expr* e);

  int64_t require_const_int(Expr* e, const char* what);

  // ------------------------------------------------------------ types (resolver.cpp)
  Symbol* enum_member(const std::string& type_name, const std::string& member);

  const Type* resolve_type_decl(Symbol* s);

  // Resolve a type as written. `decl` names the TYPE declaration when the spec is its right-hand side.
  const Type* resolve_spec(TypeSpec* ts, TypeDecl* decl = nullptr);

  // The initial value a variable of this spec gets from its declared type (TYPE x : LREAL := 0.7).
  Initializer* type_default_init(TypeSpec* ts);

  // ------------------------------------------------------------ declarations (resolver.cpp)
  Symbol* declare_var(Scope& scope, VarDecl* v, Pou* owner, Storage storage);

  const Pou* declaring_pou_ = nullptr;
  static bool has_external(const Pou* p, const std::string& up);

  void declare_pou_vars(Pou* p);

  void declare_globals(VarBlock* b);

  void bind_externals(Pou* p);

  // ------------------------------------------------------------ initial values (expressions.cpp)
  void check_initializer(Initializer* in, const Type* t);

  Symbol* pou_member(const Pou* p, const std::string& name);

  // ------------------------------------------------------------ POU bodies (statements.cpp)
  void check_pou(Pou* p);

  void check_block(const std::vector<Stmt*>& stmts);

  void check_condition(Expr* c);

  void check_stmt(Stmt* s);

  void check_for(Stmt* s);

  void check_case(Stmt* s);

  bool case_label(Expr* e, const Type* sel, bool sel_ok, __int128& value);

  // ------------------------------------------------------------ values and coercion (expressions.cpp)
  // Check `e` as a value for a target of type `t` (assignment, argument, initial value).
  void check_value(Expr* e, const Type* t);

  void convert_to(Expr* e, const Type* et, const Type* t);

  // Give untyped literals (and constant expressions of them) a concrete type.
  void coerce(Expr* e, const Type* t, bool range_check = true);

  const Type* default_type(const Type* t);
  // For contexts without a target type: untyped literals become DINT (or LINT if needed) / LREAL.
  void settle(Expr* e);

  // ------------------------------------------------------------ expressions (expressions.cpp)
  const Type* set(Expr* e, const Type* t);

  const Type* check_expr(Expr* e, const Type* hint);

  const Type* check_typed_literal(Expr* e);

  Symbol* lookup_var(const std::string& up);

  const Type* check_name(Expr* e, const Type* hint, bool as_lvalue);

  // Is `base` an instance whose internals the current code may touch?
  bool is_outside_access(Expr* base);

  const Type* check_member(Expr* e, bool as_lvalue);

  const Type* check_index(Expr* e);

  const Type* finish_index(Expr* e, const Type* bt);

  static std::string print_name(const Expr* e);

  // An lvalue: a variable, a member, an array element. Returns its type or nullptr when not assignable.
  const Type* check_lvalue(Expr* e, bool for_output);

  // The base of a member/index lvalue: constants may not be changed through it either.
  const Type* check_lvalue_base(Expr* e);

  const Type* check_unary(Expr* e, const Type* hint);

  const Type* bad_operands(Expr* e, const Type* a, const Type* b);

  const Type* check_binary(Expr* e, const Type* hint);

  // ------------------------------------------------------------ calls (expressions.cpp (standard functions: stdlib.cpp))
  Builtin find_builtin(const std::string& up);

  const Type* check_call(Expr* e, bool as_statement);

  void record_call(Pou* callee, Loc loc);

  struct Param {
    Symbol* sym;
  };

  std::vector<Symbol*> params_of(Pou* p);

  // Binds arguments to parameters (formal or positional) and checks each.
  void bind_args(Expr* e, Pou* p, const std::string& shown_name, bool is_fb);

  static bool is_variable(Expr* e);

  const Type* check_function_call(Expr* e, Pou* p);

  const Type* check_fb_call(Expr* e, bool as_statement);

  // `<A>_TO_<B>`, `TO_<B>`, `TRUNC_<B>`, `<A>_TRUNC_<B>`
  const Type* conversion_target(const std::string& up, Expr* e);

  // Checks arguments of a standard function. Names of formal parameters follow the standard (IN, IN1, …).
  const Type* check_builtin(Expr* e, Builtin b, const std::string& up);
  // `AND(a, b, …)`, `OR(…)`, `XOR(…)`: the operators' extensible function forms, checked (and emitted) as
  // the chain `a AND b AND …`.
  const Type* check_operator_call(Expr* e, const std::string& up);

  bool string_arg(Expr* a, const std::string& fn);
  bool int_arg(Expr* a, const std::string& fn);

  // The common type of several arguments of an overloaded standard function.
  const Type* common_of(const std::vector<Expr*>& args, const Type* hint);

  // ------------------------------------------------------------ configuration (config.cpp)
  void check_config(Configuration* c);

  // ------------------------------------------------------------ tests (statements.cpp)
  void check_tests();

  void declare_test_vars(TestBlock* t, Scope& s);

  // ------------------------------------------------------------ whole-project checks (sema.cpp)
  void check_recursion();

  // Structs, FBs and programs in an order where each type comes after the types it contains by value.
  void order_aggregates();

  void warn_unused();
};

}  // namespace stc::sema_detail
