#pragma once
// Error statistics of one estimator on one run, in degrees at the edge: e_k = β̂_k − β_k.
// The columns every output format writes are listed once, in eval/metric_columns.hpp.
#include <cstddef>
#include <limits>
#include <span>
#include <string>

#include "sideslip/signals.hpp"

namespace sideslip {

struct MetricsOptions {
  double settling_time_s = 0.0;  // samples with t − t0 < this are not scored (nor counted)
};

// The counted steps of one estimator on one run (after the settling window), carried as one record so
// that no count can be dropped between the runner and the results.
struct StepCounts {
  std::size_t fallback_steps = 0;
  std::size_t gated_steps = 0;
  std::size_t fault_steps = 0;
  std::size_t low_speed_steps = 0;  // below the estimator's minimum speed: state held
  std::size_t reset_steps = 0;      // a consistency monitor restarted the filter (fusion)
  std::size_t steps = 0;            // scored steps

  bool operator==(const StepCounts&) const = default;

  // Counts one scored step from its gate reasons (signals.hpp), the one definition of every count:
  // fallback, low_speed, fault, reset: that bit is set; gated: any bit but reset (GateMask::gated).
  void add(const GateMask& gates) {
    ++steps;
    fallback_steps += gates.fallback() ? 1 : 0;
    gated_steps += gates.gated() ? 1 : 0;
    fault_steps += gates.fault() ? 1 : 0;
    low_speed_steps += gates.low_speed() ? 1 : 0;
    reset_steps += gates.reset() ? 1 : 0;
  }
  // Every scored step held the estimate because its input was a fault or the speed below the
  // estimator's minimum: the errors then measure the held initial state, not an estimate. (An estimator
  // sets one of the two bits per step: a fault is returned before the speed is looked at.)
  bool every_step_invalid() const { return steps > 0 && fault_steps + low_speed_steps >= steps; }
};

struct Metrics {
  std::string estimator;      // Estimator::id()
  double max_abs_deg = 0.0;   // max |e|
  double mean_abs_deg = 0.0;  // mean |e| (the paper's "mean")
  double rms_deg = 0.0;       // sqrt(mean e²)
  double bias_deg = 0.0;      // mean e (signed)
  double p95_abs_deg = 0.0;   // 95th percentile of |e|, linear between order statistics
  // The estimator's own uncertainty, scored on the scored steps that carry a σβ (NaN: none does):
  double nees_mean = std::numeric_limits<double>::quiet_NaN();    // mean of e²/σβ² (1 when consistent)
  double coverage_95 = std::numeric_limits<double>::quiet_NaN();  // share with |e| ≤ 1.96 σβ (0.95)
  StepCounts counts;
  bool has_reference = true;  // false: a log without a reference, the error fields are not computed
};

// Percentile q ∈ [0, 1] of `values` (reordered in place), linear interpolation between the order
// statistics at rank q (n − 1) (Hyndman & Fan type 7, numpy's default). 0 for an empty span.
double percentile_in_place(std::span<double> values, double q);

// The step counts of a run without a reference (estimate-only): no error statistics.
Metrics metrics_without_reference(std::string estimator, const StepCounts& counts);

// Statistics from the scored errors (radians, β̂ − β), the σβ² the estimator reported on the same steps
// (rad²; NaN or ≤ 0 where it has none) and the step counts; `errors_rad` is reordered.
// counts.steps must equal errors_rad.size() and beta_variance_rad2.size(), one value per scored step
// (std::invalid_argument otherwise).
Metrics metrics_from_errors(std::string estimator, std::span<double> errors_rad,
                            std::span<const double> beta_variance_rad2, const StepCounts& counts);

// The normalised estimation error squared of a scalar, e²/σ², averaged over the steps with a σ² > 0:
// χ²₁ per step for a consistent estimator, so its mean over n independent steps is χ²_n / n, expected 1
// (Bar-Shalom, Li & Kirubarajan, "Estimation with Applications to Tracking and Navigation", 2001,
// §5.4.2). `coverage_95` is the share of those steps with |e| ≤ 1.96 σ, Φ(1.96) − Φ(−1.96) = 0.95 for a
// consistent Gaussian error (tested as e² ≤ 1.96² σ²). Both NaN when no step has a σ².
struct UncertaintyScore {
  double nees_mean = std::numeric_limits<double>::quiet_NaN();
  double coverage_95 = std::numeric_limits<double>::quiet_NaN();
  std::size_t steps = 0;  // steps with a σ
};
UncertaintyScore score_uncertainty(std::span<const double> errors, std::span<const double> variances);

}  // namespace sideslip
