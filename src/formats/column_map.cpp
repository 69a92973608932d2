#include "sideslip/formats/column_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "sideslip/formats/ascii_case.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

// Canonical name first; aliases map to the same unit. Factors from units.hpp (SI inside). The
// spellings are the ones loggers and spreadsheets write (docs/formats.md#the-column-map lists them):
// ASCII and the Unicode forms with '°', '²' and 'µ'; matching ignores ASCII case and one pair of brackets.
struct UnitEntry {
  std::string_view spelling;
  Unit unit;
};
constexpr double kDegToRad = units::deg_to_rad(1.0);
constexpr Unit kSecond{"s", Quantity::kTime, 1.0};
constexpr Unit kMillisecond{"ms", Quantity::kTime, 1e-3};
constexpr Unit kMicrosecond{"us", Quantity::kTime, 1e-6};
constexpr Unit kMinute{"min", Quantity::kTime, 60.0};
constexpr Unit kHour{"h", Quantity::kTime, 3600.0};
constexpr Unit kMetre{"m", Quantity::kLength, 1.0};
constexpr Unit kKilometre{"km", Quantity::kLength, 1000.0};
constexpr Unit kCentimetre{"cm", Quantity::kLength, 0.01};
constexpr Unit kMillimetre{"mm", Quantity::kLength, 0.001};
constexpr Unit kFoot{"ft", Quantity::kLength, 0.3048};  // international foot (1959)
constexpr Unit kMile{"mi", Quantity::kLength, 1609.344};
constexpr Unit kMetrePerSecond{"m/s", Quantity::kSpeed, 1.0};
constexpr Unit kKmPerHour{"km/h", Quantity::kSpeed, units::kmh_to_mps(1.0)};
constexpr Unit kMilePerHour{"mph", Quantity::kSpeed, 1609.344 / 3600.0};
constexpr Unit kFootPerSecond{"ft/s", Quantity::kSpeed, 0.3048};
constexpr Unit kKnot{"kn", Quantity::kSpeed, 1852.0 / 3600.0};  // international nautical mile
constexpr Unit kMetrePerSecond2{"m/s2", Quantity::kAcceleration, 1.0};
constexpr Unit kStandardGravity{"g", Quantity::kAcceleration, units::kStandardGravity_mps2};
constexpr Unit kFootPerSecond2{"ft/s2", Quantity::kAcceleration, 0.3048};
constexpr Unit kDegree{"deg", Quantity::kAngle, kDegToRad};
constexpr Unit kRadian{"rad", Quantity::kAngle, 1.0};
constexpr Unit kMilliradian{"mrad", Quantity::kAngle, 1e-3};
constexpr Unit kDegreePerSecond{"deg/s", Quantity::kAngularRate, kDegToRad};
constexpr Unit kRadianPerSecond{"rad/s", Quantity::kAngularRate, 1.0};
constexpr Unit kRpm{"rpm", Quantity::kAngularRate, units::rpm_to_rad_s(1.0)};
const UnitEntry kUnits[] = {
    {"s", kSecond},
    {"sec", kSecond},
    {"ms", kMillisecond},
    {"us", kMicrosecond},
    {"\u00b5s", kMicrosecond},  // micro sign
    {"\u03bcs", kMicrosecond},  // Greek mu
    {"min", kMinute},
    {"h", kHour},
    {"m", kMetre},
    {"km", kKilometre},
    {"cm", kCentimetre},
    {"mm", kMillimetre},
    {"ft", kFoot},
    {"mi", kMile},
    {"m/s", kMetrePerSecond},
    {"km/h", kKmPerHour},
    {"kph", kKmPerHour},
    {"kmh", kKmPerHour},
    {"km/hr", kKmPerHour},
    {"mph", kMilePerHour},
    {"mi/h", kMilePerHour},
    {"ft/s", kFootPerSecond},
    {"kn", kKnot},
    {"kt", kKnot},
    {"knots", kKnot},
    {"m/s2", kMetrePerSecond2},
    {"m/s^2", kMetrePerSecond2},
    {"m/s\u00b2", kMetrePerSecond2},
    {"m/s/s", kMetrePerSecond2},
    {"g", kStandardGravity},
    {"ft/s2", kFootPerSecond2},
    {"ft/s^2", kFootPerSecond2},
    {"ft/s\u00b2", kFootPerSecond2},
    {"deg", kDegree},
    {"degree", kDegree},
    {"degrees", kDegree},
    {"\u00b0", kDegree},
    {"rad", kRadian},
    {"radian", kRadian},
    {"radians", kRadian},
    {"mrad", kMilliradian},
    {"deg/s", kDegreePerSecond},
    {"deg/sec", kDegreePerSecond},
    {"\u00b0/s", kDegreePerSecond},
    {"rad/s", kRadianPerSecond},
    {"rad/sec", kRadianPerSecond},
    {"rpm", kRpm},
    {"rev/min", kRpm},
    {"1/min", kRpm},
};

