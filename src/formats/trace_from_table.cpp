#include "sideslip/formats/trace_from_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "sideslip/error.hpp"
#include "sideslip/formats/ascii_case.hpp"
#include "sideslip/formats/closest_names.hpp"
#include "sideslip/formats/message_text.hpp"

namespace sideslip {
namespace {

// The columns the file has, closest first, and where to map other names: a logger's file read without
// a config fails here first (docs/formats.md#the-column-map).
std::string missing_column_help(std::span<const std::string> names,
                                std::span<const std::string_view> wanted) {
  return file_columns_hint(names, wanted) +
         "; a log with other column names is read through a run config's \"columns\" map (README \"Other "
         "logs: the column map\")";
}

// The file line of data row `row` (tables built in memory may lack line numbers).
std::size_t line_of_row(const ManeuverTable& table, std::size_t row) {
  return row < table.line_of_row.size() ? table.line_of_row[row] : row + 2;
}

// The missing-column messages, one function each: trace_from_table and the reader's header check
// (require_mapped_columns) say the same thing.
InputError missing_column_error(const ManeuverTable& table, std::string_view column, std::string_view why) {
  const std::string_view wanted[] = {column};
  return InputError(fmt::format("{}: missing required column '{}'{}{}", table.source,
                                quoted_for_message(column), why, missing_column_help(table.names, wanted)));
}

InputError missing_reference_error(const ManeuverTable& table, const ColumnMap& map) {
  const std::string_view wanted[] = {map[Signal::kVy].column, map[Signal::kBeta].column};
  return InputError(fmt::format("{}: missing required column: '{}' or '{}' (lateral velocity or sideslip){}",
                                table.source, map[Signal::kVy].column, map[Signal::kBeta].column,
                                missing_column_help(table.names, wanted)));
}

InputError missing_steer_error(const ManeuverTable& table, const ColumnMap& map) {
  const std::string_view wanted[] = {map[Signal::kSteerFrontLeft].column,
                                     map[Signal::kSteerFrontRight].column,
                                     map[Signal::kSteeringWheel].column};
  return InputError(
      fmt::format("{}: missing required column: '{}'/'{}' (road-wheel angles) or '{}' (steering wheel){}",
                  table.source, map[Signal::kSteerFrontLeft].column, map[Signal::kSteerFrontRight].column,
                  map[Signal::kSteeringWheel].column, missing_column_help(table.names, wanted)));
}

// The signals trace_from_table always needs (the reference and the steering have alternatives).
constexpr Signal kAlwaysRequired[] = {Signal::kTime, Signal::kVx, Signal::kYawRate, Signal::kAx, Signal::kAy};

bool has_column(const ManeuverTable& table, const ColumnMap& map, Signal s) {
  return !map[s].column.empty() && table.find(map[s].column) != ManeuverTable::npos;
}

// One mapped column of the table, converted to SI, or nullopt when the map does not use it or the
// file lacks it.
class SiColumns {
 public:
  SiColumns(const ManeuverTable& table, const ColumnMap& map) : table_(table), map_(map) {}

  std::optional<std::vector<double>> optional(Signal s) const {
    const ColumnSpec& spec = map_[s];
    if (spec.column.empty()) return std::nullopt;
    const std::size_t index = table_.find(spec.column);
    if (index == ManeuverTable::npos) return std::nullopt;
    if (index < table_.cell_errors.size() && !table_.cell_errors[index].empty())
      throw InputError(table_.cell_errors[index]);
    const Unit unit = unit_of(s, index);
    std::vector<double> si(table_.columns[index]);
    for (std::size_t row = 0; row < si.size(); ++row) {
      si[row] *= unit.to_si;
      // A finite file value can overflow in SI (1e308 g); nothing downstream may see an infinity.
      if (!std::isfinite(si[row])) {
        throw InputError(fmt::format("{}:{}: column '{}': {} {} is out of range", table_.source,
                                     line_of_row(table_, row), table_.names[index],
                                     table_.columns[index][row], unit.name));
      }
    }
    return si;
  }

