#include "sideslip/estimators/kinematic_ekf.hpp"

#include <cmath>

#include "sideslip/estimators/estimator_settings_table.hpp"
#include "sideslip/estimators/kinematic_state.hpp"

namespace sideslip {

using kinematic::kVx;
using kinematic::kVy;

namespace {
// Columns of Γ1 / entries of w = [r_n, ax,n, ay,n].
constexpr int kYawRateNoise = 0;
constexpr int kAxNoise = 1;
constexpr int kAyNoise = 2;

Eigen::Matrix2d symmetrised(const Eigen::Matrix2d& p) { return 0.5 * (p + p.transpose()); }

// M_{k+1} = Φ P Φᵀ + Γ1 Q Γ1ᵀ (eq 21), entry by entry: Φ = [1 f; −f 1], Q diagonal, and Γ1's ax, ay
// columns are −T I. Symmetric by construction.
Eigen::Matrix2d predicted_covariance(const Eigen::Matrix2d& p, const Eigen::Matrix2d& phi,
                                     const Eigen::Matrix<double, 2, 3>& gamma1, const Eigen::Matrix3d& q) {
  const double f = phi(kVx, kVy);
  const double pxx = p(kVx, kVx), pxy = p(kVx, kVy), pyy = p(kVy, kVy);
  const double gx = gamma1(kVx, kYawRateNoise), gy = gamma1(kVy, kYawRateNoise);
  const double q_r = q(kYawRateNoise, kYawRateNoise);
  const double q_ax = q(kAxNoise, kAxNoise) * gamma1(kVx, kAxNoise) * gamma1(kVx, kAxNoise);
  const double q_ay = q(kAyNoise, kAyNoise) * gamma1(kVy, kAyNoise) * gamma1(kVy, kAyNoise);
  Eigen::Matrix2d m;
  m(kVx, kVx) = pxx + 2.0 * f * pxy + f * f * pyy + q_r * gx * gx + q_ax;
  m(kVx, kVy) = -f * pxx + (1.0 - f * f) * pxy + f * pyy + q_r * gx * gy;
  m(kVy, kVx) = m(kVx, kVy);
  m(kVy, kVy) = f * f * pxx - 2.0 * f * pxy + pyy + q_r * gy * gy + q_ay;
  return m;
}

void store_covariance(const Eigen::Matrix2d& p, Estimate& out) {
  out.covariance = {p(kVx, kVx), p(kVx, kVy), p(kVy, kVy)};
}
}  // namespace

EkfUpdate ekf_measurement_update(const Eigen::Matrix2d& m, double r) {
  // Eqs (22)-(23) with H = [1 0]: H M Hᵀ = M(vx, vx), M Hᵀ = column vx of M.
  EkfUpdate update;
  update.innovation_variance = m(kVx, kVx) + r;  // S
  update.valid = std::isfinite(update.innovation_variance) && update.innovation_variance > 0.0;
  if (!update.valid) {
    update.covariance = m;
    update.gain.setZero();
    return update;
  }
  const Eigen::Vector2d m_ht = m.col(kVx);
  update.gain = m_ht / update.innovation_variance;                      // M Hᵀ S⁻¹ (= P Hᵀ R⁻¹)
  update.covariance = symmetrised(m - update.gain * m_ht.transpose());  // M − M Hᵀ S⁻¹ H M
  return update;
}

Eigen::Matrix<double, 2, 3> ekf_noise_input(const Eigen::Vector2d& x, double t, EkfSettings::Gamma1 variant) {
  // Eq (20): physical [C] [−vy T, −T, 0; vx T, 0, −T]; printed: vx and vy swapped.
  const bool physical = variant == EkfSettings::Gamma1::kPhysical;
  const double first_row = physical ? -x(kVy) : -x(kVx);
  const double second_row = physical ? x(kVx) : x(kVy);
  Eigen::Matrix<double, 2, 3> gamma1;
  gamma1(kVx, kYawRateNoise) = first_row * t;
  gamma1(kVx, kAxNoise) = -t;
  gamma1(kVx, kAyNoise) = 0.0;
  gamma1(kVy, kYawRateNoise) = second_row * t;
  gamma1(kVy, kAxNoise) = 0.0;
  gamma1(kVy, kAyNoise) = -t;
  return gamma1;
}

Eigen::Matrix3d ekf_process_noise(const EkfSettings& s) {
  const double var_r = s.yaw_rate_noise_rad_s * s.yaw_rate_noise_rad_s;
  const double var_a = s.accel_noise_mps2 * s.accel_noise_mps2;
  return Eigen::Vector3d(var_r, var_a, var_a).asDiagonal();  // Q
}

KinematicEkf::KinematicEkf(const VehicleParams& vehicle, const EstimatorSettings& settings)
    : KinematicEstimator(vehicle, settings) {
  check_settings(ekf_settings_table(), settings.ekf, "estimators.ekf");
  process_noise_ = ekf_process_noise(settings.ekf);
  speed_variance_mps2_ = settings.ekf.speed_noise_mps * settings.ekf.speed_noise_mps;
}

void KinematicEkf::reset(const Measurement& first) {
  // [A] x̄_0 = [vx,t,0, 0], M_0 = P0.
  prior_state_ = start(first);
  const double sx = settings_.ekf.initial_vx_std_mps, sy = settings_.ekf.initial_vy_std_mps;
  prior_covariance_ << sx * sx, 0.0, 0.0, sy * sy;
  store_covariance(prior_covariance_, last_);
}

Estimate KinematicEkf::step(const Measurement& m) {
  // 1. Invalid sample: hold x̄ and M.
  if (is_fault(m)) return held_after_fault();
  // 2. Low speed: β = vy/vx is not formed; v̄x follows the measured speed, v̄y and M are held.
  if (below_min_speed(m)) {
    Estimate held = low_speed_estimate(m, prior_state_);
    store_covariance(prior_covariance_, held);
    return last_ = held;
  }
  Estimate out;
  const double r = m.yaw_rate_rad_s, t = settings_.period_s;
  const bool low_yaw = LowYawFallback::active(r, settings_.yaw_rate_threshold_rad_s);
  // 3. Measurement update (22)-(23), skipped while gated.
  const double innovation = m.speed_mps - prior_state_(kVx);  // y − H x̄
  const EkfUpdate update = ekf_measurement_update(prior_covariance_, speed_variance_mps2_);
  const bool apply_update = update.valid && !low_yaw;
  const Eigen::Matrix2d posterior_covariance = apply_update ? update.covariance : prior_covariance_;  // P_k
  const Eigen::Vector2d gain = apply_update ? update.gain : Eigen::Vector2d::Zero();                  // L_k
  // 4. x̂_k = x̄_k + L_k (y_k − H x̄_k), eq (24).
  const Eigen::Vector2d posterior_state = prior_state_ + gain * innovation;
  const bool literal = settings_.ekf.form == EkfSettings::Form::kLiteral;
  const Eigen::Vector2d& emitted = literal ? prior_state_ : posterior_state;
  out.vx_mps = emitted(kVx);
  out.vy_mps = emitted(kVy);
  out.beta_rad = sideslip_rad(emitted);
  if (low_yaw) out.gates.set(GateReason::kLowYawFallback);
  if (!update.valid) out.gates.set(GateReason::kBadVariance);
  Innovation& speed = out.innovation(InnovationKind::kSpeed);
  speed.value = innovation;
  speed.variance = update.innovation_variance;
  speed.status = apply_update ? Innovation::Status::kUsed : Innovation::Status::kRejected;
  out.gain = {gain(kVx), gain(kVy)};
  store_covariance(posterior_covariance, out);
  // σβ² of the emitted state with its covariance: P_k after the update, M_k for the literal form's x̄_k.
  const Eigen::Matrix2d& emitted_covariance = literal ? prior_covariance_ : posterior_covariance;
  if (emitted(kVx) >= settings_.min_speed_mps) {
    out.beta_variance_rad2 = sideslip_variance_rad2(emitted(kVx), emitted(kVy), emitted_covariance(kVx, kVx),
                                                    emitted_covariance(kVx, kVy), emitted_covariance(kVy, kVy));
  }
  // 5. Time update (21): x̄_{k+1} = Φ x̂ + Γ u (literal: Φ x̄ + Γ u + L e), M_{k+1} = Φ P Φᵀ + Γ1 Q Γ1ᵀ.
  const Eigen::Vector2d& linearisation_state = literal ? prior_state_ : posterior_state;
  const Eigen::Matrix2d phi = kinematic::transition(r, t);
  const Eigen::Matrix<double, 2, 3> gamma1 = ekf_noise_input(linearisation_state, t, settings_.ekf.gamma1);
  const Eigen::Vector2d input(m.ax_mps2, m.ay_mps2);
  Eigen::Vector2d next_state = literal ? Eigen::Vector2d(phi * prior_state_ + t * input + gain * innovation)
                                       : Eigen::Vector2d(phi * posterior_state + t * input);
  if (low_yaw) {
    // Eqs (25)-(26) [C]: vy from the physical fallback; vx without update or from the measured speed [A].
    next_state(kVy) = fallback_vy_mps(linearisation_state(kVy), m, out);
    next_state(kVx) = gated_vx_mps(next_state(kVx), m);
  }
  prior_state_ = next_state;
  prior_covariance_ = predicted_covariance(posterior_covariance, phi, gamma1, process_noise_);
  last_ = out;
  return out;
}

}  // namespace sideslip
