#include "sideslip/sim/driver.hpp"

#include <algorithm>
#include <cmath>

#include "sideslip/models/single_track.hpp"

namespace sideslip::sim {

PreviewDriver::PreviewDriver(const PreviewDriverParams& params, const VehicleParams& nominal)
    : params_(params), nominal_(nominal) {}

double PreviewDriver::steering_wheel_command_rad(const VehicleState& x, double road_wheel_angle_rad,
                                                 const ReferencePath& path) const {
  const double vx = std::max(x[kVx], 1.0);
  // The linear single-track model of the nominal vehicle in (vy, r) (models/single_track.hpp).
  const single_track::StateMatrices lateral =
      single_track::SingleTrackModel(nominal_).lateral_velocity_matrices(vx);
  const double a11 = lateral.a(0, 0), a12 = lateral.a(0, 1);
  const double a21 = lateral.a(1, 0), a22 = lateral.a(1, 1);
  const double b1 = lateral.b(0), b2 = lateral.b(1);

  // Free response (current vy, r, steer decaying through the lag) and unit-command response.
  struct Lateral {
    double y = 0.0, heading = 0.0, vy = 0.0, r = 0.0;
  };
  Lateral free{0.0, 0.0, x[kVy], x[kYawRate]}, unit{};
  const double h = params_.prediction_step_s;
  const int n = params_.preview_points;
  const double cos_yaw = std::cos(x[kYaw]), sin_yaw = std::sin(x[kYaw]);
  double num = 0.0, den = 0.0;
  double t = 0.0;
  int next_point = 1;
  const double decay_per_step = std::exp(-h / params_.lag_s);
  double decay = 1.0;  // e^{−t/τ}
  while (next_point <= n) {
    const double steer_free = road_wheel_angle_rad * decay, steer_unit = 1.0 - decay;
    for (Lateral* s : {&free, &unit}) {
      const double steer = s == &free ? steer_free : steer_unit;
      const double dvy = a11 * s->vy + a12 * s->r + b1 * steer;
      const double dr = a21 * s->vy + a22 * s->r + b2 * steer;
      s->y += h * (s->vy + vx * s->heading);  // small heading change in the current-heading frame
      s->heading += h * s->r;
      s->vy += h * dvy;
      s->r += h * dr;
    }
    t += h;
    decay *= decay_per_step;
    const double t_point = params_.preview_time_s * next_point / n;
    if (t + 0.5 * h >= t_point) {
      // The path's lateral offset at the preview distance, in the current-heading frame.
      const double distance = vx * t_point;
      const double px = x[kPosX] + distance * cos_yaw;
      const double py = path.y_m(px);
      const double offset = -(px - x[kPosX]) * sin_yaw + (py - x[kPosY]) * cos_yaw;
      num += unit.y * (offset - free.y);
      den += unit.y * unit.y;
      ++next_point;
    }
  }
  const double road_wheel_command = den > 0.0 ? num / den : 0.0;
  return std::clamp(road_wheel_command * nominal_.steering_ratio, -params_.max_steering_wheel_angle_rad,
                    params_.max_steering_wheel_angle_rad);
}

double PreviewDriver::follow(double steering_wheel_rad, double command_rad, double dt_s) const {
  const double max_step = params_.max_steering_wheel_rate_rad_s * dt_s;
  const double step =
      std::clamp((command_rad - steering_wheel_rad) * dt_s / params_.lag_s, -max_step, max_step);
  return std::clamp(steering_wheel_rad + step, -params_.max_steering_wheel_angle_rad,
                    params_.max_steering_wheel_angle_rad);
}

SpeedController::SpeedController(const SpeedControllerParams& params, const VehicleModel& model)
    : params_(params), model_(model) {}

void SpeedController::update(double target_speed_mps, double speed_mps, double dt_s, VehicleInputs& inputs,
                             double target_acceleration_mps2) {
  const SimVehicle& v = model_.vehicle();
  const double error = target_speed_mps - speed_mps;
  const double mass = model_.equivalent_mass_kg();
  double force =
      mass * (params_.proportional_gain_per_s * error + params_.integral_gain_per_s2 * integral_m_) +
      model_.resistance_force_n(speed_mps);
  if (target_acceleration_mps2 != 0.0) force += mass * target_acceleration_mps2;  // held speeds: untouched
  const double torque = force * v.nominal.wheel_radius_m;
  const double max_drive = std::min(
      v.max_drive_torque_nm, v.max_drive_power_w * v.nominal.wheel_radius_m / std::max(speed_mps, 1.0));
  const double drive = std::clamp(torque, 0.0, max_drive);
  const double brake = std::clamp(-torque, 0.0, v.max_brake_torque_nm);
  // Anti-windup: integrate only while the actuators are not saturated against the error.
  const bool saturated =
      (torque > max_drive && error > 0.0) || (-torque > v.max_brake_torque_nm && error < 0.0);
  if (!saturated) integral_m_ += error * dt_s;
  distribute_torques(v, drive, brake, inputs);
}

void distribute_torques(const SimVehicle& vehicle, double drive_torque_nm, double brake_torque_nm,
                        VehicleInputs& inputs) {
  double drive_share_front = 0.0;
  switch (vehicle.driven_axle) {
    case DrivenAxle::kFront:
      drive_share_front = 1.0;
      break;
    case DrivenAxle::kRear:
      drive_share_front = 0.0;
      break;
    case DrivenAxle::kAll:
      drive_share_front = 0.5;
      break;
  }
  for (std::size_t w = 0; w < 4; ++w) {
    const bool front = w == kFrontLeft || w == kFrontRight;
    inputs.drive_torque_nm[w] = 0.5 * drive_torque_nm * (front ? drive_share_front : 1.0 - drive_share_front);
    inputs.brake_torque_nm[w] =
        0.5 * brake_torque_nm * (front ? vehicle.brake_share_front : 1.0 - vehicle.brake_share_front);
  }
}

}  // namespace sideslip::sim
