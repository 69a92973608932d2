// The bounds of a simulation's entry speed, friction and stiffness exponent (sim/simulation_bounds.hpp)
// are the one source of the checks in every binder that reads them: a sweep case's keys and grid values,
// `--mu VALUE` and a vehicle file's tire section accept exactly what the bounds admit, and say why not
// with out_of_bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/config/sweep_config.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/sim/simulation_bounds.hpp"
#include "sideslip/sim/surface.hpp"

namespace sideslip {
namespace {

using nlohmann::json;

// Each finite end, its neighbours on both sides, and values well inside and outside.
std::vector<double> probes(const SettingBounds& b) {
  std::vector<double> v = {-1.0, 0.5 * (b.min + b.max), 10.0 * b.max};
  for (const double end : {b.min, b.max})
    for (const double x : {end, std::nextafter(end, -kInfinity), std::nextafter(end, kInfinity)}) v.push_back(x);
  return v;
}

// "" when `parse` accepted, else the message, which must end with why the bounds refuse v.
template <typename Parse>
void expect_checked_by(const SettingBounds& bounds, const std::string& what, Parse parse) {
  for (const double v : probes(bounds)) {
    std::string error;
    try {
      parse(v);
    } catch (const InputError& e) {
      error = e.what();
    }
    const std::string why = out_of_bounds(v, bounds);
    if (why.empty()) {
      EXPECT_EQ(error, "") << what << " = " << v;
    } else {
      EXPECT_TRUE(error.ends_with(why)) << what << " = " << v << ": '" << error << "', expected '" << why << "'";
    }
  }
}

json simulated_sweep(const std::string& key, double v) {
  json j = json::parse(R"({"cases": [{"name": "s", "simulate": {"maneuver": "dlc", "speed_kmh": 80}}]})");
  j["cases"][0]["simulate"][key] = v;
  return j;
}

TEST(SimulationBounds, SweepCaseKeys) {
  for (const auto& [key, bounds] : {std::pair{"speed_kmh", sim::kEntrySpeedKmhBounds},
                                    std::pair{"mu_left", sim::kFrictionBounds},
                                    std::pair{"mu_right", sim::kFrictionBounds}}) {
    const std::string k = key;
    expect_checked_by(bounds, k, [&k](double v) { sweep_config_from_json(simulated_sweep(k, v), "cfg.json"); });
  }
}

TEST(SimulationBounds, SweepGridValues) {
  for (const auto& [key, bounds] : {std::pair{"speed_kmh", sim::kEntrySpeedKmhBounds},
                                    std::pair{"mu", sim::kFrictionBounds},
                                    std::pair{"mu_left", sim::kFrictionBounds},
                                    std::pair{"mu_right", sim::kFrictionBounds}}) {
    const std::string k = key;
    expect_checked_by(bounds, "grid " + k, [&k](double v) {
      json j = simulated_sweep("speed_kmh", 80);
      j["grid"] = json::array({{{"key", k}, {"values", {v}}}});
      scenario_simulation(sweep_config_from_json(j, "cfg.json"), 0, 0);
    });
  }
}

TEST(SimulationBounds, SurfaceFrictionValue) {
  // --mu VALUE (and a sweep case's "surface"): the friction bounds, named in the message.
  for (const double v : probes(sim::kFrictionBounds)) {
    const bool admitted = out_of_bounds(v, sim::kFrictionBounds).empty();
    const std::string text = fmt::format("{}", v);
    if (admitted) {
      EXPECT_EQ(sim::surface_from_name(text, "--mu").mu_left, v);
    } else {
      try {
        sim::surface_from_name(text, "--mu");
        ADD_FAILURE() << text;
      } catch (const InputError& e) {
        EXPECT_TRUE(std::string(e.what()).ends_with(sim::kFrictionBounds.text())) << e.what();
      }
    }
  }
}

TEST(SimulationBounds, VehicleFileTire) {
  const VehicleFile shipped = load_vehicle_file(std::string(SIDESLIP_SOURCE_DIR) + "/configs/vehicles/big_suv.json");
  expect_checked_by(sim::kFrictionBounds, "reference_friction", [&shipped](double v) {
    VehicleFile file = shipped;
    file.simulation["tire"]["reference_friction"] = v;
    sim::sim_vehicle_from_file(file, "v.json");
  });
  // The exponent is a physical-range key (its own message): the range is the bounds'.
  for (const double v : probes(sim::kStiffnessFrictionExponentBounds)) {
    VehicleFile file = shipped;
    file.simulation["tire"]["stiffness_friction_exponent"] = v;
    bool accepted = true;
    try {
      sim::sim_vehicle_from_file(file, "v.json");
    } catch (const InputError&) {
      accepted = false;
    }
    EXPECT_EQ(accepted, out_of_bounds(v, sim::kStiffnessFrictionExponentBounds).empty()) << v;
  }
}

}  // namespace
}  // namespace sideslip
