// The deltaplc controller (plc/) hosted on the simulated robot — see delta_application.hpp.
#include "delta_application.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "deltaplc/runtime/configuration.hpp"
#include "deltaplc/runtime/value.hpp"
#include "delta_checks.hpp"
#include "deltaplc_plc.hpp"
#include "summary.hpp"

namespace deltaplc::runtime::cli {

namespace plc = deltaplc_plc;

namespace {

// Enumerator names, in declaration order (the generated enums count from 0).
constexpr const char* kStateNames[] = {"GroupDisabled", "GroupStandby",  "GroupHoming",
                                       "GroupMoving",   "GroupStopping", "GroupErrorStop"};
static_assert(static_cast<int>(plc::E_GroupState::GroupErrorStop) == 5, "E_GroupState changed: update kStateNames");
constexpr const char* kPhaseNames[] = {"PhasePowerUp",   "PhaseEnabling", "PhaseJointHold", "PhaseHomingSearch",
                                       "PhaseHomingIndex", "PhaseToOrigin", "PhaseReady",     "PhaseManual",
                                       "PhasePlanning",  "PhaseAuto",     "PhaseStopping",  "PhaseEStop",
                                       "PhaseFault",     "PhaseResetting"};
static_assert(static_cast<int>(plc::E_RobotPhase::PhaseResetting) == 13, "E_RobotPhase changed: update kPhaseNames");
constexpr const char* kErrorNames[] = {
    "MotionOk",           "ErrWrongState",       "ErrNotPowered",         "ErrGroupErrorStop",   "ErrGroupBusy",
    "ErrNotHomed",        "ErrNotReady",         "ErrNotFinite",          "ErrTargetUnreachable", "ErrOutsideWorkspace",
    "ErrNearSingular",    "ErrHeightOutOfRange", "ErrPeriodOutOfRange",   "ErrDwellOutOfRange",  "ErrPointsTooClose",
    "ErrInvalidParameter", "ErrInvalidAxis",     "ErrVelocityOutOfRange", "ErrPlanFailed",       "ErrPlanTimeout",
    "ErrPeriodTooShort",  "ErrEStop",            "ErrEStopActive",        "ErrDriveFault",       "ErrDriveEnableTimeout",
    "ErrDriveDisabled",   "ErrResetFailed",      "ErrLimitSwitch",        "ErrFollowingError",   "ErrControllerFault",
    "ErrTorqueNotFinite", "ErrHomingFailed",     "ErrInvalidConfig",      "ErrEncoderImplausible"};
static_assert(static_cast<int>(plc::E_MotionError::ErrEncoderImplausible) == 33, "E_MotionError changed: update kErrorNames");

template <std::size_t N>
const char* name_of(const char* const (&names)[N], int v) noexcept {
  return v >= 0 && static_cast<std::size_t>(v) < N ? names[v] : "?";
}

constexpr int kStandby = static_cast<int>(plc::E_GroupState::GroupStandby);
constexpr int kDisabled = static_cast<int>(plc::E_GroupState::GroupDisabled);
constexpr int kHoming = static_cast<int>(plc::E_GroupState::GroupHoming);
constexpr int kMoving = static_cast<int>(plc::E_GroupState::GroupMoving);
constexpr int kStopping = static_cast<int>(plc::E_GroupState::GroupStopping);
constexpr int kErrorStop = static_cast<int>(plc::E_GroupState::GroupErrorStop);
constexpr int kPhaseAuto = static_cast<int>(plc::E_RobotPhase::PhaseAuto);
constexpr int kPhaseReady = static_cast<int>(plc::E_RobotPhase::PhaseReady);

// The generated globals are namespace-scope (one set per process): back to their declared
// initial values, so that a new application starts from a cold PLC.
void reset_plc_globals() {
#define DELTAPLC_RESET(g) plc::g = decltype(plc::g){};
#define DELTAPLC_RESET_DRIVE(i)                                                                             \
  DELTAPLC_RESET(G_Drive##i##Statusword) DELTAPLC_RESET(G_Drive##i##ModesDisplay)                           \
  DELTAPLC_RESET(G_Drive##i##Position) DELTAPLC_RESET(G_Drive##i##Velocity)                                 \
  DELTAPLC_RESET(G_Drive##i##TorqueActual) DELTAPLC_RESET(G_Drive##i##ErrorCode)                            \
  DELTAPLC_RESET(G_Drive##i##DigitalInputs) DELTAPLC_RESET(G_Drive##i##ProbeStatus)                         \
  DELTAPLC_RESET(G_Drive##i##ProbePosition) DELTAPLC_RESET(G_Drive##i##Controlword)                         \
  DELTAPLC_RESET(G_Drive##i##Modes) DELTAPLC_RESET(G_Drive##i##TargetTorque) DELTAPLC_RESET(G_Drive##i##ProbeFunction)
  DELTAPLC_RESET_DRIVE(1)
  DELTAPLC_RESET_DRIVE(2)
  DELTAPLC_RESET_DRIVE(3)
  DELTAPLC_RESET(G_EStopOk)
  DELTAPLC_RESET(G_HostCmd)
  DELTAPLC_RESET(G_HostStatus)
  DELTAPLC_RESET(G_HostAlive)
  DELTAPLC_RESET(G_Config)
  DELTAPLC_RESET(G_ConfigSet)
  DELTAPLC_RESET(G_PlanRequest)
  DELTAPLC_RESET(G_PlanResult)
  DELTAPLC_RESET(G_Retain)
#undef DELTAPLC_RESET_DRIVE
#undef DELTAPLC_RESET
}

double parse_number(const std::string& v, const char* what) {
  try {
    return finite_number(v);
  } catch (const UsageError& e) {
    throw UsageError(std::string(what) + ": " + e.what());
  }
}

// "X,Y,Z", three finite numbers (their range is checked by the PLC's own F_CheckPickPlace at start).
Vec3 parse_vec3(const std::string& v, const char* what) {
  Vec3 r{};
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = v.find(',', pos);
    if ((i < 2) != (comma != std::string::npos))
      throw UsageError(std::string(what) + ": expected three comma-separated numbers, got '" + v + "'");
    r[i] = parse_number(v.substr(pos, i < 2 ? comma - pos : std::string::npos), what);
    pos = comma + 1;
  }
  return r;
}

// Seconds as a plain number ("0.3") or a duration ("300ms", "T#300ms").
double parse_seconds(const std::string& v, const char* what) {
  try {
    return finite_seconds(v);
  } catch (const UsageError& e) {
    throw UsageError(std::string(what) + ": " + e.what());
  }
}

std::string num(double x, int digits = 6) {
  if (!std::isfinite(x)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string vec_json(const Vec3& v, int digits = 7) {
  return "[" + num(v[0], digits) + ", " + num(v[1], digits) + ", " + num(v[2], digits) + "]";
}

const char* b(bool v) { return v ? "true" : "false"; }

}  // namespace

const char* to_string(HostStep s) noexcept {
  switch (s) {
    case HostStep::Idle: return "idle";
    case HostStep::PowerUp: return "power-up";
    case HostStep::Homing: return "homing";
    case HostStep::Auto: return "auto";
    case HostStep::Done: return "done";
    case HostStep::Refused: return "refused";
    case HostStep::Aborted: return "aborted";
    case HostStep::Stopping: return "stopping";
    case HostStep::PoweringOff: return "powering-off";
    case HostStep::Off: return "off";
  }
  return "?";
}

const char* DeltaApplication::state_name(int v) noexcept { return name_of(kStateNames, v); }
const char* DeltaApplication::phase_name(int v) noexcept { return name_of(kPhaseNames, v); }
const char* DeltaApplication::error_name(int v) noexcept { return name_of(kErrorNames, v); }

// ------------------------------------------------------------------------------------------ Plc
struct DeltaApplication::Plc {
  Plc() { reset_plc_globals(); }
  StcConfiguration<plc::C_DeltaPlc> config;
  std::unique_ptr<Configuration> loaded;  // --app-file: the same program from its application file

  // G_HostStatus and the PLCopen blocks' answers, resolved once (the online read path).
  struct Block {
    const char* name;
    const Variable *busy = nullptr, *done = nullptr, *error = nullptr, *error_id = nullptr, *aborted = nullptr;
    bool busy_now() const { return busy->load().as_bool(); }
    bool done_now() const { return done->load().as_bool(); }
    bool error_now() const { return error->load().as_bool(); }
    bool aborted_now() const { return aborted && aborted->load().as_bool(); }
    int error_id_now() const { return static_cast<int>(error_id->load().as_int()); }
  };
  enum { kHome, kMove, kJog, kStop, kReset };
  std::array<Block, 5> blocks{{{"Home"}, {"Move"}, {"Jog"}, {"Stop"}, {"Reset"}}};
  const Variable *state = nullptr, *phase = nullptr, *power_on = nullptr, *homed = nullptr, *ready = nullptr,
                 *estop = nullptr, *error_id = nullptr, *cmd_error_id = nullptr, *cycles_done = nullptr,
                 *motion_cycles = nullptr, *plan_t = nullptr, *plan_af = nullptr;
  std::array<const Variable*, 3> pos{}, cmd_pos{}, torque{};
  bool resolved = false;

  void resolve(const VariableTable& v) {
    state = &v.at("G_HostStatus.State");
    phase = &v.at("G_HostStatus.Phase");
    power_on = &v.at("G_HostStatus.PowerOn");
    homed = &v.at("G_HostStatus.Homed");
    ready = &v.at("G_HostStatus.Ready");
    estop = &v.at("G_HostStatus.EStop");
    error_id = &v.at("G_HostStatus.ErrorID");
    cmd_error_id = &v.at("G_HostStatus.CmdErrorID");
    cycles_done = &v.at("G_HostStatus.CyclesDone");
    motion_cycles = &v.at("G_HostStatus.MotionCycles");
    plan_t = &v.at("G_HostStatus.PlanT");
    plan_af = &v.at("G_HostStatus.PlanAf");
    const char* xyz[] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i) {
      pos[i] = &v.at(std::string("G_HostStatus.Pos.") + xyz[i]);
      cmd_pos[i] = &v.at(std::string("G_HostStatus.CmdPos.") + xyz[i]);
      torque[i] = &v.at("G_HostStatus.Torque[" + std::to_string(i + 1) + "]");
    }
    const char* instance[] = {"Motion.Home", "Motion.MoveCmd", "Motion.JogCmd", "Motion.Stop", "Motion.Reset"};
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const std::string p = instance[k];
      blocks[k].busy = &v.at(p + ".Busy");
      blocks[k].done = &v.at(p + ".Done");
      blocks[k].error = &v.at(p + ".Error");
      blocks[k].error_id = &v.at(p + ".ErrorID");
      blocks[k].aborted = v.find(p + ".CommandAborted");
    }
    resolved = true;
  }
};

// ------------------------------------------------------------------------------- application
DeltaApplication::DeltaApplication(DeltaOptions options) : opt_(std::move(options)), plc_(std::make_unique<Plc>()) {}
DeltaApplication::~DeltaApplication() = default;

Configuration& DeltaApplication::configuration() {
  if (plc_->loaded) return *plc_->loaded;
  return plc_->config;
}

bool DeltaApplication::adopt_configuration(std::unique_ptr<Configuration>& c) {
  std::swap(plc_->loaded, c);
  plc_->resolved = false;  // the host side's variable pointers belong to the next runtime's table
  return true;
}

std::optional<std::string> DeltaApplication::download_refusal(OnlineAccess& online) {
  const int state = static_cast<int>(online.variables().at("G_HostStatus.State").load().as_int());
  if (state == kDisabled || state == kStandby) return std::string();
  return std::string("the robot is not at rest (group state ") + state_name(state) +
         "): stop it and wait for GroupStandby or GroupDisabled";
}

void DeltaApplication::add_options(CommandLine& cl) {
  cl.add_section("delta application (plc/ on the simulated robot)");
  cl.add_option("io", "sim|none|socketcan:IFACE|canopen-sim",
                "I/O: the simulated robot (default), none, the drives on a CANopen bus (runtime/canopen)",
                [this](const std::string& v) {
    opt_.bus_io.clear();
    if (v == "sim") opt_.simulated_plant = true;
    else if (v == "none") opt_.simulated_plant = false;
    else if (canopen::is_bus_spec(v)) { opt_.simulated_plant = false; opt_.bus_io = v; }
    else throw UsageError("--io must be sim, none, socketcan:IFACE or canopen-sim, not '" + v + "'");
  });
  canopen::add_bus_options([&cl](const std::string& n, const std::string& m, const std::string& h,
                                 std::function<void(const std::string&)> f) {
    cl.add_option(n, m, h, [f](const std::string& v) {
      try { f(v); } catch (const std::invalid_argument& e) { throw UsageError(e.what()); }
    });
  }, opt_.bus);
  cl.add_flag("auto", "host sequence: power up, home, then pick-and-place between --pick and --place",
              [this] { opt_.auto_sequence = true; });
  cl.add_option("pick", "X,Y,Z", "taught pick point P1, m (default 0.15,0,0.75)",
                [this](const std::string& v) { opt_.pick = parse_vec3(v, "--pick"); });
  cl.add_option("place", "X,Y,Z", "taught place point P2, m (default -0.15,0,0.75)",
                [this](const std::string& v) { opt_.place = parse_vec3(v, "--place"); });
  cl.add_option("height", "H", "lift of the path, m (default 0.025)",
                [this](const std::string& v) { opt_.height = parse_number(v, "--height"); });
  cl.add_option("period", "T|optimal", "stroke time, s or a duration (default optimal: time-optimal plan)",
                [this](const std::string& v) {
                  if (v == "optimal") {
                    opt_.motion_time = 0.0;
                    return;
                  }
                  opt_.motion_time = parse_seconds(v, "--period");
                  if (opt_.motion_time == 0.0) throw UsageError("--period 0: a stroke takes time (--period optimal: the time-optimal one)");
                });
  cl.add_option("dwell", "T", "dwell at each end, s or a duration (default 0.05)",
                [this](const std::string& v) { opt_.dwell = parse_seconds(v, "--dwell"); });
  cl.add_option("cycles", "N", "round trips, 0 = until stopped (default 0)", [this](const std::string& v) {
    const double n = parse_number(v, "--cycles");
    if (n != std::floor(n) || n < 0 || n > 1e9)
      throw UsageError("--cycles: '" + v + "' is not a whole number of round trips in 0 .. 1e9");
    opt_.cycles = static_cast<int>(n);
  });
  cl.add_option("stop-time", "T", "controlled stop time, s (0 .. the PLC's StopTimeMax; default 0: the PLC's, 0.2 s)",
                [this](const std::string& v) { opt_.stop_time = parse_seconds(v, "--stop-time"); });
  cl.add_option("initial-joints", "A,B,C", "plant start pose, joint angles in rad (default: the origin's)",
                [this](const std::string& v) { opt_.initial_joints = parse_vec3(v, "--initial-joints"); });
  cl.add_option("estop-at", "DURATION", "open the e-stop circuit (%IX96.0 FALSE) at this task time",
                [this](const std::string& v) { opt_.estop_at_ns = duration_in(v, 0, 365LL * 24 * 3600 * 1'000'000'000LL); });
  cl.add_option("friction", "on|off", "joint friction of the plant (default on)", [this](const std::string& v) {
    if (v == "on") opt_.friction = true;
    else if (v == "off") opt_.friction = false;
    else throw UsageError("--friction must be on or off, not '" + v + "'");
  });
}

void DeltaApplication::make_driver() {
  if (!opt_.bus_io.empty() && !bus_) bus_ = canopen::make_bus_io(opt_.bus_io, opt_.bus);
  if (io_ || !opt_.simulated_plant) return;
  sim::plant::PlantConfig pc = sim::plant::plant_config(sim::plant::ParameterSet::robot, opt_.friction);
  if (opt_.initial_joints) {
    const Vec3& q = *opt_.initial_joints;
    pc.initial_q = Eigen::Vector3d(q[0], q[1], q[2]);
  }
  io_ = std::make_unique<PlantIo>(pc);  // throws std::invalid_argument for a pose outside the end stops
}

IoDriver& DeltaApplication::io_driver() {
  make_driver();
  if (bus_) return bus_->driver();
  if (io_) return *io_;
  return null_io_;
}

const sim::plant::Plant* DeltaApplication::truth_plant() const {
  if (io_) return &io_->plant();
  return bus_ ? bus_->simulated_plant() : nullptr;
}

SimulatedPlant* DeltaApplication::plant() {
  make_driver();
  if (bus_) return bus_->clock();
  return io_.get();
}

void DeltaApplication::check_options() {
  std::string why = check_stop_time(opt_);
  if (why.empty() && opt_.auto_sequence) why = check_auto_request(opt_);
  if (!why.empty()) throw UsageError(why);
}

void DeltaApplication::prepare(Runtime& rt) {
  if (!plc_->resolved) plc_->resolve(rt.variables());
  if (bus_) bus_->start(rt.options().clock == Clock::Simulated);  // configures the drives, throws on failure
}

void DeltaApplication::on_fault(const FaultReport&) { faulted_ = true; }
void DeltaApplication::on_fault_acknowledged() { faulted_ = false; }

void DeltaApplication::begin_controlled_stop(OnlineAccess& online) {
  stop_requested_ = true;
  online.set<bool>("G_HostCmd.Auto", false);
  online.set<bool>("G_HostCmd.Home", false);
  online.set<bool>("G_HostCmd.Jog", false);
  online.set<double>("G_HostCmd.StopTime", opt_.stop_time);
  online.set<bool>("G_HostCmd.Stop", true);  // FB_GroupStop: brake on the path
  step_ = HostStep::Stopping;
}

bool DeltaApplication::controlled_stop_done(OnlineAccess&) { return step_ == HostStep::Off; }

bool DeltaApplication::finished() const { return step_ == HostStep::Refused; }

std::string DeltaApplication::controlled_stop_problem() const {
  if (stop_error_ == 0) return "";
  return std::string("the PLC refused the stop (") + error_name(stop_error_) + "), the drives were disabled while moving";
}

int DeltaApplication::exit_status() const { return refused_error_ != 0 || stop_error_ != 0 ? 3 : 0; }

void DeltaApplication::read_status(OnlineAccess& online) {
  if (!plc_->resolved) plc_->resolve(online.variables());
  const Plc& p = *plc_;
  st_.state = static_cast<int>(p.state->load().as_int());
  st_.phase = static_cast<int>(p.phase->load().as_int());
  st_.power_on = p.power_on->load().as_bool();
  st_.homed = p.homed->load().as_bool();
  st_.ready = p.ready->load().as_bool();
  st_.estop = p.estop->load().as_bool();
  st_.error_id = static_cast<int>(p.error_id->load().as_int());
  st_.cmd_error_id = static_cast<int>(p.cmd_error_id->load().as_int());
  st_.cycles_done = static_cast<int>(p.cycles_done->load().as_int());
  st_.motion_cycles = static_cast<std::uint32_t>(p.motion_cycles->load().as_uint());
  st_.plan_t = p.plan_t->load().as_real();
  st_.plan_af = p.plan_af->load().as_real();
  for (int i = 0; i < 3; ++i) {
    st_.pos[i] = p.pos[i]->load().as_real();
    st_.cmd_pos[i] = p.cmd_pos[i]->load().as_real();
    st_.torque[i] = p.torque[i]->load().as_real();
  }
}

void DeltaApplication::watch_answers(std::int64_t t) {
  for (std::size_t k = 0; k < plc_->blocks.size(); ++k) {
    const bool e = plc_->blocks[k].error_now();
    if (e && !error_seen_[k]) m_.command_errors.push_back({t, plc_->blocks[k].name, plc_->blocks[k].error_id_now()});
    error_seen_[k] = e;
  }
}

void DeltaApplication::sequence(OnlineAccess& online, std::int64_t) {
  const Plc& p = *plc_;
  const Plc::Block& home = p.blocks[Plc::kHome];
  const Plc::Block& move = p.blocks[Plc::kMove];
  const Plc::Block& stop = p.blocks[Plc::kStop];
  // A command that ended in Error or CommandAborted: refused when it never got Busy (the PLC rejected
  // it at once, nothing moved; its ErrorID is kept for the exit status), else aborted.
  const auto failed = [this](const Plc::Block& b) {
    if (!cmd_busy_seen_ && b.error_now()) refused_error_ = b.error_id_now();
    return cmd_busy_seen_ || !b.error_now() ? HostStep::Aborted : HostStep::Refused;
  };
  switch (step_) {
    case HostStep::Idle:
      if (opt_.auto_sequence && !stop_requested_) {
        online.set<bool>("G_HostCmd.Power", true);
        step_ = HostStep::PowerUp;
      }
      break;
    case HostStep::PowerUp:
      if (st_.power_on && st_.state == kStandby) {
        online.set<bool>("G_HostCmd.Home", true);
        cmd_busy_seen_ = false;
        step_ = HostStep::Homing;
      } else if (st_.state == kErrorStop) {
        step_ = HostStep::Aborted;
      }
      break;
    case HostStep::Homing:
      cmd_busy_seen_ = cmd_busy_seen_ || home.busy_now();
      if (home.done_now()) {
        online.set<bool>("G_HostCmd.Home", false);
        AutoRequestVars(online.variables())
            .write(opt_.pick.data(), opt_.place.data(), opt_.height, opt_.motion_time, opt_.dwell,
                   static_cast<std::int32_t>(opt_.cycles));
        online.set<double>("G_HostCmd.StopTime", opt_.stop_time);
        online.set<bool>("G_HostCmd.Auto", true);  // applied with the parameters, in one cycle
        cmd_busy_seen_ = false;
        step_ = HostStep::Auto;
      } else if (home.error_now() || home.aborted_now()) {
        online.set<bool>("G_HostCmd.Home", false);
        step_ = failed(home);
      }
      break;
    case HostStep::Auto:
      cmd_busy_seen_ = cmd_busy_seen_ || move.busy_now();
      if (move.done_now()) {
        online.set<bool>("G_HostCmd.Auto", false);
        step_ = HostStep::Done;
      } else if (move.error_now() || move.aborted_now()) {
        online.set<bool>("G_HostCmd.Auto", false);
        step_ = failed(move);
      }
      break;
    case HostStep::Stopping: {
      const bool moving = st_.state == kHoming || st_.state == kMoving || st_.state == kStopping;
      if (stop.error_now() && moving && stop_error_ == 0) stop_error_ = stop.error_id_now();
      if (stop.done_now() || stop.error_now() || !moving) {
        online.set<bool>("G_HostCmd.Stop", false);
        online.set<bool>("G_HostCmd.Power", false);  // the PLC disables the drives
        step_ = HostStep::PoweringOff;
      }
      break;
    }
    case HostStep::PoweringOff:
      if (!st_.power_on && (st_.state == kDisabled || st_.state == kErrorStop)) step_ = HostStep::Off;
      break;
    case HostStep::Done:
    case HostStep::Refused:
    case HostStep::Aborted:
    case HostStep::Off:
      break;
  }
}

AutoRequestVars::AutoRequestVars(const VariableTable& vars) {
  const char* xyz[] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    p1[i] = &vars.at(std::string("G_HostCmd.P1.") + xyz[i]);
    p2[i] = &vars.at(std::string("G_HostCmd.P2.") + xyz[i]);
  }
  height = &vars.at("G_HostCmd.Height");
  motion_time = &vars.at("G_HostCmd.MotionTime");
  dwell = &vars.at("G_HostCmd.Dwell");
  cycles = &vars.at("G_HostCmd.Cycles");
}

void AutoRequestVars::write(const double* pick, const double* place, double h, double t, double d,
                            std::int32_t n) const {
  auto real = [](const Variable* v, double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    v->store(Value::from_bits(v->code, bits));
  };
  for (int i = 0; i < 3; ++i) {
    if (pick) real(p1[i], pick[i]);
    if (place) real(p2[i], place[i]);
  }
  real(height, h);
  real(motion_time, t);
  real(dwell, d);
  cycles->store(Value::from_bits(cycles->code, static_cast<std::uint32_t>(n)));
}

void DeltaApplication::io_cycle_done(OnlineAccess& online, std::int64_t release_ns) {
  now_ns_ = release_ns;
  const int prev_state = transitions_.empty() ? -1 : transitions_.back().state;
  const int prev_phase = transitions_.empty() ? -1 : transitions_.back().phase;
  read_status(online);
  if (st_.state != prev_state || st_.phase != prev_phase) {
    transitions_.push_back({release_ns, st_.state, st_.phase});
    if (st_.state == kErrorStop && prev_state != kErrorStop) ++m_.error_stops;
  }
  if (st_.phase == kPhaseReady && m_.ready_at_ns < 0) m_.ready_at_ns = release_ns;
  for (double tau : st_.torque)
    if (!std::isfinite(tau)) {
      ++m_.nonfinite_torque;
      break;
    }

  if (const sim::plant::Plant* truth = truth_plant()) {
    // The plant has not been advanced yet: its pose is the one the inputs of this cycle sampled,
    // the pose the setpoint CmdPos of this cycle is compared with by the controller (also over the
    // in-process bus: the drive simulator steps at the next SYNC).
    const Eigen::Vector3d xt = truth->platform_position();
    if (st_.phase == kPhaseAuto) {
      const double e = std::sqrt(std::pow(xt.x() - st_.cmd_pos[0], 2) + std::pow(xt.y() - st_.cmd_pos[1], 2) +
                                 std::pow(xt.z() - st_.cmd_pos[2], 2));
      m_.track_max = std::max(m_.track_max, e);
      m_.track_sum += e;
      ++m_.track_samples;
    }
    for (int i = 0; i < 3; ++i) truth_[i].store(xt[i]);
  }
  if (io_) {
    const double peak = io_->peak_joint_torque();  // over the drive cycles since the last I/O cycle
    m_.peak_torque = std::max(m_.peak_torque, peak);
    if (st_.phase == kPhaseAuto) m_.peak_torque_auto = std::max(m_.peak_torque_auto, peak);
    io_->reset_peaks();
    if (opt_.estop_at_ns >= 0 && release_ns >= opt_.estop_at_ns) io_->set_estop_pressed(true);
  }
  if (bus_ && opt_.estop_at_ns >= 0 && release_ns >= opt_.estop_at_ns) bus_->set_estop_pressed(true);

  if (!faulted_) {
    // The runtime is a host only while its own --auto sequence commands the robot: then it beats
    // every 100 ms as an HMI would (the PLC's jog dead-man, G_HostAlive). Otherwise only real hosts'
    // heartbeats reach the PLC (the LCM bridge forwards them): the runtime must not keep a dead
    // host's link alive.
    const bool own_sequence = step_ == HostStep::PowerUp || step_ == HostStep::Homing || step_ == HostStep::Auto;
    if (own_sequence && release_ns % 100'000'000 == 0) online.set<iec::UDINT>("G_HostCmd.Heartbeat", ++heartbeat_);
    sequence(online, release_ns);
  } else if (step_ == HostStep::Stopping || step_ == HostStep::PoweringOff) {
    step_ = HostStep::Off;  // nothing runs: the runtime's safe outputs hold the drives disabled
  }
  watch_answers(release_ns);
  if (on_cycle) on_cycle(*this, online, release_ns);
}

// Fields separated by two spaces, the most important first: the front end keeps the ones that
// fit the terminal's width.
std::string DeltaApplication::status_line(const Runtime& rt) {
  const TaskStatistics s = rt.statistics(rt.io_task());
  std::uint64_t overruns = 0;
  for (std::size_t i = 0; i < rt.task_count(); ++i) overruns += i == rt.io_task() ? s.overruns : rt.statistics(i).overruns;
  const Vec3 x = truth_plant() ? Vec3{truth_[0].load(), truth_[1].load(), truth_[2].load()} : st_.pos;  // where the platform is (the plant's; without one the PLC's)
  char line[480];
  std::snprintf(line, sizeof line,
                "[%.2f s]  %s/%s%s%s  x %+.3f %+.3f %.3f m  round trips %d  host %s  "
                "track %.2f mm (max %.2f)  peak torque %.0f %%  exec p50 %.1f max %.1f us  overruns %llu  cycles %llu",
                static_cast<double>(rt.now_ns()) * 1e-9, state_name(st_.state) + 5 /* "Group" */,
                phase_name(st_.phase) + 5 /* "Phase" */, st_.estop ? "  E-STOP" : "",
                st_.error_id ? (std::string("  ") + error_name(st_.error_id)).c_str() : "", x[0], x[1], x[2],
                st_.cycles_done, to_string(step_), m_.track_samples ? m_.track_mean() * 1e3 : 0.0, m_.track_max * 1e3,
                m_.peak_torque / kRatedTorque * 100.0, static_cast<double>(s.exec.percentile(50)) * 1e-3,
                static_cast<double>(s.exec.max()) * 1e-3, static_cast<unsigned long long>(overruns),
                static_cast<unsigned long long>(s.cycles));
  return line;
}

std::string DeltaApplication::summary_json(const Runtime& rt) {
  std::uint64_t overruns = 0;
  for (std::size_t i = 0; i < rt.task_count(); ++i) overruns += rt.statistics(i).overruns;
  Vec3 truth{};
  if (const sim::plant::Plant* p = truth_plant()) {
    const Eigen::Vector3d x = p->platform_position();
    truth = {x.x(), x.y(), x.z()};
  }
  std::ostringstream o;
  o << "{\"group_state\": " << json_string(state_name(st_.state)) << ", \"phase\": " << json_string(phase_name(st_.phase))
    << ", \"host_step\": " << json_string(to_string(step_)) << ",\n    \"powered\": " << b(st_.power_on)
    << ", \"homed\": " << b(st_.homed) << ", \"ready\": " << b(st_.ready) << ", \"estop\": " << b(st_.estop)
    << ", \"error_id\": " << json_string(error_name(st_.error_id))
    << ", \"cmd_error_id\": " << json_string(error_name(st_.cmd_error_id))
    << ", \"refused\": " << (refused_error_ ? json_string(error_name(refused_error_)) : "null")
    << ",\n    \"motion_cycles\": " << st_.motion_cycles << ", \"round_trips_completed\": " << st_.cycles_done
    << ", \"picks_completed\": " << st_.cycles_done
    << ", \"stroke_time_s\": " << num(st_.plan_t) << ", \"stroke_af\": " << num(st_.plan_af)
    << ", \"time_to_ready_s\": " << (m_.ready_at_ns >= 0 ? num(static_cast<double>(m_.ready_at_ns) * 1e-9) : "null")
    << ",\n    \"tracking_error_mm\": {\"max\": " << num(m_.track_max * 1e3) << ", \"mean\": " << num(m_.track_mean() * 1e3)
    << ", \"samples\": " << m_.track_samples << "}"
    << ", \"peak_torque_percent\": " << num(m_.peak_torque / kRatedTorque * 100.0, 5)
    << ", \"peak_torque_auto_percent\": " << num(m_.peak_torque_auto / kRatedTorque * 100.0, 5)
    << ",\n    \"overruns\": " << overruns << ", \"faults\": {\"runtime_fault\": " << b(rt.faulted())
    << ", \"error_stops\": " << m_.error_stops << ", \"command_errors\": " << m_.command_errors.size()
    << ", \"nonfinite_torque_cycles\": " << m_.nonfinite_torque
    << ", \"failed_plant_steps\": " << (io_ ? io_->failed_steps() : 0) << "}"
    << ",\n    \"command_errors\": [";
  const std::size_t shown = std::min<std::size_t>(m_.command_errors.size(), 20);
  for (std::size_t i = 0; i < shown; ++i) {
    const CommandError& c = m_.command_errors[i];
    o << (i ? ", " : "") << "{\"t_s\": " << num(static_cast<double>(c.t_ns) * 1e-9) << ", \"block\": " << json_string(c.block)
      << ", \"error_id\": " << json_string(error_name(c.error_id)) << "}";
  }
  o << "],\n    \"position_m\": " << vec_json(truth) << ", \"commanded_position_m\": " << vec_json(st_.cmd_pos)
    << ",\n    \"plant\": {\"time_s\": " << num(io_ ? io_->plant().time() : 0.0)
    << ", \"drive_cycles\": " << (io_ ? io_->drive_cycles() : 0) << "}"
    << (bus_ ? ",\n    \"bus\": " + bus_->summary_json() : std::string())
    << ",\n    \"request\": {\"pick\": " << vec_json(opt_.pick) << ", \"place\": " << vec_json(opt_.place)
    << ", \"height\": " << num(opt_.height) << ", \"period\": " << num(opt_.motion_time) << ", \"dwell\": " << num(opt_.dwell)
    << ", \"cycles\": " << opt_.cycles << "}}";
  return o.str();
}

std::string DeltaApplication::summary_text(const Runtime&) {
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "  robot: %s / %s, host %s%s%s; round trips completed %d; tracking error max %.2f mm, mean %.2f mm (auto); "
                "peak torque %.1f %% of rated (auto %.1f %%); error stops %llu, command errors %zu\n",
                state_name(st_.state), phase_name(st_.phase), to_string(step_), refused_error_ ? ", refused: " : "",
                refused_error_ ? error_name(refused_error_) : "", st_.cycles_done, m_.track_max * 1e3,
                m_.track_mean() * 1e3, m_.peak_torque / kRatedTorque * 100.0, m_.peak_torque_auto / kRatedTorque * 100.0,
                static_cast<unsigned long long>(m_.error_stops), m_.command_errors.size());
  return buf;
}

std::unique_ptr<HostedApplication> make_delta_application() { return std::make_unique<DeltaApplication>(); }

}  // namespace deltaplc::runtime::cli
