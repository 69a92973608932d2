// A rear axle on other tires (sim_vehicle.hpp, RearTire): each axle's curve c1 sin(2 atan(Fz/c2)) passes
// through its own static point, the rear wheels get the rear's lateral shape, the front and the rest stay;
// a file without it keeps one tire on four wheels.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/sim/vehicle_model.hpp"
#include "sim_test_support.hpp"
#include "support/source_dir.hpp"

namespace sideslip::sim {
namespace {

VehicleFile ferrari_file() {
  VehicleFile file;
  ::sideslip::testing::in_source_dir([&] { file = load_vehicle_file("configs/vehicles/ferrari_250lm.json"); });
  return file;
}

TEST(RearTire, EachAxlePassesThroughItsOwnStaticPoint) {
  const VehicleFile file = ferrari_file();
  const SimVehicle v = sim_vehicle_from_file(file, "ferrari");
  ASSERT_TRUE(v.rear_tire.separate);
  const VehicleModel model(v);
  const double fitted_front = file.simulation["tire"]["axle_cornering_stiffness_front_n_per_rad"];
  const double fitted_rear = file.simulation["tire"]["axle_cornering_stiffness_rear_n_per_rad"];
  EXPECT_NEAR(2.0 * model.tire_of(kFrontLeft).cornering_stiffness_n_per_rad(v.static_load_front_n()),
              fitted_front, 1e-9 * fitted_front);
  EXPECT_NEAR(2.0 * model.tire_of(kRearRight).cornering_stiffness_n_per_rad(v.static_load_rear_n()),
              fitted_rear, 1e-9 * fitted_rear);
  // Both curves peak at the same load c2 (the derivative of sin(2 atan q) vanishes at q = 1).
  const double c2 = v.tire.cornering_stiffness_c2_n, h = 1.0;
  for (const std::size_t w : {kFrontLeft, kRearLeft}) {
    const Tire& t = model.tire_of(w);
    EXPECT_GT(t.cornering_stiffness_n_per_rad(c2), t.cornering_stiffness_n_per_rad(c2 - 50 * h));
    EXPECT_GT(t.cornering_stiffness_n_per_rad(c2), t.cornering_stiffness_n_per_rad(c2 + 50 * h));
  }
  EXPECT_EQ(model.tire_of(kRearLeft).params().curvature_lateral, v.rear_tire.curvature_lateral);
  EXPECT_EQ(model.tire_of(kFrontRight).params().curvature_lateral, v.tire.curvature_lateral);
  EXPECT_EQ(model.tire_of(kRearLeft).params().slip_stiffness_per_load, v.tire.slip_stiffness_per_load);
}

TEST(RearTire, WithoutItOneTireRunsOnAllFourWheels) {
  const SimVehicle& v = testing::big_suv();
  EXPECT_FALSE(v.rear_tire.separate);
  const VehicleModel model(v);
  for (double load : {2000.0, 5000.0, 9000.0}) {
    EXPECT_EQ(model.tire_of(kRearLeft).cornering_stiffness_n_per_rad(load),
              model.tire_of(kFrontLeft).cornering_stiffness_n_per_rad(load));
    EXPECT_EQ(model.tire_of(kRearLeft).forces(0.05, 0.01, load, 0.85).lateral_n,
              model.tire_of(kFrontLeft).forces(0.05, 0.01, load, 0.85).lateral_n);
  }
}

TEST(RearTire, ARearKeyWithoutThePeakLoadIsRefusedByName) {
  VehicleFile file = ferrari_file();
  file.simulation["tire"].erase("cornering_stiffness_peak_load_n");
  try {
    sim_vehicle_from_file(file, "f.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs cornering_stiffness_peak_load_n"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sideslip::sim
