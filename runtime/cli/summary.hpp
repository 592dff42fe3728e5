// deltaplc-runtime front end: the end-of-run summary, as a table or as JSON.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "deltaplc/runtime/runtime.hpp"

namespace deltaplc::runtime::cli {

struct RunInfo {
  std::string application;
  bool has_drives = true;        // false: the shutdown report has no drives to call disabled
  bool paced = false;
  std::int64_t run_for_ns = 0;  // 0: until a signal
  std::int64_t wall_ns = 0;
  std::string stop_reason;      // "run-for", "SIGINT", "SIGTERM", "SIGHUP", "output error", ...
  ShutdownReport shutdown;
  std::string stop_problem;     // the application's controlled_stop_problem(): "" = none
  std::vector<std::pair<std::string, std::string>> watched;  // final values
  std::string application_json;  // the hosted application's own summary (a JSON value), "" = none
  std::string application_text;  // the same as indented text lines, "" = none
  std::string retain_json;       // --retain-file: the saves' figures (a JSON object), "" = none
};

void write_summary_text(std::ostream& os, const Runtime& rt, const RunInfo& info);
void write_summary_json(std::ostream& os, const Runtime& rt, const RunInfo& info);
std::string json_string(const std::string& s);
// "done", "skipped (fault)", "timeout" or "failed" (the application says it was no controlled stop).
std::string controlled_stop_text(const RunInfo& info);

}  // namespace deltaplc::runtime::cli
