#include "sideslip/config/physical_range.hpp"

#include <fmt/format.h>

namespace sideslip {

void fail_physical_range(JsonObjectReader& r, std::string_view key, double v, double min, double max,
                         std::string_view unit) {
  r.fail(key, fmt::format("{} is outside the physical range of a road vehicle, {} to {}{}{}", v, min, max,
                          unit.empty() ? "" : " ", unit));
}

double within_physical_range(JsonObjectReader& r, std::string_view key, double v, const PhysicalRange& range) {
  if (!(v >= range.min && v <= range.max)) fail_physical_range(r, key, v, range.min, range.max, range.unit);
  return v;
}

}  // namespace sideslip
