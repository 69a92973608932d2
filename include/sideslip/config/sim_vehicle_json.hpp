#pragma once
// The "simulation" section of a vehicle JSON → the simulator's SimVehicle (keys documented in
// configs/vehicles/README.md). Strict: unknown keys and non-physical values name the key path; the
// tire is then calibrated to the nominal axle stiffnesses (sim::fit_cornering_stiffness).
#include <span>
#include <string>

#include "sideslip/config/physical_range.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/sim/sim_vehicle.hpp"

namespace sideslip::sim {

SimVehicle sim_vehicle_from_file(const VehicleFile& file, const std::string& source);
SimVehicle load_sim_vehicle(const std::string& path);

// The required number keys of each object of the section, the members they set and their physical
// ranges (the reader's tables; the optional tire keys and the checks across keys are the reader's own).
struct SimVehiclePhysicalKeys {
  std::span<const PhysicalKey<SimVehicle>> body;  // directly below "simulation"
  std::span<const PhysicalKey<SimVehicle>> suspension;
  std::span<const PhysicalKey<TireParams>> tire;
  std::span<const PhysicalKey<SimVehicle>> drivetrain;
  std::span<const PhysicalKey<SimVehicle>> resistance;
};
SimVehiclePhysicalKeys sim_vehicle_physical_keys();
// The optional tire.cornering_stiffness_peak_load_n, c2, the load of the largest cornering stiffness:
// beyond a tire's rated load (a small car tire ≈ 4 kN, a truck's ≈ 40 kN), within the range of Fz0.
inline constexpr PhysicalRange kPeakLoadRange{100.0, 2.0e5, "N"};

}  // namespace sideslip::sim
