// The sweep runner: replicate j of a file case is exactly `sideslip run --seed <base>` with run index j;
// the thread count and sharding never change a byte; noise scale 0 is the noise-free sensor; a case
// generated in memory by the simulator agrees with the committed file made by `sideslip simulate`.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/external/estimator_by_id.hpp"
#include "sideslip/eval/offset_calibration.hpp"
#include "sideslip/eval/runner.hpp"
#include "sideslip/formats/maneuver_csv.hpp"
#include "sideslip/reports/paper_tables.hpp"
#include "sideslip/reports/run_report.hpp"
#include "sideslip/reports/sweep_result_files.hpp"
#include "sideslip/sensors/sensor_model.hpp"
#include "sideslip/signals/resample.hpp"
#include "sideslip/sweep/seed_statistics.hpp"
#include "sideslip/sweep/sweep.hpp"
#include "support/cli_runner.hpp"
#include "sweep_test_support.hpp"

namespace sideslip {
namespace {

using nlohmann::json;
using sweep_test::in_source_dir;
using sweep_test::slurp;
using sweep_test::write_file;
namespace fs = std::filesystem;

SweepOptions with_jobs(std::size_t jobs) {
  SweepOptions o;
  o.jobs = jobs;
  return o;
}

SweepConfig small_config(std::size_t seeds) {
  json j = json::parse(R"({
    "name": "small",
    "run": {"seed": 5},
    "cases": [{"name": "dlc", "file": "data/maneuvers/dlc_low_mu.csv"},
              {"name": "slalom", "file": "data/maneuvers/slalom_split_mu.csv"}],
    "grid": [{"key": "noise_scale", "values": [0, 1, 3]}],
    "tables": [{"title": "T", "paper_table": 2, "rows": [{"label": "DLC", "case": "dlc"},
                                                         {"label": "slalom", "case": "slalom"}]}]
  })");
  j["seeds"] = seeds;
  return sweep_config_from_json(j, "small.json");
}

std::string all_outputs(const SweepResults& r) {
  return format_results_json(r) + format_results_long_csv(r) + format_tables_markdown(r);
}

TEST(SweepRun, RunListIsCaseGridSeedInOrder) {
  const std::vector<PlannedRun> plan = plan_runs(small_config(4));
  ASSERT_EQ(plan.size(), 2u * 3u * 4u);
  EXPECT_EQ(plan[5].case_index, 0u);
  EXPECT_EQ(plan[5].grid_point, 1u);
  EXPECT_EQ(plan[5].seed_index, 1u);
  EXPECT_EQ(plan[12].case_index, 1u);
}

TEST(SweepRun, ReplicateEqualsTheLockstepRunOfThatSeedAndRunIndex) {
  in_source_dir([] {
    const SweepConfig config = small_config(3);
    const SweepResults results = run_sweep(config, {});
    // Case 0, grid point 1 (noise × 1), replicate 2, recomputed by hand the way `sideslip run` does.
    const VehicleParams vehicle = load_vehicle_file(config.run.vehicle_path).params;
    const Trace truth =
        resample(read_maneuver_file("data/maneuvers/dlc_low_mu.csv", config.run.columns, vehicle), 0.04)
            .trace;
    const auto measurements = make_measurements(truth, config.run.sensors, vehicle, 5, 2);
    std::vector<std::unique_ptr<Estimator>> owned;
    std::vector<Estimator*> estimators;
    for (const std::string& id : config.run.estimator_ids) {
      owned.push_back(make_estimator(id, vehicle, config.run.estimators));
      estimators.push_back(owned.back().get());
    }
    const RunResult expected = run_lockstep(truth, measurements, estimators, config.run.metrics);
    const RunRecord& r = results.runs.at(1 * 3 + 2);
    ASSERT_EQ(r.case_index, 0u);
    ASSERT_EQ(r.grid_point, 1u);
    ASSERT_EQ(r.seed_index, 2u);
    ASSERT_EQ(r.metrics.size(), expected.metrics.size());
    for (std::size_t e = 0; e < r.metrics.size(); ++e) {
      EXPECT_EQ(r.metrics[e].max_abs_deg, expected.metrics[e].max_abs_deg);
      EXPECT_EQ(r.metrics[e].mean_abs_deg, expected.metrics[e].mean_abs_deg);
      EXPECT_EQ(r.metrics[e].counts.gated_steps, expected.metrics[e].counts.gated_steps);
    }
  });
}

// With the offset calibration on, every run records the window and offsets it used (those `sideslip run`
// finds on the same replicate), in results.json and through a shard file; off, records carry none.
TEST(SweepRun, EveryRunRecordsItsOffsetCalibration) {
  in_source_dir([] {
    json j = json::parse(R"({
      "seeds": 3,
      "run": {"seed": 5, "sensors": {"preset": "paper", "yaw_rate_bias_deg_s": 0.5},
              "calibration": {"mode": "window", "start_s": 0, "end_s": 2.5}},
      "cases": [{"name": "dlc", "file": "data/maneuvers/dlc_low_mu.csv"}]
    })");
    const SweepConfig config = sweep_config_from_json(j, "calibrated.json");
    const SweepResults results = run_sweep(config, {});
    const VehicleParams vehicle = load_vehicle_file(config.run.vehicle_path).params;
    const Trace truth =
        resample(read_maneuver_file("data/maneuvers/dlc_low_mu.csv", config.run.columns, vehicle), 0.04)
            .trace;
    ASSERT_EQ(results.runs.size(), 3u);
    for (const RunRecord& r : results.runs) {
      const auto measurements = make_measurements(truth, config.run.sensors, vehicle, 5, r.seed_index);
      const CalibrationResult expected = estimate_offsets(measurements, config.run.calibration, "dlc");
      ASSERT_FALSE(r.calibration.is_null());
      EXPECT_EQ(r.calibration, calibration_result_to_json(expected, CalibrationSettings::Mode::kWindow));
      EXPECT_EQ(r.calibration["samples"], 63);  // 0 to 2.48 s at T = 0.04 s
      // The injected 0.5 deg/s is found within 5 σ/√N of the paper's gyro noise (0.2 deg/s).
      EXPECT_NEAR(r.calibration["yaw_rate_offset_deg_s"].get<double>(), 0.5, 5 * 0.2 / std::sqrt(63.0));
    }
    const json file = json::parse(format_results_json(results));
    EXPECT_EQ(file["runs"][1]["calibration"], results.runs[1].calibration);
    const SweepResults back = parse_shard_json(json::parse(format_shard_json(results)), "shard");
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(back.runs[i].calibration, results.runs[i].calibration);

    j["run"].erase("calibration");
    const SweepResults off = run_sweep(sweep_config_from_json(j, "uncalibrated.json"), {});
    EXPECT_TRUE(off.runs[0].calibration.is_null());
    EXPECT_FALSE(json::parse(format_results_json(off))["runs"][0].contains("calibration"));
  });
}

