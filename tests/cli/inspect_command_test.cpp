// End-to-end `sideslip inspect`: the shipped CSV, VBO and REVS logs and renamed, rescaled twins of them.
// The guesses must find the speed, yaw-rate and steering columns of a twin, in the right units, and the
// draft column map must load and run.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sideslip/formats/maneuver_csv.hpp"
#include "sideslip/formats/maneuver_csv_writer.hpp"
#include "support/cli_runner.hpp"

namespace {

using sideslip::testing::kSourceDir;
using sideslip::testing::Outcome;
using sideslip::testing::slurp;

const std::string kDlc = kSourceDir + "/data/maneuvers/dlc_high_mu.csv";
const std::string kVbo = kSourceDir + "/data/examples/vbox_dlc_high_mu.vbo";
const std::string kRevs = kSourceDir + "/data/real/revs_ferrari250lm_laps1-2.csv";
constexpr double kDegPerRad = 57.29577951308232;

struct Twin {
  std::string speed, yaw_rate, steering;  // new names
  double speed_scale, yaw_rate_scale;     // new value = CarSim value × scale
};

// The DLC with Vx, AVz and Steer_SW renamed and rescaled, and the road-wheel angles left out (so that
// the steering-wheel column is the only steering signal).
std::string dlc_twin(const Twin& twin) {
  sideslip::ManeuverTable table = sideslip::read_maneuver_table(kDlc);
  sideslip::ManeuverTable out;
  out.source = "twin";
  for (std::size_t c = 0; c < table.names.size(); ++c) {
    std::string name = table.names[c];
    std::vector<double> column = table.columns[c];
    if (name == "Steer_L1" || name == "Steer_R1") continue;
    if (name == "Vx") {
      name = twin.speed;
      for (double& v : column) v *= twin.speed_scale;
    } else if (name == "AVz") {
      name = twin.yaw_rate;
      for (double& v : column) v *= twin.yaw_rate_scale;
    } else if (name == "Steer_SW") {
      name = twin.steering;
    }
    out.names.push_back(name);
    out.columns.push_back(std::move(column));
  }
  return sideslip::format_maneuver_csv(out);
}

class InspectCommand : public sideslip::testing::SourceDirCliTest {
 protected:
  // From the source tree, where the default vehicle file (configs/vehicles/big_suv.json) is.
  InspectCommand() : SourceDirCliTest("cli") {}

  nlohmann::json inspect_json(const std::string& file, const std::string& extra = "") const {
    const Outcome o = sideslip("inspect '" + file + "' --format json " + extra);
    EXPECT_EQ(o.code, 0) << o.err;
    return nlohmann::json::parse(o.out);
  }

  static const nlohmann::json* guess_for(const nlohmann::json& j, const std::string& signal) {
    for (const nlohmann::json& g : j["guesses"])
      if (g["signal"] == signal) return &g;
    return nullptr;
  }

  static void expect_guess(const nlohmann::json& j, const std::string& signal, const std::string& column,
                           const std::string& unit) {
    const nlohmann::json* g = guess_for(j, signal);
    ASSERT_NE(g, nullptr) << signal << " not guessed:\n" << j["guesses"].dump(2);
    EXPECT_EQ((*g)["column"], column) << signal;
    EXPECT_EQ((*g)["unit"], unit) << signal << ": " << (*g)["evidence"];
    EXPECT_FALSE((*g)["evidence"].get<std::string>().empty());
  }

