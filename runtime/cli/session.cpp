// deltaplc-runtime front end: application files, RETAIN and the control socket (session.hpp).
#include "session.hpp"

#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "deltaplc/runtime/value.hpp"

namespace deltaplc::runtime::cli {

void add_session_options(CommandLine& cl, SessionOptions& o) {
  cl.add_section("application files, RETAIN, download");
  cl.add_option("app-file", "FILE", "run the application FILE built by `stc --app`; with --app NAME: NAME's host side runs FILE's program (e.g. --app delta)",
                [&o](const std::string& v) { o.app_file = v; });
  cl.add_option("retain-file", "PATH", "keep RETAIN variables in PATH.a / PATH.b (warm start; default: none)",
                [&o](const std::string& v) { o.retain_file = v; });
  cl.add_option("retain-period", "DURATION", "save the RETAIN variables every DURATION (wall clock, default 100ms)",
                [&o](const std::string& v) {
                  o.retain_period_ns = parse_duration(v);
                  if (o.retain_period_ns < 1'000'000) throw UsageError("the period must be at least 1ms");
                });
  cl.add_option("retain-save-delay", "DURATION",
                "fault injection for power-cut tests: pause this long in the middle of every retain write",
                [&o](const std::string& v) { o.retain_split_delay_ns = parse_duration(v); });
  cl.add_flag("retain-trace", "log every RETAIN save on stderr (sequence, lateness against its slot, duration)",
              [&o] { o.retain_trace = true; });
  cl.add_flag("cold", "cold start: initialise the RETAIN variables instead of restoring them", [&o] { o.cold = true; });
  cl.add_option("control", "SOCKET", "serve stop/start/download/rollback/status on the Unix socket SOCKET (with --app-file)",
                [&o](const std::string& v) { o.control_socket = v; });
  cl.add_option("download-permit", "VAR",
                "a BOOL variable of the program: TRUE (machine at standstill) allows a download while it runs",
                [&o](const std::string& v) { o.download_permit = v; });
}

std::string preselect_app_file(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--app-file" && i + 1 < argc) return argv[i + 1];
    if (a.rfind("--app-file=", 0) == 0) return a.substr(11);
  }
  return "";
}

bool app_option_given(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--app" || a.rfind("--app=", 0) == 0) return true;
  }
  return false;
}

Session::Session(SessionOptions o, RuntimeOptions rt_options, std::int64_t stop_timeout_ns)
    : opts_(std::move(o)), rt_options_(std::move(rt_options)), stop_timeout_ns_(stop_timeout_ns) {}

Session::~Session() {
  {
    std::lock_guard<std::mutex> l(m_);
    stop_control_ = true;
  }
  if (control_.joinable()) control_.join();
  if (listen_fd_ >= 0) {
    ::close(listen_fd_);
    ::unlink(opts_.control_socket.c_str());
  }
}

void Session::log(const std::string& s) const { std::cerr << "deltaplc-runtime: " << s << std::endl; }

std::unique_ptr<HostedApplication> Session::load_initial() {
  return std::make_unique<FileApplication>(read_app_file(opts_.app_file));
}

void Session::adopt_into(HostedApplication& app) {
  AppImage image = read_app_file(opts_.app_file);
  std::unique_ptr<Configuration> c = std::make_unique<LoadedConfiguration>(load_module(image));
  if (!app.adopt_configuration(c)) throw std::runtime_error("this application cannot host a program from a file");
  adopted_hash_ = image.manifest.source_sha256;
  adopted_image_ = std::move(image);
}

const AppImage* Session::current_image(const HostedApplication& app) const {
  if (auto* f = dynamic_cast<const FileApplication*>(&app)) return &f->image();
  return adopted_image_ ? &*adopted_image_ : nullptr;
}

std::string Session::program_hash(const Runtime& rt, const HostedApplication& app) const {
  if (auto* f = dynamic_cast<const FileApplication*>(&app)) return f->manifest().source_sha256;
  if (!adopted_hash_.empty()) return adopted_hash_;
  return layout_hash(rt.variables());
}

