// Diagnostics in gcc style: `file:line:col: error: message`, the source line and a caret.
#pragma once
#include <cstddef>
#include <iosfwd>
#include <string>
#include <unordered_set>
#include <vector>

#include "common/source.hpp"

namespace stc {

enum class Severity { Note, Warning, Error };

struct Diagnostic {
  Severity severity;
  Loc loc;
  std::string message;
};

class Diagnostics {
 public:
  explicit Diagnostics(const SourceManager& sm) : sm_(sm) {}
  void error(Loc loc, std::string msg) { add(Severity::Error, loc, std::move(msg)); }
  void warning(Loc loc, std::string msg) { add(Severity::Warning, loc, std::move(msg)); }
  void note(Loc loc, std::string msg) { add(Severity::Note, loc, std::move(msg)); }
  void add(Severity s, Loc loc, std::string msg);

  int error_count() const { return errors_; }
  const std::vector<Diagnostic>& all() const { return diags_; }
  // Diagnostics sorted by file and position, each rendered with its source line and caret.
  void print(std::ostream& os, bool color = false) const;
  std::string render(const Diagnostic& d) const;

  // A cap so that pathological inputs cannot make the compiler print forever.
  static constexpr int kMaxErrors = 200;
  // Warnings of one kind (their message up to the first quote: "unused variable ") printed before a
  // summary line says how many more there are.
  static constexpr int kMaxWarningsPerKind = 50;
  // A source line longer than this is shown as the part around the column.
  static constexpr std::size_t kMaxLineShown = 160;

 private:
  const SourceManager& sm_;
  std::vector<Diagnostic> diags_;
  std::unordered_set<std::string> seen_;  // severity, position and message of each diagnostic, for dedup
  int errors_ = 0;
};

}  // namespace stc
