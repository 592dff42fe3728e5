#include "common/source.hpp"

namespace stc {

uint32_t SourceManager::add(std::string path, std::string text) {
  SourceFile f;
  f.path = std::move(path);
  f.text = std::move(text);
  f.line_starts.push_back(0);
  for (uint32_t i = 0; i < f.text.size(); ++i)
    if (f.text[i] == '\n') f.line_starts.push_back(i + 1);
  files_.push_back(std::move(f));
  return static_cast<uint32_t>(files_.size() - 1);
}

std::string_view SourceManager::line_text(const Loc& loc) const {
  if (loc.file >= files_.size() || loc.line == 0) return {};
  const SourceFile& f = files_[loc.file];
  if (loc.line > f.line_starts.size()) return {};
  std::size_t begin = f.line_starts[loc.line - 1];
  if (loc.line == 1 && f.text.compare(0, 3, "\xEF\xBB\xBF") == 0) begin = 3;  // the lexer skips a BOM
  std::size_t end = f.text.find('\n', begin);
  if (end == std::string::npos) end = f.text.size();
  if (end > begin && f.text[end - 1] == '\r') --end;
  return std::string_view(f.text).substr(begin, end - begin);
}

}  // namespace stc
