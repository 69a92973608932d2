#include "sideslip/eval/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sideslip/units.hpp"

namespace sideslip {

double percentile_in_place(std::span<double> values, double q) {
  if (values.empty()) return 0.0;
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(lo), values.end());
  const double below = values[lo];
  if (lo + 1 >= values.size()) return below;
  // The next order statistic is the minimum of the upper part after nth_element.
  const double above = *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lo) + 1, values.end());
  return below + (rank - static_cast<double>(lo)) * (above - below);
}

Metrics metrics_without_reference(std::string estimator, const StepCounts& counts) {
  Metrics m;
  m.estimator = std::move(estimator);
  m.counts = counts;
  m.has_reference = false;
  return m;
}

UncertaintyScore score_uncertainty(std::span<const double> errors, std::span<const double> variances) {
  UncertaintyScore score;
  double nees_sum = 0.0;
  std::size_t covered = 0;
  // 1.96 = Φ⁻¹(0.975): the two-sided 95 % interval of a normal error, |e| ≤ 1.96 σ ⇔ e² ≤ 1.96² σ².
  constexpr double kZ95 = 1.959963984540054;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    const double variance = variances[k];
    if (!(variance > 0.0) || !std::isfinite(variance)) continue;
    const double squared = errors[k] * errors[k];
    nees_sum += squared / variance;
    covered += squared <= kZ95 * kZ95 * variance ? 1 : 0;
    ++score.steps;
  }
  if (score.steps == 0) return score;
  score.nees_mean = nees_sum / static_cast<double>(score.steps);
  score.coverage_95 = static_cast<double>(covered) / static_cast<double>(score.steps);
  return score;
}

Metrics metrics_from_errors(std::string estimator, std::span<double> errors_rad,
                            std::span<const double> beta_variance_rad2, const StepCounts& counts) {
  if (counts.steps != errors_rad.size() || beta_variance_rad2.size() != errors_rad.size()) {
    throw std::invalid_argument(
        fmt::format("metrics_from_errors: {} errors and {} variances for {} scored steps",
                    errors_rad.size(), beta_variance_rad2.size(), counts.steps));
  }
  Metrics m;
  m.estimator = std::move(estimator);
  m.counts = counts;
  const UncertaintyScore uncertainty = score_uncertainty(errors_rad, beta_variance_rad2);  // before reordering
  m.nees_mean = uncertainty.nees_mean;
  m.coverage_95 = uncertainty.coverage_95;
  if (errors_rad.empty()) return m;
  double sum = 0.0, sum_abs = 0.0, sum_sq = 0.0, max_abs = 0.0;
  for (double& e : errors_rad) {
    e = units::rad_to_deg(e);
    sum += e;
    sum_abs += std::abs(e);
    sum_sq += e * e;
    max_abs = std::max(max_abs, std::abs(e));
  }
  const auto n = static_cast<double>(errors_rad.size());
  m.max_abs_deg = max_abs;
  m.mean_abs_deg = sum_abs / n;
  m.rms_deg = std::sqrt(sum_sq / n);
  m.bias_deg = sum / n;
  for (double& e : errors_rad) e = std::abs(e);
  m.p95_abs_deg = percentile_in_place(errors_rad, 0.95);
  return m;
}

}  // namespace sideslip