TEST(SweepRun, NoiseScaleZeroIsTheNoiseFreeSensorAndEverySeedAgrees) {
  in_source_dir([] {
    const SweepResults results = run_sweep(small_config(3), {});
    // Grid point 0 (scale 0): no random draw is left, so all replicates give identical metrics.
    for (std::size_t s = 1; s < 3; ++s)
      for (std::size_t e = 0; e < 3; ++e)
        EXPECT_EQ(results.runs[s].metrics[e].max_abs_deg, results.runs[0].metrics[e].max_abs_deg);
    // ... and at scale 3 they differ.
    EXPECT_NE(results.runs[6].metrics[2].max_abs_deg, results.runs[7].metrics[2].max_abs_deg);
  });
}

TEST(SweepRun, NoiseScaleZeroAlsoRemovesDriftAndJitter) {
  in_source_dir([] {
    json j = json::parse(R"({
      "seeds": 3,
      "run": {"seed": 5, "sensors": {"preset": "none", "speed_source": "true_vx",
                                     "yaw_rate_drift_deg_s_sqrt_s": 0.05, "speed_drift_mps_sqrt_s": 0.05,
                                     "sample_time_jitter_s": 0.002}},
      "cases": [{"name": "dlc", "file": "data/maneuvers/dlc_low_mu.csv"}],
      "grid": [{"key": "noise_scale", "values": [0, 1]}]
    })");
    const SweepResults results = run_sweep(sweep_config_from_json(j, "drift.json"), {});
    ASSERT_EQ(results.runs.size(), 6u);
    for (std::size_t s = 1; s < 3; ++s)  // scale 0: every replicate is the same noise-free run
      for (std::size_t e = 0; e < 3; ++e)
        EXPECT_EQ(results.runs[s].metrics[e].max_abs_deg, results.runs[0].metrics[e].max_abs_deg);
    for (std::size_t e = 0; e < 3; ++e)  // scale 1: drift and jitter draw differently per replicate
      EXPECT_NE(results.runs[3].metrics[e].max_abs_deg, results.runs[4].metrics[e].max_abs_deg) << e;
  });
}

