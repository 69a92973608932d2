#pragma once
// ManeuverTable → CarSim-style CSV text (docs/formats.md#maneuver-csv): one header line of names, ", "
// separators, one row per sample; a units row only when the table has units. Numbers are printed with
// a fixed number of decimals per column (by name, CarSim units), chosen so that the kinematic identities
// ay = v̇y + r vx, ax = v̇x − r vy hold on the printed values to ~1e-3 m/s² (tests/sim). Formatting
// is fmt's own (locale-free), so the same table gives the same bytes everywhere; "-0.000" prints as "0.000".
#include <string>
#include <string_view>

#include "sideslip/formats/maneuver_table.hpp"

namespace sideslip {

// Decimals used for a column name (case-insensitive); unknown names get 6.
int maneuver_csv_decimals(std::string_view column_name);
std::string format_maneuver_csv(const ManeuverTable& table);

}  // namespace sideslip
