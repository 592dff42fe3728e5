// The front end as one call: read files, parse (stage 2), check (stage 3). Shared by the stc
// command, the test driver and the fuzzer.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "common/diag.hpp"
#include "stage2_parser/ast.hpp"
#include "stage3_sema/sema.hpp"

namespace stc {

struct FrontEnd {
  SourceManager sm;
  Diagnostics diags{sm};
  Ast ast;
  Project project;
};

struct FrontEndOptions {
  bool tests = false;  // accept TEST blocks
  bool analyze = true; // run stage 3
  bool warn_unused = true;
  bool comments = false;  // keep comments in the units (`stc --fmt`)
  // `--portable`: after a clean check, report what the 2nd edition or matiec/STruC++ do not accept
  // (stage3_sema/portable.hpp), as warnings or (portable_error) as errors.
  bool portable = false;
  bool portable_error = false;
};

// Adds a source from memory (used by the fuzzer and unit tests).
void add_source(FrontEnd& fe, const std::string& path, std::string text, const FrontEndOptions& opts);
// Reads the files; an unreadable file is an error diagnostic.
void add_files(FrontEnd& fe, const std::vector<std::string>& paths, const FrontEndOptions& opts);
// Parses the standard-FB prelude and checks everything added. Returns true when there is no error.
bool check(FrontEnd& fe, const FrontEndOptions& opts);

}  // namespace stc
