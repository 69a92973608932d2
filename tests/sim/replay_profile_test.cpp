// The replayed drive's inputs (sim/replay_profile.hpp): linear interpolation exact at the samples and on
// a straight line, held beyond the ends; the fed-forward acceleration is the slope of a ramp.
#include "sideslip/sim/replay_profile.hpp"

#include <gtest/gtest.h>

namespace sideslip::sim {
namespace {

ReplayProfile ramp() {
  ReplayProfile p;
  for (int i = 0; i <= 100; ++i) {
    p.time_s.push_back(0.01 * i);
    p.road_wheel_angle_rad.push_back(0.002 * i);
    p.speed_mps.push_back(20.0 + 0.03 * i);  // 3 m/s²
  }
  return p;
}

TEST(ReplayProfile, InterpolatesLinearlyAndHoldsTheEnds) {
  const ReplayProfile p = ramp();
  EXPECT_DOUBLE_EQ(p.road_wheel_angle_at(0.37), 0.074);
  EXPECT_DOUBLE_EQ(p.road_wheel_angle_at(0.375), 0.075);
  EXPECT_DOUBLE_EQ(p.speed_at(-1.0), 20.0);
  EXPECT_DOUBLE_EQ(p.speed_at(5.0), 23.0);
  EXPECT_DOUBLE_EQ(p.duration_s(), 1.0);
}

TEST(ReplayProfile, TheFedForwardAccelerationIsTheRampsSlope) {
  const ReplayProfile p = ramp();
  EXPECT_NEAR(p.acceleration_at(0.5), 3.0, 1e-9);
  // Half a span from the end the held end halves the central difference.
  EXPECT_NEAR(p.acceleration_at(1.0), 1.5, 1e-9);
}

}  // namespace
}  // namespace sideslip::sim
