// The parse -> print -> parse round trip over every Structured Text file of the repository (tests/st,
// tests/st_lib, st_lib, plc; the list is globbed by CMake at configure time, leaving out the bad inputs
// that are lexically or syntactically wrong on purpose, tests/st/bad/{lex,syn}_*.st). Each file must parse
// without error (test blocks allowed), and:
//   * the printed text parses without error and without any diagnostic the original did not have,
//   * printing that second tree gives exactly the same text (the layout is a fixed point),
//   * both trees are the same (a location-free dump of the whole unit), so printing loses nothing,
//   * every comment of the original is printed, in order, next to the same code (comment_check.hpp).
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ast_dump.hpp"
#include "comment_check.hpp"

namespace stc::test {
namespace {

const char* const kFiles[] = {
#include "roundtrip_files.inc"
    nullptr,
};

std::vector<std::string> st_files() {
  std::vector<std::string> out;
  for (const char* const* f = kFiles; *f; ++f) out.emplace_back(*f);
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string messages(const Parsed& p) {
  std::string s;
  for (const Diagnostic& d : p.diags.all()) s += p.diags.render(d);
  return s;
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, PrintParsePrintIsStable) {
  const std::string path = GetParam();
  std::string text = read_file(path);
  auto first = parse_text(text, true, path, true);
  ASSERT_EQ(first->diags.error_count(), 0) << messages(*first);

  std::string printed = print_unit(*first->cu);
  auto second = parse_text(printed, true, path + " (printed)", true);
  EXPECT_EQ(second->diags.error_count(), 0) << messages(*second) << "\n--- printed text ---\n" << printed;
  for (const Diagnostic& d : second->diags.all()) {
    bool known = std::any_of(first->diags.all().begin(), first->diags.all().end(),
                             [&](const Diagnostic& o) { return o.severity == d.severity && o.message == d.message; });
    EXPECT_TRUE(known) << "new diagnostic after printing: " << second->diags.render(d);
  }
  if (second->diags.error_count() > 0) return;

  std::string reprinted = print_unit(*second->cu);
  EXPECT_EQ(printed, reprinted);
  EXPECT_EQ(dump_unit(*first->cu), dump_unit(*second->cu));
  EXPECT_EQ(check_comments_kept(text, printed), "") << "--- printed text ---\n" << printed;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  // tests/st/exec/loops_test.st -> tests_st_exec_loops_test_st (relative to the source dir)
  std::string rel = info.param;
  const std::string root = DELTAPLC_SOURCE_DIR "/";
  if (rel.compare(0, root.size(), root) == 0) rel = rel.substr(root.size());
  std::string name;
  for (char c : rel) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(StFiles, RoundTrip, ::testing::ValuesIn(st_files()), test_name);

TEST(RoundTripCorpus, FindsTheRepositoryFiles) {
  // The glob must see the conformance suite and the library; an empty list would test nothing.
  auto files = st_files();
  auto has = [&](const std::string& tail) {
    return std::any_of(files.begin(), files.end(), [&](const std::string& f) {
      return f.size() >= tail.size() && f.compare(f.size() - tail.size(), tail.size(), tail) == 0;
    });
  };
  EXPECT_GE(files.size(), 50u);
  EXPECT_TRUE(has("tests/st/exec/loops_test.st"));
  EXPECT_TRUE(has("st_lib/common/DeltaTypes.st"));
}

}  // namespace
}  // namespace stc::test
