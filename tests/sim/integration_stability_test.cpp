// The RK4 step check (integration_stability.hpp): the stability function's known boundaries, the modes
// against the model's own Jacobian, and the check's verdict against what the integration then does.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sideslip/error.hpp"
#include "sideslip/sim/integration_stability.hpp"
#include "sideslip/sim/vehicle_model.hpp"
#include "sim_test_support.hpp"

namespace sideslip::sim {
namespace {

using testing::big_suv;
using testing::open_loop_constant;
using testing::options_at;

// R(z) agrees with e^z to fourth order; the stability interval on the real axis ends at the root of
// R(x) = 1 near −2.785; on the imaginary axis |R(iy)| = 1 exactly at y = 2√2 (the real part is
// 1 − y²/2 + y⁴/24 = −1/3, the imaginary y − y³/6 = −y/3, so |R|² = 1/9 + 8/9).
TEST(IntegrationStability, Rk4StabilityFunctionHasItsKnownBoundaries) {
  const std::complex<double> z(0.01, 0.02);
  EXPECT_LT(std::abs(rk4_stability_function(z) - std::exp(z)), std::pow(std::abs(z), 5) / 120.0 * 1.01);
  EXPECT_NEAR(std::abs(rk4_stability_function({0.0, 2.0 * std::sqrt(2.0)})), 1.0, 1e-14);
  EXPECT_LT(std::abs(rk4_stability_function({-2.78, 0.0})), 1.0);
  EXPECT_GT(std::abs(rk4_stability_function({-2.79, 0.0})), 1.0);
  // The longest stable step of a real mode λ is 2.7853/|λ| (to the bisection's 0.1 %).
  EXPECT_NEAR(longest_stable_step_s({-1000.0, 0.0}, 1.0), 2.7853e-3, 2.8e-6);
  EXPECT_EQ(longest_stable_step_s({-1000.0, 0.0}, 1e-3), 1e-3);  // stable at the bound: the bound
}

// The suggested step: the largest 1, 2, 2.5 or 5 × 10^k below the stable limit that divides the output
// and driver steps into whole steps, none below the 10 µs floor.
TEST(IntegrationStability, SuggestedStepIsARoundDivisorBelowTheLimit) {
  EXPECT_EQ(suggested_step_s(5.43e-5, {0.01}), 5e-5);
  EXPECT_EQ(suggested_step_s(3.15e-4, {0.01, 0.01}), 2.5e-4);
  EXPECT_EQ(suggested_step_s(1e-3, {0.01}), 1e-3);
  EXPECT_EQ(suggested_step_s(6e-4, {0.0012}), 2e-4);  // 5e-4 and 2.5e-4 do not divide 1.2 ms
  EXPECT_EQ(suggested_step_s(5e-6, {0.01}), 0.0);     // below kMinIntegrationStep_s
}

// The wheel-spin and roll eigenvalues are the model's own: a perturbation of one wheel's spin and of the
// roll rate in straight running changes their derivatives by λ times the perturbation.
TEST(IntegrationStability, ModesAreTheModelsJacobianInStraightRunning) {
  const SimVehicle v = big_suv();
  const VehicleModel model(v);
  const double speed = 20.0;
  const VehicleState x0 = model.straight_running_state(speed);
  VehicleInputs u;
  u.road_mu.fill(0.85);
  VehicleOutputs o0, o1;
  model.evaluate(x0, u, o0);
  const std::vector<LinearMode> modes = straight_running_modes(model, speed, 0.85);
  ASSERT_EQ(modes.front().name, "wheel spin");

  // The check takes the more loaded axle's wheel.
  const std::size_t wheel = v.static_load_front_n() >= v.static_load_rear_n() ? kSpinFrontLeft : kSpinRearLeft;
  VehicleState x1 = x0;
  const double dw = 1e-4;
  x1[wheel] += dw;
  model.evaluate(x1, u, o1);
  const double spin_jacobian = (o1.derivative[wheel] - o0.derivative[wheel]) / dw;
  EXPECT_NEAR(modes.front().eigenvalue.real(), spin_jacobian, 1e-3 * std::abs(spin_jacobian));

  // Roll: the characteristic roots of [[0, 1], [∂φ̈/∂φ, ∂φ̈/∂φ̇]] from differences of the model.
  VehicleState xr = x0;
  xr[kRollRate] += 1e-6;
  model.evaluate(xr, u, o1);
  const double damping = -(o1.derivative[kRollRate] - o0.derivative[kRollRate]) / 1e-6;
  xr = x0;
  xr[kRoll] += 1e-6;
  model.evaluate(xr, u, o1);
  const double stiffness = -(o1.derivative[kRollRate] - o0.derivative[kRollRate]) / 1e-6;
  for (const LinearMode& m : modes) {
    if (m.name != "roll") continue;
    const std::complex<double> l = m.eigenvalue;
    // λ² + c λ + k = 0 with the model's c and k (the roll spring also shifts the wheel loads, whose
    // forces in straight running are near zero: a 1 % tolerance covers that coupling).
    EXPECT_LT(std::abs(l * l + damping * l + stiffness), 0.01 * (std::abs(l * l) + std::abs(stiffness)));
  }
}

TEST(IntegrationStability, TheShippedVehicleIsStableAtTheDefaultStep) {
  for (const double speed : {3.0, 20.0, 50.0}) {
    EXPECT_EQ(integration_stability_problem(VehicleModel(big_suv()), speed, 1.0, 1e-3, {0.01}), "") << speed << " m/s";
  }
}

// A wheel of 0.01 kg·m² (in its range) at 80 km/h: the check says the wheel-spin mode needs about 54 µs
// and suggests 50 µs; at 50 µs the run completes, at 1 ms it would have blown up (and, finite, ended as a "spin-out").
TEST(IntegrationStability, ALightWheelNeedsTheStepTheCheckNames) {
  SimVehicle light = big_suv();
  light.wheel_spin_inertia_kgm2 = 0.01;
  const ManeuverSpec turn = open_loop_constant(0.5, 0.1, 2.0);
  SimOptions o = options_at(22.0);
  try {
    run_simulation(light, turn, SurfaceSpec{}, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("integration step: 0.001 s is too long for the wheel spin mode"), std::string::npos)
        << what;
    EXPECT_NE(what.find("simulation.wheel_spin_inertia_kgm2"), std::string::npos) << what;
    EXPECT_NE(what.find("only up to 5.37e-05 s: use 5e-05 s (--integration-step-s"), std::string::npos) << what;
  }
  const VehicleModel light_model(light);
  const std::complex<double> spin = straight_running_modes(light_model, 22.0, 0.85).front().eigenvalue;
  const double needed = longest_stable_step_s(spin, 1e-3);
  EXPECT_GT(needed, 5e-5);
  EXPECT_LT(needed, 6e-5);
  o.integration_step_s = 5e-5;
  EXPECT_EQ(integration_stability_problem(light_model, 22.0, 0.85, o.integration_step_s, {0.01}), "");
  const SimSummary s = run_simulation(light, turn, SurfaceSpec{}, o).summary;
  EXPECT_TRUE(s.completed);
  EXPECT_FALSE(s.spun_out);
}

// A roll damper of 10⁷ N·m·s/rad: the same, for the roll mode.
TEST(IntegrationStability, AStiffRollDamperIsNamed) {
  SimVehicle damped = big_suv();
  damped.roll_damping_front_nms_per_rad = 1e7;
  const std::string why = integration_stability_problem(VehicleModel(damped), 22.0, 0.85, 1e-3, {0.01});
  EXPECT_NE(why.find("the roll mode"), std::string::npos) << why;
  EXPECT_NE(why.find("roll_damping_*"), std::string::npos) << why;
}

}  // namespace
}  // namespace sideslip::sim
