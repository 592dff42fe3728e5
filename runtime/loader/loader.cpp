// deltaplc-runtime: application files -> checked image -> memfd + dlopen -> Configuration.
#include "deltaplc/runtime/loader.hpp"

#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <stc/app_file.hpp>

#include "deltaplc/runtime/variables.hpp"

namespace deltaplc::runtime {

namespace {

#if defined(__x86_64__)
constexpr std::uint16_t kHostMachine = EM_X86_64;
constexpr const char* kHostArch = "x86_64";
#elif defined(__aarch64__)
constexpr std::uint16_t kHostMachine = EM_AARCH64;
constexpr const char* kHostArch = "aarch64";
#else
constexpr std::uint16_t kHostMachine = 0;
constexpr const char* kHostArch = "unknown";
#endif
constexpr std::uint8_t kHostClass = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;

std::string machine_name(std::uint16_t m) {
  switch (m) {
    case EM_X86_64: return "x86_64";
    case EM_AARCH64: return "aarch64";
    case EM_386: return "i386";
    case EM_ARM: return "arm";
    case EM_RISCV: return "riscv";
    default: return "ELF machine " + std::to_string(m);
  }
}

std::string field(const std::string& line, const std::string& key) {  // "key=value" in a line
  const std::size_t p = line.find(" " + key + "=");
  if (p == std::string::npos) return "";
  const std::size_t b = p + key.size() + 2;
  return line.substr(b, line.find(' ', b) - b);
}

AppManifest parse_manifest(std::string_view text) {
  AppManifest m;
  std::istringstream in{std::string(text)};
  std::string line;
  bool magic = false;
  while (std::getline(in, line)) {
    const std::size_t sp = line.find(' ');
    const std::string key = line.substr(0, sp), rest = sp == std::string::npos ? "" : line.substr(sp + 1);
    try {
      if (key == "deltaplc-app") magic = true;
      else if (key == "abi") m.abi = static_cast<std::uint32_t>(std::stoul(rest));
      else if (key == "stc") m.stc_version = rest;
      else if (key == "arch") m.arch = rest;
      else if (key == "source_sha256") m.source_sha256 = rest;
      else if (key == "configuration") m.configuration = rest;
      else if (key == "sources") m.sources = rest;
      else if (key == "task") {
        TaskSpec t;
        t.name = rest.substr(0, rest.find(' '));
        t.interval_ns = std::stoll(field(line, "interval_ns"));
        t.priority = std::stoi(field(line, "priority"));
        t.single = field(line, "single") == "1";
        m.tasks.push_back(t);
      } else if (key == "io") {
        m.input_bytes = std::stoul(field(line, "input_bytes"));
        m.output_bytes = std::stoul(field(line, "output_bytes"));
        m.memory_bytes = std::stoul(field(line, "memory_bytes"));
      } else if (key == "variables") {
        m.variables = std::stoul(rest);
        m.retained = std::stoul(field(line, "retained"));
      }
    } catch (const std::exception&) {
      throw AppRefused("corrupt manifest line '" + line + "'");
    }
  }
  if (!magic) throw AppRefused("corrupt: the manifest does not start with 'deltaplc-app'");
  return m;
}

}  // namespace

AppImage check_app_image(std::string bytes, std::string origin) {
  stc::AppFileHeader h;
  std::string_view manifest, so;
  std::string error;
  if (!stc::parse_app_file(bytes, h, manifest, so, error)) throw AppRefused(error);
  if (h.format != stc::kAppFileFormat)
    throw AppRefused("file format " + std::to_string(h.format) + ", this runtime reads format " +
                     std::to_string(stc::kAppFileFormat));
  if (h.abi != stc::kAppAbiVersion)
    throw AppRefused("wrong ABI: the application was built for ABI " + std::to_string(h.abi) +
                     ", this runtime has ABI " + std::to_string(stc::kAppAbiVersion) + " (rebuild it with this stc)");
  std::uint16_t machine = 0;
  std::uint8_t cls = 0;
  if (!stc::elf_identity(so, machine, cls)) throw AppRefused("corrupt: the payload is no ELF shared object");
  if (machine != h.elf_machine || cls != h.elf_class)
    throw AppRefused("corrupt: the header's architecture does not match the shared object's ELF header");
  if (machine != kHostMachine || cls != kHostClass)
    throw AppRefused("wrong architecture: the application was built for " + machine_name(machine) +
                     (cls == ELFCLASS32 ? " (32-bit)" : "") + ", this runtime runs on " + kHostArch);
  AppImage img;
  img.manifest = parse_manifest(manifest);
  if (img.manifest.abi != h.abi) throw AppRefused("corrupt: the manifest's ABI differs from the header's");
  img.bytes = std::move(bytes);
  img.origin = std::move(origin);
  return img;
}

AppImage read_app_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AppRefused("cannot read '" + path + "': " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return check_app_image(ss.str(), path);
}

LoadedModule::~LoadedModule() {
  if (handle_) dlclose(handle_);
}

std::shared_ptr<LoadedModule> load_module(const AppImage& image) {
  stc::AppFileHeader h;
  std::string_view manifest, so;
  std::string error;
  if (!stc::parse_app_file(image.bytes, h, manifest, so, error)) throw AppRefused(error);
  // dlopen needs a path, and a name it has not seen: glibc hands back an already loaded object of
  // the same name (a fixed /proc/self/fd/N would return the previous application). A unique file in
  // memory (/dev/shm, else $TMPDIR or /tmp), removed right after the load: every load is a fresh
  // copy with freshly initialised globals.
  std::string path;
  int fd = -1;
  const char* tmpdir = std::getenv("TMPDIR");
  for (const char* dir : {"/dev/shm", tmpdir, "/tmp"}) {
    if (!dir || !*dir) continue;
    path = std::string(dir) + "/deltaplc-app-XXXXXX";
    fd = ::mkostemp(path.data(), O_CLOEXEC);
    if (fd >= 0) break;
  }
  if (fd < 0) throw AppRefused(std::string("cannot stage the shared object: ") + std::strerror(errno));
  std::size_t off = 0;
  while (off < so.size()) {
    const ssize_t n = ::write(fd, so.data() + off, so.size() - off);
    if (n <= 0) {
      ::close(fd);
      ::unlink(path.c_str());
      throw AppRefused("cannot stage the shared object: " + std::string(std::strerror(errno)));
    }
    off += static_cast<std::size_t>(n);
  }
  ::close(fd);
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  ::unlink(path.c_str());
  if (!handle) throw AppRefused(std::string("the shared object does not load: ") + dlerror());
  auto module = std::shared_ptr<LoadedModule>(new LoadedModule());
  module->handle_ = handle;
  module->manifest_ = image.manifest;
  auto fn = reinterpret_cast<stc_app_descriptor_fn>(dlsym(handle, "stc_app_descriptor"));
  if (!fn) throw AppRefused("the shared object exports no stc_app_descriptor");
  const stc::AppDescriptor* d = fn();
  if (!d || d->magic != stc::kAppDescriptorMagic) throw AppRefused("the shared object's descriptor is invalid");
  if (d->abi_version != stc::kAppAbiVersion)
    throw AppRefused("wrong ABI: the shared object has ABI " + std::to_string(d->abi_version) + ", this runtime " +
                     std::to_string(stc::kAppAbiVersion));
  const AppManifest& m = image.manifest;
  if (m.source_sha256 != d->source_sha256)
    throw AppRefused("hash mismatch: the manifest says sources " + m.source_sha256 + ", the shared object " +
                     d->source_sha256);
  if (m.configuration != d->configuration || m.tasks.size() != d->task_count)
    throw AppRefused("the manifest's configuration or task table differs from the shared object's");
  for (std::size_t i = 0; i < d->task_count; ++i)
    if (m.tasks[i].name != d->tasks[i].name || m.tasks[i].interval_ns != d->tasks[i].interval_ns ||
        m.tasks[i].priority != d->tasks[i].priority)
      throw AppRefused("task " + m.tasks[i].name + ": the manifest differs from the shared object");
  module->desc_ = d;
  return module;
}

LoadedConfiguration::LoadedConfiguration(std::shared_ptr<LoadedModule> module) : module_(std::move(module)) {
  instance_ = module_->descriptor().create();
  if (!instance_) throw AppRefused("the application could not create its configuration (out of memory)");
}

LoadedConfiguration::~LoadedConfiguration() {
  if (instance_) module_->descriptor().destroy(instance_);
}

std::vector<TaskSpec> LoadedConfiguration::tasks() const {
  const stc::AppDescriptor& d = module_->descriptor();
  std::vector<TaskSpec> t;
  for (std::size_t i = 0; i < d.task_count; ++i)
    t.push_back({d.tasks[i].name, d.tasks[i].interval_ns, d.tasks[i].priority, d.tasks[i].single, d.tasks[i].trigger});
  return t;
}

void LoadedConfiguration::run_task(std::size_t index) {
  iec::FaultState faults{iec::Fault::None, 0u, nullptr, 0};
  module_->descriptor().run_task(instance_, index, iec::now().ns, &faults);
  if (faults.first != iec::Fault::None) iec::fault_state() = faults;  // the runtime reads the host's record
}

void LoadedConfiguration::describe(VariableTableBuilder& b) {
  stc::AppVisitor v{&b,
                    [](void* c, const stc::VarRef* r) { static_cast<VariableTableBuilder*>(c)->var(*r); },
                    [](void* c, const char* n) { static_cast<VariableTableBuilder*>(c)->enter(n); },
                    [](void* c, const char* n, const long long* idx, std::size_t k) {
                      static_cast<VariableTableBuilder*>(c)->enter_index(n, idx, k);
                    },
                    [](void* c) { static_cast<VariableTableBuilder*>(c)->leave(); },
                    [](void* c, bool begin) { static_cast<VariableTableBuilder*>(c)->retain(begin); }};
  module_->descriptor().describe(instance_, &v);
}

}  // namespace deltaplc::runtime
