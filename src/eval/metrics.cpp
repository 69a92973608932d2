#include "sideslip/eval/metrics.hpp"

#include <algorithm>
#include <cmath>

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

namespace {

// The step counts, the same with a reference or without.
Metrics counted(std::string estimator, std::size_t steps, std::size_t fallback_steps, std::size_t gated_steps,
                std::size_t fault_steps, std::size_t low_speed_steps, std::size_t reset_steps) {
  Metrics m;
  m.estimator = std::move(estimator);
  m.fallback_steps = fallback_steps;
  m.gated_steps = gated_steps;
  m.fault_steps = fault_steps;
  m.low_speed_steps = low_speed_steps;
  m.reset_steps = reset_steps;
  m.steps = steps;
  return m;
}

}  // namespace

Metrics metrics_without_reference(std::string estimator, std::size_t steps, std::size_t fallback_steps,
                                  std::size_t gated_steps, std::size_t fault_steps,
                                  std::size_t low_speed_steps, std::size_t reset_steps) {
  Metrics m = counted(std::move(estimator), steps, fallback_steps, gated_steps, fault_steps, low_speed_steps,
                      reset_steps);
  m.has_reference = false;
  return m;
}

Metrics metrics_from_errors(std::string estimator, std::span<double> errors_rad, std::size_t fallback_steps,
                            std::size_t gated_steps, std::size_t fault_steps, std::size_t low_speed_steps,
                            std::size_t reset_steps) {
  Metrics m = counted(std::move(estimator), errors_rad.size(), fallback_steps, gated_steps, fault_steps,
                      low_speed_steps, reset_steps);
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
