// Every vehicle file the repository ships (configs/vehicles/**) lies inside the physical ranges the
// loaders check (src/config/vehicle_json.cpp, src/config/sim_vehicle_json.cpp), and one with a
// `simulation` section drives the double lane change to its end through the real executable: the
// ranges reject no real vehicle, the joint checks (sprung CG, roll and pitch stiffness against ms g h')
// hold for every one, and so does the integration-step check at the default step.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/sim/integration_stability.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {

std::vector<fs::path> shipped_vehicle_files() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(kSourceDir) / "configs/vehicles")) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ShippedVehicles, EveryFileIsInsideThePhysicalRanges) {
  const std::vector<fs::path> files = shipped_vehicle_files();
  ASSERT_GE(files.size(), 10u);  // the four cars and the mismatch set
  int with_simulation = 0;
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.string());
    VehicleFile v;
    ASSERT_NO_THROW(v = load_vehicle_file(path.string()));
    if (v.simulation.is_null()) continue;
    ++with_simulation;
    sim::SimVehicle vehicle;
    ASSERT_NO_THROW(vehicle = sim::sim_vehicle_from_file(v, path.string()));
    // The default 1 ms RK4 step is stable on its fastest modes from 11 to 180 km/h, at µ up to 1.2.
    for (const double speed_mps : {3.0, 10.0, 30.0, 50.0}) {
      EXPECT_EQ(sim::integration_stability_problem(sim::VehicleModel(vehicle), speed_mps, 1.2, 1e-3, {0.01}), "")
          << speed_mps << " m/s";
    }
  }
  EXPECT_GE(with_simulation, 3);
}

TEST(ShippedVehicles, EveryFileWithASimulationSectionCompletesTheLaneChange) {
  const ScratchDir dir("shipped_vehicles");
  for (const fs::path& path : shipped_vehicle_files()) {
    if (load_vehicle_file(path.string()).simulation.is_null()) continue;
    const Outcome o = run_sideslip({"simulate", "--maneuver", "dlc", "--speed-kmh", "80", "-o",
                                    (dir / "sim.csv").string(), "--vehicle", path.string()},
                                   dir.path());
    EXPECT_EQ(o.code, 0) << path << ": " << o.err;
    EXPECT_NE(o.err.find(": completed after "), std::string::npos) << path << ": " << o.err;
  }
}

}  // namespace
}  // namespace sideslip::testing
