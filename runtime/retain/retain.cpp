// deltaplc-runtime: RETAIN snapshots, their file format and the double-buffered store.
#include "deltaplc/runtime/retain.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>

#include <stc/sha256.hpp>

namespace deltaplc::runtime {

namespace {

constexpr char kMagic[8] = {'D', 'P', 'L', 'C', '-', 'R', 'E', 'T'};
constexpr std::uint32_t kFormat = 1;
constexpr std::size_t kHeader = 108;

void put(std::string& s, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
}
std::uint64_t get(std::string_view s, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}

std::int64_t wall_now() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

bool write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

}  // namespace

std::uint32_t crc32(const void* data, std::size_t n, std::uint32_t crc) noexcept {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xff] ^ (crc >> 8);
  return ~crc;
}

std::string encode_retain(const RetainCopy& c) {
  std::string body;
  for (const RetainRecord& r : c.records) {
    put(body, r.name.size(), 2);
    body += r.name;
    put(body, r.iec_type.size(), 2);
    body += r.iec_type;
    put(body, static_cast<std::uint8_t>(r.code), 1);
    put(body, r.bytes.size(), 4);
    body += r.bytes;
  }
  std::string s(kMagic, 8);
  put(s, kFormat, 4);
  put(s, c.records.size(), 4);
  put(s, c.sequence, 8);
  put(s, static_cast<std::uint64_t>(c.task_ns), 8);
  put(s, static_cast<std::uint64_t>(c.wall_ns), 8);
  std::string hash = c.program_hash.substr(0, 64);
  hash.resize(64, ' ');
  s += hash;
  put(s, body.size(), 4);
  s += body;
  put(s, crc32(s.data(), s.size()), 4);
  return s;
}

bool decode_retain(std::string_view d, RetainCopy& out, std::string& why) {
  if (d.size() < kHeader + 4) {
    why = d.empty() ? "empty" : "too short (" + std::to_string(d.size()) + " bytes)";
    return false;
  }
  if (std::memcmp(d.data(), kMagic, 8) != 0) {
    why = "bad magic";
    return false;
  }
  const std::size_t body = get(d, 104, 4);
  if (d.size() != kHeader + body + 4) {
    why = "length " + std::to_string(d.size()) + " does not match the header (" + std::to_string(kHeader + body + 4) + ")";
    return false;
  }
  if (crc32(d.data(), d.size() - 4) != get(d, d.size() - 4, 4)) {
    why = "CRC mismatch";
    return false;
  }
  if (get(d, 8, 4) != kFormat) {
    why = "format " + std::to_string(get(d, 8, 4));
    return false;
  }
  RetainCopy c;
  const std::size_t count = get(d, 12, 4);
  c.sequence = get(d, 16, 8);
  c.task_ns = static_cast<std::int64_t>(get(d, 24, 8));
  c.wall_ns = static_cast<std::int64_t>(get(d, 32, 8));
  c.program_hash = std::string(d.substr(40, 64));
  while (!c.program_hash.empty() && c.program_hash.back() == ' ') c.program_hash.pop_back();
  std::size_t at = kHeader;
  const std::size_t end = kHeader + body;
  for (std::size_t i = 0; i < count; ++i) {
    RetainRecord r;
    auto need = [&](std::size_t n) { return at + n <= end; };
    if (!need(2)) break;
    std::size_t n = get(d, at, 2);
    at += 2;
    if (!need(n + 2)) break;
    r.name = std::string(d.substr(at, n));
    at += n;
    n = get(d, at, 2);
    at += 2;
    if (!need(n + 5)) break;
    r.iec_type = std::string(d.substr(at, n));
    at += n;
    r.code = static_cast<iec::TypeCode>(get(d, at, 1));
    n = get(d, at + 1, 4);
    at += 5;
    if (!need(n)) break;
    r.bytes = std::string(d.substr(at, n));
    at += n;
    c.records.push_back(std::move(r));
  }
  if (c.records.size() != count || at != end) {
    why = "malformed records";
    return false;
  }
  out = std::move(c);
  return true;
}

RetainStore::RetainStore(std::string path) : path_(std::move(path)) {}

RetainStore::Loaded RetainStore::load() {
  Loaded l;
  int best = -1;
  for (int slot = 0; slot < 2; ++slot) {
    const std::string file = path_ + (slot ? ".b" : ".a");
    std::ifstream in(file, std::ios::binary);
    if (!in) continue;
    std::ostringstream ss;
    ss << in.rdbuf();
    RetainCopy c;
    std::string why;
    if (!decode_retain(ss.str(), c, why)) {
      l.notes.push_back(file + ": " + why + " (ignored)");
      continue;
    }
    if (!l.copy || c.sequence > l.copy->sequence) {
      l.copy = std::move(c);
      l.file = file;
      best = slot;
    }
  }
  sequence_ = l.copy ? l.copy->sequence : 0;
  next_slot_ = best == 0 ? 1 : 0;  // never overwrite the newest valid copy
  return l;
}