void Session::attach(Runtime& rt, HostedApplication& app) {
  // Every option checked before the first cycle.
  if (opts_.retain_file.empty() && (opts_.cold || opts_.retain_split_delay_ns > 0 || opts_.retain_trace))
    throw std::runtime_error("--cold, --retain-save-delay and --retain-trace need --retain-file");
  if (!opts_.download_permit.empty()) {
    if (opts_.control_socket.empty()) throw std::runtime_error("--download-permit needs --control");
    if (rt.variables().at(opts_.download_permit).code != iec::TypeCode::BOOL)
      throw std::runtime_error("--download-permit " + opts_.download_permit + ": not a BOOL variable");
  }
  if (!opts_.retain_file.empty()) {
    store_ = std::make_unique<RetainStore>(opts_.retain_file);
    RetainStore::Loaded l = store_->load();
    for (const std::string& n : l.notes) log("retain: warning: " + n);
    const std::string hash = program_hash(rt, app);
    std::size_t retained = 0;
    for (const Variable& v : rt.variables()) retained += v.retain ? 1 : 0;
    if (opts_.cold) {
      log("retain: cold start (--cold): " + std::to_string(retained) + " retained variables initialised");
    } else if (!l.copy) {
      log("retain: cold start: no valid copy in " + opts_.retain_file + ".a/.b");
    } else if (l.copy->program_hash != hash) {
      log("retain: warning: cold start: " + l.file + " was saved by another program (hash " +
          l.copy->program_hash.substr(0, 16) + "..., this program " + hash.substr(0, 16) + "...)");
    } else {
      const RestoreResult r = restore_retain(*l.copy, rt.variables());
      log("retain: warm start from " + l.file + " sequence=" + std::to_string(l.copy->sequence) +
          " wall_ns=" + std::to_string(l.copy->wall_ns) + " task_ns=" + std::to_string(l.copy->task_ns) +
          " restored=" + std::to_string(r.restored) + " missing=" + std::to_string(r.missing));
    }
    start_saver(rt, app);
  }
  if (!opts_.control_socket.empty() && listen_fd_ < 0) {
    if (!file_backed()) throw std::runtime_error("--control needs --app-file (downloads replace an application file)");

    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    if (opts_.control_socket.size() >= sizeof addr.sun_path)
      throw std::runtime_error("--control: socket path too long");
    std::strcpy(addr.sun_path, opts_.control_socket.c_str());
    ::unlink(addr.sun_path);
    listen_fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::listen(listen_fd_, 4) != 0)
      throw std::runtime_error("--control " + opts_.control_socket + ": " + std::strerror(errno));
    control_ = std::thread([this] { control_loop(); });
  }
  started_realtime_ = rt_options_.clock == Clock::Realtime;
}

void Session::start_saver(Runtime& rt, const HostedApplication& app) {
  if (!store_) return;
  saver_ = std::make_unique<RetainSaver>(*store_, rt.variables(), rt.io_task(), program_hash(rt, app), opts_.retain_period_ns,
                                         opts_.retain_split_delay_ns, opts_.retain_trace);
  rt.set_observer(saver_.get());
  saver_->start();
}

bool Session::stop_saver(Runtime& rt) {
  if (!saver_) return true;
  std::string err;
  const bool ok = saver_->stop_and_save_final(rt.now_ns(), err);
  if (!ok) log("retain: warning: final save failed: " + err);
  rt.set_observer(nullptr);
  saver_.reset();
  return ok;
}

// " retain_saves=N retain_save_p99_us=… retain_save_max_us=… retain_late_snapshots=…"
static std::string retain_timing_text(const RetainSaver& s) {
  const RetainTiming t = s.timing();
  return " retain_saves=" + std::to_string(s.saves()) + " retain_save_p50_us=" + std::to_string(t.save_p50_ns / 1000) +
         " retain_save_p99_us=" + std::to_string(t.save_p99_ns / 1000) +
         " retain_save_max_us=" + std::to_string(t.save_max_ns / 1000) +
         " retain_late_snapshots=" + std::to_string(t.late_snapshots) +
         " retain_failures=" + std::to_string(s.failures()) +
         " retain_thread=" + (t.realtime_thread ? "fifo1" : "normal");
}

