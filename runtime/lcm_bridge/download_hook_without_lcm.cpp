// --lcm-download when deltaplc-runtime is built without LCM: refused (download_hook.hpp).
#include "download_hook.hpp"

namespace deltaplc::runtime::cli {

struct DownloadHook::Impl {};
DownloadHook::DownloadHook() = default;
DownloadHook::~DownloadHook() = default;
void DownloadHook::add_options(CommandLine& cl) {
  cl.add_flag("lcm-download", "not available: built without LCM (run `make deps`, then rebuild)",
              [] { throw UsageError("this deltaplc-runtime was built without LCM"); });
}
void DownloadHook::start(LcmHook&, Session&) {}
void DownloadHook::stop() {}
bool DownloadHook::active() const { return false; }
std::string DownloadHook::describe() const { return ""; }

}  // namespace deltaplc::runtime::cli
