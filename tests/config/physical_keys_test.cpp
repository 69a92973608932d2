// The vehicle file's number keys are read through one table each (PhysicalKey: key, member, range;
// config/physical_range.hpp): every row sets its own member and refuses a value just past its range
// with the range's message, and the shipped file has no number key the tables and the readers' few
// own keys do not know.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "support/io_test_support.hpp"

namespace sideslip {
namespace {

const std::string kShippedVehicle = std::string(SIDESLIP_SOURCE_DIR) + "/configs/vehicles/big_suv.json";

// A value inside the range next to `current` (which the file holds), so that the checks across keys
// still pass.
double nearby(double current, const PhysicalRange& range) {
  const double step = 1e-9 * (range.max - range.min);
  return current + step <= range.max ? current + step : current - step;
}

TEST(PhysicalKeys, TopLevelRowsSetTheirMemberAndKeepTheirRange) {
  const nlohmann::json shipped = parse_json_file(kShippedVehicle);
  std::set<std::string> table_keys;
  for (const PhysicalKey<VehicleParams>& k : vehicle_physical_keys()) {
    const std::string key(k.key);
    table_keys.insert(key);
    nlohmann::json j = shipped;
    const double v = nearby(j.at(key).get<double>(), k.range);
    j[key] = v;
    EXPECT_EQ(vehicle_from_json(j, "v.json").params.*k.member, v) << key;
    j[key] = std::nextafter(k.range.max, INFINITY);
    EXPECT_NE(test::error_of([&] { vehicle_from_json(j, "v.json"); })
                  .find(fmt::format("v.json: key '{}': {} is outside the physical range of a road vehicle, {} to {}",
                                    key, j[key].get<double>(), k.range.min, k.range.max)),
              std::string::npos)
        << key;
  }
  for (const auto& [key, value] : shipped.items())
    if (value.is_number()) {
      EXPECT_TRUE(table_keys.contains(key)) << key << " is read outside the table";
    }
}

template <typename S, typename Member>
void expect_section_rows(const std::string& section, std::span<const PhysicalKey<S>> keys, Member member_of,
                         std::set<std::string>& known) {
  const VehicleFile shipped = load_vehicle_file(kShippedVehicle);
  for (const PhysicalKey<S>& k : keys) {
    const std::string key(k.key);
    const std::string path = section.empty() ? key : section + "/" + key;
    known.insert(path);
    VehicleFile file = shipped;
    nlohmann::json& value = file.simulation[nlohmann::json::json_pointer("/" + path)];
    const double v = nearby(value.get<double>(), k.range);
    value = v;
    const sim::SimVehicle read = sim::sim_vehicle_from_file(file, "v.json");
    EXPECT_EQ(member_of(read).*k.member, v) << path;
    value = std::nextafter(k.range.min, -INFINITY);
    const std::string dotted = section.empty() ? key : section + "." + key;
    EXPECT_NE(test::error_of([&] { sim::sim_vehicle_from_file(file, "v.json"); })
                  .find(fmt::format("key 'simulation.{}': {} is outside the physical range", dotted, value.get<double>())),
              std::string::npos)
        << path;
  }
}

TEST(PhysicalKeys, SimulationRowsSetTheirMemberAndKeepTheirRange) {
  const sim::SimVehiclePhysicalKeys keys = sim::sim_vehicle_physical_keys();
  const auto whole = [](const sim::SimVehicle& v) -> const sim::SimVehicle& { return v; };
  std::set<std::string> known;
  expect_section_rows<sim::SimVehicle>("", keys.body, whole, known);
  expect_section_rows<sim::SimVehicle>("suspension", keys.suspension, whole, known);
  expect_section_rows<sim::TireParams>("tire", keys.tire,
                                       [](const sim::SimVehicle& v) -> const sim::TireParams& { return v.tire; }, known);
  expect_section_rows<sim::SimVehicle>("drivetrain", keys.drivetrain, whole, known);
  expect_section_rows<sim::SimVehicle>("resistance", keys.resistance, whole, known);
  // The reader's own number keys: checked against the whole (sprung mass), against other keys (shape
  // factors) or optional (the tire's friction terms and its rear-axle fit).
  for (const char* own : {"sprung_mass_kg", "tire/shape_lateral", "tire/shape_longitudinal",
                          "tire/stiffness_friction_exponent", "tire/reference_friction",
                          "tire/cornering_stiffness_peak_load_n", "tire/rear_shape_lateral",
                          "tire/rear_curvature_lateral", "tire/axle_cornering_stiffness_front_n_per_rad",
                          "tire/axle_cornering_stiffness_rear_n_per_rad"})
    known.insert(own);
  const VehicleFile shipped = load_vehicle_file(kShippedVehicle);
  for (const auto& [key, value] : shipped.simulation.items()) {
    if (value.is_number()) {
      EXPECT_TRUE(known.contains(key)) << key;
    }
    if (!value.is_object()) continue;
    for (const auto& [inner, v] : value.items()) {
      if (v.is_number()) {
        EXPECT_TRUE(known.contains(key + "/" + inner)) << key << "." << inner;
      }
    }
  }
}

}  // namespace
}  // namespace sideslip
