#include "sideslip/eval/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "sideslip/estimators/consistency_monitor.hpp"
#include "sideslip/sensors/rng.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

std::vector<double> no_variance(std::size_t n) { return std::vector<double>(n, Estimate::kNaN); }

TEST(Metrics, StatisticsOfKnownErrors) {
  // Errors in degrees: -2, 1, 1, 4 → max 4, mean |e| 2, rms sqrt(22/4), bias 1.
  std::vector<double> e = {units::deg_to_rad(-2), units::deg_to_rad(1), units::deg_to_rad(1),
                           units::deg_to_rad(4)};
  const Metrics m =
      metrics_from_errors("x", e, no_variance(e.size()),
                          {.fallback_steps = 1, .gated_steps = 2, .fault_steps = 3, .steps = e.size()});
  EXPECT_EQ(m.estimator, "x");
  EXPECT_NEAR(m.max_abs_deg, 4.0, 1e-12);
  EXPECT_NEAR(m.mean_abs_deg, 2.0, 1e-12);
  EXPECT_NEAR(m.rms_deg, std::sqrt(22.0 / 4.0), 1e-12);
  EXPECT_NEAR(m.bias_deg, 1.0, 1e-12);
  // p95 of |e| = {1, 1, 2, 4}: rank 0.95 × 3 = 2.85 → 2 + 0.85 × (4 − 2).
  EXPECT_NEAR(m.p95_abs_deg, 3.7, 1e-12);
  EXPECT_EQ(m.counts.steps, 4u);
  EXPECT_TRUE(std::isnan(m.nees_mean)) << "no σβ, no score";
  EXPECT_TRUE(std::isnan(m.coverage_95));
  EXPECT_EQ(m.counts.fallback_steps, 1u);
  EXPECT_EQ(m.counts.gated_steps, 2u);
  EXPECT_EQ(m.counts.fault_steps, 3u);
}

TEST(Metrics, PercentileMatchesTypeSevenAndIsOrderFree) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);            // 1..100 reversed
  EXPECT_NEAR(percentile_in_place(v, 0.95), 95.05, 1e-12);  // numpy.percentile(range(1,101), 95)
  EXPECT_NEAR(percentile_in_place(v, 0.5), 50.5, 1e-12);
  EXPECT_EQ(percentile_in_place(v, 1.0), 100.0);
  EXPECT_EQ(percentile_in_place(v, 0.0), 1.0);
  std::vector<double> one = {3.0};
  EXPECT_EQ(percentile_in_place(one, 0.95), 3.0);
}

TEST(Metrics, InequalitiesBetweenTheStatisticsHold) {
  // |bias| ≤ mean|e| ≤ rms ≤ max and p95 ≤ max, for any errors (Jensen / Cauchy-Schwarz).
  std::vector<double> e;
  for (int i = 0; i < 500; ++i) e.push_back(0.01 * std::sin(0.37 * i) + 0.002 * std::cos(3.1 * i) + 0.001);
  const Metrics m = metrics_from_errors("x", e, no_variance(e.size()), {.steps = e.size()});
  EXPECT_LE(std::abs(m.bias_deg), m.mean_abs_deg);
  EXPECT_LE(m.mean_abs_deg, m.rms_deg);
  EXPECT_LE(m.rms_deg, m.max_abs_deg);
  EXPECT_LE(m.p95_abs_deg, m.max_abs_deg);
  EXPECT_GT(m.p95_abs_deg, m.mean_abs_deg);
}

TEST(Metrics, EmptyWindowGivesZeros) {
  std::vector<double> none;
  const Metrics m = metrics_from_errors("x", none, {}, {});
  EXPECT_EQ(m.counts.steps, 0u);
  EXPECT_EQ(m.max_abs_deg, 0.0);
}

TEST(Metrics, ErrorsMustMatchTheScoredSteps) {
  // One error per scored step: a count that disagrees is a caller's bug, not a metric.
  std::vector<double> e = {0.1, 0.2};
  EXPECT_THROW(metrics_from_errors("x", e, no_variance(2), {.steps = 3}), std::invalid_argument);
  EXPECT_THROW(metrics_from_errors("x", e, no_variance(3), {.steps = 2}), std::invalid_argument);
}