TEST(SweepRun, JobsAndShardsNeverChangeAByte) {
  in_source_dir([] {
    const SweepConfig config = small_config(4);
    const SweepResults one = run_sweep(config, with_jobs(1));
    SweepOptions three;
    three.jobs = 3;
    const std::string reference = all_outputs(one);
    EXPECT_EQ(all_outputs(run_sweep(config, three)), reference);
    for (std::size_t n : {2u, 5u, 30u}) {  // 30 > 24 runs: some shards are empty
      std::vector<SweepResults> shards;
      for (std::size_t k = n; k >= 1; --k) {  // reverse order: merge must not depend on it
        SweepOptions o;
        o.jobs = 2;
        o.shard = {k, n};
        shards.push_back(parse_shard_json(json::parse(format_shard_json(run_sweep(config, o))), "shard"));
      }
      EXPECT_EQ(all_outputs(merge_shards(std::move(shards))), reference) << n << " shards";
    }
  });
}

TEST(SweepRun, MergeRejectsMissingDuplicateAndForeignShards) {
  in_source_dir([] {
    const SweepConfig config = small_config(2);
    auto shard = [&](std::size_t k, std::size_t n, const SweepConfig& c) {
      SweepOptions o;
      o.shard = {k, n};
      return run_sweep(c, o);
    };
    EXPECT_THROW(merge_shards({shard(1, 3, config), shard(3, 3, config)}), InputError);
    EXPECT_THROW(merge_shards({shard(1, 2, config), shard(1, 2, config), shard(2, 2, config)}), InputError);
    EXPECT_THROW(merge_shards({shard(1, 2, config), shard(2, 2, small_config(3))}), InputError);
    EXPECT_THROW(merge_shards({shard(1, 2, config), shard(2, 3, config)}), InputError);
    EXPECT_NO_THROW(merge_shards({shard(2, 2, config), shard(1, 2, config)}));
  });
}

TEST(SweepRun, ASimulatedCaseAgreesWithTheCommittedFileOfTheSameScenario) {
  in_source_dir([] {
    // data/maneuvers/dlc_high_mu.csv is `sideslip simulate --maneuver dlc --mu high --speed-kmh 80` written
    // with 5-6 decimals; the in-memory run differs from it only by that rounding.
    const SweepConfig config = sweep_config_from_json(json::parse(R"({
      "seeds": 2,
      "cases": [{"name": "file", "file": "data/maneuvers/dlc_high_mu.csv"},
                {"name": "sim", "simulate": {"maneuver": "dlc", "surface": "high", "speed_kmh": 80}}]})"),
                                                      "sim.json");
    const SweepResults r = run_sweep(config, with_jobs(2));
    ASSERT_EQ(r.runs.size(), 4u);
    for (std::size_t s = 0; s < 2; ++s) {
      for (std::size_t e = 0; e < 3; ++e) {
        EXPECT_NEAR(r.runs[2 + s].metrics[e].max_abs_deg, r.runs[s].metrics[e].max_abs_deg, 2e-3);
        EXPECT_NEAR(r.runs[2 + s].metrics[e].mean_abs_deg, r.runs[s].metrics[e].mean_abs_deg, 5e-4);
      }
    }
    EXPECT_EQ(r.scenarios[1].steps, r.scenarios[0].steps);
    EXPECT_NEAR(r.scenarios[1].peak_abs_beta_deg, r.scenarios[0].peak_abs_beta_deg, 1e-3);
  });
}

// The committed DLC log with a 1 s hole after row 500 (shift_after: every later time + 1 s), and with its
// Ay column zeroed (zero_ay: a log whose ay contradicts r·vx, a consistency finding).
std::string edited_dlc_log(bool hole, bool zero_ay) {
  std::istringstream in(slurp("data/maneuvers/dlc_high_mu.csv"));
  std::string out, line;
  std::getline(in, line);
  out += line + "\n";
  for (int row = 0; std::getline(in, line); ++row) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    if (hole && row > 500) cells[0] = fmt::format(" {:.3f}", std::stod(cells[0]) + 1.0);
    if (zero_ay) cells[6] = " 0.000000";  // Ay
    out += fmt::format("{}\n", fmt::join(cells, ","));
  }
  return out;
}