bool RetainStore::save(RetainCopy& c, std::string& error, std::int64_t split_delay_ns) {
  c.sequence = sequence_ + 1;
  const std::string data = encode_retain(c);
  const std::string file = path_ + (next_slot_ ? ".b" : ".a");
  // The slot's previous copy has the same size as long as the program is the same: overwrite it in
  // place and fdatasync (no size change, so no metadata to journal). Otherwise truncate and fsync.
  // Either way a write cut short leaves this slot invalid (CRC) and the other one intact.
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    error = file + ": " + std::strerror(errno);
    return false;
  }
  struct stat st {};
  const bool same_size = ::fstat(fd, &st) == 0 && static_cast<std::size_t>(st.st_size) == data.size();
  bool ok = same_size || ::ftruncate(fd, 0) == 0;
  if (split_delay_ns > 0) {
    const std::size_t half = data.size() / 2;
    ok = ok && write_all(fd, data.data(), half);
    std::this_thread::sleep_for(std::chrono::nanoseconds(split_delay_ns));
    ok = ok && write_all(fd, data.data() + half, data.size() - half);
  } else {
    ok = ok && write_all(fd, data.data(), data.size());
  }
  ok = ok && (same_size ? ::fdatasync(fd) : ::fsync(fd)) == 0;
  const int err = errno;
  ok = ::close(fd) == 0 && ok;
  if (!ok) {
    error = file + ": " + std::strerror(err);
    return false;
  }
  if (!dir_synced_) {  // the directory entries of new files must be durable too
    std::string dir = path_.substr(0, path_.rfind('/') == std::string::npos ? 0 : path_.rfind('/'));
    if (dir.empty()) dir = path_.rfind('/') == 0 ? "/" : ".";
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
      ::fsync(dfd);
      ::close(dfd);
    }
    dir_synced_ = true;
  }
  sequence_ = c.sequence;
  next_slot_ ^= 1;
  return true;
}

std::string layout_hash(const VariableTable& table) {
  stc::Sha256 h;
  for (const Variable& v : table)
    if (v.retain) {
      h.update(v.name);
      h.update(":");
      h.update(v.iec_type);
      h.update("\n");
    }
  return stc::Sha256::hex(h.digest());
}

RestoreResult restore_retain(const RetainCopy& c, const VariableTable& table) {
  RestoreResult r;
  std::vector<bool> used(c.records.size(), false);
  for (const Variable& v : table) {
    if (!v.retain) continue;
    bool found = false;
    for (std::size_t i = 0; i < c.records.size(); ++i) {
      const RetainRecord& rec = c.records[i];
      if (used[i] || normalise_name(rec.name) != normalise_name(v.name)) continue;
      if (rec.code == v.code && rec.iec_type == v.iec_type && rec.bytes.size() == v.size()) {
        std::memcpy(v.addr, rec.bytes.data(), rec.bytes.size());
        if (is_string(v.code)) v.store(v.load());  // a length beyond the capacity (a forged copy) is cut
        used[i] = true;
        found = true;
      }
      break;
    }
    if (found) ++r.restored;
    else ++r.missing;
  }
  for (bool u : used)
    if (!u) ++r.dropped;
  return r;
}

RetainCopy capture_retain(const VariableTable& table, std::string program_hash, std::int64_t task_ns) {
  RetainCopy c;
  c.program_hash = std::move(program_hash);
  c.task_ns = task_ns;
  c.wall_ns = wall_now();
  for (const Variable& v : table)
    if (v.retain) c.records.push_back({v.name, v.iec_type, v.code, std::string(static_cast<const char*>(v.addr), v.size())});
  return c;
}

RetainSaver::RetainSaver(RetainStore& store, const VariableTable& table, std::size_t io_task, std::string hash,
                         std::int64_t period_ns, std::int64_t split_delay_ns, bool trace)
    : store_(store),
      io_task_(io_task),
      hash_(std::move(hash)),
      period_ns_(period_ns),
      split_delay_ns_(split_delay_ns),
      trace_(trace) {
  std::size_t bytes = 0;
  for (const Variable& v : table)
    if (v.retain) {
      vars_.push_back(&v);
      bytes += v.size();
    }
  buffer_.resize(bytes);
}

RetainSaver::~RetainSaver() {
  stop_ = true;
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RetainSaver::start() {
  thread_ = std::thread([this] {
    sigset_t all;  // signals belong to the front end's loop (it takes SIGINT/SIGTERM synchronously)
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, nullptr);
    // The lowest real-time priority, below every PLC task (they run at 80 and one less per IEC
    // priority): on a loaded machine an ordinary thread can wake hundreds of ms after its slot (the
    // power-cut campaign saw 236 ms), which ages the copy as much as a slow save would. Refused
    // (no privilege): an ordinary thread, said in the status.
    sched_param sp{};
    sp.sched_priority = 1;
    realtime_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
    loop();
  });
}

