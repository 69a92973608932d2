// End-to-end: the real `sideslip` executable on the shipped files, through the shell.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "sideslip/version.hpp"
#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

using sideslip::testing::kBigSuvFile;
using sideslip::testing::kExe;
using sideslip::testing::kSourceDir;
using sideslip::testing::Outcome;
using sideslip::testing::slurp;

const std::string kFile025 = kSourceDir + "/tests/data/bicycle_sine_0p025.csv";
const std::string kFile01 = kSourceDir + "/tests/data/bicycle_sine_0p01.csv";

// `sideslip ARGS` (a shell fragment) runs in the test's own working directory unless a test names one.
class RunCommand : public sideslip::testing::CliTest {
 protected:
  RunCommand() : CliTest("cli", {}) {}

  // A bad input: exit 2 and the message names the location.
  void expect_bad_input(const std::string& args, const std::string& location) const {
    const Outcome o = sideslip(args);
    EXPECT_EQ(o.code, 2) << args << "\n" << o.err;
    EXPECT_NE(o.err.find(location), std::string::npos) << "expected '" << location << "' in: " << o.err;
    EXPECT_TRUE(o.out.empty()) << o.out;
  }
  // `run FILE` on the Big SUV: a bad file exits 2 and the message names `location`.
  void expect_bad_file(const std::string& file, const std::string& location) const {
    expect_bad_input("run '" + file + "' --vehicle '" + kBigSuvFile + "'", location);
  }
};

const std::string kHeader = "Time, Vx, Vy, AVz, Ax, Ay, Steer_L1, Steer_R1\n";
const std::string kRow0 = "0, 80, 0, 0, 0, 0, 0, 0\n";

TEST_F(RunCommand, PrintsATableAtBothCarSimSteps) {
  for (const std::string& file : {kFile025, kFile01}) {
    const Outcome o = sideslip("run '" + file + "' --vehicle '" + kBigSuvFile + "'");
    ASSERT_EQ(o.code, 0) << o.err;
    std::istringstream lines(o.out);
    std::string header, aoki, fw, ekf, extra;
    std::getline(lines, header);
    std::getline(lines, aoki);
    std::getline(lines, fw);
    std::getline(lines, ekf);
    EXPECT_FALSE(std::getline(lines, extra));
    EXPECT_EQ(header.rfind("estimator  max_abs_deg mean_abs_deg", 0), 0u) << header;
    EXPECT_EQ(aoki.rfind("aoki ", 0), 0u);
    EXPECT_EQ(fw.rfind("fw ", 0), 0u);
    EXPECT_EQ(ekf.rfind("ekf ", 0), 0u);
    EXPECT_NE(ekf.find(" 201"), std::string::npos) << ekf;  // 8 s at 0.04 s
    EXPECT_NE(o.err.find(file == kFile01 ? "decimated" : "interpolated"), std::string::npos) << o.err;
  }
}

TEST_F(RunCommand, JsonIsValidEmbedsTheConfigAndIsDeterministic) {
  const std::string args = "run '" + kFile025 + "' --vehicle '" + kBigSuvFile + "' --format json --seed 3";
  const Outcome a = sideslip(args), b = sideslip(args);
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);  // same inputs, identical bytes
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["file"], kFile025);
  EXPECT_EQ(j["config"]["seed"], 3);
  EXPECT_EQ(j["vehicle"]["mass_kg"], 1860.0);
  ASSERT_EQ(j["results"].size(), 3u);
  const char* ids[] = {"aoki", "fw", "ekf"};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& r = j["results"][i];
    EXPECT_EQ(r["estimator"], ids[i]);
    EXPECT_EQ(r["steps"], 201);
    for (const char* key : {"max_abs_deg", "mean_abs_deg", "rms_deg", "bias_deg", "p95_abs_deg"}) {
      ASSERT_TRUE(r[key].is_number()) << key;
    }
    EXPECT_LE(r["mean_abs_deg"].get<double>(), r["rms_deg"].get<double>());
    EXPECT_LE(r["rms_deg"].get<double>(), r["max_abs_deg"].get<double>());
    for (const char* key : {"fallback_steps", "gated_steps", "fault_steps", "low_speed_steps"}) {
      ASSERT_TRUE(r[key].is_number_integer()) << key;
    }
  }
  // Another seed draws other noise.
  const Outcome c = sideslip("run '" + kFile025 + "' --vehicle '" + kBigSuvFile + "' --format json --seed 4");
  EXPECT_NE(nlohmann::json::parse(c.out)["results"], j["results"]);
}

