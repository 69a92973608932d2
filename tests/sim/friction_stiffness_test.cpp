// The friction dependence of the slip stiffnesses (tire.hpp): Kα(µ) = Kα,ref (µ/µ_ref)^p. Checked from
// the equations: the slope at zero slip, the unchanged peak µ Fz, exact similarity at p = 1, no change
// at µ = µ_ref, and the steady circle against the linear bicycle model with the scaled stiffnesses.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/sim/tire.hpp"
#include "sideslip/sim/vehicle_model.hpp"
#include "sideslip/units.hpp"
#include "sim_test_support.hpp"

namespace sideslip::sim {
namespace {

using testing::big_suv;
using testing::open_loop_constant;
using testing::options_at;

Tire tire_with_exponent(double p) {
  TireParams params = big_suv().tire;
  params.stiffness_friction_exponent = p;
  return Tire(params);
}

TEST(FrictionStiffness, SlopeAtZeroSlipIsTheReferenceStiffnessTimesTheFrictionRatioToThePowerP) {
  const double mu_ref = big_suv().tire.reference_friction;
  EXPECT_EQ(mu_ref, 0.85);  // the µ at which Cf, Cr of big_suv.json hold
  const double load_front = big_suv().static_load_front_n();
  for (double p : {0.0, 0.5, 1.0}) {
    const Tire tire = tire_with_exponent(p);
    for (double mu : {0.2, 0.35, 0.6, 0.85, 1.1}) {
      const double factor = std::pow(mu / mu_ref, p);
      for (double load : {2500.0, load_front, 7000.0}) {
        const double k_ref = tire.cornering_stiffness_n_per_rad(load);
        const double alpha = 1e-7, kappa = 1e-8;
        // Slopes measured on the force curves themselves, not on the stiffness accessor.
        const double slope_lateral = -tire.forces(alpha, 0.0, load, mu).lateral_n / alpha;
        const double slope_longitudinal = tire.forces(0.0, kappa, load, mu).longitudinal_n / kappa;
        EXPECT_NEAR(slope_lateral, k_ref * factor, 1e-6 * k_ref) << "p " << p << " mu " << mu;
        EXPECT_NEAR(slope_longitudinal, tire.slip_stiffness_n(load) * factor,
                    1e-6 * tire.slip_stiffness_n(load))
            << "p " << p << " mu " << mu;
      }
      // The nominal axle stiffness Cf of the vehicle file, scaled: 2 Kα(Fz,f, µ) = Cf (µ/µ_ref)^p.
      EXPECT_NEAR(2.0 * tire.cornering_stiffness_n_per_rad(load_front, mu),
                  big_suv().nominal.cornering_stiffness_front_n_per_rad * factor, 1e-6 * 131600.0);
    }
  }
}

TEST(FrictionStiffness, PeakForceIsStillMuTimesLoad) {
  for (double p : {0.0, 1.0}) {
    const Tire tire = tire_with_exponent(p);
    for (double mu : {0.35, 0.85}) {
      const double load = 4500.0;
      double peak = 0.0, peak_alpha = 0.0;
      for (int i = 1; i <= 20000; ++i) {
        const double alpha = 0.5 * i / 20000.0;  // up to 28.6°
        const double f = std::abs(tire.forces(alpha, 0.0, load, mu).lateral_n);
        if (f > peak) peak = f, peak_alpha = alpha;
      }
      EXPECT_NEAR(peak, tire.peak_force_n(load, mu), 1e-6 * tire.peak_force_n(load, mu));
      EXPECT_NEAR(peak_alpha, tire.peak_slip_angle_rad(load, mu), 5e-5);
      // D = µ Fz (1 + pD dfz): the peak does not depend on p.
      const double dfz = (load - big_suv().tire.nominal_load_n) / big_suv().tire.nominal_load_n;
      EXPECT_NEAR(peak, mu * load * (1.0 + big_suv().tire.friction_load_sensitivity * dfz), 1e-3);
    }
  }
}

// p = 1 is exact similarity: F(α, κ; µ) / µ is one curve for every µ, so the peak slip angle no longer
// moves with µ (for p = 0 it scales with µ).
TEST(FrictionStiffness, FullScalingIsExactSimilarity) {
  const Tire full = tire_with_exponent(1.0), none = tire_with_exponent(0.0);
  const double load = 5000.0;
  EXPECT_NEAR(full.peak_slip_angle_rad(load, 0.35), full.peak_slip_angle_rad(load, 0.85), 1e-12);
  EXPECT_NEAR(none.peak_slip_angle_rad(load, 0.35) / none.peak_slip_angle_rad(load, 0.85), 0.35 / 0.85,
              1e-12);
  for (double alpha : {-0.3, -0.05, 0.01, 0.08, 0.2}) {
    for (double kappa : {-0.2, 0.0, 0.03}) {
      const TireForces low = full.forces(alpha, kappa, load, 0.35),
                       high = full.forces(alpha, kappa, load, 0.85);
      EXPECT_NEAR(low.lateral_n / 0.35, high.lateral_n / 0.85, 1e-9 * load) << alpha << " " << kappa;
      EXPECT_NEAR(low.longitudinal_n / 0.35, high.longitudinal_n / 0.85, 1e-9 * load)
          << alpha << " " << kappa;
    }
  }
}

TEST(FrictionStiffness, NothingChangesAtTheReferenceFriction) {
  const Tire full = tire_with_exponent(1.0), half = tire_with_exponent(0.5), none = tire_with_exponent(0.0);
  for (double alpha : {-0.4, -0.02, 0.0, 0.03, 0.15}) {
    for (double kappa : {-1.0, -0.05, 0.0, 0.1}) {
      for (double load : {1000.0, 5266.0, 8000.0}) {
        const TireForces f0 = none.forces(alpha, kappa, load, 0.85);
        for (const Tire* t : {&full, &half}) {
          const TireForces f = t->forces(alpha, kappa, load, 0.85);
          EXPECT_EQ(f.lateral_n, f0.lateral_n);
          EXPECT_EQ(f.longitudinal_n, f0.longitudinal_n);
        }
      }
    }
  }
  // The whole vehicle: a DLC on µ_ref with p = 1 is the same run, number for number.
  SimOptions with = options_at(units::kmh_to_mps(80.0)), without = with;
  with.stiffness_friction_exponent = 1.0;
  const ManeuverSpec dlc = testing::shipped_maneuver("dlc");
  EXPECT_TRUE(testing::same_samples(run_simulation(big_suv(), dlc, {0.85, 0.85}, with),
                                     run_simulation(big_suv(), dlc, {0.85, 0.85}, without)));
  // ... and on low µ it is not (the option acts).
  EXPECT_FALSE(testing::same_samples(run_simulation(big_suv(), dlc, {0.35, 0.35}, with),
                                      run_simulation(big_suv(), dlc, {0.35, 0.35}, without)));
}

// The steady circle at small lateral acceleration on µ = 0.5 with p = 1 agrees with the linear bicycle
// model built from the scaled axle stiffnesses Cf (µ/µ_ref), Cr (µ/µ_ref) (Gillespie 1992, eq 6.13, 6.17),
// and not with the unscaled ones.
TEST(FrictionStiffness, SteadyCircleMatchesTheBicycleModelWithScaledStiffnesses) {
  const SimVehicle& v = big_suv();
  const double mu = 0.5, speed = 20.0, sw = units::deg_to_rad(6.0);
  SimOptions o = options_at(speed);
  o.stiffness_friction_exponent = 1.0;
  const SimulationResult run = run_simulation(v, open_loop_constant(sw, 0.5, 12.0), {mu, mu}, o);
  ASSERT_TRUE(run.summary.completed);
  const Trace& t = run.trace;
  const double m = v.nominal.mass_kg, a = v.nominal.cg_to_front_axle_m, b = v.nominal.cg_to_rear_axle_m;
  const double wheelbase = a + b, delta = sw / v.nominal.steering_ratio;
  const double vx = t.vx_mps.back();
  const auto bicycle = [&](double scale, double& r, double& beta) {
    const double cf = v.nominal.cornering_stiffness_front_n_per_rad * scale,
                 cr = v.nominal.cornering_stiffness_rear_n_per_rad * scale;
    const double understeer = m / wheelbase * (b / cf - a / cr);
    r = vx * delta / (wheelbase + understeer * vx * vx);
    beta = r * (b / vx - m * a * vx / (wheelbase * cr));
  };
  double r_scaled, beta_scaled, r_unscaled, beta_unscaled;
  bicycle(mu / v.tire.reference_friction, r_scaled, beta_scaled);
  bicycle(1.0, r_unscaled, beta_unscaled);
  const double r_sim = t.yaw_rate_rad_s.back(), beta_sim = t.beta_rad.back();
  // The share of µ g of the µ_ref steady-circle test.
  EXPECT_LT(std::abs(units::mps2_to_g(t.ay_mps2.back())), 0.2 * mu / 0.85);
  EXPECT_NEAR(r_sim, r_scaled, 0.05 * std::abs(r_scaled));
  EXPECT_NEAR(beta_sim, beta_scaled, 0.05 * std::abs(beta_scaled));
  // The two models differ by far more than the tolerance, so the check tells them apart.
  EXPECT_GT(std::abs(beta_unscaled - beta_scaled), 0.3 * std::abs(beta_scaled));
  std::printf(
      "steady circle mu %.2f p 1: r sim %.5f / scaled %.5f / unscaled %.5f rad/s; beta sim %.5f / "
      "scaled %.5f / unscaled %.5f rad\n",
      mu, r_sim, r_scaled, r_unscaled, beta_sim, beta_scaled, beta_unscaled);
}

// Per wheel: on split µ each tire's slope is its own Kα(Fz, µ_wheel), in the full vehicle model.
TEST(FrictionStiffness, EachWheelScalesWithItsOwnRoadFriction) {
  SimVehicle v = big_suv();
  v.tire.stiffness_friction_exponent = 1.0;
  const VehicleModel model(v);
  VehicleState x = model.straight_running_state(20.0);
  x[kVy] = 0.02;  // α ≈ 1e-3 rad on every wheel: the linear range
  VehicleInputs u;
  u.road_mu = {0.35, 0.85, 0.35, 0.85};  // low µ on the left
  VehicleOutputs out;
  model.evaluate(x, u, out);
  for (std::size_t w = 0; w < 4; ++w) {
    const double slope = -out.force_y_n[w] / out.slip_angle_rad[w];
    const double expected = model.tire().cornering_stiffness_n_per_rad(out.load_n[w]) * u.road_mu[w] / 0.85;
    EXPECT_NEAR(slope, expected, 2e-3 * expected) << "wheel " << w;
  }
  EXPECT_NEAR(out.force_y_n[kFrontLeft] / out.force_y_n[kFrontRight], 0.35 / 0.85, 0.01);
}

TEST(FrictionStiffness, ExponentOutsideZeroToOneIsAnInputError) {
  SimOptions o = options_at(20.0);
  o.stiffness_friction_exponent = 1.5;
  EXPECT_THROW(run_simulation(big_suv(), open_loop_constant(0.1, 0.5, 1.0), {}, o), InputError);
  o.stiffness_friction_exponent = -0.1;
  EXPECT_THROW(run_simulation(big_suv(), open_loop_constant(0.1, 0.5, 1.0), {}, o), InputError);
}

TEST(FrictionStiffness, VehicleFileKeysAreReadAndChecked) {
  VehicleFile file = load_vehicle_file(testing::source_path("configs/vehicles/big_suv.json"));
  EXPECT_EQ(sim_vehicle_from_file(file, "v.json").tire.stiffness_friction_exponent, 0.0);
  file.simulation["tire"]["stiffness_friction_exponent"] = 0.7;
  file.simulation["tire"]["reference_friction"] = 0.9;
  const SimVehicle v = sim_vehicle_from_file(file, "v.json");
  EXPECT_EQ(v.tire.stiffness_friction_exponent, 0.7);
  EXPECT_EQ(v.tire.reference_friction, 0.9);
  file.simulation["tire"]["stiffness_friction_exponent"] = 1.5;
  try {
    sim_vehicle_from_file(file, "v.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.tire.stiffness_friction_exponent"), std::string::npos)
        << e.what();
  }
}

std::string read(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int run_simulate(const std::string& args) {
  const std::string command =
      fmt::format("cd '{}' && '{}' simulate {} >/dev/null 2>&1", SIDESLIP_SOURCE_DIR, SIDESLIP_EXE, args);
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(FrictionStiffness, CommandLineFlag) {
  const auto tmp = std::filesystem::temp_directory_path();
  const std::string plain = (tmp / "sideslip_sfe_plain.csv").string(),
                    zero = (tmp / "sideslip_sfe_zero.csv").string(),
                    one = (tmp / "sideslip_sfe_one.csv").string();
  const std::string base = "--maneuver sine_steer --mu low --speed-kmh 50";
  ASSERT_EQ(run_simulate(fmt::format("{} -o '{}'", base, plain)), 0);
  ASSERT_EQ(run_simulate(fmt::format("{} --stiffness-friction-exponent 0 -o '{}'", base, zero)), 0);
  ASSERT_EQ(run_simulate(fmt::format("{} --stiffness-friction-exponent 1 -o '{}'", base, one)), 0);
  EXPECT_EQ(read(plain), read(zero));
  EXPECT_NE(read(plain), read(one));
  EXPECT_EQ(run_simulate(fmt::format("{} --stiffness-friction-exponent 1.2 -o '{}'", base, one)), 2);
  EXPECT_EQ(run_simulate(fmt::format("{} --stiffness-friction-exponent x -o '{}'", base, one)), 2);
  for (const auto& f : {plain, zero, one}) std::filesystem::remove(f);
}

}  // namespace
}  // namespace sideslip::sim