  // The unit column `index` is read in: the file's units row where it names one, else the map's.
  // A units-row entry must be a known unit of the signal's quantity; it overrides the map's unit
  // when that is CarSim's default (a CarSim export in other units), and must agree with a unit the
  // config chose.
  Unit unit_of(Signal s, std::size_t index) const {
    const ColumnSpec& spec = map_[s];
    const auto map_unit = find_unit(spec.unit);
    if (!map_unit || !unit_fits_signal(s, *map_unit)) {
      throw InputError(fmt::format("{}: column '{}': unknown or unfitting unit '{}' for signal '{}'",
                                   table_.source, quoted_for_message(spec.column),
                                   quoted_for_message(spec.unit), signal_key(s)));
    }
    if (index >= table_.units.size() || table_.units[index].empty()) return *map_unit;
    const std::string& written = table_.units[index];
    const std::size_t column = index < table_.unit_columns.size() ? table_.unit_columns[index] : 0;
    const std::size_t line = index < table_.unit_lines.size() ? table_.unit_lines[index] : 0;
    const auto file_unit = find_unit(written);
    if (!file_unit || !unit_fits_signal(s, *file_unit)) {
      throw InputError(fmt::format(
          "{}:{}:{}: {}: {} '{}' for column '{}' (signal '{}'; known: {})", table_.source, line, column,
          table_.units_name, file_unit ? "unit of the wrong kind" : "unknown unit",
          quoted_for_message(written), quoted_for_message(spec.column), signal_key(s), known_units_for(s)));
    }
    const bool map_is_default =
        find_unit(default_unit(s)) && same_unit(*find_unit(default_unit(s)), *map_unit);
    if (!map_is_default && !same_unit(*file_unit, *map_unit)) {
      throw InputError(fmt::format("{}:{}:{}: column '{}': the {} says '{}' but the column map says '{}'",
                                   table_.source, line, column, quoted_for_message(spec.column),
                                   table_.units_name, quoted_for_message(written),
                                   quoted_for_message(spec.unit)));
    }
    return *file_unit;
  }

  std::vector<double> required(Signal s, std::string_view why = "") const {
    auto column = optional(s);
    if (!column) throw missing(map_[s].column, why);
    return std::move(*column);
  }

  InputError missing(std::string_view column, std::string_view why) const {
    return missing_column_error(table_, column, why);
  }

