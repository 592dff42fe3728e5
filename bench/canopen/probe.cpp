// deltaplc-canopen-probe: runs inside the VM of bench_canopen_bus. The master configures the drive
// simulator's nodes, then drives the bus for N cycles of 1 ms on the real-time clock (SCHED_FIFO,
// absolute clock_nanosleep, as the runtime's I/O task): RPDOs + SYNC from the task (--mode task) or
// RPDOs from the task and SYNC by CAN_BCM (--mode bcm). A second socket captures every frame with
// the kernel's receive timestamps: SYNC period jitter |Δt − 1 ms|, SYNC → last synchronous TPDO of
// the three drives, bus load in bits. --cyclictest N also runs cyclictest in the same kernel.
// Prints one JSON object.
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "deltaplc/canopen/master.hpp"
#include "deltaplc/canopen/socketcan.hpp"

using namespace deltaplc::canopen;

namespace {

std::int64_t mono_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

struct Stats { double p50 = 0, p99 = 0, max = 0; std::size_t n = 0; };
Stats stats_us(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto q = [&](double p) { return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))]; };
  s.p50 = q(0.5);
  s.p99 = q(0.99);
  s.max = v.back();
  s.n = v.size();
  return s;
}
std::string json(const Stats& s) {
  char b[160];
  std::snprintf(b, sizeof b, "{\"p50_us\": %.1f, \"p99_us\": %.1f, \"max_us\": %.1f, \"samples\": %zu}", s.p50, s.p99, s.max, s.n);
  return b;
}

std::string run_bus(SocketCanTransport& bus, SocketCanTransport& cap, Master& m, std::int64_t& now, bool bcm, int cycles,
                    std::size_t sync_tpdos) {
  sched_param sp{};
  sp.sched_priority = 80;
  const bool fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
  const std::int64_t period = 1'000'000;
  m.set_sync_from_task(!bcm);
  if (bcm) bus.start_bcm_sync(period);
  std::vector<std::pair<std::int64_t, std::uint32_t>> frames;  // kernel timestamp, id
  std::vector<int> dlcs;
  frames.reserve(static_cast<std::size_t>(cycles) * 16);
  std::int64_t next = mono_ns() + period;
  std::uint64_t overruns = 0;
  for (int k = 0; k < cycles; ++k) {
    timespec ts{static_cast<time_t>(next / 1'000'000'000), static_cast<long>(next % 1'000'000'000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    now += period;
    m.poll(now);
    m.send_cycle(now);
    CanFrame f;
    while (cap.receive(f)) { frames.emplace_back(f.t_ns, f.id); dlcs.push_back(f.dlc); }
    next += period;
    const std::int64_t t = mono_ns();
    if (t > next) { ++overruns; next += ((t - next) / period + 1) * period; }
  }
  if (bcm) bus.stop_bcm_sync();
  CanFrame f;
  for (int i = 0; i < 50 && cap.wait(2'000'000); ++i)
    while (cap.receive(f)) { frames.emplace_back(f.t_ns, f.id); dlcs.push_back(f.dlc); }
  std::vector<std::size_t> syncs;
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].second == kCobSync) syncs.push_back(i);
  std::vector<double> jitter, latency;
  std::size_t unanswered = 0;
  double bits = 0;
  for (std::size_t k = 0; k + 1 < syncs.size(); ++k) {
    jitter.push_back(std::abs(static_cast<double>(frames[syncs[k + 1]].first - frames[syncs[k]].first - period)) * 1e-3);
    std::int64_t last = -1;
    int seen = 0;
    for (std::size_t i = syncs[k] + 1; i < syncs[k + 1]; ++i) {
      const std::uint32_t id = frames[i].second;
      if ((id >= 0x181 && id <= 0x183) || (sync_tpdos > 1 && id >= 0x281 && id <= 0x283)) { ++seen; last = frames[i].first; }
    }
    if (seen == static_cast<int>(3 * sync_tpdos)) latency.push_back(static_cast<double>(last - frames[syncs[k]].first) * 1e-3);
    else ++unanswered;
    for (std::size_t i = syncs[k]; i < syncs[k + 1]; ++i) bits += 47 + 8 * dlcs[i];
  }
  const double cyc = syncs.size() > 1 ? static_cast<double>(syncs.size() - 1) : 1.0;
  char b[512];
  std::snprintf(b, sizeof b,
                "{\"mode\": \"%s\", \"cycles\": %d, \"sched_fifo\": %s, \"task_overruns\": %llu, \"syncs\": %zu, "
                "\"unanswered_syncs\": %zu, \"bus_load_percent_1mbit\": %.1f, \"bits_per_sync\": %.0f, ",
                bcm ? "bcm" : "task", cycles, fifo ? "true" : "false", static_cast<unsigned long long>(overruns), syncs.size(),
                unanswered, 100.0 * bits / (cyc * 1000.0), bits / cyc);
  return std::string(b) + "\"sync_jitter\": " + json(stats_us(jitter)) + ", \"sync_to_last_tpdo\": " + json(stats_us(latency)) + "}";
}

