#include "summary.hpp"

#include <cstdio>

namespace deltaplc::runtime::cli {

std::string json_string(const std::string& s) {
  std::string r = "\"";
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': r += "\\\""; break;
      case '\\': r += "\\\\"; break;
      case '\n': r += "\\n"; break;
      case '\r': r += "\\r"; break;
      case '\t': r += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          r += buf;
        } else {
          r += ch;
        }
    }
  }
  return r + "\"";
}

namespace {

const char* b(bool v) { return v ? "true" : "false"; }

std::string stats_json(const LatencyHistogram& h) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "{\"count\": %llu, \"min\": %lld, \"median\": %lld, \"p99\": %lld, \"max\": %lld, \"mean\": %.1f}",
                static_cast<unsigned long long>(h.count()), static_cast<long long>(h.min()),
                static_cast<long long>(h.percentile(50)), static_cast<long long>(h.percentile(99)),
                static_cast<long long>(h.max()), h.mean());
  return buf;
}



}  // namespace

std::string controlled_stop_text(const RunInfo& info) {
  if (info.shutdown.skipped_for_fault) return "skipped (fault)";
  if (!info.shutdown.controlled_stop_done) return "timeout";
  return info.stop_problem.empty() ? "done" : "failed";
}

void write_summary_json(std::ostream& os, const Runtime& rt, const RunInfo& info) {
  const bool realtime = rt.options().clock == Clock::Realtime;
  os << "{\n";
  os << "  \"application\": " << json_string(info.application) << ",\n";
  os << "  \"clock\": \"" << (realtime ? "realtime" : "simulated") << "\",\n";
  os << "  \"paced\": " << b(info.paced) << ",\n";
  os << "  \"run_for_ns\": " << info.run_for_ns << ",\n";
  os << "  \"task_clock_ns\": " << rt.now_ns() << ",\n";
  os << "  \"wall_time_ns\": " << info.wall_ns << ",\n";
  os << "  \"stop_reason\": " << json_string(info.stop_reason) << ",\n";
  if (realtime) {
    const RealtimeStatus& st = rt.realtime_status();
    os << "  \"realtime\": {\"memory_locked\": " << b(st.memory_locked) << ", \"sched_fifo\": " << b(st.sched_fifo)
       << ", \"timer_slack\": " << b(st.timer_slack) << ", \"pinned\": " << b(st.pinned)
       << ", \"cpu_dma_latency_0\": " << b(st.cpu_dma_latency)
       << ", \"plant_gaps_clamped\": " << st.plant_gaps_clamped
       << ", \"degraded\": " << b(st.degraded()) << ", \"warnings\": [";
    for (std::size_t i = 0; i < st.warnings.size(); ++i) os << (i ? ", " : "") << json_string(st.warnings[i]);
    os << "]},\n";
  } else {
    os << "  \"realtime\": null,\n";
  }
  if (const auto f = rt.fault()) {
    os << "  \"fault\": {\"cause\": " << json_string(to_string(f->cause)) << ", \"task\": " << json_string(f->task_name)
       << ", \"cycle\": " << f->cycle << ", \"release_ns\": " << f->release_ns << ", \"exec_ns\": " << f->exec_ns
       << ", \"limit_ns\": " << f->limit_ns << ", \"message\": " << json_string(describe(*f)) << "},\n";
  } else {
    os << "  \"fault\": null,\n";
  }
  os << "  \"safe_output_writes\": " << rt.safe_output_writes() << ",\n";
  os << "  \"shutdown\": {\"controlled_stop\": " << json_string(controlled_stop_text(info))
     << ", \"controlled_stop_problem\": " << (info.stop_problem.empty() ? "null" : json_string(info.stop_problem))
     << ", \"controlled_stop_ns\": " << info.shutdown.controlled_stop_ns
     << ", \"outputs_safe\": " << b(info.shutdown.outputs_safe)
     << ", \"drives_disabled\": " << (info.has_drives ? b(info.shutdown.drives_disabled) : "null") << "},\n";
  os << "  \"application_summary\": " << (info.application_json.empty() ? "null" : info.application_json) << ",\n";
  if (!info.retain_json.empty()) os << "  \"retain\": " << info.retain_json << ",\n";
  os << "  \"tasks\": [\n";
  for (std::size_t i = 0; i < rt.task_count(); ++i) {
    const TaskSpec& t = rt.task(i);
    const TaskStatistics s = rt.statistics(i);
    const Watchdog w = rt.watchdog(i);
    os << "    {\"name\": " << json_string(t.name) << ", \"interval_ns\": " << t.interval_ns
       << ", \"period_ns\": " << rt.period_ns(i) << ", \"priority\": " << t.priority
       << ", \"scheduled\": " << b(rt.scheduled(i)) << ", \"io_task\": " << b(rt.io_task() == i)
       << ", \"cycles\": " << s.cycles << ", \"overruns\": " << s.overruns
       << ", \"skipped_releases\": " << s.skipped_releases << ", \"idle_cycles\": " << s.idle_cycles
       << ", \"program_faults\": " << s.program_faults << ", \"first_program_fault\": ";
    if (s.first_program_fault == iec::Fault::None) {
      os << "null";
    } else {
      os << "{\"kind\": " << json_string(iec::to_string(s.first_program_fault))
         << ", \"file\": " << json_string(s.first_fault_file ? s.first_fault_file : "") << ", \"line\": " << s.first_fault_line
         << "}";
    }
    os << ", \"watchdog\": {\"enabled\": " << b(w.enabled) << ", \"limit_ns\": " << w.limit_ns
       << ", \"overrun_limit\": " << w.overrun_limit << "}";
    os << ",\n     \"exec_ns\": " << stats_json(s.exec) << ",\n     \"jitter_ns\": " << stats_json(s.jitter) << "}"
       << (i + 1 < rt.task_count() ? "," : "") << "\n";
  }
  os << "  ],\n";
  os << "  \"watched\": {";
  for (std::size_t i = 0; i < info.watched.size(); ++i)
    os << (i ? ", " : "") << json_string(info.watched[i].first) << ": " << json_string(info.watched[i].second);
  os << "}\n}\n";
}

