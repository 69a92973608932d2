// Sensor imperfections beyond the paper (issue 8), each tested from its definition.
#include <gtest/gtest.h>

#include <cmath>

#include "sideslip/error.hpp"
#include "sideslip/sensors/sensor_model.hpp"
#include "sideslip/units.hpp"
#include "sensor_test_support.hpp"

namespace sideslip {
namespace {

constexpr double kPeriod_s = kSmoothTruthPeriod_s;

VehicleParams vehicle() {
  VehicleParams v;
  v.wheel_radius_m = 0.38;
  return v;
}

TEST(SensorImperfections, DefaultsAreOffAndLeaveThePaperStreamUnchanged) {
  // GIVEN the paper preset WHEN every new field is at its default THEN the readings are bit for bit the
  // truth + bias + noise of the five original streams (the pinned yaw-rate number of sensor_model_test).
  const SensorSettings s = paper_sensor_settings();
  EXPECT_EQ(s.sample_time_jitter_s, 0.0);
  EXPECT_EQ(s.accelerometer_source, AccelerometerSource::kCg);
  const Trace t = smooth_truth(10);
  const auto m = make_measurements(t, s, vehicle(), 1, 0);
  EXPECT_NEAR(units::rad_to_deg(m[0].yaw_rate_rad_s - t.yaw_rate_rad_s[0]), -0.065411771274226219, 1e-12);
}

TEST(SensorImperfections, DriftVarianceGrowsLinearlyWithTime) {
  // A Wiener process with σ per √s: Var d(t) = σ² t. Over 2000 runs (seed fixed, run index varied), the
  // sample variance at t = 2, 4, 8 s is σ² t within 5 standard errors (√(2/N) relative).
  SensorSettings s = no_noise_sensor_settings();
  const double sigma = 0.05;
  s.ay_drift_mps2_sqrt_s = sigma;
  const Trace t = smooth_truth(201);  // 0 .. 8 s
  const std::size_t runs = 2000;
  const std::size_t at[] = {50, 100, 200};
  double sum2[3] = {0, 0, 0}, sum[3] = {0, 0, 0};
  for (std::size_t run = 0; run < runs; ++run) {
    const auto m = make_measurements(t, s, vehicle(), 7, run);
    EXPECT_EQ(m[0].ay_mps2, t.ay_mps2[0]);  // d_0 = 0
    for (int i = 0; i < 3; ++i) {
      const double d = m[at[i]].ay_mps2 - t.ay_mps2[at[i]];
      sum[i] += d;
      sum2[i] += d * d;
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double time = t.time_s[at[i]];
    const double var = sum2[i] / runs;
    EXPECT_NEAR(var / (sigma * sigma * time), 1.0, 5.0 * std::sqrt(2.0 / runs)) << "t = " << time;
    EXPECT_NEAR(sum[i] / runs, 0.0, 5.0 * sigma * std::sqrt(time / runs));
  }
}

TEST(SensorImperfections, DriftIncrementsAreIndependent) {
  // Independent increments: Cov(d(t1), d(t2)) = σ² min(t1, t2), so Corr(d(4 s), d(8 s)) = √(1/2).
  SensorSettings s = no_noise_sensor_settings();
  s.yaw_rate_drift_rad_s_sqrt_s = 0.01;
  const Trace t = smooth_truth(201);
  const std::size_t runs = 2000;
  double s11 = 0, s22 = 0, s12 = 0;
  for (std::size_t run = 0; run < runs; ++run) {
    const auto m = make_measurements(t, s, vehicle(), 3, run);
    const double d1 = m[100].yaw_rate_rad_s - t.yaw_rate_rad_s[100];
    const double d2 = m[200].yaw_rate_rad_s - t.yaw_rate_rad_s[200];
    s11 += d1 * d1;
    s22 += d2 * d2;
    s12 += d1 * d2;
  }
  // The sample correlation's standard error is (1 − ρ²)/√N.
  EXPECT_NEAR(s12 / std::sqrt(s11 * s22), std::sqrt(0.5), 5.0 * 0.5 / std::sqrt(double(runs)));
}

TEST(SensorImperfections, DelayOfNSamplesShiftsTheStreamExactly) {
  SensorSettings s = no_noise_sensor_settings();
  s.yaw_rate_latency_s = 3 * kPeriod_s;
  s.ay_latency_s = 1 * kPeriod_s;
  s.speed_latency_s = 5 * kPeriod_s;
  const Trace t = smooth_truth(60);
  const auto m = make_measurements(t, s, vehicle(), 1, 0);
  for (std::size_t k = 0; k < m.size(); ++k) {
    EXPECT_EQ(m[k].yaw_rate_rad_s, t.yaw_rate_rad_s[k >= 3 ? k - 3 : 0]) << k;  // first value repeats
    EXPECT_EQ(m[k].ay_mps2, t.ay_mps2[k >= 1 ? k - 1 : 0]) << k;
    EXPECT_EQ(m[k].speed_mps, t.vx_mps[k >= 5 ? k - 5 : 0]) << k;
    EXPECT_EQ(m[k].ax_mps2, t.ax_mps2[k]);  // undelayed signals untouched
    EXPECT_EQ(m[k].steer_rad, t.steer_rad[k]);
    EXPECT_EQ(m[k].time_s, t.time_s[k]);  // the stamp is the nominal instant
  }
}

TEST(SensorImperfections, FractionalDelayInterpolatesLinearly) {
  // Half a sample on a signal that is linear in time: exactly the value half a step earlier.
  Trace t = smooth_truth(40);
  for (std::size_t k = 0; k < t.size(); ++k) t.steer_rad[k] = 0.001 * t.time_s[k] + 0.002;
  SensorSettings s = no_noise_sensor_settings();
  s.steer_latency_s = 0.5 * kPeriod_s;
  const auto m = make_measurements(t, s, vehicle(), 1, 0);
  EXPECT_EQ(m[0].steer_rad, t.steer_rad[0]);
  for (std::size_t k = 1; k < m.size(); ++k)
    EXPECT_NEAR(m[k].steer_rad, 0.001 * (t.time_s[k] - 0.02) + 0.002, 1e-15);
}

TEST(SensorImperfections, QuantizedValuesAreMultiplesOfTheStepAndWithinHalfAStep) {
  SensorSettings s = paper_sensor_settings();
  s.yaw_rate_quantization_rad_s = units::deg_to_rad(0.1);
  s.ax_quantization_mps2 = 0.01;
  s.ay_quantization_mps2 = 0.05;
  s.steer_quantization_rad = units::deg_to_rad(0.05);
  s.speed_quantization_mps = 0.1;
  const Trace t = smooth_truth(300);
  const auto fine = make_measurements(t, paper_sensor_settings(), vehicle(), 1, 0);
  const auto m = make_measurements(t, s, vehicle(), 1, 0);
  const auto check = [](double q, double raw, double step) {
    const double multiple = q / step;
    EXPECT_NEAR(multiple, std::round(multiple), 1e-9);
    EXPECT_LE(std::abs(q - raw), 0.5 * step * (1.0 + 1e-12));
  };
  for (std::size_t k = 0; k < m.size(); ++k) {
    check(m[k].yaw_rate_rad_s, fine[k].yaw_rate_rad_s, s.yaw_rate_quantization_rad_s);
    check(m[k].ax_mps2, fine[k].ax_mps2, s.ax_quantization_mps2);
    check(m[k].ay_mps2, fine[k].ay_mps2, s.ay_quantization_mps2);
    check(m[k].steer_rad, fine[k].steer_rad, s.steer_quantization_rad);
    check(m[k].speed_mps, fine[k].speed_mps, s.speed_quantization_mps);
  }
  EXPECT_EQ(quantize(0.26, 0.1), 0.30000000000000004);  // 3 × 0.1 in binary
  EXPECT_EQ(quantize(-0.24, 0.1), -0.2);
  EXPECT_EQ(quantize(0.123, 0.0), 0.123);
}

TEST(SensorImperfections, JitterReadsTheTruthAtTheJitteredInstant) {
  // On signals linear in time, reading at t + j gives truth + slope·j exactly (interpolation is exact),
  // so the implied jitter j = (reading − truth)/slope is the same for every channel, has the stated σ
  // and is clamped to the trace.
  Trace t = smooth_truth(5001);
  for (std::size_t k = 0; k < t.size(); ++k) {
    t.yaw_rate_rad_s[k] = 0.01 * t.time_s[k];
    t.ay_mps2[k] = -0.2 * t.time_s[k] + 1.0;
  }
  SensorSettings s = no_noise_sensor_settings();
  s.sample_time_jitter_s = 0.004;
  const auto m = make_measurements(t, s, vehicle(), 5, 0);
  double sum2 = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 1; k + 1 < m.size(); ++k) {
    const double j_r = (m[k].yaw_rate_rad_s - t.yaw_rate_rad_s[k]) / 0.01;
    const double j_ay = (m[k].ay_mps2 - t.ay_mps2[k]) / -0.2;
    EXPECT_NEAR(j_r, j_ay, 1e-9);
    EXPECT_EQ(m[k].time_s, t.time_s[k]);
    sum2 += j_r * j_r;
    ++count;
  }
  EXPECT_NEAR(std::sqrt(sum2 / count) / 0.004, 1.0, 5.0 / std::sqrt(2.0 * count));
  EXPECT_GE(m[0].yaw_rate_rad_s, t.yaw_rate_rad_s[0]);  // clamped at the start: never before t0
}

TEST(SensorImperfections, SprungMassAccelerometersReadAxSmAndAySm) {
  SensorSettings s = no_noise_sensor_settings();
  s.accelerometer_source = AccelerometerSource::kSprungMass;
  s.ay_bias_mps2 = 0.2;
  const Trace t = smooth_truth(30, true);
  const auto m = make_measurements(t, s, vehicle(), 1, 0);
  for (std::size_t k = 0; k < m.size(); ++k) {
    EXPECT_EQ(m[k].ax_mps2, t.ax_sm_mps2[k]);
    EXPECT_EQ(m[k].ay_mps2, t.ay_sm_mps2[k] + 0.2);
    EXPECT_EQ(m[k].yaw_rate_rad_s, t.yaw_rate_rad_s[k]);
  }
}

TEST(SensorImperfections, SprungMassWithoutTheColumnsIsAClearInputError) {
  SensorSettings s = paper_sensor_settings();
  s.accelerometer_source = AccelerometerSource::kSprungMass;
  try {
    make_measurements(smooth_truth(10, false), s, vehicle(), 1, 0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Ax_SM"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truth"), std::string::npos) << e.what();
  }
}

TEST(SensorImperfections, NewStreamsDoNotShiftTheOldOnes) {
  // Turning on drift and jitter leaves the white-noise streams (ids 1-5) as they were: with latency 0
  // and a linear signal the drift is the only change on that channel.
  SensorSettings base = paper_sensor_settings();
  SensorSettings drifting = base;
  drifting.ax_drift_mps2_sqrt_s = 0.1;
  const Trace t = smooth_truth(100);
  const auto a = make_measurements(t, base, vehicle(), 1, 0);
  const auto b = make_measurements(t, drifting, vehicle(), 1, 0);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(a[k].yaw_rate_rad_s, b[k].yaw_rate_rad_s);
    EXPECT_EQ(a[k].ay_mps2, b[k].ay_mps2);
    EXPECT_EQ(a[k].speed_mps, b[k].speed_mps);
  }
  EXPECT_NE(a[50].ax_mps2, b[50].ax_mps2);
}

}  // namespace
}  // namespace sideslip
