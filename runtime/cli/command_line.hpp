// deltaplc-runtime front end: a small long-option parser that applications can extend.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace deltaplc::runtime::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CommandLine {
 public:
  using Handler = std::function<void(const std::string& value)>;

  // --name (no value)
  void add_flag(const std::string& name, const std::string& help, std::function<void()> on);
  // --name VALUE or --name=VALUE; the handler may throw (its message is reported with the option)
  void add_option(const std::string& name, const std::string& arg, const std::string& help, Handler on);
  void add_section(const std::string& title);  // a heading in the help text

  // Parses argv[1..]; throws UsageError for an unknown option, a missing value or a rejected value.
  void parse(int argc, char** argv) const;
  std::string help() const;

 private:
  struct Option {
    std::string name, arg, help;
    bool takes_value;
    Handler on;
    bool heading = false;
  };
  const Option* find(const std::string& name) const;
  std::vector<Option> options_;
};

// Option values, checked before anything starts (each throws UsageError with the reason):
// a duration ("20s", "500ms", "T#1m") within [min_ns, max_ns] — 0, negative, out-of-range and
// malformed values are refused with both bounds named;
std::int64_t duration_in(const std::string& v, std::int64_t min_ns, std::int64_t max_ns);
// a finite number using the whole text ("0.3", "-1e-3"; "nan", "inf", "1e999", "3x" refused);
double finite_number(const std::string& v);
// seconds as a plain finite number ("0.3") or as a duration ("300ms").
double finite_seconds(const std::string& v);

}  // namespace deltaplc::runtime::cli