void write_summary_text(std::ostream& os, const Runtime& rt, const RunInfo& info) {
  const bool realtime = rt.options().clock == Clock::Realtime;
  os << "deltaplc-runtime: " << info.application << ", " << (realtime ? "real-time" : "simulated") << " clock"
     << (info.paced ? " (paced)" : "") << ", ran " << format_duration(rt.now_ns()) << " of task time in "
     << format_duration(info.wall_ns) << " wall time; stopped by " << info.stop_reason << "\n";
  if (realtime) {
    const RealtimeStatus& st = rt.realtime_status();
    os << "  real-time: SCHED_FIFO " << (st.sched_fifo ? "yes" : "NO") << ", memory locked "
       << (st.memory_locked ? "yes" : "NO") << ", timer slack 1 ns " << (st.timer_slack ? "yes" : "NO")
       << ", cpu_dma_latency 0 " << (st.cpu_dma_latency ? "yes" : "no")
       << (st.degraded() ? "  [DEGRADED]" : "") << "\n";
  }
  if (const auto f = rt.fault()) os << "  FAULT: " << describe(*f) << "\n";
  os << "  shutdown: controlled stop " << controlled_stop_text(info)
     << (info.stop_problem.empty() ? "" : " (" + info.stop_problem + ")") << " ("
     << format_duration(info.shutdown.controlled_stop_ns) << "), outputs safe "
     << (info.shutdown.outputs_safe ? "yes" : "no")
     << (info.has_drives ? (info.shutdown.drives_disabled ? ", drives disabled yes" : ", drives disabled no") : ", no drives")
     << "\n";
  char line[512];
  std::snprintf(line, sizeof line, "  %-12s %10s %9s %9s %9s  %-37s  %s\n", "task", "cycles", "overruns", "skipped",
                "faults", "exec min/median/p99/max", "jitter min/median/p99/max");
  os << line;
  auto four = [](const LatencyHistogram& h) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.1f/%.1f/%.1f/%.1f us", h.min() / 1e3, h.percentile(50) / 1e3,
                  h.percentile(99) / 1e3, h.max() / 1e3);
    return std::string(buf);
  };
  for (std::size_t i = 0; i < rt.task_count(); ++i) {
    const TaskStatistics s = rt.statistics(i);
    std::snprintf(line, sizeof line, "  %-12s %10llu %9llu %9llu %9llu  %-37s  %s\n", rt.task(i).name.c_str(),
                  static_cast<unsigned long long>(s.cycles), static_cast<unsigned long long>(s.overruns),
                  static_cast<unsigned long long>(s.skipped_releases), static_cast<unsigned long long>(s.program_faults),
                  four(s.exec).c_str(), four(s.jitter).c_str());
    os << line;
  }
  for (const auto& w : info.watched) os << "  " << w.first << " = " << w.second << "\n";
  os << info.application_text;
}

}  // namespace deltaplc::runtime::cli
