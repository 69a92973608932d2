#include "sideslip/sensors/sensor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sideslip/error.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

constexpr double kRadius_m = 0.38;

VehicleParams model_vehicle() {
  VehicleParams v;
  v.wheel_radius_m = kRadius_m;
  return v;
}

// A constant-speed cornering truth; wheels optional (rolling without slip: ω = vx / r_w).
Trace wheel_truth(std::size_t n, bool wheels) {
  Trace t;
  t.source = "truth";
  for (std::size_t k = 0; k < n; ++k) {
    const double time = 0.04 * static_cast<double>(k);
    t.time_s.push_back(time);
    t.vx_mps.push_back(20.0 + 0.01 * time);
    t.vy_mps.push_back(0.1);
    t.beta_rad.push_back(std::atan2(0.1, 20.0));
    t.yaw_rate_rad_s.push_back(0.3 * std::sin(time));
    t.ax_mps2.push_back(0.1);
    t.ay_mps2.push_back(3.0 * std::sin(time));
    t.steer_rad.push_back(0.02 * std::sin(time));
    if (wheels) {
      for (auto& w : t.wheel_spin_rad_s) w.push_back(t.vx_mps.back() / kRadius_m);
    }
  }
  return t;
}

struct Moments {
  double mean = 0.0, std = 0.0;
};

template <typename F>
Moments error_moments(const Trace& t, const std::vector<Measurement>& m, F error) {
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t k = 0; k < m.size(); ++k) sum += error(t, m[k], k);
  const double mean = sum / static_cast<double>(m.size());
  for (std::size_t k = 0; k < m.size(); ++k) sum2 += std::pow(error(t, m[k], k) - mean, 2);
  return {mean, std::sqrt(sum2 / static_cast<double>(m.size() - 1))};
}

TEST(SensorModel, NonePassesTheSignalsAsTheyAre) {
  const Trace t = wheel_truth(50, false);
  const auto m = make_measurements(t, no_noise_sensor_settings(), model_vehicle(), 1, 0);
  ASSERT_EQ(m.size(), 50u);
  for (std::size_t k = 0; k < m.size(); ++k) {
    EXPECT_EQ(m[k].time_s, t.time_s[k]);
    EXPECT_EQ(m[k].yaw_rate_rad_s, t.yaw_rate_rad_s[k]);
    EXPECT_EQ(m[k].ax_mps2, t.ax_mps2[k]);
    EXPECT_EQ(m[k].ay_mps2, t.ay_mps2[k]);
    EXPECT_EQ(m[k].steer_rad, t.steer_rad[k]);
    EXPECT_EQ(m[k].speed_mps, t.vx_mps[k]);  // no wheels: auto → true vx
  }
}

TEST(SensorModel, PaperNoiseHasTheStatedSigmaAndNoBias) {
  // n = 40000: the sample σ is within 5 σ/sqrt(2n) = 1.8 % of σ, the mean within 5 σ/sqrt(n).
  const std::size_t n = 40000;
  const Trace t = wheel_truth(n, false);
  const auto m = make_measurements(t, paper_sensor_settings(), model_vehicle(), 1, 0);
  const double tol = 5.0 / std::sqrt(2.0 * n), mean_tol = 5.0 / std::sqrt(double(n));
  const auto yaw = error_moments(t, m, [](const Trace& t, const Measurement& m, std::size_t k) {
    return m.yaw_rate_rad_s - t.yaw_rate_rad_s[k];
  });
  const double sigma_r = units::deg_to_rad(0.2);
  EXPECT_NEAR(yaw.std / sigma_r, 1.0, tol);
  EXPECT_NEAR(yaw.mean / sigma_r, 0.0, mean_tol);
  const auto ay = error_moments(
      t, m, [](const Trace& t, const Measurement& m, std::size_t k) { return m.ay_mps2 - t.ay_mps2[k]; });
  EXPECT_NEAR(ay.std / 0.06, 1.0, tol);
  const auto ax = error_moments(
      t, m, [](const Trace& t, const Measurement& m, std::size_t k) { return m.ax_mps2 - t.ax_mps2[k]; });
  EXPECT_NEAR(ax.std / 0.06, 1.0, tol);
  const auto steer = error_moments(
      t, m, [](const Trace& t, const Measurement& m, std::size_t k) { return m.steer_rad - t.steer_rad[k]; });
  EXPECT_NEAR(steer.std / units::deg_to_rad(0.1), 1.0, tol);
  // The accelerometers' streams are independent: their errors are uncorrelated.
  double cross = 0.0;
  for (std::size_t k = 0; k < n; ++k) cross += (m[k].ax_mps2 - t.ax_mps2[k]) * (m[k].ay_mps2 - t.ay_mps2[k]);
  EXPECT_NEAR(cross / n / (0.06 * 0.06), 0.0, 5.0 / std::sqrt(double(n)));
}

TEST(SensorModel, BiasIsConstantAndAdds) {
  SensorSettings s = no_noise_sensor_settings();
  s.yaw_rate_bias_rad_s = 0.01;
  s.ay_bias_mps2 = -0.2;
  s.steer_bias_rad = 0.003;
  s.speed_bias_mps = 0.5;
  const Trace t = wheel_truth(20, false);
  const auto m = make_measurements(t, s, model_vehicle(), 1, 0);
  for (std::size_t k = 0; k < m.size(); ++k) {
    EXPECT_DOUBLE_EQ(m[k].yaw_rate_rad_s, t.yaw_rate_rad_s[k] + 0.01);
    EXPECT_DOUBLE_EQ(m[k].ay_mps2, t.ay_mps2[k] - 0.2);
    EXPECT_DOUBLE_EQ(m[k].steer_rad, t.steer_rad[k] + 0.003);
    EXPECT_DOUBLE_EQ(m[k].speed_mps, t.vx_mps[k] + 0.5);
  }
}

