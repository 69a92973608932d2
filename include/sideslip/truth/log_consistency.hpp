#pragma once
// Does a log agree with itself? (issue 27, class 4.) A log whose units row lies (Vx in m/s under
// "km/h", a yaw rate in rad/s under "deg/s", accelerations in m/s² under "g", a steer in rad without a
// units row) or whose map points two signals at one column reads without an error, and the estimators
// are then scored on a contradiction. These checks compare the signals with each other through
// kinematics that hold for any car, each with a stated band that every shipped log passes
// (tests/truth/log_consistency_test.cpp, docs/hardening.md):
//   wheels:  mean wheel speed ω·r_w (or the logged linear wheel speeds) against Vx; median ratio over
//            the samples above 5 m/s, within [1/1.25, 1.25] (wheel slip is a few per cent)
//   ay:      ay against r·vx (ay = v̇y + r vx, ISO 8855; v̇y averages out): least-squares gain over the
//            samples with |r vx| or |ay| ≥ 1 m/s², within [0.6, 1.6]
//   ax:      ax against v̇x − r vy (differences over ±0.25 s): least-squares gain over the samples
//            with |v̇x − r vy| ≥ 1 m/s², within [0.6, 1.6]
//   steer:   δ against the kinematic (Ackermann) angle r·L/vx in mild driving (|ay| ≤ 4 m/s²,
//            r·L/vx ≥ 0.5°): least-squares gain within [0.25, 8] (understeer raises it by 1 + K vx²)
//   sizes:   the 99th percentile of |ax|, |ay| ≤ 30 m/s², |r| ≤ 3 rad/s, |δ| ≤ 45°, vx ≤ 120 m/s
//   columns: no two of Vx, yaw rate, ax, ay, steer hold the same non-constant series
// A check needs at least kMinSamples samples that qualify, else it is skipped (a straight-line log has
// no r·vx to compare ay with). A finding names the signals and, when the disagreement is one of the
// usual unit factors (3.6, g, 180/π, −1), the likely mistake.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sideslip/formats/input_limits.hpp"
#include "sideslip/sensors/sensor_model.hpp"
#include "sideslip/signals.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip {

inline constexpr std::size_t kMinConsistencySamples = 10;

// The figures the checks compare with their bands (nullopt: too few qualifying samples).
struct LogConsistencyFigures {
  std::optional<double> wheel_over_vx;         // median (mean wheel speed) / vx
  bool wheel_from_spin = false;                // the wheel speeds are ω · wheel_radius_m
  std::optional<double> ay_over_r_vx;          // least-squares gain of ay on r·vx
  std::optional<double> ax_over_dvx_dt;        // least-squares gain of ax on v̇x − r vy
  std::optional<double> steer_over_kinematic;  // least-squares gain of δ on r·L/vx, mild driving
  double p99_abs_ax_mps2 = 0.0, p99_abs_ay_mps2 = 0.0, p99_abs_yaw_rate_rad_s = 0.0;
  double p99_abs_steer_rad = 0.0, p99_vx_mps = 0.0;
};
LogConsistencyFigures log_consistency_figures(const Trace& log, const VehicleParams& vehicle);

// One line per failed check: "<signals>: <figure> (expected <band>): <likely mistake>".
std::vector<std::string> log_consistency_findings(const Trace& log, const VehicleParams& vehicle);

// Settings plausible in form but not in size: a sensor latency above 1 s (40 s where 40 ms was meant),
// a sample-time jitter σ above 0.1 s. Each names its key.
std::vector<std::string> sensor_settings_findings(const SensorSettings& sensors);

// The findings about `source` under `mode`: warning lines for stderr ("sideslip: warning: <source>:
// <finding> (input.consistency: strict refuses it)\n"), or with kStrict an InputError naming the
// source and the first finding.
std::vector<std::string> consistency_warnings(const std::vector<std::string>& findings,
                                              InputLimits::Consistency mode, const std::string& source);

}  // namespace sideslip
