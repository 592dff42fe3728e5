// deltaplc-runtime: the bus I/O the command line selects (--io socketcan:IFACE, --io canopen-sim).
#include "deltaplc/canopen/cli_io.hpp"

#include <chrono>
#include <sstream>
#include <stdexcept>

#include "deltaplc/canopen/canopen_io.hpp"
#include "deltaplc/canopen/socketcan.hpp"
#include "deltaplc/drive_sim/drive_sim.hpp"

namespace deltaplc::canopen {

namespace {

constexpr const char* kSocketCan = "socketcan:";

std::int64_t parse_duration_ns(const std::string& v, const std::string& opt) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  const std::string u = end ? end : "";
  const double k = u == "ms" ? 1e6 : u == "us" ? 1e3 : u == "s" ? 1e9 : u == "ns" ? 1.0 : -1.0;
  if (end == v.c_str() || k < 0 || !(x >= 0) || x > 1e4 * 1e9 / k)
    throw std::invalid_argument(opt + ": '" + v + "' is not a duration (e.g. 200ms)");
  return static_cast<std::int64_t>(x * k);
}

long parse_int(const std::string& v, const std::string& opt, long lo, long hi) {
  char* end = nullptr;
  const long x = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end || x < lo || x > hi)
    throw std::invalid_argument(opt + ": '" + v + "' is not an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

CanopenIoOptions io_options(const BusCliOptions& o) {
  CanopenIoOptions io;
  io.master.nodes = o.nodes;
  io.master.sync_from_task = !o.sync_bcm;
  io.master.heartbeat_timeout_ns = o.heartbeat_timeout_ns;
  io.master.heartbeat_producer_ms = o.heartbeat_ms;
  io.master.tpdo_missing_limit = o.tpdo_missing_limit;
  io.master.derive_velocity = o.compact_mapping;
  return io;
}

std::int64_t wait_for(const BusCliOptions& o, bool simulated) {
  return o.lockstep_wait_ns >= 0 ? o.lockstep_wait_ns : simulated ? 200'000'000 : 0;
}

class SocketCanBusIo final : public BusIo {
 public:
  SocketCanBusIo(const std::string& iface, const BusCliOptions& o)
      : opt_(o), can_(iface), io_(can_, io_options(o)) {}
  runtime::IoDriver& driver() override { return io_; }
  runtime::SimulatedPlant* clock() override { return &io_; }
  void start(bool simulated) override {
    io_.set_lockstep_wait(wait_for(opt_, simulated));
    io_.master().set_announce_cycle_period(!simulated || opt_.sync_bcm);  // a periodic SYNC the drives may supervise
    if (!io_.start()) throw std::runtime_error("--io socketcan:" + can_.interface_name() + ": drive start-up failed: " + io_.error());
    if (opt_.sync_bcm) can_.start_bcm_sync(io_.master().config().sync_period_ns);
  }
  ~SocketCanBusIo() override { can_.stop_bcm_sync(); }
  void set_estop_pressed(bool p) override { io_.set_estop_pressed(p); }
  std::string summary_json() const override { return io_.summary_json(); }
  CanopenIo& canopen_io() override { return io_; }

 private:
  BusCliOptions opt_;
  SocketCanTransport can_;
  CanopenIo io_;
};

class InProcessBusIo final : public BusIo {
 public:
  explicit InProcessBusIo(const BusCliOptions& o)
      : opt_(o), master_ep_(bus_.attach()), sim_ep_(bus_.attach()), sim_(*sim_ep_, sim_config(o)), io_(*master_ep_, io_options(o)) {
    // The simulator runs in this thread: whenever the master waits for the bus, it answers.
    master_ep_->set_wait_hook([this] {
      const std::int64_t t = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::steady_clock::now().time_since_epoch()).count();
      sim_.pump(t);
      sim_.tick(t);
    });
  }
  runtime::IoDriver& driver() override { return io_; }
  runtime::SimulatedPlant* clock() override { return &io_; }
  void start(bool simulated) override {
    io_.set_lockstep_wait(wait_for(opt_, true) > 0 ? wait_for(opt_, true) : 200'000'000);
    io_.master().set_announce_cycle_period(!simulated);
    if (!io_.start()) throw std::runtime_error("--io canopen-sim: drive start-up failed: " + io_.error());
  }
  void set_estop_pressed(bool p) override { io_.set_estop_pressed(p); }
  std::string summary_json() const override {
    std::string s = io_.summary_json();
    s.pop_back();
    return s + ", \"drive_sim\": " + sim_.summary_json() + "}";
  }
  CanopenIo& canopen_io() override { return io_; }
  InProcessBus* inprocess_bus() override { return &bus_; }
  drive_sim::DriveSim* simulator() override { return &sim_; }
  const sim::plant::Plant* simulated_plant() const override { return &sim_.plant(); }

 private:
  static drive_sim::DriveSimConfig sim_config(const BusCliOptions& o) {
    drive_sim::DriveSimConfig c;
    c.nodes = o.nodes;
    return c;
  }
  BusCliOptions opt_;
  InProcessBus bus_;
  std::unique_ptr<InProcessEndpoint> master_ep_, sim_ep_;
  drive_sim::DriveSim sim_;
  CanopenIo io_;
};

}  // namespace

