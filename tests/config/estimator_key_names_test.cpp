// The estimators check their settings again at construction (the cross-checks, and values the reader
// cannot see, such as a degree setting that rounds to 0 rad). Their messages must name the config key as
// the user writes it (`..._deg_s`, not the SI field `..._rad_s`), and show the value in that key's unit.
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/io_test_support.hpp"
#include "sideslip/config/run_config_json.hpp"
#include "sideslip/external/estimator_by_id.hpp"
#include "sideslip/units.hpp"
#include "support/big_suv_params.hpp"

namespace sideslip {
namespace {

using test::error_of;
using test::run_config_error_of;

// The key an estimator's message names: "key 'a.b.c': ...".
std::string named_key(const std::string& message) {
  const std::string open = "key '";
  const std::size_t at = message.find(open);
  if (at == std::string::npos) return "";
  const std::size_t from = at + open.size();
  return message.substr(from, message.find('\'', from) - from);
}

// Whether the dotted `key` is a key of the printed config, i.e. one a user can write.
bool is_config_key(const std::string& key) {
  const nlohmann::json printed = run_config_to_json(RunConfig{});
  const nlohmann::json* node = &printed;
  std::size_t from = 0;
  while (from <= key.size()) {
    const std::size_t dot = std::min(key.find('.', from), key.size());
    const std::string part = key.substr(from, dot - from);
    if (!node->is_object() || !node->contains(part)) return false;
    node = &(*node)[part];
    from = dot + 1;
  }
  return !key.empty();
}

std::string construction_error(const std::string& id, const EstimatorSettings& s) {
  return error_of([&] { make_estimator(id, testing::big_suv_params(), s); }, id);
}

struct BadSetting {
  std::string estimator;
  std::string key;  // as written in a config file
  std::function<void(EstimatorSettings&)> spoil;
};

TEST(EstimatorKeyNames, EveryRejectedSettingIsNamedByItsConfigKey) {
  const double bad_deg_s = -0.5;
  const double bad_rad_s = units::deg_to_rad(bad_deg_s);
  const std::vector<BadSetting> cases = {
      {"aoki", "estimators.period_s", [](auto& s) { s.period_s = 0.0; }},
      {"aoki", "estimators.yaw_rate_threshold_deg_s",
       [&](auto& s) { s.yaw_rate_threshold_rad_s = bad_rad_s; }},
      {"aoki", "estimators.min_speed_mps", [](auto& s) { s.min_speed_mps = 0.0; }},
      {"aoki", "estimators.aoki.min_speed_mps", [](auto& s) { s.aoki.min_speed_mps = 0.0; }},
      {"fw", "estimators.fw.alpha", [](auto& s) { s.fw.alpha = 0.0; }},
      {"ekf", "estimators.ekf.yaw_rate_noise_deg_s",
       [&](auto& s) { s.ekf.yaw_rate_noise_rad_s = bad_rad_s; }},
      {"ekf", "estimators.ekf.accel_noise_mps2", [](auto& s) { s.ekf.accel_noise_mps2 = 0.0; }},
      {"ekf", "estimators.ekf.speed_noise_mps", [](auto& s) { s.ekf.speed_noise_mps = 0.0; }},
      {"ekf", "estimators.ekf.initial_vx_std_mps", [](auto& s) { s.ekf.initial_vx_std_mps = 0.0; }},
      {"ekf", "estimators.ekf.initial_vy_std_mps", [](auto& s) { s.ekf.initial_vy_std_mps = 0.0; }},
      {"fusion", "estimators.fusion.yaw_rate_noise_deg_s",
       [&](auto& s) { s.fusion.yaw_rate_noise_rad_s = bad_rad_s; }},
      {"fusion", "estimators.fusion.accel_noise_mps2", [](auto& s) { s.fusion.accel_noise_mps2 = 0.0; }},
      {"fusion", "estimators.fusion.speed_noise_mps", [](auto& s) { s.fusion.speed_noise_mps = 0.0; }},
      {"fusion", "estimators.fusion.input_noise_window_s",
       [](auto& s) { s.fusion.input_noise_window_s = 0.0; }},
      {"fusion", "estimators.fusion.input_noise_threshold",
       [](auto& s) { s.fusion.input_noise_threshold = 1.0; }},
      {"fusion", "estimators.fusion.tire_model_noise_mps2",
       [](auto& s) { s.fusion.tire_model_noise_mps2 = 0.0; }},
      {"fusion", "estimators.fusion.tire_model_noise_mps2",
       [](auto& s) { s.fusion.tire_model_noise_mps2 = 0.5 * s.fusion.accel_noise_mps2; }},
      {"fusion", "estimators.fusion.saturation_noise_mps2",
       [](auto& s) { s.fusion.saturation_noise_mps2 = -1.0; }},
      {"fusion", "estimators.fusion.initial_friction", [](auto& s) { s.fusion.initial_friction = 0.0; }},
      {"fusion", "estimators.fusion.initial_friction_std",
       [](auto& s) { s.fusion.initial_friction_std = -1.0; }},
      {"fusion", "estimators.fusion.friction_random_walk_sqrt_s",
       [](auto& s) { s.fusion.friction_random_walk_sqrt_s = -1.0; }},
      {"fusion", "estimators.fusion.min_friction", [](auto& s) { s.fusion.min_friction = 0.0; }},
      {"fusion", "estimators.fusion.max_friction", [](auto& s) { s.fusion.max_friction = 0.0; }},
      {"fusion", "estimators.fusion.max_friction",
       [](auto& s) { s.fusion.max_friction = 0.5 * s.fusion.min_friction; }},
      {"fusion", "estimators.fusion.initial_friction",
       [](auto& s) { s.fusion.initial_friction = 2.0 * s.fusion.max_friction; }},
      {"fusion", "estimators.fusion.initial_bias_std_mps2",
       [](auto& s) { s.fusion.initial_bias_std_mps2 = -1.0; }},
      {"fusion", "estimators.fusion.bias_random_walk_mps2_sqrt_s",
       [](auto& s) { s.fusion.bias_random_walk_mps2_sqrt_s = -1.0; }},
      {"fusion", "estimators.fusion.initial_road_gravity_std_mps2",
       [](auto& s) { s.fusion.initial_road_gravity_std_mps2 = -1.0; }},
      {"fusion", "estimators.fusion.road_gravity_random_walk_mps2_sqrt_s",
       [](auto& s) { s.fusion.road_gravity_random_walk_mps2_sqrt_s = -1.0; }},
      {"fusion", "estimators.fusion.initial_scale_std", [](auto& s) { s.fusion.initial_scale_std = -1.0; }},
      {"fusion", "estimators.fusion.scale_random_walk_sqrt_s",
       [](auto& s) { s.fusion.scale_random_walk_sqrt_s = -1.0; }},
      {"fusion", "estimators.fusion.initial_vx_std_mps", [](auto& s) { s.fusion.initial_vx_std_mps = 0.0; }},
      {"fusion", "estimators.fusion.initial_vy_std_mps", [](auto& s) { s.fusion.initial_vy_std_mps = 0.0; }},
  };
  for (const BadSetting& c : cases) {
    EstimatorSettings s;
    c.spoil(s);
    const std::string message = construction_error(c.estimator, s);
    EXPECT_EQ(named_key(message), c.key) << message;
    EXPECT_TRUE(is_config_key(c.key)) << c.key;
    // A degree key shows the value in degrees, as the user wrote it.
    if (c.key.ends_with("_deg_s")) {
      EXPECT_TRUE(message.ends_with("got -0.5")) << message;
    }
  }
}

TEST(EstimatorKeyNames, ConfigValuesTheEstimatorRejectsAreNamedAsWritten) {
  // GIVEN configs the reader accepts WHEN the estimator is built from them (as `sideslip run` does)
  // THEN its message names the key of the config file. 5e-324 deg/s is > 0 but rounds to 0 rad/s.
  const auto error_building = [](const std::string& text, const std::string& id) {
    const RunConfig config = run_config_from_json(nlohmann::json::parse(text), "cfg.json");
    return error_of([&] { make_estimator(id, testing::big_suv_params(), config.estimators); }, text);
  };
  EXPECT_EQ(error_building(R"({"estimators": {"fusion": {"yaw_rate_noise_deg_s": 5e-324}}})", "fusion"),
            "key 'estimators.fusion.yaw_rate_noise_deg_s': must be a finite number > 0, got 0");
  EXPECT_EQ(error_building(R"({"estimators": {"ekf": {"yaw_rate_noise_deg_s": 5e-324}}})", "ekf"),
            "key 'estimators.ekf.yaw_rate_noise_deg_s': must be a finite number > 0, got 0");
  EXPECT_EQ(
      error_building(R"({"estimators": {"fusion": {"min_friction": 0.9, "max_friction": 0.5}}})", "fusion"),
      "key 'estimators.fusion.max_friction': must be >= estimators.fusion.min_friction = 0.9, got 0.5");
  EXPECT_EQ(error_building(R"({"estimators": {"fusion": {"initial_friction": 1.2, "max_friction": 1.0}}})",
                           "fusion"),
            "key 'estimators.fusion.initial_friction': must lie in [estimators.fusion.min_friction, "
            "estimators.fusion.max_friction] = [0.1, 1], got 1.2");
  // What the reader itself rejects it names with the file, under the same key.
  EXPECT_EQ(run_config_error_of(R"({"estimators": {"fusion": {"yaw_rate_noise_deg_s": 0}}})"),
            "cfg.json: key 'estimators.fusion.yaw_rate_noise_deg_s': must be > 0 (got 0)");
}

}  // namespace
}  // namespace sideslip
