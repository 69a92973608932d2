#include "sideslip/estimators/kinematic_ukf.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>

#include "estimator_validation.hpp"
#include "sideslip/error.hpp"

namespace sideslip {
namespace {

constexpr int kVx = 0;  // state indices
constexpr int kVy = 1;
constexpr int kYawRateNoise = 2;  // augmented indices of w
constexpr int kAxNoise = 3;
constexpr int kAyNoise = 4;

using Augmented = Eigen::Matrix<double, 5, 1>;

// f(x, w) of eq (13) discretised (18)-(20): r = r_m − n_r, a = a_m − n_a inside v̇x = ax + r vy,
// v̇y = ay − r vx.
Eigen::Vector2d kinematic_step(const Augmented& z, const Measurement& m, double period_s) {
  const double r = m.yaw_rate_rad_s - z(kYawRateNoise);
  Eigen::Vector2d next;
  next(kVx) = z(kVx) + period_s * ((m.ax_mps2 - z(kAxNoise)) + r * z(kVy));
  next(kVy) = z(kVy) + period_s * ((m.ay_mps2 - z(kAyNoise)) - r * z(kVx));
  return next;
}

}  // namespace

UnscentedWeights unscented_weights(int dimension, const UkfSettings& s) {
  const double n = dimension;
  const double lambda = s.alpha * s.alpha * (n + s.kappa) - n;
  UnscentedWeights w;
  w.mean_center = lambda / (n + lambda);
  w.covariance_center = w.mean_center + 1.0 - s.alpha * s.alpha + s.beta;
  w.other = 1.0 / (2.0 * (n + lambda));
  w.spread = std::sqrt(n + lambda);
  return w;
}

KinematicUkf::KinematicUkf(const VehicleParams& vehicle, const EstimatorSettings& settings,
                           const UkfSettings& ukf)
    : settings_(settings), fallback_(vehicle) {
  // The paper EKF's noise settings are shared: the UKF is the same filter with another linearisation.
  detail::validate_common(vehicle, settings);
  detail::validate_ekf(settings.ekf);
  detail::require_positive(ukf.alpha, "estimators.ukf.alpha");
  detail::require_non_negative(ukf.beta, "estimators.ukf.beta");
  if (!(std::isfinite(ukf.kappa) && 2.0 + ukf.kappa > 0.0)) {
    throw InputError("key 'estimators.ukf.kappa': must be > -2 (n + κ > 0 for n = 2)");
  }
  state_weights_ = unscented_weights(2, ukf);
  augmented_weights_ = unscented_weights(kAugmentedSize, ukf);
  const double sr = settings.ekf.yaw_rate_noise_rad_s;
  const double sa = settings.ekf.accel_noise_mps2;
  input_noise_ = Eigen::Vector3d(sr * sr, sa * sa, sa * sa).asDiagonal();
  speed_variance_mps2_ = settings.ekf.speed_noise_mps * settings.ekf.speed_noise_mps;
}

void KinematicUkf::reset(const Measurement& first) {
  prior_state_ = Eigen::Vector2d(std::isfinite(first.speed_mps) ? std::max(first.speed_mps, 0.0) : 0.0, 0.0);
  prior_covariance_ = Eigen::Vector2d(settings_.ekf.initial_vx_std_mps * settings_.ekf.initial_vx_std_mps,
                                      settings_.ekf.initial_vy_std_mps * settings_.ekf.initial_vy_std_mps)
                          .asDiagonal();
  last_ = Estimate{};
  last_.vx_mps = prior_state_(kVx);
}

Estimate KinematicUkf::step(const Measurement& m) {
  // 1. Invalid input: hold.
  if (!detail::valid_sample(m)) {
    return detail::held_after_fault(last_);
  }
  Estimate out;
  // 2. Low speed: β = vy/vx is not formed.
  if (m.speed_mps < settings_.min_speed_mps) {
    prior_state_(kVx) = std::max(m.speed_mps, 0.0);
    out.vx_mps = prior_state_(kVx);
    out.vy_mps = prior_state_(kVy);
    out.gated = true;
    out.low_speed = true;
    out.covariance = {prior_covariance_(kVx, kVx), prior_covariance_(kVx, kVy), prior_covariance_(kVy, kVy)};
    last_ = out;
    return out;
  }

  Eigen::Vector2d x = prior_state_;
  Eigen::Matrix2d p = prior_covariance_;
  const bool gated = LowYawFallback::active(m.yaw_rate_rad_s, settings_.yaw_rate_threshold_rad_s);
  const double innovation = m.speed_mps - x(kVx);
  out.innovation = innovation;

  // 3. Measurement update from the sigma points of (x̄, M).
  Eigen::LLT<Eigen::Matrix2d> prior_root(p);
  if (prior_root.info() != Eigen::Success) {
    return detail::held_after_fault(last_);
  }
  {
    const UnscentedWeights& w = state_weights_;
    const Eigen::Matrix2d l = w.spread * prior_root.matrixL().toDenseMatrix();
    // y_i = H χ_i = χ_i(vx); deviations from the centre point keep the rounding small.
    double dy[4];
    Eigen::Vector2d dx[4];
    for (int i = 0; i < 2; ++i) {
      dx[2 * i] = l.col(i);
      dx[2 * i + 1] = -l.col(i);
    }
    double mean_dy = 0.0;
    for (int i = 0; i < 4; ++i) {
      dy[i] = dx[i](kVx);
      mean_dy += w.other * dy[i];
    }
    const double y_center = x(kVx);
    double s = w.covariance_center * mean_dy * mean_dy + speed_variance_mps2_;  // (y0 − ȳ)² = mean_dy²
    Eigen::Vector2d pxy = Eigen::Vector2d::Zero();
    Eigen::Vector2d mean_dx = Eigen::Vector2d::Zero();
    for (int i = 0; i < 4; ++i) mean_dx += w.other * dx[i];
    pxy += w.covariance_center * (-mean_dx) * (-mean_dy);
    for (int i = 0; i < 4; ++i) {
      s += w.other * (dy[i] - mean_dy) * (dy[i] - mean_dy);
      pxy += w.other * (dx[i] - mean_dx) * (dy[i] - mean_dy);
    }
    const double y_mean = y_center + mean_dy;
    out.innovation = m.speed_mps - y_mean;
    out.innovation_variance = s;
    if (!gated && s > 0.0 && std::isfinite(s)) {
      const Eigen::Vector2d k = pxy / s;  // K = Pxy S⁻¹
      x += k * out.innovation;
      p -= s * k * k.transpose();
      p = 0.5 * (p + p.transpose()).eval();
      out.gain = {k(kVx), k(kVy)};
    } else {
      out.gated = true;
      out.gain = {0.0, 0.0};
    }
  }
  out.fallback_active = gated;
  out.vx_mps = x(kVx);
  out.vy_mps = x(kVy);
  out.beta_rad = x(kVx) > 0.0 ? std::atan(x(kVy) / x(kVx)) : 0.0;
  out.covariance = {p(kVx, kVx), p(kVx, kVy), p(kVy, kVy)};

  // 4. Prediction through the augmented sigma points of ([x̂; 0], diag(P, Q)).
  Eigen::LLT<Eigen::Matrix2d> posterior_root(p);
  if (posterior_root.info() != Eigen::Success) {
    return detail::held_after_fault(last_);
  }
  const UnscentedWeights& w = augmented_weights_;
  Eigen::Matrix<double, kAugmentedSize, kAugmentedSize> root =
      Eigen::Matrix<double, kAugmentedSize, kAugmentedSize>::Zero();
  root.topLeftCorner<2, 2>() = posterior_root.matrixL().toDenseMatrix();
  root.bottomRightCorner<3, 3>() = input_noise_.diagonal().cwiseSqrt().asDiagonal();
  root *= w.spread;
  Augmented center = Augmented::Zero();
  center.head<2>() = x;
  const Eigen::Vector2d f_center = kinematic_step(center, m, settings_.period_s);
  Eigen::Vector2d deviation[2 * kAugmentedSize];
  Eigen::Vector2d mean_deviation = Eigen::Vector2d::Zero();
  for (int i = 0; i < kAugmentedSize; ++i) {
    deviation[2 * i] = kinematic_step(center + root.col(i), m, settings_.period_s) - f_center;
    deviation[2 * i + 1] = kinematic_step(center - root.col(i), m, settings_.period_s) - f_center;
  }
  for (const Eigen::Vector2d& d : deviation) mean_deviation += w.other * d;
  Eigen::Matrix2d m_next = w.covariance_center * mean_deviation * mean_deviation.transpose();
  for (const Eigen::Vector2d& d : deviation) {
    m_next += w.other * (d - mean_deviation) * (d - mean_deviation).transpose();
  }
  prior_state_ = f_center + mean_deviation;
  if (gated) {
    // Fallback (25)-(26) [C]: vy from the physical model (held when too slow for its discretisation);
    // vx by the kinematic row or the measured speed, as the EKF (settings.gated_speed) [A].
    if (m.speed_mps >= fallback_.min_usable_speed_mps(settings_.period_s)) {
      prior_state_(kVy) =
          fallback_.next_vy_mps(x(kVy), m.yaw_rate_rad_s, m.speed_mps, m.steer_rad, settings_.period_s);
    } else {
      prior_state_(kVy) = x(kVy);
      out.low_speed = true;
    }
    if (settings_.gated_speed == EstimatorSettings::GatedSpeed::kMeasured) prior_state_(kVx) = m.speed_mps;
  }
  prior_covariance_ = 0.5 * (m_next + m_next.transpose());
  if (!prior_state_.allFinite() || !prior_covariance_.allFinite()) {
    reset(m);
    out.fault = true;
  }
  last_ = out;
  return out;
}

}  // namespace sideslip
