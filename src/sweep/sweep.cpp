#include "sideslip/sweep/sweep.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>

#include "sideslip/config/replay_case_settings_table.hpp"
#include "sideslip/config/run_config_json.hpp"
#include "sideslip/config/setting_table_json.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/eval/result_json.hpp"
#include "sideslip/eval/run_pipeline.hpp"
#include "sideslip/models/single_track.hpp"
#include "sideslip/sensors/sensor_model.hpp"
#include "sideslip/sweep/task_tree.hpp"
#include "sideslip/truth/log_consistency.hpp"
#include "sideslip/truth/truth_source.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

struct Scenario {
  std::size_t index = 0;
  std::size_t case_index = 0;
  std::size_t grid_point = 0;
  RunConfig run;
  std::optional<SimulatedCase> simulation;
  std::optional<ReplayCase> replay;
  std::size_t truth = 0;  // index into the unique truths
};

struct Truth {
  std::string case_name;
  std::size_t case_index = 0;
  std::string patch_origin;                 // SimulationNames::patch: the keys its vehicle patch comes from
  std::string file;                         // or
  std::optional<SimulatedCase> simulation;  // simulated, or
  std::optional<ReplayCase> replay;         // a log replayed on the simulator
  std::string vehicle_path;
  RunConfig run;  // of the first scenario on this truth: its columns, window and period are in the key
  VehicleParams vehicle;
  WindowedTrace at_period;  // the window's samples at T (+ the whole log at T for the calibration)
  std::string source;
  bool spun_out = false;
  double spun_out_at_s = 0.0;
  std::vector<std::string> consistency_warnings;  // of a log (truth/log_consistency.hpp)
};

std::string truth_key(const SweepConfig& config, const Scenario& s) {
  const SweepCase& c = config.cases[s.case_index];
  nlohmann::json key = {{"vehicle", s.run.vehicle_path},
                        {"period_s", s.run.estimators.period_s},
                        {"window", time_window_to_json(s.run.window)}};
  // A log's truth depends on how it is read: its column map and the whole "input" block as the run config
  // writes it (a key added to the block is in the key with it). A simulation reads no log: neither.
  const auto log_reading = [&] {
    key["columns"] = column_map_to_json(s.run.columns);
    key["input"] = input_limits_to_json(s.run.input);
  };
  if (s.simulation) {
    const SimulatedCase& sim = *s.simulation;
    key["simulate"] = {sim.maneuver,
                       sim.maneuver_config,
                       sim.mu_left,
                       sim.mu_right,
                       sim.speed_kmh,
                       sim.output_step_s,
                       sim.integration_step_s,
                       sim.vehicle_simulation_patch,
                       sim.vehicle,
                       sim.accelerometer_rotation_terms};
  } else if (s.replay) {
    const ReplayCase& r = *s.replay;
    // Every key of the block (its settings table), and the grid's patch.
    key["replay"] = {settings_to_json(replay_case_settings_table(), r), r.vehicle_simulation_patch};
    log_reading();
  } else {
    key["file"] = c.file;
    log_reading();
  }
  return key.dump();
}

VehicleFile load_vehicle_for(const std::string& path, const std::string& case_name) {
  try {
    return load_vehicle_file(path);
  } catch (const InputError& e) {
    throw InputError(fmt::format("case '{}': {}", case_name, e.what()));
  }
}

// "case 'dlc', seed index 3" (", grid point mu=0.5" with a grid): one run of the sweep, in messages.
std::string run_name(const SweepConfig& config, const PlannedRun& p) {
  const std::string point = grid_point_label(config, p.grid_point);
  return fmt::format("case '{}', seed index {}{}", config.cases[p.case_index].name, p.seed_index,
                     point.empty() ? "" : ", grid point " + point);
}

