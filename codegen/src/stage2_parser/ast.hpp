// The abstract syntax tree of a Structured Text project (stage 2 output).
// Nodes live in an Ast arena; the tree holds plain pointers into it. Stage 3 fills the `sem` fields.
// Locations of keywords that open or close a construct (kw_loc, end_loc, …) exist for the printer, which
// re-attaches comments by position: every printed line is tagged with the location of its first token.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/source.hpp"
#include "stage1_lexer/token.hpp"

namespace stc {

struct Type;    // stage 3
struct Symbol;  // stage 3

// ---------------------------------------------------------------- expressions
enum class ExprKind {
  IntLit, RealLit, BoolLit, StringLit, TimeLit,
  TypedLit,  // `INT#5`, `LREAL#-1.5`, `E_Mode#Auto`: prefix + inner literal or enum member
  Name, Member, Index, Call, Unary, Binary, Paren,
};

enum class UnOp { Neg, Plus, Not };
enum class BinOp { Or, Xor, And, Eq, Neq, Lt, Le, Gt, Ge, Add, Sub, Mul, Div, Mod, Pow };

struct Expr;

struct Arg {
  std::string name;        // empty for positional
  Loc name_loc;
  bool is_output = false;  // `name => var`
  bool negated = false;    // `NOT name => var`
  Expr* value = nullptr;   // null for `name =>` with nothing (not allowed) — parser always sets it
};

struct Expr {
  ExprKind kind;
  Loc loc;
  // literals
  unsigned __int128 ival = 0;  // IntLit magnitude; TimeLit holds signed ns
  double rval = 0.0;
  bool bval = false;
  std::string text;            // StringLit value, Name/Member identifier, TypedLit prefix, literal spelling
  bool wide = false;           // WSTRING literal
  char time_kind = 0;          // TimeLit: 0 TIME, 'D' DATE, 'T' TIME_OF_DAY, 'X' DATE_AND_TIME
  // structure
  UnOp unop = UnOp::Neg;
  BinOp binop = BinOp::Add;
  Expr* lhs = nullptr;         // Unary operand, Binary left, Member/Index base, Paren inner, TypedLit inner
  Expr* rhs = nullptr;         // Binary right
  std::vector<Expr*> indices;  // Index
  std::vector<Arg> args;       // Call: lhs is the callee (Name, Member or Index); `text` its name if a Name
  Loc op_loc;                  // Binary operator token, Member '.'
  uint32_t depth = 1;          // height of the tree below (bounded by the parser)

