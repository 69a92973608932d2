// The ablation table of fusion (issue 22 item 4), committed as tests/golden/generalization_ablation.md,
// is what `scripts/generalization --ablation` writes today: each mechanism switched off alone on both
// halves of the generalization suite and the REVS parts. A change to fusion that moves any of its figures
// fails here until the table is regenerated and the diff reviewed (the README and docs/fusion.md quote it).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "generalization_script.hpp"
#include "support/address_sanitizer.hpp"
#include "support/file_bytes.hpp"

namespace sideslip {
namespace {

TEST(GeneralizationAblation, TheCommittedTableIsTheOneTheSuiteWrites) {
  // 20 sweeps of 84 runs and 20 REVS runs: the Release tree checks the figures; the sanitizer tree adds
  // nothing here that the estimator and sweep tests do not already exercise.
  if (testing::kUnderAsan) GTEST_SKIP() << "figures checked by the Release tree";
  const std::filesystem::path source = SIDESLIP_SOURCE_DIR;
  const std::filesystem::path out = testing::fresh_temp_dir("ablation");
  const std::filesystem::path table = out / "generalization_ablation.md";
  const testing::GeneralizationRun run =
      testing::run_generalization(out, "--ablation '" + table.string() + "'");
  ASSERT_EQ(run.status, 0) << run.command << "\n" << testing::file_bytes(out / "log.txt");
  EXPECT_TRUE(testing::file_bytes(table) == testing::file_bytes(source / "tests/golden/generalization_ablation.md"))
      << "tests/golden/generalization_ablation.md differs from a fresh `scripts/generalization --ablation`:\n"
      << testing::file_bytes(table) << "\nIf the change is intended, regenerate it and commit the diff.";
  std::filesystem::remove_all(out);
}

// The README's ablation table is the golden's, each row shortened to "a / b, w×" per half (the geometric
// mean left out) and the change appended to the mechanism's name.
TEST(GeneralizationAblation, TheReadmeQuotesTheCommittedTable) {
  const std::filesystem::path source = SIDESLIP_SOURCE_DIR;
  const std::string golden = testing::file_bytes(source / "tests/golden/generalization_ablation.md");
  const std::string readme = testing::file_bytes(source / "README.md");
  ASSERT_FALSE(golden.empty());
  const auto cells = [](const std::string& row) {
    std::vector<std::string> out;
    std::size_t start = 1;
    for (std::size_t bar = row.find('|', start); bar != std::string::npos; bar = row.find('|', start)) {
      std::string cell = row.substr(start, bar - start);
      cell.erase(0, cell.find_first_not_of(' '));
      cell.erase(cell.find_last_not_of(' ') + 1);
      out.push_back(cell);
      start = bar + 1;
    }
    return out;
  };
  const auto shortened = [](const std::string& half) {  // "22 / 25 of 28, 3.31×, 0.859" -> "22 / 25, 3.31×"
    const std::size_t of = half.find(" of ");
    const std::size_t comma = half.find(',', half.find(',') + 1);
    return half.substr(0, of) + half.substr(half.find(','), comma - half.find(','));
  };
  std::istringstream lines(golden);
  int rows = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| ", 0) != 0 || line.rfind("| mechanism", 0) == 0) continue;
    const std::vector<std::string> c = cells(line);
    ASSERT_EQ(c.size(), 6u) << line;
    const std::string name = c[1] == "—" ? c[0] : c[0] + " " + c[1].substr(0, c[1].find(':'));
    const std::string expected =
        fmt::format("| {} | {} | {} | {} | {} |", name, shortened(c[2]), shortened(c[3]), c[4], c[5]);
    EXPECT_NE(readme.find(expected + "\n"), std::string::npos) << "README.md lacks the row\n" << expected;
    ++rows;
  }
  EXPECT_EQ(rows, 12);
}

}  // namespace
}  // namespace sideslip