// "s.json: key 'cases[0].simulate.vehicle_simulation_patch' and grid point simulation.tire.mu=1.1": the
// keys of the config that patch case c's simulated vehicle at grid point g.
std::string vehicle_patch_origin(const SweepConfig& config, std::size_t c, std::size_t g) {
  std::vector<std::string> parts;
  const std::optional<SimulatedCase>& simulate = config.cases[c].simulate;
  if (simulate && !simulate->vehicle_simulation_patch.empty())
    parts.push_back(fmt::format("key 'cases[{}].simulate.vehicle_simulation_patch'", c));
  if (std::any_of(config.grid.begin(), config.grid.end(),
                  [](const GridAxis& axis) { return axis.key.starts_with("simulation."); }))
    parts.push_back(fmt::format("grid point {}", grid_point_label(config, g)));
  if (parts.empty()) return "";
  return fmt::format("{}: {}", config.source, fmt::join(parts, " and "));
}

// A replay case (docs/validation.md): the log, read through the run's columns and input limits and cut to
// the run's window, replayed by the one replay() of `simulate --replay`; the replayed trace is the truth.
void prepare_replayed_truth(Truth& t) {
  const ReplayCase& r = *t.replay;
  const std::string file_key = fmt::format("key 'cases[{}].replay.file'", t.case_index);
  ReplayRequest request;
  request.log = log_file_spec(r.file, t.run);
  request.window = t.run.window;
  request.window_what = "key 'window'";  // after "case 'name'"
  request.vehicle = r.vehicle.empty() ? t.vehicle_path : r.vehicle;
  request.vehicle_simulation_patch = r.vehicle_simulation_patch;
  request.surface = {r.mu, r.mu};
  request.output_step_s = r.output_step_s;
  request.integration_step_s = r.integration_step_s;
  request.accelerometer_rotation_terms = r.accelerometer_rotation_terms;
  const SimulationNames names{fmt::format("case '{}'", t.case_name), "replay.integration_step_s",
                              "replay.output_step_s", file_key, t.patch_origin};
  ReplayedTruth replayed = replay(request, names);
  check_not_diverged(replayed.simulated, names);  // never skipped, as for a simulated case
  const ReplayOutcome outcome = replay_outcome(replayed);
  t.spun_out = outcome.status == "spun_out";
  t.spun_out_at_s = outcome.at_s;  // in the log's clock, as `simulate --replay` reports it
  if (t.spun_out && !r.skip_if_spun_out) {
    throw InputError(
        fmt::format("case '{}': {}: {}: the replay spun out at {:.3f} s on {}, mu {} (not scored; "
                    "replay.skip_if_spun_out true reports it in the tables instead)",
                    t.case_name, file_key, r.file, outcome.at_s, request.vehicle, r.mu));
  }
  const Trace& m = replayed.measured;
  t.source = fmt::format(
      "replayed: {} from {:.3f} s to {:.3f} s on {}, mu {}{}", r.file, m.time_s.front(), m.time_s.back(),
      request.vehicle, r.mu,
      r.vehicle_simulation_patch.empty() ? "" : ", vehicle patch " + r.vehicle_simulation_patch.dump());
  // The replayed trace spans the window already (in the log's clock): it is run whole.
  RunConfig whole = t.run;
  whole.window = {};
  t.at_period = truth_at_period(replayed.simulated.result.trace, whole,
                                fmt::format("case '{}': key 'window'", t.case_name))
                    .at_period;
}

