#include "sideslip/sim/replay_profile.hpp"

#include <algorithm>
#include <iterator>

namespace sideslip::sim {
namespace {

// y(t) on the polyline through (time, values), held constant outside it.
double interpolate(const std::vector<double>& time, const std::vector<double>& values, double t) {
  if (t <= time.front()) return values.front();
  if (t >= time.back()) return values.back();
  const auto upper = std::upper_bound(time.begin(), time.end(), t);
  const auto i = static_cast<std::size_t>(std::distance(time.begin(), upper));  // time[i-1] <= t < time[i]
  const double w = (t - time[i - 1]) / (time[i] - time[i - 1]);
  return values[i - 1] + w * (values[i] - values[i - 1]);
}

}  // namespace

double ReplayProfile::road_wheel_angle_at(double t_s) const {
  return interpolate(time_s, road_wheel_angle_rad, t_s);
}

double ReplayProfile::speed_at(double t_s) const { return interpolate(time_s, speed_mps, t_s); }

double ReplayProfile::acceleration_at(double t_s) const {
  const double h = kAccelerationHalfSpan_s;
  return (speed_at(t_s + h) - speed_at(t_s - h)) / (2.0 * h);
}

}  // namespace sideslip::sim
