// The config keys of issue 8: fusion settings, sensor imperfections, calibration. Every key
// read, units converted at the edge, print → parse → print a fixed point, unknown keys named.
#include <gtest/gtest.h>

#include "support/io_test_support.hpp"
#include "sideslip/config/run_config_json.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

using test::run_config_error_of;

TEST(BeyondKeys, DefaultsAreOffAndTheEstimatorsAreThePapers) {
  const RunConfig c;
  EXPECT_EQ(c.calibration.mode, CalibrationSettings::Mode::kOff);
  EXPECT_EQ(c.sensors.accelerometer_source, AccelerometerSource::kCg);
  EXPECT_EQ(c.sensors.ay_drift_mps2_sqrt_s, 0.0);
  EXPECT_EQ(c.sensors.speed_latency_s, 0.0);
  EXPECT_EQ(c.sensors.steer_quantization_rad, 0.0);
  const FusionSettings defaults;
  EXPECT_EQ(c.estimators.fusion.saturation_noise_mps2, defaults.saturation_noise_mps2);
  EXPECT_EQ(c.estimator_ids, (std::vector<std::string>{"aoki", "fw", "ekf"}));
}

TEST(BeyondKeys, EveryNewKeyIsReadConvertedAndPrintedBack) {
  const auto j = nlohmann::json::parse(R"({
    "sensors": {"yaw_rate_drift_deg_s_sqrt_s": 0.01, "ax_drift_mps2_sqrt_s": 0.002, "ay_drift_mps2_sqrt_s": 0.003,
                "steer_drift_deg_sqrt_s": 0.004, "speed_drift_mps_sqrt_s": 0.005,
                "yaw_rate_latency_s": 0.04, "ax_latency_s": 0.08, "ay_latency_s": 0.12, "steer_latency_s": 0.02,
                "speed_latency_s": 0.16, "yaw_rate_quantization_deg_s": 0.1, "ax_quantization_mps2": 0.01,
                "ay_quantization_mps2": 0.02, "steer_quantization_deg": 0.05, "speed_quantization_mps": 0.1,
                "sample_time_jitter_s": 0.001, "accelerometer_source": "sprung_mass"},
    "estimators": {"ids": ["fusion", "ekf"],
      "fusion": {"yaw_rate_noise_deg_s": 0.3, "accel_noise_mps2": 0.07, "speed_noise_mps": 0.2,
                 "tire_model_noise_mps2": 0.4, "saturation_noise_mps2": 1.5, "initial_friction": 0.5,
                 "initial_friction_std": 0.2, "friction_random_walk_sqrt_s": 0.04, "min_friction": 0.2,
                 "max_friction": 1.4, "initial_bias_std_mps2": 0.4, "bias_random_walk_mps2_sqrt_s": 0.015,
                 "initial_scale_std": 0.03, "scale_random_walk_sqrt_s": 0.001, "initial_vx_std_mps": 0.2,
                 "initial_vy_std_mps": 0.3, "initial_road_gravity_std_mps2": 0.1,
                 "road_gravity_random_walk_mps2_sqrt_s": 0.02, "initial_cornering_scale_std": 0.25,
                 "cornering_scale_random_walk_sqrt_s": 0.01, "min_cornering_scale": 0.5,
                 "max_cornering_scale": 1.8, "consistency_monitor": false, "consistency_window_s": 1.5,
                 "consistency_probability": 0.999, "measured_input_noise": false, "input_noise_window_s": 3,
                 "input_noise_threshold": 3, "excitation_gates": false, "cornering_accel_mps2": 0.6,
                 "friction_utilisation": 0.45, "scale_utilisation": 0.8, "speed_holds_scale": false,
                 "steered_wheel_speed": false}},
    "calibration": {"mode": "window", "start_s": 0.5, "end_s": 2.5, "max_yaw_rate_deg_s": 2,
                    "max_steer_deg": 1, "max_speed_rate_mps2": 0.5, "min_duration_s": 2}
  })");
  const RunConfig c = run_config_from_json(j, "cfg.json");
  EXPECT_NEAR(c.sensors.yaw_rate_drift_rad_s_sqrt_s, units::deg_to_rad(0.01), 1e-18);
  EXPECT_NEAR(c.sensors.steer_drift_rad_sqrt_s, units::deg_to_rad(0.004), 1e-18);
  EXPECT_EQ(c.sensors.speed_latency_s, 0.16);
  EXPECT_NEAR(c.sensors.yaw_rate_quantization_rad_s, units::deg_to_rad(0.1), 1e-18);
  EXPECT_EQ(c.sensors.sample_time_jitter_s, 0.001);
  EXPECT_EQ(c.sensors.accelerometer_source, AccelerometerSource::kSprungMass);
  EXPECT_NEAR(c.estimators.fusion.yaw_rate_noise_rad_s, units::deg_to_rad(0.3), 1e-18);
  EXPECT_EQ(c.estimators.fusion.max_friction, 1.4);
  EXPECT_FALSE(c.estimators.fusion.consistency_monitor);
  EXPECT_FALSE(c.estimators.fusion.excitation_gates);
  EXPECT_EQ(c.estimators.fusion.cornering_accel_mps2, 0.6);
  EXPECT_EQ(c.estimators.fusion.scale_utilisation, 0.8);
  EXPECT_FALSE(c.estimators.fusion.speed_holds_scale);
  EXPECT_FALSE(c.estimators.fusion.steered_wheel_speed);
  EXPECT_EQ(c.estimators.fusion.friction_utilisation, 0.45);
  EXPECT_EQ(c.estimators.fusion.initial_vy_std_mps, 0.3);
  EXPECT_EQ(c.estimators.fusion.bias_random_walk_mps2_sqrt_s, 0.015);
  EXPECT_EQ(c.estimators.fusion.initial_road_gravity_std_mps2, 0.1);
  EXPECT_EQ(c.estimators.fusion.road_gravity_random_walk_mps2_sqrt_s, 0.02);
  EXPECT_EQ(c.estimators.fusion.initial_cornering_scale_std, 0.25);
  EXPECT_EQ(c.estimators.fusion.cornering_scale_random_walk_sqrt_s, 0.01);
  EXPECT_EQ(c.estimators.fusion.min_cornering_scale, 0.5);
  EXPECT_EQ(c.estimators.fusion.max_cornering_scale, 1.8);
  EXPECT_FALSE(c.estimators.fusion.consistency_monitor);
  EXPECT_EQ(c.estimators.fusion.consistency_window_s, 1.5);
  EXPECT_EQ(c.estimators.fusion.consistency_probability, 0.999);
  EXPECT_FALSE(c.estimators.fusion.measured_input_noise);
  EXPECT_EQ(c.estimators.fusion.input_noise_window_s, 3.0);
  EXPECT_EQ(c.estimators.fusion.input_noise_threshold, 3.0);
  EXPECT_EQ(c.calibration.mode, CalibrationSettings::Mode::kWindow);
  EXPECT_EQ(c.calibration.end_s, 2.5);
  EXPECT_NEAR(c.calibration.max_steer_rad, units::deg_to_rad(1.0), 1e-18);

  const nlohmann::json printed = run_config_to_json(c);
  EXPECT_EQ(printed.dump(), run_config_to_json(run_config_from_json(printed, "p.json")).dump());
  EXPECT_EQ(printed["sensors"]["yaw_rate_quantization_deg_s"], 0.1);  // degrees at the edge
  EXPECT_EQ(printed["estimators"]["fusion"]["yaw_rate_noise_deg_s"], 0.3);
  EXPECT_EQ(printed["calibration"]["max_yaw_rate_deg_s"], 2.0);
  // Every key given above is printed (the printed config is complete), and nothing else is added to
  // the blocks read here.
  for (const char* block : {"sensors", "calibration"}) {
    for (const auto& [key, value] : j[block].items()) EXPECT_TRUE(printed[block].contains(key)) << key;
  }
  EXPECT_EQ(printed["estimators"]["fusion"].size(), j["estimators"]["fusion"].size());
  // The default printed config reads back to the defaults.
  const RunConfig d = run_config_from_json(run_config_to_json(RunConfig{}), "d.json");
  EXPECT_EQ(run_config_to_json(d).dump(), run_config_to_json(RunConfig{}).dump());
}

