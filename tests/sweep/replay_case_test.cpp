// A sweep case `replay: {...}` (docs/validation.md, "Replay cases in a sweep"): the block is read and
// written by its settings table, the grid's mu and simulation.<path> reach it, its truth is the one
// replay() of `simulate --replay`, a replay of the simulator's own DLC reproduces the simulated case's
// truth, and the thread count never changes a byte.
#include <gtest/gtest.h>

#include <string>

#include "sideslip/error.hpp"
#include "sideslip/eval/replay_validation.hpp"
#include "sideslip/reports/sweep_result_files.hpp"
#include "sideslip/sweep/sweep.hpp"
#include "support/replay_reproduction.hpp"
#include "sweep_test_support.hpp"

namespace sideslip {
namespace {

using nlohmann::json;
using sweep_test::in_source_dir;

// data/maneuvers/dlc_high_mu.csv is `sideslip simulate --maneuver dlc --mu high --speed-kmh 80`.
SweepConfig dlc_and_its_replay(const std::string& extra_replay_keys = "") {
  return sweep_config_from_json(json::parse(R"({
    "run": {"sensors": {"preset": "none"}, "estimators": {"ids": ["aoki", "fw", "ekf", "fusion"]}},
    "cases": [{"name": "simulated", "simulate": {"maneuver": "dlc", "surface": "high", "speed_kmh": 80}},
              {"name": "replayed", "replay": {"file": "data/maneuvers/dlc_high_mu.csv")" +
                                            extra_replay_keys + R"(}}]})"),
                                "replay.json");
}

std::string every_output_of(const SweepResults& r) {
  return format_results_json(r) + format_results_long_csv(r) + format_tables_markdown(r);
}

// The property of tests/truth/replay_test.cpp (support/replay_reproduction.hpp) through the sweep, on the
// estimators' grid (T = 0.04 s) both truths share.
TEST(ReplayCase, TheSimulatorsOwnDlcReplayedReproducesTheSimulatedCasesTruth) {
  in_source_dir([] {
    const SweepConfig config = dlc_and_its_replay();
    const Trace simulated = scenario_truth(config, 0, 0);
    const Trace replayed = scenario_truth(config, 1, 0);
    ASSERT_EQ(replayed.size(), simulated.size());
    EXPECT_DOUBLE_EQ(replayed.time_s.front(), simulated.time_s.front());
    const ReplayComparison c = compare_replay(replayed, simulated);
    EXPECT_GT(c.time_s.size(), 240u);  // 9.93 s at 0.04 s
    testing::expect_within_integration_error(c);
  });
}

TEST(ReplayCase, JobsNeverChangeAByte) {
  in_source_dir([] {
    const json j = json::parse(R"({
      "seeds": 3,
      "run": {"seed": 4},
      "cases": [{"name": "measured", "file": "data/maneuvers/slalom_low_mu.csv"},
                {"name": "replayed", "replay": {"file": "data/maneuvers/slalom_low_mu.csv", "mu": 0.35}},
                {"name": "window", "replay": {"file": "data/maneuvers/dlc_high_mu.csv"},
                 "run": {"window": {"start_s": 1.0, "end_s": 8.0}}}],
      "grid": [{"key": "noise_scale", "values": [0, 1]},
               {"key": "estimators.ekf.speed_noise_mps", "values": [0.1, 0.3]}]
    })");
    const SweepConfig config = sweep_config_from_json(j, "jobs.json");
    SweepOptions one, two;
    two.jobs = 2;
    const std::string reference = every_output_of(run_sweep(config, one));
    EXPECT_EQ(every_output_of(run_sweep(config, two)), reference);
    EXPECT_NE(reference.find("replayed: data/maneuvers/slalom_low_mu.csv"), std::string::npos);
  });
}

TEST(ReplayCase, TheGridsFrictionAndVehiclePatchReachTheReplay) {
  in_source_dir([] {
    json j = json::parse(R"({
      "cases": [{"name": "r", "replay": {"file": "data/maneuvers/dlc_high_mu.csv", "mu": 0.5}}],
      "grid": [{"key": "mu", "values": [0.7, 1.1]},
               {"key": "simulation.tire.stiffness_friction_exponent", "values": [0, 1]}]
    })");
    const SweepConfig config = sweep_config_from_json(j, "grid.json");
    const ReplayCase r = *scenario_replay(config, 0, 3);  // mu 1.1, exponent 1
    EXPECT_EQ(r.mu, 1.1);
    EXPECT_EQ(r.vehicle_simulation_patch, json::parse(R"({"tire": {"stiffness_friction_exponent": 1}})"));
    EXPECT_EQ(scenario_replay(config, 0, 0)->mu, 0.7);
    EXPECT_FALSE(scenario_simulation(config, 0, 0).has_value());
    // A lower friction changes the replayed truth: the axis is not ignored.
    EXPECT_NE(scenario_truth(config, 0, 0).beta_rad, scenario_truth(config, 0, 2).beta_rad);
  });
}

TEST(ReplayCase, TheBlockReadsBackAsItIsWritten) {
  const SweepConfig config = dlc_and_its_replay(
      R"(, "vehicle": "configs/vehicles/big_suv.json", "mu": 1.2, "output_step_s": 0.02,
           "integration_step_s": 0.0005, "accelerometer_rotation_terms": true, "skip_if_spun_out": true)");
  const json written = sweep_config_to_json(config);
  EXPECT_EQ(written["cases"][1]["replay"], json::parse(R"({"file": "data/maneuvers/dlc_high_mu.csv",
      "vehicle": "configs/vehicles/big_suv.json", "mu": 1.2, "output_step_s": 0.02,
      "integration_step_s": 0.0005, "accelerometer_rotation_terms": true, "skip_if_spun_out": true})"));
  EXPECT_EQ(sweep_config_to_json(sweep_config_from_json(written, "again.json")), written);
  // The defaults: the run's vehicle (no key written), high µ, the simulator's steps.
  const json defaults = sweep_config_to_json(dlc_and_its_replay())["cases"][1]["replay"];
  EXPECT_EQ(defaults, json::parse(R"({"file": "data/maneuvers/dlc_high_mu.csv", "mu": 0.85,
      "output_step_s": 0.01, "integration_step_s": 0.001, "accelerometer_rotation_terms": false,
      "skip_if_spun_out": false})"));
}

TEST(ReplayCase, ASpinIsAnErrorWithItsTimeOrReportedWhenSkipped) {
  in_source_dir([] {
    const auto config = [](bool skip) {
      json j =
          json::parse(R"({"cases": [{"name": "ice", "replay": {"file": "data/maneuvers/slalom_high_mu.csv",
                                                                  "mu": 0.2}}]})");
      j["cases"][0]["replay"]["skip_if_spun_out"] = skip;
      return sweep_config_from_json(j, "ice.json");
    };
    std::string message;
    try {
      run_sweep(config(false), {});
    } catch (const InputError& e) {
      message = e.what();
    }
    EXPECT_NE(message.find("case 'ice': key 'cases[0].replay.file': data/maneuvers/slalom_high_mu.csv: the "
                           "replay spun out at "),
              std::string::npos)
        << message;
    const SweepResults skipped = run_sweep(config(true), {});
    ASSERT_EQ(skipped.scenarios.size(), 1u);
    EXPECT_TRUE(skipped.scenarios[0].spun_out);
    EXPECT_GT(skipped.scenarios[0].spun_out_at_s, 1.0);  // in the log's clock, as the error says
    EXPECT_TRUE(skipped.runs[0].metrics.empty());        // not scored
  });
}

TEST(ReplayCase, AKeyOfTheGridThatDoesNotApplyIsRefusedNamingTheCase) {
  const auto error_of = [](const std::string& key) {
    try {
      sweep_config_from_json(
          json::parse(R"({"cases": [{"name": "r", "replay": {"file": "x.csv"}}], "grid": [{"key": ")" + key +
                      R"(", "values": [0.5]}]})"),
          "g.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (const std::string key : {"speed_kmh", "mu_left", "mu_right"})
    EXPECT_EQ(error_of(key),
              "g.json: key 'grid[0].key': '" + key +
                  "' does not apply to case 'r', a replay (its log sets the speed, and a log has no "
                  "course to be left or right of)");
  EXPECT_EQ(error_of("mu"), "");
}

}  // namespace
}  // namespace sideslip
