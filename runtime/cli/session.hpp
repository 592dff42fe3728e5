// deltaplc-runtime front end: what the command line adds around one Runtime for a soft PLC that
// runs downloaded programs — the application file (--app-file), RETAIN (--retain-file: warm start,
// periodic saves, final save; --cold), and the control interface (--control SOCKET): stop, start,
// download, rollback, status. The front end calls attach() after building the runtime, poll()
// between cycles (it may swap the application and the runtime) and finish() after the shutdown.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "app_file_application.hpp"
#include "command_line.hpp"
#include "deltaplc/runtime/retain.hpp"
#include "deltaplc/runtime/runtime.hpp"
#include "hosted_application.hpp"

namespace deltaplc::runtime::cli {

struct SessionOptions {
  std::string app_file;
  std::string retain_file;
  std::int64_t retain_period_ns = 100'000'000;
  std::int64_t retain_split_delay_ns = 0;  // fault injection for the power-cut tests
  bool retain_trace = false;               // a stderr line per save (the power-cut campaign)
  bool cold = false;
  std::string control_socket;
  std::string download_permit;  // a BOOL variable: TRUE = downloads accepted while running
};

void add_session_options(CommandLine& cl, SessionOptions& o);
std::string preselect_app_file(int argc, char** argv);  // --app-file's value before the full parse
bool app_option_given(int argc, char** argv);            // an explicit --app

// The reply of a control command: ok or refused, with a one-line text.
struct ControlReply {
  bool ok = false;
  std::string text;
};

class Session {
 public:
  Session(SessionOptions o, RuntimeOptions rt_options, std::int64_t stop_timeout_ns);
  ~Session();

  // Loads --app-file (throws AppRefused).
  std::unique_ptr<HostedApplication> load_initial();
  // `--app NAME --app-file FILE`: FILE's program hosted by the application NAME (its host side and
  // I/O driver). Throws AppRefused, or std::runtime_error when NAME cannot host a loaded program.
  void adopt_into(HostedApplication& app);
  // After the runtime is built, before its first cycle: warm/cold start, saver, control socket.
  // Throws std::runtime_error (e.g. the socket cannot be bound).
  void attach(Runtime& rt, HostedApplication& app);
  // Between cycles, from the thread that runs the loop: serves pending control commands. May
  // replace app and rt (a download or rollback); `realtime_running` says whether rt was started.
  void poll(std::unique_ptr<HostedApplication>& app, std::unique_ptr<Runtime>& rt);
  bool stopped() const noexcept { return stopped_; }
  // The shutdown report of the 'stop' command (the front end does not shut a stopped runtime down twice).
  const ShutdownReport& stop_report() const noexcept { return stop_report_; }
  // After the runtime's shutdown: the final retain save; stops the control socket.
  void finish(Runtime& rt);
  // After finish(): the RETAIN figures for the JSON summary (a JSON object), "" without --retain-file.
  const std::string& retain_json() const noexcept { return retain_json_; }
  bool file_backed() const noexcept { return !opts_.app_file.empty(); }
  // Called from poll() before a download or rollback touches the running runtime (the LCM bridge
  // lets go of it here; the front end restarts it on whatever runtime poll() leaves).
  std::function<void()> before_swap;

  // The transport-agnostic API (the socket and, later, LCM call these; thread-safe, blocking until
  // the loop has served the command, at most 10 s).
  ControlReply download(std::string bytes, std::string origin);
  ControlReply rollback();
  ControlReply stop();
  ControlReply start();
  ControlReply status();
  ControlReply read(std::string variable);  // the value as text (online access), for HMIs and tests

 private:
  enum class Kind { Download, Rollback, Stop, Start, Status, Read };
  struct Request {
    Kind kind;
    std::string variable;                  // Read
    std::optional<AppImage> image;         // Download: checked by the caller's thread
    std::string refused;                   // Download: why the file was refused before loading
    ControlReply reply;
    bool done = false;
    bool taken = false;  // the loop is serving it (the caller must wait for done)
  };
  ControlReply submit(Request& r);
  ControlReply serve(Request& r, std::unique_ptr<HostedApplication>& app, std::unique_ptr<Runtime>& rt);
  ControlReply swap(const AppImage& next, std::unique_ptr<HostedApplication>& app, std::unique_ptr<Runtime>& rt,
                    const char* what);
  const AppImage* current_image(const HostedApplication& app) const;
  void start_saver(Runtime& rt, const HostedApplication& app);
  bool stop_saver(Runtime& rt);  // false: the final save failed (logged)
  std::string program_hash(const Runtime& rt, const HostedApplication& app) const;
  void control_loop();
  void log(const std::string& s) const;

  SessionOptions opts_;
  RuntimeOptions rt_options_;
  std::int64_t stop_timeout_ns_;
  std::unique_ptr<RetainStore> store_;
  std::unique_ptr<RetainSaver> saver_;
  std::optional<AppImage> previous_;
  std::string adopted_hash_;  // adopt_into: the loaded program's source hash
  std::optional<AppImage> adopted_image_;  // and its file
  bool stopped_ = false;
  ShutdownReport stop_report_;
  bool started_realtime_ = false;
  std::string retain_json_;

  std::mutex m_;
  std::condition_variable cv_;
  Request* pending_ = nullptr;
  bool pending_flag_ = false;
  int listen_fd_ = -1;
  bool stop_control_ = false;
  std::thread control_;
};

}  // namespace deltaplc::runtime::cli