void prepare_truth(Truth& t) {
  t.vehicle = load_vehicle_for(t.vehicle_path, t.case_name).params;
  if (t.simulation) {
    const SimulatedCase& s = *t.simulation;
    // The simulator may drive another vehicle than the one the estimators are told (model mismatch).
    const SimulationNames names{fmt::format("case '{}'", t.case_name), "simulate.integration_step_s",
                                "simulate.output_step_s", "", t.patch_origin};
    SimulatedTruth simulated = simulate(s, t.vehicle_path, names);
    const sim::SimSummary& summary = simulated.result.summary;
    t.spun_out = summary.spun_out;
    t.spun_out_at_s = summary.simulated_s;
    check_not_diverged(simulated, names);  // never skipped: not a spin-out but a step too long for it
    if (summary.spun_out && !s.skip_if_spun_out) {
      throw InputError(fmt::format(
          "case '{}': the vehicle spun out after {:.2f} s ({} at {} km/h, mu {} / {})", t.case_name,
          summary.simulated_s, simulated.maneuver.name, s.speed_kmh, s.mu_left, s.mu_right));
    }
    t.source = fmt::format(
        "simulated: {} at {} km/h, mu left {} / right {}{}{}", simulated.maneuver.name, s.speed_kmh,
        s.mu_left, s.mu_right, s.vehicle.empty() ? "" : ", truth vehicle " + s.vehicle,
        s.vehicle_simulation_patch.empty() ? "" : ", vehicle patch " + s.vehicle_simulation_patch.dump());
    simulated.result.trace.source = fmt::format("case '{}' ({})", t.case_name, t.source);
    const std::string what = fmt::format("case '{}': key 'window'", t.case_name);
    t.at_period = truth_at_period(simulated.result.trace, t.run, what).at_period;
  } else if (t.replay) {
    prepare_replayed_truth(t);
  } else {
    t.source = t.file;
    TruthAtPeriod truth;
    try {
      truth = read_truth(log_file_spec(t.file, t.run), t.run, t.vehicle,
                         fmt::format("case '{}': key 'window'", t.case_name));
    } catch (const InputError& e) {
      if (t.run.input.consistency != InputLimits::Consistency::kStrict) throw;
      throw InputError(fmt::format("case '{}': {}", t.case_name, e.what()));
    }
    t.at_period = std::move(truth.at_period);
    t.consistency_warnings = std::move(truth.consistency_warnings);
    // A sweep scores every run: a log without a reference belongs to `sideslip run` (estimate-only).
    if (!t.at_period.trace.has_reference()) {
      throw InputError(fmt::format(
          "case '{}': {}: no reference sideslip (the column map disables beta and vy); a sweep scores its "
          "runs against one, run estimate-only logs with sideslip run",
          t.case_name, t.file));
    }
  }
}

// The truth scenario `s` is run on, to be prepared (prepare_truth).
Truth truth_of(const SweepConfig& config, const Scenario& s) {
  Truth t;
  t.case_name = config.cases[s.case_index].name;
  t.case_index = s.case_index;
  t.file = config.cases[s.case_index].file;
  t.simulation = s.simulation;
  t.replay = s.replay;
  t.patch_origin = vehicle_patch_origin(config, s.case_index, s.grid_point);
  t.vehicle_path = s.run.vehicle_path;
  t.run = s.run;
  return t;
}

// The scenario of case c at grid point g, without its truth.
Scenario scenario_of(const SweepConfig& config, std::size_t case_index, std::size_t point) {
  Scenario s;
  s.index = case_index * grid_point_count(config) + point;
  s.case_index = case_index;
  s.grid_point = point;
  s.run = scenario_run_config(config, case_index, point);
  s.simulation = scenario_simulation(config, case_index, point);
  s.replay = scenario_replay(config, case_index, point);
  return s;
}

