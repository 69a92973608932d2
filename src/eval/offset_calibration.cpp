#include "sideslip/eval/offset_calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "sideslip/error.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

constexpr double kSmoothingHalfWidth_s = 0.5;  // the criteria look at centred 1 s averages

struct Window {
  std::size_t first = 0, last = 0;  // inclusive
};

// Centred moving average of one field over ±h samples (truncated at the ends), by prefix sums.
template <typename Field>
std::vector<double> centred_mean(std::span<const Measurement> m, std::size_t h, Field field) {
  const std::size_t n = m.size();
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + field(m[k]);
  std::vector<double> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t lo = k >= h ? k - h : 0, hi = std::min(n - 1, k + h);
    out[k] = (prefix[hi + 1] - prefix[lo]) / static_cast<double>(hi - lo + 1);
  }
  return out;
}

Window auto_window(std::span<const Measurement> m, const CalibrationSettings& s, std::string_view source) {
  const std::size_t n = m.size();
  const double step_s = (m[n - 1].time_s - m[0].time_s) / static_cast<double>(n - 1);
  const auto h = static_cast<std::size_t>(std::max(1.0, std::round(kSmoothingHalfWidth_s / step_s)));
  const auto r = centred_mean(m, h, [](const Measurement& x) { return x.yaw_rate_rad_s; });
  const auto steer = centred_mean(m, h, [](const Measurement& x) { return x.steer_rad; });
  bool found = false;
  Window best{}, current{};
  bool in_run = false;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t lo = k >= h ? k - h : 0, hi = std::min(n - 1, k + h);
    const double speed_rate = (m[hi].speed_mps - m[lo].speed_mps) / (m[hi].time_s - m[lo].time_s);
    const bool quiet = std::abs(r[k]) <= s.max_yaw_rate_rad_s && std::abs(steer[k]) <= s.max_steer_rad &&
                       std::abs(speed_rate) <= s.max_speed_rate_mps2;
    if (quiet) {
      if (!in_run) current.first = k;
      current.last = k;
      in_run = true;
      const double duration = m[current.last].time_s - m[current.first].time_s;
      const double best_duration = found ? m[best.last].time_s - m[best.first].time_s : -1.0;
      if (duration >= s.min_duration_s && duration > best_duration) {
        best = current;
        found = true;
      }
    } else {
      in_run = false;
    }
  }
  if (!found) {
    throw InputError(fmt::format(
        "{}: calibration 'auto': no straight-driving or standstill window of {} s or more (criteria: 1 s "
        "means |r| <= {} deg/s, |steer| <= {} deg, |dv/dt| <= {} m/s2); give calibration.start_s/end_s "
        "with mode 'window'",
        source, s.min_duration_s, units::rad_to_deg(s.max_yaw_rate_rad_s), units::rad_to_deg(s.max_steer_rad),
        s.max_speed_rate_mps2));
  }
  return best;
}

Window time_window(std::span<const Measurement> m, const CalibrationSettings& s, std::string_view source) {
  Window w{};
  bool any = false;
  for (std::size_t k = 0; k < m.size(); ++k) {
    if (m[k].time_s < s.start_s || m[k].time_s > s.end_s) continue;
    if (!any) w.first = k;
    w.last = k;
    any = true;
  }
  if (!any || w.last == w.first) {
    throw InputError(fmt::format(
        "{}: calibration window [{} s, {} s] holds fewer than 2 samples (the log spans {} s to {} s)", source,
        s.start_s, s.end_s, m.front().time_s, m.back().time_s));
  }
  return w;
}

}  // namespace

CalibrationResult estimate_offsets(std::span<const Measurement> m, const CalibrationSettings& s,
                                   std::string_view source) {
  CalibrationResult result;
  if (s.mode == CalibrationSettings::Mode::kOff) return result;
  if (m.size() < 2) throw InputError(fmt::format("{}: calibration needs at least 2 samples", source));
  const Window w =
      s.mode == CalibrationSettings::Mode::kAuto ? auto_window(m, s, source) : time_window(m, s, source);
  const std::span<const Measurement> window = m.subspan(w.first, w.last - w.first + 1);
  const auto count = static_cast<double>(window.size());
  SensorOffsets& o = result.offsets;
  for (const Measurement& x : window) {
    o.yaw_rate_rad_s += x.yaw_rate_rad_s;
    o.steer_rad += x.steer_rad;
    o.ax_mps2 += x.ax_mps2;
  }
  o.yaw_rate_rad_s /= count;  // b_r = mean(r_m): true r ≈ 0
  o.steer_rad /= count;       // b_δ = mean(δ_m)
  // b_ax = mean(ax_m) − v̇x: on a straight ax = v̇x, the mean of v̇x is the speed change over the window.
  const double duration_s = window.back().time_s - window.front().time_s;
  o.ax_mps2 = o.ax_mps2 / count - (window.back().speed_mps - window.front().speed_mps) / duration_s;
  // b_ay = mean(ay_m − r v): ay = v̇y + r vx with v̇y ≈ 0; r from the gyro with its offset removed.
  for (const Measurement& x : window)
    o.ay_mps2 += x.ay_mps2 - (x.yaw_rate_rad_s - o.yaw_rate_rad_s) * x.speed_mps;
  o.ay_mps2 /= count;
  result.applied = true;
  result.start_s = window.front().time_s;
  result.end_s = window.back().time_s;
  result.samples = window.size();
  return result;
}

void remove_offsets(std::span<Measurement> measurements, const SensorOffsets& o) {
  for (Measurement& x : measurements) {
    x.yaw_rate_rad_s -= o.yaw_rate_rad_s;
    x.ax_mps2 -= o.ax_mps2;
    x.ay_mps2 -= o.ay_mps2;
    x.steer_rad -= o.steer_rad;
  }
}

std::string_view to_string(CalibrationSettings::Mode mode) { return name_of(kCalibrationModeNames, mode); }

}  // namespace sideslip
