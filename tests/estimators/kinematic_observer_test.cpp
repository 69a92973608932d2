#include "sideslip/estimators/kinematic_observer.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "estimator_test_support.hpp"
#include "sideslip/estimators/kinematic_state.hpp"

namespace sideslip {
namespace {

using kinematic::kVx;
using kinematic::kVy;

TEST(FwGain, ClosedLoopHasTheDoublePoleAtMinusAlphaAbsRForBothSigns) {
  const Eigen::RowVector2d c(1.0, 0.0);
  for (const double alpha : {0.5, 1.0, 2.0}) {
    for (const double r : {-1.0, -0.3, -0.05, 0.05, 0.3, 1.0}) {
      const Eigen::Matrix2d closed = kinematic::system_matrix(r) - fw_gain(alpha, r) * c;
      const double pole = -alpha * std::abs(r);
      // Characteristic polynomial s² − tr s + det = (s − pole)².
      EXPECT_NEAR(closed.trace(), 2.0 * pole, 1e-12) << alpha << " " << r;
      EXPECT_NEAR(closed.determinant(), pole * pole, 1e-12) << alpha << " " << r;
      // A double pole with a single eigenvector: (A − LC − pole I)² = 0.
      const Eigen::Matrix2d shifted = closed - pole * Eigen::Matrix2d::Identity();
      EXPECT_LT((shifted * shifted).norm(), 1e-12);
    }
  }
}

TEST(FwGain, ThePrintedGainWouldBeUnstableForNegativeYawRate) {
  // The printed L = [2αr; (α²−1)r] gives tr(A − LC) = −2αr > 0 for r < 0; the corrected one does not.
  const double r = -0.4, alpha = 1.0;
  const Eigen::Vector2d printed(2.0 * alpha * r, (alpha * alpha - 1.0) * r);
  const Eigen::RowVector2d c(1.0, 0.0);
  EXPECT_GT((kinematic::system_matrix(r) - printed * c).trace(), 0.0);
  EXPECT_LT((kinematic::system_matrix(r) - fw_gain(alpha, r) * c).trace(), 0.0);
}

TEST(KinematicObserver, ConvergesOnAnExactlyConsistentTrajectory) {
  EstimatorSettings s;
  const test::KinematicTruth truth = test::circle_then_sinusoid(s.period_s, 60.0, 90.0);
  KinematicObserver observer(test::big_suv(), s);
  // The estimate starts at vy = 0 against vy = 0.5 m/s: a first error above 0.02 rad.
  test::expect_converges(observer, truth, 60.0, 0.02, 1e-6,
                         [](const Estimate& e) { ASSERT_FALSE(e.gates.fallback()); });
}

TEST(KinematicObserver, UsesThePhysicalFallbackBelowTheYawThreshold) {
  EstimatorSettings s;
  const VehicleParams v = test::big_suv();
  KinematicObserver observer(v, s);
  // ay is ignored by the fallback.
  Measurement m{.yaw_rate_rad_s = 0.5 * s.yaw_rate_threshold_rad_s,
                .ax_mps2 = 0.1,
                .ay_mps2 = 5.0,
                .steer_rad = 0.01,
                .speed_mps = 20.0};
  observer.reset(m);
  const Estimate first = observer.step(m);
  const Estimate second = observer.step(m);
  EXPECT_TRUE(first.gates.fallback());
  const LowYawFallback fallback(v);
  EXPECT_NEAR(second.vy_mps,
              fallback.next_vy_mps(first.vy_mps, m.yaw_rate_rad_s, m.speed_mps, m.steer_rad, s.period_s),
              1e-15);
  // vx keeps its kinematic equation by default: vx + T (r vy + ax + l1 e).
  EXPECT_NEAR(second.vx_mps,
              first.vx_mps + s.period_s * (m.yaw_rate_rad_s * first.vy_mps + m.ax_mps2 +
                                           first.gain[kVx] * first.innovation(InnovationKind::kSpeed).value),
              1e-12);
}

}  // namespace
}  // namespace sideslip
