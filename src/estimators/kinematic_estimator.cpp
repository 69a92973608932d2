#include "sideslip/estimators/kinematic_estimator.hpp"

#include <cmath>

#include "estimator_validation.hpp"
#include "sideslip/estimators/kinematic_state.hpp"

namespace sideslip {

using kinematic::kVx;
using kinematic::kVy;

KinematicEstimator::KinematicEstimator(const VehicleParams& vehicle, const EstimatorSettings& settings)
    : settings_(settings), fallback_(vehicle) {
  detail::validate_common(vehicle, settings);
}

Eigen::Vector2d KinematicEstimator::start(const Measurement& first) {
  // [A] x_0 = [vx,m,0, 0].
  const Eigen::Vector2d state(std::isfinite(first.speed_mps) ? first.speed_mps : 0.0, 0.0);
  last_ = Estimate{};
  last_.vx_mps = state(kVx);
  return state;
}

bool KinematicEstimator::is_fault(const Measurement& m) { return !detail::valid_sample(m); }

Estimate KinematicEstimator::held_after_fault() const { return detail::held_after_fault(last_); }

Estimate KinematicEstimator::low_speed_estimate(const Measurement& m, Eigen::Vector2d& state) const {
  state(kVx) = m.speed_mps;
  Estimate out;
  out.vx_mps = state(kVx);
  out.vy_mps = state(kVy);
  out.gates.set(GateReason::kLowSpeed);
  return out;
}

double KinematicEstimator::sideslip_rad(const Eigen::Vector2d& state) const {
  return state(kVx) >= settings_.min_speed_mps ? std::atan(state(kVy) / state(kVx)) : 0.0;
}

double KinematicEstimator::fallback_vy_mps(double vy_mps, const Measurement& m, Estimate& out) const {
  const double t = settings_.period_s;
  if (m.speed_mps >= fallback_.min_usable_speed_mps(t))
    return fallback_.next_vy_mps(vy_mps, m.yaw_rate_rad_s, m.speed_mps, m.steer_rad, t);
  out.gates.set(GateReason::kLowSpeed);  // [A] too slow for the discretised fallback: hold
  return vy_mps;
}

double KinematicEstimator::gated_vx_mps(double kinematic_vx_mps, const Measurement& m) const {
  return settings_.gated_speed == EstimatorSettings::GatedSpeed::kMeasured ? m.speed_mps : kinematic_vx_mps;
}

}  // namespace sideslip