ScenarioSummary summarise(const Scenario& s, const Truth& t) {
  const Trace& tr = t.at_period.trace;
  const RunConfig& run = s.run;
  ScenarioSummary out;
  out.scenario = s.index;
  out.source = t.source;
  out.spun_out = t.spun_out;
  out.spun_out_at_s = t.spun_out ? t.spun_out_at_s : 0.0;
  out.speed_source = std::string(to_string(resolve_speed_source(tr, run.sensors)));
  out.steps = tr.size();
  out.duration_s = tr.size() > 0 ? tr.time_s.back() - tr.time_s.front() : 0.0;
  const single_track::SingleTrackModel model(t.vehicle);
  const std::vector<Measurement> m = make_measurements(tr, run.sensors, t.vehicle, run.seed, 0);
  double speed_error_sum = 0.0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const double vx = tr.vx_mps[k], vy = tr.vy_mps[k], r = tr.yaw_rate_rad_s[k];
    out.peak_abs_beta_deg = std::max(out.peak_abs_beta_deg, std::abs(units::rad_to_deg(tr.beta_rad[k])));
    out.peak_abs_ay_mps2 = std::max(out.peak_abs_ay_mps2, std::abs(tr.ay_mps2[k]));
    out.peak_abs_yaw_rate_deg_s = std::max(out.peak_abs_yaw_rate_deg_s, std::abs(units::rad_to_deg(r)));
    if (vx > 1.0) {
      const single_track::AxleSlipAngles slip = model.slip_angles_rad(vx, vy, r, tr.steer_rad[k]);
      out.peak_abs_slip_front_deg =
          std::max(out.peak_abs_slip_front_deg, std::abs(units::rad_to_deg(slip.front_rad)));
      out.peak_abs_slip_rear_deg =
          std::max(out.peak_abs_slip_rear_deg, std::abs(units::rad_to_deg(slip.rear_rad)));
    }
    const double speed_error = m[k].speed_mps - vx;
    speed_error_sum += speed_error;
    out.speed_error_max_abs_mps = std::max(out.speed_error_max_abs_mps, std::abs(speed_error));
    if (std::abs(r) < run.estimators.yaw_rate_threshold_rad_s) ++out.low_yaw_steps;
  }
  if (tr.size() > 0) out.speed_error_mean_mps = speed_error_sum / static_cast<double>(tr.size());
  return out;
}

}  // namespace

namespace {

std::size_t saturating_multiply(std::size_t a, std::size_t b) {
  std::size_t product = 0;
  return __builtin_mul_overflow(a, b, &product) ? SIZE_MAX : product;
}

std::size_t saturating_add(std::size_t a, std::size_t b) { return a > SIZE_MAX - b ? SIZE_MAX : a + b; }

}  // namespace

SweepWorkEstimate estimate_sweep_work(const SweepConfig& config) {
  SweepWorkEstimate e;
  e.grid_points = 1;
  for (const GridAxis& a : config.grid) e.grid_points = saturating_multiply(e.grid_points, a.values.size());
  // Per run and estimator: the Metrics record and its text in results.json, results.csv and tables.md
  // (measured on configs/sweeps/noise.json: 945 bytes; 2 kB taken, the text is formatted once more in
  // memory before it is written). Per scenario: its truth at T, bounded by
  // the simulator's longest run (200 s) at the output step, 22 columns of 8 bytes, twice (file and T).
  const std::size_t estimators = std::max<std::size_t>(1, config.run.estimator_ids.size());
  const std::size_t per_run = sizeof(RunRecord) + sizeof(PlannedRun) + estimators * (sizeof(Metrics) + 2048);
  for (std::size_t c = 0; c < config.cases.size(); ++c) {
    const std::size_t runs = saturating_multiply(e.grid_points, case_seed_count(config, c));
    e.runs = saturating_add(e.runs, runs);
    e.memory_bytes = saturating_add(e.memory_bytes, saturating_multiply(runs, per_run));
    std::size_t truth_bytes = 20000 * 22 * 8 * 2;  // a 200 s log at 100 Hz (a file case, typical)
    if (const auto& sim = config.cases[c].simulate)
      truth_bytes = static_cast<std::size_t>(200.0 / sim->output_step_s) * 22 * 8 * 2;
    e.memory_bytes = saturating_add(e.memory_bytes, saturating_multiply(e.grid_points, truth_bytes));
  }
  return e;
}

