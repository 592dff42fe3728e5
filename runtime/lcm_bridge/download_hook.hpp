// deltaplc-runtime front end: downloads over LCM (download_service.hpp) — option --lcm-download,
// started with --lcm and --app-file (a program from a file can be replaced), once for the whole run:
// it outlives the swaps (the bridge is restarted around them). Without LCM in the build,
// --lcm-download is refused.
#pragma once

#include <memory>
#include <string>

#include "cli_hook.hpp"
#include "command_line.hpp"

namespace deltaplc::runtime::cli {

class Session;

class DownloadHook {
 public:
  DownloadHook();
  ~DownloadHook();
  void add_options(CommandLine& cl);
  // After Session::attach, before LcmHook::start. Throws UsageError (--lcm-download without --lcm
  // or --app-file, the provider cannot be opened).
  void start(LcmHook& lcm, Session& session);
  // Before the session ends (joins the thread).
  void stop();
  bool active() const;
  std::string describe() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deltaplc::runtime::cli
