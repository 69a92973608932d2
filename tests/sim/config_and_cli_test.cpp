// Bad input is rejected with messages that name the key or flag; the CLI exits 2 (docs/cli.md#sideslip-run).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "sideslip/config/maneuver_json.hpp"
#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "sideslip/sim/surface.hpp"
#include "sim_test_support.hpp"

namespace sideslip::sim {
namespace {

using testing::source_path;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SimVehicleJson, UnknownAndMissingKeysNameTheirPath) {
  nlohmann::json j = parse_json_file(source_path("configs/vehicles/big_suv.json"));
  nlohmann::json bad = j;
  bad["simulation"]["tire"]["grip_boost"] = 2.0;
  EXPECT_NE(error_of([&] {
              sim_vehicle_from_file(vehicle_from_json(bad, "v.json"), "v.json");
            }).find("simulation.tire.grip_boost"),
            std::string::npos);
  bad = j;
  bad["simulation"]["suspension"].erase("roll_stiffness_rear_nm_per_rad");
  EXPECT_NE(error_of([&] {
              sim_vehicle_from_file(vehicle_from_json(bad, "v.json"), "v.json");
            }).find("simulation.suspension.roll_stiffness_rear_nm_per_rad"),
            std::string::npos);
  bad = j;
  bad["simulation"]["drivetrain"]["driven_axle"] = "middle";
  EXPECT_NE(error_of([&] {
              sim_vehicle_from_file(vehicle_from_json(bad, "v.json"), "v.json");
            }).find("driven_axle"),
            std::string::npos);
  bad = j;
  bad.erase("simulation");
  EXPECT_NE(
      error_of([&] { sim_vehicle_from_file(vehicle_from_json(bad, "v.json"), "v.json"); }).find("simulation"),
      std::string::npos);
  // Stiffnesses no single tire curve can pass through (per-load stiffness growing with load).
  bad = j;
  bad["cornering_stiffness_rear_n_per_rad"] = 50000.0;
  EXPECT_NE(
      error_of([&] { sim_vehicle_from_file(vehicle_from_json(bad, "v.json"), "v.json"); }).find("no curve"),
      std::string::npos);
}

TEST(ManeuverJson, UnknownKeysAndBadGeometryAreErrors) {
  nlohmann::json j = parse_json_file(source_path("configs/maneuvers/dlc.json"));
  nlohmann::json bad = j;
  bad["driver"]["preview_tme_s"] = 1.0;
  EXPECT_NE(error_of([&] { maneuver_from_json(bad, "m.json"); }).find("driver.preview_tme_s"),
            std::string::npos);
  bad = j;
  bad["path"]["knots_m"] = {{0, 0}, {0, 1}};
  EXPECT_NE(error_of([&] { maneuver_from_json(bad, "m.json"); }).find("x must increase"), std::string::npos);
  bad = j;
  bad["lanes"][1]["widht_factor"] = 1.2;
  EXPECT_NE(error_of([&] { maneuver_from_json(bad, "m.json"); }).find("lanes[1].widht_factor"),
            std::string::npos);
  for (const char* name : {"dlc", "slalom", "constant_steer", "sine_steer"}) {
    EXPECT_NO_THROW(load_maneuver(source_path(fmt::format("configs/maneuvers/{}.json", name)))) << name;
  }
}

TEST(Surface, NamesAndValues) {
  EXPECT_EQ(surface_from_name("high", "--mu").mu_left, 0.85);
  EXPECT_EQ(surface_from_name("low", "--mu").mu_right, 0.35);
  const SurfaceSpec split = surface_from_name("split", "--mu");
  EXPECT_EQ(split.mu_left, 0.35);
  EXPECT_EQ(split.mu_right, 0.85);
  EXPECT_EQ(surface_from_name("0.5", "--mu").mu_left, 0.5);
  for (const char* bad : {"", "wet", "0", "-1", "0.5x", "nan", "3"}) {
    EXPECT_NE(error_of([&] { surface_from_name(bad, "--mu"); }).find("--mu"), std::string::npos) << bad;
  }
}

TEST(SimOptionsCheck, StepsMustBeWholeMultiples) {
  SimOptions o = testing::options_at(20.0);
  o.output_step_s = 0.0125;
  o.integration_step_s = 0.001;
  EXPECT_NE(error_of([&] {
              run_simulation(testing::big_suv(), testing::shipped_maneuver("dlc"), {}, o);
            }).find("output step"),
            std::string::npos);
  o = testing::options_at(20.0);
  o.integration_step_s = 0.002;  // the bound: ≤ 1 ms
  EXPECT_THROW(run_simulation(testing::big_suv(), testing::shipped_maneuver("dlc"), {}, o), InputError);
}

int run_cli(const std::string& args) {
  const std::string command =
      fmt::format("cd '{}' && '{}' simulate {} >/dev/null 2>&1", SIDESLIP_SOURCE_DIR, SIDESLIP_EXE, args);
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SimulateCommand, ExitCodes) {
  const std::string out = (std::filesystem::temp_directory_path() / "sideslip_sim_cli_test.csv").string();
  EXPECT_EQ(run_cli(fmt::format("--maneuver sine_steer --mu high --speed-kmh 60 -o '{}'", out)), 0);
  EXPECT_TRUE(std::filesystem::file_size(out) > 1000);
  EXPECT_EQ(run_cli(fmt::format("--maneuver dlc --mu wet --speed-kmh 60 -o '{}'", out)), 2);
  EXPECT_EQ(run_cli(fmt::format("--maneuver circle --mu high --speed-kmh 60 -o '{}'", out)), 2);
  EXPECT_EQ(run_cli(fmt::format("--maneuver dlc --mu high --speed-kmh -5 -o '{}'", out)), 2);
  EXPECT_EQ(run_cli(fmt::format("--maneuver dlc --mu high --speed-kmh fast -o '{}'", out)), 2);
  EXPECT_EQ(run_cli(fmt::format("--maneuver dlc --mu high --speed-kmh 60 --vehicle nope.json -o '{}'", out)),
            2);
  EXPECT_EQ(
      run_cli(fmt::format("--maneuver dlc --mu high --speed-kmh 60 --output-step-s 0.0125 -o '{}'", out)), 2);
  // A missing directory is created; a file where a directory must be is refused.
  EXPECT_EQ(run_cli(fmt::format("--maneuver dlc --mu high --speed-kmh 60 -o '{}/x.csv'", out)), 2);
  EXPECT_EQ(run_cli(fmt::format("--maneuver dlc --mu split --mu-left 0 --speed-kmh 60 -o '{}'", out)), 2);
  EXPECT_EQ(run_cli(fmt::format("--maneuver dlc --mu-left 0.3 --mu-right 0.9 --speed-kmh 60 -o '{}'", out)),
            0);
  // Too fast for ice: the run spins out, the CSV holds it up to there, and the exit code says so.
  EXPECT_EQ(run_cli(fmt::format("--maneuver dlc --mu 0.2 --speed-kmh 110 -o '{}'", out)), 2);
  std::filesystem::remove(out);
}

}  // namespace
}  // namespace sideslip::sim
