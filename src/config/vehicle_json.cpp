#include "sideslip/config/vehicle_json.hpp"

#include <fmt/format.h>

#include "sideslip/config/physical_range.hpp"
#include "sideslip/formats/json_reader.hpp"

namespace sideslip {
namespace {

// Physically possible values for a road vehicle, from a 50 kg microcar or quad to a 100 t road
// train (docs/config.md#vehicle-files, configs/vehicles/README.md). Far wider than any real car, so that they
// reject only typos and overflows (18446744073709551615 kg), never an unusual vehicle.
constexpr PhysicalRange kRanges[] = {
    {"mass_kg", 50.0, 100000.0, "kg"},
    {"yaw_inertia_kgm2", 5.0, 5.0e6, "kg m2"},
    {"cg_to_front_axle_m", 0.05, 15.0, "m"},
    {"cg_to_rear_axle_m", 0.05, 15.0, "m"},
    {"cornering_stiffness_front_n_per_rad", 500.0, 1.0e7, "N/rad"},
    {"cornering_stiffness_rear_n_per_rad", 500.0, 1.0e7, "N/rad"},
    {"track_width_m", 0.3, 4.0, "m"},
    {"cg_height_m", 0.05, 5.0, "m"},
    {"wheel_radius_m", 0.1, 1.5, "m"},
    {"steering_ratio", 1.0, 50.0, ""},
};

double in_range(JsonObjectReader& r, std::string_view key) {
  return within_physical_range(r, key, key, r.number(key), kRanges);
}

}  // namespace

VehicleFile vehicle_from_json(const nlohmann::json& j, const std::string& source, const std::string& path) {
  JsonObjectReader r(j, source, path);
  VehicleFile out;
  VehicleParams& v = out.params;
  v.name = r.string_or("name", "unnamed");
  v.mass_kg = in_range(r, "mass_kg");
  v.yaw_inertia_kgm2 = in_range(r, "yaw_inertia_kgm2");
  v.cg_to_front_axle_m = in_range(r, "cg_to_front_axle_m");
  v.cg_to_rear_axle_m = in_range(r, "cg_to_rear_axle_m");
  v.cornering_stiffness_front_n_per_rad = in_range(r, "cornering_stiffness_front_n_per_rad");
  v.cornering_stiffness_rear_n_per_rad = in_range(r, "cornering_stiffness_rear_n_per_rad");
  v.track_width_m = in_range(r, "track_width_m");
  v.cg_height_m = in_range(r, "cg_height_m");
  v.wheel_radius_m = in_range(r, "wheel_radius_m");
  v.steering_ratio = in_range(r, "steering_ratio");
  if (r.has("simulation")) {
    out.simulation = r.value("simulation");
    if (!out.simulation.is_object()) r.fail("simulation", "expected an object");
  }
  r.finish();
  return out;
}

VehicleFile load_vehicle_file(const std::string& path) {
  return vehicle_from_json(parse_json_file(path), path);
}

nlohmann::json with_cornering_stiffnesses(nlohmann::json original, double front_n_per_rad,
                                          double rear_n_per_rad) {
  original["cornering_stiffness_front_n_per_rad"] = front_n_per_rad;
  original["cornering_stiffness_rear_n_per_rad"] = rear_n_per_rad;
  return original;
}

}  // namespace sideslip
