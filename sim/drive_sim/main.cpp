// deltaplc-drive-sim: the simulated robot's three CiA 402 drives as CANopen nodes on a SocketCAN
// interface. `deltaplc-drive-sim --can vcan0 --nodes 1,2,3` (sim/drive_sim/README.md).
#include <csignal>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "deltaplc/canopen/socketcan.hpp"
#include "deltaplc/drive_sim/drive_sim.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int usage(const std::string& why) {
  std::fprintf(stderr,
               "deltaplc-drive-sim: %s\n"
               "usage: deltaplc-drive-sim --can IFACE [--nodes 1,2,3] [--sync-period 1ms] [--friction on|off] [--initial-joints A,B,C]\n"
               "                          [--inject T:silent:NODE] [--inject T:fault:NODE:CODE] [--inject T:talk:NODE]\n"
               "                          [--inject T:rpdo-lost:NODE] [--sync-timeout 200ms] [--json] [--write-eds FILE]\n",
               why.c_str());
  return 2;
}

struct Injection {
  std::int64_t t_ns;   // plant time
  std::string kind;    // silent | talk | fault | clear | rpdo-lost
  std::size_t axis;
  unsigned code;
  bool done = false;
};

bool parse_ns(const std::string& s, std::int64_t& out) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  const std::string unit = end ? end : "";
  double k = unit == "ms" ? 1e6 : unit == "us" ? 1e3 : unit == "s" || unit.empty() ? 1e9 : unit == "ns" ? 1.0 : -1;
  if (k < 0 || end == s.c_str() || !(v >= 0) || v > 1e6) return false;
  out = static_cast<std::int64_t>(v * k);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace deltaplc;
  std::string iface, eds_out;
  drive_sim::DriveSimConfig cfg;
  bool json = false;
  std::vector<Injection> inject;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string& v) { if (i + 1 >= argc) return false; v = argv[++i]; return true; };
    std::string v;
    if (a == "--can") { if (!value(iface)) return usage("--can needs an interface"); }
    else if (a == "--nodes") {
      if (!value(v)) return usage("--nodes needs a list");
      cfg.nodes.clear();
      std::stringstream ss(v);
      std::string t;
      while (std::getline(ss, t, ',')) {
        char* end = nullptr;
        const long id = std::strtol(t.c_str(), &end, 10);
        if (t.empty() || *end || id < 1 || id > 127) return usage("--nodes: '" + t + "' is not a node ID 1..127");
        cfg.nodes.push_back(static_cast<std::uint8_t>(id));
      }
      if (cfg.nodes.size() != 3) return usage("--nodes: the robot has three drives, give three node IDs");
    } else if (a == "--sync-period") {
      std::int64_t p;
      if (!value(v) || !parse_ns(v, p) || p < 125'000 || p % 125'000) return usage("--sync-period must be a multiple of 125us");
      cfg.sync_period_ns = p;
    } else if (a == "--friction") {
      if (!value(v) || (v != "on" && v != "off")) return usage("--friction must be on or off");
      cfg.plant = sim::plant::plant_config(sim::plant::ParameterSet::robot, v == "on");
    } else if (a == "--initial-joints") {
      if (!value(v)) return usage("--initial-joints needs A,B,C");
      double q[3];
      char tail = 0;
      if (std::sscanf(v.c_str(), "%lf,%lf,%lf%c", &q[0], &q[1], &q[2], &tail) != 3) return usage("--initial-joints: '" + v + "' is not A,B,C (rad)");
      cfg.plant.initial_q = Eigen::Vector3d(q[0], q[1], q[2]);
    } else if (a == "--inject") {
      if (!value(v)) return usage("--inject needs T:KIND:NODE[:CODE]");
      std::vector<std::string> p;
      std::stringstream ss(v);
      std::string t;
      while (std::getline(ss, t, ':')) p.push_back(t);
      Injection in{};
      if (p.size() < 3 || !parse_ns(p[0], in.t_ns)) return usage("--inject: '" + v + "' is not T:KIND:NODE[:CODE]");
      in.kind = p[1];
      if (in.kind != "silent" && in.kind != "talk" && in.kind != "fault" && in.kind != "clear" && in.kind != "rpdo-lost") return usage("--inject: unknown kind '" + in.kind + "'");
      const long node = std::strtol(p[2].c_str(), nullptr, 10);
      in.axis = 99;
      for (std::size_t k = 0; k < cfg.nodes.size(); ++k) if (cfg.nodes[k] == node) in.axis = k;
      if (in.axis == 99) return usage("--inject: node " + p[2] + " is not one of --nodes");
      in.code = p.size() > 3 ? static_cast<unsigned>(std::strtoul(p[3].c_str(), nullptr, 0)) : 0x1000u;
      inject.push_back(in);
    } else if (a == "--sync-timeout") {
      if (!value(v) || !parse_ns(v, cfg.sync_timeout_ns) || cfg.sync_timeout_ns < 1'000'000) return usage("--sync-timeout must be a duration of at least 1ms");
    } else if (a == "--json") json = true;
    else if (a == "--write-eds") { if (!value(eds_out)) return usage("--write-eds needs a file"); }
    else if (a == "--help" || a == "-h") { usage("the simulated robot's drives on a CAN bus"); return 0; }
    else return usage("unknown option '" + a + "'");
  }
  if (!eds_out.empty()) {
    canopen::InProcessBus bus;
    auto ep = bus.attach();
    drive_sim::DriveSim sim(*ep, cfg);
    std::ofstream f(eds_out);
    f << drive_sim::write_eds(sim.node(0).od());
    if (!f) { std::fprintf(stderr, "deltaplc-drive-sim: cannot write %s\n", eds_out.c_str()); return 1; }
    if (iface.empty()) return 0;
  }
  if (iface.empty()) return usage("--can IFACE is required");
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    canopen::SocketCanTransport can(iface);
    drive_sim::DriveSim sim(can, cfg);
    std::fprintf(stderr, "deltaplc-drive-sim: nodes %d,%d,%d on %s\n", cfg.nodes[0], cfg.nodes[1], cfg.nodes[2], iface.c_str());
    while (!g_stop) {
      can.wait(5'000'000);
      sim.serve(wall_ns);
      for (Injection& in : inject) {
        if (in.done || sim.plant_ns() < in.t_ns) continue;
        in.done = true;
        if (in.kind == "silent") sim.node(in.axis).set_silent(true);
        else if (in.kind == "talk") sim.node(in.axis).set_silent(false);
        else if (in.kind == "rpdo-lost") sim.node(in.axis).set_rpdos_lost(true);
        else if (in.kind == "fault") sim.plant().inject_drive_fault(static_cast<int>(in.axis), static_cast<std::uint16_t>(in.code));
        else sim.plant().clear_drive_fault_condition(static_cast<int>(in.axis));
        std::fprintf(stderr, "deltaplc-drive-sim: %s node %d at %.3f s\n", in.kind.c_str(), cfg.nodes[in.axis], sim.plant_ns() * 1e-9);
      }
    }
    if (json) {
      const canopen::TransportStats t = can.stats();
      std::string j = sim.summary_json();
      j.pop_back();
      std::printf("%s, \"transport\": {\"sent\": %llu, \"received\": %llu, \"send_errors\": %llu, \"rx_dropped\": %llu}}\n",
                  j.c_str(), (unsigned long long)t.sent, (unsigned long long)t.received, (unsigned long long)t.send_errors,
                  (unsigned long long)t.rx_dropped);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deltaplc-drive-sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
