// docs/fusion.md quotes the summary lines of `scripts/generalization` (each half's verdict and its
// exact-file control). Each quoted line must be a line a fresh run prints, so a change to fusion or to the
// suite that moves a figure fails here until the page is brought up to date.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "support/address_sanitizer.hpp"
#include "support/file_bytes.hpp"

namespace sideslip {
namespace {

std::set<std::string> lines_of(const std::string& text) {
  std::set<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.insert(line);
  return out;
}

TEST(GeneralizationReport, TheSummaryLinesFusionMdQuotesAreTheOnesTheSuitePrints) {
  // Four sweeps of 84 runs: the Release tree checks the figures; the sanitizer tree adds nothing here.
  if (testing::kUnderAsan) GTEST_SKIP() << "figures checked by the Release tree";
  const std::filesystem::path source = SIDESLIP_SOURCE_DIR;
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() /
      fmt::format("sideslip_generalization_report_{}", ::testing::UnitTest::GetInstance()->random_seed());
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const std::string command = fmt::format("python3 '{}' --exe '{}' --out '{}' --no-invariants > '{}' 2>&1",
                                          (source / "scripts/generalization").string(), SIDESLIP_EXE,
                                          (out / "work").string(), (out / "log.txt").string());
  ASSERT_EQ(std::system(command.c_str()), 0) << command << "\n" << testing::file_bytes(out / "log.txt");
  const std::set<std::string> printed = lines_of(testing::file_bytes(out / "work/report.md"));

  // The quoted lines: an indented code line of the page that starts with a half's name and a colon.
  int quoted = 0;
  for (const std::string& line : lines_of(testing::file_bytes(source / "docs/fusion.md"))) {
    for (const std::string half : {"tuning", "evaluation"}) {
      if (line.rfind("    " + half + ":", 0) != 0 && line.rfind("    " + half + ", ", 0) != 0) continue;
      EXPECT_TRUE(printed.count(line.substr(4))) << "docs/fusion.md quotes a line the suite does not print:\n"
                                                 << line.substr(4);
      ++quoted;
    }
  }
  EXPECT_EQ(quoted, 4);  // each half's verdict and its exact-file control
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace sideslip
