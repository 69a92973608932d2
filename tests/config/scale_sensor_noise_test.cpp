// scale_sensor_noise (sweep_config.hpp) scales the members of kNoiseStreamSigmas, the one list of the
// sensors' random errors, and no other setting of the sensors table.
#include <gtest/gtest.h>

#include "sideslip/config/sweep_config.hpp"
#include "sideslip/sensors/sensor_settings_table.hpp"

namespace sideslip {
namespace {

bool is_noise_stream_sigma(double SensorSettings::*member) {
  for (const auto& stream_sigma : kNoiseStreamSigmas)
    if (stream_sigma.second == member) return true;
  return false;
}

TEST(ScaleSensorNoise, ScalesExactlyTheNoiseStreamSigmas) {
  // GIVEN every number setting at a distinct value WHEN scaled by 3 THEN the listed σ are tripled and
  // every other number setting (and the choices) keep their value.
  SensorSettings s = paper_sensor_settings();
  double value = 0.125;
  for (const SettingField<SensorSettings>& field : sensor_settings_table())
    if (field.kind == SettingKind::kNumber) s.*field.number = (value += 0.25);
  const SensorSettings scaled = scale_sensor_noise(s, 3.0);
  for (const SettingField<SensorSettings>& field : sensor_settings_table()) {
    if (field.kind == SettingKind::kChoice) {
      EXPECT_EQ(field.choice.get(scaled), field.choice.get(s)) << field.key;
      continue;
    }
    if (field.kind != SettingKind::kNumber) continue;
    const double expected = is_noise_stream_sigma(field.number) ? 3.0 * (s.*field.number) : s.*field.number;
    EXPECT_EQ(scaled.*field.number, expected) << field.key;
  }
}

TEST(ScaleSensorNoise, ScaleZeroLeavesNoRandomDraw) {
  SensorSettings s = paper_sensor_settings();
  s.ay_drift_mps2_sqrt_s = 0.1;
  s.sample_time_jitter_s = 0.002;
  const SensorSettings none = scale_sensor_noise(s, 0.0);
  for (const auto& stream_sigma : kNoiseStreamSigmas) EXPECT_EQ(none.*stream_sigma.second, 0.0);
}

}  // namespace
}  // namespace sideslip
