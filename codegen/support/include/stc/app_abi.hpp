// The loadable-application ABI: what a shared object built by `stc --app` exports for
// deltaplc-runtime (runtime/loader). One C symbol, `stc_app_descriptor`, returns a table of plain
// data and C function pointers, so the runtime and the application share no vtable, no C++
// runtime state and no iec:: thread-locals (the .so is built with hidden visibility and has its
// own copy of the support library): the task clock goes in and the fault record comes out of
// every run_task call. File format around the .so: runtime/README.md, "Loadable applications".
#pragma once
#include <cstddef>
#include <cstdint>

#include "stc/iec_meta.hpp"
#include "stc/iec_runtime.hpp"

namespace stc {

// Bumped whenever a struct below, VarRef, TaskInfo, EnumType or FaultState changes layout.
inline constexpr std::uint32_t kAppAbiVersion = 1;
inline constexpr std::uint32_t kAppDescriptorMagic = 0x44504C43u;  // "DPLC"

// The variable-table visitor as C callbacks (the runtime's VariableTableBuilder behind ctx).
struct AppVisitor {
  void* ctx;
  void (*var)(void* ctx, const VarRef* ref);
  void (*enter)(void* ctx, const char* name);
  void (*enter_index)(void* ctx, const char* name, const long long* idx, std::size_t n);
  void (*leave)(void* ctx);
  void (*retain)(void* ctx, bool begin);  // a RETAIN declaration begins / ends
};

struct AppDescriptor {
  std::uint32_t magic;        // kAppDescriptorMagic
  std::uint32_t abi_version;  // kAppAbiVersion of the stc that built it
  const char* stc_version;
  const char* source_sha256;  // hex SHA-256 of the ST sources, in command-line order
  const char* configuration;  // the CONFIGURATION's name
  std::size_t task_count;
  const TaskInfo* tasks;
  void* (*create)();          // a new configuration instance (heap); nullptr on failure
  void (*destroy)(void* instance);
  // One cycle of task `index` at task time now_ns; the cycle's fault record is copied to *faults.
  void (*run_task)(void* instance, std::size_t index, long long now_ns, iec::FaultState* faults);
  void (*describe)(void* instance, const AppVisitor* visitor);
};

// Adapts the C visitor to the template interface generated describe() functions expect.
class AppVisitorAdapter {
 public:
  explicit AppVisitorAdapter(const AppVisitor* v) : v_(v) {}
  void var(const VarRef& r) { v_->var(v_->ctx, &r); }
  void enter(const char* name) { v_->enter(v_->ctx, name); }
  void enter_index(const char* name, std::initializer_list<long long> idx) {
    v_->enter_index(v_->ctx, name, idx.begin(), idx.size());
  }
  void leave() { v_->leave(v_->ctx); }
  void retain(bool begin) { v_->retain(v_->ctx, begin); }

 private:
  const AppVisitor* v_;
};

}  // namespace stc

extern "C" {
// Exported by every loadable application (default visibility, C linkage).
typedef const stc::AppDescriptor* (*stc_app_descriptor_fn)();
}
