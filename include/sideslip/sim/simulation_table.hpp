#pragma once
// The file format of a simulation: the SI result as a CarSim-style table (CarSim's column names and
// units: km/h, g, deg, deg/s, rpm; column_map's defaults, docs/formats.md#units), which `simulate -o`
// writes through the CSV writer. Nothing reads it back in the process: the readers take the Trace.
#include <string>
#include <vector>

#include "sideslip/formats/maneuver_table.hpp"
#include "sideslip/sim/simulator.hpp"

namespace sideslip::sim {

// The columns of the table, in order.
const std::vector<std::string>& simulator_column_names();

// The result's samples in those columns and units (source: the trace's).
ManeuverTable simulation_table(const SimulationResult& result);

}  // namespace sideslip::sim
