#include "sideslip/estimators/kinematic_ekf.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "estimator_test_support.hpp"
#include "sideslip/estimators/kinematic_state.hpp"
#include "sideslip/sensors/rng.hpp"

namespace sideslip {
namespace {

using kinematic::kVx;
using kinematic::kVy;

Eigen::Matrix2d covariance_of(const Estimate& e) {
  Eigen::Matrix2d p;
  p << e.covariance[0], e.covariance[1], e.covariance[1], e.covariance[2];
  return p;
}

TEST(EkfMeasurementUpdate, InformationFormGainEqualsInnovationFormGain) {
  // P Hᵀ R⁻¹ = M Hᵀ (H M Hᵀ + R)⁻¹ for any SPD prior M (matrix inversion lemma).
  Rng rng(11);
  const Eigen::RowVector2d h(1.0, 0.0);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Matrix2d root;
    root << rng.normal(), rng.normal(), rng.normal(), rng.normal();
    const Eigen::Matrix2d m = root * root.transpose() + 1e-3 * Eigen::Matrix2d::Identity();
    const double r = 0.01 + 0.1 * rng.uniform_open();
    const EkfUpdate u = ekf_measurement_update(m, r);
    ASSERT_TRUE(u.valid);
    const Eigen::Vector2d information_gain = u.covariance * h.transpose() / r;
    const Eigen::Vector2d innovation_gain = m * h.transpose() / (h * m * h.transpose() + r);
    EXPECT_LT((information_gain - innovation_gain).norm(), 1e-10 * innovation_gain.norm());
    EXPECT_LT((u.gain - innovation_gain).norm(), 1e-12 * innovation_gain.norm());
    EXPECT_DOUBLE_EQ(u.covariance(0, 1), u.covariance(1, 0));
    // P = (M⁻¹ + Hᵀ R⁻¹ H)⁻¹, the information form.
    const Eigen::Matrix2d information = (m.inverse() + h.transpose() * h / r).inverse();
    EXPECT_LT((u.covariance - information).norm(), 1e-9 * information.norm());
  }
}

TEST(EkfMeasurementUpdate, RejectsANonPositiveOrNonFiniteInnovationVariance) {
  Eigen::Matrix2d m = Eigen::Matrix2d::Identity();
  m(kVx, kVx) = -1.0;
  EXPECT_FALSE(ekf_measurement_update(m, 0.01).valid);
  m(kVx, kVx) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(ekf_measurement_update(m, 0.01).valid);
}

// The stabilising solution of M = Φ M (I + G M)⁻¹ Φᵀ + W, G = Hᵀ R⁻¹ H, by the structured doubling
// algorithm (Chu, Fan, Lin & Wang 2004), a method independent of the filter's recursion.
Eigen::Matrix2d riccati_fixed_point(const Eigen::Matrix2d& phi, const Eigen::Matrix2d& w, double r) {
  Eigen::Matrix2d a = phi.transpose(), g = Eigen::Matrix2d::Zero(), x = w;
  g(kVx, kVx) = 1.0 / r;
  for (int i = 0; i < 60; ++i) {
    const Eigen::Matrix2d inv = (Eigen::Matrix2d::Identity() + g * x).inverse();
    const Eigen::Matrix2d a_next = a * inv * a;
    const Eigen::Matrix2d g_next = g + a * inv * g * a.transpose();
    const Eigen::Matrix2d x_next = x + a.transpose() * x * inv * a;
    a = a_next;
    g = g_next;
    x = x_next;
  }
  return x;
}

TEST(KinematicEkf, CovarianceConvergesToTheRiccatiFixedPoint) {
  // Constant r and speed, vy = 0 (ax = 0, ay = r vx): noise-free and started exactly, so x̂ = x and
  // Γ1(x̂) is constant; P_k must reach P* = M* − M* Hᵀ (H M* Hᵀ + R)⁻¹ H M*.
  EstimatorSettings s;
  const double r = 0.3, vx = 20.0;
  KinematicEkf ekf(test::big_suv(), s);
  Measurement m;
  m.yaw_rate_rad_s = r;
  m.speed_mps = vx;
  m.ay_mps2 = r * vx;
  ekf.reset(m);
  Estimate e;
  for (int k = 0; k < 5000; ++k) {
    m.time_s = k * s.period_s;
    e = ekf.step(m);
  }
  ASSERT_NEAR(e.vy_mps, 0.0, 1e-12);
  const Eigen::Matrix2d phi = kinematic::transition(r, s.period_s);
  const auto gamma1 = ekf_noise_input(Eigen::Vector2d(vx, 0.0), s.period_s, s.ekf.gamma1);
  const Eigen::Matrix2d w = gamma1 * ekf_process_noise(s.ekf) * gamma1.transpose();
  const double var_v = s.ekf.speed_noise_mps * s.ekf.speed_noise_mps;
  const Eigen::Matrix2d m_star = riccati_fixed_point(phi, w, var_v);
  // The fixed point really is one of the predictor Riccati equation.
  const Eigen::Matrix2d p_star = m_star - m_star.col(kVx) * m_star.row(kVx) / (m_star(kVx, kVx) + var_v);
  EXPECT_LT((phi * p_star * phi.transpose() + w - m_star).norm(), 1e-12 * m_star.norm());
  EXPECT_LT((covariance_of(e) - p_star).norm(), 1e-9 * p_star.norm());
}

TEST(KinematicEkf, OneStepRecomputedByHand) {
  EstimatorSettings s;
  KinematicEkf ekf(test::big_suv(), s);
  const Measurement m0{.yaw_rate_rad_s = 0.2, .ax_mps2 = 0.3, .ay_mps2 = 3.1, .speed_mps = 15.0};
  ekf.reset(m0);
  const Estimate e0 = ekf.step(m0);
  Measurement m1 = m0;
  m1.speed_mps = 15.2;
  m1.yaw_rate_rad_s = 0.25;
  const Estimate e1 = ekf.step(m1);

  const double t = s.period_s, var_v = 0.1 * 0.1, var0 = 0.1 * 0.1;
  const double var_r = std::pow(0.2 * M_PI / 180.0, 2), var_a = 0.06 * 0.06;
  // Step 0: x̄0 = [15, 0], M0 = diag(var0, var0); innovation 0.
  const double s0 = var0 + var_v;
  EXPECT_DOUBLE_EQ(e0.innovation(InnovationKind::kSpeed).variance, s0);
  EXPECT_DOUBLE_EQ(e0.innovation(InnovationKind::kSpeed).value, 0.0);
  const double p0_xx = var0 - var0 * var0 / s0, p0_yy = var0, p0_xy = 0.0;
  EXPECT_NEAR(e0.covariance[0], p0_xx, 1e-18);
  EXPECT_NEAR(e0.gain[0], var0 / s0, 1e-15);
  EXPECT_NEAR(e0.gain[0], p0_xx / var_v, 1e-12);
  const double vx0 = 15.0, vy0 = 0.0;
  // Prediction: x̄1 = Φ x̂0 + T u0.
  const double vx1 = vx0 + t * (0.2 * vy0 + 0.3), vy1 = vy0 + t * (-0.2 * vx0 + 3.1);
  // M1 = Φ P0 Φᵀ + Γ1 Q Γ1ᵀ, Γ1 = [−vy T, −T, 0; vx T, 0, −T] at x̂0.
  const double f = 0.2 * t;  // Φ = [1 f; −f 1]
  const double m_xx = p0_xx + 2 * f * p0_xy + f * f * p0_yy + vy0 * vy0 * t * t * var_r + t * t * var_a;
  const double m_xy = -f * p0_xx + (1 - f * f) * p0_xy + f * p0_yy - vy0 * vx0 * t * t * var_r;
  const double m_yy = f * f * p0_xx - 2 * f * p0_xy + p0_yy + vx0 * vx0 * t * t * var_r + t * t * var_a;
  // Step 1 update by hand.
  const double s1 = m_xx + var_v, innovation = 15.2 - vx1;
  EXPECT_NEAR(e1.innovation(InnovationKind::kSpeed).value, innovation, 1e-12);
  EXPECT_NEAR(e1.innovation(InnovationKind::kSpeed).variance, s1, 1e-15);
  EXPECT_NEAR(e1.gain[0], m_xx / s1, 1e-12);
  EXPECT_NEAR(e1.gain[1], m_xy / s1, 1e-12);
  EXPECT_NEAR(e1.vx_mps, vx1 + m_xx / s1 * innovation, 1e-12);
  EXPECT_NEAR(e1.vy_mps, vy1 + m_xy / s1 * innovation, 1e-12);
  EXPECT_NEAR(e1.beta_rad, std::atan(e1.vy_mps / e1.vx_mps), 1e-15);
  EXPECT_NEAR(e1.covariance[0], m_xx - m_xx * m_xx / s1, 1e-15);
  EXPECT_NEAR(e1.covariance[1], m_xy - m_xx * m_xy / s1, 1e-15);
  EXPECT_NEAR(e1.covariance[2], m_yy - m_xy * m_xy / s1, 1e-15);
}

TEST(KinematicEkf, ConvergesOnAnExactlyConsistentTrajectory) {
  for (const auto form : {EkfSettings::Form::kCurrentEstimator, EkfSettings::Form::kLiteral}) {
    EstimatorSettings s;
    s.ekf.form = form;
    const test::KinematicTruth truth = test::circle_then_sinusoid(s.period_s, 60.0, 90.0);
    KinematicEkf ekf(test::big_suv(), s);
    SCOPED_TRACE(::testing::Message() << "form " << static_cast<int>(form));
    test::expect_converges(ekf, truth, 60.0, 0.02, 1e-6, [](const Estimate& e) {
      ASSERT_FALSE(e.gates.gated());
      // P stays symmetric positive definite.
      const Eigen::Matrix2d p = covariance_of(e);
      ASSERT_GT(p(kVx, kVx), 0.0);
      ASSERT_GT(p.determinant(), 0.0);
    });
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
  }
}

TEST(KinematicEkf, GatedStepSkipsTheUpdateAndIntegratesTheFallback) {
  EstimatorSettings s;
  const VehicleParams v = test::big_suv();
  KinematicEkf ekf(v, s);
  // ay is ignored by the fallback.
  Measurement m{.yaw_rate_rad_s = -0.5 * s.yaw_rate_threshold_rad_s,
                .ax_mps2 = 0.2,
                .ay_mps2 = 4.0,
                .steer_rad = 0.01,
                .speed_mps = 20.0};
  ekf.reset(m);
  const Estimate e0 = ekf.step(m);
  m.speed_mps = 21.0;  // an innovation the gated filter must ignore
  const Estimate e1 = ekf.step(m);
  EXPECT_TRUE(e0.gates.gated());
  EXPECT_TRUE(e0.gates.fallback());
  EXPECT_DOUBLE_EQ(e0.gain[0], 0.0);
  EXPECT_DOUBLE_EQ(e0.covariance[0], 0.01);  // P = M = P0
  const LowYawFallback fallback(v);
  const double t = s.period_s, r = m.yaw_rate_rad_s;
  EXPECT_NEAR(e1.vy_mps, fallback.next_vy_mps(0.0, r, 20.0, 0.01, t), 1e-15);
  EXPECT_NEAR(e1.vx_mps, 20.0 + t * (r * 0.0 + 0.2), 1e-12);  // kinematic row, no update
  EXPECT_NEAR(e1.innovation(InnovationKind::kSpeed).value, 21.0 - e1.vx_mps, 1e-12);
}

TEST(KinematicEkf, PrintedGamma1SwapsTheVelocities) {
  const Eigen::Vector2d x(20.0, 1.5);
  const auto physical = ekf_noise_input(x, 0.04, EkfSettings::Gamma1::kPhysical);
  const auto printed = ekf_noise_input(x, 0.04, EkfSettings::Gamma1::kPrinted);
  EXPECT_DOUBLE_EQ(physical(kVx, 0), -1.5 * 0.04);
  EXPECT_DOUBLE_EQ(physical(kVy, 0), 20.0 * 0.04);
  EXPECT_DOUBLE_EQ(printed(kVx, 0), -20.0 * 0.04);
  EXPECT_DOUBLE_EQ(printed(kVy, 0), 1.5 * 0.04);
  EXPECT_EQ(physical.rightCols<2>(), printed.rightCols<2>());
}

}  // namespace
}  // namespace sideslip
