// The optional rotation terms of the sprung-mass accelerometer (SimOptions::accelerometer_rotation_terms):
// Ay_SM gains −h' φ̈ and Ax_SM gains +hp θ̈. Checked against the roll and pitch angles the same run
// writes (second central differences), and off by default.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sideslip/sim/vehicle_model.hpp"
#include "sideslip/units.hpp"
#include "sim_test_support.hpp"

namespace sideslip::sim {
namespace {

using testing::big_suv;

TEST(AccelerometerRotationTerms, AreTheTangentialAccelerationOfTheSprungMassAboutItsAxes) {
  // A steering step, coasting: after the step every input is constant, so roll and pitch are smooth and
  // their second differences are second derivatives (a steer that changes every 1 ms step is held over
  // the step, which puts a jump of ∂φ̈/∂δ · δ̇ · dt into φ̈ at each step).
  ManeuverSpec m = testing::open_loop_constant(units::deg_to_rad(60.0), 1.0, 6.0);
  m.longitudinal = {LongitudinalMode::kCoast, 0.0, 0.0};
  SimOptions o = testing::options_at(units::kmh_to_mps(60.0));
  o.output_step_s = 0.001;  // fine sampling: the second differences below are then accurate to O(1e-6)
  const Trace plain = run_simulation(big_suv(), m, {0.85, 0.85}, o).trace;
  o.accelerometer_rotation_terms = true;
  const Trace with = run_simulation(big_suv(), m, {0.85, 0.85}, o).trace;
  const VehicleModel model(big_suv());
  const double h_roll = model.roll_arm_m(), h_pitch = model.pitch_arm_m();
  EXPECT_NEAR(h_roll, 0.385, 0.001);  // configs/vehicles/README.md

  // Everything but the accelerometer columns is the same run.
  EXPECT_TRUE(plain.vy_mps == with.vy_mps);
  EXPECT_TRUE(plain.yaw_rate_rad_s == with.yaw_rate_rad_s);
  EXPECT_TRUE(plain.ay_mps2 == with.ay_mps2);
  EXPECT_TRUE(plain.roll_rad == with.roll_rad);
  EXPECT_TRUE(plain.pitch_rad == with.pitch_rad);
  const auto &time = with.time_s, &roll = with.roll_rad, &pitch = with.pitch_rad;
  double worst_y = 0, worst_x = 0, peak_y = 0, peak_x = 0;
  for (std::size_t i = 1; i + 1 < time.size(); ++i) {
    // The step at 1 s: the accelerations jump there, a difference across it is no second derivative;
    // and for 50 ms after it the wheel-slip mode (time constant ≈ 2 ms) is in fx, hence in θ̈.
    // The same at 0 s, where coasting replaces the run-up's drive torque.
    if (time[i] < 0.05 || (time[i] > m.open_loop.start_s - 1.5e-3 && time[i] < m.open_loop.start_s + 0.05))
      continue;
    const double h = time[i + 1] - time[i];
    const double roll_acc = (roll[i + 1] - 2 * roll[i] + roll[i - 1]) / (h * h);
    const double pitch_acc = (pitch[i + 1] - 2 * pitch[i] + pitch[i - 1]) / (h * h);
    const double dy = with.ay_sm_mps2[i] - plain.ay_sm_mps2[i];
    const double dx = with.ax_sm_mps2[i] - plain.ax_sm_mps2[i];
    worst_y = std::max(worst_y, std::abs(dy + h_roll * roll_acc));
    worst_x = std::max(worst_x, std::abs(dx - h_pitch * pitch_acc));
    peak_y = std::max(peak_y, std::abs(dy));
    peak_x = std::max(peak_x, std::abs(dx));
  }
  // Tolerance 1e-4 m/s²: the O(h²) error of the second difference at 1 ms.
  EXPECT_LT(worst_y, 1e-4);
  EXPECT_LT(worst_x, 1e-4);
  EXPECT_GT(peak_y, 1000 * 1e-4);
  EXPECT_GT(peak_x, 100 * 1e-4);  // the term is large against the tolerance, so the check can fail
  std::printf(
      "rotation terms: peak |h' roll''| %.3f m/s^2 (residual %.1e), peak |hp pitch''| %.4f m/s^2 "
      "(residual %.1e)\n",
      peak_y, worst_y, peak_x, worst_x);
}

TEST(AccelerometerRotationTerms, CommandLineFlag) {
  const auto tmp = std::filesystem::temp_directory_path();
  const std::string plain = (tmp / "sideslip_art_plain.csv").string(),
                    with = (tmp / "sideslip_art_with.csv").string();
  const auto run = [](const std::string& args) {
    const std::string command = fmt::format(
        "cd '{}' && '{}' simulate --maneuver sine_steer --mu high --speed-kmh 60 "
        "{} >/dev/null 2>&1",
        SIDESLIP_SOURCE_DIR, SIDESLIP_EXE, args);
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  ASSERT_EQ(run(fmt::format("-o '{}'", plain)), 0);
  ASSERT_EQ(run(fmt::format("--accelerometer-rotation-terms -o '{}'", with)), 0);
  const auto read = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  EXPECT_NE(read(plain), read(with));
  std::filesystem::remove(plain);
  std::filesystem::remove(with);
}

}  // namespace
}  // namespace sideslip::sim
