// The F&W observer and the kinematic EKF share their gates through one base (kinematic_estimator.hpp):
// the fault hold, the low-speed step, the start state and the fallback's hold below its usable speed.
// Held here as behaviour both must show identically, from any state either has reached.
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <memory>
#include <type_traits>
#include <vector>

#include "estimator_test_support.hpp"
#include "sideslip/estimators/kinematic_ekf.hpp"
#include "sideslip/estimators/kinematic_observer.hpp"

namespace sideslip {
namespace {

static_assert(std::is_base_of_v<KinematicEstimator, KinematicObserver>);
static_assert(std::is_base_of_v<KinematicEstimator, KinematicEkf>);

Measurement cornering_sample(double time_s, double speed_mps) {
  Measurement m;
  m.time_s = time_s;
  m.speed_mps = speed_mps;
  m.yaw_rate_rad_s = 0.2;
  m.ax_mps2 = 0.1;
  m.ay_mps2 = 0.2 * speed_mps;
  m.steer_rad = 0.03;
  return m;
}

std::vector<std::unique_ptr<KinematicEstimator>> both(const EstimatorSettings& s) {
  std::vector<std::unique_ptr<KinematicEstimator>> out;
  out.push_back(std::make_unique<KinematicObserver>(test::big_suv(), s));
  out.push_back(std::make_unique<KinematicEkf>(test::big_suv(), s));
  return out;
}

TEST(KinematicEstimator, StartFaultAndLowSpeedGatesAreShared) {
  const EstimatorSettings settings;
  for (const auto& e : both(settings)) {
    Measurement first = cornering_sample(0.0, 20.0);
    first.speed_mps = NAN;
    e->reset(first);  // a non-finite first speed starts at vx = 0
    first.speed_mps = 20.0;
    e->reset(first);
    Estimate last{};
    for (int k = 0; k < 25; ++k) last = e->step(cornering_sample(0.04 * k, 20.0));
    // A fault repeats the last record, flagged fault only, without innovations.
    Measurement bad = cornering_sample(1.0, 20.0);
    bad.ay_mps2 = INFINITY;
    const Estimate held = e->step(bad);
    EXPECT_EQ(held.beta_rad, last.beta_rad) << e->id();
    EXPECT_EQ(held.vy_mps, last.vy_mps) << e->id();
    EXPECT_TRUE(held.gates.has(GateReason::kFault)) << e->id();
    EXPECT_FALSE(held.gates.fallback()) << e->id();
    // Below min_speed_mps: β = 0, v̂x = vx,m, v̂y held, flagged low_speed.
    const double slow = 0.5 * settings.min_speed_mps;
    const Estimate low = e->step(cornering_sample(1.04, slow));
    EXPECT_EQ(low.beta_rad, 0.0) << e->id();
    EXPECT_EQ(low.vx_mps, slow) << e->id();
    EXPECT_TRUE(low.gates.has(GateReason::kLowSpeed)) << e->id();
    EXPECT_EQ(e->record_layout().innovations, (std::array<bool, kInnovationKindCount>{true, false, false}));
  }
}

TEST(KinematicEstimator, BothHoldVyBelowTheFallbacksUsableSpeed) {
  // Low yaw at a speed above min_speed_mps but below the fallback's usable speed (4.9 m/s for the Big
  // SUV at T = 0.04 s): v̂y is held and the step is flagged low_speed besides the fallback, in both.
  EstimatorSettings settings;
  const LowYawFallback fallback(test::big_suv());
  const double speed = 0.5 * (settings.min_speed_mps + fallback.min_usable_speed_mps(settings.period_s));
  ASSERT_GT(speed, settings.min_speed_mps);
  for (const auto& e : both(settings)) {
    Measurement m = cornering_sample(0.0, speed);
    m.yaw_rate_rad_s = 0.0;  // |r| < r_th
    m.ay_mps2 = 0.3;
    e->reset(m);
    const Estimate first = e->step(m);
    EXPECT_TRUE(first.gates.fallback()) << e->id();
    EXPECT_TRUE(first.gates.has(GateReason::kLowSpeed)) << e->id();
    m.time_s = 0.04;
    const Estimate second = e->step(m);
    EXPECT_EQ(second.vy_mps, first.vy_mps) << e->id();  // held (the EKF's update is gated at low yaw)
  }
}

}  // namespace
}  // namespace sideslip
