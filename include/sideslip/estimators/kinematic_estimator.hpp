#pragma once
// What the modified F&W observer (kinematic_observer.hpp) and the kinematic EKF (kinematic_ekf.hpp)
// share, written once: the state x = [vx, vy] of kinematic_state.hpp started at [vx,m,0, 0], the low-yaw
// fallback (low_yaw_fallback.hpp), the record layout (the speed innovation), and the gates of their
// update:
//   1. A sample with a non-finite field: hold the state, flag fault (estimator_validation.hpp).
//   2. vx,m < min_speed_mps: β̂ = 0, v̂x = vx,m, v̂y held (flag low_speed, gated).
//   |r| < r_th: v̂y from the fallback (10)-(11), (25)-(26) [C], held below its usable speed [A] (flag
//   low_speed); v̂x by the kinematic row (gated_speed = kinematic) or vx,m (measured) [A].
#include <Eigen/Core>

#include "sideslip/estimators/estimator.hpp"
#include "sideslip/estimators/estimator_settings.hpp"
#include "sideslip/estimators/low_yaw_fallback.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip {

class KinematicEstimator : public Estimator {
 public:
  RecordLayout record_layout() const final { return {.innovations = {true, false, false}, .states = {}}; }

 protected:
  // Throws InputError naming the common setting (period, thresholds) or the vehicle key.
  KinematicEstimator(const VehicleParams& vehicle, const EstimatorSettings& settings);

  // x_0 = [vx,m,0, 0] (vx 0 when the first speed is not finite); last_ becomes its record.
  Eigen::Vector2d start(const Measurement& first);
  // Step 1: whether m is a sample to hold (invalid), and the record repeated for it.
  static bool is_fault(const Measurement& m);
  Estimate held_after_fault() const;
  // Step 2: whether β is not formed at this measured speed, and the record: v̂x = vx,m set in `state`.
  bool below_min_speed(const Measurement& m) const { return m.speed_mps < settings_.min_speed_mps; }
  Estimate low_speed_estimate(const Measurement& m, Eigen::Vector2d& state) const;
  // β̂ = atan(v̂y / v̂x) of an emitted state, 0 when v̂x < min_speed_mps.
  double sideslip_rad(const Eigen::Vector2d& state) const;
  // While the fallback is active: v̂y,k+1 from v̂y,k by eqs (25)-(26), or v̂y,k below the fallback's
  // usable speed (then `out` is flagged low_speed); and v̂x,k+1 from its kinematic value.
  double fallback_vy_mps(double vy_mps, const Measurement& m, Estimate& out) const;
  double gated_vx_mps(double kinematic_vx_mps, const Measurement& m) const;

  EstimatorSettings settings_;
  LowYawFallback fallback_;
  Estimate last_{};
};

}  // namespace sideslip
