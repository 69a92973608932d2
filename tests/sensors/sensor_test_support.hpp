#pragma once
// Shared fixture of the sensor tests.
#include <cmath>
#include <cstddef>

#include "sideslip/signals.hpp"

namespace sideslip {

inline constexpr double kSmoothTruthPeriod_s = 0.04;

// A smooth truth at T with every signal distinct, so that a wrong channel shows.
inline Trace smooth_truth(std::size_t n, bool sprung_mass = false) {
  Trace t;
  t.source = "truth";
  for (std::size_t k = 0; k < n; ++k) {
    const double time = kSmoothTruthPeriod_s * static_cast<double>(k);
    t.time_s.push_back(time);
    t.vx_mps.push_back(20.0 + 0.5 * std::sin(0.3 * time));
    t.vy_mps.push_back(0.1);
    t.beta_rad.push_back(0.005);
    t.yaw_rate_rad_s.push_back(0.3 * std::sin(time));
    t.ax_mps2.push_back(0.4 * std::cos(0.7 * time));
    t.ay_mps2.push_back(3.0 * std::sin(time));
    t.steer_rad.push_back(0.02 * std::sin(1.3 * time));
    if (sprung_mass) {
      t.ax_sm_mps2.push_back(t.ax_mps2.back() - 0.1);
      t.ay_sm_mps2.push_back(1.08 * t.ay_mps2.back());
    }
  }
  return t;
}

}  // namespace sideslip