TEST_F(RunCommand, PrintedConfigFedBackGivesTheSameRun) {
  const Outcome printed = sideslip("run --print-config --noise none --seed 9 --vehicle '" + kBigSuvFile + "'");
  ASSERT_EQ(printed.code, 0) << printed.err;
  const std::string config = write("config.json", printed.out);
  const Outcome direct =
      sideslip("run '" + kFile01 + "' --noise none --seed 9 --vehicle '" + kBigSuvFile + "' --format json");
  const Outcome via_config = sideslip("run '" + kFile01 + "' --config '" + config + "' --format json");
  ASSERT_EQ(via_config.code, 0) << via_config.err;
  EXPECT_EQ(direct.out, via_config.out);
  // Flags beat the config file.
  const Outcome flag = sideslip("run --print-config --config '" + config + "' --seed 5");
  EXPECT_EQ(nlohmann::json::parse(flag.out)["seed"], 5);
}

TEST_F(RunCommand, CsvFormatAndTraceFile) {
  const std::string trace = (dir_ / "trace.csv").string();
  const Outcome o =
      sideslip("run '" + kFile025 + "' --vehicle '" + kBigSuvFile + "' --format csv --trace '" + trace + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.out.rfind("estimator,max_abs_deg,mean_abs_deg,rms_deg,bias_deg,p95_abs_deg,", 0), 0u);
  EXPECT_EQ(std::count(o.out.begin(), o.out.end(), '\n'), 4);
  const std::string t = slurp(trace);
  // The provenance first: the tool's version and commit, then the run's config.
  EXPECT_EQ(t.rfind(fmt::format("# sideslip {} (commit {}) run config: {{", sideslip::version(),
                                sideslip::git_commit()),
                    0),
            0u);
  EXPECT_NE(t.find("\ntime_s,beta_true_deg,"), std::string::npos);
  EXPECT_NE(t.find(",beta_ekf_deg,fallback_ekf,"), std::string::npos);
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 2 + 201);
  // The trace's own β̂ reproduce the reported max error of the EKF.
  std::istringstream lines(t);
  std::string line;
  std::getline(lines, line);
  std::getline(lines, line);
  // The column of beta_ekf_deg by name (each estimator has its own number of columns).
  const std::size_t beta_ekf =
      static_cast<std::size_t>(
          std::count(line.begin(), line.begin() + static_cast<long>(line.find(",beta_ekf_deg,")), ',')) +
      1;
  double max_abs = 0.0;
  while (std::getline(lines, line)) {
    std::vector<double> cells;
    std::istringstream cs(line);
    std::string cell;
    // An empty cell: not available at that step (σβ of an observer, an innovation not formed).
    while (std::getline(cs, cell, ',')) cells.push_back(cell.empty() ? std::nan("") : std::stod(cell));
    max_abs = std::max(max_abs, std::abs(cells.at(beta_ekf) - cells[1]));
  }
  const Outcome csv = sideslip("run '" + kFile025 + "' --vehicle '" + kBigSuvFile + "' --format json");
  EXPECT_NEAR(max_abs, nlohmann::json::parse(csv.out)["results"][2]["max_abs_deg"].get<double>(), 1e-6);
}

// The default vehicle from another directory: tests/cli/paths_and_outputs_test.cpp (the build-tree
// binary reads the source tree's), tests/install (an installed or copied binary).

// Every class of bad input: exit 2, the message names the file and line/column (or the column or key).
TEST_F(RunCommand, BadInputMissingRequiredColumn) {
  const std::string f =
      write("m.csv", "Time, Vx, Vy, Ax, Ay, Steer_SW\n0, 80, 0, 0, 0, 0\n0.1, 80, 0, 0, 0, 0\n");
  expect_bad_file(f, f + ": missing required column 'AVz'");
}

TEST_F(RunCommand, BadInputNonNumericCell) {
  const std::string f = write("n.csv", kHeader + kRow0 + "0.04, 80, 0, x1, 0, 0, 0, 0\n");
  expect_bad_file(f, f + ":3:14: not a number: 'x1' (column 'AVz')");
}

TEST_F(RunCommand, BadInputRaggedRow) {
  const std::string f = write("r.csv", kHeader + kRow0 + "0.04, 80, 0\n");
  expect_bad_file(f, f + ":3: ragged row");
}

TEST_F(RunCommand, BadInputNanOrInf) {
  const std::string f = write("f.csv", kHeader + kRow0 + "0.04, 80, 0, 0, 0, inf, 0, 0\n");
  expect_bad_file(f, f + ":3:20: not a finite number: 'inf'");
}

TEST_F(RunCommand, BadInputTimeNotIncreasing) {
  const std::string f =
      write("t.csv", kHeader + kRow0 + "0.04, 80, 0, 0, 0, 0, 0, 0\n0.02, 80, 0, 0, 0, 0, 0, 0\n");
  expect_bad_file(f, f + ":4: time not strictly increasing");
}

TEST_F(RunCommand, BadInputEmptyFile) {
  const std::string f = write("e.csv", "");
  expect_bad_file(f, f + ": empty file");
}

