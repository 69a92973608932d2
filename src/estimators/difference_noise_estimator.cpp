#include "sideslip/estimators/difference_noise_estimator.hpp"

#include "sideslip/error.hpp"

namespace sideslip {

DifferenceNoiseEstimator::DifferenceNoiseEstimator(double initial_variance, double weight)
    : initial_variance_(initial_variance), weight_(weight), variance_(initial_variance) {
  if (!(initial_variance >= 0.0) || !(weight > 0.0 && weight <= 1.0)) {
    throw InputError("difference noise estimator: the variance must be >= 0 and the weight in (0, 1]");
  }
}

double DifferenceNoiseEstimator::add(double sample) {
  if (samples_ >= 2) {
    const double d = sample - 2.0 * previous_ + before_previous_;  // second difference
    variance_ += weight_ * (d * d / 6.0 - variance_);              // E[d²] = 6 σ² for white noise
  } else {
    ++samples_;
  }
  before_previous_ = previous_;
  previous_ = sample;
  return variance_;
}

void DifferenceNoiseEstimator::reset() {
  variance_ = initial_variance_;
  previous_ = 0.0;
  before_previous_ = 0.0;
  samples_ = 0;
}

}  // namespace sideslip
