#pragma once
// Fitting the two axle cornering stiffnesses of the single-track model to a log with a reference
// sideslip (docs/identification.md).
//
// Axle forces from the lateral and yaw balances of the single-track model (models/single_track.hpp;
// Rajamani, Vehicle Dynamics and Control, 2nd ed., section 2.3, before the small-angle step; the front
// force acts along the steered wheel):
//   m ay = Fyf cos δ + Fyr,   Iz ṙ = a Fyf cos δ − b Fyr
//   ⇒ Fyf cos δ = (b m ay + Iz ṙ) / (a + b),   Fyr = (a m ay − Iz ṙ) / (a + b),
// ṙ from a centred Savitzky-Golay derivative (signals/savitzky_golay.hpp). Slip angles from the
// reference vy and the measured r, δ, vx (same section):
//   αf = atan((vy + a r) / vx) − δ,   αr = atan((vy − b r) / vx),
// and the linear tyre Fy = −Cα α, fitted per axle by least squares through the origin on the linear-range
// samples (|ay| below a fraction of the peak |ay|, vx above a minimum):
//   Cα = −Σ α F / Σ α²,   SSE = Σ (F + Cα α)²,   s² = SSE / (n − 1),   se(Cα) = s / √(Σ α²),
//   R² = 1 − SSE / Σ F² (the uncentred R² of a model without intercept, as R's summary.lm reports it).
#include <cstddef>
#include <string>

#include "sideslip/signals.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip {

struct StiffnessIdentificationSettings {
  // Linear range: |ay| < fraction × peak |ay| of the window. 0.4: on a log driven to the limit the peak
  // |ay| is near µ g, and up to 40 % of the friction a Magic Formula tyre's secant stiffness stays within
  // a few percent of its slope at zero slip (docs/identification.md#how-far-off-it-is: the measured bias).
  double linear_ay_fraction = 0.4;
  // Below this speed the slip angles atan(…/vx) amplify the errors of vy and r (and estimators stop).
  double min_speed_mps = 5.0;
  // Fewer linear-range samples than this is an error.
  std::size_t min_samples = 100;
  // A fit below this R² (either axle) is an error: the linear tyre explains less than half of the axle
  // force about the origin, the stiffness would be the noise's more than the tyre's. A reference that
  // does not belong to the log gives R² near 0; measured laps 0.7, simulated logs above 0.99
  // (docs/identification.md).
  double min_r_squared = 0.5;
  // Half width of the derivative window of ṙ, in seconds (rounded to whole samples, at least one): the
  // smoothing biases ṙ (−0.57 % on the stiffness at 0.1 s, −0.05 % at 0.03 s on the exact linear
  // bicycle file), the noise of a measured r is divided by √(Σ j²) (R² of the REVS laps: 0.685 at
  // 0.01 s, 0.712 at 0.03 s, no gain above).
  double derivative_half_window_s = 0.03;
};

struct AxleStiffnessFit {
  double stiffness_n_per_rad = 0.0;       // Cα
  double standard_error_n_per_rad = 0.0;  // se(Cα) above
  double r_squared = 0.0;
  double residual_rms_n = 0.0;    // √(SSE / n)
  double max_abs_slip_rad = 0.0;  // the largest |α| among the samples used
};

struct StiffnessIdentification {
  AxleStiffnessFit front, rear;
  std::size_t samples_total = 0;          // samples of the trace
  std::size_t samples_used = 0;           // linear-range samples the fits use (the same for both axles)
  double peak_abs_ay_mps2 = 0.0;          // over the samples at vx ≥ min_speed_mps
  double ay_limit_mps2 = 0.0;             // linear_ay_fraction × peak
  std::size_t derivative_half_width = 0;  // M of the Savitzky-Golay window, in samples
};

// `trace` must be uniformly sampled at `step_s` (signals/resample.hpp makes it so) and carry the
// reference vy. InputError naming trace.source: no sample above the minimum speed, no or too few
// linear-range samples (the count and the threshold), a stiffness that is not positive, or R² below
// settings.min_r_squared.
StiffnessIdentification identify_cornering_stiffnesses(const Trace& trace, double step_s,
                                                       const VehicleParams& vehicle,
                                                       const StiffnessIdentificationSettings& settings);

}  // namespace sideslip