TEST_F(RunCommand, BadInputHeaderOnly) {
  const std::string f = write("h.csv", kHeader);
  expect_bad_file(f, f + ":1: header only");
}

TEST_F(RunCommand, BadInputShorterThanOneStep) {
  const std::string f = write("s.csv", kHeader + kRow0 + "0.025, 80, 0, 0, 0, 0, 0, 0\n");
  expect_bad_file(f, f + ": the maneuver lasts 0.025 s (2 rows), shorter than one estimator step");
}

TEST_F(RunCommand, BadInputUnknownUnitInColumnMap) {
  const std::string c = write("c.json", R"({"columns": {"ay": {"column": "LatAcc", "unit": "gee"}}})");
  expect_bad_input("run '" + kFile01 + "' --vehicle '" + kBigSuvFile + "' --config '" + c + "'",
                   c + ": key 'columns.ay.unit': unknown unit 'gee'");
}

TEST_F(RunCommand, BadInputConfigKeysVehicleAndFlags) {
  const std::string c = write("c.json", R"({"estimators": {"ekf": {"speed_nosie_mps": 1}}})");
  expect_bad_input("run '" + kFile01 + "' --vehicle '" + kBigSuvFile + "' --config '" + c + "'",
                   c + ": key 'estimators.ekf.speed_nosie_mps': unknown key");
  const std::string v = write("v.json", R"({"mass_kg": -1})");
  expect_bad_input("run '" + kFile01 + "' --vehicle '" + v + "'",
                   v + ": key 'mass_kg': -1 is outside the physical range");
  const std::string ids = write("ids.json", R"({"estimators": {"ids": ["ekf", "kalman9"]}})");
  expect_bad_input("run '" + kFile01 + "' --vehicle '" + kBigSuvFile + "' --config '" + ids + "'", "kalman9");
  expect_bad_input("run '" + kFile01 + "' --vehicle '" + kBigSuvFile + "' --noise loud", "--noise");
  expect_bad_input("run '" + kFile01 + "' --vehicle '" + kBigSuvFile + "' --format xml", "--format");
  expect_bad_input("run --vehicle '" + kBigSuvFile + "'", "a maneuver file is required");
  expect_bad_input("run '" + (dir_ / "absent.csv").string() + "' --vehicle '" + kBigSuvFile + "'",
                   "absent.csv: cannot open file");
}

// A setting the reader takes alone but an estimator refuses in combination with another: the error names
// the config file beside the key, as the reader's own errors do.
TEST_F(RunCommand, BadInputSettingsTheEstimatorRefusesInCombinationNameTheConfigFile) {
  const std::string friction =
      write("friction.json", R"({"estimators": {"ids": ["fusion"], "fusion": {"min_friction": 1.0}}})");
  expect_bad_input("run '" + kFile01 + "' --vehicle '" + kBigSuvFile + "' --config '" + friction + "'",
                   friction + ": key 'estimators.fusion.initial_friction': must lie in");
  const std::string period = write("period.json", R"({"estimators": {"period_s": 0.5, "ids": ["aoki"]}})");
  expect_bad_input("run '" + kFile01 + "' --vehicle '" + kBigSuvFile + "' --config '" + period + "'",
                   period + ": key 'estimators.period_s': T = 0.5 s is too long for Aoki's pole");
}

}  // namespace

namespace {

// The README's example is run and compared by tests/architecture/doc_examples_test.cpp, with every
// other `$ ` example of the README and docs/.

// Both shipped files sample the same simulation: interpolating the 0.025 s file and decimating the
// 0.01 s one must give nearly the same errors (noise-free, so only the interpolation error differs).
TEST(ResampledFiles, InterpolatedAndDecimatedRunsAgree) {
  const std::string flags = " --noise none --format json --vehicle '" + kBigSuvFile + "' 2>/dev/null";
  const auto run = [&](const std::string& file) {
    const fs::path out = fs::temp_directory_path() / ("sideslip_agree_" + std::to_string(::getpid()));
    EXPECT_EQ(std::system(("'" + kExe + "' run '" + file + "'" + flags + " >'" + out.string() + "'").c_str()),
              0);
    auto j = nlohmann::json::parse(slurp(out));
    fs::remove(out);
    return j;
  };
  const auto a = run(kFile025), b = run(kFile01);
  for (std::size_t i = 0; i < 3; ++i) {
    // β peaks at 0.95 deg; linear interpolation of 0.025 s samples is off by ≤ Δt²/8 · |β̈| ≈ 1e-3 deg.
    EXPECT_NEAR(a["results"][i]["max_abs_deg"].get<double>(), b["results"][i]["max_abs_deg"].get<double>(),
                0.01)
        << a["results"][i]["estimator"];
    EXPECT_NEAR(a["results"][i]["mean_abs_deg"].get<double>(), b["results"][i]["mean_abs_deg"].get<double>(),
                0.005);
  }
}

}  // namespace
