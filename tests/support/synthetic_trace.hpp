#pragma once
// A Trace written as functions of time, for the tests of the code that cuts and resamples traces: the
// required signals of each sample from one function, on a uniform grid.
#include <cstddef>
#include <functional>
#include <string>

#include "sideslip/signals.hpp"

namespace sideslip::testing {

// The required signals of one sample, in the Trace's order.
struct RequiredSignals {
  double vx_mps, vy_mps, beta_rad, yaw_rate_rad_s, ax_mps2, ay_mps2, steer_rad;
};

// `n` samples at `step_s` from `start_s` (t_i = start_s + i step_s), the required signals at(t_i).
inline Trace synthetic_trace(std::string source, double start_s, double step_s, std::size_t n,
                             const std::function<RequiredSignals(double)>& at) {
  Trace t;
  t.source = std::move(source);
  for (std::size_t i = 0; i < n; ++i) {
    const double time = start_s + static_cast<double>(i) * step_s;
    const RequiredSignals s = at(time);
    t.time_s.push_back(time);
    t.vx_mps.push_back(s.vx_mps);
    t.vy_mps.push_back(s.vy_mps);
    t.beta_rad.push_back(s.beta_rad);
    t.yaw_rate_rad_s.push_back(s.yaw_rate_rad_s);
    t.ax_mps2.push_back(s.ax_mps2);
    t.ay_mps2.push_back(s.ay_mps2);
    t.steer_rad.push_back(s.steer_rad);
  }
  return t;
}

}  // namespace sideslip::testing