// Every key of the run's "input" block decides how a log is read, so two cases of one file that differ
// in one of them only are two truths: the second case does not get the first one's reading. Each pair's
// first case reads the log, its second refuses it; with a shared truth the sweep would pass.
TEST(SweepRun, EachKeyOfTheInputBlockIsPartOfALogsTruth) {
  const testing::ScratchDir scratch(testing::current_test_dir_name("sweep"));
  in_source_dir([&] {
    const std::string clean = (scratch / "clean.csv").string(), holed = (scratch / "hole.csv").string(),
                      contradicting = (scratch / "zero_ay.csv").string();
    write_file(clean, edited_dlc_log(false, false));
    write_file(holed, edited_dlc_log(true, false));
    write_file(contradicting, edited_dlc_log(false, true));
    struct Pair {
      std::string file;
      json reads, refuses;
      std::string refusal;
    };
    const Pair pairs[] = {
        {holed, {{"time_gaps", "accept"}}, {{"time_gaps", "error"}}, "hole in the time column"},
        {holed, {{"max_time_gap_samples", 1000}}, {{"max_time_gap_samples", 5}}, "hole in the time column"},
        {clean, {{"max_log_mib", 16}}, {{"max_log_mib", 0.01}}, "file too large"},
        {contradicting, {{"consistency", "warn"}}, {{"consistency", "strict"}}, "ay against r·vx"},
    };
    for (const Pair& p : pairs) {
      SCOPED_TRACE(p.refuses.dump());
      const json cases = {{{"name", "reads"}, {"file", p.file}, {"run", {{"input", p.reads}}}},
                          {{"name", "refuses"}, {"file", p.file}, {"run", {{"input", p.refuses}}}}};
      const json alone = {{{"name", "reads"}, {"file", p.file}, {"run", {{"input", p.reads}}}}};
      EXPECT_NO_THROW(run_sweep(sweep_config_from_json({{"cases", alone}}, "input.json"), {}));
      try {
        run_sweep(sweep_config_from_json({{"cases", cases}}, "input.json"), {});
        ADD_FAILURE() << "the second case was not read with its own input block";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(p.refusal), std::string::npos) << e.what();
      }
    }
  });
}

// "accelerometer_rotation_terms" in a case's simulate block reaches the simulator (as the flag of
// `sideslip simulate` does): with the sprung-mass accelerometer the estimators see other Ay_SM, Ax_SM, and
// the two cases are two truths (the switch is part of the truth's key).
TEST(SweepRun, TheAccelerometerRotationTermsReachTheSimulator) {
  in_source_dir([] {
    const SweepConfig config = sweep_config_from_json(json::parse(R"({
      "run": {"sensors": {"preset": "none", "accelerometer_source": "sprung_mass"}},
      "cases": [{"name": "plain", "simulate": {"maneuver": "dlc", "surface": "high", "speed_kmh": 80}},
                {"name": "rotation", "simulate": {"maneuver": "dlc", "surface": "high", "speed_kmh": 80,
                                                  "accelerometer_rotation_terms": true}}]})"),
                                                      "rotation.json");
    EXPECT_TRUE(config.cases[1].simulate->accelerometer_rotation_terms);
    EXPECT_FALSE(config.cases[0].simulate->accelerometer_rotation_terms);
    const SweepResults r = run_sweep(config, {});
    ASSERT_EQ(r.runs.size(), 2u);
    // The reference (β from the states) is the same motion; what the accelerometer reads is not.
    EXPECT_EQ(r.scenarios[0].peak_abs_beta_deg, r.scenarios[1].peak_abs_beta_deg);
    for (std::size_t e = 0; e < r.runs[0].metrics.size(); ++e)
      EXPECT_NE(r.runs[0].metrics[e].rms_deg, r.runs[1].metrics[e].rms_deg) << r.runs[0].metrics[e].estimator;
  });
}

TEST(SweepRun, TheVehiclePatchReachesTheStrictSimulatorParserAndChangesTheTruth) {
  in_source_dir([] {
    auto config_with = [](const json& patch) {
      json j = json::parse(R"({"cases": [{"name": "sim", "simulate": {"maneuver": "dlc", "surface": "low",
                                                                      "speed_kmh": 60}}]})");
      j["cases"][0]["simulate"]["vehicle_simulation_patch"] = patch;
      return sweep_config_from_json(j, "patch.json");
    };
    EXPECT_THROW(run_sweep(config_with(json::parse(R"({"tire": {"shape_lateral_typo": 1}})")), {}),
                 InputError);
    const SweepResults base = run_sweep(config_with(json::object()), {});
    const SweepResults stiffer =
        run_sweep(config_with(json::parse(R"({"tire": {"shape_lateral": 1.6}})")), {});
    EXPECT_NE(base.scenarios[0].peak_abs_beta_deg, stiffer.scenarios[0].peak_abs_beta_deg);
  });
}

