// σβ² by the delta method (signals.hpp, sideslip_variance_rad2) against the spread of atan(vy/vx) over a
// Monte Carlo sample of (vx, vy) ~ N(x̂, P): for a P small against |x̂| the first-order propagation is
// exact to O(σ²/|x̂|²).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sideslip/signals.hpp"

namespace sideslip {
namespace {

TEST(SideslipVariance, DeltaMethodMatchesTheMonteCarloSpreadOfAtan) {
  const double vx = 20.0, vy = 1.5;
  const double pxx = 0.04, pxy = 0.01, pyy = 0.09;  // σvx 0.2 m/s, σvy 0.3 m/s, correlation 1/6
  // Cholesky factor of P to draw correlated samples.
  const double l11 = std::sqrt(pxx), l21 = pxy / l11, l22 = std::sqrt(pyy - l21 * l21);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z1 = n01(rng), z2 = n01(rng);
    const double beta = std::atan2(vy + l21 * z1 + l22 * z2, vx + l11 * z1);
    sum += beta;
    sum2 += beta * beta;
  }
  const double mean = sum / n;
  const double sample_variance = sum2 / n - mean * mean;
  // The sample variance's own standard error is σ²·√(2/n) ≈ 0.32 % of σ²; the linearisation error is of
  // order σ²/|x̂|² ≈ 0.04 %. 2 % covers both with a wide margin and still fails a wrong gradient.
  EXPECT_NEAR(sideslip_variance_rad2(vx, vy, pxx, pxy, pyy), sample_variance, 0.02 * sample_variance);
}

TEST(SideslipVariance, IsNaNWhereItIsUndefined) {
  EXPECT_TRUE(std::isnan(sideslip_variance_rad2(0.0, 0.0, 1.0, 0.0, 1.0)));   // β undefined at rest
  EXPECT_TRUE(std::isnan(sideslip_variance_rad2(20.0, 0.0, 1.0, 0.0, -1.0)));  // not positive semi-definite
}

TEST(SideslipVariance, OnTheXAxisItIsTheLateralVarianceOverTheSpeedSquared) {
  // At vy = 0: ∇β = [0, 1/vx], so σβ² = σvy² / vx² whatever pxx and pxy are.
  EXPECT_DOUBLE_EQ(sideslip_variance_rad2(25.0, 0.0, 3.0, 0.7, 0.25), 0.25 / (25.0 * 25.0));
}

}  // namespace
}  // namespace sideslip
