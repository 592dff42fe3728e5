// Stage 1: turns a source file into tokens. Comments and pragmas are skipped here; when `comments` is
// given they are also recorded there, in source order (only `stc --fmt` asks, so compiling pays nothing).
#pragma once
#include <vector>

#include "common/diag.hpp"
#include "stage1_lexer/token.hpp"

namespace stc {

std::vector<Token> lex(const SourceManager& sm, uint32_t file, Diagnostics& diags,
                       std::vector<Comment>* comments = nullptr);

// Parses the body of a duration literal (after `T#`), e.g. "1h2m3s4ms", "-5s", "1.5s".
bool parse_duration(const std::string& body, int64_t& ns);

}  // namespace stc