TEST(SweepRun, TheSimulatedVehicleCanDifferFromTheOneTheEstimatorsAreTold) {
  in_source_dir([] {
    // Naming the run's own vehicle file is the default; a heavier truth vehicle changes the truth while
    // the estimators keep the nominal file (model mismatch).
    const fs::path heavier = fs::temp_directory_path() / "sideslip_heavier_suv.json";
    json vehicle = json::parse(slurp("configs/vehicles/big_suv.json"));
    vehicle["mass_kg"] = vehicle["mass_kg"].get<double>() * 1.15;
    write_file(heavier, vehicle.dump(2));
    json j = json::parse(R"({"cases": [
      {"name": "nominal", "simulate": {"maneuver": "dlc", "surface": "high", "speed_kmh": 80}},
      {"name": "same", "simulate": {"maneuver": "dlc", "surface": "high", "speed_kmh": 80,
                                    "vehicle": "configs/vehicles/big_suv.json"}},
      {"name": "heavier", "simulate": {"maneuver": "dlc", "surface": "high", "speed_kmh": 80}}]})");
    j["cases"][2]["simulate"]["vehicle"] = heavier.string();
    const SweepConfig config = sweep_config_from_json(j, "mismatch.json");
    EXPECT_EQ(sweep_config_to_json(config)["cases"][2]["simulate"]["vehicle"], heavier.string());
    EXPECT_FALSE(sweep_config_to_json(config)["cases"][0]["simulate"].contains("vehicle"));
    const SweepResults r = run_sweep(config, with_jobs(2));
    fs::remove(heavier);
    ASSERT_EQ(r.runs.size(), 3u);
    for (std::size_t e = 0; e < 3; ++e)
      EXPECT_EQ(r.runs[1].metrics[e].mean_abs_deg, r.runs[0].metrics[e].mean_abs_deg);
    EXPECT_NE(r.scenarios[2].peak_abs_beta_deg, r.scenarios[0].peak_abs_beta_deg);
    EXPECT_NE(r.runs[2].metrics[0].mean_abs_deg, r.runs[0].metrics[0].mean_abs_deg);
    EXPECT_NE(r.scenarios[2].source.find("truth vehicle"), std::string::npos);
  });
}

TEST(SweepRun, TheSummaryOfResultsJsonIsTheStatisticsOfTheRecords) {
  in_source_dir([] {
    const SweepResults r = run_sweep(small_config(5), {});
    const json j = json::parse(format_results_json(r));
    // Scenario 4 = case 1 (slalom), noise × 1; estimator 2 (ekf); metric 1 (mean_abs_deg).
    std::vector<double> values;
    for (const RunRecord& rec : r.runs)
      if (rec.scenario == 4) values.push_back(rec.metrics[2].mean_abs_deg);
    ASSERT_EQ(values.size(), 5u);
    const SeedStatistics expected = seed_statistics(values);
    bool found = false;
    for (const json& row : j["summary"]) {
      if (row["scenario"] != 4 || row["estimator"] != "ekf" || row["metric"] != "mean_abs_deg") continue;
      found = true;
      EXPECT_EQ(row["case"], "slalom");
      EXPECT_EQ(row["grid"]["noise_scale"], 1);
      EXPECT_EQ(row["n"], 5);
      EXPECT_DOUBLE_EQ(row["mean"].get<double>(), expected.mean);
      EXPECT_DOUBLE_EQ(row["ci95_half_width"].get<double>(), expected.ci95_half);
      EXPECT_GT(expected.ci95_half, 0.0);
    }
    EXPECT_TRUE(found);
  });
}

TEST(SweepRun, ScenarioFactsAreMeasuredFromTheTruth) {
  in_source_dir([] {
    const SweepResults r = run_sweep(small_config(1), {});
    const ScenarioSummary& noisy = r.scenarios[1];  // dlc, scale 1: wheel speed, speed error from the wheels
    EXPECT_EQ(noisy.speed_source, "wheels");
    EXPECT_GT(noisy.peak_abs_beta_deg, 0.1);
    EXPECT_GT(noisy.speed_error_max_abs_mps, 0.0);
    EXPECT_LE(std::abs(noisy.speed_error_mean_mps), noisy.speed_error_max_abs_mps);
    EXPECT_GT(noisy.low_yaw_steps, 0u);
    EXPECT_LT(noisy.low_yaw_steps, noisy.steps);
  });
}

}  // namespace
}  // namespace sideslip
