// End-to-end: `sideslip run` with the issue-8 options (--estimators, calibration, the real-log example
// of docs/data.md, sprung-mass accelerometers), through the shell.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

using sideslip::testing::Outcome;
using sideslip::testing::slurp;

// `sideslip ARGS` from the repository root (the docs' commands are written for it).
class RunBeyond : public sideslip::testing::SourceDirCliTest {
 protected:
  RunBeyond() : SourceDirCliTest("beyond") {}
};

TEST_F(RunBeyond, EstimatorsFlagChoosesAndOrdersTheEstimatorsOverTheConfig) {
  const fs::path cfg = write("c.json", R"({"estimators": {"ids": ["aoki"]}})");
  const Outcome o = sideslip("run tests/data/bicycle_sine_0p025.csv --config '" + cfg.string() +
                             "' --estimators fusion,ekf,aoki --format json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  ASSERT_EQ(j["results"].size(), 3u);
  EXPECT_EQ(j["results"][0]["estimator"], "fusion");
  EXPECT_EQ(j["results"][1]["estimator"], "ekf");
  EXPECT_EQ(j["results"][2]["estimator"], "aoki");
  EXPECT_EQ(j["config"]["estimators"]["ids"], nlohmann::json({"fusion", "ekf", "aoki"}));
  EXPECT_FALSE(j.contains("calibration"));  // off: the output is as before
}

TEST_F(RunBeyond, BadEstimatorListsExitTwoNamingTheFlag) {
  for (const std::string list : {"aoki,kalman", "ekf,ekf", "aoki,,fw"}) {
    const Outcome o = sideslip("run tests/data/bicycle_sine_0p025.csv --estimators " + list);
    EXPECT_EQ(o.code, 2) << list;
    EXPECT_NE(o.err.find("--estimators"), std::string::npos) << o.err;
  }
}

TEST_F(RunBeyond, TheRealLogExampleRunsAndFindsTheLoggersOffsets) {
  // data/examples/vbox_dlc_high_mu.csv carries IMU offsets (scripts/make_vbox_example): yaw rate
  // +0.4 deg/s, lateral +0.15 m/s², on top of the sprung-mass readings. The auto window is the straight
  // run-up (2.7 s, about 54 samples at 20 Hz resampled to 0.04 s: N ≈ 68), so the offsets come out within
  // 4σ/√N of the injected ones (σ 0.2 deg/s; for ay σa ⊕ v σr and the roll-free straight).
  const Outcome o =
      sideslip("run data/examples/vbox_dlc_high_mu.csv --config configs/examples/vbox.json --format json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  ASSERT_EQ(j["results"].size(), 4u);
  const auto& c = j["calibration"];
  EXPECT_EQ(c["mode"], "auto");
  EXPECT_EQ(c["window_start_s"].get<double>(), 0.0);
  EXPECT_GT(c["window_end_s"].get<double>(), 2.0);
  const double root_n = std::sqrt(c["samples"].get<double>());
  EXPECT_NEAR(c["yaw_rate_offset_deg_s"].get<double>(), 0.4, 4.0 * 0.2 / root_n);
  EXPECT_NEAR(c["ay_offset_mps2"].get<double>(), 0.15, 4.0 * std::hypot(0.06, 22.2 * 0.2 * 0.01745) / root_n);
  EXPECT_NE(o.err.find("calibration (auto): window 0.000 s"), std::string::npos) << o.err;
  // Every estimator ran on the whole file and stayed finite and sensible (a DLC at 80 km/h: β < 2°).
  for (const auto& r : j["results"]) {
    EXPECT_GT(r["steps"].get<int>(), 200);
    EXPECT_LT(r["max_abs_deg"].get<double>(), 2.0) << r["estimator"];
  }
}

// The output docs/data.md shows for this example is compared by tests/architecture/doc_examples_test.cpp.

TEST_F(RunBeyond, CalibrationRemovesAnInjectedGyroOffsetForTheKinematicEstimators) {
  // GIVEN a 0.5 deg/s gyro bias on the paper's DLC WHEN the offsets are calibrated on the run-up THEN the
  // EKF's mean error is at most that of the bias-free run plus a noise margin, and well below the
  // uncalibrated one.
  const fs::path biased = write("b.json", R"({"sensors": {"yaw_rate_bias_deg_s": 0.5}})");
  const fs::path calibrated = write(
      "c.json",
      R"({"sensors": {"yaw_rate_bias_deg_s": 0.5}, "calibration": {"mode": "window", "start_s": 0, "end_s": 2.5}})");
  const auto mean_ekf = [&](const std::string& extra) {
    const Outcome o = sideslip("run data/maneuvers/dlc_high_mu.csv --estimators ekf --format json " + extra);
    EXPECT_EQ(o.code, 0) << o.err;
    return nlohmann::json::parse(o.out)["results"][0]["mean_abs_deg"].get<double>();
  };
  const double clean = mean_ekf("");
  const double with_bias = mean_ekf("--config '" + biased.string() + "'");
  const double fixed = mean_ekf("--config '" + calibrated.string() + "'");
  EXPECT_GT(with_bias, 2.0 * clean);
  EXPECT_LT(fixed, clean + 0.5 * (with_bias - clean));
}

TEST_F(RunBeyond, SweepRunsApplyTheCalibrationAsRunDoes) {
  // One case with an ay bias, calibrated and not: the sweep's F&W error equals `sideslip run`'s for the
  // same seed (run index 0), and the calibration removes most of the bias' effect.
  const fs::path cfg = write("sweep.json", R"({"name": "cal", "seeds": 1, "proposed": "fw",
    "run": {"sensors": {"ay_bias_mps2": 0.2}, "estimators": {"ids": ["fw"]}},
    "cases": [{"name": "raw", "file": "data/maneuvers/slalom_high_mu.csv"},
              {"name": "cal", "file": "data/maneuvers/slalom_high_mu.csv", "run": {"calibration": {"mode": "auto"}}}]})");
  const Outcome o = sideslip("sweep '" + cfg.string() + "' --jobs 1 --out '" + (dir_ / "out").string() + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto results = nlohmann::json::parse(slurp(dir_ / "out" / "results.json"));
  std::map<std::string, double> mean;
  for (const auto& run : results["runs"]) mean[run["case"]] = run["results"][0]["mean_abs_deg"].get<double>();
  const fs::path run_cfg =
      write("run.json", R"({"sensors": {"ay_bias_mps2": 0.2}, "calibration": {"mode": "auto"}})");
  const Outcome r =
      sideslip("run data/maneuvers/slalom_high_mu.csv --estimators fw --format json --config '" +
               run_cfg.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_DOUBLE_EQ(mean["cal"], nlohmann::json::parse(r.out)["results"][0]["mean_abs_deg"].get<double>());
  EXPECT_LT(mean["cal"], 0.25 * mean["raw"]);
}

TEST_F(RunBeyond, ASettingTheEstimatorRejectsIsNamedByItsConfigKey) {
  // 5e-324 deg/s passes the reader (> 0) but is 0 rad/s: the fusion EKF rejects it, naming the key the
  // user wrote (in deg/s, not the rad/s it is held in).
  const fs::path cfg =
      write("n.json", R"({"estimators": {"ids": ["fusion"], "fusion": {"yaw_rate_noise_deg_s": 5e-324}}})");
  const Outcome o = sideslip("run tests/data/bicycle_sine_0p025.csv --config '" + cfg.string() + "'");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("key 'estimators.fusion.yaw_rate_noise_deg_s': must be a finite number > 0"),
            std::string::npos)
      << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
}

TEST_F(RunBeyond, SprungMassAccelerometersNeedTheirColumns) {
  const fs::path cfg = write("s.json", R"({"sensors": {"accelerometer_source": "sprung_mass"}})");
  const Outcome o = sideslip("run tests/data/bicycle_sine_0p025.csv --config '" + cfg.string() + "'");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("Ax_SM"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("bicycle_sine_0p025.csv"), std::string::npos) << o.err;
  // The paper's files have them: the same config runs there.
  EXPECT_EQ(sideslip("run data/maneuvers/dlc_high_mu.csv --config '" + cfg.string() + "'").code, 0);
}

}  // namespace
