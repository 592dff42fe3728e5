// deltaplc-runtime front end: what an application hosted by the command line provides on top of
// runtime::Application — its own options, its I/O driver and optionally a simulated plant — and
// the list of hosted applications (applications.cpp is the one place to register a new one).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "deltaplc/runtime/application.hpp"
#include "deltaplc/runtime/io.hpp"
#include "deltaplc/runtime/runtime.hpp"

namespace deltaplc::runtime::cli {

class HostedApplication : public Application {
 public:
  // Application-specific options (e.g. --io sim --pick ...); called before the command line is parsed.
  virtual void add_options(CommandLine&) {}
  // Called after parsing, before the runtime is built: the driver and plant must be ready then.
  virtual IoDriver& io_driver() { return null_driver_; }
  virtual SimulatedPlant* plant() { return nullptr; }
  // Whether its outputs command drives (the shutdown report says "drives disabled" only then).
  virtual bool has_drives() const { return true; }
  // After parsing, before the runtime is built: refuse (throw UsageError) every option value that
  // can be checked before anything moves.
  virtual void check_options() {}
  // After the runtime is built, before the first cycle (e.g. initial online writes).
  virtual void prepare(Runtime&) {}
  // `--app NAME --app-file FILE`: host the program loaded from FILE instead of the one linked in
  // (called before the runtime is built). False if this application cannot.
  // On true, `c` holds the configuration used before (nullptr: the linked one), so a caller can
  // swap back.
  virtual bool adopt_configuration(std::unique_ptr<Configuration>& c) { (void)c; return false; }
  // Whether a download may replace the running program now: nullopt = no opinion (the runtime's
  // rule: stopped, or --download-permit), "" = yes (e.g. the machine is at rest), else the reason.
  virtual std::optional<std::string> download_refusal(OnlineAccess&) { return std::nullopt; }

  // A one-line live status (--status-period); "" prints nothing. Called between cycles.
  virtual std::string status_line(const Runtime&) { return ""; }
  // The application's part of the end-of-run summary: a JSON value, and the same as text lines
  // ("  ...\n" each). Called after the shutdown.
  virtual std::string summary_json(const Runtime&) { return ""; }
  virtual std::string summary_text(const Runtime&) { return ""; }
  // The application has nothing left to do (e.g. its command sequence was refused): the front
  // end ends the run early, with the normal shutdown.
  virtual bool finished() const { return false; }
  // After the shutdown: why the stop that controlled_stop_done() confirmed was no controlled stop
  // (e.g. the PLC refused the stop command and the drives were cut while moving); "" = none.
  virtual std::string controlled_stop_problem() const { return ""; }
  // Exit status of a run that did not end in the runtime's fault state: 0, or 3 when the
  // application failed (e.g. the PLC refused the requested command).
  virtual int exit_status() const { return 0; }

 private:
  NullIoDriver null_driver_;
};

struct ApplicationEntry {
  const char* name;
  const char* summary;
  std::unique_ptr<HostedApplication> (*make)();
};

// The applications deltaplc-runtime can host; the first is the default.
const std::vector<ApplicationEntry>& hosted_applications();

}  // namespace deltaplc::runtime::cli
