#pragma once
// The white-noise level of a sampled signal, estimated online from its second differences, so that a
// filter can use the noise its sensors really have rather than the one it was told (fusion_ekf.hpp).
//
// For samples y_k = s(t_k) + n_k with n white, variance σ², and s smooth on the scale of the sample
// period, the second difference d_k = y_k − 2 y_{k−1} + y_{k−2} is ≈ n_k − 2 n_{k−1} + n_{k−2}, whose
// variance is (1 + 4 + 1) σ² = 6 σ²: so σ² ≈ E[d²] / 6. This is the difference-based variance
// estimator of Gasser, Sroka & Jennen-Steinmetz, "Residual variance and residual pattern in nonlinear
// regression", Biometrika 73(3), 1986 (pseudo-residuals from three consecutive points; equidistant
// design). The signal adds T⁴ s̈² to E[d²]: at 25 Hz a 10 m/s², 0.5 Hz slalom adds about (0.16 m/s²)²,
// less than the paper's accelerometer noise contributes (6 × 0.06²); the estimate errs towards more noise.
// E[d²] is averaged exponentially with time constant τ (weight T/τ per sample).
#include <cstddef>

namespace sideslip {

class DifferenceNoiseEstimator {
 public:
  // initial_variance: σ² before two samples have arrived; weight = T/τ in (0, 1].
  DifferenceNoiseEstimator(double initial_variance, double weight);

  // Adds a sample; returns the current variance estimate σ̂².
  double add(double sample);
  void reset();
  double variance() const { return variance_; }

 private:
  double initial_variance_;
  double weight_;
  double variance_;
  double previous_ = 0.0;         // y_{k−1}
  double before_previous_ = 0.0;  // y_{k−2}
  std::size_t samples_ = 0;
};

}  // namespace sideslip
