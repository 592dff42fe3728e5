// deltaplc-runtime front end: what it writes and the signals that end it — the live status line
// fitted to the terminal, checked writes to stdout, the stop signals.
#pragma once

#include <signal.h>

#include <cstddef>
#include <cstdio>
#include <string>

namespace deltaplc::runtime::cli {

// Exit status when stdout cannot be written (a closed pipe, a full disk); see --help.
constexpr int kExitOutput = 4;

// Flushes stdout (iostream and stdio): "" or why it cannot be written (EPIPE after `| head` —
// SIGPIPE is ignored —, ENOSPC on /dev/full).
std::string flush_stdout();

// The visible width of the terminal on fd (TIOCGWINSZ, asked at every update so that a resize
// takes effect), else $COLUMNS, else 80.
std::size_t terminal_width(int fd);

// The fields of a status line (separated by two spaces, most important first) that fit in
// `width` columns: whole fields only, never a wrapped line.
std::string fit_status(const std::string& line, std::size_t width);

// The live status line: redrawn in place on a terminal, cut to its width (one column to spare so
// the cursor never wraps); one plain line per update otherwise (stderr when stdout carries the
// JSON summary).
class StatusPrinter {
 public:
  explicit StatusPrinter(bool json);
  bool show(const std::string& line);  // false when the output cannot be written
  void end();

 private:
  std::FILE* out_;
  bool tty_;
  bool shown_ = false;
};

// SIGINT (Ctrl-C), SIGTERM (kill, systemd) and SIGHUP (the terminal closed): each ends the run with
// the controlled stop.
sigset_t stop_signal_set();
const char* signal_name(int sig);  // "SIGINT", "SIGTERM", "SIGHUP"

}  // namespace deltaplc::runtime::cli
