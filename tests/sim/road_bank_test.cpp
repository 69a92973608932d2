// A banked road section (maneuver.hpp BankSection, vehicle_model.hpp): gravity's in-plane component
// acts in the lateral force balance and shifts load, the accelerometer-like Ay_SM sees it, the kinematic
// Ay = v̇y + r vx does not. Sign per ISO 8855: bank > 0 raises the road's left side.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "sideslip/config/maneuver_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "sideslip/sim/vehicle_model.hpp"
#include "sideslip/units.hpp"
#include "sim_test_support.hpp"

namespace sideslip::sim {
namespace {

using testing::big_suv;
using testing::options_at;
using testing::shipped_maneuver;
constexpr double kGravity_mps2 = units::kStandardGravity_mps2;

TEST(BankSection, AngleRampsUpHoldsAndRampsDown) {
  BankSection b{100.0, 300.0, units::deg_to_rad(4.0), 20.0};
  EXPECT_EQ(b.angle_at(50.0), 0.0);
  EXPECT_EQ(b.angle_at(100.0), 0.0);
  EXPECT_NEAR(b.angle_at(110.0), 0.5 * b.angle_rad, 1e-15);
  EXPECT_EQ(b.angle_at(120.0), b.angle_rad);
  EXPECT_EQ(b.angle_at(200.0), b.angle_rad);
  EXPECT_NEAR(b.angle_at(290.0), 0.5 * b.angle_rad, 1e-15);
  EXPECT_EQ(b.angle_at(300.0), 0.0);
  EXPECT_EQ(BankSection{}.angle_at(10.0), 0.0);
}

TEST(BankSection, ConfigKeysAreStrict) {
  nlohmann::json j = parse_json_file(testing::source_path("configs/maneuvers/straight_bank.json"));
  const ManeuverSpec m = maneuver_from_json(j, "bank.json");
  EXPECT_NEAR(m.bank.angle_rad, units::deg_to_rad(5.0), 1e-15);
  nlohmann::json bad = j;
  bad["bank"]["slope_deg"] = 1.0;
  try {
    maneuver_from_json(bad, "bank.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bank.slope_deg"), std::string::npos) << e.what();
  }
  bad = j;
  bad["bank"]["ramp_m"] = 200.0;  // two ramps longer than the section
  EXPECT_THROW(maneuver_from_json(bad, "bank.json"), InputError);
}

// The loads carry m g cos θb and sum to it at any state; the tires of the low (right) side carry more.
TEST(BankedRoad, WheelLoadsSumToTheNormalWeightAndShiftToTheLowSide) {
  const SimVehicle& v = big_suv();
  const VehicleModel model(v);
  VehicleState x = model.straight_running_state(20.0);
  VehicleInputs u;
  u.road_mu = {0.85, 0.85, 0.85, 0.85};
  u.road_bank_rad = units::deg_to_rad(6.0);
  x[kAyLagged] = kGravity_mps2 * std::sin(u.road_bank_rad);  // the specific force a held line needs
  x[kRoll] = 0.01;
  VehicleOutputs out;
  model.evaluate(x, u, out);
  const double sum = std::accumulate(out.load_n.begin(), out.load_n.end(), 0.0);
  EXPECT_NEAR(sum, v.nominal.mass_kg * kGravity_mps2 * std::cos(u.road_bank_rad), 1e-9 * sum);
  EXPECT_GT(out.load_n[kFrontRight], out.load_n[kFrontLeft]);
  EXPECT_GT(out.load_n[kRearRight], out.load_n[kRearLeft]);
  // With no tire forces (straight, no slip) the body accelerates down the slope: ay = −g sin θb.
  VehicleState y = model.straight_running_state(20.0);
  model.evaluate(y, u, out);
  EXPECT_NEAR(out.ay_mps2 - out.specific_force_y_mps2, -kGravity_mps2 * std::sin(u.road_bank_rad), 1e-12);
}

// Open loop, wheel straight: the vehicle drifts to the low (right) side, and the accelerometer reads the
// uphill side force the tires then build.
TEST(BankedRoad, WithoutSteeringTheVehicleDriftsDownhill) {
  ManeuverSpec m = testing::open_loop_constant(0.0, 0.0, 4.0);
  m.bank = {-1.0, 1e6, units::deg_to_rad(5.0), 0.0};
  const Trace t = run_simulation(big_suv(), m, {0.85, 0.85}, options_at(20.0)).trace;
  EXPECT_LT(t.y_m.back(), -0.5);
  EXPECT_GT(units::mps2_to_g(t.ay_sm_mps2.back()), 0.05);
}

// Steady straight driving on a constant bank with the driver holding the line: the tires carry the
// in-plane gravity (f_y = g sin θb), the kinematic Ay stays ≈ 0, and Ay_SM − Ay = g sin(θb + φ)
// (f_y cos φ + g cos θb sin φ with ay = 0). Tolerance 3e-4 g: the printed resolution (1e-6 g) plus the
// residual ay of the line-holding driver times (1 − cos φ) and the small heading error ψ.
TEST(BankedRoad, AccelerometerSeesTheBankAndTheKinematicAyDoesNot) {
  const SimVehicle& v = big_suv();
  const ManeuverSpec m = shipped_maneuver("straight_bank");
  const double bank = m.bank.angle_rad;
  const SimulationResult run = run_simulation(v, m, {0.85, 0.85}, options_at(20.0));
  ASSERT_TRUE(run.summary.completed);
  const auto &station = run.trace.station_m, &ay = run.trace.ay_mps2, &ay_sm = run.trace.ay_sm_mps2,
             &roll = run.trace.roll_rad, &yo = run.trace.y_m;
  const double hs = v.sprung_cg_height_m(), wheelbase = v.wheelbase_m();
  const double h_axis = (v.roll_centre_height_front_m * v.nominal.cg_to_rear_axle_m +
                         v.roll_centre_height_rear_m * v.nominal.cg_to_front_axle_m) /
                        wheelbase;
  const double arm = hs - h_axis,
               k_roll = v.roll_stiffness_front_nm_per_rad + v.roll_stiffness_rear_nm_per_rad;
  // Fixed point of the roll equation with f_y = g sin θb: Kφ φ = ms h' (g sin θb cos φ + g cos θb sin φ).
  double roll_expected = 0.0;
  for (int i = 0; i < 50; ++i) {
    roll_expected = v.sprung_mass_kg * arm * kGravity_mps2 * std::sin(bank + roll_expected) / k_roll;
  }
  std::size_t checked = 0;
  double worst = 0.0, roll_on_bank_deg = 0.0;
  for (std::size_t i = 0; i < station.size(); ++i) {
    // The constant part of the bank, after 100 m to settle.
    if (station[i] < m.bank.start_station_m + m.bank.ramp_m + 100.0 ||
        station[i] > m.bank.end_station_m - m.bank.ramp_m)
      continue;
    const double phi = roll[i];
    roll_on_bank_deg = units::rad_to_deg(roll[i]);
    const double error = units::mps2_to_g(ay_sm[i] - ay[i]) - std::sin(bank + phi);  // in g
    worst = std::max(worst, std::abs(error));
    EXPECT_LT(std::abs(units::mps2_to_g(ay[i])), 2e-3);  // the kinematic Ay (g): no bank in it
    EXPECT_NEAR(phi, roll_expected, 0.01 * roll_expected);  // steady roll on the bank
    // The driver holds the line; its preview law has no integral action, so the constant downhill force
    // leaves a steady offset (6 cm at 5° and 72 km/h).
    EXPECT_LT(std::abs(yo[i]), 0.1);
    ++checked;
  }
  EXPECT_GT(checked, 300u);
  EXPECT_LT(worst, 3e-4);
  EXPECT_GT(roll_expected, 0.0);  // left side up, like the road
  std::printf(
      "bank %.1f deg: roll %.3f deg (fixed point %.3f), worst |Ay_SM - Ay - sin(bank + roll)| %.2e g\n",
      units::rad_to_deg(bank), roll_on_bank_deg, units::rad_to_deg(roll_expected), worst);
}

// The level road is untouched: the same maneuver without the bank section has Ay_SM − Ay = sin φ only,
// and zero bank everywhere gives the same table as no bank at all.
TEST(BankedRoad, ZeroBankIsTheLevelRoad) {
  ManeuverSpec m = shipped_maneuver("straight_bank");
  const SimulationResult banked = run_simulation(big_suv(), m, {0.85, 0.85}, options_at(20.0));
  m.bank.angle_rad = 0.0;
  const SimulationResult zero = run_simulation(big_suv(), m, {0.85, 0.85}, options_at(20.0));
  m.bank = BankSection{};
  const SimulationResult none = run_simulation(big_suv(), m, {0.85, 0.85}, options_at(20.0));
  EXPECT_TRUE(testing::same_samples(zero, none));
  EXPECT_FALSE(testing::same_samples(banked, none));
  for (double v : none.trace.ay_sm_mps2) EXPECT_LT(std::abs(units::mps2_to_g(v)), 1e-5);
}

}  // namespace
}  // namespace sideslip::sim
