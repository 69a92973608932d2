#pragma once
// An enum's names in configs, reports and messages: one array of {name, value} pairs per enum, in the
// order the docs list them. Every enum ⇄ text conversion goes through these two lookups (to_string,
// the settings tables' choices, setting_table.hpp).
#include <optional>
#include <string_view>
#include <utility>

namespace sideslip {

template <typename Enum>
using EnumName = std::pair<std::string_view, Enum>;

// The name of `value`, "?" for a value the array lacks.
template <typename Enum, std::size_t N>
constexpr std::string_view name_of(const EnumName<Enum> (&names)[N], Enum value) {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  return "?";
}

// The value named `name` (exact spelling), nullopt for an unknown name.
template <typename Enum, std::size_t N>
constexpr std::optional<Enum> value_named(const EnumName<Enum> (&names)[N], std::string_view name) {
  for (const auto& [n, v] : names)
    if (n == name) return v;
  return std::nullopt;
}

}  // namespace sideslip
