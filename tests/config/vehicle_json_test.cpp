#include "sideslip/config/vehicle_json.hpp"

#include <gtest/gtest.h>

#include <string>

#include "support/io_test_support.hpp"
#include "sideslip/error.hpp"

namespace sideslip {
namespace {

nlohmann::json suv_json() {
  return nlohmann::json::parse(R"({"mass_kg": 1860, "yaw_inertia_kgm2": 3438.5, "cg_to_front_axle_m": 1.2466,
    "cg_to_rear_axle_m": 1.7034, "cornering_stiffness_front_n_per_rad": 131600,
    "cornering_stiffness_rear_n_per_rad": 97800, "track_width_m": 1.6, "cg_height_m": 0.72,
    "wheel_radius_m": 0.38, "steering_ratio": 17.5})");
}

std::string vehicle_error_of(const nlohmann::json& j) {
  return test::error_of([&] { vehicle_from_json(j, "v.json"); });
}

TEST(VehicleJson, ShippedBigSuvHasThePublicValues) {
  // docs/paper_equations.md, "Public facts": CarSim E-Class SUV.
  const VehicleParams v =
      load_vehicle_file(std::string(SIDESLIP_SOURCE_DIR) + "/configs/vehicles/big_suv.json").params;
  EXPECT_EQ(v.mass_kg, 1860.0);
  EXPECT_EQ(v.yaw_inertia_kgm2, 3438.5);
  EXPECT_EQ(v.cg_to_front_axle_m, 1.2466);
  EXPECT_EQ(v.cg_to_rear_axle_m, 1.7034);
  EXPECT_EQ(v.cornering_stiffness_front_n_per_rad, 131600.0);
  EXPECT_EQ(v.cornering_stiffness_rear_n_per_rad, 97800.0);
  EXPECT_EQ(v.wheel_radius_m, 0.38);
  EXPECT_EQ(v.steering_ratio, 17.5);
  // Understeer (a Cf < b Cr) gives a stable single-track model at every speed.
  EXPECT_LT(v.cg_to_front_axle_m * v.cornering_stiffness_front_n_per_rad,
            v.cg_to_rear_axle_m * v.cornering_stiffness_rear_n_per_rad);
}

TEST(VehicleJson, RoundTripsThroughToJson) {
  const VehicleParams v = vehicle_from_json(suv_json(), "v.json").params;
  const VehicleParams again = vehicle_from_json(vehicle_to_json(v), "again.json").params;
  EXPECT_EQ(vehicle_to_json(v).dump(), vehicle_to_json(again).dump());
}

TEST(VehicleJson, UnknownKeysAndNonPhysicalValuesNameTheKey) {
  auto j = suv_json();
  j["mass_kg"] = 0;
  EXPECT_EQ(vehicle_error_of(j),
            "v.json: key 'mass_kg': 0 is outside the physical range of a road vehicle, 50 to 100000 kg");
  j = suv_json();
  j["cg_to_rear_axle_m"] = -1.7;
  EXPECT_EQ(
      vehicle_error_of(j),
      "v.json: key 'cg_to_rear_axle_m': -1.7 is outside the physical range of a road vehicle, 0.05 to 15 m");
  j = suv_json();
  j["wheelbase_m"] = 2.95;
  EXPECT_EQ(vehicle_error_of(j), "v.json: key 'wheelbase_m': unknown key");
  j = suv_json();
  j.erase("yaw_inertia_kgm2");
  EXPECT_EQ(vehicle_error_of(j), "v.json: key 'yaw_inertia_kgm2': required key is missing");
}

}  // namespace
}  // namespace sideslip
