// `sideslip run FILE.csv`: one maneuver file through the run pipeline (eval/run_pipeline.hpp), then the
// error table (docs/cli.md#sideslip-run).
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "console.hpp"
#include "estimator_input_files.hpp"
#include "member_flag.hpp"
#include "sideslip/config/run_config_json.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/estimators/estimator_factory.hpp"
#include "sideslip/eval/run_pipeline.hpp"
#include "sideslip/formats/atomic_file.hpp"
#include "sideslip/formats/data_files.hpp"
#include "sideslip/formats/text_file.hpp"
#include "sideslip/reports/run_report.hpp"
#include "sideslip/sensors/sensor_model.hpp"
#include "sideslip/truth/log_consistency.hpp"
#include "sideslip/truth/truth_source.hpp"
#include "sideslip/units.hpp"
#include "used_files.hpp"
#include "whole_number_flag.hpp"
#include "window_source.hpp"

namespace sideslip::cli {
namespace {

struct RunOptions {
  std::string file;
  std::optional<std::string> vehicle;
  std::optional<std::string> config;
  std::optional<std::string> noise;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> estimators;  // comma-separated ids, overrides estimators.ids
  std::string format = "table";
  std::optional<std::string> trace;
  std::optional<double> from_s, to_s;  // --from, --to: the time window (replace window.start_s / end_s)
  bool print_config = false;
};

// "aoki,fw,fusion" → {"aoki", "fw", "fusion"}: non-empty, no duplicates, known ids only (built-in or
// configured in estimators.external / estimators.recorded).
std::vector<std::string> estimator_ids_from_list(const std::string& list, const std::string& what,
                                                 const EstimatorSettings& settings) {
  const std::vector<std::string> known = known_estimator_ids(settings);
  std::vector<std::string> ids;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = list.find(',', begin);
    const std::string id = list.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    if (id.empty()) throw InputError(fmt::format("{}: empty estimator id in '{}'", what, list));
    if (std::find(known.begin(), known.end(), id) == known.end())
      throw InputError(fmt::format("{}: {}", what, unknown_estimator_id_message(id, settings)));
    if (std::find(ids.begin(), ids.end(), id) != ids.end())
      throw InputError(fmt::format("{}: duplicate estimator id '{}'", what, id));
    ids.push_back(id);
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return ids;
}

// CLI11 reads an unsigned value with strtoull, which clamps 2^64 and beyond to 2^64 - 1 silently: the
// text is checked to be an integer that fits 64 bits before it is converted.
CLI::Validator seed_fits_64_bits() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (ec == std::errc::result_out_of_range)
          return fmt::format("{} is beyond 2^64 - 1 = {}", text, UINT64_MAX);
        // Anything but an out-of-range integer is left to whole_number_at_least (its plain wording).
        (void)ptr;
        return {};
      },
      "", "64-bit seed");
}

// Built-in defaults < config file < command-line flags.
RunConfig effective_config(const RunOptions& o) {
  RunConfig config;
  if (o.config) config = load_run_config(*o.config);
  if (o.vehicle) config.vehicle_path = *o.vehicle;
  if (o.noise) config.sensors = sensor_preset(*o.noise, "--noise");
  if (o.seed) config.seed = *o.seed;
  if (o.estimators)
    config.estimator_ids = estimator_ids_from_list(*o.estimators, "--estimators", config.estimators);
  if (o.from_s) config.window.start_s = *o.from_s;
  if (o.to_s) config.window.end_s = *o.to_s;
  if (config.window.start_s && config.window.end_s && !(*config.window.end_s > *config.window.start_s))
    throw InputError(fmt::format("--from/--to: the window end {} s is not after its start {} s",
                                 *config.window.end_s, *config.window.start_s));
  return config;
}

// The estimators, built from the run's settings. A setting the reader took alone but an estimator refuses
// in combination (min_friction above initial_friction, a period too long for a pole) is named by its key;
// the config file, where it is fixed, is named too.
EstimatorSet build_estimators(const RunConfig& config, const VehicleParams& vehicle,
                              const std::optional<std::string>& config_file) {
  try {
    return EstimatorSet(config, vehicle);
  } catch (const InputError& e) {
    const std::string_view what = e.what();
    if (!config_file || !what.starts_with("key 'estimators.")) throw;
    throw InputError(fmt::format("{}: {}", *config_file, what));
  }
}

