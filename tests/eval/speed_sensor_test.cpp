// run_pipeline tells every estimator what the run's speed signal measures (Estimator::describe_speed,
// sensors/sensor_model.hpp speed_sensor): fusion's speed model changes the estimate exactly when the
// speed is a mean that includes the steered wheels.
#include <gtest/gtest.h>

#include <string>

#include "sideslip/eval/run_config.hpp"
#include "sideslip/eval/run_pipeline.hpp"
#include "sideslip/truth/truth_source.hpp"
#include "support/big_suv_params.hpp"
#include "support/cli_runner.hpp"

namespace sideslip {
namespace {

const std::string kWheelManeuver = testing::kSourceDir + "/data/maneuvers/dlc_high_mu.csv";

// fusion's mean |β̂ − β| (deg) on the shipped DLC, whose CSV has the four wheel spins, with the speed from
// `axle` and the steered-wheel model on or off.
double fusion_mean_error(WheelAxle axle, SpeedSource source, bool steered_wheel_speed) {
  RunConfig config;
  config.estimator_ids = {"fusion"};
  config.sensors.speed_source = source;
  config.sensors.wheel_axle = axle;
  config.estimators.fusion.steered_wheel_speed = steered_wheel_speed;
  const VehicleParams vehicle = testing::big_suv_params();
  const auto truth = read_truth(log_file_spec(kWheelManeuver, config), config, vehicle, "key 'window'");
  EstimatorSet estimators(config, vehicle);
  return run_pipeline(truth.at_period, vehicle, config, estimators, 0, kWheelManeuver)
      .result.metrics.front()
      .mean_abs_deg;
}

TEST(SpeedSensor, ReachesFusionThroughTheRunPipeline) {
  const double all_four = fusion_mean_error(WheelAxle::kBoth, SpeedSource::kWheels, true);
  const double all_four_as_vx = fusion_mean_error(WheelAxle::kBoth, SpeedSource::kWheels, false);
  EXPECT_NE(all_four, all_four_as_vx);  // the four-wheel mean: the model acts
  // The rear axle rolls along x and the true vx is vx: the model is the paper's H1, bit for bit.
  EXPECT_EQ(fusion_mean_error(WheelAxle::kRear, SpeedSource::kWheels, true),
            fusion_mean_error(WheelAxle::kRear, SpeedSource::kWheels, false));
  EXPECT_EQ(fusion_mean_error(WheelAxle::kBoth, SpeedSource::kTrueVx, true),
            fusion_mean_error(WheelAxle::kBoth, SpeedSource::kTrueVx, false));
}

}  // namespace
}  // namespace sideslip
