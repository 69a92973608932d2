#pragma once
// Test data for the fusion area: the Big SUV, and trajectories generated from the fusion filter's own
// model (fusion_model.hpp) with seeded noise, so that the filter's assumptions hold exactly.
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "sideslip/estimators/estimator_settings.hpp"
#include "sideslip/estimators/fusion_ekf.hpp"
#include "sideslip/estimators/fusion_model.hpp"
#include "sideslip/estimators/fusion_settings.hpp"
#include "sideslip/sensors/rng.hpp"
#include "sideslip/signals.hpp"
#include "sideslip/vehicle.hpp"
#include "support/big_suv_params.hpp"

namespace sideslip::test {

inline VehicleParams big_suv() { return sideslip::testing::big_suv_params(); }

// The steady-state road-wheel angle of the linear bicycle model for yaw rate r at speed vx:
// δ = r (L + K vx²)/vx, K = (m/L)(b/Cf − a/Cr) (understeer gradient, e.g. Rajamani 2012, §3.4).
inline double steady_steer_rad(const VehicleParams& v, double yaw_rate_rad_s, double vx_mps) {
  const double l = v.cg_to_front_axle_m + v.cg_to_rear_axle_m;
  const double k = v.mass_kg / l *
                   (v.cg_to_rear_axle_m / v.cornering_stiffness_front_n_per_rad -
                    v.cg_to_front_axle_m / v.cornering_stiffness_rear_n_per_rad);
  return yaw_rate_rad_s * (l + k * vx_mps * vx_mps) / vx_mps;
}

// The driver's inputs as functions of time: yaw rate (rad/s) and longitudinal acceleration (m/s²).
struct Profile {
  std::function<double(double)> yaw_rate_rad_s;
  std::function<double(double)> ax_mps2 = [](double) { return 0.0; };
};

// The rigid body taken wheel by wheel: a wheel centre at (x_i, y_i) from the CG moves at
// (vx − r y_i, vy + r x_i), and a free-rolling wheel turns at that velocity's component along its heading.
// The mean of an axle's two wheels, at x_i and ±half_track, both at one heading.
inline double axle_mean_rolling_speed(const fusion::State& x, double r, double xi, double half_track,
                                      double heading) {
  const auto rolling = [&](double yi) {
    return (x(fusion::kVx) - r * yi) * std::cos(heading) + (x(fusion::kVy) + r * xi) * std::sin(heading);
  };
  return 0.5 * (rolling(half_track) + rolling(-half_track));
}

// The mean rolling speed of the four wheels (δ at the front, 0 at the rear). Half track 0.8 m (it cancels
// in the mean).
inline double four_wheel_mean_speed(const VehicleParams& v, const fusion::State& x, double r, double steer) {
  return 0.5 * (axle_mean_rolling_speed(x, r, v.cg_to_front_axle_m, 0.8, steer) +
                axle_mean_rolling_speed(x, r, -v.cg_to_rear_axle_m, 0.8, 0.0));
}

struct Sample {
  fusion::State truth;  // [vx, vy, b, s, µ, k, g_y] at step k
  Measurement measurement;
};

struct GeneratorOptions {
  double duration_s = 10.0;
  double period_s = 0.04;
  double vx0_mps = 20.0;
  fusion::State initial = fusion::State::Zero();  // truth at t = 0 (vx from vx0, µ from truth_friction
                                                  // unless nonzero)
  bool noise = true;
  bool random_walks = true;            // b, s and µ follow the filter's random walks
  bool tire_model_error = true;        // ay = tire(x)/m + e, e as the filter's R2 assumes (else e = 0)
  double truth_friction = 0.85;        // initial µ of the truth's brush tire
  double truth_stiffness_scale = 1.0;  // truth's cornering stiffnesses / the nominal ones
  bool four_wheel_speed = false;       // speed: the four free-rolling wheels' mean (else vx)
  std::uint64_t seed = 1;
};

// Truth and sensors consistent with fusion_model.hpp: vx' = vx + T(ax + r vy), vy' = vy + T(ay + g_y − r vx),
// ay = tire(x)/m + e with Var((1+s) e) = R2(ρ) − σa², ay,m = (1 + s) ay + b + n_ay, r_m = r + n_r, etc.
inline std::vector<Sample> generate(const VehicleParams& vehicle, const FusionSettings& fs,
                                    const Profile& profile, const GeneratorOptions& o) {
  VehicleParams truth_vehicle = vehicle;
  truth_vehicle.cornering_stiffness_front_n_per_rad *= o.truth_stiffness_scale;
  truth_vehicle.cornering_stiffness_rear_n_per_rad *= o.truth_stiffness_scale;
  const fusion::FusionModel truth_tire(truth_vehicle);
  Rng rng(o.seed);
  auto n = [&](double sigma) { return o.noise ? sigma * rng.normal() : 0.0; };
  fusion::State x = o.initial;
  if (x(fusion::kVx) == 0.0) x(fusion::kVx) = o.vx0_mps;
  if (x(fusion::kFriction) == 0.0) x(fusion::kFriction) = o.truth_friction;
  if (x(fusion::kCorneringScale) == 0.0) x(fusion::kCorneringScale) = 1.0;
  std::vector<Sample> out;
  const int steps = static_cast<int>(std::lround(o.duration_s / o.period_s));
  out.reserve(steps);
  for (int k = 0; k < steps; ++k) {
    const double t = k * o.period_s;
    const double r = profile.yaw_rate_rad_s(t);
    const double ax = profile.ax_mps2(t);
    const double steer = steady_steer_rad(vehicle, r, x(fusion::kVx));
    fusion::State tire_state = x;
    tire_state(fusion::kAyBias) = 0.0;
    tire_state(fusion::kAyScale) = 0.0;
    Measurement probe;
    probe.yaw_rate_rad_s = r;
    probe.steer_rad = steer;
    const fusion::LateralPrediction lateral = truth_tire.lateral_accel(tire_state, probe);
    const double model_error_var =
        tire_model_variance_mps2(fs, lateral.utilisation) - fs.accel_noise_mps2 * fs.accel_noise_mps2;
    const double scale = 1.0 + x(fusion::kAyScale);
    const double ay =
        lateral.ay_mps2 + (o.tire_model_error ? n(std::sqrt(std::max(model_error_var, 0.0)) / scale) : 0.0);
    Sample s;
    s.truth = x;
    s.measurement.time_s = t;
    s.measurement.yaw_rate_rad_s = r + n(fs.yaw_rate_noise_rad_s);
    s.measurement.ax_mps2 = ax + n(fs.accel_noise_mps2);
    s.measurement.ay_mps2 = scale * ay + x(fusion::kAyBias) + n(fs.accel_noise_mps2);
    s.measurement.steer_rad = steer;
    s.measurement.speed_mps =
        (o.four_wheel_speed ? four_wheel_mean_speed(vehicle, x, r, steer) : x(fusion::kVx)) +
        n(fs.speed_noise_mps);
    out.push_back(s);
    fusion::State next = x;
    next(fusion::kVx) = x(fusion::kVx) + o.period_s * (ax + r * x(fusion::kVy));
    next(fusion::kVy) = x(fusion::kVy) + o.period_s * (ay + x(fusion::kRoadGravity) - r * x(fusion::kVx));
    if (o.random_walks) {
      next(fusion::kAyBias) += n(fs.bias_random_walk_mps2_sqrt_s * std::sqrt(o.period_s));
      next(fusion::kAyScale) += n(fs.scale_random_walk_sqrt_s * std::sqrt(o.period_s));
      next(fusion::kFriction) += n(fs.friction_random_walk_sqrt_s * std::sqrt(o.period_s));
      next(fusion::kCorneringScale) += n(fs.cornering_scale_random_walk_sqrt_s * std::sqrt(o.period_s));
    }
    x = next;
  }
  return out;
}

inline Measurement first_measurement(double speed_mps) {
  Measurement m;
  m.speed_mps = speed_mps;
  return m;
}

}  // namespace sideslip::test
