// The sweep config: strict keys naming their path, the effective config as a fixed point of print → parse,
// the grid's Cartesian product and the precedence of run config < case patch < grid value.
#include "sideslip/config/sweep_config.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sideslip/error.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

using nlohmann::json;

json base_config() {
  return json::parse(R"({
    "name": "t", "seeds": 3,
    "run": {"seed": 7, "sensors": {"preset": "paper"}},
    "cases": [{"name": "a", "file": "a.csv"},
              {"name": "b", "file": "b.csv", "seeds": 1, "run": {"sensors": {"preset": "none"}}}]
  })");
}

std::string error_of(const json& j) {
  try {
    sweep_config_from_json(j, "cfg.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepConfig, PrintParsePrintIsAFixedPoint) {
  json j = base_config();
  j["grid"] = json::parse(R"([{"key": "noise_scale", "values": [0, 2]},
                               {"key": "estimators.ekf.speed_noise_mps", "values": [0.05, 0.1, 0.2]}])");
  j["tables"] =
      json::parse(R"([{"title": "T", "rows": [{"label": "A", "case": "a"}, {"label": "B", "case": "b"}],
                                 "paper_table": 1, "group": "g", "note": "n"}])");
  const json printed = sweep_config_to_json(sweep_config_from_json(j, "cfg.json"));
  EXPECT_EQ(sweep_config_to_json(sweep_config_from_json(printed, "printed")), printed);
  EXPECT_EQ(printed["run"]["seed"], 7);
  EXPECT_EQ(printed["cases"][1]["seeds"], 1);
}

// The simulate block's accelerometer_rotation_terms: off unless set, printed only when on (the configs
// embedded in earlier result files print the same), and read back from the print.
TEST(SweepConfig, AccelerometerRotationTermsAreReadAndPrinted) {
  json j = json::parse(R"({"cases": [{"name": "s", "simulate": {"maneuver": "dlc", "speed_kmh": 80}}]})");
  const json plain = sweep_config_to_json(sweep_config_from_json(j, "cfg.json"));
  EXPECT_FALSE(plain["cases"][0]["simulate"].contains("accelerometer_rotation_terms"));
  j["cases"][0]["simulate"]["accelerometer_rotation_terms"] = true;
  const SweepConfig c = sweep_config_from_json(j, "cfg.json");
  EXPECT_TRUE(c.cases[0].simulate->accelerometer_rotation_terms);
  const json printed = sweep_config_to_json(c);
  EXPECT_EQ(printed["cases"][0]["simulate"]["accelerometer_rotation_terms"], true);
  EXPECT_TRUE(sweep_config_from_json(printed, "printed").cases[0].simulate->accelerometer_rotation_terms);
  j["cases"][0]["simulate"]["accelerometer_rotation_terms"] = "yes";
  EXPECT_NE(error_of(j).find("key 'cases[0].simulate.accelerometer_rotation_terms'"), std::string::npos)
      << error_of(j);
}

TEST(SweepConfig, UnknownKeysNameTheirPath) {
  json j = base_config();
  j["cases"][0]["fle"] = "x.csv";
  EXPECT_NE(error_of(j).find("key 'cases[0].fle': unknown key"), std::string::npos) << error_of(j);
  // The typo instead of "file" (then the case has neither a file nor a simulate block): the typo is named.
  j = base_config();
  j["cases"][0].erase("file");
  j["cases"][0]["fle"] = "x.csv";
  EXPECT_NE(error_of(j).find("key 'cases[0].fle': unknown key"), std::string::npos) << error_of(j);
  j = base_config();
  j["run"]["sensors"]["yaw_noise"] = 1;
  EXPECT_NE(error_of(j).find("key 'run.sensors.yaw_noise': unknown key"), std::string::npos) << error_of(j);
  j = base_config();
  j["cases"][1]["run"]["estimators"] = {{"ekf", {{"speed_nosie_mps", 1}}}};
  EXPECT_NE(error_of(j).find("cases[1].run.estimators.ekf.speed_nosie_mps"), std::string::npos)
      << error_of(j);
  j = base_config();
  j["grid"] = json::parse(R"([{"key": "estimators.ekf.speed_noise_mps", "values": [0.1, -1]}])");
  EXPECT_NE(error_of(j).find("grid[0].estimators.ekf.speed_noise_mps"), std::string::npos) << error_of(j);
  j = base_config();
  j["grid"] = json::parse(R"([{"key": "mu", "values": [0.5]}])");
  EXPECT_NE(error_of(j).find("needs simulated cases, case 'a' is a file"), std::string::npos) << error_of(j);
  j = base_config();
  j["tables"] = json::parse(R"([{"title": "T", "rows": [{"label": "A", "case": "zz"}]}])");
  EXPECT_NE(error_of(j).find("key 'tables[0].rows[0].case': no case named 'zz'"), std::string::npos);
  j = base_config();
  j["cases"][1]["name"] = "a";
  EXPECT_NE(error_of(j).find("unique"), std::string::npos);
  j = base_config();
  j["cases"][0]["simulate"] = {{"maneuver", "dlc"}, {"speed_kmh", 80}};
  EXPECT_NE(error_of(j).find("exactly one of a 'file', a 'simulate' or a 'replay'"), std::string::npos);
}

