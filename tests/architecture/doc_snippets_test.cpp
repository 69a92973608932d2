// The C++ snippets of the docs compile and run (issue 25): the code below is the library example of
// docs/simulator.md, and a test holds the page's block to it line for line.
// docs/simulator.md snippet: includes
#include "sideslip/config/maneuver_json.hpp"
#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/sim/simulator.hpp"
// end
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "architecture/repository_files.hpp"

namespace {

namespace fs = std::filesystem;
using sideslip::architecture::kRoot;

sideslip::sim::SimulationResult simulator_page_example() {
  // docs/simulator.md snippet: body
  using namespace sideslip;
  const sim::SimVehicle vehicle = sim::load_sim_vehicle("configs/vehicles/big_suv.json");
  sim::ManeuverSpec maneuver = sim::load_maneuver("configs/maneuvers/dlc.json");
  maneuver.bank = {100.0, 300.0, 0.05, 20.0};  // start_station_m, end_station_m, angle_rad, ramp_m
  sim::SimOptions options;
  options.entry_speed_mps = 80 / 3.6;
  options.stiffness_friction_exponent = 1.0;  // overrides the vehicle file's p (std::optional)
  const sim::SimulationResult result =
      sim::run_simulation(vehicle, maneuver, sim::surface_from_name("split", "mu"), options);
  // result.trace: the samples in SI (a Trace); result.summary: completed, spun_out, peaks
  // end
  return result;
}

// The lines between "// docs/simulator.md snippet: NAME" and "// end" in this file, unindented.
std::vector<std::string> snippet(const std::string& name) {
  const std::vector<std::string> lines = sideslip::architecture::split_lines(
      sideslip::architecture::read_text(kRoot / "tests/architecture/doc_snippets_test.cpp"));
  std::vector<std::string> found;
  bool inside = false;
  for (const std::string& line : lines) {
    const std::string text = line.substr(std::min(line.find_first_not_of(' '), line.size()));
    if (text == "// docs/simulator.md snippet: " + name) {
      inside = true;
    } else if (inside && text == "// end") {
      break;
    } else if (inside) {
      found.push_back(line.size() >= 2 && line.starts_with("  ") ? line.substr(2) : line);
    }
  }
  return found;
}

// The indented code block after "Library use" on the page, unindented.
std::vector<std::string> page_block() {
  const std::vector<std::string> lines =
      sideslip::architecture::split_lines(sideslip::architecture::read_text(kRoot / "docs/simulator.md"));
  std::vector<std::string> block;
  auto it = std::find_if(lines.begin(), lines.end(),
                         [](const std::string& l) { return l.starts_with("Library use"); });
  while (it != lines.end() && !it->starts_with("    ")) ++it;
  for (; it != lines.end() && (it->starts_with("    ") || it->empty()); ++it)
    block.push_back(it->empty() ? "" : it->substr(4));
  while (!block.empty() && block.back().empty()) block.pop_back();
  return block;
}

TEST(DocSnippets, TheSimulatorPageShowsTheCodeThisTestCompiles) {
  std::vector<std::string> compiled = snippet("includes");
  compiled.push_back("");
  for (const std::string& line : snippet("body")) compiled.push_back(line);
  EXPECT_EQ(page_block(), compiled);
}

TEST(DocSnippets, TheSimulatorExampleRunsABankedSplitMuLaneChange) {
  const fs::path before = fs::current_path();
  fs::current_path(kRoot);  // the example's paths are relative to the repository root
  const sideslip::sim::SimulationResult result = simulator_page_example();
  fs::current_path(before);
  EXPECT_FALSE(result.summary.diverged);
  EXPECT_GT(result.summary.simulated_s, 1.0);
  EXPECT_GT(result.trace.size(), 100u);
}

}  // namespace
