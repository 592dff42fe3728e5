// Application download over LCM — see download_service.hpp.
#include "download_service.hpp"

#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <time.h>

#include <cctype>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include <lcm/lcm-cpp.hpp>
#include <stc/sha256.hpp>

#include "deltaplc/download_chunk_t.hpp"
#include "deltaplc/download_reply_t.hpp"
#include "lcm_bridge.hpp"

namespace deltaplc::runtime::lcm_bridge {

namespace {
constexpr const char* kChDownload = "DELTAPLC_DOWNLOAD";
constexpr const char* kChDownloadReply = "DELTAPLC_DOWNLOAD_REPLY";
using Reply = ::deltaplc::download_reply_t;

std::int64_t mono_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}
std::int64_t wall_us() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000LL + ts.tv_nsec / 1000;
}
bool is_hex64(const std::string& s) {
  if (s.size() != 64) return false;
  for (char c : s)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  return true;
}
}  // namespace

struct DownloadService::Impl {
  Impl(DownloadOptions o, DownloadFunction f) : opt(std::move(o)), download(std::move(f)) {
    if (opt.url.empty()) {
      const char* env = std::getenv("LCM_DEFAULT_URL");
      opt.url = env && *env ? env : kDefaultUrl;
    }
    lcm = std::make_unique<lcm::LCM>(opt.url);
    if (!lcm->good()) throw std::runtime_error("cannot open the LCM provider '" + opt.url + "'");
    lcm->subscribe(kChDownload, &Impl::on_chunk, this)->setQueueCapacity(256);
  }

  DownloadOptions opt;
  DownloadFunction download;
  DownloadCounters counters;
  std::unique_ptr<lcm::LCM> lcm;
  std::thread thread;
  std::atomic<bool> running{false};
  bool started = false;

  struct Transfer {
    std::string host, user, name, sha256;
    std::int64_t id = 0;
    std::int32_t total = 0;
    std::string bytes;
    std::int64_t last_ns = 0;
  };
  std::optional<Transfer> cur;
  std::map<std::string, std::int64_t> last_id;  // per host: the newest transfer seen (replays dropped)
  struct Verdict {
    std::int64_t id = 0;
    std::int32_t received = 0;
    bool ok = false;
    std::string text;
  };
  std::map<std::string, Verdict> verdicts;  // per host: its last transfer's RESULT (sent again to a resend)

  void log(const std::string& s) const { std::cerr << "deltaplc-runtime: download over LCM: " << s << std::endl; }

  void reply(const std::string& host, std::int64_t id, std::int8_t kind, std::int32_t received, bool ok,
             const std::string& text) {
    Reply r;
    r.utime = wall_us();
    r.host = host;
    r.transfer = id;
    r.kind = kind;
    r.received = received;
    r.accepted = ok;
    r.text = text;
    lcm->publish(kChDownloadReply, &r);
  }
  void refuse(const std::string& host, std::int64_t id, std::int32_t received, const std::string& why) {
    ++counters.refused;
    if (last_id.count(host) && last_id[host] == id) verdicts[host] = {id, received, false, why};
    log("refused (host " + host + ", transfer " + std::to_string(id) + "): " + why);
    reply(host, id, Reply::RESULT, received, false, why);
  }
  std::string describe(const Transfer& t) const {
    return "host " + t.host + (t.user.empty() ? "" : " (user " + t.user + ")") + ", " + t.name + ", " +
           std::to_string(t.bytes.size()) + " of " + std::to_string(t.total) + " bytes";
  }

