#include "sideslip/sim/simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sideslip/error.hpp"
#include "sideslip/sim/driver.hpp"
#include "sideslip/sim/integration_stability.hpp"
#include "sideslip/sim/simulation_bounds.hpp"
#include "sideslip/sim/vehicle_model.hpp"
#include "sideslip/units.hpp"

namespace sideslip::sim {
namespace {

// Whole number of `step` in `span`, or InputError.
long long whole_steps(double span, double step, const char* what) {
  const double n = span / step;
  const long long rounded = std::llround(n);
  if (rounded < 1 || std::abs(n - static_cast<double>(rounded)) > 1e-9 * n) {
    throw InputError(
        fmt::format("{} ({} s) must be a whole multiple of the integration step ({} s)", what, span, step));
  }
  return rounded;
}

}  // namespace

std::string integration_step_problem(double integration_step_s, double duration_s) {
  // 1e-12: 0.001 written as a decimal may not be exactly 0.001 after a unit conversion.
  if (!(integration_step_s >= kMinIntegrationStep_s && integration_step_s <= kMaxIntegrationStep_s + 1e-12))
    return fmt::format("must be in [{}, {}] s (got {})", kMinIntegrationStep_s, kMaxIntegrationStep_s,
                       integration_step_s);
  const double steps = duration_s / integration_step_s;
  if (steps > static_cast<double>(kMaxIntegrationSteps))
    return fmt::format(
        "{} s steps over the maneuver's {} s are {:.3g} integration steps, more than the "
        "limit of {}",
        integration_step_s, duration_s, steps, kMaxIntegrationSteps);
  return {};
}

std::string output_step_problem(double output_step_s, double integration_step_s) {
  if (!(output_step_s >= integration_step_s * (1.0 - 1e-9) && output_step_s <= kMaxOutputStep_s))
    return fmt::format("must be in [the integration step {} s, {} s] (got {})", integration_step_s,
                       kMaxOutputStep_s, output_step_s);
  return {};
}

SimulationResult run_simulation(const SimVehicle& vehicle, const ManeuverSpec& maneuver,
                                const SurfaceSpec& surface, const SimOptions& options) {
  if (!(options.entry_speed_mps > 0.0) || !std::isfinite(options.entry_speed_mps)) {
    throw InputError(fmt::format("entry speed must be > 0, got {} m/s", options.entry_speed_mps));
  }
  if (const std::string why = integration_step_problem(options.integration_step_s, maneuver.duration_s);
      !why.empty())
    throw InputError(fmt::format("integration step: {}", why));
  if (const std::string why = output_step_problem(options.output_step_s, options.integration_step_s);
      !why.empty())
    throw InputError(fmt::format("output step: {}", why));
  const double dt = options.integration_step_s;
  const long long steps_per_output = whole_steps(options.output_step_s, dt, "output step");
  const long long steps_per_driver = whole_steps(options.driver_step_s, dt, "driver step");

  SimVehicle effective_vehicle = vehicle;
  if (options.stiffness_friction_exponent) {
    const double p = *options.stiffness_friction_exponent;
    if (const std::string why = out_of_bounds(p, kStiffnessFrictionExponentBounds); !why.empty())
      throw InputError(fmt::format("stiffness friction exponent: {}", why));
    effective_vehicle.tire.stiffness_friction_exponent = p;
  }
  const VehicleModel model(effective_vehicle);
  if (const std::string why = integration_stability_problem(model, options.entry_speed_mps,
                                                            std::max(surface.mu_left, surface.mu_right), dt,
                                                            {options.output_step_s, options.driver_step_s});
      !why.empty())
    throw InputError(fmt::format("integration step: {}", why));
  const PreviewDriver driver(maneuver.driver, vehicle.nominal);
  SpeedController speed_controller(maneuver.speed_control, model);
  const ReferencePath& path = maneuver.path;
  const bool follows_path = maneuver.steering == SteeringMode::kPathFollowing;
  const bool replays = maneuver.steering == SteeringMode::kReplay;
  const ReplayProfile& replay = maneuver.replay;
  if (replays && replay.time_s.size() < 2) throw InputError("a replay needs at least two samples");
  const double ratio = vehicle.nominal.steering_ratio;
  constexpr double kG = units::kStandardGravity_mps2;

  // Start in steady straight running: the wheels already carry the feed-forward drive torque.
  VehicleInputs inputs;
  distribute_torques(
      vehicle,
      std::max(0.0, model.resistance_force_n(options.entry_speed_mps)) * vehicle.nominal.wheel_radius_m, 0.0,
      inputs);
  VehicleState x = model.straight_running_state(options.entry_speed_mps, inputs);
  x[kPosX] = -maneuver.run_up_m;
  x[kPosY] = path.y_m(x[kPosX]);
  if (replays) {  // the log's first state: vx is the entry speed, the wheels roll at it
    x[kVy] = replay.initial_vy_mps;
    x[kYawRate] = replay.initial_yaw_rate_rad_s;
  }

  SimulationResult result;
  Trace& trace = result.trace;
  SimSummary& summary = result.summary;
  trace.source = maneuver.name;
  const double max_duration = maneuver.duration_s;
  summary.min_lane_margin_m = std::numeric_limits<double>::infinity();

  VehicleOutputs outputs;
  double steering_wheel = 0.0, steering_command = 0.0;
  const long long max_steps = std::llround(max_duration / dt);

  const auto update_road = [&]() {
    inputs.road_bank_rad = maneuver.bank.angle_at(x[kDistance]);
    const double c = std::cos(x[kYaw]), s = std::sin(x[kYaw]);
    for (std::size_t w = 0; w < 4; ++w) {
      const double wx = x[kPosX] + model.wheel_x_m(w) * c - model.wheel_y_m(w) * s;
      const double wy = x[kPosY] + model.wheel_x_m(w) * s + model.wheel_y_m(w) * c;
      inputs.road_mu[w] = surface.mu_at(wy - path.y_m(wx));
    }
  };

  const auto check_lanes = [&]() {
    if (maneuver.lanes.empty()) return;
    const double c = std::cos(x[kYaw]), s = std::sin(x[kYaw]);
    const double half_width = 0.5 * vehicle.width_m;
    const double corner_x[4] = {vehicle.body_front_from_cg_m, vehicle.body_front_from_cg_m,
                                -vehicle.body_rear_from_cg_m, -vehicle.body_rear_from_cg_m};
    const double corner_y[4] = {half_width, -half_width, half_width, -half_width};
    for (int k = 0; k < 4; ++k) {
      const double px = x[kPosX] + corner_x[k] * c - corner_y[k] * s;
      const double py = x[kPosY] + corner_x[k] * s + corner_y[k] * c;
      for (const LaneSection& lane : maneuver.lanes) {
        if (px < lane.start_m || px > lane.start_m + lane.length_m) continue;
        const double half_lane = 0.5 * lane.width_m(vehicle.width_m);
        const double margin =
            std::min(py - (lane.centre_y_m - half_lane), (lane.centre_y_m + half_lane) - py);
        if (margin < summary.min_lane_margin_m) {
          summary.min_lane_margin_m = margin;
          summary.min_lane_margin_section = lane.name;
        }
      }
    }
  };

  // The peaks of the summary, from every integration step (the state at its start and the model's outputs
  // there) and every recorded sample, not from the output samples alone.
  const auto accumulate_summary = [&](const VehicleOutputs& outputs) {
    const double ay = outputs.ay_mps2;
    summary.peak_abs_beta_rad = std::max(summary.peak_abs_beta_rad, std::abs(std::atan2(x[kVy], x[kVx])));
    summary.peak_abs_ay_mps2 = std::max(summary.peak_abs_ay_mps2, std::abs(ay));
    summary.peak_abs_slip_angle_front_rad =
        std::max({summary.peak_abs_slip_angle_front_rad, std::abs(outputs.slip_angle_rad[kFrontLeft]),
                  std::abs(outputs.slip_angle_rad[kFrontRight])});
    summary.peak_abs_slip_angle_rear_rad =
        std::max({summary.peak_abs_slip_angle_rear_rad, std::abs(outputs.slip_angle_rad[kRearLeft]),
                  std::abs(outputs.slip_angle_rad[kRearRight])});
    summary.peak_abs_steering_wheel_rad =
        std::max(summary.peak_abs_steering_wheel_rad, std::abs(steering_wheel));
    if (follows_path && !path.knots().empty() && x[kPosX] >= path.knots().front().x_m &&
        x[kPosX] <= path.end_x_m()) {
      summary.max_path_deviation_m =
          std::max(summary.max_path_deviation_m, std::abs(x[kPosY] - path.y_m(x[kPosX])));
    }
  };

  const auto record = [&](double time_s) {
    inputs.steer_front_rad = steering_wheel / ratio;
    update_road();
    model.evaluate(x, inputs, outputs);
    const double ax = outputs.ax_mps2, ay = outputs.ay_mps2;
    const double roll = x[kRoll], pitch = x[kPitch];
    // Accelerometer on the sprung mass, body axes after yaw ψ, pitch θ, roll φ relative to the road plane
    // (ISO 8855 z-y-x order): the specific force in road axes, (fx, fy, g cos θb) with f = a − g_road
    // (fx = ax, fy = ay on a level road; on a bank fy = ay + g sin θb cos ψ), projected on
    // x_b = (cos θ, 0, −sin θ), y_b = (sin φ sin θ, cos φ, sin φ cos θ). The sensor's own motion about
    // the roll axis and pitch centre (h' φ̈, hp θ̈) only with options.accelerometer_rotation_terms.
    const double fx = outputs.specific_force_x_mps2, fy = outputs.specific_force_y_mps2;
    const double g_normal = kG * std::cos(inputs.road_bank_rad);
    double ax_sm = fx * std::cos(pitch) - g_normal * std::sin(pitch);
    double ay_sm = fx * std::sin(roll) * std::sin(pitch) + fy * std::cos(roll) +
                   g_normal * std::sin(roll) * std::cos(pitch);
    if (options.accelerometer_rotation_terms) {
      // A point at h' above the roll axis: y = −h' sin φ, z = h' cos φ, so its acceleration along the
      // body y axis is exactly −h' φ̈ (the φ̇² parts cancel); likewise +hp θ̈ along body x for pitch
      // (θ > 0 nose down moves the CG forward).
      ay_sm -= model.roll_arm_m() * outputs.derivative[kRollRate];
      ax_sm += model.pitch_arm_m() * outputs.derivative[kPitchRate];
    }
    trace.time_s.push_back(time_s);
    trace.vx_mps.push_back(x[kVx]);
    trace.vy_mps.push_back(x[kVy]);
    trace.beta_rad.push_back(std::atan2(x[kVy], x[kVx]));
    trace.yaw_rate_rad_s.push_back(x[kYawRate]);
    trace.ax_mps2.push_back(ax);
    trace.ay_mps2.push_back(ay);
    trace.steer_rad.push_back(inputs.steer_front_rad);
    result.steering_wheel_rad.push_back(steering_wheel);
    for (std::size_t w = 0; w < 4; ++w) trace.wheel_spin_rad_s[w].push_back(x[kSpinFrontLeft + w]);
    trace.ax_sm_mps2.push_back(ax_sm);
    trace.ay_sm_mps2.push_back(ay_sm);
    trace.roll_rad.push_back(roll);
    trace.pitch_rad.push_back(pitch);
    trace.yaw_rad.push_back(x[kYaw]);
    trace.x_m.push_back(x[kPosX]);
    trace.y_m.push_back(x[kPosY]);
    trace.station_m.push_back(x[kDistance]);

    accumulate_summary(outputs);
  };

  long long step = 0;
  for (;; ++step) {
    const double time_s = static_cast<double>(step) * dt;
    if (step % steps_per_driver == 0) {
      // Steering: the driver looks ahead; open loop follows the prescribed steering-wheel angle.
      if (follows_path) steering_command = driver.steering_wheel_command_rad(x, steering_wheel / ratio, path);
      const LongitudinalTask& task = maneuver.longitudinal;
      if (replays) {
        speed_controller.update(replay.speed_at(time_s), x[kVx], options.driver_step_s, inputs,
                                replay.acceleration_at(time_s));
      } else if (task.mode == LongitudinalMode::kHoldSpeed || time_s < task.start_s) {
        speed_controller.update(options.entry_speed_mps, x[kVx], options.driver_step_s, inputs);
      } else if (task.mode == LongitudinalMode::kCoast) {
        distribute_torques(vehicle, 0.0, 0.0, inputs);
      } else if (task.mode == LongitudinalMode::kBrake) {
        distribute_torques(vehicle, 0.0, task.torque_nm, inputs);
      } else {
        distribute_torques(vehicle, task.torque_nm, 0.0, inputs);
      }
    }
    if (replays) {
      steering_wheel = replay.road_wheel_angle_at(time_s) * ratio;
    } else if (!follows_path) {
      steering_wheel = maneuver.open_loop.angle_at(time_s);
    }
    if (step % steps_per_output == 0) record(time_s);

    const double beta = std::atan2(x[kVy], x[kVx]);
    const bool finite = std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
    if (!finite || std::abs(beta) > kSpinOutBeta_rad || x[kVx] < 2.0) {
      summary.spun_out = true;
      summary.diverged = !finite;
      break;
    }
    const bool reached_end = follows_path ? x[kPosX] >= maneuver.end_x_m : step >= max_steps;
    if (step % steps_per_output == 0 && (reached_end || step >= max_steps)) {
      summary.completed = reached_end;
      break;
    }

    if (follows_path) steering_wheel = driver.follow(steering_wheel, steering_command, dt);
    inputs.steer_front_rad = steering_wheel / ratio;
    update_road();
    VehicleOutputs at_step_start;
    model.step_rk4(x, inputs, dt, &at_step_start);
    accumulate_summary(at_step_start);
    check_lanes();
  }
  summary.simulated_s = static_cast<double>(step) * dt;
  if (maneuver.lanes.empty()) summary.min_lane_margin_m = std::numeric_limits<double>::quiet_NaN();
  return result;
}

}  // namespace sideslip::sim
