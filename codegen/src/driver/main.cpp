// stc — the Structured Text compiler of deltaplc.
//   stc FILES... -o OUT_DIR [--name NAME] [--namespace NS]   C++17 for the project
//   stc --plcopen-xml FILES... -o OUT.xml                    PLCopen TC6 XML
//   stc --check FILES...                                     diagnostics only
//   stc --fmt FILE...                                        the files in canonical layout, comments kept
//   stc test FILES... [--keep DIR] [-v] [--filter TEXT]       compile and run TEST blocks
#include <unistd.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "driver/app_build.hpp"
#include "driver/files.hpp"
#include "driver/pipeline.hpp"
#include "plcopen/xml_export.hpp"
#include "stage2_parser/printer.hpp"
#include "stage4_cpp/emitter.hpp"

#ifndef STC_VERSION
#define STC_VERSION "0.1.0"
#endif
#ifndef STC_SUPPORT_DIR
#define STC_SUPPORT_DIR ""
#endif

namespace fs = std::filesystem;
using namespace stc;

namespace {

const char* kUsage =
    "usage: stc FILES... -o OUT_DIR [--name NAME] [--namespace NS]\n"
    "       stc --plcopen-xml FILES... -o OUT.xml\n"
    "       stc --check FILES...\n"
    "       stc --fmt [--no-comments] FILE...\n"
    "       stc test FILES... [--keep DIR] [--filter TEXT] [--timeout SECONDS] [-v]\n"
    "       stc --app OUT.dplc FILES... [--config NAME] [--keep DIR]\n"
    "\n"
    "Compiles IEC 61131-3 Structured Text to readable C++17. The files of one invocation form one project:\n"
    "names resolve across files in any order. Diagnostics are gcc-style (file:line:col: error: ...);\n"
    "on any error nothing is written and the exit status is 1.\n"
    "\n"
    "  -o PATH          output directory (C++) or file (--plcopen-xml)\n"
    "  --name NAME      base name of the generated files (default: plc -> plc.hpp, plc.cpp)\n"
    "  --namespace NS   C++ namespace of the generated code (default: the name)\n"
    "  --no-line        omit #line directives\n"
    "  -Wno-unused      do not warn about unused variables\n"
    "  --portable       warn (file:line:col, with the portable spelling) about each construct that the\n"
    "                   2nd edition of IEC 61131-3, matiec or STruC++ does not accept\n"
    "  --portable=error, -Werror=portable\n"
    "                   the same as errors (exit status 1)\n"
    "  --fmt            print the files in the canonical layout (syntax only, no semantic check); every\n"
    "                   comment and pragma is kept: before the line it precedes, or at the end of the line\n"
    "                   it trails (one inside a one-line construct goes after that statement). The output\n"
    "                   is a fixed point and parses to the same tree\n"
    "  --no-comments    with --fmt: drop comments and pragmas (the bare canonical form, for comparing code)\n"
    "  test             compile the files with their TEST blocks and run them (needs a C++17 compiler:\n"
    "                   $CXX or c++); prints each failure and 'N passed, N failed'\n"
    "  --app OUT.dplc   one loadable application for deltaplc-runtime --app-file: the project's CONFIGURATION\n"
    "                   compiled to a shared object ($CXX or c++) with its manifest (ABI, stc version, SHA-256\n"
    "                   of the sources, task and variable tables, I/O sizes); format: runtime/README.md\n"
    "  --config NAME    with --app: the CONFIGURATION to export when the files hold several\n"
    "  --timeout S      with test: a test that runs longer than S seconds of CPU time fails (default 20;\n"
    "                   0: no limit)\n"
    "  --version, --help\n";

std::string support_dir() {
  if (const char* e = std::getenv("STC_SUPPORT_DIR")) return e;
  return STC_SUPPORT_DIR;
}

struct Args {
  std::vector<std::string> files;
  std::string out, name = "plc", ns, keep, filter, app, config;
  double timeout_s = 20;  // stc test: CPU seconds a test may run
  bool no_comments = false;
  bool check = false, fmt = false, xml = false, test = false, verbose = false, no_line = false, no_unused = false;
  bool portable = false, portable_error = false;
};

int fail_usage(const std::string& msg) {
  std::cerr << "stc: error: " << msg << "\n" << kUsage;
  return 2;
}

int do_test(const Args& a) {
  FrontEnd fe;
  FrontEndOptions fo;
  fo.tests = true;
  fo.warn_unused = !a.no_unused;
  fo.portable = a.portable;
  fo.portable_error = a.portable_error;
  add_files(fe, a.files, fo);
  bool ok = check(fe, fo);
  fe.diags.print(std::cerr);
  if (!ok) return 1;
  if (fe.project.tests.tests.empty()) {
    std::cerr << "stc: error: no TEST blocks in the given files\n";
    return 1;
  }
  fs::path dir;
  bool temp = a.keep.empty();
  if (temp) {
    char tmpl[] = "/tmp/stc-test-XXXXXX";
    if (!mkdtemp(tmpl)) {
      std::cerr << "stc: error: cannot create a temporary directory\n";
      return 1;
    }
    dir = tmpl;
  } else {
    dir = a.keep;
    fs::create_directories(dir);
  }
  EmitOptions eo;
  eo.ns = "stc_tests";
  eo.header_name = "project.hpp";
  eo.line_directives = !a.no_line;
  for (const auto& f : emit_cpp(fe.project, fe.sm, eo)) write_atomically(dir / f.name, f.text);
  EmittedFile main_file = emit_test_main(fe.project, fe.sm, eo);
  write_atomically(dir / main_file.name, main_file.text);
  const char* cxx = std::getenv("CXX");
  std::string exe = (dir / "tests").string();
  // -fno-finite-loops: an ST loop that never ends must run (for the time limit, on a PLC for the
  // watchdog), not be removed under C++'s forward-progress rule (clang does remove it).
  std::vector<std::string> cmd = {cxx && *cxx ? cxx : "c++", "-std=c++17", "-O1", "-w", "-fno-finite-loops",
                                  "-I" + support_dir(), "-I" + dir.string(),
                                  (dir / main_file.name).string(), "-o", exe};
  if (const char* extra = std::getenv("STC_TEST_CXXFLAGS")) {
    std::string flags = extra, cur;
    for (char c : flags + " ") {
      if (c == ' ') {
        if (!cur.empty()) cmd.insert(cmd.begin() + 1, cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
  }
  int rc = run_command(cmd);
  if (rc != 0) {
    std::cerr << "stc: error: the C++ compiler failed on the generated code (kept in " << dir.string() << ")\n";
    return 1;
  }
  std::vector<std::string> run = {exe};
  if (a.verbose) run.push_back("-v");
  if (a.timeout_s > 0) run.push_back("--timeout=" + std::to_string(a.timeout_s));
  if (!a.filter.empty()) run.push_back(a.filter);
  rc = run_command(run);
  if (temp && rc == 0) fs::remove_all(dir);
  return rc == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return fail_usage("no input files");
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    auto value = [&](std::string& dst) {
      if (i + 1 >= args.size()) return false;
      dst = args[++i];
      return true;
    };
    if (s == "--help" || s == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (s == "--version") {
      std::cout << "stc " << STC_VERSION << "\n";
      return 0;
    } else if (s == "-o") {
      if (!value(a.out)) return fail_usage("-o needs a path");
    } else if (s == "--name") {
      if (!value(a.name)) return fail_usage("--name needs a value");
    } else if (s == "--namespace") {
      if (!value(a.ns)) return fail_usage("--namespace needs a value");
    } else if (s == "--app") {
      if (!value(a.app)) return fail_usage("--app needs an output file");
    } else if (s == "--config") {
      if (!value(a.config)) return fail_usage("--config needs a CONFIGURATION name");
    } else if (s == "--keep") {
      if (!value(a.keep)) return fail_usage("--keep needs a directory");
    } else if (s == "--filter") {
      if (!value(a.filter)) return fail_usage("--filter needs a value");
    } else if (s == "--timeout") {
      std::string v;
      if (!value(v)) return fail_usage("--timeout needs a number of seconds");
      char* end = nullptr;
      a.timeout_s = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(a.timeout_s >= 0) || a.timeout_s > 86400)
        return fail_usage("--timeout needs a number of seconds between 0 (no limit) and 86400, not '" + v + "'");
    } else if (s == "--check") {
      a.check = true;
    } else if (s == "--fmt") {
      a.fmt = true;
    } else if (s == "--no-comments") {
      a.no_comments = true;
    } else if (s == "--plcopen-xml") {
      a.xml = true;
    } else if (s == "--no-line") {
      a.no_line = true;
    } else if (s == "-Wno-unused") {
      a.no_unused = true;
    } else if (s == "--portable") {
      a.portable = true;
    } else if (s == "--portable=error" || s == "-Werror=portable") {
      a.portable = a.portable_error = true;
    } else if (s == "-v") {
      a.verbose = true;
    } else if (s == "test" && i == 0) {
      a.test = true;
    } else if (!s.empty() && s[0] == '-') {
      return fail_usage("unknown option '" + s + "'");
    } else {
      a.files.push_back(s);
    }
  }
  if (a.files.empty()) return fail_usage("no input files");
  if (a.no_comments && !a.fmt) return fail_usage("--no-comments needs --fmt");
  if (a.test) return do_test(a);

  FrontEnd fe;
  FrontEndOptions fo;
  fo.warn_unused = !a.no_unused;
  fo.portable = a.portable;
  fo.portable_error = a.portable_error;
  if (a.portable && a.fmt) return fail_usage("--portable needs a semantic check, not --fmt");
  if (a.fmt) {
    fo.analyze = false;
    fo.tests = true;
    fo.comments = !a.no_comments;
    add_files(fe, a.files, fo);
    if (fe.diags.error_count() > 0) {
      fe.diags.print(std::cerr);
      return 1;
    }
    for (CompilationUnit* cu : fe.ast.units) std::cout << print_unit(*cu);
    if (!std::cout.flush()) {  // > /dev/full, a closed pipe: the output is lost, say so
      std::cerr << "stc: error: cannot write to standard output\n";
      return 1;
    }
    return 0;
  }
  fo.tests = a.xml;  // TEST blocks parse in an exported project; the PLCopen export skips them
  add_files(fe, a.files, fo);
  bool ok = check(fe, fo);
  fe.diags.print(std::cerr);
  if (!ok) return 1;
  if (a.check) return 0;
  if (!a.app.empty()) {
    AppBuildOptions ao;
    ao.out = a.app;
    ao.configuration = a.config;
    ao.stc_version = STC_VERSION;
    ao.support_dir = support_dir();
    ao.keep = a.keep;
    ao.line_directives = !a.no_line;
    return build_app(fe, a.files, ao);
  }
  if (a.out.empty()) return fail_usage("-o is required");
  if (a.xml) {
    std::string xml = export_plcopen_xml(fe.ast, fe.project, fe.sm);
    if (!write_atomically(a.out, xml)) {
      std::cerr << "stc: error: cannot write " << a.out << "\n";
      return 1;
    }
    return 0;
  }
  EmitOptions eo;
  eo.ns = a.ns.empty() ? a.name : a.ns;
  eo.header_name = a.name + ".hpp";
  eo.line_directives = !a.no_line;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  for (const auto& f : emit_cpp(fe.project, fe.sm, eo)) {
    fs::path p = fs::path(a.out) / f.name;
    // Leave an unchanged file alone so that build systems do not recompile needlessly.
    std::ifstream old(p, std::ios::binary);
    if (old) {
      std::string prev((std::istreambuf_iterator<char>(old)), std::istreambuf_iterator<char>());
      if (prev == f.text) continue;
    }
    if (!write_atomically(p, f.text)) {
      std::cerr << "stc: error: cannot write " << p.string() << "\n";
      return 1;
    }
  }
  return 0;
}
