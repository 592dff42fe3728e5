// deltaplc-runtime: what the runtime needs from a compiled CONFIGURATION, and the adapter for the
// C++ struct stc generates from one (task table, run_task, describe).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <stc/iec_meta.hpp>

#include "deltaplc/runtime/variables.hpp"

namespace deltaplc::runtime {

struct TaskSpec {
  std::string name;
  std::int64_t interval_ns;  // 0: not cyclic (SINGLE-triggered or the free-running default task)
  int priority;              // 0 is the highest, as in IEC 61131-3
  bool single;
  bool (*trigger)() = nullptr;  // SINGLE: reads the trigger variable; without it a SINGLE task never runs
};

class Configuration {
 public:
  virtual ~Configuration() = default;
  virtual std::vector<TaskSpec> tasks() const = 0;
  virtual void run_task(std::size_t index) = 0;  // one cycle of every program of the task
  virtual void describe(VariableTableBuilder& v) = 0;
};

// Owns one instance of the stc-generated configuration struct C (on the heap: it holds every
// program instance). Globals are namespace-scope variables of the generated code: there is one
// set per process, shared by every instance and never re-initialised.
template <class C>
class StcConfiguration final : public Configuration {
 public:
  StcConfiguration() : c_(std::make_unique<C>()) {}
  std::vector<TaskSpec> tasks() const override {
    std::vector<TaskSpec> t;
    for (std::size_t i = 0; i < C::task_count; ++i)
      t.push_back({C::tasks[i].name, C::tasks[i].interval_ns, C::tasks[i].priority, C::tasks[i].single,
                   C::tasks[i].trigger});
    return t;
  }
  void run_task(std::size_t index) override { c_->run_task(index); }
  void describe(VariableTableBuilder& v) override { c_->describe(v); }
  C& instance() noexcept { return *c_; }

 private:
  std::unique_ptr<C> c_;
};

}  // namespace deltaplc::runtime
