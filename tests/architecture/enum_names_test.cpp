// One style for an enum's names (enum_names.hpp): every to_string of an enum in src/ is a lookup in its
// {name, value} array, not a switch of its own, and each array names each value once.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "architecture/repository_files.hpp"
#include "sideslip/eval/offset_calibration.hpp"
#include "sideslip/formats/input_limits.hpp"
#include "sideslip/sensors/sensor_model.hpp"

namespace sideslip::architecture {
namespace {

TEST(EnumNames, EveryToStringIsALookupInItsNames) {
  const std::regex definition(R"(^std::string_view to_string\((.*)\) \{(.*)$)");
  int seen = 0;
  for (const fs::path& file : files_under(kRoot / "src")) {
    if (file.extension() != ".cpp") continue;
    const std::vector<std::string> lines = split_lines(read_text(file));
    for (std::size_t k = 0; k < lines.size(); ++k) {
      std::smatch m;
      if (!std::regex_search(lines[k], m, definition)) continue;
      ++seen;
      EXPECT_NE(m[2].str().find("return name_of(k"), std::string::npos)
          << relative_name(file, kRoot) << ":" << k + 1 << ": " << lines[k] << " (use name_of over the enum's names)";
    }
  }
  EXPECT_GE(seen, 5);  // the sensors' three, the calibration mode, inspect's map status
}

template <typename Enum, std::size_t N>
void expect_each_value_named_once(const EnumName<Enum> (&names)[N]) {
  for (std::size_t i = 0; i < N; ++i) {
    EXPECT_EQ(name_of(names, names[i].second), names[i].first);
    EXPECT_EQ(value_named(names, names[i].first), names[i].second);
    for (std::size_t k = 0; k < i; ++k) EXPECT_NE(names[i].second, names[k].second) << names[i].first;
  }
}

TEST(EnumNames, EachArrayNamesEachValueOnce) {
  expect_each_value_named_once(kSpeedSourceNames);
  expect_each_value_named_once(kWheelAxleNames);
  expect_each_value_named_once(kAccelerometerSourceNames);
  expect_each_value_named_once(kConsistencyNames);
  expect_each_value_named_once(kCalibrationModeNames);
  EXPECT_EQ(value_named(kCalibrationModeNames, "Window"), std::nullopt);  // exact spelling
}

}  // namespace
}  // namespace sideslip::architecture
