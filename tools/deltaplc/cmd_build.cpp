// `deltaplc build DIR [-o FILE] [--config NAME]` — an ST project folder (a CONFIGURATION and its
// POUs, every *.st below DIR, in path order) into one loadable application file with
// `stc --app` (issue 11). Default output: DIR.dplc beside the folder.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "command.hpp"

namespace deltaplc::cli {

namespace {

namespace fs = std::filesystem;

void build_help(std::FILE* out) {
  std::fputs(
      "usage: deltaplc build DIR [-o FILE] [--config NAME]\n"
      "\n"
      "Compiles the ST project in DIR (every .st file below it, in path order: one CONFIGURATION and\n"
      "its POUs) with `stc --app` into one application file for `deltaplc-runtime --app-file FILE`\n"
      "(default FILE: DIR.dplc beside DIR). --config picks one CONFIGURATION when DIR holds several.\n"
      "stc: $DELTAPLC_STC, else the one of this build. Exit status: 0 built, 1 the project does not\n"
      "compile (stc's file:line:col errors) or has no CONFIGURATION, 2 bad usage or no such folder.\n",
      out);
}

int build_run(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    build_help(args.empty() ? stderr : stdout);
    return args.empty() ? kExitUsage : kExitOk;
  }
  std::string dir, out, config;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if ((a == "-o" || a == "--output" || a == "--config") && i + 1 < args.size()) {
      (a == "--config" ? config : out) = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "deltaplc build: unknown option '%s' (see deltaplc build --help)\n", a.c_str());
      return kExitUsage;
    } else if (dir.empty()) {
      dir = a;
    } else {
      std::fprintf(stderr, "deltaplc build: one project folder, not '%s' and '%s'\n", dir.c_str(), a.c_str());
      return kExitUsage;
    }
  }
  std::error_code ec;
  if (dir.empty() || !fs::is_directory(dir, ec)) {
    std::fprintf(stderr, "deltaplc build: %s: not a folder (an ST project folder is expected)\n",
                 dir.empty() ? "(none)" : dir.c_str());
    return kExitUsage;
  }
  std::vector<std::string> sources;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (it->is_regular_file(ec) && ext == ".st") sources.push_back(it->path().string());
  }
  std::sort(sources.begin(), sources.end());
  if (sources.empty()) {
    std::fprintf(stderr, "deltaplc build: %s: no .st files in this folder\n", dir.c_str());
    return kExitResult;
  }
  if (out.empty()) {
    std::string d = dir;
    while (d.size() > 1 && d.back() == '/') d.pop_back();
    out = d + ".dplc";
  }
  const char* env = std::getenv("DELTAPLC_STC");
  const std::string stc = env && *env ? env : DELTAPLC_STC;
  std::vector<std::string> argv_s = {stc, "--app", out};
  argv_s.insert(argv_s.end(), sources.begin(), sources.end());
  if (!config.empty()) {
    argv_s.push_back("--config");
    argv_s.push_back(config);
  }
  // stc's diagnostics go through; its "no CONFIGURATION" is said in the project's terms.
  int err_pipe[2];
  if (pipe(err_pipe) != 0) {
    std::perror("deltaplc build: pipe");
    return kExitInternal;
  }
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(err_pipe[1], 2);
    close(err_pipe[0]);
    close(err_pipe[1]);
    std::vector<char*> argv;
    for (std::string& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "deltaplc build: cannot run %s\n", stc.c_str());
    _exit(127);
  }
  close(err_pipe[1]);
  std::string err;
  char buf[4096];
  ssize_t n;
  while ((n = read(err_pipe[0], buf, sizeof buf)) > 0) err.append(buf, static_cast<std::size_t>(n));
  close(err_pipe[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  if (err.find("needs a CONFIGURATION") != std::string::npos) {
    std::fprintf(stderr,
                 "deltaplc build: %s: no CONFIGURATION in its %zu .st files — an ST project needs one "
                 "(CONFIGURATION … RESOURCE … TASK … PROGRAM … WITH … END_CONFIGURATION) naming its tasks and "
                 "programs; a folder of POUs alone is a library, not an application\n",
                 dir.c_str(), sources.size());
    return kExitResult;
  }
  std::fputs(err.c_str(), stderr);
  if (rc == 127) return kExitInternal;
  if (rc != 0) return kExitResult;
  std::printf("deltaplc build: %s (%zu source files) -> %s\n", dir.c_str(), sources.size(), out.c_str());
  return kExitOk;
}

}  // namespace

extern const Command kBuildCommand;
const Command kBuildCommand = {"build", "an ST project folder -> one application file (.dplc) for the runtime",
                               build_run, build_help};

}  // namespace deltaplc::cli
