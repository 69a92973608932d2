#pragma once
// The physically possible span of a number in a vehicle file (docs/config.md#vehicle-files,
// configs/vehicles/README.md):
// wide enough for a 50 kg microcar and a 100 t road train, so that it rejects only typos and overflows
// (1e300, 1e-300) before they reach a model as an infinite load or a division by almost zero. The
// top-level keys (vehicle_json.cpp) and the simulator's section (sim_vehicle_json.cpp) each keep a
// table of these; the check and its message are one.
#include <span>
#include <string_view>

#include "sideslip/formats/json_reader.hpp"

namespace sideslip {

struct PhysicalRange {
  std::string_view path;  // the key's path below the table's section ("mass_kg", "suspension.roll_…")
  double min, max;
  std::string_view unit;  // for the message, "" for a pure number
};

// InputError through r.fail(key, "V is outside the physical range of a road vehicle, MIN to MAX UNIT").
[[noreturn]] void fail_physical_range(JsonObjectReader& r, std::string_view key, double v, double min,
                                      double max, std::string_view unit);

// `v` when it lies in the range of `table`'s entry for `path`; otherwise fail_physical_range. A path
// without an entry is an error too ("no physical range defined": a key added without its range).
double within_physical_range(JsonObjectReader& r, std::string_view key, std::string_view path, double v,
                             std::span<const PhysicalRange> table);

}  // namespace sideslip
