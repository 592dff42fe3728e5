#include "command_line.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "deltaplc/runtime/runtime.hpp"

namespace deltaplc::runtime::cli {

void CommandLine::add_flag(const std::string& name, const std::string& help, std::function<void()> on) {
  options_.push_back({name, "", help, false, [on](const std::string&) { on(); }});
}

void CommandLine::add_option(const std::string& name, const std::string& arg, const std::string& help, Handler on) {
  options_.push_back({name, arg, help, true, std::move(on)});
}

void CommandLine::add_section(const std::string& title) {
  Option o{title, "", "", false, nullptr};
  o.heading = true;
  options_.push_back(o);
}

const CommandLine::Option* CommandLine::find(const std::string& name) const {
  for (const Option& o : options_)
    if (!o.heading && o.name == name) return &o;
  return nullptr;
}

void CommandLine::parse(int argc, char** argv) const {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "' (options start with --)");
    std::string name = a.substr(2), value;
    bool has_value = false;
    const std::size_t eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    }
    const Option* o = find(name);
    if (!o) throw UsageError("unknown option --" + name + " (see --help)");
    if (o->takes_value && !has_value) {
      if (i + 1 >= argc) throw UsageError("--" + name + " needs a value (" + o->arg + ")");
      value = argv[++i];
    } else if (!o->takes_value && has_value) {
      throw UsageError("--" + name + " takes no value");
    }
    try {
      o->on(value);
    } catch (const UsageError& e) {
      // a message that names its option already stands alone
      if (std::string(e.what()).rfind("--", 0) == 0) throw;
      throw UsageError("--" + name + " " + value + ": " + e.what());
    } catch (const std::exception& e) {
      throw UsageError("--" + name + " " + value + ": " + e.what());
    }
  }
}

std::string CommandLine::help() const {
  std::size_t width = 0;
  for (const Option& o : options_)
    if (!o.heading) width = std::max(width, o.name.size() + (o.takes_value ? o.arg.size() + 1 : 0));
  std::string s;
  for (const Option& o : options_) {
    if (o.heading) {
      s += "\n" + o.name + ":\n";
      continue;
    }
    std::string left = "--" + o.name + (o.takes_value ? " " + o.arg : "");
    s += "  " + left + std::string(width + 4 - left.size() + 2, ' ');
    // indent continuation lines of the help text
    for (char c : o.help) {
      s += c;
      if (c == '\n') s += std::string(width + 8, ' ');
    }
    s += "\n";
  }
  return s;
}

std::int64_t duration_in(const std::string& v, std::int64_t min_ns, std::int64_t max_ns) {
  std::int64_t ns = 0;
  try {
    ns = parse_duration(v);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  if (ns < min_ns || ns > max_ns)
    throw UsageError("'" + v + "' is outside " + format_duration(min_ns) + " .. " + format_duration(max_ns));
  return ns;
}

double finite_number(const std::string& v) {
  const char* s = v.c_str();
  char* end = nullptr;
  const double x = std::strtod(s, &end);
  if (v.empty() || end == s || *end != '\0') throw UsageError("'" + v + "' is not a number");
  if (!std::isfinite(x)) throw UsageError("'" + v + "' is not a finite number");
  return x;
}

double finite_seconds(const std::string& v) {
  const char* s = v.c_str();
  char* end = nullptr;
  std::strtod(s, &end);
  if (!v.empty() && end != s && *end == '\0') return finite_number(v);
  try {
    return static_cast<double>(parse_duration(v)) * 1e-9;
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
}

}  // namespace deltaplc::runtime::cli
