#include "common/diag.hpp"

#include <algorithm>
#include <map>
#include <ostream>

namespace stc {

void Diagnostics::add(Severity s, Loc loc, std::string msg) {
  if (s == Severity::Error && errors_ >= kMaxErrors) return;
  // The same message at the same place twice (e.g. from error recovery) says nothing new. A hash set,
  // so that 100,000 warnings cost linear time.
  std::string key = std::to_string(static_cast<int>(s)) + ":" + std::to_string(loc.file) + ":" +
                    std::to_string(loc.line) + ":" + std::to_string(loc.col) + ":" + msg;
  if (!seen_.insert(std::move(key)).second) return;
  if (s == Severity::Error) ++errors_;
  diags_.push_back({s, loc, std::move(msg)});
}

std::string Diagnostics::render(const Diagnostic& d) const {
  std::string out;
  const char* sev = d.severity == Severity::Error ? "error" : d.severity == Severity::Warning ? "warning" : "note";
  if (d.loc.line != 0 && d.loc.file < sm_.size()) {
    out += sm_.file(d.loc.file).path + ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + ": ";
  } else if (d.loc.file < sm_.size()) {
    out += sm_.file(d.loc.file).path + ": ";
  }
  out += sev;
  out += ": ";
  out += d.message;
  out += "\n";
  std::string_view line = sm_.line_text(d.loc);
  if (!line.empty()) {
    // A long line (a 1 MB generated one) is cut to the part around the column, marked with "...".
    std::size_t col = d.loc.col > 0 ? d.loc.col - 1 : 0;  // 0-based byte of the caret
    std::size_t from = 0, to = line.size();
    if (line.size() > kMaxLineShown) {
      from = col > kMaxLineShown / 2 ? col - kMaxLineShown / 2 : 0;
      to = std::min(line.size(), from + kMaxLineShown);
    }
    std::string shown = from > 0 ? "..." : "";
    std::string caret = from > 0 ? "   " : "";
    for (std::size_t i = from; i < to; ++i) {
      char c = line[i];
      shown += (static_cast<unsigned char>(c) < 0x20 && c != '\t') ? ' ' : c;
      if (i < col) caret += c == '\t' ? '\t' : ' ';
    }
    if (to < line.size()) shown += "...";
    out += " " + shown + "\n " + caret + "^\n";
  }
  return out;
}

void Diagnostics::print(std::ostream& os, bool) const {
  std::vector<const Diagnostic*> sorted;
  for (const auto& d : diags_) sorted.push_back(&d);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic* a, const Diagnostic* b) {
    if (a->loc.file != b->loc.file) return a->loc.file < b->loc.file;
    if (a->loc.line != b->loc.line) return a->loc.line < b->loc.line;
    return a->loc.col < b->loc.col;
  });
  std::map<std::string, int> per_kind;  // warnings by kind: the message up to its first quote
  for (const Diagnostic* d : sorted) {
    if (d->severity == Severity::Warning) {
      int n = ++per_kind[d->message.substr(0, d->message.find('\''))];
      if (n > kMaxWarningsPerKind) continue;
    }
    os << render(*d);
  }
  for (const auto& [kind, n] : per_kind)
    if (n > kMaxWarningsPerKind)
      os << "stc: " << (n - kMaxWarningsPerKind) << " more warnings '" << kind << "...' not shown (" << n
         << " in all)\n";
  if (errors_ >= kMaxErrors) os << "stc: too many errors, stopping\n";
}

}  // namespace stc