void Session::finish(Runtime& rt) {
  if (saver_) {
    const std::string timing = retain_timing_text(*saver_);
    const RetainTiming t = saver_->timing();
    const std::uint64_t failures = saver_->failures();
    const bool final_ok = stop_saver(rt);
    auto us = [](std::int64_t ns) { return std::to_string(ns / 1000); };
    retain_json_ = "{\"periodic_saves\": " + std::to_string(t.saves) + ", \"failures\": " + std::to_string(failures) +
                   ", \"final_save\": " + (final_ok ? "true" : "false") +
                   ", \"last_sequence\": " + std::to_string(store_->last_sequence()) +
                   ", \"save_duration_us\": {\"p50\": " + us(t.save_p50_ns) + ", \"p99\": " + us(t.save_p99_ns) +
                   ", \"max\": " + us(t.save_max_ns) + "}, \"late_snapshots\": " + std::to_string(t.late_snapshots) +
                   ", \"max_snapshot_lateness_us\": " + us(t.lateness_max_ns) +
                   ", \"thread\": \"" + (t.realtime_thread ? "SCHED_FIFO 1" : "normal") + "\"}";
    log("retain: saved to " + opts_.retain_file + ".a/.b, last sequence " + std::to_string(store_->last_sequence()) +
        "; periodic saves:" + timing);
  }
}

// The front end takes SIGINT/SIGTERM synchronously in its loop; threads started before it blocks
// them must not take them (the default action would end the process without a controlled stop).
static void block_signals() {
  sigset_t all;
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, nullptr);
}

// ----------------------------------------------------------------------------- commands
ControlReply Session::submit(Request& r) {
  std::unique_lock<std::mutex> l(m_);
  if (pending_) return {false, "busy: another command is being served"};
  pending_ = &r;
  pending_flag_ = true;
  if (!cv_.wait_for(l, std::chrono::seconds(10), [&] { return r.done || r.taken; })) {
    // The loop did not come round (it is shutting down): withdraw the command.
    pending_ = nullptr;
    pending_flag_ = false;
    return {false, "timed out: the runtime's loop did not serve the command"};
  }
  cv_.wait(l, [&] { return r.done; });  // taken: the loop finishes it whatever it takes
  return r.reply;
}

ControlReply Session::download(std::string bytes, std::string origin) {
  Request r{Kind::Download, "", std::nullopt, "", {}, false, false};
  try {
    r.image = check_app_image(std::move(bytes), std::move(origin));
  } catch (const AppRefused& e) {
    r.refused = e.what();
  }
  return submit(r);
}
ControlReply Session::rollback() {
  Request r{Kind::Rollback, "", std::nullopt, "", {}, false, false};
  return submit(r);
}
ControlReply Session::stop() {
  Request r{Kind::Stop, "", std::nullopt, "", {}, false, false};
  return submit(r);
}
ControlReply Session::start() {
  Request r{Kind::Start, "", std::nullopt, "", {}, false, false};
  return submit(r);
}
ControlReply Session::status() {
  Request r{Kind::Status, "", std::nullopt, "", {}, false, false};
  return submit(r);
}

ControlReply Session::read(std::string variable) {
  Request r{Kind::Read, std::move(variable), std::nullopt, "", {}, false, false};
  return submit(r);
}

void Session::poll(std::unique_ptr<HostedApplication>& app, std::unique_ptr<Runtime>& rt) {
  Request* r;
  {
    std::lock_guard<std::mutex> l(m_);
    if (!pending_flag_) return;
    r = pending_;
    r->taken = true;
  }
  cv_.notify_all();
  ControlReply reply;
  try {
    reply = serve(*r, app, rt);
  } catch (const std::exception& e) {
    reply = {false, e.what()};
  }
  if (r->kind != Kind::Read && r->kind != Kind::Status)
    log(std::string("control: ") + (reply.ok ? "ok " : "refused ") + reply.text);
  std::lock_guard<std::mutex> l(m_);
  r->reply = reply;
  r->done = true;
  pending_ = nullptr;
  pending_flag_ = false;
  cv_.notify_all();
}