 private:
  const ManeuverTable& table_;
  const ColumnMap& map_;
};

std::vector<double> mean_of(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = 0.5 * a[i] + 0.5 * b[i];  // no overflow of a + b
  return out;
}

// A signal computed from the file (vy = vx tan β, δ = δ_sw / ratio) must be finite at every row.
void require_finite(const ManeuverTable& table, const std::vector<double>& signal, std::string_view what) {
  for (std::size_t row = 0; row < signal.size(); ++row) {
    if (!std::isfinite(signal[row])) {
      throw InputError(fmt::format("{}:{}: {} is not finite (from the file's values on this line)",
                                   table.source, line_of_row(table, row), what));
    }
  }
}

// A sideslip angle is the angle of the velocity to the x axis: within ±180° (±π rad). A value beyond
// (β 1e308 deg) is no angle, and scored it gave inf and 300-digit metrics.
void require_sideslip_angle(const ManeuverTable& table, const std::vector<double>& beta_rad,
                            std::string_view what) {
  constexpr double kPi = 3.14159265358979323846;
  for (std::size_t row = 0; row < beta_rad.size(); ++row) {
    if (!(std::abs(beta_rad[row]) <= kPi)) {
      throw InputError(fmt::format("{}:{}: {} is {:.6g} deg: a sideslip angle lies within ±180 deg",
                                   table.source, line_of_row(table, row), what, beta_rad[row] / kPi * 180.0));
    }
  }
}

// Holes: a time step longer than limits.max_time_gap_samples × the median file step (the lower
// median of the steps: robust to the holes themselves and to jitter).
void check_time_gaps(const ManeuverTable& table, const std::vector<double>& time_s, const InputLimits& limits,
                     std::vector<TimeGap>* accepted) {
  if (time_s.size() < 3) return;
  std::vector<double> steps(time_s.size() - 1);
  for (std::size_t i = 1; i < time_s.size(); ++i) steps[i - 1] = time_s[i] - time_s[i - 1];
  const auto middle = steps.begin() + static_cast<std::ptrdiff_t>((steps.size() - 1) / 2);
  std::nth_element(steps.begin(), middle, steps.end());
  const double median_s = *middle;
  const double limit_s = limits.max_time_gap_samples * median_s;
  for (std::size_t i = 1; i < time_s.size(); ++i) {
    const double gap_s = time_s[i] - time_s[i - 1];
    if (!(gap_s > limit_s)) continue;
    if (!limits.accept_time_gaps) {
      throw InputError(fmt::format(
          "{}:{}: hole in the time column: {:.6g} s after t = {:.6g} s (line {}), more than {:.6g} x the "
          "median step {:.6g} s (run config 'input.max_time_gap_samples'; 'input.time_gaps': 'accept' "
          "bridges holes by interpolation)",
          table.source, line_of_row(table, i), gap_s, time_s[i - 1], line_of_row(table, i - 1),
          limits.max_time_gap_samples, median_s));
    }
    if (accepted != nullptr) accepted->push_back({line_of_row(table, i), time_s[i - 1], gap_s});
  }
}

}  // namespace

bool is_mapped_column(const ColumnMap& map, std::string_view name) {
  for (const ColumnSpec& spec : map.specs)
    if (iequals(spec.column, name)) return true;
  for (const auto& [id, spec] : map.recorded_estimates)
    if (iequals(spec.column, name)) return true;
  return false;
}

void require_mapped_columns(const ManeuverTable& header, const ColumnMap& map) {
  for (const Signal s : kAlwaysRequired)
    if (!has_column(header, map, s)) throw missing_column_error(header, map[s].column, "");
  const bool no_reference = map[Signal::kVy].column.empty() && map[Signal::kBeta].column.empty();
  if (!no_reference && !has_column(header, map, Signal::kVy) && !has_column(header, map, Signal::kBeta))
    throw missing_reference_error(header, map);
  if (!has_column(header, map, Signal::kSteerFrontLeft) &&
      !has_column(header, map, Signal::kSteerFrontRight) && !has_column(header, map, Signal::kSteeringWheel))
    throw missing_steer_error(header, map);
}

Trace trace_from_table(const ManeuverTable& table, const ColumnMap& map, const VehicleParams& vehicle,
                       const InputLimits& limits, std::vector<TimeGap>* accepted_gaps) {
  const SiColumns si(table, map);
  Trace t;
  t.source = table.source;
  t.time_s = si.required(Signal::kTime);
  for (std::size_t i = 1; i < t.time_s.size(); ++i) {
    if (!(t.time_s[i] > t.time_s[i - 1])) {
      const std::size_t line = i < table.line_of_row.size() ? table.line_of_row[i] : i + 1;
      const std::size_t column = table.find(map[Signal::kTime].column);
      throw InputError(fmt::format("{}:{}: time not strictly increasing in column '{}': {} after {}",
                                   table.source, line, table.names[column], table.columns[column][i],
                                   table.columns[column][i - 1]));
    }
  }
  check_time_gaps(table, t.time_s, limits, accepted_gaps);
  t.vx_mps = si.required(Signal::kVx);
  t.yaw_rate_rad_s = si.required(Signal::kYawRate);
  t.ax_mps2 = si.required(Signal::kAx);
  t.ay_mps2 = si.required(Signal::kAy);

  // A map that disables both vy and beta reads a log without a reference: vy and beta stay empty (an
  // estimate-only run, has_reference() false). A reference the map names but the file lacks is an error.
  const bool no_reference = map[Signal::kVy].column.empty() && map[Signal::kBeta].column.empty();
  auto vy = si.optional(Signal::kVy);
  auto beta = si.optional(Signal::kBeta);
  if (!vy && !beta && !no_reference) throw missing_reference_error(table, map);
  if (beta)
    require_sideslip_angle(table, *beta,
                           fmt::format("beta (column '{}')", quoted_for_message(map[Signal::kBeta].column)));
  const std::size_t n = no_reference ? 0 : t.size();
  if (!vy && !no_reference) {
    vy.emplace(n);
    for (std::size_t i = 0; i < n; ++i) (*vy)[i] = t.vx_mps[i] * std::tan((*beta)[i]);
  }
  if (!beta && !no_reference) {
    beta.emplace(n);
    for (std::size_t i = 0; i < n; ++i) (*beta)[i] = std::atan2((*vy)[i], t.vx_mps[i]);
  }
  if (!no_reference) {
    require_finite(table, *vy, "vy = vx tan(beta)");
    t.vy_mps = std::move(*vy);
    t.beta_rad = std::move(*beta);
  }

  // δ: the mean road-wheel angle of the front axle, else the steering wheel through the ratio.
  auto left = si.optional(Signal::kSteerFrontLeft);
  auto right = si.optional(Signal::kSteerFrontRight);
  if (left && right) {
    t.steer_rad = mean_of(*left, *right);
  } else if (left || right) {
    t.steer_rad = std::move(left ? *left : *right);
  } else if (auto wheel = si.optional(Signal::kSteeringWheel)) {
    if (!(vehicle.steering_ratio > 0.0)) {
      throw InputError(
          fmt::format("{}: steering-wheel angle needs a vehicle steering_ratio > 0", table.source));
    }
    t.steer_rad = std::move(*wheel);
    for (double& d : t.steer_rad) d /= vehicle.steering_ratio;
    require_finite(table, t.steer_rad, "steer = steering wheel / steering_ratio");
  } else {
    throw missing_steer_error(table, map);
  }

  constexpr Signal kWheels[4] = {Signal::kWheelFrontLeft, Signal::kWheelFrontRight, Signal::kWheelRearLeft,
                                 Signal::kWheelRearRight};
  for (std::size_t w = 0; w < 4; ++w) {
    auto column = si.optional(kWheels[w]);
    if (!column) continue;
    const Unit unit = si.unit_of(kWheels[w], table.find(map[kWheels[w]].column));
    if (unit.quantity == Quantity::kSpeed) {
      t.wheel_speed_mps[w] = std::move(*column);
    } else {
      t.wheel_spin_rad_s[w] = std::move(*column);
    }
  }
  const auto fill = [&](Signal s, std::vector<double>& out) {
    if (auto column = si.optional(s)) out = std::move(*column);
  };
  fill(Signal::kRoll, t.roll_rad);
  fill(Signal::kPitch, t.pitch_rad);
  fill(Signal::kYaw, t.yaw_rad);
  fill(Signal::kAxSprungMass, t.ax_sm_mps2);
  fill(Signal::kAySprungMass, t.ay_sm_mps2);
  fill(Signal::kX, t.x_m);
  fill(Signal::kY, t.y_m);
  fill(Signal::kStation, t.station_m);
  for (const auto& [id, spec] : map.recorded_estimates) {
    // An estimate recorded in the file, scored like an estimator: its column is required.
    const std::size_t index = table.find(spec.column);
    if (spec.column.empty() || index == ManeuverTable::npos)
      throw si.missing(spec.column, fmt::format(" (estimators.recorded.{})", id));
    const auto unit = find_unit(spec.unit);
    if (!unit || unit->quantity != Quantity::kAngle) {
      throw InputError(
          fmt::format("{}: column '{}': unit '{}' of estimators.recorded.{} is not an angle unit",
                      table.source, quoted_for_message(spec.column), quoted_for_message(spec.unit), id));
    }
    if (index < table.units.size()) {
      const auto file_unit = find_unit(table.units[index]);
      if (file_unit && file_unit->name != unit->name) {
        throw InputError(
            fmt::format("{}:{}:{}: column '{}': the {} says '{}' but estimators.recorded.{} says '{}'",
                        table.source, index < table.unit_lines.size() ? table.unit_lines[index] : 0,
                        index < table.unit_columns.size() ? table.unit_columns[index] : 0,
                        quoted_for_message(spec.column), table.units_name,
                        quoted_for_message(table.units[index]), id, quoted_for_message(spec.unit)));
      }
    }
    std::vector<double> beta(table.columns[index]);
    for (double& b : beta) b *= unit->to_si;  // deg → rad: a finite file value stays finite
    require_sideslip_angle(
        table, beta,
        fmt::format("estimators.recorded.{} (column '{}')", id, quoted_for_message(spec.column)));
    t.recorded_beta_rad[id] = std::move(beta);
  }
  return t;
}

}  // namespace sideslip
