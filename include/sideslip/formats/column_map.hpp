#pragma once
// Which column of a maneuver file holds which signal, and in which unit. The default is CarSim's
// export (docs/formats.md#maneuver-csv); a config's "columns" block maps other logs (VBOX, CAN).
#include <array>
#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace sideslip {

class JsonObjectReader;

// Every signal the reader knows. Order is the order of ColumnMap::specs and of the config keys.
enum class Signal : std::size_t {
  kTime,
  kVx,
  kVy,
  kBeta,
  kYawRate,
  kAx,
  kAy,
  kSteerFrontLeft,
  kSteerFrontRight,
  kSteeringWheel,
  kWheelFrontLeft,
  kWheelFrontRight,
  kWheelRearLeft,
  kWheelRearRight,
  kRoll,
  kPitch,
  kYaw,
  kAxSprungMass,
  kAySprungMass,
  kX,
  kY,
  kStation,
  kCount
};
inline constexpr std::size_t kSignalCount = static_cast<std::size_t>(Signal::kCount);

// The physical quantity a unit measures; a signal accepts one kind (wheel speeds accept two).
enum class Quantity { kTime, kLength, kSpeed, kAcceleration, kAngle, kAngularRate };

struct Unit {
  std::string_view name;  // as written in files and configs: "km/h", "deg/s", ...
  Quantity quantity;
  double to_si;  // SI value = file value × to_si
};

// A unit by its name (ASCII case-insensitive, one pair of [] or () ignored; the spellings of
// docs/formats.md#the-column-map: `s`, `ms`, `km/h`, `kph`, `mph`, `m/s²`, `°`, `°/s`, `rpm`, …), or
// nullopt.
std::optional<Unit> find_unit(std::string_view name);
// Whether two units measure the same quantity with the same factor (`kph` and `km/h`).
bool same_unit(const Unit& a, const Unit& b);
// The spellings a signal accepts, comma-separated, for messages.
std::string known_units_for(Signal s);

// Whether a signal may be given in this unit (wheel speeds: angular or linear).
bool unit_fits_signal(Signal s, const Unit& unit);

// The config key of a signal ("vx", "yaw_rate", "wheel_front_left", ...).
std::string_view signal_key(Signal s);
// CarSim's unit of a signal (the default column map's).
std::string_view default_unit(Signal s);

struct ColumnSpec {
  std::string column;  // column name in the file header (matched case-insensitively); "" = not used
  std::string unit;    // one of find_unit's names
};

struct ColumnMap {
  std::array<ColumnSpec, kSignalCount> specs;  // indexed by Signal
  // Estimates recorded in the file, by estimator id (angle units; required when listed). Filled from
  // the config's estimators.recorded block, not from "columns".
  std::map<std::string, ColumnSpec> recorded_estimates;

  const ColumnSpec& operator[](Signal s) const { return specs[static_cast<std::size_t>(s)]; }
  ColumnSpec& operator[](Signal s) { return specs[static_cast<std::size_t>(s)]; }
};

// CarSim's names and units: Time [s], Vx/Vy [km/h], Beta [deg], AVz [deg/s], Ax/Ay [g], Steer_L1/R1/SW
// [deg], AVy_L1..R2 [rpm], Roll/Pitch/Yaw [deg], Ax_SM/Ay_SM [g], Xo/Yo/Station [m].
ColumnMap carsim_column_map();

// Reads a "columns" block on top of `base`: {"vx": {"column": "Speed", "unit": "km/h"}, ...}.
// An unknown signal, unknown unit or a unit of the wrong kind is an InputError naming the key.
ColumnMap column_map_from_json(JsonObjectReader& columns, ColumnMap base);
nlohmann::json column_map_to_json(const ColumnMap& map);

}  // namespace sideslip
