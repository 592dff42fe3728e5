// `stc --app`, second half: load the built shared object, write the manifest from its own tables,
// frame it (stc/app_file.hpp). A translation unit of its own: it sees the support library's stc::
// types, which the compiler's stc:: types would clash with.
#include "driver/app_package.hpp"
#include "driver/files.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <stc/app_abi.hpp>
#include <stc/app_file.hpp>

namespace fs = std::filesystem;

namespace stc {

namespace {

// Image bytes a located variable needs ("QW1" -> output, 4), by the runtime's CODESYS addressing.
void note_address(const char* located, std::size_t (&area_bytes)[3]) {
  if (!located || !*located) return;
  const char area = located[0];
  const int a = area == 'I' ? 0 : area == 'Q' ? 1 : area == 'M' ? 2 : -1;
  if (a < 0 || !located[1]) return;
  const char size = located[1];
  const char* num = located + 2;
  std::size_t unit = 1;
  if (size == 'B') unit = 1;
  else if (size == 'W') unit = 2;
  else if (size == 'D') unit = 4;
  else if (size == 'L') unit = 8;
  else if (size >= '0' && size <= '9') num = located + 1;  // %IX is also spelled %I0.0
  const std::size_t n = std::strtoull(num, nullptr, 10);
  area_bytes[a] = std::max(area_bytes[a], (n + 1) * unit);
}

struct ManifestWriter {
  std::string prefix;
  std::vector<std::size_t> marks;
  int retain_depth = 0;
  std::string vars;
  std::size_t count = 0, retained = 0;
  std::size_t area_bytes[3] = {0, 0, 0};
};

void mw_push(ManifestWriter& w, const std::string& part) {
  w.marks.push_back(w.prefix.size());
  if (!part.empty() && part[0] != '[' && !w.prefix.empty()) w.prefix += '.';
  w.prefix += part;
}

}  // namespace

bool package_app(const std::string& so_path, const std::vector<std::string>& files, const std::string& out,
                 std::string& error) {
  auto fail = [&](const std::string& msg) {
    error = msg;
    return false;
  };
  void* handle = dlopen(so_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) return fail(std::string("cannot load the built application: ") + dlerror());
  auto fn = reinterpret_cast<stc_app_descriptor_fn>(dlsym(handle, "stc_app_descriptor"));
  const AppDescriptor* d = fn ? fn() : nullptr;
  if (!d || d->magic != kAppDescriptorMagic) {
    dlclose(handle);
    return fail("the built application has no valid stc_app_descriptor");
  }
  std::ostringstream m;
  m << "deltaplc-app " << kAppFileFormat << "\n";
  m << "abi " << d->abi_version << "\n";
  m << "stc " << d->stc_version << "\n";
#if defined(__x86_64__)
  m << "arch x86_64\n";
#elif defined(__aarch64__)
  m << "arch aarch64\n";
#else
  m << "arch unknown\n";
#endif
  m << "source_sha256 " << d->source_sha256 << "\n";
  m << "sources";
  for (const std::string& f : files) m << " " << fs::path(f).filename().string();
  m << "\nconfiguration " << d->configuration << "\n";
  for (std::size_t i = 0; i < d->task_count; ++i)
    m << "task " << d->tasks[i].name << " interval_ns=" << d->tasks[i].interval_ns << " priority=" << d->tasks[i].priority
      << " single=" << (d->tasks[i].single ? 1 : 0) << "\n";
  ManifestWriter w;
  AppVisitor v{&w,
               [](void* c, const VarRef* r) {
                 auto& w = *static_cast<ManifestWriter*>(c);
                 std::string name = w.prefix;
                 if (r->name && *r->name) name += (name.empty() ? "" : ".") + std::string(r->name);
                 w.vars += "var " + name + " " + r->iec_type + " " + (r->located && *r->located ? std::string("%") + r->located : "-") +
                           (w.retain_depth > 0 ? " retain" : "") + "\n";
                 ++w.count;
                 if (w.retain_depth > 0) ++w.retained;
                 note_address(r->located, w.area_bytes);
               },
               [](void* c, const char* n) { mw_push(*static_cast<ManifestWriter*>(c), n); },
               [](void* c, const char* n, const long long* idx, std::size_t k) {
                 auto& w = *static_cast<ManifestWriter*>(c);
                 std::string part = n ? n : "";
                 if (!part.empty() && !w.prefix.empty()) part = "." + part;
                 part += "[";
                 for (std::size_t i = 0; i < k; ++i) part += (i ? "," : "") + std::to_string(idx[i]);
                 w.marks.push_back(w.prefix.size());
                 w.prefix += part + "]";
               },
               [](void* c) {
                 auto& w = *static_cast<ManifestWriter*>(c);
                 if (w.marks.empty()) return;
                 w.prefix.resize(w.marks.back());
                 w.marks.pop_back();
               },
               [](void* c, bool begin) { static_cast<ManifestWriter*>(c)->retain_depth += begin ? 1 : -1; }};
  void* inst = d->create();
  if (!inst) {
    dlclose(handle);
    return fail("the built application could not create its configuration");
  }
  d->describe(inst, &v);
  d->destroy(inst);
  m << "io input_bytes=" << w.area_bytes[0] << " output_bytes=" << w.area_bytes[1] << " memory_bytes=" << w.area_bytes[2] << "\n";
  m << "variables " << w.count << " retained=" << w.retained << "\n";
  m << w.vars;
  const std::uint32_t abi = d->abi_version;
  dlclose(handle);

  std::ifstream in(so_path, std::ios::binary);
  std::ostringstream so;
  so << in.rdbuf();
  if (!in) return fail("cannot read " + so_path);
  const std::string file = pack_app_file(abi, m.str(), so.str());
  if (!write_atomically(out, file)) return fail("cannot write " + out + ": " + std::strerror(errno));
  return true;
}

}  // namespace stc
