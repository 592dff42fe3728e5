// deltaplc-reliability: the campaign of issue 14 in one run — the PLCopen property test of the group
// blocks, the soak (clean, random targets, time-optimal strokes) and the fault campaign (seeded
// random schedule during a soak) — then the table of scenarios × outcomes on stdout and in
// OUT/report.md, OUT/results.json. Exit status 0 when every invariant held, 1 otherwise.
//
//   deltaplc-reliability [--soak 3600s] [--faults 3600s] [--seed N] [--property-seeds N] [--out DIR]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "campaign.hpp"
#include "plcopen_blocks.hpp"

using namespace deltaplc::reliability;

namespace {

struct Row {
  std::string scenario, runs, safe, reason, recovered, invariants, verdict;
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string table(const std::vector<Row>& rows) {
  const char* head[] = {"scenario", "runs", "safe state (worst / bound)", "reason reported", "recovered", "invariants", "verdict"};
  std::ostringstream s;
  s << "| " << head[0];
  for (int i = 1; i < 7; ++i) s << " | " << head[i];
  s << " |\n|";
  for (int i = 0; i < 7; ++i) s << "---|";
  s << "\n";
  for (const Row& r : rows)
    s << "| " << r.scenario << " | " << r.runs << " | " << r.safe << " | " << r.reason << " | " << r.recovered << " | "
      << r.invariants << " | " << r.verdict << " |\n";
  return s.str();
}

std::string json_escape(const std::string& v) {
  std::string o;
  for (char c : v) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

void usage() {
  std::cerr << "usage: deltaplc-reliability [--soak DUR] [--faults DUR] [--seed N] [--property-seeds N] [--out DIR]\n"
               "  DUR simulated time (\"3600s\", \"1h\", \"90s\"); defaults: --soak 3600s --faults 3600s --seed 14\n"
               "  --property-seeds 500 --out build/reliability\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t soak_ns = 3600 * kS, faults_ns = 3600 * kS;
  std::uint32_t seed = 14;
  int property_seeds = 500;
  std::string out = "build/reliability";
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--soak") soak_ns = deltaplc::runtime::parse_duration(next());
      else if (a == "--faults") faults_ns = deltaplc::runtime::parse_duration(next());
      else if (a == "--seed") seed = static_cast<std::uint32_t>(std::stoul(next()));
      else if (a == "--property-seeds") property_seeds = std::stoi(next());
      else if (a == "--out") out = next();
      else if (a == "--help" || a == "-h") return usage(), 0;
      else throw std::invalid_argument("unknown option " + a);
    }
    if (soak_ns < 0 || faults_ns < 0 || property_seeds < 0) throw std::invalid_argument("durations and counts must be >= 0");
  } catch (const std::exception& e) {
    std::cerr << "deltaplc-reliability: error: " << e.what() << "\n";
    usage();
    return 2;
  }

  std::vector<Row> rows;
  std::vector<std::string> gap_lines;  // designed behaviour that is still a safety gap (not failures)
  std::ostringstream js;
  bool all_ok = true;
  js << "{\n  \"seed\": " << seed << ",\n";

  // 1. PLCopen blocks, property test (the config PRG_Motion installs, read from a running PLC)
  {
    deltaplc_plc::ST_GroupConfig config;
    {
      Harness h;
      h.run(2 * kMs);
      config = deltaplc_plc::G_Config;
    }
    BlockPropertyResult t;
    std::string first;
    for (int k = 0; k < property_seeds; ++k) {
      const BlockPropertyResult r = run_block_properties(seed * 1000u + static_cast<std::uint32_t>(k), 4000, config);
      t.steps += r.steps, t.checks += r.checks, t.edges += r.edges, t.accepted += r.accepted, t.refused += r.refused;
      t.done += r.done, t.failed += r.failed, t.aborted += r.aborted, t.violations += r.violations;
      if (first.empty()) first = r.first_violation;
    }
    const bool ok = t.violations == 0 && (property_seeds == 0 || (t.done > 0 && t.aborted > 0 && t.failed > 0));
    all_ok &= ok;
    rows.push_back({"PLCopen blocks: random Execute/abort/reset (oracle)",
                    std::to_string(property_seeds) + " seeds × 4000 cycles",
                    "n/a",
                    std::to_string(t.refused) + " refusals, each with its ErrorID",
                    "n/a",
                    std::to_string(t.checks) + " outputs predicted; " + std::to_string(t.accepted) + " started, " +
                        std::to_string(t.done) + " done, " + std::to_string(t.failed) + " error, " + std::to_string(t.aborted) +
                        " aborted; " + std::to_string(t.violations) + " violations",
                    ok ? "PASS" : "FAIL: " + first});
    js << "  \"plcopen_blocks\": {\"seeds\": " << property_seeds << ", \"checks\": " << t.checks << ", \"violations\": "
       << t.violations << ", \"accepted\": " << t.accepted << ", \"refused\": " << t.refused << ", \"done\": " << t.done
       << ", \"error\": " << t.failed << ", \"aborted\": " << t.aborted << "},\n";
  }

