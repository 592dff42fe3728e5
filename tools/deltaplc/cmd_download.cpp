// `deltaplc download FILE [--lcm URL]` — an application file (.dplc, `stc --app` / `deltaplc build`)
// into a running `deltaplc-runtime --app-file … --lcm URL --lcm-download` over LCM (issue 11). The
// transfer (32 KiB chunks, ACKs, SHA-256) is host_ui/deltaplc_hmi/download.py, which the HMI's
// engineer download uses too; run with the build's venv and the lcm-gen bindings.
#include <cstdio>
#include <string>
#include <vector>

#include "command.hpp"
#include "host_python.hpp"

namespace deltaplc::cli {

namespace {

void download_help(std::FILE* out) {
  std::fputs(
      "usage: deltaplc download FILE [--lcm URL] [--host ID] [--user NAME] [--timeout S]\n"
      "\n"
      "Sends the application FILE (.dplc) to a running deltaplc-runtime over LCM (it runs with\n"
      "--app-file … --lcm URL --lcm-download) and waits for its verdict. The runtime takes it only while\n"
      "the program is stopped or the machine is at rest; the new program then runs with a warm start\n"
      "and the previous one is kept for a rollback. Exit status: 0 accepted, 1 refused (the runtime's\n"
      "reason on stderr: wrong state, truncated, corrupt, wrong ABI or architecture, incomplete\n"
      "transfer, another host's download in progress, downloads not enabled), 2 bad usage or an\n"
      "unreadable file, 3 no answer.\n",
      out);
}

int download_run(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    download_help(args.empty() ? stderr : stdout);
    return args.empty() ? kExitUsage : kExitOk;
  }
  return exec_host_python("deltaplc download", "deltaplc_hmi.download", args);
}

}  // namespace

extern const Command kDownloadCommand;
const Command kDownloadCommand = {"download", "send an application file (.dplc) to a running runtime over LCM",
                                  download_run, download_help};

}  // namespace deltaplc::cli
