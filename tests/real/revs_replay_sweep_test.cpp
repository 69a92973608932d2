// configs/sweeps/revs_replay.json (docs/validation.md, "Replay cases in a sweep"): it looks only at the
// REVS calibration part, pairs each replayed window with the measured log cut to the same window, and its
// replay cases score exactly what `simulate --replay` followed by `run` scores on the same window.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_runner.hpp"

namespace {

using sideslip::testing::kSourceDir;
using sideslip::testing::Outcome;
using sideslip::testing::slurp;

nlohmann::json shipped_json(const std::string& relative) {
  return nlohmann::json::parse(slurp(kSourceDir + "/" + relative));
}

class RevsReplaySweep : public sideslip::testing::SourceDirCliTest {
 protected:
  RevsReplaySweep() : SourceDirCliTest("real") {}
};

// Tune and look on the calibration part only: every window ends at or before the end of configs/real.json's
// calibration case (the one place the split is written), and each replay has its measured twin.
TEST(RevsReplaySweepConfig, LooksOnlyAtTheCalibrationPartAndPairsEveryReplayWithTheMeasuredWindow) {
  double calibration_end_s = 0.0;
  const nlohmann::json real = shipped_json("configs/real.json");  // held: the loop refers into it
  for (const auto& c : real["cases"])
    if (c["name"] == "revs_calibration") calibration_end_s = c["run"]["window"]["end_s"].get<double>();
  ASSERT_GT(calibration_end_s, 0.0);
  std::map<std::string, nlohmann::json> measured;  // file + window → case
  const nlohmann::json cases = shipped_json("configs/sweeps/revs_replay.json")["cases"];
  for (const auto& c : cases) {
    const nlohmann::json& window = c["run"]["window"];
    EXPECT_LE(window["end_s"].get<double>(), calibration_end_s) << c["name"];
    EXPECT_LT(window["start_s"].get<double>(), window["end_s"].get<double>()) << c["name"];
    if (c.contains("file")) measured[c["file"].get<std::string>() + window.dump()] = c;
  }
  std::size_t replays = 0;
  for (const auto& c : cases) {
    if (!c.contains("replay")) continue;
    ++replays;
    EXPECT_TRUE(measured.contains(c["replay"]["file"].get<std::string>() + c["run"]["window"].dump()))
        << c["name"] << " has no measured case of the same log and window";
  }
  EXPECT_EQ(replays, measured.size());
  EXPECT_GE(replays, 1u);
}

// The sweep's replay case and the command line's two steps run the one replay: the same errors, up to the
// 5-6 decimals the replayed CSV is written with (measured: 6e-6 deg).
TEST_F(RevsReplaySweep, AReplayCaseScoresWhatSimulateReplayThenRunScores) {
  const Outcome sweep =
      sideslip("sweep configs/sweeps/revs_replay.json --jobs 2 --out '" + dir_.string() + "'");
  ASSERT_EQ(sweep.code, 0) << sweep.err;
  const nlohmann::json results = nlohmann::json::parse(slurp(dir_ / "results.json"));
  const nlohmann::json& config = results["config"]["cases"][1];
  ASSERT_EQ(config["name"], "replayed_150");
  const nlohmann::json& window = config["run"]["window"];
  const std::string csv = (dir_ / "replayed_150.csv").string();
  const Outcome replayed =
      sideslip("simulate --replay " + config["replay"]["file"].get<std::string>() +
               " --config configs/real/revs_ferrari250lm.json --from " + window["start_s"].dump() + " --to " +
               window["end_s"].dump() + " --mu " + config["replay"]["mu"].dump() + " -o '" + csv + "'");
  ASSERT_EQ(replayed.code, 0) << replayed.err;
  const Outcome run =
      sideslip("run '" + csv + "' --config configs/real/replayed_paper_noise.json --format json");
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json cli = nlohmann::json::parse(run.out)["results"];
  const nlohmann::json& swept = results["runs"][1]["results"];
  ASSERT_EQ(results["runs"][1]["case"], "replayed_150");
  ASSERT_EQ(swept.size(), cli.size());
  for (std::size_t e = 0; e < cli.size(); ++e) {
    SCOPED_TRACE(cli[e]["estimator"].get<std::string>());
    EXPECT_EQ(swept[e]["estimator"], cli[e]["estimator"]);
    EXPECT_EQ(swept[e]["steps"], cli[e]["steps"]);
    EXPECT_NEAR(swept[e]["rms_deg"].get<double>(), cli[e]["rms_deg"].get<double>(), 1e-4);
    EXPECT_NEAR(swept[e]["max_abs_deg"].get<double>(), cli[e]["max_abs_deg"].get<double>(), 1e-4);
  }
}

}  // namespace
