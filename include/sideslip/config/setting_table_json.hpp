#pragma once
// A settings table (setting_table.hpp) ⇄ a JSON object of the config: the reader checks each key's type
// and bounds and names the key path in its errors; the writer prints what the reader reads back exactly.
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "sideslip/formats/json_reader.hpp"
#include "sideslip/setting_table.hpp"
#include "sideslip/units.hpp"

namespace sideslip {

// An angle (rate) for a config or report, rounded to 15 significant digits so that print → parse →
// print is a fixed point and 0.2 deg/s prints as 0.2.
double rad_to_printed_deg(double rad);

// Reads the keys of `table` present in `r` on top of `s` (absent keys keep their value; a number is
// checked against its bounds either way). Does not call finish(): the caller may read keys of its own.
template <typename S>
void read_settings(JsonObjectReader& r, std::span<const SettingField<S>> table, S& s) {
  for (const SettingField<S>& field : table) {
    switch (field.kind) {
      case SettingKind::kNumber: {
        const double v = r.number_or(field.key, value_as_written(field, s));
        if (!field.bounds.admits(v))
          r.fail(field.key, fmt::format("must be {} (got {})", field.bounds.text(), v));
        s.*field.number = field.scale == SettingScale::kDegrees ? units::deg_to_rad(v) : v;
        break;
      }
      case SettingKind::kFlag:
        s.*field.flag = r.boolean_or(field.key, s.*field.flag);
        break;
      case SettingKind::kChoice:
        if (!r.has(field.key)) break;
        if (const std::string name = r.string(field.key); !field.choice.set(s, name))
          r.fail(field.key, fmt::format("unknown value '{}' (known: {})", name, choice_names(field.choice)));
        break;
      case SettingKind::kPath:
        if (!r.has(field.key)) break;
        s.*field.path = r.path_or(field.key, "");
        if ((s.*field.path).empty()) r.fail(field.key, "must name a file (or leave the key out)");
        break;
    }
  }
}

// Every key of `table` with its value in `s`, in the unit it is written in (a path only when set).
template <typename S>
nlohmann::json settings_to_json(std::span<const SettingField<S>> table, const S& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const SettingField<S>& field : table) {
    switch (field.kind) {
      case SettingKind::kNumber:
        j[std::string(field.key)] =
            field.scale == SettingScale::kDegrees ? rad_to_printed_deg(s.*field.number) : s.*field.number;
        break;
      case SettingKind::kFlag:
        j[std::string(field.key)] = s.*field.flag;
        break;
      case SettingKind::kChoice:
        j[std::string(field.key)] = std::string(field.choice.get(s));
        break;
      case SettingKind::kPath:  // "" is the key left out
        if (!(s.*field.path).empty()) j[std::string(field.key)] = s.*field.path;
        break;
    }
  }
  return j;
}

}  // namespace sideslip
