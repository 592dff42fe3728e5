// `stc --app`: emit, compile (-shared -fPIC -fvisibility=hidden), describe, pack.
#include "driver/app_build.hpp"
#include "driver/app_package.hpp"
#include "driver/files.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <stc/sha256.hpp>

#include "stage4_cpp/app_entry.hpp"
#include "stage4_cpp/emitter.hpp"

namespace fs = std::filesystem;

namespace stc {

namespace {

bool read_file(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return static_cast<bool>(in) || in.eof();
}

}  // namespace

std::string hash_sources(const std::vector<std::string>& files) {
  Sha256 h;
  for (const std::string& f : files) {
    std::string text;
    read_file(f, text);
    const std::string len = std::to_string(text.size()) + "\n";
    h.update(len);
    h.update(text);
  }
  return Sha256::hex(h.digest());
}

int build_app(const FrontEnd& fe, const std::vector<std::string>& files, const AppBuildOptions& o) {
  const bool temp = o.keep.empty();
  fs::path dir;
  if (temp) {
    char tmpl[] = "/tmp/stc-app-XXXXXX";
    if (!mkdtemp(tmpl)) {
      std::cerr << "stc: error: cannot create a temporary directory\n";
      return 1;
    }
    dir = tmpl;
  } else {
    dir = o.keep;
    fs::create_directories(dir);
  }
  auto fail = [&](const std::string& msg) {
    std::cerr << "stc: error: " << msg << "\n";
    if (temp) {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
    return 1;
  };

  EmitOptions eo;
  eo.ns = "stc_app";
  eo.header_name = "app.hpp";
  eo.line_directives = o.line_directives;
  AppEntryInfo info{o.stc_version, hash_sources(files), o.configuration};
  EmittedFile entry;
  std::string error;
  if (!emit_app_entry(fe.project, eo, info, entry, error)) return fail(error);
  for (const auto& f : emit_cpp(fe.project, fe.sm, eo))
    if (!write_atomically(dir / f.name, f.text)) return fail("cannot write " + (dir / f.name).string());
  if (!write_atomically(dir / entry.name, entry.text)) return fail("cannot write " + (dir / entry.name).string());

  const char* cxx = std::getenv("CXX");
  const fs::path so_path = dir / "app.so";
  std::vector<std::string> cmd = {cxx && *cxx ? cxx : "c++", "-std=c++17", "-O2", "-w", "-fno-finite-loops", "-fPIC", "-shared",
                                  "-fvisibility=hidden", "-fvisibility-inlines-hidden", "-I" + o.support_dir,
                                  "-I" + dir.string(), (dir / entry.name).string(), "-o", so_path.string()};
  if (const char* extra = std::getenv("STC_APP_CXXFLAGS")) {
    std::istringstream ss(extra);
    std::string flag;
    while (ss >> flag) cmd.insert(cmd.begin() + 1, flag);
  }
  if (run_command(cmd) != 0) return fail("the C++ compiler failed on the generated code (--keep DIR keeps it)");

  // The manifest comes from the built object: the tables the runtime will see.
  if (!package_app(so_path.string(), files, o.out, error)) return fail(error);
  if (temp) {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  return 0;
}

}  // namespace stc
