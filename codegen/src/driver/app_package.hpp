// `stc --app`: the built shared object -> the application file (manifest + framing). See app_build.hpp.
#pragma once
#include <string>
#include <vector>

namespace stc {

// Loads so_path, describes it into the manifest and writes the framed file to `out` atomically.
bool package_app(const std::string& so_path, const std::vector<std::string>& files, const std::string& out,
                 std::string& error);

}  // namespace stc