  // 2. the soak
  CampaignOptions so;
  so.seed = seed;
  so.duration_ns = soak_ns;
  so.warmup_ns = std::min<std::int64_t>(120 * kS, soak_ns / 4);
  const CampaignResult s = run_campaign(so);
  // cycles per second of CPU time (the machine is shared: wall time is reported beside it)
  const double cps = s.cpu_s > 0 ? static_cast<double>(s.motion_cycles) / s.cpu_s : 0.0;
  const double rss_growth_mib = static_cast<double>(s.rss_end - s.rss_warm) / (1024.0 * 1024.0);
  std::vector<std::string> soak_problems = soak_ns > 0 ? s.problems : std::vector<std::string>{};
  if (soak_ns > 0 && rss_growth_mib >= 1.0) soak_problems.push_back("RSS growth " + fmt("%.2f", rss_growth_mib) + " MiB >= 1 MiB");
  if (s.nonfinite || s.nonfinite_variables || s.torque_violations || s.nonzero_torque_in_safe_state)
    soak_problems.push_back("invariant broken");
  const bool soak_ok = soak_problems.empty();
  all_ok &= soak_ok;
  if (soak_ns > 0) {
    std::ostringstream inv;
    inv << s.moves_done << " moves (" << s.strokes_timeopt << " time-optimal plans), " << s.moves_refused
        << " targets refused; overruns " << s.overruns << "; tracking max " << fmt("%.3f", s.track_max_m * 1e3) << " mm, mean "
        << fmt("%.3f", s.track_mean_m * 1e3) << " mm; torque ≤ " << s.max_permille << " ‰, motors ≤ "
        << fmt("%.2f", s.max_motor_torque) << " N·m; non-finite " << s.nonfinite << " (status, plant), "
        << s.nonfinite_variables << " in " << s.real_scans << " scans of all " << s.real_variables << " REAL/LREAL PLC variables; RSS " << fmt("%.1f", s.rss_warm / 1048576.0)
        << " → " << fmt("%.1f", s.rss_end / 1048576.0) << " MiB (" << fmt("%+.3f", rss_growth_mib) << "); PLCopen "
        << s.plcopen_violations << "/" << s.plcopen_checks;
    rows.push_back({"soak: random targets, time-optimal strokes", fmt("%.0f s simulated", s.simulated_ns / 1e9), "n/a", "n/a",
                    "n/a", inv.str(), soak_ok ? "PASS" : "FAIL: " + soak_problems.front()});
    js << "  \"soak\": {\"simulated_s\": " << s.simulated_ns / 1e9 << ", \"wall_s\": " << s.wall_s << ", \"cpu_s\": " << s.cpu_s
       << ", \"cycles_per_cpu_s\": " << cps
       << ", \"motion_cycles\": " << s.motion_cycles << ", \"moves_done\": " << s.moves_done << ", \"timeopt_plans\": "
       << s.strokes_timeopt << ", \"targets_refused\": " << s.moves_refused << ", \"overruns\": " << s.overruns
       << ", \"tracking_max_mm\": " << s.track_max_m * 1e3 << ", \"tracking_mean_mm\": " << s.track_mean_m * 1e3
       << ", \"max_torque_permille\": " << s.max_permille << ", \"max_motor_torque_nm\": " << s.max_motor_torque
       << ", \"nonfinite\": " << s.nonfinite << ", \"nonfinite_plc_variables\": " << s.nonfinite_variables
       << ", \"real_variables\": " << s.real_variables << ", \"rss_warm_bytes\": " << s.rss_warm << ", \"rss_end_bytes\": " << s.rss_end
       << ", \"rss_growth_mib\": " << rss_growth_mib << ", \"refusals\": {";
    bool first = true;
    for (const auto& [k, v] : s.refusals) js << (first ? "" : ", ") << "\"" << k << "\": " << v, first = false;
    js << "}, \"ok\": " << (soak_ok ? "true" : "false") << "},\n";
  }