void run(const RunOptions& o) {
  const RunConfig config = effective_config(o);
  const nlohmann::json config_json = run_config_to_json(config);
  if (o.print_config) {
    print_result(fmt::format("{}\n", config_json.dump(2)));
    return;
  }
  if (o.file.empty()) throw InputError("run: a maneuver file is required (sideslip run FILE.csv)");
  // A relative name not in the current directory may be one of the installed data (data_files.hpp).
  const std::string file = locate_input_file(o.file);
  const bool default_vehicle = !o.vehicle && config.vehicle_path == RunConfig{}.vehicle_path;
  const std::optional<std::string> config_file =
      o.config ? std::optional<std::string>(locate_input_file(*o.config)) : std::nullopt;
  const std::string vehicle_file = require_input_file(config.vehicle_path, "vehicle file",
                                                      vehicle_note(o.vehicle.has_value(), config.vehicle_path, config_file));
  // Every file the command reads: the trace may never be one of them (formats/atomic_file.hpp).
  std::vector<std::string> inputs = {file, vehicle_file};
  if (config_file) inputs.push_back(*config_file);
  for (const std::string& f : estimator_input_files(config.estimators)) inputs.push_back(f);
  std::vector<std::string> outputs;
  if (o.trace) outputs.push_back(*o.trace);
  check_output_targets(outputs, inputs);
  print_log(used_files_line("sideslip", vehicle_file, default_vehicle, config_file));
  const VehicleParams vehicle = load_vehicle_file(vehicle_file).params;
  // Settings plausible in form but not in size (a latency of 40 s where 40 ms was meant).
  const std::vector<std::string> settings_warnings = consistency_warnings(
      sensor_settings_findings(config.sensors), config.input.consistency, o.config.value_or("run config"));

  // Build the estimators first: an unknown id or bad setting is reported before any file is read.
  EstimatorSet estimators = build_estimators(config, vehicle, config_file);
  const TruthAtPeriod truth =
      read_truth(log_file_spec(file, config), config, vehicle,
                 window_source(config.window, o.from_s.has_value(), o.to_s.has_value()));
  const Trace& truth_at_T = truth.at_period.trace;
  // A step is scored when t − t0 ≥ the settling time (eval/runner.cpp): none would be scored, and every
  // metric would read 0.000, when the maneuver is not longer than that.
  const double scored_span_s = truth_at_T.time_s.back() - truth_at_T.time_s.front();
  if (scored_span_s < config.metrics.settling_time_s) {
    throw InputError(fmt::format(
        "{}key 'metrics.settling_time_s': {} s leaves no scored step: the maneuver {} lasts {} s at T",
        o.config ? *o.config + ": " : std::string(), config.metrics.settling_time_s, file, scored_span_s));
  }
  for (const TimeGap& gap : truth.accepted_gaps) print_log(accepted_gap_warning(file, gap));
  for (const std::string& line : settings_warnings) print_log(line);
  for (const std::string& line : truth.consistency_warnings) print_log(line);
  print_log(fmt::format("sideslip: {}: {} rows{}, {} steps at T = {} s ({}), speed source {}, seed {}\n",
                        is_standard_input(file) ? kStandardInputName : file, truth.file_rows, window_note(truth.at_period, config.window), truth_at_T.size(),
                        config.estimators.period_s,
                        truth.at_period.method == ResampleMethod::kDecimation ? "decimated" : "interpolated",
                        to_string(resolve_speed_source(truth_at_T, config.sensors)), config.seed));

  std::optional<TraceRecorder> recorder;
  if (o.trace) recorder.emplace(truth_at_T, estimators.all());
  const RunOutcome outcome = run_pipeline(truth.at_period, vehicle, config, estimators, /*seed_index=*/0,
                                          file, recorder ? &*recorder : nullptr);
  const CalibrationResult& calibration = outcome.calibration;
  const RunResult& result = outcome.result;
  if (calibration.applied) {
    const SensorOffsets& off = calibration.offsets;
    print_log(fmt::format(
        "sideslip: calibration ({}): window {:.3f} s to {:.3f} s ({} samples), offsets yaw rate {:.4f} "
        "deg/s, ax {:.4f} m/s2, ay {:.4f} m/s2, steer {:.4f} deg (removed)\n",
        to_string(config.calibration.mode), calibration.start_s, calibration.end_s, calibration.samples,
        units::rad_to_deg(off.yaw_rate_rad_s), off.ax_mps2, off.ay_mps2, units::rad_to_deg(off.steer_rad)));
  }
  // Errors of a run whose every step was invalid would read as if the estimates were exact (0.000).
  const auto invalid = [](const Metrics& m) { return m.counts.every_step_invalid(); };
  if (!result.metrics.empty() && std::all_of(result.metrics.begin(), result.metrics.end(), invalid)) {
    const StepCounts& c = result.metrics.front().counts;
    throw InputError(fmt::format(
        "{}: no valid step to score: every scored step of every estimator was a fault ({} of {}) or below "
        "the "
        "estimator's minimum speed ({} of {}, estimators.min_speed_mps); the errors would measure the held "
        "initial state",
        file, c.fault_steps, c.steps, c.low_speed_steps, c.steps));
  }
  for (const Metrics& m : result.metrics) {
    if (invalid(m))
      print_log(
          fmt::format("sideslip: warning: {}: {}: every scored step was a fault or below its minimum speed: "
                      "its errors measure the held initial state, not an estimate\n",
                      file, m.estimator));
  }
  if (recorder) write_file_atomically(*o.trace, recorder->to_csv(config_json), inputs);

  if (o.format == "json") {
    std::string json = format_results_json(file, config_json, vehicle_to_json(vehicle), result.metrics);
    if (calibration.applied) {
      // The chosen window and the offsets, beside the results (key "calibration", sorted as the rest).
      nlohmann::json j = nlohmann::json::parse(json);
      j["calibration"] = calibration_result_to_json(calibration, config.calibration.mode);
      json = j.dump() + "\n";
    }
    print_result(json);
  } else if (o.format == "csv") {
    print_result(format_results_csv(result.metrics));
  } else {
    print_result(format_results_table(result.metrics));
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run every estimator on one maneuver file and print the errors");
  cmd->add_option("file", options->file,
                  "Maneuver file: CarSim-style CSV or VBOX .vbo (recognised by content); any log via a "
                  "column map; - reads standard input");
  cmd->add_option("--vehicle", options->vehicle, "Vehicle JSON (default configs/vehicles/big_suv.json)");
  cmd->add_option("--config", options->config, "Run config JSON (see --print-config)");
  cmd->add_option("--noise", options->noise,
                  "Sensor preset: paper (section 4 noise) or none (signals as they are)")
      ->check(one_of("--noise", {"paper", "none"}));
  // The check runs on the text: CLI11 would otherwise wrap "-1" to 2^64 − 1 (the config rejects it too).
  cmd->add_option("--seed", options->seed, "Base seed of the noise streams (default 1)")
      ->check(seed_fits_64_bits())
      ->check(whole_number_at_least("--seed", 0));
  cmd->add_option("--estimators", options->estimators,
                  "Comma-separated estimator ids to run, in output order (aoki,fw,ekf,fusion); "
                  "overrides estimators.ids");
  cmd->add_option("--format", options->format, "Output: table (default), json or csv")
      ->check(one_of("--format", {"table", "json", "csv"}));
  cmd->add_option("--trace", options->trace,
                  "Write the per-sample trace CSV here (missing directories are created)");
  cmd->add_option("--from", options->from_s,
                  "Start of the time window, in the file's time (s); replaces window.start_s");
  cmd->add_option("--to", options->to_s,
                  "End of the time window, in the file's time (s); replaces window.end_s");
  cmd->add_flag("--print-config", options->print_config, "Print the effective config as JSON and exit");
  cmd->callback([options] { run(*options); });
}

}  // namespace sideslip::cli