TEST(Metrics, EstimateOnlyKeepsEveryCount) {
  const StepCounts counts{.fallback_steps = 1,
                          .gated_steps = 2,
                          .fault_steps = 3,
                          .low_speed_steps = 4,
                          .reset_steps = 5,
                          .steps = 6};
  const Metrics m = metrics_without_reference("x", counts);
  EXPECT_FALSE(m.has_reference);
  EXPECT_EQ(m.counts, counts);
}

// Errors drawn as N(0, σk²) with the σk² the "estimator" states: e²/σ² is χ²₁ per step, so over n
// independent steps the NEES mean is χ²_n / n (expected 1) and the covered count Binomial(n, 0.95).
struct ConsistentDraw {
  std::vector<double> errors_rad, variances_rad2;
};
ConsistentDraw consistent_draw(std::size_t n, double stated_over_true) {
  Rng rng(derive_stream_seed(23, 0, 0));
  ConsistentDraw d;
  for (std::size_t k = 0; k < n; ++k) {
    const double sigma = 0.001 + 0.02 * static_cast<double>(k % 97) / 97.0;  // 0.06° .. 1.2°, varying
    d.errors_rad.push_back(sigma * rng.normal());
    d.variances_rad2.push_back(sigma * stated_over_true * sigma * stated_over_true);
  }
  return d;
}

TEST(Metrics, NeesAndCoverageOfAConsistentSigmaLieInTheirMonteCarloIntervals) {
  constexpr std::size_t n = 20000;
  ConsistentDraw d = consistent_draw(n, 1.0);
  const Metrics m = metrics_from_errors("x", d.errors_rad, d.variances_rad2, {.steps = n});
  // 99 % intervals: χ²_n quantiles / n for the NEES mean, the normal approximation of the binomial,
  // 0.95 ± 2.576 √(0.95 · 0.05 / n), for the coverage.
  const double nees_lo = chi_square_quantile(0.005, n) / n, nees_hi = chi_square_quantile(0.995, n) / n;
  const double cover_half = 2.5758 * std::sqrt(0.95 * 0.05 / n);
  EXPECT_GT(m.nees_mean, nees_lo);
  EXPECT_LT(m.nees_mean, nees_hi);
  EXPECT_NEAR(m.coverage_95, 0.95, cover_half);
  std::printf("consistent σ: NEES mean %.4f in [%.4f, %.4f], coverage %.4f in 0.95 ± %.4f\n", m.nees_mean,
              nees_lo, nees_hi, m.coverage_95, cover_half);
}

TEST(Metrics, AnOverconfidentSigmaShowsInBothScores) {
  // The estimator states half its true σ: NEES → 4, coverage → P(|z| ≤ 0.98) = 0.673.
  constexpr std::size_t n = 20000;
  ConsistentDraw d = consistent_draw(n, 0.5);
  const Metrics m = metrics_from_errors("x", d.errors_rad, d.variances_rad2, {.steps = n});
  EXPECT_NEAR(m.nees_mean, 4.0, 0.15);
  EXPECT_NEAR(m.coverage_95, 0.673, 0.015);
  EXPECT_GT(m.nees_mean, chi_square_quantile(0.995, n) / n);
}

TEST(Metrics, StepsWithoutSigmaAreLeftOutOfTheUncertaintyScores) {
  // Three steps with σ² = 1: e = 0, 1, 3 → NEES (0 + 1 + 9)/3, covered 2 of 3; NaN and 0 σ² do not count.
  std::vector<double> e = {0.0, 1.0, 3.0, 5.0, 7.0};
  const std::vector<double> variance = {1.0, 1.0, 1.0, Estimate::kNaN, 0.0};
  const Metrics m = metrics_from_errors("x", e, variance, {.steps = 5});
  EXPECT_NEAR(m.nees_mean, 10.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.coverage_95, 2.0 / 3.0, 1e-12);
}

}  // namespace
}  // namespace sideslip