  void on_chunk(const lcm::ReceiveBuffer* rb, const std::string&) {
    ::deltaplc::download_chunk_t m;
    if (rb->data_size > static_cast<std::uint32_t>(kMaxChunk) + 4096) {
      ++counters.malformed;
      return;
    }
    const int n = m.decode(rb->data, 0, static_cast<int>(rb->data_size));
    if (n < 0 || static_cast<std::uint32_t>(n) != rb->data_size || m.host.empty() || m.host.size() > 64) {
      ++counters.malformed;  // not answerable: no host to answer
      return;
    }
    ++counters.chunks;
    if (!opt.enabled) {
      if (m.offset == 0) refuse(m.host, m.transfer, 0, "downloads over LCM are not enabled on this runtime (start it with --lcm-download)");
      return;
    }
    if (m.size < 0 || m.size > kMaxChunk || m.offset < 0 || m.total <= 0 ||
        static_cast<std::size_t>(m.total) > opt.max_file_bytes || m.offset + static_cast<std::int64_t>(m.size) > m.total ||
        !is_hex64(m.sha256)) {
      ++counters.malformed;
      if (cur && cur->host == m.host && cur->id == m.transfer) cur.reset();
      refuse(m.host, m.transfer, 0, "malformed chunk (size " + std::to_string(m.size) + " at offset " +
                                        std::to_string(m.offset) + " of " + std::to_string(m.total) +
                                        "; chunks of at most 32768 bytes, files of at most " +
                                        std::to_string(opt.max_file_bytes) + " bytes, a hex SHA-256)");
      return;
    }
    const std::int64_t now = mono_ns();
    if (cur && now - cur->last_ns > opt.idle_timeout_ns) expire(now);
    if (cur && !(cur->host == m.host && cur->id == m.transfer)) {
      if (cur->host == m.host && m.transfer > cur->id) {
        log("host " + m.host + " abandoned transfer " + std::to_string(cur->id) + " for a new one");
        cur.reset();
      } else if (cur->host == m.host) {
        ++counters.replayed;  // an older transfer of the same host
        return;
      } else {
        refuse(m.host, m.transfer, 0, "busy: a download from " + describe(*cur) + " is in progress; try again when it ends");
        return;
      }
    }
    if (!cur) {
      auto v = verdicts.find(m.host);
      if (v != verdicts.end() && v->second.id == m.transfer) {  // its RESULT was lost: once more
        reply(m.host, m.transfer, Reply::RESULT, v->second.received, v->second.ok, v->second.text);
        return;
      }
      auto it = last_id.find(m.host);
      if (it != last_id.end() && m.transfer <= it->second) {
        ++counters.replayed;
        return;
      }
      if (m.offset != 0) {
        ++counters.incomplete;
        refuse(m.host, m.transfer, 0, "incomplete transfer: a chunk at offset " + std::to_string(m.offset) +
                                          " without the transfer's start (nothing was loaded)");
        return;
      }
      if (last_id.size() >= 1024) {  // bounded memory under a flood of host ids: forget the old ones
        last_id.clear();
        verdicts.clear();
      }
      last_id[m.host] = m.transfer;
      cur = Transfer{m.host, m.user, m.name.empty() ? "(unnamed)" : m.name, m.sha256, m.transfer, m.total, {}, now};
      cur->bytes.reserve(static_cast<std::size_t>(m.total));
      log("transfer " + std::to_string(m.transfer) + " from " + describe(*cur));
    }
    Transfer& t = *cur;
    if (m.total != t.total || m.sha256 != t.sha256) {
      cur.reset();
      refuse(m.host, m.transfer, 0, "inconsistent chunk: its total size or SHA-256 differs from the transfer's start (nothing was loaded)");
      return;
    }
    t.last_ns = now;
    const auto received = static_cast<std::int32_t>(t.bytes.size());
    if (m.offset == received) t.bytes.append(reinterpret_cast<const char*>(m.data.data()), m.data.size());
    // A chunk before `received` is a resend (its ACK was lost), one after it follows a lost chunk:
    // either way the ACK says where to go on.
    if (t.bytes.size() < static_cast<std::size_t>(t.total)) {
      reply(t.host, t.id, Reply::ACK, static_cast<std::int32_t>(t.bytes.size()), false, "");
      return;
    }
    finish();
  }

  void finish() {
    Transfer t = std::move(*cur);
    cur.reset();
    stc::Sha256 h;
    h.update(t.bytes);
    std::string got = stc::Sha256::hex(h.digest());
    std::string want = t.sha256;
    for (char& c : want) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (got != want) {
      refuse(t.host, t.id, t.total, "corrupt transfer: the SHA-256 of the " + std::to_string(t.bytes.size()) +
                                        " received bytes does not match the sender's (nothing was loaded)");
      return;
    }
    log("transfer " + std::to_string(t.id) + " complete (" + describe(t) + "), SHA-256 verified; offering it to the runtime");
    reply(t.host, t.id, Reply::ACK, t.total, false, "");  // the sender now waits for the verdict
    DownloadResult r = download(std::move(t.bytes), "lcm:" + t.host + "/" + t.name);
    if (r.accepted) {
      ++counters.accepted;
      log("accepted (host " + t.host + ", transfer " + std::to_string(t.id) + "): " + r.text);
      verdicts[t.host] = {t.id, t.total, true, r.text};
      reply(t.host, t.id, Reply::RESULT, t.total, true, r.text);
    } else {
      refuse(t.host, t.id, t.total, r.text);
    }
  }

  void expire(std::int64_t now) {
    if (!cur || now - cur->last_ns <= opt.idle_timeout_ns) return;
    ++counters.incomplete;
    const Transfer t = std::move(*cur);
    cur.reset();
    refuse(t.host, t.id, static_cast<std::int32_t>(t.bytes.size()),
           "incomplete transfer: received " + std::to_string(t.bytes.size()) + " of " + std::to_string(t.total) +
               " bytes, then nothing for " + std::to_string(opt.idle_timeout_ns / 1000000) + " ms (nothing was loaded)");
  }

  void run() {
    sigset_t all;  // signals belong to the front end's loop
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, nullptr);
    pollfd pfd{lcm->getFileno(), POLLIN, 0};
    while (running.load(std::memory_order_relaxed)) {
      if (::poll(&pfd, 1, 50) > 0 && (pfd.revents & POLLIN)) lcm->handleTimeout(0);
      expire(mono_ns());
    }
  }
};

DownloadService::DownloadService(DownloadOptions options, DownloadFunction download)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(download))) {}
DownloadService::~DownloadService() { stop(); }

void DownloadService::start() {
  Impl& i = *impl_;
  if (i.started) return;
  i.started = true;
  i.running = true;
  i.thread = std::thread([&i] { i.run(); });
}

void DownloadService::stop() {
  Impl& i = *impl_;
  if (!i.started) return;
  i.started = false;
  i.running = false;
  if (i.thread.joinable()) i.thread.join();
}

const DownloadCounters& DownloadService::counters() const noexcept { return impl_->counters; }
const std::string& DownloadService::url() const noexcept { return impl_->opt.url; }

}  // namespace deltaplc::runtime::lcm_bridge