ControlReply Session::serve(Request& r, std::unique_ptr<HostedApplication>& app, std::unique_ptr<Runtime>& rt) {
  const AppImage* current = current_image(*app);
  auto name_of = [](const AppImage& i) { return i.manifest.configuration + " (" + i.manifest.source_sha256.substr(0, 12) + ")"; };
  // A new program only while the machine cannot move: the program stopped, or it says so itself.
  auto refusal = [&]() -> std::string {
    if (stopped_) return "";
    if (auto own = app->download_refusal(rt->online())) return *own;  // e.g. the robot at rest
    if (opts_.download_permit.empty())
      return "the program is running: stop it first (command 'stop'; --download-permit VAR allows it at a standstill)";
    try {
      if (rt->online().get<bool>(opts_.download_permit)) return "";
    } catch (const std::exception& e) {
      return std::string("cannot read ") + opts_.download_permit + ": " + e.what();
    }
    return "the program is running and " + opts_.download_permit + " is FALSE (the machine is not at a standstill)";
  };
  switch (r.kind) {
    case Kind::Status: {
      std::string s = std::string("state=") + (stopped_ ? "stopped" : "running");
      if (current) s += " app=" + name_of(*current);
      s += " previous=" + (previous_ ? name_of(*previous_) : std::string("none"));
      s += " task_time_ns=" + std::to_string(rt->now_ns());
      if (saver_) s += retain_timing_text(*saver_);
      return {true, s};
    }
    case Kind::Read: return {true, rt->online().read_text(r.variable)};
    case Kind::Stop: {
      if (stopped_) return {true, "already stopped"};
      stop_saver(*rt);
      const ShutdownReport rep = rt->shutdown(stop_timeout_ns_);
      stop_report_ = rep;
      stopped_ = true;
      return {true, std::string("stopped: controlled stop ") + (rep.controlled_stop_done ? "done" : "timed out") +
                        ", outputs safe"};
    }
    case Kind::Start: {
      if (!stopped_) return {true, "already running"};
      if (!current) return {false, "a restart needs an application file"};
      const AppImage same = *current;
      const auto keep = previous_;
      ControlReply rep = swap(same, app, rt, "warm restart");
      previous_ = keep;  // a restart is no new application
      return rep;
    }
    case Kind::Download: {
      if (!r.refused.empty()) return {false, "bad application file: " + r.refused};
      const std::string why = refusal();
      if (!why.empty()) return {false, why};
      return swap(*r.image, app, rt, "download");
    }
    case Kind::Rollback: {
      if (!previous_) return {false, "no previous application to roll back to"};
      const std::string why = refusal();
      if (!why.empty()) return {false, why};
      const AppImage back = *previous_;
      return swap(back, app, rt, "rollback");
    }
  }
  return {false, "unknown command"};
}

