// docs/fusion.md quotes the summary lines of `scripts/generalization` (each half's verdict and its
// exact-file control). Each quoted line must be a line a fresh run prints, so a change to fusion or to the
// suite that moves a figure fails here until the page is brought up to date.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "generalization_script.hpp"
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
  const std::filesystem::path out = testing::fresh_temp_dir("generalization_report");
  const testing::GeneralizationRun run = testing::run_generalization(out, "--no-invariants");
  ASSERT_EQ(run.status, 0) << run.command << "\n" << testing::file_bytes(out / "log.txt");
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
