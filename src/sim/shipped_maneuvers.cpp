#include "sideslip/sim/shipped_maneuvers.hpp"

#include <fmt/format.h>

namespace sideslip::sim {

std::vector<std::string> shipped_maneuver_names() {
  return {std::begin(kShippedManeuvers), std::end(kShippedManeuvers)};
}

std::string shipped_maneuvers_summary() {
  std::vector<std::string> groups;
  std::string_view base;
  std::vector<std::string_view> variants;
  const auto close_group = [&] {
    if (base.empty()) return;
    groups.push_back(variants.empty() ? std::string(base)
                                      : fmt::format("{}[{}]", base, fmt::join(variants, "|")));
    variants.clear();
  };
  for (const std::string_view name : kShippedManeuvers) {
    if (!base.empty() && name.size() > base.size() && name.starts_with(base) && name[base.size()] == '_') {
      variants.push_back(name.substr(base.size()));
      continue;
    }
    close_group();
    base = name;
  }
  close_group();
  return fmt::format("{}", fmt::join(groups, " | "));
}

}  // namespace sideslip::sim
