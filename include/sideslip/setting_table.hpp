#pragma once
// One row per key of a settings struct (issue 24): the config key, the member it sets, the unit it is
// written in, the values it admits and a one-line doc. The struct's own initialisers are the defaults:
// no row restates one. The same table drives the JSON reader and writer (config/setting_table_json.hpp),
// the estimators' construction-time check (check_settings below) and docs/config_reference.md, which a
// test regenerates from the tables. A new setting is a member and a row.
#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "sideslip/error.hpp"
#include "sideslip/units.hpp"

namespace sideslip {

// The values a number setting admits, in the unit it is written in. Both ends are optional (±∞).
struct SettingBounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  std::string_view reason = {};  // why, after the bound ("for a stable observer"), or ""

  // NaN is admitted by no bounds.
  constexpr bool admits(double v) const {
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
  constexpr bool unbounded() const { return std::isinf(min) && std::isinf(max); }
  // "> 0", ">= 0", "< 0 for a stable observer", "in (0.5, 1)"; "" when unbounded.
  std::string text() const {
    std::string out;
    if (unbounded()) return out;
    if (std::isinf(max)) {
      out = fmt::format("{} {}", min_open ? ">" : ">=", min);
    } else if (std::isinf(min)) {
      out = fmt::format("{} {}", max_open ? "<" : "<=", max);
    } else {
      out = fmt::format("in {}{}, {}{}", min_open ? '(' : '[', min, max, max_open ? ')' : ']');
    }
    if (!reason.empty()) out += fmt::format(" {}", reason);
    return out;
  }
};

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr SettingBounds kAnyNumber{};
inline constexpr SettingBounds kPositive{0.0, kInfinity, true, false};
inline constexpr SettingBounds kNonNegative{0.0, kInfinity, false, false};

// kPath: a file the setting names (a relative path looked up as the config's other paths are,
// formats/json_reader.hpp); "" is the key left out, so it is neither written nor admitted as a value.
enum class SettingKind { kNumber, kFlag, kChoice, kPath };
// How the file writes a number: as held, or in degrees for a member held in radians (SI inside).
enum class SettingScale { kAsHeld, kDegrees };

// An enum member seen through its names: get the name of the value held, set by name (false: unknown).
template <typename S>
struct SettingChoice {
  std::string_view (*get)(const S&) = nullptr;
  bool (*set)(S&, std::string_view) = nullptr;
  std::string_view (*name_at)(std::size_t) = nullptr;  // "" past the last name
};

template <typename S>
struct SettingField {
  std::string_view key;  // below the struct's section ("yaw_rate_noise_deg_s")
  SettingKind kind = SettingKind::kNumber;
  double S::*number = nullptr;   // kNumber
  bool S::*flag = nullptr;       // kFlag
  SettingChoice<S> choice = {};  // kChoice
  std::string_view unit = {};    // as written ("deg/s", "m/s²"); "" for a pure number
  SettingScale scale = SettingScale::kAsHeld;
  SettingBounds bounds = {};
  std::string_view doc = {};
  std::string S::*path = nullptr;  // kPath
};

template <typename S>
constexpr SettingField<S> number_setting(std::string_view key, double S::*member, std::string_view unit,
                                         SettingBounds bounds, std::string_view doc) {
  return {key, SettingKind::kNumber, member, nullptr, {}, unit, SettingScale::kAsHeld, bounds, doc};
}

// A member in radians (or rad/s, rad/√s) whose key is written in degrees (`..._deg`, `..._deg_s`).
template <typename S>
constexpr SettingField<S> degree_setting(std::string_view key, double S::*member_rad, std::string_view unit,
                                         SettingBounds bounds, std::string_view doc) {
  return {key, SettingKind::kNumber, member_rad, nullptr, {}, unit, SettingScale::kDegrees, bounds, doc};
}

template <typename S>
constexpr SettingField<S> flag_setting(std::string_view key, bool S::*member, std::string_view doc) {
  return {key, SettingKind::kFlag, nullptr, member, {}, {}, SettingScale::kAsHeld, {}, doc};
}

template <typename S>
constexpr SettingField<S> path_setting(std::string_view key, std::string S::*member, std::string_view doc) {
  return {key, SettingKind::kPath, nullptr, nullptr, {}, "path", SettingScale::kAsHeld, {}, doc, member};
}

namespace detail {
template <typename T>
struct MemberOf;
template <typename C, typename M>
struct MemberOf<M C::*> {
  using Owner = C;
};
}  // namespace detail

// An enum member and its names, `Names` an array of {name, value} pairs in the order the docs list them.
template <auto Member, const auto& Names>
constexpr auto choice_setting(std::string_view key, std::string_view doc) {
  using S = typename detail::MemberOf<decltype(Member)>::Owner;
  SettingChoice<S> choice;
  choice.get = [](const S& s) -> std::string_view {
    for (const auto& [name, value] : Names)
      if (s.*Member == value) return name;
    return "?";
  };
  choice.set = [](S& s, std::string_view wanted) {
    for (const auto& [name, value] : Names) {
      if (name != wanted) continue;
      s.*Member = value;
      return true;
    }
    return false;
  };
  choice.name_at = [](std::size_t i) -> std::string_view {
    return i < std::size(Names) ? Names[i].first : std::string_view{};
  };
  return SettingField<S>{key, SettingKind::kChoice,  nullptr, nullptr, choice,
                         {},  SettingScale::kAsHeld, {},      doc};
}

// "a, b, c": the names of a choice, as the messages and the docs list them.
template <typename S>
std::string choice_names(const SettingChoice<S>& choice, std::string_view separator = ", ") {
  std::string out;
  for (std::size_t i = 0; !choice.name_at(i).empty(); ++i)
    out += fmt::format("{}{}", i == 0 ? "" : separator, choice.name_at(i));
  return out;
}

// A number setting's value in the unit the file writes it in.
template <typename S>
double value_as_written(const SettingField<S>& field, const S& s) {
  const double held = s.*field.number;
  return field.scale == SettingScale::kDegrees ? units::rad_to_deg(held) : held;
}

// The construction-time check of every number in `table` (values set in code, and those the reader
// cannot see: a degree value that rounds to 0 rad): InputError "key '<section>.<key>': must be a finite
// number > 0, got V", V in the key's unit.
template <typename S>
void check_settings(std::span<const SettingField<S>> table, const S& s, std::string_view section) {
  for (const SettingField<S>& field : table) {
    if (field.kind != SettingKind::kNumber) continue;
    const double v = value_as_written(field, s);
    if (std::isfinite(v) && field.bounds.admits(v)) continue;
    const std::string bound = field.bounds.text();
    throw InputError(fmt::format("key '{}.{}': must be a finite number{}{}, got {}", section, field.key,
                                 bound.empty() ? "" : " ", bound, v));
  }
}

}  // namespace sideslip
