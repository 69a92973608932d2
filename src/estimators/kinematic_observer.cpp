#include "sideslip/estimators/kinematic_observer.hpp"

#include <cmath>

#include "estimator_validation.hpp"  // the envelope bound of |r|
#include "sideslip/estimators/kinematic_state.hpp"

namespace sideslip {

using kinematic::kVx;
using kinematic::kVy;

Eigen::Vector2d fw_gain(double alpha, double yaw_rate_rad_s) {
  // Eq (9) [C]: |r| in the vx row keeps the double pole at −α|r| for r of both signs.
  return {2.0 * alpha * std::abs(yaw_rate_rad_s), (alpha * alpha - 1.0) * yaw_rate_rad_s};
}

double fw_max_abs_yaw_rate_rad_s() { return detail::kMaxAbsYawRate_rad_s; }

double fw_max_stable_alpha(double period_s) { return 2.0 / (period_s * fw_max_abs_yaw_rate_rad_s()); }

KinematicObserver::KinematicObserver(const VehicleParams& vehicle, const EstimatorSettings& settings)
    : KinematicEstimator(vehicle, settings) {
  check_settings(fw_settings_table(), settings.fw, "estimators.fw");
  // |1 − T α |r|| < 1 for every accepted |r| (header): the gain must not destabilise the discrete observer.
  const double alpha = settings.fw.alpha, t = settings.period_s, limit = fw_max_stable_alpha(t);
  if (!(alpha < limit)) {
    throw InputError(fmt::format(
        "key 'estimators.fw.alpha': {} makes the observer unstable at T = {} s: its discrete error "
        "eigenvalue 1 - T alpha |r| leaves the unit circle for |r| >= {:.4g} rad/s (stable for every "
        "|r| <= {} rad/s only when alpha < 2 / (T * {} rad/s) = {:.4g})",
        alpha, t, 2.0 / (t * alpha), fw_max_abs_yaw_rate_rad_s(), fw_max_abs_yaw_rate_rad_s(), limit));
  }
}

void KinematicObserver::reset(const Measurement& first) { state_ = start(first); }

Estimate KinematicObserver::step(const Measurement& m) {
  // 1. Invalid sample: hold. 2. Low speed: β not formed, v̂x = vx,m, v̂y held.
  if (is_fault(m)) return held_after_fault();
  if (below_min_speed(m)) return last_ = low_speed_estimate(m, state_);
  // 3. Emit x̂_k; innovation against the measured speed (C = [1 0]).
  Estimate out;
  out.vx_mps = state_(kVx);
  out.vy_mps = state_(kVy);
  out.beta_rad = sideslip_rad(state_);
  const double innovation = m.speed_mps - state_(kVx);
  const Eigen::Vector2d gain = fw_gain(settings_.fw.alpha, m.yaw_rate_rad_s);  // L
  // The speed innovation (no variance: an observer has no covariance); rejected while the fallback
  // replaces the v̂y equation it would correct.
  Innovation& speed = out.innovation(InnovationKind::kSpeed);
  speed.value = innovation;
  speed.status = Innovation::Status::kUsed;
  out.gain = {gain(kVx), gain(kVy)};
  // 4. Forward rectangular step of (6)-(8): ẋ = A(r) x + u + L e.
  const double r = m.yaw_rate_rad_s, t = settings_.period_s;
  const double vx_next = state_(kVx) + t * (r * state_(kVy) + m.ax_mps2 + gain(kVx) * innovation);
  double vy_next = state_(kVy) + t * (-r * state_(kVx) + m.ay_mps2 + gain(kVy) * innovation);
  if (LowYawFallback::active(r, settings_.yaw_rate_threshold_rad_s)) {
    // Eqs (10)-(11) [C]: vy from the physical model while the kinematics cannot observe it.
    out.gates.set(GateReason::kLowYawFallback);
    speed.status = Innovation::Status::kRejected;
    vy_next = fallback_vy_mps(state_(kVy), m, out);
    state_(kVx) = gated_vx_mps(vx_next, m);
  } else {
    state_(kVx) = vx_next;
  }
  state_(kVy) = vy_next;
  last_ = out;
  return out;
}

}  // namespace sideslip
