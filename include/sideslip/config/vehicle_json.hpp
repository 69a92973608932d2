#pragma once
// Vehicle JSON (docs/config.md#vehicle-files, configs/vehicles/README.md): the estimator parameters at
// the top level, the simulator's own data under "simulation" (kept as JSON here; sim/ parses it strictly).
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "sideslip/config/physical_range.hpp"

#include "sideslip/formats/vehicle_params_json.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip {

struct VehicleFile {
  VehicleParams params;
  nlohmann::json simulation;  // null when absent
};

// Reads and validates a vehicle file; unknown keys and non-physical values name the key.
VehicleFile load_vehicle_file(const std::string& path);
VehicleFile vehicle_from_json(const nlohmann::json& j, const std::string& source,
                              const std::string& path = "");
// The top-level number keys, the members they set and their physical ranges (the reader's table).
std::span<const PhysicalKey<VehicleParams>> vehicle_physical_keys();

// The vehicle file `original` (a JSON object as read) with its two axle cornering stiffnesses replaced
// and every other key kept, the simulation section included (sideslip identify writes it).
nlohmann::json with_cornering_stiffnesses(nlohmann::json original, double front_n_per_rad,
                                          double rear_n_per_rad);

}  // namespace sideslip
