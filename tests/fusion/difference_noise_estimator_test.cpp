// The difference-based noise estimator: exact on polynomials of degree 1, unbiased on white noise, and
// its arguments checked.
#include "sideslip/estimators/difference_noise_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sideslip/error.hpp"
#include "sideslip/sensors/rng.hpp"

namespace sideslip {
namespace {

// The second difference of a straight line is 0: with weight 1 the estimate is exactly 0 from the
// third sample on, whatever the slope and offset; before it, the initial variance.
TEST(DifferenceNoiseEstimator, IsZeroOnAStraightLine) {
  DifferenceNoiseEstimator estimator(0.25, 1.0);
  EXPECT_EQ(estimator.add(3.0), 0.25);
  EXPECT_EQ(estimator.add(3.5), 0.25);
  for (int k = 2; k < 10; ++k) EXPECT_EQ(estimator.add(3.0 + 0.5 * k), 0.0) << k;
}

// White noise of σ: E[d²]/6 = σ². Averaged over 40 000 samples (weight 1e-4, time constant 10⁴
// samples; the average of a correlated sequence with about 3 × 10⁴ independent terms ± 2 %), the
// estimate is within 6 % of σ², for two σ and on top of a slow sinusoid (whose T⁴ s̈² is negligible).
TEST(DifferenceNoiseEstimator, EstimatesTheVarianceOfWhiteNoise) {
  for (const double sigma : {0.06, 0.9}) {
    Rng rng(42);
    DifferenceNoiseEstimator estimator(sigma * sigma * 0.01, 1e-4);
    double estimate = 0.0;
    for (int k = 0; k < 40000; ++k) {
      const double t = 0.04 * k;
      estimate = estimator.add(2.0 * std::sin(2.0 * 3.141592653589793 * 0.25 * t) + sigma * rng.normal());
    }
    EXPECT_NEAR(estimate / (sigma * sigma), 1.0, 0.06) << "sigma " << sigma;
  }
}

TEST(DifferenceNoiseEstimator, ResetRestoresTheInitialVariance) {
  DifferenceNoiseEstimator estimator(0.5, 0.5);
  for (int k = 0; k < 5; ++k) estimator.add(k % 2 ? 1.0 : -1.0);
  EXPECT_GT(estimator.variance(), 0.5);
  estimator.reset();
  EXPECT_EQ(estimator.variance(), 0.5);
  EXPECT_EQ(estimator.add(7.0), 0.5);  // history cleared too: no difference with the old samples
  EXPECT_EQ(estimator.add(7.0), 0.5);
}

TEST(DifferenceNoiseEstimator, RejectsANegativeVarianceAndAWeightOutsideZeroOne) {
  EXPECT_THROW(DifferenceNoiseEstimator(-1.0, 0.5), InputError);
  EXPECT_THROW(DifferenceNoiseEstimator(1.0, 0.0), InputError);
  EXPECT_THROW(DifferenceNoiseEstimator(1.0, 1.5), InputError);
}

}  // namespace
}  // namespace sideslip