  // 3. the fault campaign
  CampaignOptions fo;
  fo.seed = seed + 1;
  fo.duration_ns = faults_ns;
  fo.faults = true;
  fo.warmup_ns = std::min<std::int64_t>(120 * kS, faults_ns / 4);
  const CampaignResult f = faults_ns > 0 ? run_campaign(fo) : CampaignResult{};
  all_ok &= f.ok();
  std::map<int, std::vector<const FaultRecord*>> by_kind;
  for (const FaultRecord& r : f.faults) by_kind[static_cast<int>(r.kind)].push_back(&r);
  int kinds_seen = 0;
  for (int k = 0; k < static_cast<int>(FaultKind::kCount); ++k) {
    const auto& v = by_kind[k];
    if (v.empty()) {
      if (faults_ns > 0) rows.push_back({to_string(static_cast<FaultKind>(k)), "0", "-", "-", "-", "-", "NOT RUN"});
      continue;
    }
    ++kinds_seen;
    int safe_in = 0, reason_in = 0, recovered = 0, stopped = 0, origin = 0, cut = 0, gaps = 0;
    std::string gap;
    std::int64_t worst = 0;
    double dev = 0.0;
    std::map<std::string, int> reasons;
    std::string notes;
    for (const FaultRecord* r : v) {
      const std::int64_t lat = r->t_safe >= 0 ? r->t_safe - r->t_inject : -1;
      if (lat >= 0 && (!r->needs_safe_state || lat <= r->bound_ns)) ++safe_in;
      if (r->needs_safe_state && lat > worst) worst = lat;
      if (r->reason_ok) ++reason_in;
      if (r->t_recovered >= 0) ++recovered;
      if (r->recovery_cut_off) ++cut;
      if (!r->gap.empty()) {
        ++gaps;
        if (gap.empty()) gap = r->gap;
      }
      if (r->origin_ok) ++origin;
      ++reasons[r->reason];
      dev = std::max(dev, r->deviation_mm);
      if (!r->note.empty() && notes.find(r->note) == std::string::npos) notes += (notes.empty() ? "" : "; ") + r->note;
      stopped += r->reason.rfind("ran on", 0) != 0;
    }
    std::string rs;
    for (const auto& [k2, n] : reasons) rs += (rs.empty() ? "" : ", ") + k2 + " ×" + std::to_string(n);
    const FaultRecord& r0 = *v.front();
    const std::string safe = r0.needs_safe_state ? std::to_string(safe_in) + "/" + std::to_string(v.size()) + " (" +
                                                       fmt("%.0f", worst / 1e6) + " / " + fmt("%.0f", r0.bound_ns / 1e6) + " ms)"
                                                 : std::to_string(safe_in) + "/" + std::to_string(v.size()) + " ok (" +
                                                       std::to_string(stopped) + " stopped)";
    const int n = static_cast<int>(v.size());
    const bool ok = safe_in == n && reason_in == n && origin == n && recovered + cut == n;
    // the last fault of the run may not have had the time to recover: counted, not failed
    const std::string rec = std::to_string(recovered) + "/" + std::to_string(n - cut) + (cut ? " (+1 at the end of the run)" : "") +
                            (origin < n ? " (reference lost!)" : "");
    std::string inv = "max |true − commanded| " + fmt("%.1f", dev) + " mm";
    if (gaps) inv += "; GAP (" + std::to_string(gaps) + "/" + std::to_string(n) + "): " + gap;
    if (!notes.empty()) inv += "; " + notes;
    rows.push_back({to_string(static_cast<FaultKind>(k)), std::to_string(n), safe, rs, rec, inv,
                    ok ? (gaps ? "PASS, GAP" : "PASS") : "FAIL"});
    if (gaps) gap_lines.push_back(std::string(to_string(static_cast<FaultKind>(k))) + ": " + gap);
    all_ok &= ok;
  }
  if (faults_ns > 0) {
    std::ostringstream inv;
    inv << f.faults.size() << " faults; torque ≤ " << f.max_permille << " ‰ (limit 1500), motors ≤ " << fmt("%.2f", f.max_motor_torque)
        << " N·m (limit 54.54); non-finite " << f.nonfinite << "; torque in GroupErrorStop " << f.nonzero_torque_in_safe_state
        << "; PLCopen " << f.plcopen_violations << "/" << f.plcopen_checks << "; writes refused (queue full) " << f.writes_refused
        << "; " << f.moves_done << " moves done";
    const bool ok = f.ok() && kinds_seen == static_cast<int>(FaultKind::kCount);
    all_ok &= ok;
    rows.push_back({"fault campaign (all of the above, one run)", fmt("%.0f s simulated", f.simulated_ns / 1e9), "", "", "",
                    inv.str(), ok ? "PASS" : "FAIL" + (f.problems.empty() ? std::string(": a fault kind not run") : ": " + f.problems.front())});
    js << "  \"faults\": {\"simulated_s\": " << f.simulated_ns / 1e9 << ", \"wall_s\": " << f.wall_s << ", \"count\": "
       << f.faults.size() << ", \"max_torque_permille\": " << f.max_permille << ", \"max_motor_torque_nm\": " << f.max_motor_torque
       << ", \"nonfinite\": " << f.nonfinite << ", \"plcopen_violations\": " << f.plcopen_violations << ", \"writes_refused\": "
       << f.writes_refused << ", \"records\": [";
    for (std::size_t i = 0; i < f.faults.size(); ++i) {
      const FaultRecord& r = f.faults[i];
      js << (i ? ",\n    " : "\n    ") << "{\"kind\": \"" << to_string(r.kind) << "\", \"t_inject_ms\": " << r.t_inject / 1000000
         << ", \"phase\": \"" << r.phase_at_inject << "\", \"latency_ms\": "
         << (r.t_safe >= 0 ? (r.t_safe - r.t_inject) / 1e6 : -1.0) << ", \"bound_ms\": " << r.bound_ns / 1e6 << ", \"reason\": \""
         << json_escape(r.reason) << "\", \"reason_ok\": " << (r.reason_ok ? "true" : "false") << ", \"recovered_ms\": "
         << (r.t_recovered >= 0 ? (r.t_recovered - r.t_inject) / 1e6 : -1.0) << ", \"deviation_mm\": " << r.deviation_mm
         << ", \"note\": \"" << json_escape(r.note) << "\", \"gap\": \"" << json_escape(r.gap) << "\"}";
    }
    js << "],\n    \"problems\": [";
    for (std::size_t i = 0; i < f.problems.size(); ++i) js << (i ? ", " : "") << "\"" << json_escape(f.problems[i]) << "\"";
    js << "]},\n";
  }
  js << "  \"soak_problems\": [";
  for (std::size_t i = 0; i < soak_problems.size(); ++i) js << (i ? ", " : "") << "\"" << json_escape(soak_problems[i]) << "\"";
  js << "],\n  \"ok\": " << (all_ok ? "true" : "false") << "\n}\n";