TEST(SweepConfig, GridIsTheCartesianProductLastAxisFastest) {
  json j = base_config();
  j["grid"] = json::parse(R"([{"key": "noise_scale", "values": [0, 1]},
                               {"key": "estimators.fw.alpha", "values": [1, 2, 3]}])");
  const SweepConfig c = sweep_config_from_json(j, "cfg.json");
  ASSERT_EQ(grid_point_count(c), 6u);
  EXPECT_EQ(grid_point_values(c, 0), (std::vector<json>{0, 1}));
  EXPECT_EQ(grid_point_values(c, 2), (std::vector<json>{0, 3}));
  EXPECT_EQ(grid_point_values(c, 4), (std::vector<json>{1, 2}));
  EXPECT_EQ(grid_point_label(c, 5), "noise_scale=1, estimators.fw.alpha=3");
  EXPECT_DOUBLE_EQ(scenario_run_config(c, 0, 4).estimators.fw.alpha, 2.0);
}

TEST(SweepConfig, PrecedenceRunThenCaseThenGridAndNoiseScaleMultipliesSigmas) {
  json j = base_config();
  j["cases"][0]["run"] = {{"sensors",
                           {{"ay_noise_mps2", 0.5},
                            {"ay_bias_mps2", 0.1},
                            {"speed_drift_mps_sqrt_s", 0.02},
                            {"sample_time_jitter_s", 0.001},
                            {"ax_latency_s", 0.05},
                            {"ay_quantization_mps2", 0.01}}}};
  j["grid"] = json::parse(R"([{"key": "noise_scale", "values": [3]},
                               {"key": "sensors.ax_noise_mps2", "values": [0.2]}])");
  const SweepConfig c = sweep_config_from_json(j, "cfg.json");
  const RunConfig r = scenario_run_config(c, 0, 0);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_DOUBLE_EQ(r.sensors.ay_noise_mps2, 1.5);  // case value × 3
  EXPECT_DOUBLE_EQ(r.sensors.ay_bias_mps2, 0.1);   // biases are not scaled
  EXPECT_DOUBLE_EQ(r.sensors.speed_drift_mps_sqrt_s, 0.06);  // drift and jitter are random: scaled
  EXPECT_DOUBLE_EQ(r.sensors.sample_time_jitter_s, 0.003);
  EXPECT_DOUBLE_EQ(r.sensors.ax_latency_s, 0.05);  // deterministic errors are not
  EXPECT_DOUBLE_EQ(r.sensors.ay_quantization_mps2, 0.01);
  EXPECT_DOUBLE_EQ(r.sensors.ax_noise_mps2, 0.6);  // grid value × 3
  EXPECT_NEAR(r.sensors.yaw_rate_noise_rad_s, units::deg_to_rad(0.6), 1e-15);
  // Case b starts from the "none" preset: zero stays zero whatever the scale.
  EXPECT_DOUBLE_EQ(scenario_run_config(c, 1, 0).sensors.yaw_rate_noise_rad_s, 0.0);
  EXPECT_EQ(case_seed_count(c, 0), 3u);
  EXPECT_EQ(case_seed_count(c, 1), 1u);
}

TEST(SweepConfig, SimulationKeysReachTheSimulatorOptions) {
  json j = json::parse(R"({"cases": [{"name": "s", "simulate": {"maneuver": "dlc", "surface": "split",
                                                                "speed_kmh": 65}}],
                            "grid": [{"key": "mu", "values": [0.3, 1.0]}, {"key": "speed_kmh", "values": [40]},
                                     {"key": "simulation.tire.shape_lateral", "values": [1.4]}]})");
  const SweepConfig c = sweep_config_from_json(j, "cfg.json");
  EXPECT_DOUBLE_EQ(c.cases[0].simulate->mu_left, 0.35);
  EXPECT_DOUBLE_EQ(c.cases[0].simulate->mu_right, 0.85);
  const SimulatedCase s = *scenario_simulation(c, 0, 1);
  EXPECT_DOUBLE_EQ(s.mu_left, 1.0);
  EXPECT_DOUBLE_EQ(s.mu_right, 1.0);
  EXPECT_DOUBLE_EQ(s.speed_kmh, 40.0);
  EXPECT_EQ(s.vehicle_simulation_patch, json::parse(R"({"tire": {"shape_lateral": 1.4}})"));
}

}  // namespace
}  // namespace sideslip