  // stage 3 annotations
  const Type* type = nullptr;  // the expression's type after checking (and coercion of literals)
  Symbol* sym = nullptr;       // Name/Member: the variable or enum value; Call: the callee
  int builtin = -1;            // Call: index into the standard-function table, -1 for user POUs
  const Type* conv_from = nullptr;  // conversion calls: the source type
  const Type* op_type = nullptr;    // Binary: the type the operands are converted to before the operation
  std::vector<Arg*> bound;          // Call of a POU: the argument bound to each parameter, in declaration order
  bool constant = false;       // a compile-time constant (value in cval)
  __int128 cval = 0;
};

// ---------------------------------------------------------------- types as written
enum class TypeSpecKind { Named, Array, String, Subrange, Enum, Struct };

struct Initializer;
struct VarDecl;

struct EnumValue {
  std::string name;
  Loc loc;
  Expr* value = nullptr;  // explicit value, optional
};

struct ArrayDim {
  Expr* lo = nullptr;
  Expr* hi = nullptr;
};

struct TypeSpec {
  TypeSpecKind kind = TypeSpecKind::Named;
  Loc loc;
  std::string name;               // Named: type name; Subrange/Enum: base type (may be empty)
  std::vector<ArrayDim> dims;     // Array
  TypeSpec* elem = nullptr;       // Array element
  Expr* length = nullptr;         // String: STRING[n]
  bool wide = false;              // WSTRING
  Expr* lo = nullptr;             // Subrange
  Expr* hi = nullptr;
  std::vector<EnumValue> values;  // Enum
  std::vector<VarDecl*> members;  // Struct
  Loc end_loc;                    // Struct: END_STRUCT; Enum: the closing ')'
  const Type* resolved = nullptr; // stage 3
};

// Initial values: a plain expression, an array initialiser `[1, 2, 3(0.0)]` or a struct initialiser `(a := 1)`.
enum class InitKind { Expr, Array, Struct };

struct ArrayInitItem {
  Expr* repeat = nullptr;  // `3(...)`; null for a single element
  Initializer* value = nullptr;  // null for `3()`: three default elements
};
struct StructInitItem {
  std::string name;
  Loc loc;
  Initializer* value = nullptr;
};

struct Initializer {
  InitKind kind = InitKind::Expr;
  Loc loc;
  Expr* expr = nullptr;
  std::vector<ArrayInitItem> items;
  std::vector<StructInitItem> fields;
};

// ---------------------------------------------------------------- declarations
enum class VarSection { Var, Temp, Input, Output, InOut, Global, External, Access, Config };

struct VarDecl {
  std::string name;
  Loc loc;
  TypeSpec* type = nullptr;
  Initializer* init = nullptr;
  std::string located;  // AT %IX0.1 → "IX0.1"; "I*" allowed in programs
  VarSection section = VarSection::Var;
  bool constant = false;
  bool retain = false;
  bool non_retain = false;
  Symbol* sym = nullptr;  // stage 3
};

struct VarBlock {
  VarSection section = VarSection::Var;
  Loc loc;
  bool constant = false, retain = false, non_retain = false;
  std::vector<VarDecl*> vars;
  Loc end_loc;  // END_VAR
};

// ---------------------------------------------------------------- statements
enum class StmtKind { Assign, Call, If, Case, For, While, Repeat, Exit, Continue, Return, Empty };

struct Stmt;

struct CaseLabel {
  Expr* lo = nullptr;
  Expr* hi = nullptr;  // non-null for a range `lo..hi`
};
struct CaseBranch {
  std::vector<CaseLabel> labels;
  std::vector<Stmt*> body;
  Loc loc;
};
struct IfBranch {
  Loc loc;  // IF or ELSIF
  Expr* cond = nullptr;
  std::vector<Stmt*> body;
};

struct Stmt {
  StmtKind kind;
  Loc loc;
  Expr* lhs = nullptr;                // Assign target
  Expr* rhs = nullptr;                // Assign value
  Expr* call = nullptr;               // Call statement
  std::vector<IfBranch> branches;     // If: IF + ELSIFs
  std::vector<Stmt*> else_body;       // If, Case
  bool has_else = false;
  Expr* selector = nullptr;           // Case
  std::vector<CaseBranch> cases;
  Expr* var = nullptr;                // For control variable (a Name)
  Expr* from = nullptr;
  Expr* to = nullptr;
  Expr* by = nullptr;
  Expr* cond = nullptr;               // While / Repeat
  std::vector<Stmt*> body;            // For / While / Repeat
  Loc else_loc;                       // If, Case: ELSE; Repeat: UNTIL
  Loc end_loc;                        // END_IF, END_CASE, END_FOR, END_WHILE, END_REPEAT
};

// ---------------------------------------------------------------- POUs, types, configuration
enum class PouKind { Function, FunctionBlock, Program };

struct Pou {
  PouKind kind;
  std::string name;
  Loc loc;                     // the name
  Loc kw_loc;                  // FUNCTION / FUNCTION_BLOCK / PROGRAM
  TypeSpec* result = nullptr;  // Function only
  std::vector<VarBlock*> blocks;
  std::vector<Stmt*> body;
  Loc end_loc;
  bool builtin = false;        // standard FBs declared by the prelude, implemented by the support library
  Symbol* sym = nullptr;
};

struct TypeDecl {
  std::string name;
  Loc loc;
  TypeSpec* spec = nullptr;
  Initializer* init = nullptr;
  Symbol* sym = nullptr;
  // The TYPE … END_TYPE block it stands in: the printer keeps a block's declarations together.
  bool opens_block = true, closes_block = true;
  Loc block_loc, block_end_loc;  // TYPE (when opens_block), END_TYPE (when closes_block)
};

struct TaskDecl {
  std::string name;
  Loc loc;
  Loc kw_loc;  // TASK
  Expr* interval = nullptr;
  Expr* priority = nullptr;
  Expr* single = nullptr;
};

struct ProgramConfig {
  std::string name;  // instance
  Loc loc;
  Loc kw_loc;        // PROGRAM
  std::string task;  // empty: runs in the resource's default (cyclic, free-running) task
  Loc task_loc;
  std::string type;
  Loc type_loc;
  bool retain = false;
  std::vector<Arg> args;  // `(In := GVL_x, Out => GVL_y)` connections
};

struct Resource {
  std::string name;
  Loc loc;
  std::string on;  // processor type after ON
  Loc kw_loc, end_loc;  // RESOURCE, END_RESOURCE (unset for the implicit single resource)
  std::vector<VarBlock*> globals;
  std::vector<TaskDecl*> tasks;
  std::vector<ProgramConfig*> programs;
};

struct Configuration {
  std::string name;
  Loc loc;
  std::vector<VarBlock*> globals;
  std::vector<Resource*> resources;  // a single-resource configuration gets one unnamed resource
  Loc kw_loc, end_loc;               // CONFIGURATION, END_CONFIGURATION
};

// ---------------------------------------------------------------- unit tests (`stc test`)
enum class TestBlockKind { Setup, Teardown, Test };

struct TestBlock {
  TestBlockKind kind;
  std::string name;  // TEST 'name'
  Loc loc;
  std::vector<VarBlock*> blocks;
  std::vector<Stmt*> body;
  Loc end_loc;  // END_TEST / END_SETUP / END_TEARDOWN
};

// A parsed file. Files of a project are checked together (order-independent).
struct CompilationUnit {
  uint32_t file = 0;
  std::vector<TypeDecl*> types;
  std::vector<Pou*> pous;
  std::vector<VarBlock*> globals;  // top-level VAR_GLOBAL (a global variable list, as in CODESYS GVLs)
  std::vector<Configuration*> configs;
  std::vector<TestBlock*> tests;
  // Top-level items in source order, for the printer.
  enum class ItemKind { Type, Pou, Globals, Config, Test };
  struct Item {
    ItemKind kind;
    void* ptr;
  };
  std::vector<Item> items;
  std::vector<Comment> comments;  // in source order; only with ParseOptions::keep_comments
};

// Owns every node of a project.
class Ast {
 public:
  template <class T>
  T* make() {
    auto p = std::make_unique<Holder<T>>();
    T* raw = &p->value;
    nodes_.push_back(std::move(p));
    return raw;
  }
  std::vector<CompilationUnit*> units;

 private:
  struct HolderBase {
    virtual ~HolderBase() = default;
  };
  template <class T>
  struct Holder : HolderBase {
    T value{};
  };
  std::vector<std::unique_ptr<HolderBase>> nodes_;
};

const char* section_keyword(VarSection s);
const char* binop_text(BinOp op);

}  // namespace stc
