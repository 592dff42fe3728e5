// Stage 3: name resolution, type checking and the checks of IEC 61131-3 that make a program valid.
// Annotates the AST in place (Expr::type, Expr::sym, …) and builds the project model stage 4 emits.
#pragma once
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "common/diag.hpp"
#include "stage2_parser/ast.hpp"
#include "stage3_sema/types.hpp"

namespace stc {

enum class SymKind { Var, EnumValue, Pou, Type };

// How generated code reaches a variable.
enum class Storage {
  Local,        // function parameter/local, FB VAR_TEMP, test local: a C++ local or by-value parameter
  Member,       // FB/PROGRAM VAR, VAR_INPUT, VAR_OUTPUT: a data member
  InOutMember,  // FB VAR_IN_OUT: a pointer member, used as (*x)
  RefParam,     // function VAR_IN_OUT / VAR_OUTPUT: a reference parameter
  Global,       // VAR_GLOBAL: a namespace-scope variable
  Result,       // a function's result variable
};

struct Symbol {
  SymKind kind = SymKind::Var;
  std::string name;  // as declared
  std::string cpp;   // C++ identifier
  Loc loc;
  const Type* type = nullptr;
  VarDecl* decl = nullptr;
  VarSection section = VarSection::Var;
  Storage storage = Storage::Local;
  bool constant = false;
  Pou* pou = nullptr;          // SymKind::Pou, or the POU a variable belongs to
  TypeDecl* type_decl = nullptr;
  int64_t enum_value = 0;      // EnumValue
  Symbol* global = nullptr;    // VAR_EXTERNAL: the VAR_GLOBAL it refers to
  Initializer* init = nullptr; // effective initial value (own or the declared type's)
  bool used = false;
  bool assigned = false;
  bool has_const_value = false;
  __int128 const_value = 0;    // integer CONSTANTs (array bounds, CASE labels)
};

struct TaskInfoModel {
  TaskDecl* decl = nullptr;
  std::string name;
  int64_t interval_ns = 0;  // 0: not cyclic (SINGLE-triggered or free-running)
  int64_t priority = 0;
  Symbol* single = nullptr;  // SINGLE trigger variable
};

struct ProgramInstanceModel {
  ProgramConfig* decl = nullptr;
  Pou* type = nullptr;
  int task = -1;  // index into tasks; -1: runs in the default free-running task
  std::string cpp;
  // `PROGRAM p : P(In := g, Out => h)`: parameter and the argument connected to it
  std::vector<std::pair<Symbol*, Arg*>> connections;
};

struct ConfigModel {
  Configuration* decl = nullptr;
  std::vector<TaskInfoModel> tasks;
  std::vector<ProgramInstanceModel> programs;
};

struct TestModel {
  TestBlock* setup = nullptr;
  TestBlock* teardown = nullptr;
  std::vector<TestBlock*> tests;
};

// C++ spellings of ST identifiers. A name keeps its ST spelling unless C++ or the generated code reserves
// it; then it gets the first of `name_`, `name_1`, `name_2`, … that is no identifier the project declares
// (ST compares case-insensitively, so neither does this). A spelling ending in `_` or `_<digits>` thus
// comes from exactly one ST name, and no ST name of the project can be spelled like a mangled one: two
// different symbols never meet under one C++ name, whatever scopes they are in. The generated code's own
// names (`stc_*`, `body`) never end in `_` or `_<digits>`, and ST names starting with `stc_` are mangled.
class CppNames {
 public:
  void declare(const std::string& st_name);  // every identifier of the project, before any lookup
  // A name in an inner scope: a variable of a POU or test, a struct member, an enumeration value.
  std::string inner(const std::string& st_name) const;
  // A name at namespace scope (types, POUs, globals, configurations) or a program instance: these
  // must also avoid the members of the generated CONFIGURATION struct (`tasks`, `run_task`, …) that
  // would hide or clash with them there.
  std::string outer(const std::string& st_name) const;

 private:
  std::string mangle(const std::string& st_name) const;
  std::set<std::string> declared_;  // upper-case
};

struct Project {
  TypeTable types;
  CppNames names;
  std::vector<const Type*> enums;         // user enumerations (incl. anonymous ones)
  std::vector<const Type*> aggregates;    // structs, FBs and programs in dependency order
  std::vector<Pou*> functions;
  std::vector<Symbol*> globals;           // in declaration order
  std::vector<ConfigModel> configs;
  TestModel tests;
  std::vector<std::unique_ptr<Symbol>> symbols;
  std::map<const Pou*, std::vector<Symbol*>> pou_vars;  // every variable of a POU, declaration order
  std::map<const TestBlock*, std::vector<Symbol*>> test_vars;
  Symbol* new_symbol() {
    symbols.push_back(std::make_unique<Symbol>());
    return symbols.back().get();
  }
};

struct SemaOptions {
  bool tests = false;         // test blocks may touch anything (white-box)
  bool warn_unused = true;
};

// Checks the whole project. Returns false if any error was reported.
bool analyze(Ast& ast, Diagnostics& diags, Project& project, const SemaOptions& opts = {});

// The standard function blocks, declared in ST and implemented by the support library.
const char* prelude_source();

// Whether C++, the standard headers or the generated code reserve `name` (then CppNames mangles it).
bool cpp_reserved(const std::string& name);

// Standard functions recognised by the checker and emitted by stage 4.
enum class Builtin {
  None = -1,
  Abs, Sqrt, Ln, Log, Exp, Sin, Cos, Tan, Asin, Acos, Atan, Expt,
  Min, Max, Limit, Sel, Mux, Move,
  Add, Sub, Mul, Div, Mod,
  Shl, Shr, Rol, Ror,
  Trunc, Convert,
  Len, Left, Right, Mid, Concat, Find, Insert, Delete, Replace,
  DateArith, ConcatDateTod,
  TimeUnit,  // TIME_TO_NS/US/MS/S: STruC++'s library (not IEC 61131-3; --portable says so)
   // ADD_TOD_TIME … SUB_DT_DT (rewritten to + / -), CONCAT_DATE_TOD
  // `stc test` only
  AdvanceTime, AssertEq, AssertNeq, AssertTrue, AssertFalse, AssertGt, AssertLt, AssertGe, AssertLe, AssertNear,
};

}  // namespace stc
