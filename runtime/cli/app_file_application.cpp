#include "app_file_application.hpp"

namespace deltaplc::runtime::cli {

FileApplication::FileApplication(AppImage image) : image_(std::move(image)) {
  config_ = std::make_unique<LoadedConfiguration>(load_module(image_));
}

std::string FileApplication::summary_json(const Runtime&) {
  const AppManifest& m = image_.manifest;
  return "{\"file\": \"" + image_.origin + "\", \"configuration\": \"" + m.configuration + "\", \"source_sha256\": \"" +
         m.source_sha256 + "\", \"stc\": \"" + m.stc_version + "\", \"abi\": " + std::to_string(m.abi) + "}";
}

std::string FileApplication::summary_text(const Runtime&) {
  const AppManifest& m = image_.manifest;
  return "  application file " + image_.origin + ": CONFIGURATION " + m.configuration + ", sources sha256 " +
         m.source_sha256.substr(0, 16) + "..., stc " + m.stc_version + ", ABI " + std::to_string(m.abi) + "\n";
}

}  // namespace deltaplc::runtime::cli
