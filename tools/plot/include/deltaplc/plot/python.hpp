// deltaplc::plot — runs the host tools' Python helpers (matplotlib figures, the TOPP-RA bound) with the
// pinned interpreter: $DELTAPLC_PYTHON if set, else the build's venv (requirements.txt, `make deps`).
// No shell is involved: the arguments go to the interpreter as they are.
#pragma once

#include <string>
#include <vector>

namespace deltaplc::plot {

/// The interpreter used (DELTAPLC_PYTHON or the build's venv).
[[nodiscard]] std::string python_interpreter();
/// Absolute path of a script below the source tree's tools/ folder, e.g. "deltaplc/toppra_bound.py".
[[nodiscard]] std::string tools_script(const std::string& relative);

/// Runs `python SCRIPT ARGS...`, stdout into *out (when given), stderr passed through.
/// Returns "" on exit status 0, else a sentence saying what failed.
[[nodiscard]] std::string run_python(const std::string& script, const std::vector<std::string>& args,
                                     std::string* out = nullptr);

/// `python deltaplc_plot.py SUBCOMMAND ARGS...` (see that script's --help).
[[nodiscard]] std::string run_plot(const std::vector<std::string>& args);

}  // namespace deltaplc::plot
