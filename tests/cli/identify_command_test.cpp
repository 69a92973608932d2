// End-to-end `sideslip identify`: the stiffnesses of the exactly linear bicycle files and of the
// simulator's mild sine steer come back; a limit maneuver gives secant stiffnesses below the nominal.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <filesystem>
#include <string>

#include "support/cli_runner.hpp"

namespace {

using sideslip::testing::kBigSuvFile;
using sideslip::testing::kSourceDir;
using sideslip::testing::Outcome;
using sideslip::testing::slurp;
namespace fs = std::filesystem;

constexpr double kCf = 131600.0, kCr = 97800.0;

class IdentifyCommand : public sideslip::testing::CliTest {
 protected:
  IdentifyCommand() : CliTest("cli", {}) {}

  nlohmann::json identify_json(const std::string& file, const std::string& extra = "") const {
    const Outcome o = sideslip("identify '" + file + "' --vehicle '" + kBigSuvFile + "' -o '" +
                               (dir_ / "fit.json").string() + "' --format json " + extra);
    EXPECT_EQ(o.code, 0) << o.err;
    return nlohmann::json::parse(o.out);
  }
};

TEST_F(IdentifyCommand, RecoversTheBicycleFilesStiffnessesWithinOnePercent) {
  for (const char* name : {"bicycle_sine_0p025.csv", "bicycle_sine_0p01.csv"}) {
    const nlohmann::json j = identify_json(kSourceDir + "/tests/data/" + name);
    EXPECT_NEAR(j["front"]["stiffness_n_per_rad"].get<double>() / kCf, 1.0, 0.01) << name;
    EXPECT_NEAR(j["rear"]["stiffness_n_per_rad"].get<double>() / kCr, 1.0, 0.01) << name;
    EXPECT_GT(j["front"]["r_squared"].get<double>(), 0.999) << name;
    // The interval holds the truth (the data are exact; the residual is the derivative's bias).
    EXPECT_LT(std::abs(j["rear"]["stiffness_n_per_rad"].get<double>() - kCr),
              j["rear"]["ci95_half_width_n_per_rad"].get<double>() * 3.0)
        << name;
  }
}

TEST_F(IdentifyCommand, WritesTheVehicleFileWithEveryOtherKeyKept) {
  const std::string file = kSourceDir + "/tests/data/bicycle_sine_0p01.csv";
  const Outcome o = sideslip("identify '" + file + "' --vehicle '" + kBigSuvFile + "' -o '" +
                             (dir_ / "fit.json").string() + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(o.out.empty());
  EXPECT_NE(o.err.find("axle   stiffness_n_rad"), std::string::npos) << o.err;
  nlohmann::json written = nlohmann::json::parse(slurp(dir_ / "fit.json"));
  nlohmann::json original = nlohmann::json::parse(slurp(kBigSuvFile));
  EXPECT_NEAR(written["cornering_stiffness_front_n_per_rad"].get<double>() / kCf, 1.0, 0.01);
  written.erase("cornering_stiffness_front_n_per_rad");
  written.erase("cornering_stiffness_rear_n_per_rad");
  original.erase("cornering_stiffness_front_n_per_rad");
  original.erase("cornering_stiffness_rear_n_per_rad");
  EXPECT_EQ(written, original);  // the simulation section included
  EXPECT_EQ(slurp(dir_ / "fit.json"), nlohmann::json::parse(slurp(dir_ / "fit.json")).dump(2) + "\n");
  // The written file is a vehicle file `run` reads; the same inputs write the same bytes.
  const std::string first = slurp(dir_ / "fit.json");
  ASSERT_EQ(sideslip("identify '" + file + "' --vehicle '" + kBigSuvFile + "' -o '" +
                     (dir_ / "fit.json").string() + "'")
                .code,
            0);
  EXPECT_EQ(slurp(dir_ / "fit.json"), first);
  EXPECT_EQ(sideslip("run '" + file + "' --vehicle '" + (dir_ / "fit.json").string() + "'").code, 0);
}

// The simulator's Magic Formula tyres are nearly linear at 0.12 g (mild sine steer, 80 km/h): measured
// −0.9 % front, −0.1 % rear (load transfer and roll are not in the single-track model).
TEST_F(IdentifyCommand, RecoversTheSimulatorsStiffnessesOnAMildSineSteer) {
  const std::string csv = (dir_ / "mild.csv").string();
  ASSERT_EQ(sideslip("simulate --maneuver sine_steer_mild --mu high --speed-kmh 80 --vehicle '" + kBigSuvFile +
                     "' --maneuver-config '" + kSourceDir + "/configs/maneuvers/sine_steer_mild.json' -o '" +
                     csv + "'")
                .code,
            0);
  const nlohmann::json j = identify_json(csv);
  EXPECT_NEAR(j["front"]["stiffness_n_per_rad"].get<double>() / kCf, 1.0, 0.02);
  EXPECT_NEAR(j["rear"]["stiffness_n_per_rad"].get<double>() / kCr, 1.0, 0.02);
}

// At the limit (0.8 g) the tyres saturate: the concave Magic Formula lies below its slope at zero slip,
// so the fitted (secant) stiffnesses are below the nominal (measured −5.4 % front, −17.6 % rear).
TEST_F(IdentifyCommand, ALimitSineSteerGivesStiffnessesBelowTheNominal) {
  const std::string csv = (dir_ / "limit.csv").string();
  ASSERT_EQ(sideslip("simulate --maneuver sine_steer_limit --mu high --speed-kmh 80 --vehicle '" + kBigSuvFile +
                     "' --maneuver-config '" + kSourceDir + "/configs/maneuvers/sine_steer_limit.json' -o '" +
                     csv + "'")
                .code,
            0);
  const nlohmann::json j = identify_json(csv);
  EXPECT_LT(j["front"]["stiffness_n_per_rad"].get<double>(), kCf * 0.98);
  EXPECT_LT(j["rear"]["stiffness_n_per_rad"].get<double>(), kCr * 0.9);
}

TEST_F(IdentifyCommand, TheWindowSelectsTheSamples) {
  const std::string file = kSourceDir + "/tests/data/bicycle_sine_0p01.csv";
  const nlohmann::json whole = identify_json(file);
  const nlohmann::json part = identify_json(file, "--from 0.5 --to 3.2");
  EXPECT_EQ(part["window_start_s"], 0.5);
  EXPECT_NEAR(part["window_end_s"].get<double>(), 3.2, 1e-9);
  EXPECT_EQ(part["samples_total"], 271);
  EXPECT_LT(part["samples_used"].get<int>(), whole["samples_used"].get<int>());
}

// identify reads the log through the run config's input limits, as `run` does (it used to ignore them):
// a hole in the time column is an error unless input.time_gaps = "accept", which bridges and reports it;
// input.max_log_mib caps the file.
TEST_F(IdentifyCommand, HonoursTheRunConfigsInputLimits) {
  std::string lines;
  {
    const std::string text = slurp(kSourceDir + "/tests/data/bicycle_sine_0p01.csv");
    std::size_t line = 0, begin = 0;
    for (std::size_t end = text.find('\n'); end != std::string::npos; end = text.find('\n', begin = end + 1)) {
      ++line;  // file lines 401-420 (t = 3.99 s to 4.18 s) left out: 0.21 s from t = 3.98 s to the next
      if (line < 401 || line > 420) lines += text.substr(begin, end - begin + 1);
    }
  }
  const fs::path log = write("holed.csv", lines);
  const auto identify_with = [&](const std::string& config) {
    return sideslip("identify '" + log.string() + "' --vehicle '" + kBigSuvFile + "' --config '" +
                    write("c.json", config).string() + "' -o '" + (dir_ / "fit.json").string() + "'");
  };
  const Outcome refused = identify_with("{}");
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find(log.string() + ":401: hole in the time column"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir_ / "fit.json"));

  const Outcome bridged = identify_with(R"({"input": {"time_gaps": "accept"}})");
  EXPECT_EQ(bridged.code, 0) << bridged.err;
  EXPECT_NE(bridged.err.find("sideslip: warning: " + log.string() +
                             ":401: hole in the time column of 0.21 s after t = 3.98 s, bridged"),
            std::string::npos)
      << bridged.err;
  EXPECT_TRUE(fs::exists(dir_ / "fit.json"));
  fs::remove(dir_ / "fit.json");

  const Outcome capped = identify_with(R"({"input": {"max_log_mib": 0.01}})");  // 10 KiB, the log is 118
  EXPECT_EQ(capped.code, 2);
  EXPECT_NE(capped.err.find(log.string() + ": file too large: more than "), std::string::npos)
      << capped.err;
  EXPECT_FALSE(fs::exists(dir_ / "fit.json"));
}

}  // namespace
