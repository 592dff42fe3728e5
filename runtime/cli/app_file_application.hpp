// deltaplc-runtime front end: an application loaded from a file built by `stc --app`
// (runtime/loader), hosted without any of its code linked into the runtime. No I/O driver of its
// own (the front end's --io none); inputs come through online access (--set/--force, the control
// socket's peers); the safe outputs are all zero.
#pragma once

#include <memory>
#include <string>

#include "deltaplc/runtime/loader.hpp"
#include "hosted_application.hpp"

namespace deltaplc::runtime::cli {

class FileApplication final : public HostedApplication {
 public:
  // Loads the module (throws AppRefused); `image` is kept for a later warm restart or rollback.
  explicit FileApplication(AppImage image);
  Configuration& configuration() override { return *config_; }
  const AppImage& image() const noexcept { return image_; }
  const AppManifest& manifest() const noexcept { return image_.manifest; }
  std::string summary_json(const Runtime&) override;
  std::string summary_text(const Runtime&) override;
  // A user's program without an I/O driver of its own: its safe outputs are all zero, no drives.
  bool has_drives() const override { return false; }

 private:
  AppImage image_;
  std::unique_ptr<LoadedConfiguration> config_;
};

}  // namespace deltaplc::runtime::cli
