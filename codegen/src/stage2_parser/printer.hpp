// Prints an AST back as Structured Text in a canonical layout (`stc --fmt`). The comments of the unit
// (CompilationUnit::comments, parsed with ParseOptions::keep_comments) are re-emitted in place, see
// printer.cpp. The printed text parses to the same tree with the same comments, and printing it again
// gives the same text (the parse → print → parse tests rely on that).
#pragma once
#include <string>

#include "stage2_parser/ast.hpp"

namespace stc {

std::string print_unit(const CompilationUnit& cu);
std::string print_expr(const Expr* e);
std::string print_type_spec(const TypeSpec* t);

}  // namespace stc