TEST(BeyondKeys, BadValuesNameTheKeyPath) {
  EXPECT_EQ(run_config_error_of(R"({"estimators": {"fusion": {"tire_noise": 1}}})"),
            "cfg.json: key 'estimators.fusion.tire_noise': unknown key");
  // The ukf estimator is gone (it equalled ekf): its block and its id say so.
  EXPECT_EQ(
      run_config_error_of(R"({"estimators": {"ukf": {"kappa": 1}}})"),
      "cfg.json: key 'estimators.ukf': the ukf estimator was removed in 0.2.0 (it equalled ekf): delete "
      "this block");
  // So is fusion's λ (innovation-based inflation of R2): each of its three keys names the removal.
  for (const std::string key : {"adaptive_tire_noise", "innovation_window_s", "innovation_threshold"})
    EXPECT_EQ(
        run_config_error_of(R"({"estimators": {"fusion": {")" + key + R"(": 1}}})"),
        "cfg.json: key 'estimators.fusion." + key +
            "': removed in 0.2.0 (the innovation-based inflation of R2 did not pay its way): delete it");
  EXPECT_EQ(run_config_error_of(R"({"sensors": {"ay_latency_s": -0.04}})"),
            "cfg.json: key 'sensors.ay_latency_s': must be >= 0 (got -0.04)");
  EXPECT_EQ(run_config_error_of(R"({"sensors": {"accelerometer_source": "imu"}})"),
            "cfg.json: key 'sensors.accelerometer_source': unknown value 'imu' (known: cg, sprung_mass)");
  EXPECT_EQ(run_config_error_of(R"({"calibration": {"mode": "manual"}})"),
            "cfg.json: key 'calibration.mode': unknown value 'manual' (known: off, window, auto)");
  EXPECT_EQ(run_config_error_of(R"({"calibration": {"mode": "window", "start_s": 2, "end_s": 1}})"),
            "cfg.json: key 'calibration.end_s': must be > start_s in mode 'window' (got 2 and 1)");
  EXPECT_EQ(run_config_error_of(R"({"calibration": {"window": [0, 1]}})"),
            "cfg.json: key 'calibration.window': unknown key");
}

}  // namespace
}  // namespace sideslip
