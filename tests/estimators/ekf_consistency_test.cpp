// Monte-Carlo consistency of the EKF: on a truth whose noise matches Q and R exactly, the run-averaged
// NEES must lie inside its 95% χ² interval (Bar-Shalom, Li & Kirubarajan, "Estimation with Applications to
// Tracking and Navigation", 2001, section 5.4.2).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>
#include <vector>

#include "estimator_test_support.hpp"
#include "sideslip/estimators/kinematic_ekf.hpp"
#include "sideslip/estimators/kinematic_state.hpp"
#include "sideslip/eval/metrics.hpp"
#include "sideslip/sensors/rng.hpp"

namespace sideslip {
namespace {

using kinematic::kVx;
using kinematic::kVy;

constexpr int kRuns = 300;
constexpr int kSteps = 250;  // 10 s at T = 0.04 s
constexpr std::uint64_t kBaseSeed = 2008;

// Wilson–Hilferty approximation of the χ²(ν) quantile for the standard normal quantile z.
double chi_square_quantile(double dof, double z) {
  const double c = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - c + z * std::sqrt(c), 3);
}

struct NeesAt {
  double middle = 0.0;  // step kSteps / 2
  double final = 0.0;   // step kSteps − 1
  // β̂ − β and the record's σβ² at the final step of every run (independent across runs).
  std::vector<double> beta_errors_rad, beta_variance_rad2;
};

// Truth: x_{k+1} = x_k + T (A(r_k) x_k + u_k) with the true r, u; x_0 ~ N([20, 0], P0). Measurements:
// r_m = r + r_n, u_m = u + u_n, y = vx + v with exactly the filter's Q and R. Then
// x_{k+1} = Φ(r_m) x + Γ u_m + Γ1(x) w holds exactly (the filter evaluates Γ1 at x̂ instead).
// truth_settings gives the noise levels of the truth, filter_settings those the filter assumes.
NeesAt mean_nees(const EstimatorSettings& truth_settings, const EstimatorSettings& filter_settings) {
  const double t = truth_settings.period_s;
  const EkfSettings& noise = truth_settings.ekf;
  NeesAt sum;
  for (int run = 0; run < kRuns; ++run) {
    Rng initial(derive_stream_seed(kBaseSeed, run, 0));
    Rng yaw_noise(derive_stream_seed(kBaseSeed, run, 1));
    Rng ax_noise(derive_stream_seed(kBaseSeed, run, 2));
    Rng ay_noise(derive_stream_seed(kBaseSeed, run, 3));
    Rng speed_noise(derive_stream_seed(kBaseSeed, run, 4));
    KinematicEkf ekf(test::big_suv(), filter_settings);
    Measurement prior;  // reset defines the prior mean x̄0 = [20, 0]
    prior.speed_mps = 20.0;
    ekf.reset(prior);
    Eigen::Vector2d x(20.0 + noise.initial_vx_std_mps * initial.normal(),
                      noise.initial_vy_std_mps * initial.normal());
    for (int k = 0; k < kSteps; ++k) {
      const double time = k * t;
      const double r = 0.4 + 0.2 * std::sin(0.5 * time);
      const double ax = 0.5 * std::sin(0.3 * time);
      const double ay = r * x(kVx) + 1.5 * std::sin(0.8 * time);
      Measurement m;
      m.time_s = time;
      m.yaw_rate_rad_s = r + noise.yaw_rate_noise_rad_s * yaw_noise.normal();
      m.ax_mps2 = ax + noise.accel_noise_mps2 * ax_noise.normal();
      m.ay_mps2 = ay + noise.accel_noise_mps2 * ay_noise.normal();
      m.speed_mps = x(kVx) + noise.speed_noise_mps * speed_noise.normal();
      const Estimate e = ekf.step(m);
      EXPECT_FALSE(e.gates.gated());
      Eigen::Matrix2d p;
      p << e.covariance[0], e.covariance[1], e.covariance[1], e.covariance[2];
      const Eigen::Vector2d error = Eigen::Vector2d(e.vx_mps, e.vy_mps) - x;
      const double nees = error.dot(p.inverse() * error);
      if (k == kSteps / 2) sum.middle += nees;
      if (k == kSteps - 1) {
        sum.final += nees;
        sum.beta_errors_rad.push_back(e.beta_rad - std::atan(x(kVy) / x(kVx)));
        sum.beta_variance_rad2.push_back(e.beta_variance_rad2);
      }
      x += t * (kinematic::system_matrix(r) * x + Eigen::Vector2d(ax, ay));
    }
  }
  sum.middle /= kRuns;
  sum.final /= kRuns;
  return sum;
}

// The 95% interval of the run-averaged NEES of a 2-state filter: χ²(2N) / N.
std::pair<double, double> nees_interval() {
  const double dof = 2.0 * kRuns;
  return {chi_square_quantile(dof, -1.959964) / kRuns, chi_square_quantile(dof, 1.959964) / kRuns};
}

TEST(EkfConsistency, MeanNeesLiesInsideIts95PercentInterval) {
  const EstimatorSettings s;
  const auto [lo, hi] = nees_interval();
  const NeesAt nees = mean_nees(s, s);
  RecordProperty("nees_middle", std::to_string(nees.middle));
  RecordProperty("nees_final", std::to_string(nees.final));
  EXPECT_GT(nees.middle, lo);
  EXPECT_LT(nees.middle, hi);
  EXPECT_GT(nees.final, lo);
  EXPECT_LT(nees.final, hi);
  std::printf("mean NEES over %d runs: %.3f (t = 5 s), %.3f (t = 10 s); 95%% interval [%.3f, %.3f]\n", kRuns,
              nees.middle, nees.final, lo, hi);
}

TEST(EkfConsistency, SideslipSigmaIsConsistentInTheScoredMetrics) {
  // σβ of the record (delta method on P) scored by nees_mean and coverage_95 over the runs' final steps:
  // on this exactly consistent linear-Gaussian truth (σβ ≈ 0.3° at 20 m/s, where atan is linear to
  // 1e-5 relative) the NEES mean is χ²_N / N and the covered count Binomial(N, 0.95), N = kRuns.
  const EstimatorSettings s;
  NeesAt nees = mean_nees(s, s);
  const Metrics m = metrics_from_errors("ekf", nees.beta_errors_rad, nees.beta_variance_rad2, {.steps = kRuns});
  const auto [lo, hi] =
      std::pair{chi_square_quantile(kRuns, -1.959964) / kRuns, chi_square_quantile(kRuns, 1.959964) / kRuns};
  const double cover_half = 1.959964 * std::sqrt(0.95 * 0.05 / kRuns);
  std::printf("beta: nees_mean %.3f in [%.3f, %.3f], coverage_95 %.3f in 0.95 ± %.3f\n", m.nees_mean, lo, hi,
              m.coverage_95, cover_half);
  EXPECT_GT(m.nees_mean, lo);
  EXPECT_LT(m.nees_mean, hi);
  EXPECT_NEAR(m.coverage_95, 0.95, cover_half);
  // And it can fail: the filter told 10× the sensor noise states a σβ far too wide (NEES below).
  EstimatorSettings pessimistic;
  pessimistic.ekf.yaw_rate_noise_rad_s *= 10.0;
  pessimistic.ekf.accel_noise_mps2 *= 10.0;
  NeesAt wide = mean_nees(s, pessimistic);
  const Metrics w = metrics_from_errors("ekf", wide.beta_errors_rad, wide.beta_variance_rad2, {.steps = kRuns});
  EXPECT_LT(w.nees_mean, lo);
}

TEST(EkfConsistency, OverstatedProcessNoiseIsDetected) {
  // The test can fail: a filter that assumes 10× the sensor noise is pessimistic, NEES below the interval.
  const EstimatorSettings truth;
  EstimatorSettings filter;
  filter.ekf.yaw_rate_noise_rad_s *= 10.0;
  filter.ekf.accel_noise_mps2 *= 10.0;
  const NeesAt nees = mean_nees(truth, filter);
  EXPECT_LT(nees.final, nees_interval().first);
}

TEST(EkfConsistency, PrintedGamma1IsInconsistentWithThePhysicalNoise) {
  // The printed eq (20) swaps vx and vy in Γ1: the yaw-gyro noise then enters vx with weight vx T
  // (≈ 40× too much at 20 m/s) and vy with weight vy T: the filter is no longer consistent.
  const EstimatorSettings truth;
  EstimatorSettings filter;
  filter.ekf.gamma1 = EkfSettings::Gamma1::kPrinted;
  const NeesAt nees = mean_nees(truth, filter);
  const auto [lo, hi] = nees_interval();
  std::printf("printed Γ1: mean NEES %.3f (t = 5 s), %.3f (t = 10 s); 95%% interval [%.3f, %.3f]\n",
              nees.middle, nees.final, lo, hi);
  EXPECT_TRUE(nees.final < lo || nees.final > hi);
}

}  // namespace
}  // namespace sideslip
