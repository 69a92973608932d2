// Physics of the reference vehicle, checked against results that follow from the equations
// (issue 4, tests 1, 3, 6 and 7, plus conservation and steady-state roll).
#include <gtest/gtest.h>

#include <cmath>

#include "sideslip/sim/vehicle_model.hpp"
#include "sideslip/units.hpp"
#include "sim_test_support.hpp"

namespace sideslip::sim {
namespace {

using testing::big_suv;
using testing::open_loop_constant;
using testing::options_at;
constexpr double kG = units::kStandardGravity_mps2;

// Value of `signal` (a signal of `t`) at time t (exact sample instants only).
double at(const Trace& t, const std::vector<double>& signal, double time_s) {
  for (std::size_t i = 0; i < t.time_s.size(); ++i) {
    if (std::abs(t.time_s[i] - time_s) < 1e-9) return signal[i];
  }
  ADD_FAILURE() << "no sample at " << time_s;
  return NAN;
}

TEST(VehicleModel, WheelLoadsAlwaysSumToTheWeight) {
  const VehicleModel model(big_suv());
  VehicleState x = model.straight_running_state(20.0);
  VehicleInputs u;
  u.road_mu.fill(0.85);
  VehicleOutputs out;
  for (double ay : {-4.0, 0.0, 3.0}) {
    for (double ax : {-5.0, 0.0, 2.0}) {
      x[kAyLagged] = ay;
      x[kAxLagged] = ax;
      x[kRoll] = 0.01 * ay;
      x[kRollRate] = 0.05;
      model.evaluate(x, u, out);
      const double sum = out.load_n[0] + out.load_n[1] + out.load_n[2] + out.load_n[3];
      EXPECT_NEAR(sum, big_suv().nominal.mass_kg * kG, 1e-9 * sum);
      // Braking loads the front axle, a left turn loads the right wheels.
      if (ax < 0) {
        EXPECT_GT(out.load_n[kFrontLeft] + out.load_n[kFrontRight], 2 * big_suv().static_load_front_n());
      }
      if (ay > 0) {
        EXPECT_GT(out.load_n[kFrontRight], out.load_n[kFrontLeft]);
      }
    }
  }
}

// Test 1: at small lateral acceleration the simulator agrees with the linear bicycle model built from
// its own axle stiffnesses at static load (which calibration makes the nominal Cf, Cr).
TEST(SteadyCircle, YawRateGainAndSideslipMatchTheLinearBicycleModel) {
  const SimVehicle& v = big_suv();
  const double speed = 20.0, sw = units::deg_to_rad(10.0);
  const SimulationResult run =
      run_simulation(v, open_loop_constant(sw, 0.5, 12.0), {0.85, 0.85}, options_at(speed));
  ASSERT_TRUE(run.summary.completed);
  const double m = v.nominal.mass_kg, a = v.nominal.cg_to_front_axle_m, b = v.nominal.cg_to_rear_axle_m;
  const double cf = v.nominal.cornering_stiffness_front_n_per_rad,
               cr = v.nominal.cornering_stiffness_rear_n_per_rad;
  const double wheelbase = a + b;
  const Trace& t = run.trace;
  const double vx = at(t, t.vx_mps, 12.0);
  const double delta = sw / v.nominal.steering_ratio;
  // Gillespie (1992) eq 6.13 and 6.17: r/δ = vx / (L + K vx²), K = (m/L)(b/Cf − a/Cr);
  // β = r (b/vx − m a vx / (L Cr)).
  const double understeer = m / wheelbase * (b / cf - a / cr);
  const double r_linear = vx * delta / (wheelbase + understeer * vx * vx);
  const double beta_linear = r_linear * (b / vx - m * a * vx / (wheelbase * cr));
  const double r_sim = at(t, t.yaw_rate_rad_s, 12.0);
  const double beta_sim = at(t, t.beta_rad, 12.0);
  // Steady: the yaw rate no longer changes.
  EXPECT_NEAR(at(t, t.yaw_rate_rad_s, 11.0), r_sim, 1e-4 * std::abs(r_sim));
  EXPECT_LT(std::abs(units::mps2_to_g(at(t, t.ay_mps2, 12.0))), 0.2);  // small lateral acceleration (g)
  EXPECT_NEAR(r_sim, r_linear, 0.05 * std::abs(r_linear));
  EXPECT_NEAR(beta_sim, beta_linear, 0.05 * std::abs(beta_linear));
  RecordProperty("yaw_rate_ratio", std::to_string(r_sim / r_linear));
  RecordProperty("beta_ratio", std::to_string(beta_sim / beta_linear));
  std::printf(
      "steady circle: r sim %.5f / linear %.5f rad/s (%.2f%%), beta sim %.5f / linear %.5f rad (%.2f%%)\n",
      r_sim, r_linear, 100 * (r_sim / r_linear - 1), beta_sim, beta_linear,
      100 * (beta_sim / beta_linear - 1));

  // Steady roll is the fixed point of the roll equation: φ = ms h' ay / (Kφ − ms g h').
  const VehicleModel model(v);
  const double hs = v.sprung_cg_height_m();
  const double h_axis = (v.roll_centre_height_front_m * b + v.roll_centre_height_rear_m * a) / wheelbase;
  const double arm = hs - h_axis,
               k_roll = v.roll_stiffness_front_nm_per_rad + v.roll_stiffness_rear_nm_per_rad;
  const double ay = at(t, t.ay_mps2, 12.0);
  const double roll_expected = v.sprung_mass_kg * arm * ay / (k_roll - v.sprung_mass_kg * kG * arm);
  EXPECT_NEAR(at(t, t.roll_rad, 12.0), roll_expected, 0.01 * roll_expected);
  EXPECT_GT(roll_expected, 0.0);  // ISO: a left turn rolls the body right, left side up
}

// Test 3: coasting on a level road decelerates by drag and rolling resistance only:
// v̇ = −(½ ρ CdA v² + fr m g) / (m + Σ Jw/rw²) (the wheels slow down with the body).
TEST(Coasting, DeceleratesByDragAndRollingResistanceOnly) {
  const SimVehicle& v = big_suv();
  ManeuverSpec m = open_loop_constant(0.0, 0.0, 8.0);
  m.longitudinal = {LongitudinalMode::kCoast, 0.5, 0.0};
  const Trace t = run_simulation(v, m, {0.85, 0.85}, options_at(25.0)).trace;
  const VehicleModel model(v);
  const auto& vx = t.vx_mps;
  const auto& vy = t.vy_mps;
  const double h = 0.01;
  for (std::size_t i = 200; i + 1 < vx.size(); i += 100) {
    const double dv = (vx[i + 1] - vx[i - 1]) / (2 * h);
    const double expected = -model.resistance_force_n(vx[i]) / model.equivalent_mass_kg();
    EXPECT_NEAR(dv, expected, 0.005 * std::abs(expected)) << "t = " << i * h;
    EXPECT_EQ(vy[i], 0.0);
  }
  EXPECT_LT(vx.back(), 0.9 * 25.0);  // it did slow down (from the entry speed 25 m/s = 90 km/h)
}

// Test 6: braking straight on split µ (low on the left) yaws the vehicle to the high-µ side (right,
// negative yaw); on uniform µ the same braking keeps it straight.
TEST(SplitMuBraking, YawsTowardsTheHighFrictionSide) {
  const SimVehicle& v = big_suv();
  ManeuverSpec m = open_loop_constant(0.0, 0.0, 3.0);
  m.longitudinal = {LongitudinalMode::kBrake, 1.0, 5000.0};
  const Trace split = run_simulation(v, m, {0.35, 0.85}, options_at(22.0)).trace;
  const Trace uniform = run_simulation(v, m, {0.85, 0.85}, options_at(22.0)).trace;
  const double split_yaw_deg = units::rad_to_deg(at(split, split.yaw_rad, 2.0));
  const double split_yaw_rate_deg_s = units::rad_to_deg(at(split, split.yaw_rate_rad_s, 2.0));
  EXPECT_LT(split_yaw_deg, -1.0);
  EXPECT_LT(split_yaw_rate_deg_s, -1.0);
  EXPECT_LT(at(split, split.y_m, 2.0), 0.0);
  EXPECT_NEAR(units::rad_to_deg(at(uniform, uniform.yaw_rad, 2.0)), 0.0, 1e-9);
  EXPECT_LT(units::mps2_to_g(at(uniform, uniform.ax_mps2, 2.0)), -0.3);  // it brakes
  std::printf("split-mu braking (5000 N m from 1 s): yaw %.2f deg and yaw rate %.2f deg/s at 2 s\n",
              split_yaw_deg, split_yaw_rate_deg_s);
}

// The stiff wheel-spin dynamics (locked low-µ wheels included) are integrated without numerical
// oscillation: halving the RK4 step changes nothing that matters.
TEST(SplitMuBraking, IntegrationIsConvergedAtTheDefaultStep) {
  const SimVehicle& v = big_suv();
  ManeuverSpec m = open_loop_constant(0.0, 0.0, 2.0);
  m.longitudinal = {LongitudinalMode::kBrake, 1.0, 5000.0};
  SimOptions fine = options_at(22.0);
  fine.integration_step_s = 0.0005;
  const Trace coarse_run = run_simulation(v, m, {0.35, 0.85}, options_at(22.0)).trace;
  const Trace fine_run = run_simulation(v, m, {0.35, 0.85}, fine).trace;
  // The floor 1e-6 in the unit of the written table (deg, km/h, rpm, g).
  const auto expect_converged = [](const std::vector<double>& c, const std::vector<double>& f, double floor,
                                   const char* name) {
    ASSERT_EQ(c.size(), f.size());
    double scale = 0, worst = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      scale = std::max(scale, std::abs(f[i]));
      worst = std::max(worst, std::abs(c[i] - f[i]));
    }
    EXPECT_LT(worst, 0.01 * scale + floor) << name;
  };
  expect_converged(coarse_run.yaw_rad, fine_run.yaw_rad, units::deg_to_rad(1e-6), "yaw");
  expect_converged(coarse_run.vx_mps, fine_run.vx_mps, units::kmh_to_mps(1e-6), "vx");
  for (std::size_t w = 0; w < 4; ++w)
    expect_converged(coarse_run.wheel_spin_rad_s[w], fine_run.wheel_spin_rad_s[w], units::rpm_to_rad_s(1e-6),
                     "wheel spin");
  expect_converged(coarse_run.ax_mps2, fine_run.ax_mps2, units::g_to_mps2(1e-6), "ax");
  // The locked front-left wheel stays (nearly) stopped instead of chattering.
  const auto& spin = coarse_run.wheel_spin_rad_s[kFrontLeft];
  for (std::size_t i = 130; i < 200; ++i)
    EXPECT_LT(std::abs(units::rad_s_to_rpm(spin[i])), 20.0) << "t = " << i * 0.01;
}

// Test 7: the wheel-derived speed ω rw departs from vx under traction and braking (longitudinal slip).
TEST(WheelSpeed, DepartsFromVxUnderTractionAndBraking) {
  const SimVehicle& v = big_suv();
  const double rw = v.nominal.wheel_radius_m;
  const auto wheel_speed_ratio = [&](const Trace& t, Wheel wheel, double time_s) {
    return at(t, t.wheel_spin_rad_s[wheel], time_s) * rw / at(t, t.vx_mps, time_s);
  };
  ManeuverSpec drive = open_loop_constant(0.0, 0.0, 3.0);
  drive.longitudinal = {LongitudinalMode::kDrive, 1.0, 1500.0};
  const Trace d = run_simulation(v, drive, {0.85, 0.85}, options_at(16.0)).trace;
  // Rear drive: the driven wheels spin faster than the ground speed, the front ones roll (nearly) freely.
  EXPECT_GT(wheel_speed_ratio(d, kRearLeft, 2.5), 1.01);
  EXPECT_LT(wheel_speed_ratio(d, kRearLeft, 2.5), 1.05);  // below the slip peak: traction, not wheelspin
  EXPECT_NEAR(wheel_speed_ratio(d, kFrontLeft, 2.5), 1.0, 0.002);
  EXPECT_GT(units::mps2_to_g(at(d, d.ax_mps2, 2.5)), 0.1);

  ManeuverSpec brake = open_loop_constant(0.0, 0.0, 3.0);
  brake.longitudinal = {LongitudinalMode::kBrake, 1.0, 3500.0};
  const Trace b = run_simulation(v, brake, {0.85, 0.85}, options_at(22.0)).trace;
  for (const Wheel wheel : {kFrontLeft, kFrontRight, kRearLeft, kRearRight}) {
    EXPECT_LT(wheel_speed_ratio(b, wheel, 2.5), 0.995) << wheel;
    EXPECT_GT(wheel_speed_ratio(b, wheel, 2.5), 0.9) << wheel;
  }
  // Steady braking pitches the nose down to the fixed point of the pitch equation,
  // θ = −ms hp ax / (Kθ − ms g hp), and the accelerometer then reads ax cos θ − g sin θ (ISO 8855).
  const double hp = v.sprung_cg_height_m() - v.pitch_centre_height_m;
  const double ax = at(b, b.ax_mps2, 2.5);
  const double pitch_expected =
      -v.sprung_mass_kg * hp * ax / (v.pitch_stiffness_nm_per_rad - v.sprung_mass_kg * kG * hp);
  const double pitch = at(b, b.pitch_rad, 2.5);
  EXPECT_GT(pitch, 0.0);
  EXPECT_NEAR(pitch, pitch_expected, 0.02 * pitch_expected);
  EXPECT_NEAR(at(b, b.ax_sm_mps2, 2.5), ax * std::cos(pitch) - kG * std::sin(pitch), 1e-4);
  // Before the torque is applied the wheel speed is the ground speed (to rolling-resistance slip).
  EXPECT_NEAR(wheel_speed_ratio(b, kFrontLeft, 0.5), 1.0, 0.002);
}

}  // namespace
}  // namespace sideslip::sim
