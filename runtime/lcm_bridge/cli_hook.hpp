// deltaplc-runtime front end: the hook that connects the LCM bridge (lcm_bridge.hpp) to the
// command line — options --lcm URL, --lcm-status-rate HZ, --lcm-deadman DURATION — and starts it
// after the runtime is built and stops it after the shutdown. Without LCM in the build, --lcm is
// refused with a clear message.
#pragma once

#include <memory>

#include "command_line.hpp"
#include "hosted_application.hpp"

namespace deltaplc::runtime::cli {

class LcmHook {
 public:
  LcmHook();
  ~LcmHook();
  void add_options(CommandLine& cl);
  // After app->prepare(rt), before the first cycle. Throws UsageError (bad provider, an application
  // without a host interface).
  void start(HostedApplication& app, Runtime& rt);
  // After the runtime's shutdown: publishes the final status and joins the bridge thread.
  void stop();
  // A short line for the front end ("" when the bridge is off).
  std::string describe() const;
  // --lcm's provider ("" = the default), nullptr without --lcm (download_hook.hpp uses it).
  const std::string* url() const;
  // An application without a host interface (a plain --app-file program) is no error for start():
  // --lcm then serves downloads only (download_hook.hpp).
  void set_host_interface_optional(bool optional);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deltaplc::runtime::cli