ControlReply Session::swap(const AppImage& image, std::unique_ptr<HostedApplication>& app,
                           std::unique_ptr<Runtime>& rt, const char* what) {
  if (before_swap) before_swap();
  const bool was_running = !stopped_;
  const AppImage* cur = current_image(*app);
  std::optional<AppImage> old_image;
  if (cur) old_image = *cur;
  const std::string desc = image.manifest.configuration + " (" + image.manifest.source_sha256.substr(0, 12) + ")";
  RestoreResult res;
  if (dynamic_cast<FileApplication*>(app.get())) {
    // A plain file application: load it and build its runtime first, so that a program the runtime
    // cannot host is refused with the old one still running.
    auto next = std::make_unique<FileApplication>(image);
    auto next_rt = std::make_unique<Runtime>(*next, next->io_driver(), rt_options_);
    next_rt->set_plant(next->plant());
    // The old program ends at a cycle boundary: its controlled stop, tasks stopped, outputs safe.
    if (was_running) {
      stop_saver(*rt);
      rt->shutdown(stop_timeout_ns_);
    }
    // Warm start of the new program: its retained variables take the old values by name and type.
    res = restore_retain(capture_retain(rt->variables(), "", rt->now_ns()), next_rt->variables());
    rt.reset();
    app = std::move(next);
    rt = std::move(next_rt);
  } else {
    // A program hosted by an application (--app delta): the host side and its I/O driver stay, the
    // configuration under them is replaced.
    std::unique_ptr<Configuration> next = std::make_unique<LoadedConfiguration>(load_module(image));
    if (was_running) {
      stop_saver(*rt);
      rt->shutdown(stop_timeout_ns_);
    }
    const RetainCopy retained = capture_retain(rt->variables(), "", rt->now_ns());
    rt.reset();
    app->adopt_configuration(next);  // `next` now holds the previous configuration
    try {
      rt = std::make_unique<Runtime>(*app, app->io_driver(), rt_options_);
      app->prepare(*rt);  // the host side finds what it needs (the Delta host: G_HostStatus, the blocks)
    } catch (const std::exception& e) {
      rt.reset();
      app->adopt_configuration(next);  // back to the previous program, warm
      rt = std::make_unique<Runtime>(*app, app->io_driver(), rt_options_);
      rt->set_plant(app->plant());
      app->prepare(*rt);
      restore_retain(retained, rt->variables());
      start_saver(*rt, *app);
      if (started_realtime_ && was_running) rt->start();
      stopped_ = !was_running;
      return {false, std::string("the runtime cannot host ") + desc + ": " + e.what() + " (the previous program runs again)"};
    }
    rt->set_plant(app->plant());
    res = restore_retain(retained, rt->variables());
    adopted_hash_ = image.manifest.source_sha256;
    adopted_image_ = image;
  }
  if (old_image) previous_ = std::move(old_image);
  start_saver(*rt, *app);
  stopped_ = false;
  if (started_realtime_) rt->start();
  return {true, std::string(what) + ": running " + desc + ", warm start: restored=" + std::to_string(res.restored) +
                    " initialised=" + std::to_string(res.missing) + " dropped=" + std::to_string(res.dropped) +
                    (previous_ ? ", previous kept for rollback" : "")};
}

// ----------------------------------------------------------------------------- socket
void Session::control_loop() {
  block_signals();
  for (;;) {
    {
      std::lock_guard<std::mutex> l(m_);
      if (stop_control_) return;
    }
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const int c = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (c < 0) continue;
    std::string line;
    char ch;
    while (line.size() < 4096 && ::read(c, &ch, 1) == 1 && ch != '\n') line += ch;
    const std::size_t sp = line.find(' ');
    const std::string cmd = line.substr(0, sp), arg = sp == std::string::npos ? "" : line.substr(sp + 1);
    ControlReply rep;
    if (cmd == "status") rep = status();
    else if (cmd == "stop") rep = stop();
    else if (cmd == "start") rep = start();
    else if (cmd == "rollback") rep = rollback();
    else if (cmd == "read") rep = read(arg);
    else if (cmd == "download") {
      std::string bytes;
      FILE* f = std::fopen(arg.c_str(), "rb");
      if (!f) {
        rep = {false, "bad application file: cannot read '" + arg + "': " + std::strerror(errno)};
      } else {
        char buf[65536];
        std::size_t n;
        while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) bytes.append(buf, n);
        std::fclose(f);
        rep = download(std::move(bytes), arg);
      }
    } else {
      rep = {false, "unknown command '" + cmd + "' (status, read VAR, stop, start, download FILE, rollback)"};
    }
    const std::string out = (rep.ok ? "ok " : "refused ") + rep.text + "\n";
    (void)!::write(c, out.data(), out.size());
    ::close(c);
  }
}

}  // namespace deltaplc::runtime::cli