TEST(SensorModel, WheelSpeedIsOmegaTimesScaledRadius) {
  // Rolling without slip, ω r_w = vx (eq 15): the wheel speed with a 2 % radius error reads 1.02 vx.
  SensorSettings s = no_noise_sensor_settings();
  s.speed_source = SpeedSource::kWheels;
  s.wheel_radius_scale = 1.02;
  Trace t = wheel_truth(30, true);
  const auto m = make_measurements(t, s, model_vehicle(), 1, 0);
  for (std::size_t k = 0; k < m.size(); ++k) EXPECT_NEAR(m[k].speed_mps, 1.02 * t.vx_mps[k], 1e-12);
  // Axle choice: spin the front wheels 10 % faster (slip); rear-axle speed ignores them.
  for (std::size_t w : {kFrontLeft, kFrontRight}) {
    for (double& omega : t.wheel_spin_rad_s[w]) omega *= 1.1;
  }
  s.wheel_radius_scale = 1.0;
  s.wheel_axle = WheelAxle::kRear;
  const auto rear = make_measurements(t, s, model_vehicle(), 1, 0);
  s.wheel_axle = WheelAxle::kBoth;
  const auto both = make_measurements(t, s, model_vehicle(), 1, 0);
  for (std::size_t k = 0; k < m.size(); ++k) {
    EXPECT_NEAR(rear[k].speed_mps, t.vx_mps[k], 1e-12);
    EXPECT_NEAR(both[k].speed_mps, 1.05 * t.vx_mps[k], 1e-12);
  }
  // Linear wheel speeds (km/h logs, already m/s in the Trace) are used as they are.
  Trace linear = wheel_truth(5, false);
  for (auto& w : linear.wheel_speed_mps) w = linear.vx_mps;
  s.wheel_axle = WheelAxle::kFront;
  const auto lm = make_measurements(linear, s, model_vehicle(), 1, 0);
  EXPECT_DOUBLE_EQ(lm[3].speed_mps, linear.vx_mps[3]);
  EXPECT_EQ(resolve_speed_source(linear, paper_sensor_settings()), SpeedSource::kWheels);
  EXPECT_EQ(resolve_speed_source(wheel_truth(5, false), paper_sensor_settings()), SpeedSource::kTrueVx);
}

// What the estimators are told the speed measures (SpeedSensor): the front wheels' share of the averaged
// wheels, the same wheels make_measurements averages; the true vx has none.
TEST(SensorModel, SpeedSensorNamesTheSteeredWheelsShareOfTheAverage) {
  SensorSettings s = no_noise_sensor_settings();
  const Trace wheels = wheel_truth(5, true);
  s.speed_source = SpeedSource::kWheels;
  s.wheel_axle = WheelAxle::kBoth;
  EXPECT_EQ(speed_sensor(wheels, s).steered_share, 0.5);
  s.wheel_axle = WheelAxle::kFront;
  EXPECT_EQ(speed_sensor(wheels, s).steered_share, 1.0);
  s.wheel_axle = WheelAxle::kRear;
  EXPECT_EQ(speed_sensor(wheels, s).steered_share, 0.0);
  s.wheel_axle = WheelAxle::kBoth;
  s.speed_source = SpeedSource::kTrueVx;
  EXPECT_EQ(speed_sensor(wheels, s).steered_share, 0.0);
  s.speed_source = SpeedSource::kAuto;  // auto: the wheels where the log has them
  EXPECT_EQ(speed_sensor(wheels, s).steered_share, 0.5);
  EXPECT_EQ(speed_sensor(wheel_truth(5, false), s).steered_share, 0.0);
}

TEST(SensorModel, WheelsRequestedButAbsentIsAnInputError) {
  SensorSettings s = paper_sensor_settings();
  s.speed_source = SpeedSource::kWheels;
  EXPECT_THROW(make_measurements(wheel_truth(5, false), s, model_vehicle(), 1, 0), InputError);
}

TEST(SensorModel, StreamsAreDeterministicSeparateAndPinned) {
  const Trace t = wheel_truth(100, false);
  const auto a = make_measurements(t, paper_sensor_settings(), model_vehicle(), 1, 0);
  const auto b = make_measurements(t, paper_sensor_settings(), model_vehicle(), 1, 0);
  const auto other_run = make_measurements(t, paper_sensor_settings(), model_vehicle(), 1, 1);
  // Turning off the ax noise must not shift any other signal's stream.
  SensorSettings quiet_ax = paper_sensor_settings();
  quiet_ax.ax_noise_mps2 = 0.0;
  const auto c = make_measurements(t, quiet_ax, model_vehicle(), 1, 0);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(a[k].yaw_rate_rad_s, b[k].yaw_rate_rad_s);
    EXPECT_EQ(a[k].ay_mps2, b[k].ay_mps2);
    EXPECT_EQ(a[k].yaw_rate_rad_s, c[k].yaw_rate_rad_s);
    EXPECT_EQ(a[k].ay_mps2, c[k].ay_mps2);
    EXPECT_EQ(c[k].ax_mps2, t.ax_mps2[k]);
    EXPECT_NE(a[k].yaw_rate_rad_s, other_run[k].yaw_rate_rad_s);
  }
  // Pinned: the first yaw-rate error of (seed 1, run 0) in deg/s. Tables depend on this number.
  EXPECT_NEAR(units::rad_to_deg(a[0].yaw_rate_rad_s - t.yaw_rate_rad_s[0]), -0.065411771274226219, 1e-12);
}

}  // namespace
}  // namespace sideslip
