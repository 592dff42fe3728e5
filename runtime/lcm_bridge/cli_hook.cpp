// The --lcm options of deltaplc-runtime and the bridge's start/stop — see cli_hook.hpp.
#include "cli_hook.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "delta_application.hpp"
#include "deltaplc/runtime/runtime.hpp"
#include "lcm_bridge.hpp"

namespace deltaplc::runtime::cli {

struct LcmHook::Impl {
  bool enabled = false;
  bool host_interface_optional = false;
  lcm_bridge::BridgeOptions opt;
  std::unique_ptr<lcm_bridge::Bridge> bridge;
};

LcmHook::LcmHook() : impl_(std::make_unique<Impl>()) {}
LcmHook::~LcmHook() { stop(); }

void LcmHook::add_options(CommandLine& cl) {
  cl.add_section("host interface (LCM)");
  cl.add_option("lcm", "URL|default",
                "publish status and take host commands over LCM (default: $LCM_DEFAULT_URL or "
                "udpm://239.255.76.67:7667?ttl=0)",
                [this](const std::string& v) {
                  if (v.empty()) throw UsageError("--lcm needs a provider URL or 'default'");
                  impl_->enabled = true;
                  impl_->opt.url = v == "default" ? "" : v;
                });
  cl.add_option("lcm-status-rate", "HZ", "status messages per second of task time, 1..1000 (default 50)",
                [this](const std::string& v) {
                  char* end = nullptr;
                  const long hz = std::strtol(v.c_str(), &end, 10);
                  if (v.empty() || *end != '\0' || hz < 1 || hz > 1000)
                    throw UsageError("--lcm-status-rate must be an integer in 1..1000, not '" + v + "'");
                  impl_->opt.status_rate_hz = static_cast<int>(hz);
                });
  cl.add_option("lcm-deadman", "DURATION",
                "auto started by a host stops at the end of the stroke when its heartbeat is missing this long "
                "(default 500ms, 50ms..60s)",
                [this](const std::string& v) {
                  const std::int64_t ns = parse_duration(v);
                  if (ns < 50'000'000 || ns > 60'000'000'000) throw UsageError("--lcm-deadman must be in 50ms..60s");
                  impl_->opt.deadman_ms = static_cast<int>(ns / 1'000'000);
                });
}

void LcmHook::start(HostedApplication& app, Runtime& rt) {
  if (!impl_->enabled) return;
  auto* delta = dynamic_cast<DeltaApplication*>(&app);
  if (!delta) {
    if (impl_->host_interface_optional) return;
    throw UsageError("--lcm: the host interface needs --app delta");
  }
  try {
    impl_->bridge = std::make_unique<lcm_bridge::Bridge>(*delta, rt, impl_->opt);
  } catch (const std::exception& e) {
    throw UsageError(std::string("--lcm: ") + e.what());
  }
  impl_->bridge->start();
}

void LcmHook::stop() {
  if (!impl_->bridge) return;
  impl_->bridge->stop();
  std::cerr << "deltaplc-runtime: " << impl_->bridge->report() << "\n";
  impl_->bridge.reset();  // stopped once; a restart (download) builds a new bridge
}

const std::string* LcmHook::url() const { return impl_->enabled ? &impl_->opt.url : nullptr; }
void LcmHook::set_host_interface_optional(bool optional) { impl_->host_interface_optional = optional; }

std::string LcmHook::describe() const {
  if (!impl_->bridge) return "";
  return "LCM host interface on " + impl_->bridge->url() + " (status " + std::to_string(impl_->opt.status_rate_hz) +
         " Hz, deadman " + std::to_string(impl_->opt.deadman_ms) + " ms)";
}

}  // namespace deltaplc::runtime::cli
