// Subcommands whose work is host-side Python (host_ui/deltaplc_hmi: the gateway, the download
// sender) run it with the build's venv interpreter and the lcm-gen bindings on PYTHONPATH.
#pragma once

#include <string>
#include <vector>

namespace deltaplc::cli {

/// Replaces this process by `venv-python -m MODULE ARGS...`; returns (kExitInternal, after a message
/// naming WHO) only if the interpreter cannot be run.
int exec_host_python(const char* who, const char* module, const std::vector<std::string>& args);

}  // namespace deltaplc::cli
