// sideslip simulate: runs one maneuver on the reference simulator and writes a CarSim-style CSV
// (docs/formats.md#maneuver-csv, docs/cli.md#sideslip-simulate). A one-line summary goes to stderr.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "console.hpp"
#include "member_flag.hpp"
#include "used_files.hpp"
#include "sideslip/config/run_config_json.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/eval/replay_validation.hpp"
#include "sideslip/eval/run_config.hpp"
#include "sideslip/formats/atomic_file.hpp"
#include "sideslip/formats/closest_names.hpp"
#include "sideslip/formats/data_files.hpp"
#include "sideslip/formats/maneuver_csv_writer.hpp"
#include "sideslip/reports/replay_report.hpp"
#include "sideslip/sim/maneuver.hpp"
#include "sideslip/sim/shipped_maneuvers.hpp"
#include "sideslip/sim/simulation_bounds.hpp"
#include "sideslip/sim/simulation_table.hpp"
#include "sideslip/sim/simulator.hpp"
#include "sideslip/sim/surface.hpp"
#include "sideslip/truth/truth_source.hpp"
#include "sideslip/units.hpp"
#include "usage_error.hpp"

namespace sideslip::cli {
namespace {

struct SimulateArgs {
  std::string maneuver;
  std::string mu = "high";
  double mu_left = 0.0, mu_right = 0.0;
  bool mu_left_given = false, mu_right_given = false;
  double speed_kmh = 0.0;
  std::string vehicle = RunConfig{}.vehicle_path;
  std::string maneuver_config;
  double output_step_s = 0.01;
  double integration_step_s = 0.001;
  double stiffness_friction_exponent = 0.0;
  bool stiffness_friction_exponent_given = false;
  bool accelerometer_rotation_terms = false;
  std::string output;
  // --replay LOG (docs/validation.md): the log drives the simulator; no maneuver, no speed.
  std::string replay;
  std::optional<std::string> config;   // the run config whose column map and input limits read the log
  std::optional<double> from_s, to_s;  // the window of the log replayed
  std::string format = "table";
  bool vehicle_given = false, maneuver_given = false, speed_given = false, maneuver_config_given = false;
};

// `value` when `bounds` admit it, else InputError "--flag: V is not in (0, 300]".
double flag_within(double value, const SettingBounds& bounds, const char* flag) {
  if (const std::string why = out_of_bounds(value, bounds); !why.empty())
    throw InputError(fmt::format("{}: {}", flag, why));
  return value;
}

// The simulator's options both modes take (ReplayRequest, SimulationRequest): the steps, the
// accelerometer terms and the stiffness exponent, checked against its bounds.
template <typename Request>
void set_simulator_options(const SimulateArgs& args, Request& request) {
  request.output_step_s = args.output_step_s;
  request.integration_step_s = args.integration_step_s;
  request.accelerometer_rotation_terms = args.accelerometer_rotation_terms;
  if (args.stiffness_friction_exponent_given)
    request.stiffness_friction_exponent = flag_within(
        args.stiffness_friction_exponent, sim::kStiffnessFrictionExponentBounds, "--stiffness-friction-exponent");
}

// The flags that belong to one mode only: the one given in the other mode is named.
void check_mode_flags(const SimulateArgs& args) {
  const bool replaying = !args.replay.empty();
  const auto refuse = [&](bool given, const char* flag) {
    if (!given) return;
    throw UsageError(
        replaying ? fmt::format("{}: does not apply to --replay (the log steers and sets the speed)", flag)
                  : fmt::format("{}: only with --replay LOG", flag));
  };
  if (replaying) {
    refuse(args.maneuver_given, "--maneuver");
    refuse(args.speed_given, "--speed-kmh");
    refuse(args.maneuver_config_given, "--maneuver-config");
    refuse(args.mu_left_given, "--mu-left");
    refuse(args.mu_right_given, "--mu-right");
    if (args.mu == "split")
      throw UsageError(
          "--mu: split does not apply to --replay (left and right of a course the log does not have)");
    return;
  }
  refuse(args.config.has_value(), "--config");
  refuse(args.from_s.has_value(), "--from");
  refuse(args.to_s.has_value(), "--to");
  refuse(args.format != "table", "--format");
  if (!args.maneuver_given) throw UsageError("--maneuver is required (see --help)");
  if (!args.speed_given) throw UsageError("--speed-kmh is required (see --help)");
}

// `simulate --replay LOG`: the log's steering and speed drive the simulator open loop from the log's
// first state; the simulated trace goes to -o, the validation report to stdout.
void run_replay(const SimulateArgs& args) {
  RunConfig config;
  const std::string config_path =
      args.config ? require_input_file(*args.config, "run config") : std::string();
  if (args.config) config = load_run_config(config_path);
  ReplayRequest request;
  request.log = log_file_spec(require_input_file(args.replay, "log"), config);
  request.vehicle =
      require_input_file(args.vehicle_given ? args.vehicle : config.vehicle_path, "vehicle file");
  request.window = config.window;
  if (args.from_s) request.window.start_s = *args.from_s;
  if (args.to_s) request.window.end_s = *args.to_s;
  request.window_what = args.from_s || args.to_s ? "--from/--to" : "key 'window'";
  request.surface = sim::surface_from_name(args.mu, "--mu");
  set_simulator_options(args, request);
  std::vector<std::string> inputs = {request.log.path, request.vehicle};
  if (args.config) inputs.push_back(config_path);
  check_output_targets(std::vector<std::string>{args.output}, inputs);
  print_log(used_files_line("simulate", request.vehicle, !args.vehicle_given && config.vehicle_path == RunConfig{}.vehicle_path,
                            args.config ? std::optional<std::string>(config_path) : std::nullopt));

  const SimulationNames names;
  const ReplayedTruth replayed = replay(request, names);
  write_file_atomically(args.output, format_maneuver_csv(sim::simulation_table(replayed.simulated.result)),
                        inputs);
  const ReplayOutcome outcome = replay_outcome(replayed);
  ReplayComparison comparison;
  if (outcome.status == "completed")
    comparison = compare_replay(replayed.simulated.result.trace, replayed.measured);
  print_result(args.format == "json" ? format_replay_json(request.log.path, replayed, comparison)
                                     : format_replay_table(request.log.path, replayed, comparison));
  if (outcome.status != "completed")
    throw InputError(fmt::format("{}: the replay {} at {:.3f} s (not scored); {} holds the run up to there",
                                 request.log.path, outcome.status == "spun_out" ? "spun out" : "diverged",
                                 outcome.at_s, args.output));
}

void run_simulate(const SimulateArgs& args) {
  check_mode_flags(args);
  if (!args.replay.empty()) {
    run_replay(args);
    return;
  }
  flag_within(args.speed_kmh, sim::kEntrySpeedKmhBounds, "--speed-kmh");
  sim::SurfaceSpec surface = sim::surface_from_name(args.mu, "--mu");
  if (args.mu_left_given) surface.mu_left = flag_within(args.mu_left, sim::kFrictionBounds, "--mu-left");
  if (args.mu_right_given) surface.mu_right = flag_within(args.mu_right, sim::kFrictionBounds, "--mu-right");

  SimulationRequest request;
  const bool default_vehicle = args.vehicle == RunConfig{}.vehicle_path;
  request.vehicle = require_input_file(
      args.vehicle, "vehicle file", default_vehicle ? "the built-in default; --vehicle names another" : "");
  request.maneuver = args.maneuver;
  request.maneuver_config = args.maneuver_config;
  request.maneuver_config = require_input_file(
      request.maneuver_path(), "maneuver config",
      args.maneuver_config.empty() ? fmt::format("the shipped maneuver '{}'; --maneuver-config names a file", args.maneuver)
                                   : "");
  const std::vector<std::string> inputs = {request.vehicle, request.maneuver_config};
  check_output_targets(std::vector<std::string>{args.output}, inputs);
  print_log(fmt::format("simulate: vehicle {}{}, maneuver {}\n", shown_path(request.vehicle),
                        default_vehicle ? " (the default)" : "", shown_path(request.maneuver_config)));
  request.mu_left = surface.mu_left;
  request.mu_right = surface.mu_right;
  request.speed_kmh = args.speed_kmh;
  set_simulator_options(args, request);
  const SimulationNames names;  // the flags' names, no prefix
  const SimulatedTruth simulated = simulate(request, request.vehicle, names);
  const sim::SimulationResult& result = simulated.result;
  const sim::ManeuverSpec& maneuver = simulated.maneuver;
  const sim::SimOptions& options = simulated.options;
  write_file_atomically(args.output, format_maneuver_csv(sim::simulation_table(result)), inputs);

  const sim::SimSummary& s = result.summary;
  print_log(fmt::format(
      "simulate: {} at {} km/h, mu left {} / right {}{}: {} after {:.2f} s; peak |beta| {:.2f} deg, "
      "peak |ay| {:.3f} g, peak |alpha| front {:.2f} / rear {:.2f} deg{}{}\n",
      maneuver.name, args.speed_kmh, surface.mu_left, surface.mu_right,
      options.stiffness_friction_exponent
          ? fmt::format(", stiffness friction exponent {}", *options.stiffness_friction_exponent)
          : std::string(),
      s.completed ? "completed" : (s.spun_out ? "SPUN OUT" : "time limit reached"), s.simulated_s,
      units::rad_to_deg(s.peak_abs_beta_rad), units::mps2_to_g(s.peak_abs_ay_mps2),
      units::rad_to_deg(s.peak_abs_slip_angle_front_rad), units::rad_to_deg(s.peak_abs_slip_angle_rear_rad),
      maneuver.steering == sim::SteeringMode::kPathFollowing
          ? fmt::format(", max path deviation {:.3f} m", s.max_path_deviation_m)
          : std::string(),
      std::isnan(s.min_lane_margin_m)
          ? std::string()
          : fmt::format(", min lane margin {:.3f} m ({})", s.min_lane_margin_m, s.min_lane_margin_section)));
  check_not_diverged(simulated, names);
  if (s.spun_out)
    throw InputError(fmt::format("{}: the vehicle spun out; the CSV holds the run up to there", args.output));
}

}  // namespace

namespace {

// A --mu word that is neither a surface name nor a number is named with the closest name ("hgh" → "high");
// numbers and their range are left to surface_from_name.
CLI::Validator mistyped_surface_name() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::vector<std::string>& names = sim::surface_names();
        if (std::find(names.begin(), names.end(), text) != names.end()) return {};
        char* end = nullptr;
        std::strtod(text.c_str(), &end);
        if (!text.empty() && end == text.c_str() + text.size()) return {};
        if (const std::optional<std::string> hint = closest_name(text, names, LetterCase::kSensitive)) {
          throw UsageError(fmt::format("--mu: '{}' is not {}, or a friction value; did you mean '{}'?", text,
                                       fmt::join(names, ", "), *hint));
        }
        return {};
      },
      "");
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Simulate a maneuver on the reference vehicle, write a CarSim-style CSV");
  cmd->add_option("--maneuver", args->maneuver,
                  fmt::format("{} (configs/maneuvers/<name>.json); required unless --replay",
                              sim::shipped_maneuvers_summary()))
      ->check(one_of("--maneuver", sim::shipped_maneuver_names()));
  cmd->add_option("--mu", args->mu, "high (0.85) | low (0.35) | split (left 0.35 / right 0.85) | a value")
      ->capture_default_str()
      ->check(mistyped_surface_name());
  CLI::Option* left =
      cmd->add_option("--mu-left", args->mu_left, "friction left of the path (overrides --mu)");
  CLI::Option* right =
      cmd->add_option("--mu-right", args->mu_right, "friction right of the path (overrides --mu)");
  CLI::Option* speed =
      cmd->add_option("--speed-kmh", args->speed_kmh, "entry speed (km/h), held by the speed controller; required unless --replay");
  CLI::Option* vehicle = cmd->add_option("--vehicle", args->vehicle,
                                         "vehicle JSON with a simulation section (--replay: default the "
                                         "run config's vehicle)")
                             ->capture_default_str();
  CLI::Option* maneuver_config = cmd->add_option("--maneuver-config", args->maneuver_config,
                                                 "maneuver JSON (default configs/maneuvers/<maneuver>.json)");
  cmd->add_option("--output-step-s", args->output_step_s, "output sample step (s)")->capture_default_str();
  cmd->add_option("--integration-step-s", args->integration_step_s, "RK4 step (s), at most 0.001")
      ->capture_default_str();
  CLI::Option* exponent = cmd->add_option(
      "--stiffness-friction-exponent", args->stiffness_friction_exponent,
      "p in [0, 1]: slip stiffnesses scale by (mu/mu_ref)^p (default: the vehicle file's, 0 if absent)");
  cmd->add_flag("--accelerometer-rotation-terms", args->accelerometer_rotation_terms,
                "add the roll/pitch angular-acceleration terms (-h' roll'', +hp pitch'') to Ay_SM, Ax_SM");
  cmd->add_option("--replay", args->replay,
                  "replay this log open loop: its road-wheel angle steers, its speed is the target "
                  "(docs/validation.md); prints the validation report");
  cmd->add_option("--config", args->config, "--replay: run config whose column map reads the log");
  cmd->add_option("--from", args->from_s, "--replay: start of the replayed window (log time, s)");
  cmd->add_option("--to", args->to_s, "--replay: end of the replayed window (log time, s)");
  cmd->add_option("--format", args->format, "--replay: report as table (default) or json")
      ->check(one_of("--format", {"table", "json"}));
  cmd->add_option("-o,--output", args->output, "output CSV (missing directories are created)")->required();
  CLI::Option* maneuver = cmd->get_option("--maneuver");
  cmd->callback([args, left, right, exponent, vehicle, maneuver, speed, maneuver_config]() {
    args->vehicle_given = vehicle->count() > 0;
    args->maneuver_given = maneuver->count() > 0;
    args->speed_given = speed->count() > 0;
    args->maneuver_config_given = maneuver_config->count() > 0;
    args->mu_left_given = left->count() > 0;
    args->mu_right_given = right->count() > 0;
    args->stiffness_friction_exponent_given = exponent->count() > 0;
    run_simulate(*args);
  });
}

}  // namespace sideslip::cli
