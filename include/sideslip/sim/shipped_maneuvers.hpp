#pragma once
// The maneuvers shipped in configs/maneuvers/ (one <name>.json each, levels in configs/maneuvers/README.md):
// the names `simulate --maneuver` admits, in the order the help, the messages and docs/simulator.md list
// them. A test holds this list to the directory and the docs.
#include <string>
#include <string_view>
#include <vector>

namespace sideslip::sim {

inline constexpr std::string_view kShippedManeuvers[] = {
    "dlc",        "slalom",          "constant_steer",   "constant_steer_mild",     "constant_steer_limit",
    "sine_steer", "sine_steer_mild", "sine_steer_limit", "sine_steer_limit_low_mu", "straight_bank",
};

std::vector<std::string> shipped_maneuver_names();

// The names in short, variants after their base name: "dlc | slalom | constant_steer[_mild|_limit] | …"
// (a name that extends the preceding base name by "_…" joins its brackets).
std::string shipped_maneuvers_summary();

}  // namespace sideslip::sim