std::string run_cyclictest(int loops) {
  const std::string cmd = "cyclictest -m -p 80 -i 1000 -l " + std::to_string(loops) + " -q -h 20000 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "{\"error\": \"cyclictest\"}";
  std::vector<double> samples;
  double max = 0;
  char line[256];
  while (std::fgets(line, sizeof line, p)) {
    long us = 0, count = 0;
    if (line[0] != '#' && std::sscanf(line, "%ld %ld", &us, &count) == 2)
      for (long i = 0; i < count; ++i) samples.push_back(static_cast<double>(us));
    if (std::strncmp(line, "# Max Latencies:", 16) == 0) max = std::atof(line + 16);
  }
  pclose(p);
  Stats s = stats_us(samples);
  if (max > s.max) s.max = max;  // beyond the histogram
  return json(s);
}

}  // namespace

int main(int argc, char** argv) {
  std::string iface = "vcan0", mode = "task", mapping = "compact";
  int cycles = 10000, ct = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--can") iface = v;
    else if (a == "--mode") mode = v;
    else if (a == "--cycles") cycles = std::atoi(v.c_str());
    else if (a == "--cyclictest") ct = std::atoi(v.c_str());
    else if (a == "--mapping") mapping = v;
  }
  if (mapping != "compact" && mapping != "full") {
    std::fprintf(stderr, "--mapping must be compact or full, not '%s'\n", mapping.c_str());
    return 2;
  }
  mlockall(MCL_CURRENT | MCL_FUTURE);
  try {
    if (ct > 0) std::printf("{\"cyclictest\": %s}\n", run_cyclictest(ct).c_str());
    else {
      // One start-up, then every mode asked for (task, bcm or both) against the same drives.
      SocketCanTransport bus(iface), cap(iface);
      MasterConfig cfg;
      cfg.heartbeat_timeout_ns = 2'000'000'000;  // the VM stalls; this measures timing, not faults
      cfg.tpdo_missing_limit = 1 << 30;
      cfg.derive_velocity = mapping == "compact";
      Master m(bus, cfg);
      std::int64_t now = 0;
      if (!m.run_startup(now, 20'000'000'000)) {
        std::string why;
        for (std::size_t i = 0; i < m.node_count(); ++i) why += std::string(" node ") + std::to_string(m.node(i).id) + ": " + to_string(m.node(i).phase) + " " + m.node(i).startup_error;
        std::printf("{\"error\": \"start-up failed:%s\"}\n", why.c_str());
        return 1;
      }
      std::size_t sync_tpdos = 0;
      for (const PdoConfig& p : m.config().tpdos) sync_tpdos += p.synchronous();
      for (const char* md : {"task", "bcm"}) {
        if (mode != "both" && mode != md) continue;
        std::string r = run_bus(bus, cap, m, now, std::string(md) == "bcm", cycles, sync_tpdos);
        r.pop_back();
        std::printf("%s, \"mapping\": \"%s\"}\n", r.c_str(), mapping.c_str());
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::printf("{\"error\": \"%s\"}\n", e.what());
    return 1;
  }
  return 0;
}
