#pragma once
// A measured drive for the simulator to replay open loop (`sideslip simulate --replay`, docs/validation.md):
// the log's road-wheel angle drives the front wheels, its speed is the speed controller's target, and the
// run starts from the log's first vx, vy, r. Samples in SI, the time from 0 (the log's first sample).
#include <vector>

namespace sideslip::sim {

struct ReplayProfile {
  std::vector<double> time_s;  // strictly increasing, from 0
  std::vector<double> road_wheel_angle_rad;
  std::vector<double> speed_mps;
  double initial_vy_mps = 0.0;
  double initial_yaw_rate_rad_s = 0.0;

  bool empty() const { return time_s.empty(); }
  double duration_s() const { return time_s.empty() ? 0.0 : time_s.back(); }
  // Linear interpolation between samples, held beyond the ends.
  double road_wheel_angle_at(double t_s) const;
  double speed_at(double t_s) const;
  // The target acceleration the speed controller feeds forward: the central difference of the
  // interpolated speed over ±acceleration_half_span_s (a 0.1 s span: the INS speed's sample noise is
  // not differentiated at the sample rate).
  double acceleration_at(double t_s) const;
  static constexpr double kAccelerationHalfSpan_s = 0.05;
};

}  // namespace sideslip::sim
