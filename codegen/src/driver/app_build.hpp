// `stc --app OUT.dplc FILES...`: one loadable application file from an ST project (a CONFIGURATION
// and its POUs) — the generated C++ and its ABI entry compiled to a shared object by $CXX (or c++),
// with the manifest (versions, source hash, task table, variable table, I/O image sizes) read back
// from the built object itself, framed by stc/app_file.hpp.
#pragma once
#include <string>
#include <vector>

#include "driver/pipeline.hpp"

namespace stc {

struct AppBuildOptions {
  std::string out;            // the .dplc file
  std::string configuration;  // --config NAME ("" = the only one)
  std::string stc_version;
  std::string support_dir;    // stc support headers (-I)
  std::string keep;           // keep the generated C++ and the .so here ("" = a temporary directory)
  bool line_directives = true;
};

// The SHA-256 of the sources as the runtime sees them: each file's length and bytes, in order.
std::string hash_sources(const std::vector<std::string>& files);

// Builds the file from a checked front end; prints errors on stderr; returns the exit status.
int build_app(const FrontEnd& fe, const std::vector<std::string>& files, const AppBuildOptions& opts);

}  // namespace stc
