// kNoiseStreamSigmas (sensor_model.hpp) is the one list of the sensors' random errors: the sweep's
// noise_scale scales exactly its members. Held here to what make_measurements does: a sensor setting
// draws from the random number streams (its readings change with the seed) exactly when the list
// names it.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "sideslip/sensors/sensor_model.hpp"
#include "sideslip/sensors/sensor_settings_table.hpp"
#include "sensor_test_support.hpp"

namespace sideslip {
namespace {

bool same_readings(const std::vector<Measurement>& a, const std::vector<Measurement>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].yaw_rate_rad_s != b[k].yaw_rate_rad_s || a[k].ax_mps2 != b[k].ax_mps2 ||
        a[k].ay_mps2 != b[k].ay_mps2 || a[k].steer_rad != b[k].steer_rad || a[k].speed_mps != b[k].speed_mps)
      return false;
  return true;
}

TEST(NoiseStreamSigmas, ListsExactlyTheSettingsWhoseReadingsDependOnTheSeed) {
  // GIVEN each number setting of the sensors table alone moved off its default (by a small valid step)
  // WHEN the same truth is measured with two seeds THEN the readings differ exactly for the settings
  // kNoiseStreamSigmas lists (biases, latencies, quantization steps and the radius scale are
  // deterministic).
  const Trace truth = smooth_truth(50);
  VehicleParams vehicle;
  vehicle.wheel_radius_m = 0.38;
  std::set<std::string> seed_dependent, listed;
  for (const SettingField<SensorSettings>& field : sensor_settings_table()) {
    if (field.kind != SettingKind::kNumber) continue;
    SensorSettings s = no_noise_sensor_settings();
    s.*field.number += 0.01;
    const bool differs = !same_readings(make_measurements(truth, s, vehicle, 1, 0),
                                        make_measurements(truth, s, vehicle, 2, 0));
    if (differs) seed_dependent.insert(std::string(field.key));
    for (const auto& stream_sigma : kNoiseStreamSigmas)
      if (stream_sigma.second == field.number) listed.insert(std::string(field.key));
  }
  EXPECT_EQ(seed_dependent, listed);
  EXPECT_EQ(listed.size(), std::size(kNoiseStreamSigmas));  // every listed member is a table setting
}

TEST(NoiseStreamSigmas, EachStreamHasOneSigmaAndEachSigmaOneStream) {
  const std::size_t n = std::size(kNoiseStreamSigmas);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      EXPECT_NE(kNoiseStreamSigmas[i].first, kNoiseStreamSigmas[j].first) << i << ", " << j;
      EXPECT_NE(kNoiseStreamSigmas[i].second, kNoiseStreamSigmas[j].second) << i << ", " << j;
    }
}

}  // namespace
}  // namespace sideslip
