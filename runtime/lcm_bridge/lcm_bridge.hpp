// The LCM bridge of deltaplc-runtime: the network face of the delta application (plc/ on the
// runtime) for HMIs and other host programs. Message types: lcmtypes/ (package deltaplc).
//
//   DELTAPLC_STATUS      status_t      runtime -> hosts, at the status rate and at every change
//   DELTAPLC_ALARM       alarm_t       runtime -> hosts, raised / cleared / acknowledged
//   DELTAPLC_COMMAND     command_t     host -> runtime; one DELTAPLC_REPLY reply_t per command
//   DELTAPLC_HEARTBEAT   heartbeat_t   host -> runtime, every 100 ms (deadman of auto, jog)
//   DELTAPLC_VAR_REQUEST var_request_t host -> runtime; DELTAPLC_VAR_REPLY var_reply_t
//
// Threads: the motion (I/O) task calls on_cycle() after every cycle (DeltaApplication::on_cycle):
// it hands a snapshot to the bridge thread through a single-producer ring (no lock, no allocation),
// applies queued host commands to G_HostCmd — the variables the runtime's own host sequence
// writes, stored between two cycles, so the PLC's blocks validate every command — and follows the
// PLCopen blocks' answers to produce the replies. The bridge thread (not real-time) owns the LCM
// socket: it decodes and checks input (size, fingerprint, sequence numbers, rate), publishes status,
// replies and alarms, serves the variable service and watches the hosts' heartbeats.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

namespace deltaplc::runtime {
class Runtime;
namespace cli {
class DeltaApplication;
}
}  // namespace deltaplc::runtime

namespace deltaplc::runtime::lcm_bridge {

constexpr const char* kDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";

struct BridgeOptions {
  std::string url;             // "" = $LCM_DEFAULT_URL or kDefaultUrl
  int status_rate_hz = 50;     // 1..1000, in task time
  int deadman_ms = 500;        // heartbeat timeout of the host that started auto
  int jog_hold_ms = 300;       // a jog without a refresh for this long ends (hold-to-run)
  double commands_per_s = 100; // per host (token bucket, burst = 1 s worth); more are dropped
  std::size_t max_message_bytes = 4096;  // larger input is dropped
};

// What the bridge counted (readable from any thread).
struct BridgeCounters {
  std::atomic<std::uint64_t> rx_commands{0}, rx_malformed{0}, rx_replayed{0}, rx_flood{0};
  std::atomic<std::uint64_t> rx_heartbeats{0}, rx_var_requests{0}, heartbeats_forwarded{0};
  std::atomic<std::uint64_t> status_published{0}, replies_published{0}, alarms_published{0};
  std::atomic<std::uint64_t> snapshots_dropped{0}, commands_dropped{0};
};

class Bridge {
 public:
  // Throws std::runtime_error when the LCM provider cannot be opened.
  Bridge(cli::DeltaApplication& app, Runtime& rt, BridgeOptions options);
  ~Bridge();  // stop()
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  void start();  // installs the cycle hook and starts the bridge thread
  void stop();   // removes the hook, publishes the last status, joins the thread
  const BridgeCounters& counters() const noexcept;
  // What the motion side cost the motion task's thread per cycle (after stop()).
  std::string report() const;
  const std::string& url() const noexcept;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace deltaplc::runtime::lcm_bridge
