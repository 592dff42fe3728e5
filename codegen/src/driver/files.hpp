// stc's driver: the file and process helpers its commands share (stc test, --plcopen-xml, -o, --app).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace stc {

// Writes `text` to a temporary file beside `path` and renames it over `path`, so that a reader never
// sees half a file. False (and no temporary left) when any step fails.
bool write_atomically(const std::filesystem::path& path, const std::string& text);

// Runs argv[0] (looked up in PATH) with the arguments and waits: its exit status, 128 + the signal
// that ended it, or 127 when it could not be started.
int run_command(const std::vector<std::string>& argv);

}  // namespace stc
