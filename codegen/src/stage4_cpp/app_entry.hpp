// Stage 4, loadable applications (`stc --app`): the translation unit that exports a CONFIGURATION
// through the C ABI of stc/app_abi.hpp (one `stc_app_descriptor` symbol) for deltaplc-runtime.
#pragma once
#include <string>

#include "stage3_sema/sema.hpp"
#include "stage4_cpp/emitter.hpp"

namespace stc {

struct AppEntryInfo {
  std::string stc_version;
  std::string source_sha256;
  std::string configuration;  // which CONFIGURATION; "" = the only one
};

// The entry .cpp (includes opts.header_name). Returns false with `error` set when the project has
// no CONFIGURATION, or several and none is named, or the named one does not exist.
bool emit_app_entry(const Project& project, const EmitOptions& opts, const AppEntryInfo& info, EmittedFile& out,
                    std::string& error);

}  // namespace stc
