// Helpers of the stage-3 tests: check in-memory sources through the front end (FrontEnd, add_source, check)
// and look at the diagnostics and the project model.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "driver/pipeline.hpp"

namespace stc::test {

struct Source {
  std::string path;
  std::string text;
};

struct Checked {
  std::unique_ptr<FrontEnd> fe = std::make_unique<FrontEnd>();
  bool ok = false;

  std::vector<const Diagnostic*> of(Severity s) const {
    std::vector<const Diagnostic*> out;
    for (const Diagnostic& d : fe->diags.all())
      if (d.severity == s) out.push_back(&d);
    return out;
  }
  std::vector<const Diagnostic*> errors() const { return of(Severity::Error); }
  std::vector<std::string> error_messages() const {
    std::vector<std::string> out;
    for (const Diagnostic* d : errors()) out.push_back(d->message);
    return out;
  }
  std::string rendered() const {
    std::string s;
    for (const Diagnostic& d : fe->diags.all()) s += fe->diags.render(d);
    return s;
  }
  bool has_error(const std::string& msg) const {
    for (const Diagnostic* d : errors())
      if (d->message == msg) return true;
    return false;
  }
  // The only error (fails the test when there is not exactly one).
  const Diagnostic& single_error() const {
    auto e = errors();
    static const Diagnostic none{Severity::Error, {}, "<none>"};
    if (e.size() != 1) {
      ADD_FAILURE() << "expected exactly one error, got " << e.size() << ":\n" << rendered();
      return e.empty() ? none : *e[0];
    }
    return *e[0];
  }

  Project& project() const { return fe->project; }

  // A POU of the project by name (nullptr if none).
  const Pou* pou(const std::string& name) const {
    for (const CompilationUnit* cu : fe->ast.units)
      for (const Pou* p : cu->pous)
        if (p->name == name) return p;
    return nullptr;
  }
  // A variable of a POU by name.
  const Symbol* var(const std::string& pou_name, const std::string& var_name) const {
    const Pou* p = pou(pou_name);
    if (!p) return nullptr;
    auto it = fe->project.pou_vars.find(p);
    if (it == fe->project.pou_vars.end()) return nullptr;
    for (const Symbol* s : it->second)
      if (s->name == var_name) return s;
    return nullptr;
  }
  const Symbol* global(const std::string& name) const {
    for (const Symbol* s : fe->project.globals)
      if (s->name == name) return s;
    return nullptr;
  }
};

inline Checked check_sources(const std::vector<Source>& sources, bool tests = false, FrontEndOptions o = {}) {
  Checked c;
  o.tests = tests;
  for (const Source& s : sources) add_source(*c.fe, s.path, s.text, o);
  c.ok = check(*c.fe, o);
  return c;
}

inline Checked check_source(const std::string& text, bool tests = false) {
  return check_sources({{"test.st", text}}, tests);
}

}  // namespace stc::test
