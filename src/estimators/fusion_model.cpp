#include "sideslip/estimators/fusion_model.hpp"

#include <algorithm>
#include <cmath>

#include "sideslip/estimators/brush_tire.hpp"
#include "sideslip/models/single_track.hpp"
#include "sideslip/units.hpp"

namespace sideslip::fusion {

FusionModel::FusionModel(const VehicleParams& vehicle)
    : mass_kg_(vehicle.mass_kg),
      front_m_(vehicle.cg_to_front_axle_m),
      rear_m_(vehicle.cg_to_rear_axle_m),
      stiffness_front_n_per_rad_(vehicle.cornering_stiffness_front_n_per_rad),
      stiffness_rear_n_per_rad_(vehicle.cornering_stiffness_rear_n_per_rad) {
  // Static axle loads (moment balance about each axle): F_zf = m g b / L, F_zr = m g a / L.
  const double wheelbase_m = front_m_ + rear_m_;
  const double weight_n = mass_kg_ * units::kStandardGravity_mps2;
  load_front_n_ = weight_n * rear_m_ / wheelbase_m;
  load_rear_n_ = weight_n * front_m_ / wheelbase_m;
}

State FusionModel::predict(const State& x, const Measurement& m, double period_s) const {
  State next = x;
  next(kVx) = x(kVx) + period_s * (m.ax_mps2 + m.yaw_rate_rad_s * x(kVy));
  next(kVy) = x(kVy) + period_s * ((m.ay_mps2 - x(kAyBias)) / (1.0 + x(kAyScale)) + x(kRoadGravity) -
                                   m.yaw_rate_rad_s * x(kVx));
  return next;
}

Covariance FusionModel::transition_jacobian(const State& x, const Measurement& m, double period_s) const {
  const double gain = 1.0 / (1.0 + x(kAyScale));
  Covariance f = Covariance::Identity();
  f(kVx, kVy) = period_s * m.yaw_rate_rad_s;
  f(kVy, kVx) = -period_s * m.yaw_rate_rad_s;
  f(kVy, kAyBias) = -period_s * gain;
  f(kVy, kAyScale) = -period_s * (m.ay_mps2 - x(kAyBias)) * gain * gain;
  f(kVy, kRoadGravity) = period_s;
  return f;
}

NoiseInput FusionModel::noise_input(const State& x, double period_s) const {
  NoiseInput g = NoiseInput::Zero();
  // r = r_m − n_r, ax = ax,m − n_ax, ay = ay,m − n_ay inside v̇x = ax + r vy, v̇y = ay − r vx (eq 13 [C]).
  g(kVx, kYawRateNoise) = -period_s * x(kVy);
  g(kVx, kAxNoise) = -period_s;
  g(kVy, kYawRateNoise) = period_s * x(kVx);
  g(kVy, kAyNoise) = -period_s / (1.0 + x(kAyScale));
  return g;
}

LateralPrediction FusionModel::lateral_accel(const State& x, const Measurement& m) const {
  const double vx = x(kVx);
  const double vy = x(kVy);
  const double r = m.yaw_rate_rad_s;
  const double lateral_front_mps = vy + front_m_ * r;
  const double lateral_rear_mps = vy - rear_m_ * r;
  const single_track::AxleSlipAngles slip =
      single_track::slip_angles_rad(vx, vy, r, m.steer_rad, front_m_, rear_m_);
  const double friction = x(kFriction);
  const double cornering_scale = x(kCorneringScale);
  const AxleLateralForce front = brush_axle_force(
      slip.front_rad, cornering_scale * stiffness_front_n_per_rad_, friction * load_front_n_);
  const AxleLateralForce rear =
      brush_axle_force(slip.rear_rad, cornering_scale * stiffness_rear_n_per_rad_, friction * load_rear_n_);
  const double cos_steer = std::cos(m.steer_rad);

  // ∂atan(q/vx)/∂vy = vx/(vx² + q²), ∂atan(q/vx)/∂vx = −q/(vx² + q²).
  const double den_front = vx * vx + lateral_front_mps * lateral_front_mps;
  const double den_rear = vx * vx + lateral_rear_mps * lateral_rear_mps;
  const double dfront_dvy = front.slope_n_per_rad * cos_steer * vx / den_front;
  const double drear_dvy = rear.slope_n_per_rad * vx / den_rear;
  const double dfront_dvx = -front.slope_n_per_rad * cos_steer * lateral_front_mps / den_front;
  const double drear_dvx = -rear.slope_n_per_rad * lateral_rear_mps / den_rear;

  const double tire_mps2 = (front.force_n * cos_steer + rear.force_n) / mass_kg_;
  const double scale = 1.0 + x(kAyScale);
  LateralPrediction out;
  out.ay_mps2 = scale * tire_mps2 + x(kAyBias);
  out.jacobian(kVx) = scale * (dfront_dvx + drear_dvx) / mass_kg_;
  out.jacobian(kVy) = scale * (dfront_dvy + drear_dvy) / mass_kg_;
  out.jacobian(kAyBias) = 1.0;
  out.jacobian(kAyScale) = tire_mps2;
  out.jacobian(kFriction) =
      scale * (front.force_per_peak * load_front_n_ * cos_steer + rear.force_per_peak * load_rear_n_) /
      mass_kg_;
  out.jacobian(kCorneringScale) = scale *
                                  (front.force_per_stiffness_rad * stiffness_front_n_per_rad_ * cos_steer +
                                   rear.force_per_stiffness_rad * stiffness_rear_n_per_rad_) /
                                  mass_kg_;
  out.utilisation = std::max(front.utilisation, rear.utilisation);
  return out;
}

SpeedPrediction FusionModel::wheel_speed(const State& x, const Measurement& m, double steered_share) const {
  const double w = steered_share;
  SpeedPrediction out;
  if (w == 0.0) {  // vx itself: the paper's H1 (and no trigonometry per step)
    out.speed_mps = x(kVx);
    out.jacobian(kVx) = 1.0;
    return out;
  }
  const double cos_steer = std::cos(m.steer_rad);
  const double sin_steer = std::sin(m.steer_rad);
  out.speed_mps =
      (1.0 - w) * x(kVx) + w * (x(kVx) * cos_steer + (x(kVy) + front_m_ * m.yaw_rate_rad_s) * sin_steer);
  out.jacobian(kVx) = (1.0 - w) + w * cos_steer;
  out.jacobian(kVy) = w * sin_steer;
  return out;
}

double FusionModel::linear_lateral_velocity_mps(const Measurement& m, double vx_mps) const {
  const double cf = stiffness_front_n_per_rad_, cr = stiffness_rear_n_per_rad_;
  return (vx_mps * (cf * m.steer_rad - mass_kg_ * m.ay_mps2) -
          (cf * front_m_ - cr * rear_m_) * m.yaw_rate_rad_s) /
         (cf + cr);
}

double FusionModel::tire_lateral_accel_mps2(double vx_mps, double vy_mps, double yaw_rate_rad_s,
                                            double steer_rad, double friction, double cornering_scale) const {
  State x = State::Zero();
  x(kFriction) = friction;
  x(kCorneringScale) = cornering_scale;
  x(kVx) = vx_mps;
  x(kVy) = vy_mps;
  Measurement m;
  m.yaw_rate_rad_s = yaw_rate_rad_s;
  m.steer_rad = steer_rad;
  return lateral_accel(x, m).ay_mps2;
}

}  // namespace sideslip::fusion
