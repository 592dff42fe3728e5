// The loadable-application file (`stc --app OUT.dplc`, `deltaplc-runtime --app-file OUT.dplc`):
// a 64-byte header, a text manifest and the ELF shared object, all little-endian:
//
//   0   8  magic "DPLC-APP"
//   8   4  format version (kAppFileFormat)
//   12  4  ABI version of the shared object (stc::kAppAbiVersion)
//   16  2  ELF e_machine of the shared object (62 = x86-64, 183 = AArch64)
//   18  1  ELF class (1 = 32-bit, 2 = 64-bit)
//   19  1  0
//   20  4  manifest bytes M
//   24  8  shared-object bytes P
//   32 32  SHA-256 of bytes 0..31, the manifest and the shared object
//   64  M  manifest: UTF-8 lines "key value ..." (runtime/README.md lists them)
//   64+M P the shared object (exports stc_app_descriptor, stc/app_abi.hpp)
//
// Header-only so that the writer (stc) and the reader (runtime/loader) share one definition.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "stc/sha256.hpp"

namespace stc {

inline constexpr char kAppFileMagic[8] = {'D', 'P', 'L', 'C', '-', 'A', 'P', 'P'};
inline constexpr std::uint32_t kAppFileFormat = 1;
inline constexpr std::size_t kAppFileHeaderBytes = 64;

struct AppFileHeader {
  std::uint32_t format = 0;
  std::uint32_t abi = 0;
  std::uint16_t elf_machine = 0;
  std::uint8_t elf_class = 0;
  std::uint32_t manifest_bytes = 0;
  std::uint64_t payload_bytes = 0;
};

namespace app_file_detail {
inline void put(std::string& s, std::size_t at, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) s[at + i] = static_cast<char>((v >> (8 * i)) & 0xff);
}
inline std::uint64_t get(std::string_view s, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}
inline std::string digest(std::string_view file) {  // over bytes 0..31 and everything after the header
  Sha256 h;
  h.update(file.substr(0, 32));
  h.update(file.substr(kAppFileHeaderBytes));
  const auto d = h.digest();
  return std::string(reinterpret_cast<const char*>(d.data()), d.size());
}
}  // namespace app_file_detail

// The ELF identification of a shared object: e_machine and class; false if it is no ELF file.
inline bool elf_identity(std::string_view so, std::uint16_t& machine, std::uint8_t& cls) {
  if (so.size() < 20 || so.substr(0, 4) != std::string_view("\x7f" "ELF", 4)) return false;
  cls = static_cast<std::uint8_t>(so[4]);
  machine = static_cast<std::uint16_t>(app_file_detail::get(so, 18, 2));
  return true;
}

inline std::string pack_app_file(std::uint32_t abi, std::string_view manifest, std::string_view so) {
  using namespace app_file_detail;
  std::uint16_t machine = 0;
  std::uint8_t cls = 0;
  elf_identity(so, machine, cls);
  std::string f(kAppFileHeaderBytes, '\0');
  std::memcpy(&f[0], kAppFileMagic, 8);
  put(f, 8, kAppFileFormat, 4);
  put(f, 12, abi, 4);
  put(f, 16, machine, 2);
  put(f, 18, cls, 1);
  put(f, 20, manifest.size(), 4);
  put(f, 24, so.size(), 8);
  f.append(manifest);
  f.append(so);
  const std::string d = digest(f);
  std::memcpy(&f[32], d.data(), 32);
  return f;
}

// Checks the framing and the digest. On failure returns false and says why in `error`
// ("truncated ...", "corrupt ...", "not a deltaplc application file").
inline bool parse_app_file(std::string_view f, AppFileHeader& h, std::string_view& manifest, std::string_view& so,
                           std::string& error) {
  using namespace app_file_detail;
  if (f.size() < 8 || std::memcmp(f.data(), kAppFileMagic, 8) != 0) {
    error = f.size() < 8 ? "truncated (shorter than the file header) or not a deltaplc application file"
                         : "not a deltaplc application file (bad magic)";
    return false;
  }
  if (f.size() < kAppFileHeaderBytes) {
    error = "truncated: " + std::to_string(f.size()) + " bytes, shorter than the 64-byte header";
    return false;
  }
  h.format = static_cast<std::uint32_t>(get(f, 8, 4));
  h.abi = static_cast<std::uint32_t>(get(f, 12, 4));
  h.elf_machine = static_cast<std::uint16_t>(get(f, 16, 2));
  h.elf_class = static_cast<std::uint8_t>(get(f, 18, 1));
  h.manifest_bytes = static_cast<std::uint32_t>(get(f, 20, 4));
  h.payload_bytes = get(f, 24, 8);
  const std::uint64_t want = kAppFileHeaderBytes + std::uint64_t(h.manifest_bytes) + h.payload_bytes;
  if (h.payload_bytes > (std::uint64_t(1) << 40) || f.size() < want) {
    error = "truncated: " + std::to_string(f.size()) + " bytes, the header announces " + std::to_string(want);
    return false;
  }
  if (f.size() > want) {
    error = "corrupt: " + std::to_string(f.size() - want) + " bytes after the announced end";
    return false;
  }
  if (digest(f) != f.substr(32, 32)) {
    error = "corrupt: the SHA-256 of the file does not match its header";
    return false;
  }
  manifest = f.substr(kAppFileHeaderBytes, h.manifest_bytes);
  so = f.substr(kAppFileHeaderBytes + h.manifest_bytes);
  return true;
}

}  // namespace stc
