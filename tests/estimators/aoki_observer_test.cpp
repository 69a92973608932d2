#include "sideslip/estimators/aoki_observer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "estimator_test_support.hpp"

namespace sideslip {
namespace {

std::array<double, 2> sorted_real_eigenvalues(const Eigen::Matrix2d& m) {
  Eigen::EigenSolver<Eigen::Matrix2d> solver(m);
  const auto ev = solver.eigenvalues();
  EXPECT_NEAR(ev(0).imag(), 0.0, 1e-9);
  EXPECT_NEAR(ev(1).imag(), 0.0, 1e-9);
  std::array<double, 2> out{ev(0).real(), ev(1).real()};
  std::sort(out.begin(), out.end());
  return out;
}

TEST(AokiGain, GeneralGainPlacesThePolesExactlyForUnequalStiffnesses) {
  const VehicleParams v = test::big_suv();
  ASSERT_NE(v.cornering_stiffness_front_n_per_rad, v.cornering_stiffness_rear_n_per_rad);
  for (const auto& [p1, p2] : {std::pair{-10.0, -12.0}, std::pair{-5.0, -20.0}}) {
    AokiSettings s;
    s.pole1_per_s = p1;
    s.pole2_per_s = p2;
    for (double vx = 10.0; vx <= 40.0; vx += 1.0) {
      const AokiModel model = aoki_model(v, vx);
      const Eigen::Matrix2d closed = model.a - aoki_gain(v, s, vx) * model.c;
      const auto ev = sorted_real_eigenvalues(closed);
      const double lo = std::min(p1, p2), hi = std::max(p1, p2);
      EXPECT_NEAR(ev[0], lo, 1e-9 * std::abs(lo)) << "vx " << vx;
      EXPECT_NEAR(ev[1], hi, 1e-9 * std::abs(hi)) << "vx " << vx;
    }
  }
}

TEST(AokiGain, PrintedGainMissesThePolesForUnequalStiffnesses) {
  // Why the general form exists: the printed eq (5) is exact only for Cf = Cr.
  const VehicleParams v = test::big_suv();
  AokiSettings s;
  s.gain = AokiSettings::Gain::kPrinted;
  const AokiModel model = aoki_model(v, 25.0);
  const auto ev = sorted_real_eigenvalues(model.a - aoki_gain(v, s, 25.0) * model.c);
  EXPECT_GT(std::abs(ev[0] + 12.0) + std::abs(ev[1] + 10.0), 0.1);
}

TEST(AokiGain, PrintedEqualsGeneralWhenAxleStiffnessesAreEqual) {
  // Printed (5) reads Cαf per tire: with Cf = Cr = 2 Cαf the two forms must coincide.
  VehicleParams v = test::big_suv();
  v.cornering_stiffness_rear_n_per_rad = v.cornering_stiffness_front_n_per_rad;
  AokiSettings general, printed;
  printed.gain = AokiSettings::Gain::kPrinted;
  for (double vx = 10.0; vx <= 40.0; vx += 5.0) {
    const Eigen::Matrix2d lg = aoki_gain(v, general, vx), lp = aoki_gain(v, printed, vx);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) EXPECT_NEAR(lp(i, j), lg(i, j), 1e-12 * std::abs(lg(i, j))) << i << j;
  }
}

TEST(AokiGain, BetaRowDoesNotDependOnTheTrueTireStiffness) {
  // With the gain designed from nominal stiffnesses, the β row of A_b − L_b C_b and of B_b − L_b D_b
  // must not change when the model's stiffnesses change (low µ): β̇ = ay/vx − r̂ + l12 (r − r̂). The only
  // tire term left in that row is the designed gain element l12, applied to the yaw-rate innovation.
  const VehicleParams nominal = test::big_suv();
  const AokiSettings s;
  for (double vx = 10.0; vx <= 40.0; vx += 10.0) {
    const Eigen::Matrix2d gain = aoki_gain(nominal, s, vx);
    const AokiModel ref = aoki_model(nominal, vx);
    const Eigen::Matrix2d closed_ref = ref.a - gain * ref.c;
    EXPECT_NEAR(closed_ref(aoki::kBeta, aoki::kBeta), 0.0, 1e-12);
    EXPECT_NEAR(closed_ref(aoki::kBeta, aoki::kYawRate), -1.0 - gain(aoki::kBeta, aoki::kR), 1e-12);
    for (const double scale_front : {0.3, 0.6, 1.4}) {
      for (const double scale_rear : {0.25, 0.7, 1.2}) {
        VehicleParams changed = nominal;
        changed.cornering_stiffness_front_n_per_rad *= scale_front;
        changed.cornering_stiffness_rear_n_per_rad *= scale_rear;
        const AokiModel model = aoki_model(changed, vx);
        const Eigen::Matrix2d closed = model.a - gain * model.c;
        const Eigen::Vector2d input = model.b - gain * model.d;
        EXPECT_NEAR(closed(aoki::kBeta, aoki::kBeta), closed_ref(aoki::kBeta, aoki::kBeta), 1e-12);
        EXPECT_NEAR(closed(aoki::kBeta, aoki::kYawRate), closed_ref(aoki::kBeta, aoki::kYawRate), 1e-12);
        EXPECT_NEAR(input(aoki::kBeta), 0.0, 1e-12);
      }
    }
  }
}

TEST(AokiObserver, ConvergesOnATrajectoryOfItsOwnLinearModel) {
  // The observer error obeys e_{k+1} = (I + T(A_b − L_b C_b)) e_k on its own model's trajectory.
  double max_late_error = 0.0;
  test::run_aoki_on_its_own_model(test::big_suv(), EstimatorSettings{},
                                  [&](const Measurement& m, double beta, const Estimate& e) {
                                    ASSERT_FALSE(e.gates.fault());
                                    EXPECT_DOUBLE_EQ(e.vx_mps, m.speed_mps);
                                    EXPECT_NEAR(e.vy_mps, m.speed_mps * std::tan(e.beta_rad), 1e-12);
                                    if (m.time_s >= 4.0)
                                      max_late_error = std::max(max_late_error, std::abs(e.beta_rad - beta));
                                  });
  EXPECT_LT(max_late_error, 1e-6);
}

TEST(AokiObserver, StepMatchesTheForwardRectangularRuleOfTheReferenceMatrices) {
  // x̂_{k+1} = x̂_k + T (A_b x̂_k + B_b δ_k + L_b (y_k − C_b x̂_k − D_b δ_k)), matrices at the measured speed.
  const VehicleParams v = test::big_suv();
  for (const auto gain_form : {AokiSettings::Gain::kGeneral, AokiSettings::Gain::kPrinted}) {
    EstimatorSettings s;
    s.aoki.gain = gain_form;
    AokiObserver observer(v, s);
    Measurement m;
    m.yaw_rate_rad_s = 0.2;
    m.speed_mps = 15.0;
    observer.reset(m);
    Eigen::Vector2d x(0.0, 0.2);
    for (const double vx : {3.5, 8.0, 15.0, 27.3, 45.0, 60.0}) {
      m.speed_mps = vx;
      m.ay_mps2 = 3.0;
      m.yaw_rate_rad_s = 0.25;
      m.steer_rad = 0.03;
      const Estimate e = observer.step(m);
      EXPECT_NEAR(e.beta_rad, x(aoki::kBeta), 1e-12 * std::max(1.0, std::abs(x(aoki::kBeta))));
      const AokiModel model = aoki_model(v, vx);
      const Eigen::Matrix2d gain = aoki_gain(v, s.aoki, vx);
      const Eigen::Vector2d innovation =
          Eigen::Vector2d(m.ay_mps2, m.yaw_rate_rad_s) - model.c * x - model.d * m.steer_rad;
      EXPECT_NEAR(e.innovation(InnovationKind::kLateralAccel).value, innovation(aoki::kAy),
                  1e-12 * std::abs(innovation(aoki::kAy)));
      EXPECT_NEAR(e.gain[0], gain(aoki::kBeta, aoki::kAy), 1e-12 * std::abs(gain(aoki::kBeta, aoki::kAy)));
      EXPECT_NEAR(e.gain[1], gain(aoki::kYawRate, aoki::kAy),
                  1e-12 * std::abs(gain(aoki::kYawRate, aoki::kAy)));
      x += s.period_s * (model.a * x + model.b * m.steer_rad + gain * innovation);
    }
    const Estimate last = observer.step(m);
    EXPECT_NEAR(last.beta_rad, x(aoki::kBeta), 1e-12 * std::abs(x(aoki::kBeta)));
  }
}

TEST(AokiObserver, HoldsItsEstimateBelowTheMinimumSpeed) {
  EstimatorSettings s;
  AokiObserver observer(test::big_suv(), s);
  Measurement m{.yaw_rate_rad_s = 0.1, .ay_mps2 = 2.0, .steer_rad = 0.02, .speed_mps = 20.0};
  observer.reset(m);
  for (int k = 0; k < 10; ++k) observer.step(m);
  const Estimate moving = observer.step(m);
  m.speed_mps = 0.5 * s.aoki.min_speed_mps;
  const Estimate slow1 = observer.step(m);
  const Estimate slow2 = observer.step(m);
  EXPECT_TRUE(slow1.gates.low_speed());
  EXPECT_DOUBLE_EQ(slow1.beta_rad, slow2.beta_rad);
  EXPECT_NE(moving.beta_rad, 0.0);
}

}  // namespace
}  // namespace sideslip
