// The front end's output and stop signals — see terminal.hpp.
#include "terminal.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace deltaplc::runtime::cli {

std::string flush_stdout() {
  // A write that failed earlier (a long text overflowing the buffer) left the stream bad and its
  // errno behind: keep that errno; otherwise clear it so that the flush's own error is the one seen.
  if (std::cout) errno = 0;
  std::cout.flush();
  const bool bad = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!bad) return "";
  return std::strerror(errno ? errno : EIO);
}

std::size_t terminal_width(int fd) {
  winsize ws{};
  if (ioctl(fd, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  if (const char* c = std::getenv("COLUMNS"))
    if (const int n = std::atoi(c); n > 0) return static_cast<std::size_t>(n);
  return 80;
}

namespace {

std::size_t display_width(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;  // UTF-8: count the first byte of each character
  return n;
}

}  // namespace

std::string fit_status(const std::string& line, std::size_t width) {
  std::string out;
  std::size_t pos = 0;
  while (pos < line.size()) {
    std::size_t end = line.find("  ", pos);
    if (end == std::string::npos) end = line.size();
    const std::string field = line.substr(pos, end - pos);
    pos = line.find_first_not_of(' ', end);
    if (pos == std::string::npos) pos = line.size();
    if (field.empty()) continue;
    const std::string next = out.empty() ? field : out + "  " + field;
    if (display_width(next) > width) break;
    out = next;
  }
  if (out.empty()) out = line.substr(0, width);  // not even the first field fits
  return out;
}

sigset_t stop_signal_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

StatusPrinter::StatusPrinter(bool json) : out_(json ? stderr : stdout), tty_(isatty(fileno(out_)) == 1) {}

bool StatusPrinter::show(const std::string& line) {
  if (line.empty()) return true;
  if (tty_) {
    const std::size_t w = terminal_width(fileno(out_));
    std::fprintf(out_, "\r\033[K%s", fit_status(line, w > 1 ? w - 1 : 1).c_str());
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  shown_ = true;
  return std::fflush(out_) == 0 && !std::ferror(out_);
}

void StatusPrinter::end() {
  if (tty_ && shown_) std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace deltaplc::runtime::cli
