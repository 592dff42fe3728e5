// deltaplc-runtime: loadable applications (runtime/README.md, "Loadable applications"). An
// application file built by `stc --app` is checked — framing, SHA-256, format, ABI, architecture —
// before a byte of it runs; then its shared object is loaded from a private copy in memory (every
// load is a fresh copy with freshly initialised globals; the file on disk may be replaced
// meanwhile) and cross-checked against its manifest.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <stc/app_abi.hpp>

#include "deltaplc/runtime/configuration.hpp"

namespace deltaplc::runtime {

// An application file refused, with the reason ("truncated: ...", "wrong ABI ...", ...).
class AppRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct AppManifest {
  std::string stc_version, arch, source_sha256, configuration, sources;
  std::uint32_t abi = 0;
  std::vector<TaskSpec> tasks;  // as the manifest lists them (trigger: nullptr)
  std::size_t input_bytes = 0, output_bytes = 0, memory_bytes = 0;
  std::size_t variables = 0, retained = 0;
};

// The checked contents of a file (nothing loaded yet). Throws AppRefused.
struct AppImage {
  std::string bytes;   // the whole file
  std::string origin;  // path or "download"
  AppManifest manifest;
};
AppImage check_app_image(std::string bytes, std::string origin);
AppImage read_app_file(const std::string& path);  // + "cannot read" as AppRefused

// A loaded shared object (dlclose when the last configuration using it is gone).
class LoadedModule {
 public:
  ~LoadedModule();
  const stc::AppDescriptor& descriptor() const noexcept { return *desc_; }
  const AppManifest& manifest() const noexcept { return manifest_; }

 private:
  friend std::shared_ptr<LoadedModule> load_module(const AppImage&);
  void* handle_ = nullptr;
  const stc::AppDescriptor* desc_ = nullptr;
  AppManifest manifest_;
};
// Loads the image's shared object and checks its descriptor against the manifest. Throws AppRefused.
std::shared_ptr<LoadedModule> load_module(const AppImage& image);

// The runtime's Configuration over a loaded module: one instance, created here.
class LoadedConfiguration final : public Configuration {
 public:
  explicit LoadedConfiguration(std::shared_ptr<LoadedModule> module);
  ~LoadedConfiguration() override;
  std::vector<TaskSpec> tasks() const override;
  void run_task(std::size_t index) override;  // task clock in (iec::now()), fault record out
  void describe(VariableTableBuilder& v) override;
  const LoadedModule& module() const noexcept { return *module_; }

 private:
  std::shared_ptr<LoadedModule> module_;
  void* instance_ = nullptr;
};

}  // namespace deltaplc::runtime