void RetainSaver::cycle_finished(const CycleInfo& info) {
  if (info.task != io_task_ || state_.load(std::memory_order_acquire) != 1) return;
  unsigned char* p = buffer_.data();
  for (const Variable* v : vars_) {
    std::memcpy(p, v->addr, v->size());
    p += v->size();
  }
  snap_task_ns_ = info.release_ns;
  snap_wall_ns_ = wall_now();
  state_.store(2, std::memory_order_release);
}

void RetainSaver::loop() {
  using clock = std::chrono::steady_clock;
  const auto epoch = clock::now();
  std::int64_t slot = 0;  // the slot whose snapshot is taken now
  while (!stop_) {
    const auto slot_time = epoch + std::chrono::nanoseconds(slot * period_ns_);
    const auto t0 = clock::now();
    const std::int64_t late_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t0 - slot_time).count();
    if (trace_)
      std::fprintf(stderr, "deltaplc-runtime: retain: save begin slot=%lld wall_ns=%lld late_us=%lld\n",
                   static_cast<long long>(slot), static_cast<long long>(wall_now()), static_cast<long long>(late_ns / 1000));
    state_.store(1, std::memory_order_release);
    // The snapshot comes with the next I/O-task cycle end; poll for it (the task never waits).
    while (!stop_ && state_.load(std::memory_order_acquire) != 2) std::this_thread::sleep_for(std::chrono::microseconds(200));
    if (stop_) break;
    RetainCopy c;
    c.program_hash = hash_;
    c.task_ns = snap_task_ns_;
    c.wall_ns = snap_wall_ns_;
    const unsigned char* p = buffer_.data();
    for (const Variable* v : vars_) {
      c.records.push_back({v->name, v->iec_type, v->code, std::string(reinterpret_cast<const char*>(p), v->size())});
      p += v->size();
    }
    state_.store(0, std::memory_order_release);
    std::string err;
    const bool ok = store_.save(c, err, split_delay_ns_);
    const std::int64_t took = std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now() - t0).count();
    // The next slot of the grid after this one; a slot that passed during the save is overdue.
    const std::int64_t elapsed = std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now() - epoch).count();
    const std::int64_t next_slot = std::max(slot + 1, elapsed / period_ns_);
    const bool overdue = elapsed >= (slot + 1) * period_ns_;
    {
      std::lock_guard<std::mutex> l(err_m_);
      if (ok) durations_.record(took);
      else last_error_ = err;
      if (late_ns > period_ns_ / 10) ++late_;  // more than the snapshot's own wait can explain
      lateness_max_ = std::max(lateness_max_, late_ns);
    }
    if (ok) ++saves_;
    else ++failures_;
    if (trace_)
      std::fprintf(stderr, "deltaplc-runtime: retain: save sequence=%llu slot=%lld late_us=%lld duration_us=%lld%s\n",
                   static_cast<unsigned long long>(ok ? c.sequence : 0), static_cast<long long>(slot),
                   static_cast<long long>(late_ns / 1000), static_cast<long long>(took / 1000), ok ? "" : " failed");
    slot = next_slot;
    if (overdue) continue;
    std::unique_lock<std::mutex> l(m_);
    cv_.wait_until(l, epoch + std::chrono::nanoseconds(slot * period_ns_), [this] { return stop_.load(); });
  }
  state_.store(0);
}

RetainTiming RetainSaver::timing() const {
  std::lock_guard<std::mutex> l(err_m_);
  RetainTiming t;
  t.saves = durations_.count();
  t.save_max_ns = durations_.max();
  t.save_p99_ns = durations_.percentile(99.0);
  t.save_p50_ns = durations_.percentile(50.0);
  t.late_snapshots = late_;
  t.lateness_max_ns = lateness_max_;
  t.realtime_thread = realtime_.load();
  return t;
}

bool RetainSaver::stop_and_save_final(std::int64_t task_ns, std::string& error) {
  stop_ = true;
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::vector<Variable> none;
  RetainCopy c;
  c.program_hash = hash_;
  c.task_ns = task_ns;
  c.wall_ns = wall_now();
  for (const Variable* v : vars_)
    c.records.push_back({v->name, v->iec_type, v->code, std::string(static_cast<const char*>(v->addr), v->size())});
  if (!store_.save(c, error)) {
    ++failures_;
    return false;
  }
  ++saves_;
  return true;
}

std::string RetainSaver::last_error() const {
  std::lock_guard<std::mutex> l(err_m_);
  return last_error_;
}

}  // namespace deltaplc::runtime
