#pragma once
// The bound a replay of the simulator's own output with the same vehicle meets (tests/truth/replay_test.cpp,
// tests/sweep/replay_case_test.cpp): every signal's normalised rms ≤ 0.01, R² ≥ 0.999 and no lag. The
// replay integrates the same model with the same RK4 step; what differs is the input: the steering is the
// logged road-wheel angle at the 10 ms output step, linearly interpolated (a second-order error,
// h²/8 |δ̈| ≈ 1e-6 rad on these drives, and Steer_L1's 4 decimals of a degree), and the speed is the
// log's, tracked by the replay's speed loop rather than held by the original's, which is where most of the
// difference comes from (vx within ≈ 0.04 km/h of the original on the DLC, so r ∝ vx δ differs by
// ≈ 0.1 %). Measured: nrms 0.001-0.002 on the DLC, 0.003-0.007 on the slalom.
#include <gtest/gtest.h>

#include "sideslip/eval/replay_validation.hpp"

namespace sideslip::testing {

inline void expect_within_integration_error(const ReplayComparison& c) {
  ASSERT_EQ(c.signals.size(), replay_signals().size());
  for (std::size_t i = 0; i < c.signals.size(); ++i) {
    SCOPED_TRACE(replay_signals()[i].name);
    EXPECT_LE(c.signals[i].normalised_rms, 0.01);
    EXPECT_GE(c.signals[i].r_squared, 0.999);
    EXPECT_EQ(c.signals[i].lag_s, 0.0);
  }
}

}  // namespace sideslip::testing
