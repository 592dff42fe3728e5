// `stc --portable`: a validation pass after stage 3 that reports each construct stc accepts but the
// 2nd edition of IEC 61131-3 or a named peer compiler (matiec: Beremiz/OpenPLC v3; STruC++: OpenPLC
// runtime v4) does not, with the portable spelling. It reads the checked AST (types and symbols are
// filled in) and the comments the lexer recorded; it changes nothing. TEST blocks are stc's own and
// are not checked.
#pragma once
#include <string>
#include <vector>

#include "common/diag.hpp"
#include "stage2_parser/ast.hpp"
#include "stage3_sema/sema.hpp"

namespace stc {

// Every check, by the name shown in the diagnostic (`[portable:NAME]`).
enum class PortableCheck {
  StructSharedDecl,   // `A, B : INT;` inside a STRUCT (matiec)
  CallStatement,      // a function called as a statement, its result dropped (matiec)
  ZeroInputFunction,  // a FUNCTION without inputs, called as `F()` (matiec)
  ConstCaseLabel,     // a named constant as a CASE label (matiec)
  StandardName,       // an identifier equal to a standard or well-known library function/FB name (STruC++)
  TypedEnumLiteral,   // `E_X#Y` (STruC++ does not lex it)
  EnumExplicitValue,  // `(A := 1, B := 2)` (3rd edition; matiec)
  OverloadLiteral,    // only untyped literals decide an overloaded standard function's type
  ImplicitConversion, // a value converted without a conversion function (matiec)
  GenericConversion,  // `TO_INT(x)` (3rd edition)
  Continue,           // CONTINUE (3rd edition)
  CommentStyle,       // `//` and `/* */` comments (3rd edition)
  NestedComment,      // `(* (* *) *)` (comments do not nest in the 2nd edition)
  Pragma,             // `{...}` vendor pragmas
  FbArray,            // arrays of function block instances (matiec)
  PositionalFbCall,   // `fb(1, 2)`: function blocks are called with formal arguments
  GlobalList,         // VAR_GLOBAL outside a CONFIGURATION/RESOURCE (a CODESYS GVL)
  VarAfterConstant,   // a VAR block after VAR CONSTANT in a FUNCTION (matiec makes it constant)
  FbSharedDecl,       // `A, B : FB_X;` several FB instances in one declaration (matiec crashes)
  NotOfComparisons,   // `NOT ((a > 0) AND (b > 0))` (STruC++'s C++ calls NOT(int))
  TypeBeforeDecl,     // a type used before its declaration in file order (single-file compilers)
  RealLiteralRange,   // a REAL/LREAL literal outside +-1.18E-38 .. +-3.4E38 (matiec)
  LibraryFunction,    // a peer's library function that is not IEC 61131-3 (TIME_TO_US, …)
};

const char* portable_check_name(PortableCheck c);

struct PortableOptions {
  bool as_error = false;  // --portable=error / -Werror=portable
};

// Reports every non-portable construct of the project's sources (not the prelude, not TEST blocks).
// `comments` holds each unit's comments (CompilationUnit::comments, recorded with keep_comments).
// Returns the number of findings.
int check_portable(const Ast& ast, const Project& project, Diagnostics& diags, const PortableOptions& opts = {});

}  // namespace stc
