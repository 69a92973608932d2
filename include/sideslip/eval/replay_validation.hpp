#pragma once
// How closely a replayed drive follows the measured one (docs/validation.md, "The report"): for each
// compared signal the rms and max error, the normalised rms (rms error / rms of the measured signal),
// the coefficient of determination R² and the lag of the best cross-correlation.
#include <functional>
#include <string>
#include <vector>

#include "sideslip/signals.hpp"

namespace sideslip {

// One compared signal: its name in reports, its report unit and the factor from SI to it, its samples.
struct ReplaySignal {
  std::string name;
  std::string unit;
  double report_scale = 1.0;
  std::function<const std::vector<double>&(const Trace&)> samples;
};
// r, ay, β, vy: the one list the table, the JSON and the docs follow.
const std::vector<ReplaySignal>& replay_signals();

struct SignalAgreement {
  double rms_error = 0.0;       // √mean (s − m)², SI
  double max_abs_error = 0.0;   // max |s − m|, SI
  double normalised_rms = 0.0;  // rms_error / √mean m²
  double r_squared = 0.0;       // 1 − Σ (s − m)² / Σ (m − m̄)²
  double lag_s = 0.0;           // k·dt maximising the cross-covariance of s(t + k dt) with m(t); > 0: s lags
};

// The lags searched for the best cross-correlation: ±kMaxLag_s.
inline constexpr double kMaxLag_s = 1.0;

// simulated and measured on the same uniform grid of step dt_s (same length ≥ 2).
SignalAgreement signal_agreement(const std::vector<double>& simulated, const std::vector<double>& measured,
                                 double dt_s);

struct ReplayComparison {
  std::vector<double> time_s;            // the common grid: the simulated samples inside the measured span
  std::vector<SignalAgreement> signals;  // in replay_signals() order
};
// `measured` interpolated linearly at the simulated samples' times (the simulator's uniform output step).
ReplayComparison compare_replay(const Trace& simulated, const Trace& measured);

}  // namespace sideslip
