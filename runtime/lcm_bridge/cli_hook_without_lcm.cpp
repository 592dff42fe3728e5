// The --lcm options when deltaplc-runtime is built without LCM (no `make deps` venv): refused.
#include "cli_hook.hpp"

namespace deltaplc::runtime::cli {

struct LcmHook::Impl {};
LcmHook::LcmHook() = default;
LcmHook::~LcmHook() = default;

void LcmHook::add_options(CommandLine& cl) {
  cl.add_section("host interface (LCM)");
  for (const char* o : {"lcm", "lcm-status-rate", "lcm-deadman"})
    cl.add_option(o, "...", "not available: built without LCM (run `make deps`, then rebuild)",
                  [](const std::string&) { throw UsageError("this deltaplc-runtime was built without LCM"); });
}
void LcmHook::start(HostedApplication&, Runtime&) {}
void LcmHook::stop() {}
std::string LcmHook::describe() const { return ""; }
const std::string* LcmHook::url() const { return nullptr; }
void LcmHook::set_host_interface_optional(bool) {}

}  // namespace deltaplc::runtime::cli
