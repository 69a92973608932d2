// `sideslip identify FILE -o OUT.json`: fits the axle cornering stiffnesses to a log with a reference
// (eval/stiffness_identification.hpp) and writes the vehicle file with them (docs/cli.md#sideslip-identify,
// docs/identification.md). Everything is checked and fitted before the one atomic write.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "console.hpp"
#include "member_flag.hpp"
#include "sideslip/config/run_config_json.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/eval/stiffness_identification.hpp"
#include "sideslip/formats/atomic_file.hpp"
#include "sideslip/formats/data_files.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "sideslip/reports/identification_report.hpp"
#include "sideslip/truth/truth_source.hpp"
#include "used_files.hpp"
#include "window_source.hpp"

namespace sideslip::cli {
namespace {

struct IdentifyOptions {
  std::string file;
  std::optional<std::string> vehicle;
  std::optional<std::string> config;
  std::string out;
  std::string format = "table";
  std::optional<double> from_s, to_s;
  StiffnessIdentificationSettings settings;
};

// "the window 1.000 s to 1.480 s (--from/--to)" when a bound was set, else "" (the whole log).
std::string window_description(const TimeWindow& window, const Trace& cut, const std::string& bounds_source) {
  if (!window.start_s && !window.end_s) return "";
  return fmt::format("the window {:.3f} s to {:.3f} s ({})", cut.time_s.front(), cut.time_s.back(),
                     bounds_source);
}

// The fit on the window's samples. A window is what limits the samples, so its errors name it: a
// window shorter than --min-samples is refused as such (it was "8 samples in the linear range"), and
// a fit's error inside a window says which.
StiffnessIdentification identify_in_window(const Trace& cut, double step_s, const VehicleParams& vehicle,
                                           const StiffnessIdentificationSettings& settings,
                                           const std::string& window, const LogTruth& log) {
  if (window.empty()) return identify_cornering_stiffnesses(cut, step_s, vehicle, settings);
  if (cut.size() < settings.min_samples) {
    throw InputError(
        fmt::format("{}: identify: {} holds {} samples at {:.6g} s, fewer than the {} a fit needs "
                    "(--min-samples), whatever "
                    "their range: widen the window (the log runs from {:.3f} s to {:.3f} s)",
                    cut.source, window, cut.size(), step_s, settings.min_samples, log.trace.time_s.front(),
                    log.trace.time_s.back()));
  }
  try {
    return identify_cornering_stiffnesses(cut, step_s, vehicle, settings);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{} (in {})", e.what(), window));
  }
}

void identify(const IdentifyOptions& o) {
  RunConfig config;
  if (o.config) config = load_run_config(*o.config);
  if (o.vehicle) config.vehicle_path = *o.vehicle;
  // The reference is what the slip angles come from: refuse before reading the log.
  if (config.columns[Signal::kVy].column.empty() && config.columns[Signal::kBeta].column.empty()) {
    throw InputError(fmt::format(
        "{}: keys 'columns.vy.column', 'columns.beta.column': both disabled, identify needs a reference "
        "sideslip (vy or beta) in the log",
        o.config.value_or("config")));
  }
  const bool default_vehicle = !o.vehicle && config.vehicle_path == RunConfig{}.vehicle_path;
  const std::optional<std::string> config_file =
      o.config ? std::optional<std::string>(locate_input_file(*o.config)) : std::nullopt;
  const std::string vehicle_path =
      require_input_file(config.vehicle_path, "vehicle file",
                         vehicle_note(o.vehicle.has_value(), config.vehicle_path, config_file));
  // Every file the command reads: the vehicle file it writes may never be one of them.
  std::vector<std::string> inputs = {locate_input_file(o.file), vehicle_path};
  if (config_file) inputs.push_back(*config_file);
  check_output_targets(std::vector<std::string>{o.out}, inputs);
  print_log(used_files_line("identify", vehicle_path, default_vehicle, config_file));
  const nlohmann::json vehicle_json = parse_json_file(vehicle_path);
  const VehicleParams vehicle = vehicle_from_json(vehicle_json, vehicle_path).params;

  // The run config's window (key 'window'), --from/--to replacing its bounds as in `sideslip run`; the
  // derivative and the peak |ay| see only the samples inside.
  TimeWindow window = config.window;
  if (o.from_s) window.start_s = *o.from_s;
  if (o.to_s) window.end_s = *o.to_s;
  // The run config's input limits (input.max_log_mib, input.time_gaps) hold here as in `sideslip run`.
  const LogTruth log = read_log(log_file_spec(o.file, config), vehicle);
  for (const TimeGap& gap : log.accepted_gaps) print_log(accepted_gap_warning(o.file, gap));
  for (const std::string& line : log.consistency_warnings) print_log(line);
  const std::string bounds_source = window_source(window, o.from_s.has_value(), o.to_s.has_value());
  const UniformTruth truth = uniform_truth(log.trace, window, bounds_source);
  const Trace& uniform = truth.trace;
  const double step_s = truth.step_s;
  const StiffnessIdentification id = identify_in_window(
      uniform, step_s, vehicle, o.settings, window_description(window, uniform, bounds_source), log);

  // Whole N/rad: the interval is wider by orders of magnitude, and the file stays readable.
  const nlohmann::json fitted = with_cornering_stiffnesses(
      vehicle_json, std::round(id.front.stiffness_n_per_rad), std::round(id.rear.stiffness_n_per_rad));
  vehicle_from_json(fitted, o.out);  // what is written reads back as a valid vehicle file
  const IdentificationContext context{
      o.file, o.out, uniform.time_s.front(), uniform.time_s.back(), step_s, vehicle, o.settings};
  const std::string report =
      o.format == "json" ? format_identification_json(context, id) : format_identification_table(context, id);
  write_file_atomically(o.out, fitted.dump(2) + "\n", inputs);
  if (o.format == "json") {
    fmt::print("{}", report);
  } else {
    print_log(report);
  }
}

}  // namespace

void add_identify_command(CLI::App& app) {
  auto options = std::make_shared<IdentifyOptions>();
  StiffnessIdentificationSettings& s = options->settings;
  CLI::App* cmd = app.add_subcommand(
      "identify", "Fit the axle cornering stiffnesses to a log with a reference and write the vehicle file");
  cmd->add_option("file", options->file,
                  "Log with a reference sideslip (maneuver CSV, or any log via a column map); - reads "
                  "standard input")
      ->required();
  cmd->add_option("--config", options->config, "Run config JSON (its column map and vehicle are used)");
  cmd->add_option("--vehicle", options->vehicle, "Vehicle JSON to start from (default: the config's)");
  cmd->add_option("-o,--output", options->out,
                  "Vehicle JSON to write, with the fitted stiffnesses (missing directories are created)")
      ->required();
  cmd->add_option("--format", options->format, "Report: table (stderr, default) or json (stdout)")
      ->check(one_of("--format", {"table", "json"}));
  cmd->add_option("--from", options->from_s,
                  "Start of the time window used, in the log's time (s); replaces window.start_s");
  cmd->add_option("--to", options->to_s,
                  "End of the time window used, in the log's time (s); replaces window.end_s");
  cmd->add_option("--linear-ay-fraction", s.linear_ay_fraction,
                  "Linear range: |ay| below this fraction of the peak |ay| (default 0.4)")
      ->check(CLI::Range(1e-6, 1.0));
  cmd->add_option("--min-speed-mps", s.min_speed_mps, "Samples below this speed are left out (default 5)")
      ->check(CLI::Range(0.1, 1000.0));
  cmd->add_option("--min-samples", s.min_samples, "Fewest linear-range samples accepted (default 100)")
      ->check(CLI::Range(std::size_t{2}, std::size_t{1} << 40));
  cmd->add_option("--min-r-squared", s.min_r_squared, "Lowest R² of a fit accepted (default 0.5)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--derivative-half-window-s", s.derivative_half_window_s,
                  "Half width of the Savitzky-Golay window of the yaw acceleration (default 0.03 s)")
      ->check(CLI::Range(1e-6, 10.0));
  cmd->callback([options] { identify(*options); });
}

}  // namespace sideslip::cli
