// The deltaplc-experiments command line: bad input is refused with exit status 2; --quick writes the
// report and the figures.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

int run(const std::string& args) {
  const std::string cmd = std::string(DELTAPLC_EXPERIMENTS_EXE) + " " + args + " >/dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(Cli, UnknownOptionIsRefused) { EXPECT_EQ(run("--bogus"), 2); }

TEST(Cli, MissingOutDirectoryArgumentIsRefused) { EXPECT_EQ(run("--out"), 2); }

TEST(Cli, OutDirectoryThatCannotBeCreatedIsRefused) {
  const std::string file = std::string(DELTAPLC_TEST_TMP) + "/not_a_dir";
  std::ofstream(file) << "x";
  EXPECT_EQ(run("--quick --out " + file + "/sub"), 2);
}

TEST(Cli, QuickRunWritesTheReportAndFigures) {
  const std::filesystem::path out = std::filesystem::path(DELTAPLC_TEST_TMP) / "quick";
  std::filesystem::remove_all(out);
  ASSERT_EQ(run("--quick --out " + out.string()), 0);
  ASSERT_TRUE(std::filesystem::exists(out / "report.md"));
  std::ifstream in(out / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("table 5-2"), std::string::npos);
  EXPECT_NE(md.find("22.39"), std::string::npos) << "the thesis's numbers beside the measured ones";
  int pngs = 0;
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    if (e.path().extension() != ".png") continue;
    ++pngs;
    std::ifstream f(e.path(), std::ios::binary);
    char sig[8] = {};
    f.read(sig, 8);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG") << e.path();
    // drawn by matplotlib from the data file beside it, and compressed (the hand-made writer's were 2.3 MB)
    EXPECT_LT(std::filesystem::file_size(e.path()), 400000u) << e.path();
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(e.path()).replace_extension(".csv"))) << e.path();
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(e.path()).replace_extension(".json"))) << e.path();
  }
  EXPECT_GE(pngs, 3 * 3) << "one figure per study and T";
  EXPECT_TRUE(std::filesystem::exists(out / "fig_studyS_25_305_25.png")) << "study S (issue 12)";
  EXPECT_NE(md.find("round trip"), std::string::npos);
  EXPECT_NE(md.find("left out") == std::string::npos ? md.find("no figure") : md.find("left out"), std::string::npos)
      << "runs that lost tracking are named";
}

}  // namespace
