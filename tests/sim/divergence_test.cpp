// A state that becomes non-finite ends the run as diverged (and spun out, so no caller scores it), so
// that a breakdown of the model is not reported as a spin-out. The vehicle here bypasses the file's
// ranges: a tire curvature E = 1 gives D sin(C atan(atan(B x))), which for C = 1.3 never reaches its
// peak, so the peak slip (hence every tire force) is NaN from the first step.
#include <gtest/gtest.h>

#include <string>

#include "sideslip/error.hpp"

#include "sim_test_support.hpp"

namespace sideslip::sim {
namespace {

using testing::big_suv;
using testing::open_loop_constant;
using testing::options_at;

TEST(Divergence, ANonFiniteStateIsReportedAsDiverged) {
  SimVehicle broken = big_suv();
  broken.tire.curvature_lateral = 1.0;
  const ManeuverSpec turn = open_loop_constant(0.5, 0.1, 2.0);
  const SimSummary s = run_simulation(broken, turn, SurfaceSpec{}, options_at(20.0)).summary;
  EXPECT_TRUE(s.diverged);
  EXPECT_TRUE(s.spun_out);
  EXPECT_FALSE(s.completed);
  EXPECT_LT(s.simulated_s, 2.0);
}

TEST(Divergence, TheShippedVehicleNeverDiverges) {
  const ManeuverSpec turn = open_loop_constant(0.5, 0.1, 2.0);
  const SimSummary s = run_simulation(big_suv(), turn, SurfaceSpec{}, options_at(20.0)).summary;
  EXPECT_FALSE(s.diverged);
  EXPECT_FALSE(s.spun_out);
}

// A step too long for the vehicle's fastest mode is refused before the run (integration_stability.hpp)
// instead of blowing up, finite, into a "spin-out": a 1 ns load-transfer lag at a 1 ms step.
TEST(Divergence, AStepTooLongForTheVehicleIsRefusedBeforeTheRun) {
  SimVehicle stiff = big_suv();
  stiff.load_transfer_lag_s = 1e-9;
  const ManeuverSpec turn = open_loop_constant(0.5, 0.1, 2.0);
  try {
    run_simulation(stiff, turn, SurfaceSpec{}, options_at(20.0));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("load transfer mode"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("simulation.suspension.load_transfer_lag_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace sideslip::sim
