#pragma once
// The physically possible span of a number in a vehicle file (docs/config.md#vehicle-files,
// configs/vehicles/README.md):
// wide enough for a 50 kg microcar and a 100 t road train, so that it rejects only typos and overflows
// (1e300, 1e-300) before they reach a model as an infinite load or a division by almost zero. The
// top-level keys (vehicle_json.cpp) and each object of the simulator's section (sim_vehicle_json.cpp)
// are one table of PhysicalKey rows: key, member and range written once, read by read_physical_keys;
// the check and its message are one.
#include <span>
#include <string_view>

#include "sideslip/formats/json_reader.hpp"

namespace sideslip {

struct PhysicalRange {
  double min, max;
  std::string_view unit;  // for the message, "" for a pure number
};

// An axle's cornering stiffness, the top-level keys' and a tire fit's (simulation.tire.axle_…).
inline constexpr PhysicalRange kAxleCorneringStiffnessRange{500.0, 1.0e7, "N/rad"};

// A required number key of an object, the member of S it sets, and its range.
template <typename S>
struct PhysicalKey {
  std::string_view key;
  double S::*member;
  PhysicalRange range;
};

// InputError through r.fail(key, "V is outside the physical range of a road vehicle, MIN to MAX UNIT").
[[noreturn]] void fail_physical_range(JsonObjectReader& r, std::string_view key, double v, double min,
                                      double max, std::string_view unit);

// `v` when it lies in `range`; otherwise fail_physical_range.
double within_physical_range(JsonObjectReader& r, std::string_view key, double v, const PhysicalRange& range);

// Every key of `keys` read from `r` into `s`, in the table's order: InputError naming the key when it
// is missing, not a number, or outside its range.
template <typename S>
void read_physical_keys(JsonObjectReader& r, std::span<const PhysicalKey<S>> keys, S& s) {
  for (const PhysicalKey<S>& k : keys) s.*k.member = within_physical_range(r, k.key, r.number(k.key), k.range);
}

}  // namespace sideslip
