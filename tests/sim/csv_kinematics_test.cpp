// Test 4: the written CSV satisfies the CG kinematics ay = v̇y + r vx and ax = v̇x − r vy, evaluated on
// the printed numbers (central differences at the 0.01 s output step). Also: the writer's format.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "sideslip/formats/maneuver_csv_writer.hpp"
#include "sideslip/sim/simulation_table.hpp"
#include "sideslip/units.hpp"
#include "sim_test_support.hpp"

namespace sideslip {
namespace {

using sim::testing::big_suv;
using sim::testing::options_at;
using sim::testing::shipped_maneuver;

// Parses the writer's output back into columns (header names → values).
ManeuverTable parse(const std::string& text) {
  ManeuverTable t;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ',');)
    t.names.push_back(name.substr(name.find_first_not_of(' ')));
  t.columns.resize(t.names.size());
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::size_t c = 0;
    for (std::string cell; std::getline(row, cell, ','); ++c) t.columns.at(c).push_back(std::stod(cell));
    EXPECT_EQ(c, t.names.size());
  }
  return t;
}

// Worst and RMS residual of the two identities over the interior rows (m/s²).
struct Residuals {
  double worst_lateral = 0, rms_lateral = 0, worst_longitudinal = 0, rms_longitudinal = 0;
};

Residuals kinematic_residuals(const ManeuverTable& t) {
  const auto col = [&](const char* n) { return t.columns.at(t.find(n)); };
  const auto time = col("Time"), vx = col("Vx"), vy = col("Vy"), r = col("AVz"), ax = col("Ax"),
             ay = col("Ay");
  Residuals res;
  std::size_t n = 0;
  for (std::size_t i = 1; i + 1 < time.size(); ++i) {
    const double h2 = time[i + 1] - time[i - 1];
    const double dvx = units::kmh_to_mps(vx[i + 1] - vx[i - 1]) / h2,
                 dvy = units::kmh_to_mps(vy[i + 1] - vy[i - 1]) / h2;
    const double rate = units::deg_to_rad(r[i]), vxi = units::kmh_to_mps(vx[i]),
                 vyi = units::kmh_to_mps(vy[i]);
    const double e_lat = units::g_to_mps2(ay[i]) - (dvy + rate * vxi);
    const double e_long = units::g_to_mps2(ax[i]) - (dvx - rate * vyi);
    res.worst_lateral = std::max(res.worst_lateral, std::abs(e_lat));
    res.worst_longitudinal = std::max(res.worst_longitudinal, std::abs(e_long));
    res.rms_lateral += e_lat * e_lat;
    res.rms_longitudinal += e_long * e_long;
    ++n;
  }
  res.rms_lateral = std::sqrt(res.rms_lateral / static_cast<double>(n));
  res.rms_longitudinal = std::sqrt(res.rms_longitudinal / static_cast<double>(n));
  return res;
}

// Stated tolerance: 0.01 m/s² worst case, 0.002 m/s² RMS (the central difference's own error at 0.01 s
// plus the printed resolution, 3e-6 m/s over 0.02 s).
TEST(CsvKinematics, AccelerationsMatchTheVelocitiesInEveryPaperManeuver) {
  for (const auto& [name, mu, speed_kmh] :
       {std::tuple{"dlc", 0.85, 80.0}, std::tuple{"slalom", 0.85, 90.0}, std::tuple{"slalom", 0.35, 50.0},
        std::tuple{"straight_bank", 0.85, 72.0}}) {  // on a bank the identity holds too (Ay excludes g)
    const ManeuverTable t = sim::simulation_table(sim::run_simulation(
        big_suv(), shipped_maneuver(name), {mu, mu}, options_at(units::kmh_to_mps(speed_kmh))));
    const Residuals res = kinematic_residuals(parse(format_maneuver_csv(t)));
    EXPECT_LT(res.worst_lateral, 0.01) << name;
    EXPECT_LT(res.rms_lateral, 0.002) << name;
    EXPECT_LT(res.worst_longitudinal, 0.01) << name;
    EXPECT_LT(res.rms_longitudinal, 0.002) << name;
    std::printf("%s mu %.2f: ay residual worst %.2e rms %.2e, ax residual worst %.2e rms %.2e m/s^2\n", name,
                mu, res.worst_lateral, res.rms_lateral, res.worst_longitudinal, res.rms_longitudinal);
  }
}

// The check can fail: a sign error in the identity is caught.
TEST(CsvKinematics, AWrongSignIsDetected) {
  ManeuverTable t = sim::simulation_table(
      sim::run_simulation(big_suv(), shipped_maneuver("slalom"), {0.85, 0.85}, options_at(25.0)));
  for (double& v : t.columns[t.find("AVz")]) v = -v;
  EXPECT_GT(kinematic_residuals(parse(format_maneuver_csv(t))).worst_lateral, 1.0);
}

TEST(CsvWriter, HeaderSeparatorsDecimalsAndNegativeZero) {
  ManeuverTable t;
  t.names = {"Time", "Vx", "Ay"};
  t.columns = {{0.0, 0.01}, {80.0, 79.999994}, {-1e-9, 0.5}};
  EXPECT_EQ(format_maneuver_csv(t), "Time, Vx, Ay\n0.000, 80.00000, 0.000000\n0.010, 79.99999, 0.500000\n");
  t.units = {"s", "km/h", "g"};
  EXPECT_EQ(format_maneuver_csv(t).substr(0, 26), "Time, Vx, Ay\ns, km/h, g\n0.");
}

TEST(CsvWriter, SimulatorColumnsAreTheDesignContract) {
  const std::vector<std::string> expected{"Time",   "Vx",     "Vy",     "Beta",     "AVz",      "Ax",
                                          "Ay",     "Ax_SM",  "Ay_SM",  "Steer_L1", "Steer_R1", "Steer_SW",
                                          "AVy_L1", "AVy_R1", "AVy_L2", "AVy_R2",   "Roll",     "Pitch",
                                          "Yaw",    "Xo",     "Yo",     "Station"};
  EXPECT_EQ(sim::simulator_column_names(), expected);
}

}  // namespace
}  // namespace sideslip
