// --lcm-download: the download service on the --lcm provider — see download_hook.hpp.
#include "download_hook.hpp"

#include "download_service.hpp"
#include "session.hpp"

namespace deltaplc::runtime::cli {

struct DownloadHook::Impl {
  bool enabled = false;
  std::unique_ptr<lcm_bridge::DownloadService> service;
};

DownloadHook::DownloadHook() : impl_(std::make_unique<Impl>()) {}
DownloadHook::~DownloadHook() { stop(); }

void DownloadHook::add_options(CommandLine& cl) {
  cl.add_flag("lcm-download",
              "accept application downloads over LCM (DELTAPLC_DOWNLOAD; `deltaplc download`, the HMI's engineers); "
              "needs --lcm and --app-file",
              [this] { impl_->enabled = true; });
}

void DownloadHook::start(LcmHook& lcm, Session& session) {
  const std::string* url = lcm.url();
  if (impl_->enabled && !url) throw UsageError("--lcm-download needs --lcm URL");
  if (impl_->enabled && !session.file_backed())
    throw UsageError("--lcm-download needs --app-file (a download replaces an application file)");
  // With --lcm and --app-file the service always answers, so that a sender hears why it is refused.
  if (!url || !session.file_backed()) return;
  lcm_bridge::DownloadOptions o;
  o.url = *url;
  o.enabled = impl_->enabled;
  Session* s = &session;
  try {
    impl_->service = std::make_unique<lcm_bridge::DownloadService>(o, [s](std::string bytes, std::string origin) {
      const ControlReply r = s->download(std::move(bytes), std::move(origin));
      return lcm_bridge::DownloadResult{r.ok, r.text};
    });
  } catch (const std::exception& e) {
    throw UsageError(std::string("--lcm: ") + e.what());
  }
  lcm.set_host_interface_optional(true);
  impl_->service->start();
}

void DownloadHook::stop() {
  if (impl_->service) impl_->service->stop();
}

bool DownloadHook::active() const { return impl_->service != nullptr; }

std::string DownloadHook::describe() const {
  if (!impl_->service) return "";
  return std::string("downloads over LCM on ") + impl_->service->url() +
         (impl_->enabled ? ": accepted (--lcm-download)" : ": refused (no --lcm-download)");
}

}  // namespace deltaplc::runtime::cli
