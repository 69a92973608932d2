#include "sideslip/truth/truth_source.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "sideslip/config/maneuver_json.hpp"
#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/eval/time_window.hpp"
#include "sideslip/signals/resample.hpp"
#include "sideslip/truth/log_consistency.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

std::string prefixed(const std::string& where, const std::string& message) {
  return where.empty() ? message : where + ": " + message;
}

// The median sample interval: the step a log is brought to (uniform) for a derivative.
double median_step_s(const std::vector<double>& time_s) {
  std::vector<double> steps(time_s.size() - 1);
  for (std::size_t i = 0; i + 1 < time_s.size(); ++i) steps[i] = time_s[i + 1] - time_s[i];
  const auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
  std::nth_element(steps.begin(), mid, steps.end());
  return *mid;
}

// The vehicle file with the request's simulation patch, parsed for the simulator.
sim::SimVehicle load_simulated_vehicle(const SimulationRequest& request, const std::string& path,
                                       const SimulationNames& names) {
  VehicleFile file;
  try {
    file = load_vehicle_file(path);
  } catch (const InputError& e) {
    throw InputError(prefixed(names.where, e.what()));
  }
  if (request.vehicle_simulation_patch.empty()) return sim::sim_vehicle_from_file(file, path);
  // An error of the patched vehicle names the patch first: a typo in a sweep's patch was blamed on the
  // untouched vehicle file (issue 27).
  file.simulation.merge_patch(request.vehicle_simulation_patch);
  return sim::sim_vehicle_from_file(
      file, names.patch.empty() ? path : fmt::format("{} applied to {}", names.patch, path));
}

// The steps against their bounds and the run's length, named by their flags or keys.
void check_steps(double integration_step_s, double output_step_s, double duration_s,
                 const SimulationNames& names) {
  if (const std::string why = sim::integration_step_problem(integration_step_s, duration_s); !why.empty())
    throw InputError(prefixed(names.where, fmt::format("{}: {}", names.integration_step, why)));
  if (const std::string why = sim::output_step_problem(output_step_s, integration_step_s); !why.empty())
    throw InputError(prefixed(names.where, fmt::format("{}: {}", names.output_step, why)));
}

}  // namespace

LogFileSpec log_file_spec(const std::string& path, const RunConfig& run) {
  return {path, run.columns, run.input};
}

LogTruth log_from_table(const ManeuverTable& table, const LogFileSpec& spec, const VehicleParams& vehicle) {
  LogTruth out;
  out.trace = trace_from_table(table, spec.columns, vehicle, spec.input, &out.accepted_gaps);
  out.file_rows = out.trace.size();
  std::vector<std::string> findings = table.reader_findings;
  for (std::string& f : log_consistency_findings(out.trace, vehicle)) findings.push_back(std::move(f));
  out.consistency_warnings = consistency_warnings(findings, spec.input.consistency, spec.path);
  return out;
}

LogTruth read_log(const LogFileSpec& spec, const VehicleParams& vehicle) {
  return log_from_table(read_maneuver_table(spec.path, spec.input.max_log_bytes, &spec.columns), spec,
                        vehicle);
}

std::string accepted_gap_warning(const std::string& file, const TimeGap& gap) {
  return fmt::format(
      "sideslip: warning: {}:{}: hole in the time column of {:.6g} s after t = {:.6g} s, bridged by "
      "interpolation (input.time_gaps = accept)\n",
      file, gap.line, gap.gap_s, gap.from_s);
}

TruthAtPeriod read_truth(const LogFileSpec& spec, const RunConfig& run, const VehicleParams& vehicle,
                         std::string_view what) {
  LogTruth log = read_log(spec, vehicle);
  TruthAtPeriod truth = truth_at_period(log.trace, run, what);
  truth.accepted_gaps = std::move(log.accepted_gaps);
  truth.consistency_warnings = std::move(log.consistency_warnings);
  return truth;
}

UniformTruth uniform_truth(const Trace& log, const TimeWindow& window, std::string_view what) {
  const Trace cut = window.is_whole_log() ? log : cut_to_window(log, window, median_step_s(log.time_s), what);
  UniformTruth out;
  out.step_s = median_step_s(cut.time_s);
  out.trace = resample(cut, out.step_s).trace;
  return out;
}

SimulatedTruth simulate(const SimulationRequest& request, const std::string& run_vehicle_path,
                        const SimulationNames& names) {
  SimulatedTruth out;
  out.vehicle_path = request.vehicle.empty() ? run_vehicle_path : request.vehicle;
  const sim::SimVehicle vehicle = load_simulated_vehicle(request, out.vehicle_path, names);
  out.maneuver = sim::load_maneuver(request.maneuver_path());
  check_steps(request.integration_step_s, request.output_step_s, out.maneuver.duration_s, names);
  out.surface.mu_left = request.mu_left;
  out.surface.mu_right = request.mu_right;
  out.options.entry_speed_mps = units::kmh_to_mps(request.speed_kmh);
  out.options.output_step_s = request.output_step_s;
  out.options.integration_step_s = request.integration_step_s;
  out.options.stiffness_friction_exponent = request.stiffness_friction_exponent;
  out.options.accelerometer_rotation_terms = request.accelerometer_rotation_terms;
  try {
    out.result = sim::run_simulation(vehicle, out.maneuver, out.surface, out.options);
  } catch (const InputError& e) {  // the simulator does not know the file (an integration step the
    throw InputError(prefixed(names.where, fmt::format("{}: {}", out.vehicle_path, e.what())));  // modes
  }  // cannot take)
  return out;
}

