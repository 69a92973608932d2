#include "sideslip/sim/surface.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "sideslip/error.hpp"
#include "sideslip/sim/simulation_bounds.hpp"

namespace sideslip::sim {

const std::vector<std::string>& surface_names() {
  static const std::vector<std::string> names = {"high", "low", "split"};
  return names;
}

SurfaceSpec surface_from_name(const std::string& name, const std::string& what) {
  if (name == "high") return {kHighMu, kHighMu};
  if (name == "low") return {kLowMu, kLowMu};
  if (name == "split") return {kLowMu, kHighMu};  // paper: low µ on the left [A]
  char* end = nullptr;
  const double mu = std::strtod(name.c_str(), &end);
  if (name.empty() || end != name.c_str() + name.size() || !out_of_bounds(mu, kFrictionBounds).empty()) {
    throw InputError(fmt::format("{}: '{}' is not high, low, split or a friction value {}", what, name,
                                 kFrictionBounds.text()));
  }
  return {mu, mu};
}

}  // namespace sideslip::sim
