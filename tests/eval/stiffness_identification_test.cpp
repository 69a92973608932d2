// The stiffness fit (eval/stiffness_identification.hpp), its derivative (signals/savitzky_golay.hpp):
// properties that follow from the equations.
#include "sideslip/eval/stiffness_identification.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sideslip/error.hpp"
#include "sideslip/signals/savitzky_golay.hpp"

namespace sideslip {
namespace {

constexpr double kStep = 0.01;

TEST(SavitzkyGolayDerivative, ExactOnQuadraticsNanAtTheEdges) {
  std::vector<double> x;
  for (int k = 0; k < 50; ++k) {
    const double t = 1.0 + k * kStep;
    x.push_back(3.0 - 2.0 * t + 0.7 * t * t);
  }
  for (std::size_t m : {1u, 3u, 10u}) {
    const std::vector<double> d = savitzky_golay_derivative(x, kStep, m);
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double t = 1.0 + static_cast<double>(k) * kStep;
      if (k < m || k + m >= x.size()) {
        EXPECT_TRUE(std::isnan(d[k])) << k;
      } else {
        EXPECT_NEAR(d[k], -2.0 + 1.4 * t, 1e-9) << "m " << m << " k " << k;
      }
    }
  }
}

// On t³ the centred weights leave the bias h² Σj⁴ / Σj² (the t³ term of the Taylor series).
TEST(SavitzkyGolayDerivative, CubicBiasIsTheTaylorTerm) {
  std::vector<double> x;
  for (int k = 0; k < 30; ++k) x.push_back(std::pow(k * kStep, 3));
  const std::size_t m = 4;
  double sum_j2 = 0.0, sum_j4 = 0.0;
  for (int j = 1; j <= 4; ++j) sum_j2 += 2.0 * j * j, sum_j4 += 2.0 * j * j * j * j;
  const std::vector<double> d = savitzky_golay_derivative(x, kStep, m);
  for (std::size_t k = m; k + m < x.size(); ++k) {
    const double t = static_cast<double>(k) * kStep;
    EXPECT_NEAR(d[k], 3.0 * t * t + kStep * kStep * sum_j4 / sum_j2, 1e-12) << k;
  }
}

VehicleParams test_vehicle() {
  VehicleParams v;
  v.mass_kg = 1500.0;
  v.yaw_inertia_kgm2 = 2500.0;
  v.cg_to_front_axle_m = 1.2;
  v.cg_to_rear_axle_m = 1.5;
  v.cornering_stiffness_front_n_per_rad = 1.0;  // the fit must not use these
  v.cornering_stiffness_rear_n_per_rad = 1.0;
  return v;
}

// A log that satisfies both balances exactly with linear tyres Cf, Cr: r quadratic in pieces of the
// sample grid is not needed, r is a quadratic over the whole log (ṙ exact), vy a sine; δ solves the
// yaw balance (Newton on a Fyf cos δ − b Fyr = Iz ṙ), ay follows from the lateral balance.
Trace exact_linear_log(double cf, double cr, double steer_sign = 1.0) {
  const VehicleParams v = test_vehicle();
  const double a = v.cg_to_front_axle_m, b = v.cg_to_rear_axle_m, vx = 25.0;
  Trace t;
  t.source = "exact.csv";
  for (int k = 0; k < 600; ++k) {
    const double time = k * kStep;
    const double r = 0.05 - 0.04 * (time - 3.0) * (time - 3.0) / 9.0;
    const double r_dot = -0.08 * (time - 3.0) / 9.0;
    const double vy = 0.3 * std::sin(1.3 * time);
    const double fyr = -cr * std::atan((vy - b * r) / vx);
    const double slip_kin = std::atan((vy + a * r) / vx);
    double delta = 0.0;
    for (int it = 0; it < 50; ++it) {
      const double g =
          a * (-cf * (slip_kin - delta)) * std::cos(delta) - b * fyr - v.yaw_inertia_kgm2 * r_dot;
      const double dg = a * cf * std::cos(delta) + a * cf * (slip_kin - delta) * std::sin(delta);
      delta -= g / dg;
    }
    const double fyf = -cf * (slip_kin - delta);
    t.time_s.push_back(time);
    t.vx_mps.push_back(vx);
    t.vy_mps.push_back(vy);
    t.beta_rad.push_back(std::atan2(vy, vx));
    t.yaw_rate_rad_s.push_back(r);
    t.ax_mps2.push_back(0.0);
    t.ay_mps2.push_back((fyf * std::cos(delta) + fyr) / v.mass_kg);
    t.steer_rad.push_back(steer_sign * delta);
  }
  return t;
}

TEST(StiffnessIdentification, RecoversTheStiffnessesOfAnExactLinearLog) {
  StiffnessIdentificationSettings s;
  s.linear_ay_fraction = 1.0;  // every sample: the tyres are linear everywhere
  const StiffnessIdentification id =
      identify_cornering_stiffnesses(exact_linear_log(80000.0, 95000.0), kStep, test_vehicle(), s);
  EXPECT_NEAR(id.front.stiffness_n_per_rad / 80000.0, 1.0, 1e-9);
  EXPECT_NEAR(id.rear.stiffness_n_per_rad / 95000.0, 1.0, 1e-9);
  EXPECT_NEAR(id.front.r_squared, 1.0, 1e-12);
  EXPECT_NEAR(id.rear.r_squared, 1.0, 1e-12);
  EXPECT_LT(id.front.residual_rms_n, 1e-4);
  // The derivative window leaves its half width out at each end; the peak sample fails |ay| < peak.
  EXPECT_EQ(id.samples_used, 600u - 2 * id.derivative_half_width - 1);
}

TEST(StiffnessIdentification, LinearRangeKeepsOnlySmallAy) {
  StiffnessIdentificationSettings s;
  s.linear_ay_fraction = 0.3;
  const Trace log = exact_linear_log(80000.0, 95000.0);
  const StiffnessIdentification id = identify_cornering_stiffnesses(log, kStep, test_vehicle(), s);
  double peak = 0.0;
  std::size_t below = 0;
  for (double ay : log.ay_mps2) peak = std::max(peak, std::abs(ay));
  for (std::size_t k = id.derivative_half_width; k + id.derivative_half_width < log.size(); ++k)
    below += std::abs(log.ay_mps2[k]) < 0.3 * peak;
  EXPECT_DOUBLE_EQ(id.peak_abs_ay_mps2, peak);
  EXPECT_EQ(id.samples_used, below);
  EXPECT_NEAR(id.front.stiffness_n_per_rad / 80000.0, 1.0, 1e-9);
}

std::string identification_error_of(const Trace& log, const StiffnessIdentificationSettings& s) {
  try {
    identify_cornering_stiffnesses(log, kStep, test_vehicle(), s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StiffnessIdentification, TooFewSamplesNamesTheCountAndTheThreshold) {
  StiffnessIdentificationSettings s;
  s.linear_ay_fraction = 1.0;
  s.min_samples = 1000;
  const std::string e = identification_error_of(exact_linear_log(8e4, 9.5e4), s);
  EXPECT_NE(e.find("exact.csv: identify: 593 samples in the linear range"), std::string::npos) << e;
  EXPECT_NE(e.find("at least 1000 needed"), std::string::npos) << e;
}

TEST(StiffnessIdentification, NoFastSampleAndNoReferenceAreErrors) {
  StiffnessIdentificationSettings s;
  s.min_speed_mps = 30.0;
  EXPECT_NE(identification_error_of(exact_linear_log(8e4, 9.5e4), s).find("no sample at vx >= 30 m/s"), std::string::npos);
  Trace no_reference = exact_linear_log(8e4, 9.5e4);
  no_reference.vy_mps.clear();
  EXPECT_NE(identification_error_of(no_reference, {}).find("no reference"), std::string::npos);
}

// Forces that grow with the slip angle instead of opposing it (a sign error in the map): no stiffness.
TEST(StiffnessIdentification, ForcesAlongTheSlipGiveANonPositiveStiffnessError) {
  StiffnessIdentificationSettings s;
  s.linear_ay_fraction = 1.0;
  s.min_r_squared = 0.0;
  const std::string e = identification_error_of(exact_linear_log(-8e4, -9.5e4), s);
  EXPECT_NE(e.find("front cornering stiffness is -80000 N/rad, not positive"), std::string::npos) << e;
}

// Mirroring the log (vy, r, δ, ay → −) mirrors every force and slip angle: the same stiffnesses.
TEST(StiffnessIdentification, AMirroredLogGivesTheSameStiffnesses) {
  const Trace log = exact_linear_log(8e4, 9.5e4);
  Trace mirrored = log;
  for (std::size_t k = 0; k < log.size(); ++k) {
    mirrored.vy_mps[k] = -log.vy_mps[k];
    mirrored.yaw_rate_rad_s[k] = -log.yaw_rate_rad_s[k];
    mirrored.steer_rad[k] = -log.steer_rad[k];
    mirrored.ay_mps2[k] = -log.ay_mps2[k];
  }
  const StiffnessIdentification a = identify_cornering_stiffnesses(log, kStep, test_vehicle(), {});
  const StiffnessIdentification b = identify_cornering_stiffnesses(mirrored, kStep, test_vehicle(), {});
  EXPECT_NEAR(a.front.stiffness_n_per_rad, b.front.stiffness_n_per_rad, 1e-6);
  EXPECT_NEAR(a.rear.stiffness_n_per_rad, b.rear.stiffness_n_per_rad, 1e-6);
  EXPECT_EQ(a.samples_used, b.samples_used);
}

TEST(StiffnessIdentification, AReferenceFromAnotherLogFailsTheRSquaredThreshold) {
  Trace log = exact_linear_log(8e4, 9.5e4);
  for (std::size_t k = 0; k < log.size(); ++k) log.vy_mps[k] = 0.3 * std::cos(7.1 * log.time_s[k]);
  StiffnessIdentificationSettings s;
  s.linear_ay_fraction = 1.0;
  const std::string e = identification_error_of(log, s);
  EXPECT_NE(e.find("fit has R²"), std::string::npos) << e;
  EXPECT_NE(e.find("below the threshold 0.5"), std::string::npos) << e;
}

}  // namespace
}  // namespace sideslip
