// deltaplc-runtime: application download over LCM (DELTAPLC_DOWNLOAD download_chunk_t ->
// DELTAPLC_DOWNLOAD_REPLY download_reply_t, lcmtypes/). A non-real-time thread with its own LCM
// instance reassembles one transfer at a time (stop-and-wait: every chunk acknowledged), checks
// the file's SHA-256 against the sender's and hands the bytes to the runtime's download
// (cli::Session::download: framing, SHA-256, ABI, architecture, the machine's state). It is not
// part of the bridge thread: a download swaps the runtime, and the front end stops and restarts
// the bridge around a swap while this thread waits for the reply.
//
// Who may download: with --lcm-download only (off by default: a runtime on --lcm alone refuses
// every transfer with that reason). The LCM network is trusted like the bridge's commands (the
// default provider has TTL 0); people download through the web HMI, which allows it to engineers.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace deltaplc::runtime::lcm_bridge {

struct DownloadOptions {
  std::string url;                            // "" = $LCM_DEFAULT_URL or kDefaultUrl
  bool enabled = false;                       // --lcm-download
  std::int64_t idle_timeout_ns = 2'000'000'000;  // a transfer without a chunk this long is dropped
  std::size_t max_file_bytes = 64u << 20;
};

struct DownloadResult {
  bool accepted = false;
  std::string text;
};
// The runtime's download: bytes of a .dplc file and where they came from -> accepted or refused.
using DownloadFunction = std::function<DownloadResult(std::string bytes, std::string origin)>;

struct DownloadCounters {
  std::atomic<std::uint64_t> chunks{0}, malformed{0}, replayed{0}, accepted{0}, refused{0}, incomplete{0};
};

class DownloadService {
 public:
  static constexpr std::int32_t kMaxChunk = 32768;
  // Throws std::runtime_error when the LCM provider cannot be opened.
  DownloadService(DownloadOptions options, DownloadFunction download);
  ~DownloadService();  // stop()
  DownloadService(const DownloadService&) = delete;
  DownloadService& operator=(const DownloadService&) = delete;
  void start();
  void stop();
  const DownloadCounters& counters() const noexcept;
  const std::string& url() const noexcept;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace deltaplc::runtime::lcm_bridge