namespace {
constexpr double kReplaySpeedGain_per_s = 10.0;
}  // namespace

ReplayedTruth replay(const ReplayRequest& request, const SimulationNames& names) {
  ReplayedTruth out;
  out.simulated.vehicle_path = request.vehicle;
  VehicleParams params;
  try {
    params = load_vehicle_file(request.vehicle).params;
  } catch (const InputError& e) {
    throw InputError(prefixed(names.where, e.what()));
  }
  // The log first: a missing steering or speed column is named before the vehicle's simulation section
  // is needed.
  Trace log;
  try {
    log = read_log(request.log, params).trace;
  } catch (const InputError& e) {
    const std::string where = names.log.empty() ? names.where : prefixed(names.where, names.log);
    throw InputError(prefixed(where, e.what()));
  }
  SimulationRequest simulation;
  simulation.vehicle_simulation_patch = request.vehicle_simulation_patch;
  const sim::SimVehicle vehicle = load_simulated_vehicle(simulation, request.vehicle, names);
  try {
    if (log.size() < 2)
      throw InputError(fmt::format("{}: a replay needs at least two samples", request.log.path));
    out.measured = cut_to_window(log, request.window, median_step_s(log.time_s), request.window_what);
    if (!out.measured.has_reference())
      throw InputError(
          fmt::format("{}: the column map reads no vy or beta: nothing to validate the replay against",
                      request.log.path));
  } catch (const InputError& e) {
    throw InputError(prefixed(names.where, e.what()));
  }
  const Trace& m = out.measured;

  sim::ManeuverSpec& maneuver = out.simulated.maneuver;
  maneuver.name = fmt::format("replay of {}", request.log.path);
  maneuver.steering = sim::SteeringMode::kReplay;
  sim::ReplayProfile& profile = maneuver.replay;
  const double t0 = m.time_s.front();
  for (std::size_t i = 0; i < m.size(); ++i) profile.time_s.push_back(m.time_s[i] - t0);
  profile.road_wheel_angle_rad = m.steer_rad;
  profile.speed_mps = m.vx_mps;
  profile.initial_vy_mps = m.vy_mps.front();
  profile.initial_yaw_rate_rad_s = m.yaw_rate_rad_s.front();
  maneuver.duration_s = profile.duration_s();
  // A measured speed changes at up to ±1 g: a stiffer loop than the held-speed default (1.5/s, 0.3/s²)
  // tracks it, with the profile's acceleration fed forward. Kp·dt = 0.1 at the 10 ms driver step, well
  // inside the sampled loop's stability (Kp·dt < 2); Ki = Kp²/4 puts both poles at −Kp/2 (critically damped).
  maneuver.speed_control.proportional_gain_per_s = kReplaySpeedGain_per_s;
  maneuver.speed_control.integral_gain_per_s2 = kReplaySpeedGain_per_s * kReplaySpeedGain_per_s / 4.0;

  check_steps(request.integration_step_s, request.output_step_s, maneuver.duration_s, names);
  out.simulated.surface = request.surface;
  sim::SimOptions& options = out.simulated.options;
  options.entry_speed_mps = m.vx_mps.front();
  options.output_step_s = request.output_step_s;
  options.integration_step_s = request.integration_step_s;
  options.stiffness_friction_exponent = request.stiffness_friction_exponent;
  options.accelerometer_rotation_terms = request.accelerometer_rotation_terms;
  try {
    out.simulated.result = sim::run_simulation(vehicle, maneuver, request.surface, options);
  } catch (const InputError& e) {
    throw InputError(prefixed(names.where, fmt::format("{}: {}", request.vehicle, e.what())));
  }
  for (double& t : out.simulated.result.trace.time_s) t += t0;  // the log's clock
  return out;
}

ReplayOutcome replay_outcome(const ReplayedTruth& replayed) {
  const sim::SimSummary& s = replayed.simulated.result.summary;
  const double at_s = replayed.measured.time_s.front() + s.simulated_s;
  if (s.diverged) return {"diverged", at_s};
  if (s.spun_out) return {"spun_out", at_s};
  return {"completed", at_s};
}

void check_not_diverged(const SimulatedTruth& truth, const SimulationNames& names) {
  if (!truth.result.summary.diverged) return;
  throw InputError(prefixed(
      names.where,
      fmt::format("{}: the simulation diverged after {:.3f} s (a state became non-finite; not a spin-out): a "
                  "vehicle value at the edge of its range, or {} = {} s too long for it",
                  truth.vehicle_path, truth.result.summary.simulated_s, names.integration_step,
                  truth.options.integration_step_s)));
}

}  // namespace sideslip
