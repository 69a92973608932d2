// Properties of the brush tire law and of the fusion model's Jacobians (fusion_model.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fusion_test_support.hpp"
#include "sideslip/estimators/brush_tire.hpp"
#include "sideslip/estimators/fusion_model.hpp"

namespace sideslip {
namespace {

constexpr double kStiffness = 131600.0;
constexpr double kPeak = 0.85 * 1860.0 * 9.80665 * 1.7034 / 2.95;

TEST(BrushTire, SmallSlipSlopeIsMinusTheCorneringStiffness) {
  const AxleLateralForce f = brush_axle_force(0.0, kStiffness, kPeak);
  EXPECT_DOUBLE_EQ(f.force_n, 0.0);
  EXPECT_DOUBLE_EQ(f.slope_n_per_rad, -kStiffness);
  EXPECT_NEAR(brush_axle_force(1e-6, kStiffness, kPeak).force_n, -kStiffness * 1e-6, 1e-6);
}

TEST(BrushTire, IsOddBoundedMonotoneAndSaturatesSmoothly) {
  const double sliding_rad = std::atan(3.0 * kPeak / kStiffness);
  double previous = std::numeric_limits<double>::infinity();
  for (double a = -0.5; a <= 0.5; a += 0.001) {
    const AxleLateralForce f = brush_axle_force(a, kStiffness, kPeak);
    EXPECT_NEAR(f.force_n, -brush_axle_force(-a, kStiffness, kPeak).force_n, 1e-9);
    EXPECT_LE(std::abs(f.force_n), kPeak * (1.0 + 1e-12));
    EXPECT_LE(f.force_n, previous + 1e-9);  // Fy non-increasing in α
    EXPECT_LE(f.slope_n_per_rad, 1e-9);
    previous = f.force_n;
  }
  // At the sliding limit the force reaches F_max with zero slope: no kink for the EKF Jacobian.
  const AxleLateralForce below = brush_axle_force(sliding_rad * (1.0 - 1e-9), kStiffness, kPeak);
  EXPECT_NEAR(below.force_n, -kPeak, 1e-6 * kPeak);
  EXPECT_NEAR(below.slope_n_per_rad, 0.0, 1e-3 * kStiffness);
  EXPECT_NEAR(below.utilisation, 1.0, 1e-9);
}

TEST(BrushTire, SlopeMatchesCentralDifferences) {
  for (double a : {-0.2, -0.05, -0.01, 0.003, 0.02, 0.08}) {
    const double h = 1e-6;
    const double numeric = (brush_axle_force(a + h, kStiffness, kPeak).force_n -
                            brush_axle_force(a - h, kStiffness, kPeak).force_n) /
                           (2.0 * h);
    EXPECT_NEAR(brush_axle_force(a, kStiffness, kPeak).slope_n_per_rad, numeric, 1e-5 * kStiffness) << a;
  }
}

TEST(BrushTire, FrictionDerivativeMatchesCentralDifferences) {
  for (double a : {-0.3, -0.05, 0.01, 0.04}) {
    const double h = 1e-3;
    const double numeric = (brush_axle_force(a, kStiffness, kPeak + h).force_n -
                            brush_axle_force(a, kStiffness, kPeak - h).force_n) /
                           (2.0 * h);
    EXPECT_NEAR(brush_axle_force(a, kStiffness, kPeak).force_per_peak, numeric, 1e-6) << a;
  }
}

// ∂Fy/∂C = −z (1 − |u|)² (brush_tire.hpp) against central differences in C, linear range to sliding.
TEST(BrushTire, StiffnessDerivativeMatchesCentralDifferences) {
  for (double a : {-0.3, -0.05, 0.01, 0.04, 0.08}) {
    const double h = 1.0;  // N/rad
    const double numeric = (brush_axle_force(a, kStiffness + h, kPeak).force_n -
                            brush_axle_force(a, kStiffness - h, kPeak).force_n) /
                           (2.0 * h);
    EXPECT_NEAR(brush_axle_force(a, kStiffness, kPeak).force_per_stiffness_rad, numeric, 1e-7) << a;
  }
}

TEST(FusionModel, JacobiansMatchCentralDifferences) {
  const fusion::FusionModel model(test::big_suv());
  fusion::State x;
  x << 18.0, 0.4, 0.2, 0.03, 0.6, 0.9, 0.3;
  Measurement m;
  m.yaw_rate_rad_s = 0.3;
  m.ax_mps2 = -0.5;
  m.ay_mps2 = 5.0;
  m.steer_rad = 0.05;
  const double t = 0.04;
  const fusion::Covariance f = model.transition_jacobian(x, m, t);
  const fusion::LateralPrediction lateral = model.lateral_accel(x, m);
  for (int j = 0; j < fusion::kStateSize; ++j) {
    const double h = 1e-6;
    fusion::State up = x, down = x;
    up(j) += h;
    down(j) -= h;
    const fusion::State df = (model.predict(up, m, t) - model.predict(down, m, t)) / (2.0 * h);
    for (int i = 0; i < fusion::kStateSize; ++i) EXPECT_NEAR(f(i, j), df(i), 1e-8) << i << "," << j;
    const double dh = (model.lateral_accel(up, m).ay_mps2 - model.lateral_accel(down, m).ay_mps2) / (2.0 * h);
    EXPECT_NEAR(lateral.jacobian(j), dh, 1e-6 * (1.0 + std::abs(dh))) << j;
  }
}

// The filter propagates P with F = I + E, E nonzero in the vx, vy rows only, and adds Γ1 Q Γ1ᵀ to the
// (vx, vy) block only (fusion_ekf.cpp): every other state is a random walk, whose rows of F are the
// identity's and of Γ1 zero, whatever the state and the inputs.
TEST(FusionModel, OnlyTheVelocityRowsOfTheTransitionDifferFromTheIdentity) {
  const fusion::FusionModel model(test::big_suv());
  for (int trial = 0; trial < 20; ++trial) {
    fusion::State x;
    x << 5.0 + trial, -0.5 + 0.05 * trial, 0.3, -0.02, 0.5 + 0.04 * trial, 0.8 + 0.02 * trial, 0.1;
    Measurement m;
    m.yaw_rate_rad_s = -0.4 + 0.04 * trial;
    m.ax_mps2 = 1.0 - 0.1 * trial;
    m.ay_mps2 = -6.0 + 0.6 * trial;
    m.steer_rad = 0.01 * trial;
    const fusion::Covariance f = model.transition_jacobian(x, m, 0.04);
    const fusion::NoiseInput g = model.noise_input(x, 0.04);
    for (int i = fusion::kVy + 1; i < fusion::kStateSize; ++i) {
      for (int j = 0; j < fusion::kStateSize; ++j) EXPECT_EQ(f(i, j), i == j ? 1.0 : 0.0) << i << "," << j;
      for (int j = 0; j < fusion::kInputNoiseSize; ++j) EXPECT_EQ(g(i, j), 0.0) << i << "," << j;
    }
  }
}

// The speed model h1 against the rigid body taken wheel by wheel (test::axle_mean_rolling_speed; δ at the
// front, 0 at the rear): the mean over the averaged wheels is h1 for any track width (the left/right terms
// cancel), and H1 is its derivative.
TEST(FusionModel, WheelSpeedIsTheMeanRollingSpeedOfTheAveragedWheels) {
  const VehicleParams v = test::big_suv();
  const fusion::FusionModel model(v);
  const double a = v.cg_to_front_axle_m, b = v.cg_to_rear_axle_m, half_track = 0.8;
  for (int trial = 0; trial < 10; ++trial) {
    fusion::State x;
    x << 8.0 + 3.0 * trial, -4.0 + 0.9 * trial, 0.2, 0.03, 0.8, 1.1, 0.0;
    Measurement m;
    m.yaw_rate_rad_s = -0.6 + 0.13 * trial;
    m.steer_rad = -0.3 + 0.07 * trial;
    const double front = test::axle_mean_rolling_speed(x, m.yaw_rate_rad_s, a, half_track, m.steer_rad);
    const double rear = test::axle_mean_rolling_speed(x, m.yaw_rate_rad_s, -b, half_track, 0.0);
    EXPECT_NEAR(model.wheel_speed(x, m, 0.0).speed_mps, rear, 1e-12);                  // rear: vx
    EXPECT_NEAR(model.wheel_speed(x, m, 1.0).speed_mps, front, 1e-12);                 // front
    EXPECT_NEAR(model.wheel_speed(x, m, 0.5).speed_mps, 0.5 * (front + rear), 1e-12);  // all four
    for (const double share : {0.0, 0.5, 1.0}) {
      const fusion::SpeedPrediction p = model.wheel_speed(x, m, share);
      for (int j = 0; j < fusion::kStateSize; ++j) {
        const double h = 1e-6;
        fusion::State up = x, down = x;
        up(j) += h;
        down(j) -= h;
        const double d =
            (model.wheel_speed(up, m, share).speed_mps - model.wheel_speed(down, m, share).speed_mps) /
            (2.0 * h);
        EXPECT_NEAR(p.jacobian(j), d, 1e-8) << share << " " << j;
      }
    }
  }
}

TEST(FusionModel, LinearRangeMatchesTheBicycleModelLateralAcceleration) {
  // For small slip the brush law is −C α: h must equal row 1 of Aoki's C_b, D_b (paper eq 3) times vx β.
  const VehicleParams v = test::big_suv();
  const fusion::FusionModel model(v);
  const double vx = 25.0, beta = 1e-4, r = 1e-4, steer = 1e-4;
  const double cf = v.cornering_stiffness_front_n_per_rad, cr = v.cornering_stiffness_rear_n_per_rad;
  const double a = v.cg_to_front_axle_m, b = v.cg_to_rear_axle_m, mass = v.mass_kg;
  const double expected = -(cf + cr) / mass * beta + (b * cr - a * cf) / (mass * vx) * r + cf / mass * steer;
  // The brush law's first correction is C|α|/(3 F_max) ≈ 5e-4 relative at these slips.
  EXPECT_NEAR(model.tire_lateral_accel_mps2(vx, vx * std::tan(beta), r, steer, 0.85), expected,
              1e-3 * std::abs(expected));
  // At zero slip the Jacobian is exactly the linear model's: ∂ay/∂vy = −(Cf + Cr)/(m vx).
  fusion::State x = fusion::State::Zero();
  x(fusion::kVx) = vx;
  x(fusion::kFriction) = 0.85;
  x(fusion::kCorneringScale) = 1.0;  // the vehicle file's stiffness
  EXPECT_NEAR(model.lateral_accel(x, Measurement{}).jacobian(fusion::kVy), -(cf + cr) / (mass * vx), 1e-12);
}

}  // namespace
}  // namespace sideslip