void check_sweep_work(const SweepConfig& config) {
  const SweepWorkEstimate e = estimate_sweep_work(config);
  const auto figure = [](std::size_t n) {
    return n == SIZE_MAX ? std::string("more than 2^64") : fmt::format("{}", n);
  };
  if (e.runs > kMaxSweepRuns)
    throw InputError(
        fmt::format("{}: {} runs ({} cases x {} grid points x seeds) is more than the limit of {} "
                    "runs a sweep may plan; split it (--shard does not lower the plan)",
                    config.name, figure(e.runs), config.cases.size(), figure(e.grid_points), kMaxSweepRuns));
  if (e.memory_bytes > kMaxSweepMemoryBytes)
    throw InputError(fmt::format(
        "{}: the sweep would need about {:.1f} GiB of memory, more than the limit of "
        "{} GiB",
        config.name, static_cast<double>(e.memory_bytes) / double(1u << 30), kMaxSweepMemoryBytes >> 30));
}

std::vector<PlannedRun> plan_runs(const SweepConfig& config) {
  std::vector<PlannedRun> runs;
  const std::size_t points = grid_point_count(config);
  for (std::size_t c = 0; c < config.cases.size(); ++c) {
    const std::size_t seeds = case_seed_count(config, c);
    for (std::size_t g = 0; g < points; ++g)
      for (std::size_t s = 0; s < seeds; ++s) runs.push_back({c, g, s});
  }
  return runs;
}

Trace scenario_truth(const SweepConfig& config, std::size_t case_index, std::size_t point) {
  Truth t = truth_of(config, scenario_of(config, case_index, point));
  prepare_truth(t);
  return std::move(t.at_period.trace);
}

