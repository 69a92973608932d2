#include "sideslip/config/vehicle_json.hpp"

#include <fmt/format.h>

#include "sideslip/config/physical_range.hpp"
#include "sideslip/formats/json_reader.hpp"

namespace sideslip {
namespace {

// Physically possible values for a road vehicle, from a 50 kg microcar or quad to a 100 t road
// train (docs/config.md#vehicle-files, configs/vehicles/README.md). Far wider than any real car, so that they
// reject only typos and overflows (18446744073709551615 kg), never an unusual vehicle.
using V = VehicleParams;
constexpr PhysicalKey<V> kKeys[] = {
    {"mass_kg", &V::mass_kg, {50.0, 100000.0, "kg"}},
    {"yaw_inertia_kgm2", &V::yaw_inertia_kgm2, {5.0, 5.0e6, "kg m2"}},
    {"cg_to_front_axle_m", &V::cg_to_front_axle_m, {0.05, 15.0, "m"}},
    {"cg_to_rear_axle_m", &V::cg_to_rear_axle_m, {0.05, 15.0, "m"}},
    {"cornering_stiffness_front_n_per_rad", &V::cornering_stiffness_front_n_per_rad, kAxleCorneringStiffnessRange},
    {"cornering_stiffness_rear_n_per_rad", &V::cornering_stiffness_rear_n_per_rad, kAxleCorneringStiffnessRange},
    {"track_width_m", &V::track_width_m, {0.3, 4.0, "m"}},
    {"cg_height_m", &V::cg_height_m, {0.05, 5.0, "m"}},
    {"wheel_radius_m", &V::wheel_radius_m, {0.1, 1.5, "m"}},
    {"steering_ratio", &V::steering_ratio, {1.0, 50.0, ""}},
};

}  // namespace

VehicleFile vehicle_from_json(const nlohmann::json& j, const std::string& source, const std::string& path) {
  JsonObjectReader r(j, source, path);
  VehicleFile out;
  VehicleParams& v = out.params;
  v.name = r.string_or("name", "unnamed");
  read_physical_keys<V>(r, kKeys, v);
  if (r.has("simulation")) {
    out.simulation = r.value("simulation");
    if (!out.simulation.is_object()) r.fail("simulation", "expected an object");
  }
  r.finish();
  return out;
}

std::span<const PhysicalKey<VehicleParams>> vehicle_physical_keys() { return kKeys; }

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