// "[deg]" and "(deg)" are "deg"; blanks around are dropped.
std::string_view without_brackets(std::string_view name) {
  while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
  while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
  if (name.size() >= 2 &&
      ((name.front() == '[' && name.back() == ']') || (name.front() == '(' && name.back() == ')')))
    name = name.substr(1, name.size() - 2);
  return name;
}

struct SignalInfo {
  std::string_view key;
  std::string_view carsim_column;
  std::string_view carsim_unit;
};
// Indexed by Signal.
constexpr SignalInfo kSignals[kSignalCount] = {
    {"time", "Time", "s"},
    {"vx", "Vx", "km/h"},
    {"vy", "Vy", "km/h"},
    {"beta", "Beta", "deg"},
    {"yaw_rate", "AVz", "deg/s"},
    {"ax", "Ax", "g"},
    {"ay", "Ay", "g"},
    {"steer_front_left", "Steer_L1", "deg"},
    {"steer_front_right", "Steer_R1", "deg"},
    {"steering_wheel", "Steer_SW", "deg"},
    {"wheel_front_left", "AVy_L1", "rpm"},
    {"wheel_front_right", "AVy_R1", "rpm"},
    {"wheel_rear_left", "AVy_L2", "rpm"},
    {"wheel_rear_right", "AVy_R2", "rpm"},
    {"roll", "Roll", "deg"},
    {"pitch", "Pitch", "deg"},
    {"yaw", "Yaw", "deg"},
    {"ax_sprung_mass", "Ax_SM", "g"},
    {"ay_sprung_mass", "Ay_SM", "g"},
    {"x", "Xo", "m"},
    {"y", "Yo", "m"},
    {"station", "Station", "m"},
};

// The quantities a signal may be given in; wheel speeds may be angular (rpm, rad/s) or linear.
bool accepts(Signal s, Quantity q) {
  switch (s) {
    case Signal::kTime:
      return q == Quantity::kTime;
    case Signal::kVx:
    case Signal::kVy:
      return q == Quantity::kSpeed;
    case Signal::kYawRate:
      return q == Quantity::kAngularRate;
    case Signal::kAx:
    case Signal::kAy:
    case Signal::kAxSprungMass:
    case Signal::kAySprungMass:
      return q == Quantity::kAcceleration;
    case Signal::kWheelFrontLeft:
    case Signal::kWheelFrontRight:
    case Signal::kWheelRearLeft:
    case Signal::kWheelRearRight:
      return q == Quantity::kAngularRate || q == Quantity::kSpeed;
    case Signal::kX:
    case Signal::kY:
    case Signal::kStation:
      return q == Quantity::kLength;
    default:
      return q == Quantity::kAngle;
  }
}

}  // namespace

std::optional<Unit> find_unit(std::string_view name) {
  name = without_brackets(name);
  for (const auto& entry : kUnits) {
    if (iequals(entry.spelling, name)) return entry.unit;
  }
  return std::nullopt;
}

bool same_unit(const Unit& a, const Unit& b) { return a.quantity == b.quantity && a.to_si == b.to_si; }

std::string_view default_unit(Signal s) { return kSignals[static_cast<std::size_t>(s)].carsim_unit; }

std::string known_units_for(Signal s) {
  std::string out;
  for (const auto& entry : kUnits) {
    if (!accepts(s, entry.unit.quantity)) continue;
    if (!out.empty()) out += ", ";
    out += entry.spelling;
  }
  return out;
}

std::string_view signal_key(Signal s) { return kSignals[static_cast<std::size_t>(s)].key; }

ColumnMap carsim_column_map() {
  ColumnMap map;
  for (std::size_t i = 0; i < kSignalCount; ++i) {
    map.specs[i] = {std::string(kSignals[i].carsim_column), std::string(kSignals[i].carsim_unit)};
  }
  return map;
}

ColumnMap column_map_from_json(JsonObjectReader& columns, ColumnMap base) {
  for (std::size_t i = 0; i < kSignalCount; ++i) {
    const auto signal = static_cast<Signal>(i);
    auto entry = columns.object(kSignals[i].key);
    if (!entry) continue;
    ColumnSpec& spec = base.specs[i];
    spec.column = entry->string_or("column", spec.column);
    spec.unit = entry->string_or("unit", spec.unit);
    const auto unit = find_unit(spec.unit);
    if (!unit) {
      entry->fail("unit", fmt::format("unknown unit '{}' (known for '{}': {})", spec.unit, kSignals[i].key,
                                      known_units_for(signal)));
    }
    if (!accepts(signal, unit->quantity)) {
      entry->fail("unit", fmt::format("unit '{}' does not fit signal '{}'", spec.unit, kSignals[i].key));
    }
    if (signal == Signal::kTime && spec.column.empty()) entry->fail("column", "the time column is required");
    entry->finish();
  }
  columns.finish();
  return base;
}

nlohmann::json column_map_to_json(const ColumnMap& map) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < kSignalCount; ++i) {
    j[std::string(kSignals[i].key)] = {{"column", map.specs[i].column}, {"unit", map.specs[i].unit}};
  }
  return j;
}

bool unit_fits_signal(Signal s, const Unit& unit) { return accepts(s, unit.quantity); }

}  // namespace sideslip
