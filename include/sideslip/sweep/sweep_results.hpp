#pragma once
// The results of a sweep (or of one shard of it): one record per run, ordered by run index, and one
// summary per scenario (case × grid point) of the truth it ran on. Everything the output files hold is
// a function of these and the effective config, so a merge of shards writes the bytes of an unsharded
// run. A shard writes shard_K_of_N.json (here); results.json, results.csv and tables.md are reports
// (reports/sweep_result_files.hpp, reports/paper_tables.hpp).
#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sideslip/eval/metrics.hpp"

namespace sideslip {

struct SweepConfig;

struct ShardSpec {
  std::size_t index = 1;  // K, 1-based
  std::size_t count = 1;  // N
};

// "K/N" with 1 ≤ K ≤ N; InputError naming `what` otherwise.
ShardSpec parse_shard(const std::string& text, const std::string& what);

struct RunRecord {
  std::size_t run = 0;       // index in the sweep's run list
  std::size_t scenario = 0;  // case_index * grid points + grid point
  std::size_t case_index = 0;
  std::size_t grid_point = 0;
  std::size_t seed_index = 0;    // Monte Carlo replicate: the run index of the noise streams
  std::vector<Metrics> metrics;  // in the order of the scenario's estimator ids (empty: spun out)
  nlohmann::json calibration;    // the run's offset calibration (calibration_result_to_json); null: off
};

// Facts about the truth a scenario ran on, for the analysis (measured, not assumed).
struct ScenarioSummary {
  std::size_t scenario = 0;
  std::string source;        // file name or "simulated: ..."
  std::string speed_source;  // what the sensor model resolved ("wheels", "true_vx")
  std::size_t steps = 0;     // at T
  double duration_s = 0.0;
  double peak_abs_beta_deg = 0.0;
  double peak_abs_ay_mps2 = 0.0;
  double peak_abs_yaw_rate_deg_s = 0.0;
  // Axle slip angles of the single-track kinematics: αf = atan((vy + a r)/vx) − δ, αr = atan((vy − b r)/vx).
  double peak_abs_slip_front_deg = 0.0;
  double peak_abs_slip_rear_deg = 0.0;
  // Measured speed (replicate 0) minus the true vx: the Δvx of eq 16.
  double speed_error_mean_mps = 0.0;
  double speed_error_max_abs_mps = 0.0;
  std::size_t low_yaw_steps = 0;  // |r_true| below the gate r_th
  bool spun_out = false;          // a simulated case that spun out (skip_if_spun_out): not scored
  double spun_out_at_s = 0.0;
};

struct SweepResults {
  nlohmann::json config;                   // the effective sweep config
  std::size_t total_runs = 0;              // of the whole sweep
  ShardSpec shard;                         // {1, 1} for a whole sweep
  std::vector<RunRecord> runs;             // ascending run index
  std::vector<ScenarioSummary> scenarios;  // ascending scenario index (those this shard ran)
  std::string source;                      // the shard file it was read from, for messages ("" otherwise)
  // Lines for stderr: failed consistency checks of the logs and settings (truth/log_consistency.hpp).
  // Not written to any file.
  std::vector<std::string> warnings;
  // Shards only: each input file of the sweep (its config, vehicles, logs, maneuver configs, external
  // estimators' files) → the FNV-1a 64 hash of its bytes when the shard ran (reports/sweep_manifest.hpp),
  // so that merge refuses shards computed on two versions of one file.
  std::map<std::string, std::string> input_hashes;
};

// The JSON object of a scenario's facts (results.json "scenarios", shard files).
nlohmann::json summary_to_json(const ScenarioSummary& s);
// {"<grid key>": value, ...} of grid point `point` of the sweep config inside `results.config`.
nlohmann::json grid_object(const SweepConfig& config, std::size_t point);

// Shard files: every record at full precision (JSON numbers round-trip exactly).
std::string format_shard_json(const SweepResults& results);
SweepResults parse_shard_json(const nlohmann::json& j, const std::string& source);
// Combines all N shards of one sweep (any order): InputError when configs differ, a shard is missing or
// duplicated, naming the shard files (the odd one out: the config most shards share is the reference).
// The result equals the unsharded SweepResults.
SweepResults merge_shards(std::vector<SweepResults> shards);

}  // namespace sideslip
