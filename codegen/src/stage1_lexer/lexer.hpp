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

// Parses the body of a DATE ("2024-01-31"), TIME_OF_DAY ("12:30:15.5") or DATE_AND_TIME
// ("2024-01-31-12:30:15") literal, kind 'D', 'T' or 'X', into ns since 1970-01-01 (or since midnight).
// Returns the number of bytes the literal takes; on a bad value, `why` says what is wrong.
std::size_t parse_date_literal(char kind, const std::string& text, std::size_t at, int64_t& ns, std::string& why);

}  // namespace stc
