#include "sideslip/eval/stiffness_identification.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sideslip/error.hpp"
#include "sideslip/models/single_track.hpp"
#include "sideslip/signals/savitzky_golay.hpp"

namespace sideslip {
namespace {

// Least squares through the origin of F = −Cα α (equations in the header).
AxleStiffnessFit fit_through_origin(const std::vector<double>& slip_rad, const std::vector<double>& force_n) {
  double s_aa = 0.0, s_af = 0.0, s_ff = 0.0, max_abs_slip = 0.0;
  for (std::size_t i = 0; i < slip_rad.size(); ++i) {
    s_aa += slip_rad[i] * slip_rad[i];
    s_af += slip_rad[i] * force_n[i];
    s_ff += force_n[i] * force_n[i];
    max_abs_slip = std::max(max_abs_slip, std::abs(slip_rad[i]));
  }
  AxleStiffnessFit fit;
  fit.max_abs_slip_rad = max_abs_slip;
  if (!(s_aa > 0.0)) return fit;  // no slip at all: stiffness 0, rejected by the caller
  fit.stiffness_n_per_rad = -s_af / s_aa;
  double sse = 0.0;
  for (std::size_t i = 0; i < slip_rad.size(); ++i) {
    const double e = force_n[i] + fit.stiffness_n_per_rad * slip_rad[i];
    sse += e * e;
  }
  const auto n = static_cast<double>(slip_rad.size());
  fit.residual_rms_n = std::sqrt(sse / n);
  fit.standard_error_n_per_rad = std::sqrt(sse / (n - 1.0)) / std::sqrt(s_aa);
  fit.r_squared = s_ff > 0.0 ? 1.0 - sse / s_ff : 0.0;
  return fit;
}

void check_fit(const AxleStiffnessFit& fit, const char* axle, const std::string& source,
               const StiffnessIdentificationSettings& settings) {
  if (!(fit.stiffness_n_per_rad > 0.0)) {
    throw InputError(fmt::format(
        "{}: identify: the fitted {} cornering stiffness is {:.6g} N/rad, not positive (check the signs "
        "of vy, r, ay and the steer in the column map: ISO 8855, a left turn is positive)",
        source, axle, fit.stiffness_n_per_rad));
  }
  if (!(fit.r_squared >= settings.min_r_squared)) {
    throw InputError(
        fmt::format("{}: identify: the {} axle fit has R² {:.4f}, below the threshold {} "
                    "(--min-r-squared): the linear tyre does not explain the axle force here",
                    source, axle, fit.r_squared, settings.min_r_squared));
  }
}

}  // namespace

StiffnessIdentification identify_cornering_stiffnesses(const Trace& trace, double step_s,
                                                       const VehicleParams& vehicle,
                                                       const StiffnessIdentificationSettings& settings) {
  const std::string& source = trace.source;
  const std::size_t n = trace.size();
  if (trace.vy_mps.size() != n) {
    throw InputError(
        fmt::format("{}: identify: the log has no reference (vy or beta): nothing to fit", source));
  }
  StiffnessIdentification out;
  out.samples_total = n;
  out.derivative_half_width = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(settings.derivative_half_window_s / step_s)));
  const std::vector<double> yaw_accel =
      savitzky_golay_derivative(trace.yaw_rate_rad_s, step_s, out.derivative_half_width);

  std::size_t fast = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (trace.vx_mps[k] >= settings.min_speed_mps) {
      ++fast;
      out.peak_abs_ay_mps2 = std::max(out.peak_abs_ay_mps2, std::abs(trace.ay_mps2[k]));
    }
  }
  if (fast == 0) {
    throw InputError(fmt::format("{}: identify: no sample at vx >= {} m/s (--min-speed-mps) in {} samples",
                                 source, settings.min_speed_mps, n));
  }
  out.ay_limit_mps2 = settings.linear_ay_fraction * out.peak_abs_ay_mps2;

  const single_track::SingleTrackModel model(vehicle);
  std::vector<double> slip_front, slip_rear, force_front, force_rear;
  for (std::size_t k = 0; k < n; ++k) {
    const double vx = trace.vx_mps[k], ay = trace.ay_mps2[k], r = trace.yaw_rate_rad_s[k];
    const double delta = trace.steer_rad[k], vy = trace.vy_mps[k];
    if (!(vx >= settings.min_speed_mps) || !(std::abs(ay) < out.ay_limit_mps2) || std::isnan(yaw_accel[k]))
      continue;
    const single_track::AxleSlipAngles slip = model.slip_angles_rad(vx, vy, r, delta);
    const single_track::AxleForces force = model.forces_from_accelerations_n(ay, yaw_accel[k], delta);
    slip_front.push_back(slip.front_rad);
    slip_rear.push_back(slip.rear_rad);
    force_front.push_back(force.front_n);
    force_rear.push_back(force.rear_n);
  }
  out.samples_used = slip_front.size();
  const std::string range = fmt::format(
      "|ay| < {} x peak {:.3f} m/s2 = {:.3f} m/s2 (--linear-ay-fraction), vx >= {} m/s",
      settings.linear_ay_fraction, out.peak_abs_ay_mps2, out.ay_limit_mps2, settings.min_speed_mps);
  if (out.peak_abs_ay_mps2 == 0.0) {
    // No cornering at all: the linear range |ay| < fraction x 0 is empty by construction, not too narrow.
    throw InputError(fmt::format(
        "{}: identify: ay is 0 in all {} samples at vx >= {} m/s: a log without cornering has no axle "
        "force to fit",
        source, fast, settings.min_speed_mps));
  }
  if (out.samples_used == 0) {
    throw InputError(
        fmt::format("{}: identify: no sample in the linear range ({}) of {} samples", source, range, n));
  }
  if (out.samples_used < settings.min_samples) {
    throw InputError(
        fmt::format("{}: identify: {} samples in the linear range ({}), at least {} needed "
                    "(--min-samples)",
                    source, out.samples_used, range, settings.min_samples));
  }
  out.front = fit_through_origin(slip_front, force_front);
  out.rear = fit_through_origin(slip_rear, force_rear);
  check_fit(out.front, "front", source, settings);
  check_fit(out.rear, "rear", source, settings);
  return out;
}

}  // namespace sideslip