bool is_bus_spec(const std::string& spec) {
  return spec == "canopen-sim" || (spec.rfind(kSocketCan, 0) == 0 && spec.size() > std::string(kSocketCan).size());
}

std::unique_ptr<BusIo> make_bus_io(const std::string& spec, const BusCliOptions& options) {
  if (spec == "canopen-sim") return std::make_unique<InProcessBusIo>(options);
  if (!is_bus_spec(spec)) throw std::invalid_argument("not a bus I/O: '" + spec + "'");
  return std::make_unique<SocketCanBusIo>(spec.substr(std::string(kSocketCan).size()), options);
}

void add_bus_options(const AddOption& add, BusCliOptions& o) {
  add("can-nodes", "A,B,C", "CANopen node IDs of drives 1, 2, 3 (default 1,2,3)", [&o](const std::string& v) {
    std::vector<std::uint8_t> ids;
    std::stringstream ss(v);
    std::string t;
    while (std::getline(ss, t, ',')) ids.push_back(static_cast<std::uint8_t>(parse_int(t, "--can-nodes", 1, 127)));
    if (ids.size() != 3) throw std::invalid_argument("--can-nodes: give three node IDs, not '" + v + "'");
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2]) throw std::invalid_argument("--can-nodes: node IDs must differ");
    o.nodes = ids;
  });
  add("can-sync", "task|bcm", "SYNC from the I/O task (default) or the kernel's CAN_BCM", [&o](const std::string& v) {
    if (v == "task") o.sync_bcm = false;
    else if (v == "bcm") o.sync_bcm = true;
    else throw std::invalid_argument("--can-sync must be task or bcm, not '" + v + "'");
  });
  add("can-heartbeat", "MS", "heartbeat producer time written to each drive, ms (default 50)", [&o](const std::string& v) {
    o.heartbeat_ms = static_cast<std::uint16_t>(parse_int(v, "--can-heartbeat", 1, 10000));
  });
  add("can-heartbeat-timeout", "T", "heartbeat consumer time, e.g. 200ms (default)", [&o](const std::string& v) {
    o.heartbeat_timeout_ns = parse_duration_ns(v, "--can-heartbeat-timeout");
    if (o.heartbeat_timeout_ns < 1'000'000) throw std::invalid_argument("--can-heartbeat-timeout: at least 1ms");
  });
  add("can-tpdo-missing", "N", "cycles without a drive's TPDOs before it is faulted (default 10)", [&o](const std::string& v) {
    o.tpdo_missing_limit = static_cast<int>(parse_int(v, "--can-tpdo-missing", 1, 100000));
  });
  add("can-mapping", "compact|full", "compact (default): one TPDO per drive and SYNC, velocity from 0x6064; full: 0x606C in TPDO2 (87 % of 1 Mbit/s at 1 kHz)",
      [&o](const std::string& v) {
        if (v == "full") o.compact_mapping = false;
        else if (v == "compact") o.compact_mapping = true;
        else throw std::invalid_argument("--can-mapping must be compact or full, not '" + v + "'");
      });
  add("can-wait", "T", "wait this long for the drives' answer to each SYNC (default 200ms on the simulated clock, 0 on real time)",
      [&o](const std::string& v) { o.lockstep_wait_ns = parse_duration_ns(v, "--can-wait"); });
}

}  // namespace deltaplc::canopen
