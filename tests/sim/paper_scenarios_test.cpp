// Test 5: the closed-loop driver completes every paper scenario stably at the paper's entry speeds
// (|β| < 10°, no spin-out), and the 80 km/h DLC on µ 0.85 stays inside the ISO 3888-1 cones.
#include <gtest/gtest.h>

#include <cmath>

#include "sideslip/units.hpp"
#include "sim_test_support.hpp"

namespace sideslip::sim {
namespace {

using testing::big_suv;
using testing::options_at;
using testing::shipped_maneuver;

struct Scenario {
  const char* maneuver;
  const char* mu;
  double speed_kmh;
};

class PaperScenario : public ::testing::TestWithParam<Scenario> {};

TEST_P(PaperScenario, IsCompletedStably) {
  const Scenario s = GetParam();
  const SimulationResult run =
      run_simulation(big_suv(), shipped_maneuver(s.maneuver), surface_from_name(s.mu, "mu"),
                     options_at(units::kmh_to_mps(s.speed_kmh)));
  EXPECT_TRUE(run.summary.completed);
  EXPECT_FALSE(run.summary.spun_out);
  EXPECT_LT(run.summary.peak_abs_beta_rad, units::deg_to_rad(10.0));
  EXPECT_LT(run.summary.max_path_deviation_m, 1.0);
  std::printf(
      "%s %s %.0f km/h: peak |beta| %.2f deg, |ay| %.3f g, |alpha| f %.2f r %.2f deg, path dev %.3f m, "
      "lane margin %.3f m\n",
      s.maneuver, s.mu, s.speed_kmh, units::rad_to_deg(run.summary.peak_abs_beta_rad),
      units::mps2_to_g(run.summary.peak_abs_ay_mps2),
      units::rad_to_deg(run.summary.peak_abs_slip_angle_front_rad),
      units::rad_to_deg(run.summary.peak_abs_slip_angle_rear_rad), run.summary.max_path_deviation_m,
      run.summary.min_lane_margin_m);
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScenario,
                         ::testing::Values(Scenario{"dlc", "high", 80}, Scenario{"dlc", "low", 60},
                                           Scenario{"dlc", "split", 65}, Scenario{"slalom", "high", 90},
                                           Scenario{"slalom", "low", 50}, Scenario{"slalom", "split", 55}));

TEST(DoubleLaneChange, StaysInsideTheConesAt80KmhOnHighFriction) {
  const SimulationResult run =
      run_simulation(big_suv(), shipped_maneuver("dlc"), {0.85, 0.85}, options_at(units::kmh_to_mps(80.0)));
  ASSERT_TRUE(run.summary.completed);
  EXPECT_GT(run.summary.min_lane_margin_m, 0.0) << run.summary.min_lane_margin_section;
  EXPECT_GT(units::mps2_to_g(run.summary.peak_abs_ay_mps2), 0.3);  // a real lane change, not a drift
}

// The cone check can fail: far too fast for the friction, the vehicle leaves the lanes or spins.
TEST(DoubleLaneChange, TooFastOnLowFrictionLeavesTheLanes) {
  const SimulationResult run =
      run_simulation(big_suv(), shipped_maneuver("dlc"), {0.35, 0.35}, options_at(units::kmh_to_mps(90.0)));
  EXPECT_TRUE(run.summary.spun_out || run.summary.min_lane_margin_m < 0.0);
}

// Tire saturation on low µ: at the same speed the slip angles relative to the tires' peak are far larger
// than on high µ, and the driver needs more steering.
TEST(Slalom, LowFrictionUsesMoreOfTheTire) {
  const double speed = units::kmh_to_mps(60.0);
  const SimulationResult high =
      run_simulation(big_suv(), shipped_maneuver("slalom"), {0.85, 0.85}, options_at(speed));
  const SimulationResult low =
      run_simulation(big_suv(), shipped_maneuver("slalom"), {0.35, 0.35}, options_at(speed));
  EXPECT_GT(low.summary.peak_abs_slip_angle_rear_rad, 1.2 * high.summary.peak_abs_slip_angle_rear_rad);
  EXPECT_GT(low.summary.peak_abs_beta_rad, high.summary.peak_abs_beta_rad);
}

// The preview driver converges onto a path offset without oscillation (a closed-loop fixed point).
TEST(PreviewDriver, ConvergesOntoAnOffsetPath) {
  ManeuverSpec m = shipped_maneuver("dlc");
  m.lanes.clear();
  m.path = ReferencePath({{0.0, 0.0}, {1.0, 1.0}}, PathBlend::kCosine);  // a 1 m step: 1 m left from X = 1
  m.end_x_m = 150.0;
  const SimulationResult run = run_simulation(big_suv(), m, {0.85, 0.85}, options_at(20.0));
  ASSERT_TRUE(run.summary.completed);
  const auto& y = run.trace.y_m;
  const double final_y = y.back();
  EXPECT_NEAR(final_y, 1.0, 0.01);
  EXPECT_NEAR(units::rad_to_deg(run.trace.yaw_rad.back()), 0.0, 0.05);
  double overshoot = 0;
  for (double v : y) overshoot = std::max(overshoot, v - 1.0);
  EXPECT_LT(overshoot, 0.1);
}

}  // namespace
}  // namespace sideslip::sim
