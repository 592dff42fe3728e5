#include "driver/pipeline.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "stage2_parser/parser.hpp"
#include "stage3_sema/portable.hpp"

namespace stc {

void add_source(FrontEnd& fe, const std::string& path, std::string text, const FrontEndOptions& opts) {
  uint32_t id = fe.sm.add(path, std::move(text));
  ParseOptions po;
  po.allow_tests = opts.tests;
  po.keep_comments = opts.comments || opts.portable;  // --portable checks comments and pragmas
  parse(fe.ast, fe.sm, id, fe.diags, po);
}

void add_files(FrontEnd& fe, const std::vector<std::string>& paths, const FrontEndOptions& opts) {
  for (const std::string& p : paths) {
    std::error_code ec;
    std::ifstream in(p, std::ios::binary);
    if (!in || !std::filesystem::is_regular_file(p, ec)) {
      uint32_t id = fe.sm.add(p, "");
      fe.diags.error(Loc{id, 0, 0}, "cannot read file");
      continue;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    add_source(fe, p, ss.str(), opts);
  }
}

bool check(FrontEnd& fe, const FrontEndOptions& opts) {
  uint32_t id = fe.sm.add("<prelude>", prelude_source());
  CompilationUnit* cu = parse(fe.ast, fe.sm, id, fe.diags, {});
  for (Pou* p : cu->pous) p->builtin = true;
  // Stage 3 runs even after syntax errors, so that one run reports every error of a file; the parser
  // only hands it complete nodes.
  if (!opts.analyze) return fe.diags.error_count() == 0;
  SemaOptions so;
  so.tests = opts.tests;
  // After a syntax error a variable's uses may be in the part that did not parse: no unused warnings.
  so.warn_unused = opts.warn_unused && fe.diags.error_count() == 0;
  bool ok = analyze(fe.ast, fe.diags, fe.project, so);
  if (ok && opts.portable) {
    PortableOptions po;
    po.as_error = opts.portable_error;
    int findings = check_portable(fe.ast, fe.project, fe.diags, po);
    if (po.as_error && findings > 0) ok = false;
  }
  return ok;
}

}  // namespace stc