  std::ostringstream md;
  md << "# deltaplc reliability campaign (seed " << seed << ")\n\n" << table(rows) << "\n";
  if (soak_ns > 0)
    md << "Soak: " << fmt("%.0f", s.simulated_ns / 1e9) << " s simulated in " << fmt("%.1f", s.cpu_s) << " s CPU ("
       << fmt("%.1f", s.wall_s) << " s wall on a shared machine) = " << fmt("%.0f", cps) << " motion cycles (1 ms) per CPU second, "
       << fmt("%.0f", s.simulated_ns / 1e9 / std::max(s.cpu_s, 1e-9))
       << "× real time (runtime + plc/ + plant + host side, one thread).\n";
  if (faults_ns > 0)
    md << "Fault campaign: " << fmt("%.0f", f.simulated_ns / 1e9) << " s simulated in " << fmt("%.1f", f.cpu_s) << " s CPU"
       << (f.cut_off.empty() ? std::string(".") : "; the run ended during a " + f.cut_off + " (not judged).") << "\n";
  for (const auto& g : gap_lines) md << "- GAP (as designed, to be closed in plc/): " << g << "\n";
  for (const auto& p : soak_problems) md << "- soak problem: " << p << "\n";
  for (const auto& p : f.problems) md << "- fault campaign problem: " << p << "\n";
  md << "\n" << (all_ok ? "ALL PASS" : "FAILED") << "\n";
  std::cout << md.str();
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  std::ofstream(out + "/report.md") << md.str();
  std::ofstream(out + "/results.json") << js.str();
  std::cout << "wrote " << out << "/report.md, " << out << "/results.json\n";
  return all_ok ? 0 : 1;
}
