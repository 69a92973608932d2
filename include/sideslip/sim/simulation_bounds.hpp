#pragma once
// The values the reference simulator admits for the numbers of a request, one bound each: `simulate`'s
// flags, a sweep case's keys and grid values (config/sweep_config), the vehicle file's tire section
// (config/sim_vehicle_json) and the simulator itself check against these, with out_of_bounds
// (setting_table.hpp) for the message.
#include "sideslip/setting_table.hpp"

namespace sideslip::sim {

// Entry speed, held by the speed controller (km/h).
inline constexpr SettingBounds kEntrySpeedKmhBounds{0.0, 300.0, true, false};
// A tire-road friction coefficient µ: each side of a surface, and the tire's reference friction.
inline constexpr SettingBounds kFrictionBounds{0.0, 2.0, true, false};
// p of the slip stiffnesses' friction dependence, (µ/µ_ref)^p (tire.hpp).
inline constexpr SettingBounds kStiffnessFrictionExponentBounds{0.0, 1.0, false, false};

}  // namespace sideslip::sim
