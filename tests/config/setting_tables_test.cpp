// The settings tables (setting_table.hpp) against the config they drive: every row sets its own member
// and prints back as read, every bound is enforced by the reader (naming the file and key) and by the
// construction-time check (naming the key), and no key or member appears twice.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "support/io_test_support.hpp"
#include "sideslip/config/run_config_json.hpp"
#include "sideslip/estimators/estimator_settings_table.hpp"
#include "sideslip/estimators/fusion_settings_table.hpp"
#include "sideslip/sensors/sensor_settings_table.hpp"

namespace sideslip {
namespace {

using test::error_of;
using test::run_config_error_of;

// One table and where its block sits in the run config.
template <typename S>
struct Block {
  std::string section;                   // "estimators.fusion"
  nlohmann::json::json_pointer pointer;  // "/estimators/fusion"
  std::span<const SettingField<S>> table;
  std::function<S&(RunConfig&)> settings;  // the struct inside RunConfig
};

Block<SensorSettings> sensors_block() {
  return {"sensors", nlohmann::json::json_pointer("/sensors"), sensor_settings_table(),
          [](RunConfig& c) -> SensorSettings& { return c.sensors; }};
}
Block<EstimatorSettings> estimators_block() {
  return {"estimators", nlohmann::json::json_pointer("/estimators"), estimator_settings_table(),
          [](RunConfig& c) -> EstimatorSettings& { return c.estimators; }};
}
Block<AokiSettings> aoki_block() {
  return {"estimators.aoki", nlohmann::json::json_pointer("/estimators/aoki"), aoki_settings_table(),
          [](RunConfig& c) -> AokiSettings& { return c.estimators.aoki; }};
}
Block<FwSettings> fw_block() {
  return {"estimators.fw", nlohmann::json::json_pointer("/estimators/fw"), fw_settings_table(),
          [](RunConfig& c) -> FwSettings& { return c.estimators.fw; }};
}
Block<EkfSettings> ekf_block() {
  return {"estimators.ekf", nlohmann::json::json_pointer("/estimators/ekf"), ekf_settings_table(),
          [](RunConfig& c) -> EkfSettings& { return c.estimators.ekf; }};
}
Block<FusionSettings> fusion_block() {
  return {"estimators.fusion", nlohmann::json::json_pointer("/estimators/fusion"), fusion_settings_table(),
          [](RunConfig& c) -> FusionSettings& { return c.estimators.fusion; }};
}

// A config that sets one key of the block.
template <typename S>
nlohmann::json config_with(const Block<S>& block, std::string_view key, const nlohmann::json& value) {
  nlohmann::json j = nlohmann::json::object();
  j[block.pointer / std::string(key)] = value;
  return j;
}

// A value the bounds admit, other than `d`.
double admitted_other_than(const SettingBounds& b, double d) {
  for (const double v : {d + 0.5, 2.0 * d + 0.25, d - 0.5, 0.5 * (b.min + b.max)})
    if (std::isfinite(v) && b.admits(v) && v != d) return v;
  ADD_FAILURE() << "no admitted value found for bounds " << b.text();
  return d;
}

template <typename S>
void expect_keys_and_members_unique(const Block<S>& block) {
  std::set<std::string_view> keys;
  for (std::size_t i = 0; i < block.table.size(); ++i) {
    EXPECT_TRUE(keys.insert(block.table[i].key).second) << block.table[i].key << " twice";
    for (std::size_t k = 0; k < i; ++k) {
      const auto &a = block.table[i], &b = block.table[k];
      if (a.kind == SettingKind::kNumber && b.kind == SettingKind::kNumber) {
        EXPECT_NE(a.number, b.number) << a.key << " and " << b.key << " set one member";
      }
      if (a.kind == SettingKind::kFlag && b.kind == SettingKind::kFlag) {
        EXPECT_NE(a.flag, b.flag) << a.key << " and " << b.key << " set one member";
      }
    }
  }
}

// Each key given alone changes its own value in the printed config and nothing else.
template <typename S>
void expect_each_key_sets_its_own_member(const Block<S>& block) {
  const RunConfig default_config;
  const nlohmann::json defaults = run_config_to_json(default_config);
  for (const SettingField<S>& field : block.table) {
    nlohmann::json value;
    const nlohmann::json& before = defaults[block.pointer / std::string(field.key)];
    switch (field.kind) {
      case SettingKind::kNumber:
        value = admitted_other_than(field.bounds, before.get<double>());
        break;
      case SettingKind::kFlag:
        value = !before.get<bool>();
        break;
      case SettingKind::kChoice:
        value =
            std::string(field.choice.name_at(before.get<std::string>() == field.choice.name_at(0) ? 1 : 0));
        break;
      case SettingKind::kPath:  // no run-config block has one (a sweep case's replay block does)
        ADD_FAILURE() << field.key << ": a path row in a run-config block";
        continue;
    }
    const RunConfig read = run_config_from_json(config_with(block, field.key, value), "cfg.json");
    nlohmann::json expected = defaults;
    expected[block.pointer / std::string(field.key)] = value;
    EXPECT_EQ(run_config_to_json(read), expected) << block.section << "." << field.key << " = " << value;
  }
}

// Just outside each finite end of a number's bounds: the reader's message and the check's.
template <typename S>
void expect_bounds_enforced(const Block<S>& block) {
  for (const SettingField<S>& field : block.table) {
    if (field.kind != SettingKind::kNumber) continue;
    std::vector<double> outside;
    if (std::isfinite(field.bounds.min))
      outside.push_back(field.bounds.min_open ? field.bounds.min : field.bounds.min - 1.0);
    if (std::isfinite(field.bounds.max))
      outside.push_back(field.bounds.max_open ? field.bounds.max : field.bounds.max + 1.0);
    for (const double v : outside) {
      const std::string path = block.section + "." + std::string(field.key);
      EXPECT_EQ(run_config_error_of(config_with(block, field.key, v).dump()),
                fmt::format("cfg.json: key '{}': must be {} (got {})", path, field.bounds.text(), v));
      RunConfig c;
      S& s = block.settings(c);
      s.*field.number = field.scale == SettingScale::kDegrees ? units::deg_to_rad(v) : v;
      EXPECT_EQ(error_of([&] { check_settings(block.table, s, block.section); }, path),
                fmt::format("key '{}': must be a finite number {}, got {}", path, field.bounds.text(),
                            value_as_written(field, s)));
    }
    // What JSON cannot carry, code can: a non-finite value is refused whatever the bounds.
    RunConfig c;
    S& s = block.settings(c);
    s.*field.number = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(check_settings(block.table, s, block.section), InputError) << field.key;
  }
}

// An unknown name of a choice is named with the known ones; every known name reads back.
template <typename S>
void expect_choices_named(const Block<S>& block) {
  for (const SettingField<S>& field : block.table) {
    if (field.kind != SettingKind::kChoice) continue;
    const std::string path = block.section + "." + std::string(field.key);
    EXPECT_EQ(run_config_error_of(config_with(block, field.key, "magic").dump()),
              fmt::format("cfg.json: key '{}': unknown value 'magic' (known: {})", path,
                          choice_names(field.choice)));
    for (std::size_t i = 0; !field.choice.name_at(i).empty(); ++i) {
      const std::string name(field.choice.name_at(i));
      RunConfig read = run_config_from_json(config_with(block, field.key, name), "cfg.json");
      EXPECT_EQ(field.choice.get(block.settings(read)), name) << path;
    }
  }
}

template <typename S>
void expect_table_drives_its_block(const Block<S>& block) {
  expect_keys_and_members_unique(block);
  expect_each_key_sets_its_own_member(block);
  expect_bounds_enforced(block);
  expect_choices_named(block);
}

TEST(SettingTables, FusionTableDrivesItsBlock) { expect_table_drives_its_block(fusion_block()); }
TEST(SettingTables, SensorTableDrivesItsBlock) { expect_table_drives_its_block(sensors_block()); }
TEST(SettingTables, PaperEstimatorTablesDriveTheirBlocks) {
  expect_table_drives_its_block(estimators_block());
  expect_table_drives_its_block(aoki_block());
  expect_table_drives_its_block(fw_block());
  expect_table_drives_its_block(ekf_block());
}

// estimators.min_speed_mps = 0 passed the reader (>= 0) and failed at construction (> 0): one bound now.
TEST(SettingTables, TheCommonMinimumSpeedIsCheckedWhereItIsRead) {
  EXPECT_EQ(run_config_error_of(R"({"estimators": {"min_speed_mps": 0}})"),
            "cfg.json: key 'estimators.min_speed_mps': must be > 0 (got 0)");
}

TEST(SettingTables, BoundsReadAsTheMessagesSayThem) {
  EXPECT_EQ(kPositive.text(), "> 0");
  EXPECT_EQ(kNonNegative.text(), ">= 0");
  EXPECT_EQ((SettingBounds{0.5, 1.0, true, true}).text(), "in (0.5, 1)");
  EXPECT_EQ((SettingBounds{-kInfinity, 0.0, false, true, "for a stable observer"}).text(),
            "< 0 for a stable observer");
  EXPECT_EQ((SettingBounds{1.0, 2.0, false, false}).text(), "in [1, 2]");
  EXPECT_TRUE(kAnyNumber.unbounded());
  EXPECT_FALSE(kPositive.admits(0.0));
  EXPECT_TRUE(kNonNegative.admits(0.0));
  EXPECT_FALSE(kAnyNumber.admits(std::numeric_limits<double>::quiet_NaN()));
}

// The two keys the reader checked too loosely before the table (the constructor alone knew κ > 1; p
// in (0.5, 1) was checked after a separate > 0): one bound, the same in the reader and the check.
TEST(SettingTables, FusionRatioAndProbabilityAreCheckedWhereTheyAreRead) {
  EXPECT_EQ(run_config_error_of(R"({"estimators": {"fusion": {"input_noise_threshold": 1}}})"),
            "cfg.json: key 'estimators.fusion.input_noise_threshold': must be > 1 (got 1)");
  EXPECT_EQ(run_config_error_of(R"({"estimators": {"fusion": {"consistency_probability": 0}}})"),
            "cfg.json: key 'estimators.fusion.consistency_probability': must be in (0.5, 1) (got 0)");
  FusionSettings f;
  f.consistency_probability = 1.0;
  EXPECT_EQ(error_of([&] { check_settings(fusion_settings_table(), f, "estimators.fusion"); }),
            "key 'estimators.fusion.consistency_probability': must be a finite number in (0.5, 1), got 1");
}

}  // namespace
}  // namespace sideslip
