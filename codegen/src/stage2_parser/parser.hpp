// Stage 2: recursive-descent parser from tokens to the AST. Recovers after errors so that one run
// reports every syntax error of a file; bounded nesting so no input can exhaust the stack.
#pragma once
#include "common/diag.hpp"
#include "stage1_lexer/token.hpp"
#include "stage2_parser/ast.hpp"

namespace stc {

struct ParseOptions {
  bool allow_tests = false;  // accept SETUP / TEARDOWN / TEST blocks (`stc test`)
  bool keep_comments = false;  // record comments in CompilationUnit::comments (`stc --fmt`)
};

CompilationUnit* parse(Ast& ast, const SourceManager& sm, uint32_t file, Diagnostics& diags,
                       const ParseOptions& opts = {});

}  // namespace stc