SweepResults run_sweep(const SweepConfig& config, const SweepOptions& options) {
  if (options.shard.count < 1 || options.shard.index < 1 || options.shard.index > options.shard.count)
    throw InputError(fmt::format("--shard {}/{}: expected K/N with 1 <= K <= N", options.shard.index,
                                 options.shard.count));
  check_sweep_work(config);  // before the plan is allocated
  const std::vector<PlannedRun> plan = plan_runs(config);
  const std::size_t points = grid_point_count(config);

  SweepResults results;
  results.config = sweep_config_to_json(config);
  results.total_runs = plan.size();
  results.shard = options.shard;
  std::vector<std::size_t> mine;  // run indices of this shard
  for (std::size_t i = options.shard.index - 1; i < plan.size(); i += options.shard.count) mine.push_back(i);

  // Scenarios this shard needs, and their unique truths.
  std::map<std::size_t, Scenario> scenarios;
  std::vector<Truth> truths;
  std::map<std::string, std::size_t> truth_index;
  for (std::size_t i : mine) {
    const std::size_t index = plan[i].case_index * points + plan[i].grid_point;
    if (scenarios.contains(index)) continue;
    Scenario s = scenario_of(config, plan[i].case_index, plan[i].grid_point);
    // Settings plausible in form but not in size (a latency of 40 s): once per distinct warning.
    for (std::string& line :
         consistency_warnings(sensor_settings_findings(s.run.sensors), s.run.input.consistency,
                              fmt::format("case '{}'", config.cases[s.case_index].name)))
      if (std::find(results.warnings.begin(), results.warnings.end(), line) == results.warnings.end())
        results.warnings.push_back(std::move(line));
    const std::string key = truth_key(config, s);
    auto [it, inserted] = truth_index.emplace(key, truths.size());
    if (inserted) truths.push_back(truth_of(config, s));
    s.truth = it->second;
    scenarios.emplace(index, std::move(s));
  }
  // One task tree: the truths are the roots, and each truth's scenario summaries and runs depend on it.
  // Simulated (and replayed) truths cost 10-30x a file read: they start first, so that the short reads and
  // the runs of finished truths fill the pool while they run (longest first), instead of one simulation alone
  // at the end.
  std::vector<const Scenario*> scenario_list;
  for (const auto& [index, s] : scenarios) scenario_list.push_back(&s);
  TaskTree tree;
  tree.root_order.resize(truths.size());
  std::iota(tree.root_order.begin(), tree.root_order.end(), std::size_t{0});
  std::stable_partition(tree.root_order.begin(), tree.root_order.end(),
                        [&](std::size_t i) { return truths[i].simulation || truths[i].replay; });
  tree.dependents.resize(truths.size());
  for (std::size_t k = 0; k < scenario_list.size(); ++k)
    tree.dependents[scenario_list[k]->truth].push_back(k);
  for (std::size_t slot = 0; slot < mine.size(); ++slot) {
    const PlannedRun& p = plan[mine[slot]];
    const Scenario& s = scenarios.at(p.case_index * points + p.grid_point);
    tree.dependents[s.truth].push_back(scenario_list.size() + slot);
  }
  tree.dependent_count = scenario_list.size() + mine.size();

  results.scenarios.resize(scenario_list.size());
  results.runs.resize(mine.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  const auto run_one = [&](std::size_t slot) {
    const std::size_t i = mine[slot];
    const PlannedRun& p = plan[i];
    const Scenario& s = scenarios.at(p.case_index * points + p.grid_point);
    const Truth& t = truths[s.truth];
    RunRecord& record = results.runs[slot];
    record.run = i;
    record.scenario = s.index;
    record.case_index = p.case_index;
    record.grid_point = p.grid_point;
    record.seed_index = p.seed_index;
    // The one pipeline of `sideslip run` (eval/run_pipeline.hpp); a spun-out truth is not scored. An
    // error of one run (an external estimator's answer, a refused result) names the run: the case and
    // the seed index (and the grid point), which the estimator's own message cannot know.
    CalibrationResult calibration;
    try {
      if (t.spun_out) {
        calibration = measure(t.at_period, t.vehicle, s.run, p.seed_index, t.source).calibration;
      } else {
        EstimatorSet estimators(s.run, t.vehicle);
        RunOutcome outcome = run_pipeline(t.at_period, t.vehicle, s.run, estimators, p.seed_index, t.source);
        calibration = outcome.calibration;
        // No scored step (settling time ≥ the maneuver): not scored rather than zeros (docs/hardening.md).
        const bool scored =
            !outcome.result.metrics.empty() && outcome.result.metrics.front().counts.steps > 0;
        // Every step invalid for every estimator (faults, or the speed below the minimum): errors of the
        // held initial state, never scored as if they were estimates (as `sideslip run` refuses it).
        const auto& ms = outcome.result.metrics;
        if (scored && std::all_of(ms.begin(), ms.end(),
                                  [](const Metrics& m) { return m.counts.every_step_invalid(); })) {
          throw InputError(fmt::format(
              "no valid step to score: every scored step of every estimator was a fault ({} of {}) or below "
              "the estimator's minimum speed ({} of {}, estimators.min_speed_mps)",
              ms.front().counts.fault_steps, ms.front().counts.steps, ms.front().counts.low_speed_steps,
              ms.front().counts.steps));
        }
        if (scored) record.metrics = std::move(outcome.result.metrics);
      }
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", run_name(config, p), e.what()));
    }
    if (calibration.applied)
      record.calibration = calibration_result_to_json(calibration, s.run.calibration.mode);
    if (options.progress) {
      std::lock_guard lock(progress_mutex);
      options.progress(++done, mine.size());
    }
  };
  run_task_tree(
      tree, options.jobs, [&](std::size_t truth) { prepare_truth(truths[truth]); },
      [&](std::size_t d) {
        if (d < scenario_list.size()) {
          const Scenario& s = *scenario_list[d];
          results.scenarios[d] = summarise(s, truths[s.truth]);
        } else {
          run_one(d - scenario_list.size());
        }
      });
  for (Truth& t : truths)
    for (std::string& line : t.consistency_warnings) results.warnings.push_back(std::move(line));
  return results;
}

}  // namespace sideslip
