// `deltaplc hmi …` — the web HMI (host_ui/): runs its Python gateway from the build's venv with the
// lcm-gen bindings of lcmtypes/ and the bundled front end. `deltaplc hmi serve`, `adduser`, `deluser`.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "command.hpp"
#include "host_python.hpp"

namespace deltaplc::cli {

namespace {

void hmi_help(std::FILE* out) {
  std::fputs(
      "usage: deltaplc hmi serve [--lcm URL] [--bind 127.0.0.1] [--port 8080] [--users FILE] [--audit FILE]\n"
      "                          [--rate 60] [--replay] [--tls-cert PEM --tls-key PEM]\n"
      "       deltaplc hmi adduser NAME --role viewer|operator|engineer [--users FILE] [--password-stdin]\n"
      "       deltaplc hmi deluser NAME [--users FILE]\n"
      "\n"
      "The web HMI of a running `deltaplc-runtime --lcm URL`: status, alarms, commands by role, jog,\n"
      "auto set-up, live plots, 3D view, task statistics, variable monitor. Binds 127.0.0.1 unless\n"
      "--bind says otherwise. Users live in a file of scrypt hashes (default ~/.config/deltaplc/\n"
      "hmi-users.json); every command is written to the audit log with user, time and result.\n"
      "`deltaplc hmi serve --help` lists every option.\n",
      out);
}

int hmi_run(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    hmi_help(args.empty() ? stderr : stdout);
    return args.empty() ? kExitUsage : kExitOk;
  }
  setenv("DELTAPLC_HMI_WEB", DELTAPLC_HMI_WEB_DIR, 0);
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    self[n] = '\0';
    setenv("DELTAPLC_TOOL", self, 0);  // the gateway's plan preview runs `deltaplc plan` (compiled ST)
  }
  return exec_host_python("deltaplc hmi", "deltaplc_hmi", args);
}

}  // namespace

extern const Command kHmiCommand;
const Command kHmiCommand = {"hmi", "web HMI: gateway LCM <-> browser, users (host_ui/)", hmi_run, hmi_help};

}  // namespace deltaplc::cli
