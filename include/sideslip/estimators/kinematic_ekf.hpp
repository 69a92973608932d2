#pragma once
// The proposed kinematic extended Kalman filter, paper eqs (12)-(26).
//
// State x = [vx, vy] (m/s); inputs u_m = [ax,m, ay,m] (m/s²) and r_m (rad/s), with the sensor noise
// w = [r_n, ax,n, ay,n] inside the model (12)-(14); output y = vx,t (m/s), the transmission speed, whose
// error Δvx is the measurement noise v, R = E[v²] = σv² (15)-(17) [A: σv = 0.1 m/s].
// Discrete model, forward rectangular rule at T (18)-(20):
//   x_{k+1} = Φ_k x_k + Γ u_k + Γ1,k w_k,   Φ_k = [1 r_k T; −r_k T 1],   Γ = T I,
//   Γ1,k = [ −vy,k T  −T  0 ; vx,k T  0  −T ]   (physical [C]; "printed" swaps vx and vy as eq 20 does)
// Q = diag(σr², σa², σa²) per sample (paper sensor noise: σr = 0.2 deg/s, σa = 0.06 m/s²).
//
// Filter (21)-(24) (docs/paper_equations.md, "Kinematic EKF"), the current-estimator form of Franklin,
// Powell & Workman (default), H = [1 0]; steps 1-2 and the fallback are the kinematic estimators' own
// (kinematic_estimator.hpp):
//   1. A sample with a non-finite field: hold x̄, M, flag fault.
//   2. vx,t < min_speed_mps: β̂ = 0, v̄x = vx,t, v̄y and M held (flag low_speed, gated).
//   3. S = H M_k Hᵀ + R (checked positive and finite, else no update: gated)
//      P_k = M_k − M_k Hᵀ S⁻¹ H M_k (kept symmetric),  L_k = P_k Hᵀ R⁻¹ = M_k Hᵀ S⁻¹        (22)-(23)
//      gated when |r_k| < r_th [C: |r|]: L_k = 0, P_k = M_k [A]
//   4. x̂_k = x̄_k + L_k (y_k − H x̄_k); emit β̂_k = atan(v̂y / v̂x)         (the correction part of 21)
//   5. x̄_{k+1} = Φ_k x̂_k + Γ u_k                                           (the prediction part of 21)
//      M_{k+1} = Φ_k P_k Φ_kᵀ + Γ1,k Q Γ1,kᵀ, Γ1,k at x̂_k                                        (24)
//      gated: v̄y,k+1 = v̂y,k + T (−vx,t,k r_k + ây,k), the fallback (25)-(26) [C]; v̄x by the kinematic
//      row without update (settings.gated_speed = kinematic, default [A]) or v̄x = vx,t (measured).
//      [A] below LowYawFallback::min_usable_speed_mps the fallback is unstable at T: v̄y held, low_speed.
// literal form: eq (21) as printed, one predictor equation: x̄_{k+1} = Φ_k x̄_k + Γ u_k + L_k (y_k − H x̄_k),
//   Γ1,k at x̄_k; the emitted estimate is x̄_k (differs from the two-step form by O(r T)).
// Initial state [A]: x̄_0 = [vx,t,0, 0], M_0 = P0 = diag(σ0x², σ0y²) (default 0.1² (m/s)² each).
// Record: the speed innovation y − H x̄ (m/s) and its variance S (rejected while gated), gain L_k,
// covariance P_k, σβ of the emitted state by the delta method (signals.hpp) with P_k (literal: M_k).
#include <Eigen/Core>
#include <string_view>

#include "sideslip/estimators/estimator_settings.hpp"
#include "sideslip/estimators/kinematic_estimator.hpp"

namespace sideslip {

// One measurement update with H = [1 0], eqs (22)-(23).
struct EkfUpdate {
  Eigen::Matrix2d covariance;        // P_k
  Eigen::Vector2d gain;              // L_k = P_k Hᵀ R⁻¹
  double innovation_variance = 0.0;  // S = H M Hᵀ + R
  bool valid = false;                // S positive and finite
};
EkfUpdate ekf_measurement_update(const Eigen::Matrix2d& prior_covariance, double speed_variance_mps2);

// Γ1,k of eq (20) at state x (physical [C] or printed).
Eigen::Matrix<double, 2, 3> ekf_noise_input(const Eigen::Vector2d& state, double period_s,
                                            EkfSettings::Gamma1 variant);

// Q = diag(σr², σa², σa²).
Eigen::Matrix3d ekf_process_noise(const EkfSettings& settings);

class KinematicEkf final : public KinematicEstimator {
 public:
  // Throws InputError naming the setting (noise levels, P0, period, thresholds) or the vehicle key.
  KinematicEkf(const VehicleParams& vehicle, const EstimatorSettings& settings);

  std::string_view id() const override { return "ekf"; }
  void reset(const Measurement& first) override;
  Estimate step(const Measurement& m) override;

 private:
  Eigen::Matrix3d process_noise_;                               // Q
  double speed_variance_mps2_;                                  // R
  Eigen::Vector2d prior_state_ = Eigen::Vector2d::Zero();       // x̄_k
  Eigen::Matrix2d prior_covariance_ = Eigen::Matrix2d::Zero();  // M_k
};

}  // namespace sideslip