  // inspect -o DRAFT, then run FILE --config DRAFT: exits 0 with a row per estimator.
  void expect_draft_runs(const std::string& file) const {
    const std::string draft = (dir_ / "draft.json").string();
    const Outcome o = sideslip("inspect '" + file + "' -o '" + draft + "'");
    ASSERT_EQ(o.code, 0) << o.err;
    EXPECT_NE(o.out.find("draft column map written to"), std::string::npos) << o.out;
    const Outcome run = sideslip("run '" + file + "' --config '" + draft + "'");
    ASSERT_EQ(run.code, 0) << run.err << "\ndraft:\n" << slurp(draft);
    EXPECT_NE(run.out.find("\naoki "), std::string::npos) << run.out;
  }
};

TEST_F(InspectCommand, TheShippedCsvMapsCompletelyWithTheDefaultMap) {
  const nlohmann::json j = inspect_json(kDlc);
  EXPECT_EQ(j["format"], "CSV");
  EXPECT_EQ(j["rows"], 994);
  EXPECT_TRUE(j["column_map"]["missing"].empty()) << j["column_map"].dump(2);
  EXPECT_TRUE(j["guesses"].empty()) << j["guesses"].dump(2);
  EXPECT_EQ(j["column_map"]["signals"]["yaw_rate"]["status"], "found");
  EXPECT_NEAR(j["time"]["median_step_s"].get<double>(), 0.01, 1e-12);
  EXPECT_TRUE(j["time"]["hole_lines"].empty());
  EXPECT_TRUE(j["time"]["duplicate_lines"].empty());
  // Ranges are the file's: Vx in km/h around 80.
  for (const nlohmann::json& c : j["columns"]) {
    if (c["name"] != "Vx") continue;
    EXPECT_GT(c["min"].get<double>(), 79.0);
    EXPECT_LT(c["max"].get<double>(), 81.0);
  }
  expect_draft_runs(kDlc);
}

TEST_F(InspectCommand, TheTableNamesColumnsTimeBaseMapAndGuesses) {
  const Outcome o = sideslip("inspect '" + kVbo + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  for (const char* part :
       {"VBOX .vbo log, 17 columns, 199 rows, units from the file", "time: column 'time' (s)",
        "median step 0.05 s (20 Hz)", "holes: none", "Yaw_Rate        deg/s",
        "column map (default: CarSim names and units)", "guesses for unmapped signals:"}) {
    EXPECT_NE(o.out.find(part), std::string::npos) << part << "\n" << o.out;
  }
}

TEST_F(InspectCommand, TheShippedVboIsGuessedFromItsNamesUnitsAndData) {
  const nlohmann::json j = inspect_json(kVbo);
  EXPECT_EQ(j["format"], "VBOX .vbo");
  expect_guess(j, "vx", "velocity", "km/h");
  expect_guess(j, "yaw_rate", "Yaw_Rate", "deg/s");
  expect_guess(j, "ay", "Y_Accel", "g");
  expect_guess(j, "steering_wheel", "Steering_Angle", "deg");
  expect_guess(j, "beta", "Slip_Angle", "deg");
  EXPECT_TRUE(j["column_map"]["missing"].empty()) << j["column_map"].dump(2);
  expect_draft_runs(kVbo);
}

TEST_F(InspectCommand, TheRevsLapsAreGuessedAndTheDefaultSpeedUnitCorrected) {
  const nlohmann::json j = inspect_json(kRevs);
  expect_guess(j, "time", "t", "s");
  expect_guess(j, "yaw_rate", "yawRate", "rad/s");
  expect_guess(j, "ay", "ayCG", "m/s2");
  expect_guess(j, "steer_front_left", "deltaFL", "rad");
  // 'vx' matches CarSim's 'Vx' by name, but its values are m/s, not the default km/h.
  expect_guess(j, "vx", "vx", "m/s");
  EXPECT_EQ(j["column_map"]["signals"]["vx"]["status"], "found, unit guessed");
  EXPECT_EQ(j["draft_columns"]["vx"]["unit"], "m/s");
  EXPECT_EQ(j["draft_columns"]["vy"]["unit"], "m/s");
  expect_draft_runs(kRevs);
}

TEST_F(InspectCommand, TheRevsConfigMapsEverySignalAndNeedsNoGuess) {
  const nlohmann::json j =
      inspect_json(kRevs, "--config '" + kSourceDir + "/configs/real/revs_ferrari250lm.json'");
  EXPECT_TRUE(j["guesses"].empty()) << j["guesses"].dump(2);
  EXPECT_TRUE(j["column_map"]["missing"].empty());
  EXPECT_EQ(j["column_map"]["signals"]["steering_wheel"]["status"], "disabled");
}

TEST_F(InspectCommand, RenamedTwinsInRadiansPerSecondAreFound) {
  // Yaw rate in rad/s, speed in km/h, steering wheel in deg.
  const auto twin = write("twin_rad.csv", dlc_twin({"spd", "yr", "sw", 1.0, 1.0 / kDegPerRad}));
  const nlohmann::json j = inspect_json(twin.string());
  expect_guess(j, "vx", "spd", "km/h");
  expect_guess(j, "yaw_rate", "yr", "rad/s");
  expect_guess(j, "steering_wheel", "sw", "deg");
  EXPECT_EQ(j["column_map"]["signals"]["steer_front_left"]["status"], "absent (optional)");
  expect_draft_runs(twin.string());
}

TEST_F(InspectCommand, RescaledTwinsInMetresPerSecondAreFound) {
  // Speed in m/s, yaw rate in deg/s: the slope of ay = k·v·r tells the pair of units apart.
  const auto twin = write("twin_mps.csv", dlc_twin({"speed", "gyro_z", "steer", 1.0 / 3.6, 1.0}));
  const nlohmann::json j = inspect_json(twin.string());
  expect_guess(j, "vx", "speed", "m/s");
  expect_guess(j, "yaw_rate", "gyro_z", "deg/s");
  expect_guess(j, "steering_wheel", "steer", "deg");
  expect_draft_runs(twin.string());
}

TEST_F(InspectCommand, TheDraftKeepsTheGivenConfigsOtherKeys) {
  const auto twin = write("twin.csv", dlc_twin({"spd", "yr", "sw", 1.0, 1.0 / kDegPerRad}));
  const auto config = write("c.json", R"({"seed": 7, "estimators": {"ids": ["aoki"]}})");
  const std::string draft = (dir_ / "draft.json").string();
  const Outcome o =
      sideslip("inspect '" + twin.string() + "' --config '" + config.string() + "' -o '" + draft + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(draft));
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["columns"]["yaw_rate"]["column"], "yr");
  EXPECT_EQ(j["columns"]["steer_front_left"], (nlohmann::json{{"column", ""}}));
}

TEST_F(InspectCommand, HolesAndDuplicatedStampsAreReportedByLine) {
  std::string csv = "Time, Vx\n";
  const double times[] = {0.0, 0.1, 0.2, 0.2, 0.3, 0.4, 1.4, 1.5, 1.6};
  for (const double t : times) csv += std::to_string(t) + ", 80\n";
  const auto file = write("gaps.csv", csv);
  const nlohmann::json j = inspect_json(file.string());
  EXPECT_EQ(j["time"]["duplicate_lines"], (nlohmann::json{5}));  // line 5: the second 0.2
  EXPECT_EQ(j["time"]["hole_lines"], (nlohmann::json{8}));       // 0.4 → 1.4: ten median steps
  EXPECT_TRUE(j["time"]["backward_lines"].empty());
  const Outcome table = sideslip("inspect '" + file.string() + "'");
  EXPECT_NE(table.out.find("holes: 1 (line 8); duplicated stamps: 1 (line 5)"), std::string::npos)
      << table.out;
  EXPECT_NE(table.out.find("required signals missing: yaw_rate ('AVz')"), std::string::npos) << table.out;
}

TEST_F(InspectCommand, BadInputIsOneLineExitTwoAndNothingWritten) {
  const std::string draft = (dir_ / "draft.json").string();
  const auto ragged = write("ragged.csv", "Time, Vx\n0, 1\n0.1\n");
  const Outcome a = sideslip("inspect '" + ragged.string() + "' -o '" + draft + "'");
  EXPECT_EQ(a.code, 2);
  EXPECT_NE(a.err.find("ragged.csv:3"), std::string::npos) << a.err;
  EXPECT_EQ(std::count(a.err.begin(), a.err.end(), '\n'), 1) << a.err;
  EXPECT_FALSE(std::filesystem::exists(draft));

  const Outcome missing = sideslip("inspect '" + (dir_ / "none.csv").string() + "'");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("none.csv"), std::string::npos) << missing.err;

  // The draft is never written over the input.
  const auto log = write("log.csv", dlc_twin({"spd", "yr", "sw", 1.0, 1.0}));
  const std::string before = slurp(log);
  const Outcome over = sideslip("inspect '" + log.string() + "' -o '" + log.string() + "'");
  EXPECT_EQ(over.code, 2);
  EXPECT_EQ(slurp(log), before);

  const Outcome format = sideslip("inspect '" + kDlc + "' --format csv");
  EXPECT_EQ(format.code, 2);
}

// The example of docs/cli.md (`sideslip inspect`) is run and compared by
// tests/architecture/doc_examples_test.cpp.

}  // namespace
