#pragma once
// The modified Farrelly & Wellstead kinematic observer, paper eqs (6)-(11).
//
// State x = [vx, vy] (m/s); inputs u = [ax,m, ay,m] (m/s²), r_m (rad/s), δ (rad); output y = vx,m, the
// measured (transmission) speed (m/s). Model (6)-(8): ẋ = A(r) x + u + L (y − C x), C = [1 0],
// β̂ = atan(v̂y / v̂x).
// Gain (9) corrected [C]: L = [2α|r|; (α²−1) r] puts the double pole of A − LC at −α|r| for either sign
// of r (the printed [2αr; (α²−1) r] is unstable for r < 0). α [A]: 1.
// Low yaw, |r| < r_th [A: 0.02 rad/s]: vy follows the physical fallback (10)-(11) [C] (LowYawFallback).
// [A] During the fallback v̂x keeps its observer equation (settings.gated_speed = kinematic, default) or
//     is set to the measured speed (gated_speed = measured).
//
// Update, step(m_k) (forward rectangular rule at T); steps 1-2 and the fallback are the kinematic
// estimators' own (kinematic_estimator.hpp):
//   1. A sample with a non-finite field: hold the state, flag fault.
//   2. vx,m < min_speed_mps: β̂ = 0, v̂x = vx,m, v̂y held (flag low_speed, gated).
//   3. Emit x̂_k; innovation e = y_k − v̂x,k.
//   4. |r_k| ≥ r_th: x̂_{k+1} = x̂_k + T (A(r_k) x̂_k + u_k + L_k e)                  (6)-(9)
//      |r_k| < r_th: v̂x as in 4 (or vx,m), v̂y,k+1 = v̂y,k + T (−vx,m r_k + ây,k)    (10)-(11)
//      [A] below LowYawFallback::min_usable_speed_mps the fallback is unstable at T: v̂y held, low_speed.
// Record: the speed innovation e (m/s, no variance; rejected during the fallback), gain = L_k; no σβ.
#include <Eigen/Core>
#include <string_view>

#include "sideslip/estimators/kinematic_estimator.hpp"

namespace sideslip {

// L of eq (9) [C].
Eigen::Vector2d fw_gain(double alpha, double yaw_rate_rad_s);

// The largest |r| the observer is fed (the valid-sample envelope, estimator_validation.hpp): 10 rad/s.
double fw_max_abs_yaw_rate_rad_s();
// Discrete-time stability of the gain (forward rectangular step of (6)-(9) at period T, r frozen): the
// error obeys e_{k+1} = (I + T (A(r) − L(r) C)) e_k, whose eigenvalues are the double 1 − T α |r| (the
// continuous double pole −α|r| of eq (9) mapped by z = 1 + T s). Inside the unit circle for every
// accepted |r| ≤ 10 rad/s iff 0 < α < 2 / (T · 10 rad/s). The bound, in 1 (α is dimensionless).
double fw_max_stable_alpha(double period_s);

class KinematicObserver final : public KinematicEstimator {
 public:
  // Throws InputError naming the setting (α, period, thresholds) or the vehicle key (fallback model).
  KinematicObserver(const VehicleParams& vehicle, const EstimatorSettings& settings);

  std::string_view id() const override { return "fw"; }
  void reset(const Measurement& first) override;
  Estimate step(const Measurement& m) override;

 private:
  Eigen::Vector2d state_ = Eigen::Vector2d::Zero();  // x̂ = [vx, vy]
};

}  // namespace sideslip
