// The exact-file control of scripts/generalization: each half run again with every case told the vehicle
// file the simulator drove. The control must change that one key and nothing else (else its comparison
// with the half says nothing about the file), must change it on exactly the cases told a wrong file, and
// the report must carry one row per such case.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "generalization_script.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "support/address_sanitizer.hpp"
#include "support/file_bytes.hpp"

namespace sideslip {
namespace {

const std::filesystem::path kRepositoryRoot = SIDESLIP_SOURCE_DIR;

TEST(GeneralizationExactFileControl, TellsEachCaseTheSimulatorsFileAndChangesNothingElse) {
  // Two sweeps of 84 runs: the Release tree checks the script; the sanitizer tree adds nothing here.
  if (testing::kUnderAsan) GTEST_SKIP() << "checked by the Release tree";
  const std::filesystem::path out = testing::fresh_temp_dir("exact_files");
  const testing::GeneralizationRun run = testing::run_generalization(out, "--halves tuning --no-invariants");
  ASSERT_EQ(run.status, 0) << run.command << "\n" << testing::file_bytes(out / "log.txt");

  const nlohmann::json half =
      parse_json_file((kRepositoryRoot / "configs/generalization/tuning.json").string());
  nlohmann::json control = parse_json_file((out / "work/tuning_exact_files/sweep.json").string());
  ASSERT_EQ(control.at("cases").size(), half.at("cases").size());
  std::set<std::string> told_wrong;
  for (std::size_t i = 0; i < half.at("cases").size(); ++i) {
    const nlohmann::json& told = half.at("cases")[i];
    nlohmann::json& exact = control.at("cases")[i];
    EXPECT_EQ(exact.at("run").at("vehicle"), exact.at("simulate").at("vehicle")) << told.at("name");
    if (told.at("run").at("vehicle") != told.at("simulate").at("vehicle")) {
      told_wrong.insert(told.at("name").get<std::string>());
    }
    exact.at("run")["vehicle"] = told.at("run").at("vehicle");  // put the told file back: then equal
    EXPECT_EQ(exact, told) << "the control changed more than the vehicle file of " << told.at("name");
  }
  // The tuning half tells 22 of its 28 cases a wrong file; the other 6 drive another tyre shape under the
  // published file (configs/generalization/README.md).
  EXPECT_EQ(told_wrong.size(), 22u);

  const std::string report = testing::file_bytes(out / "work/report.md");
  const std::size_t section = report.find("### tuning half told the exact vehicle files (control)");
  ASSERT_NE(section, std::string::npos) << report;
  std::istringstream lines(report.substr(section));
  std::set<std::string> rows;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| ", 0) != 0 || line.rfind("| case", 0) == 0) continue;
    rows.insert(line.substr(2, line.find(" |") - 2));
  }
  EXPECT_EQ(rows, told_wrong);
  EXPECT_NE(report.find("tuning, exact-file control: of the 22 cases told a wrong file"), std::string::npos);
  std::filesystem::remove_all(out);
}

// --no-sweep reports an earlier run's results: where one is missing (here the control's, the half's are
// there) it says which file, exits 2 and writes no report.
TEST(GeneralizationExactFileControl, NoSweepWithoutTheControlsResultsIsOneClearError) {
  const std::filesystem::path out = testing::fresh_temp_dir("exact_files_missing");
  std::filesystem::create_directories(out / "work/tuning");
  {
    std::ofstream results(out / "work/tuning/results.json");
    results << "{}";
  }
  const std::string command =
      fmt::format("python3 '{}' --out '{}' --halves tuning --no-sweep --no-invariants > '{}' 2> '{}'",
                  (kRepositoryRoot / "scripts/generalization").string(), (out / "work").string(),
                  (out / "stdout.txt").string(), (out / "stderr.txt").string());
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << command;
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string error = testing::file_bytes(out / "stderr.txt");
  EXPECT_NE(error.find((out / "work/tuning_exact_files/results.json").string() + ": no such file"),
            std::string::npos)
      << error;
  EXPECT_EQ(testing::file_bytes(out / "stdout.txt"), "");
  EXPECT_FALSE(std::filesystem::exists(out / "work/report.md"));
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace sideslip
