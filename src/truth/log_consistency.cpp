#include "sideslip/truth/log_consistency.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "sideslip/error.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

constexpr double kMovingMps = 5.0;  // below, ratios to vx are dominated by noise and creep

// The bands of the header (truth/log_consistency.hpp), each chosen with margin around every shipped log.
constexpr double kWheelBand = 1.25;
constexpr double kGainMin = 0.6, kGainMax = 1.6;
constexpr double kSteerGainMin = 0.25, kSteerGainMax = 8.0;
constexpr double kMinRVxMps2 = 1.0;
constexpr double kMinDvxDtMps2 = 1.0;
constexpr double kMildAyMps2 = 4.0;
constexpr double kMinKinematicSteerRad = 0.5 * 3.14159265358979323846 / 180.0;
constexpr double kDerivativeHalfWindowS = 0.25;
constexpr double kMaxAccelMps2 = 30.0, kMaxYawRateRadS = 3.0, kMaxVxMps = 120.0;
constexpr double kMaxSteerRad = 45.0 * 3.14159265358979323846 / 180.0;
constexpr double kMaxLatencyS = 1.0, kMaxJitterS = 0.1;

constexpr double kKmh = 3.6;
constexpr double kG = 9.80665;
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

// Least-squares gain through the origin of y on x: Σxy / Σx².
struct Gain {
  double sxy = 0.0, sxx = 0.0;
  std::size_t n = 0;
  void add(double x, double y) {
    sxy += x * y;
    sxx += x * x;
    ++n;
  }
  std::optional<double> value() const {
    if (n < kMinConsistencySamples || !(sxx > 0.0)) return std::nullopt;
    return sxy / sxx;
  }
};

double percentile_abs(const std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  std::vector<double> a(v.size());
  std::transform(v.begin(), v.end(), a.begin(), [](double x) { return std::abs(x); });
  const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(a.size() - 1));
  std::nth_element(a.begin(), a.begin() + k, a.end());
  return a[static_cast<std::size_t>(k)];
}

// Whether `gain` is `factor` within the band a correct log shows around 1 (so the likely mistake is
// that unit factor).
bool near_factor(double gain, double factor, double lo, double hi) {
  if (factor < 0.0) return near_factor(-gain, -factor, lo, hi);
  return gain >= factor * lo && gain <= factor * hi;
}

// The mean linear wheel speed at sample k, or nullopt when the log has no wheel signal.
std::optional<double> mean_wheel_speed(const Trace& t, const VehicleParams& v, std::size_t k,
                                       bool& from_spin) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t w = 0; w < 4; ++w) {
    if (!t.wheel_speed_mps[w].empty()) {
      sum += t.wheel_speed_mps[w][k];
      ++count;
    } else if (!t.wheel_spin_rad_s[w].empty()) {
      sum += t.wheel_spin_rad_s[w][k] * v.wheel_radius_m;
      from_spin = true;
      ++count;
    }
  }
  if (count == 0) return std::nullopt;
  return sum / count;
}

std::string gain_text(double g) { return fmt::format("{:.3g}", g); }

// The likely mistake behind a gain of `subject` against `reference` that lies outside [lo, hi]; each
// candidate is a unit factor that would put the gain back inside the band.
struct Suspect {
  double factor;
  std::string_view mistake;
};
std::string likely_mistake(double gain, double lo, double hi, std::initializer_list<Suspect> suspects,
                           std::string_view otherwise) {
  for (const Suspect& s : suspects)
    if (near_factor(gain, s.factor, lo, hi)) return std::string(s.mistake);
  return std::string(otherwise);
}

}  // namespace

LogConsistencyFigures log_consistency_figures(const Trace& t, const VehicleParams& vehicle) {
  LogConsistencyFigures f;
  const std::size_t n = t.size();
  const double wheelbase_m = vehicle.cg_to_front_axle_m + vehicle.cg_to_rear_axle_m;
  std::vector<double> wheel_ratios;
  Gain ay, ax, steer;
  std::size_t back = 0, ahead = 0;  // the derivative's window [back, ahead] around k
  for (std::size_t k = 0; k < n; ++k) {
    const double vx = t.vx_mps[k], r = t.yaw_rate_rad_s[k];
    if (!(vx > kMovingMps)) continue;
    if (const auto wheel = mean_wheel_speed(t, vehicle, k, f.wheel_from_spin))
      wheel_ratios.push_back(*wheel / vx);
    const double r_vx = r * vx;
    // Either side may carry the excitation (a yaw rate 57× too small has none of its own).
    if (std::abs(r_vx) >= kMinRVxMps2 || std::abs(t.ay_mps2[k]) >= kMinRVxMps2) ay.add(r_vx, t.ay_mps2[k]);
    // v̇x by a central difference over ±kDerivativeHalfWindowS (ax = v̇x − r vy, the trace's convention).
    while (back < k && t.time_s[k] - t.time_s[back] > kDerivativeHalfWindowS) ++back;
    while (ahead + 1 < n && t.time_s[ahead + 1] - t.time_s[k] <= kDerivativeHalfWindowS) ++ahead;
    if (ahead < k) ahead = k;
    const double span_s = t.time_s[ahead] - t.time_s[back];
    if (span_s >= kDerivativeHalfWindowS) {
      const double dvx_dt = (t.vx_mps[ahead] - t.vx_mps[back]) / span_s;
      const double expected_ax = dvx_dt - (t.vy_mps.empty() ? 0.0 : r * t.vy_mps[k]);
      if (std::abs(expected_ax) >= kMinDvxDtMps2) ax.add(expected_ax, t.ax_mps2[k]);
    }
    const double kinematic_steer = r * wheelbase_m / vx;
    if (std::abs(t.ay_mps2[k]) <= kMildAyMps2 && std::abs(kinematic_steer) >= kMinKinematicSteerRad)
      steer.add(kinematic_steer, t.steer_rad[k]);
  }
  if (wheel_ratios.size() >= kMinConsistencySamples) {
    const auto mid = wheel_ratios.begin() + static_cast<std::ptrdiff_t>(wheel_ratios.size() / 2);
    std::nth_element(wheel_ratios.begin(), mid, wheel_ratios.end());
    f.wheel_over_vx = *mid;
  }
  f.ay_over_r_vx = ay.value();
  f.ax_over_dvx_dt = ax.value();
  f.steer_over_kinematic = steer.value();
  f.p99_abs_ax_mps2 = percentile_abs(t.ax_mps2, 0.99);
  f.p99_abs_ay_mps2 = percentile_abs(t.ay_mps2, 0.99);
  f.p99_abs_yaw_rate_rad_s = percentile_abs(t.yaw_rate_rad_s, 0.99);
  f.p99_abs_steer_rad = percentile_abs(t.steer_rad, 0.99);
  f.p99_vx_mps = percentile_abs(t.vx_mps, 0.99);
  return f;
}

std::vector<std::string> log_consistency_findings(const Trace& t, const VehicleParams& vehicle) {
  const LogConsistencyFigures f = log_consistency_figures(t, vehicle);
  std::vector<std::string> out;
  const double wlo = 1.0 / kWheelBand, whi = kWheelBand;
  if (f.wheel_over_vx && !(*f.wheel_over_vx >= wlo && *f.wheel_over_vx <= whi)) {
    const double g = *f.wheel_over_vx;
    const std::string radius = fmt::format("the vehicle's wheel_radius_m ({} m)", vehicle.wheel_radius_m);
    std::string mistake;
    if (near_factor(g, kKmh, wlo, whi)) {
      mistake =
          fmt::format("Vx looks like m/s labelled km/h: the wheel speeds agree with Vx × 3.6{}",
                      f.wheel_from_spin ? fmt::format(", or {} looks {:.2g}× too large for this log's wheels "
                                                      "(they give {:.3g} m)",
                                                      radius, g, vehicle.wheel_radius_m / g)
                                        : "");
    } else if (near_factor(g, 1.0 / kKmh, wlo, whi)) {
      mistake =
          f.wheel_from_spin
              ? fmt::format(
                    "Vx looks like km/h labelled m/s: the wheel speeds agree with Vx ÷ 3.6, or {} "
                    "looks {:.2g}× too small for this log's wheels (they give {:.3g} m)",
                    radius, 1.0 / g, vehicle.wheel_radius_m / g)
              : "the wheel speeds look like m/s labelled km/h (or Vx like km/h labelled m/s): they agree "
                "with Vx ÷ 3.6";
    } else if (f.wheel_from_spin) {
      mistake = fmt::format("{} looks {:.2g}× too {} for this log's wheels (they give {:.3g} m)", radius,
                            g > 1.0 ? g : 1.0 / g, g > 1.0 ? "large" : "small", vehicle.wheel_radius_m / g);
    } else {
      mistake = "the wheel speeds and Vx disagree (units, or another signal mapped to one of them)";
    }
    out.push_back(
        fmt::format("Vx against the wheel speeds{}: the wheels read {} × Vx (expected {:.2g} to {:.3g}): {}",
                    f.wheel_from_spin ? " (spin × wheel_radius_m)" : "", gain_text(g), wlo, whi, mistake));
  }
  if (f.ay_over_r_vx && !(*f.ay_over_r_vx >= kGainMin && *f.ay_over_r_vx <= kGainMax)) {
    const double g = *f.ay_over_r_vx;
    const std::string mistake = likely_mistake(
        g, kGainMin, kGainMax,
        {{kG, "ay looks like m/s² labelled g"},
         {1.0 / kG, "ay looks like g labelled m/s² (or read without its units row)"},
         {kDegPerRad, "the yaw rate looks like rad/s labelled deg/s"},
         {1.0 / kDegPerRad, "the yaw rate looks like deg/s labelled rad/s (or read without its units row)"},
         {kKmh, "Vx looks like m/s labelled km/h"},
         {1.0 / kKmh, "Vx looks like km/h labelled m/s"},
         {-1.0,
          "ay and the yaw rate have opposite signs: one follows another axis convention (ISO 8855: a "
          "left turn has r > 0 and ay > 0)"}},
        "ay and the yaw rate disagree (units, sign, or another signal mapped to one of them)");
    out.push_back(fmt::format("ay against r·vx: ay = {} × r·vx (expected {} to {}): {}", gain_text(g),
                              kGainMin, kGainMax, mistake));
  }
  if (f.ax_over_dvx_dt && !(*f.ax_over_dvx_dt >= kGainMin && *f.ax_over_dvx_dt <= kGainMax)) {
    const double g = *f.ax_over_dvx_dt;
    const std::string mistake = likely_mistake(
        g, kGainMin, kGainMax,
        {{kG, "ax looks like m/s² labelled g"},
         {1.0 / kG, "ax looks like g labelled m/s² (or read without its units row)"},
         {kKmh, "Vx looks like m/s labelled km/h"},
         {1.0 / kKmh, "Vx looks like km/h labelled m/s"},
         {-1.0, "ax and the change of Vx have opposite signs (ax positive forward, ISO 8855)"}},
        "ax and the change of Vx disagree (units, sign, or another signal mapped to one of them)");
    out.push_back(fmt::format("ax against dVx/dt − r·vy: ax = {} × dVx/dt (expected {} to {}): {}",
                              gain_text(g), kGainMin, kGainMax, mistake));
  }
  if (f.steer_over_kinematic &&
      !(*f.steer_over_kinematic >= kSteerGainMin && *f.steer_over_kinematic <= kSteerGainMax)) {
    const double g = *f.steer_over_kinematic;
    std::string mistake;
    if (near_factor(g, 1.0 / kDegPerRad, kSteerGainMin, kSteerGainMax)) {
      mistake = "the steer looks like rad read as deg (a steer column without a units row is read in deg)";
    } else if (vehicle.steering_ratio > 0.0 &&
               near_factor(g, vehicle.steering_ratio, kSteerGainMin, kSteerGainMax)) {
      mistake = fmt::format(
          "the steer looks like the steering-wheel angle, not the road-wheel angle (the "
          "vehicle's steering_ratio is {})",
          vehicle.steering_ratio);
    } else if (near_factor(g, -1.0, kSteerGainMin, kSteerGainMax)) {
      mistake = "the steer and the yaw rate have opposite signs (ISO 8855: a left turn has δ > 0 and r > 0)";
    } else {
      mistake = "the steer and the yaw rate disagree (units, or the wheelbase a + b of the vehicle file)";
    }
    out.push_back(fmt::format("steer against r·L/vx in mild driving: δ = {} × r·L/vx (expected {} to {}): {}",
                              gain_text(g), kSteerGainMin, kSteerGainMax, mistake));
  }
  const auto size = [&](std::string_view signal, double p99, double max, std::string_view unit, double shown,
                        std::string_view hint) {
    if (p99 > max)
      out.push_back(fmt::format("{}: 99th percentile of |{}| is {:.4g} {} (expected at most {:.4g}): {}",
                                signal, signal, p99 * shown, unit, max * shown, hint));
  };
  size("ax", f.p99_abs_ax_mps2, kMaxAccelMps2, "m/s²", 1.0, "beyond any road car: m/s² labelled g?");
  size("ay", f.p99_abs_ay_mps2, kMaxAccelMps2, "m/s²", 1.0, "beyond any road car: m/s² labelled g?");
  size("yaw rate", f.p99_abs_yaw_rate_rad_s, kMaxYawRateRadS, "deg/s", kDegPerRad,
       "beyond any road car: deg/s labelled rad/s?");
  size("steer", f.p99_abs_steer_rad, kMaxSteerRad, "deg", kDegPerRad,
       "beyond a road wheel's lock: the steering-wheel angle, or deg labelled rad?");
  size("Vx", f.p99_vx_mps, kMaxVxMps, "km/h", kKmh, "beyond any road car: km/h labelled m/s?");

  // Two signals that hold one series: one column mapped twice.
  const std::array<std::pair<std::string_view, const std::vector<double>*>, 5> signals = {
      {{"Vx", &t.vx_mps},
       {"yaw rate", &t.yaw_rate_rad_s},
       {"ax", &t.ax_mps2},
       {"ay", &t.ay_mps2},
       {"steer", &t.steer_rad}}};
  for (std::size_t i = 0; i < signals.size(); ++i) {
    const std::vector<double>& a = *signals[i].second;
    if (a.empty() || std::all_of(a.begin(), a.end(), [&](double x) { return x == a.front(); })) continue;
    for (std::size_t j = i + 1; j < signals.size(); ++j) {
      if (a == *signals[j].second)
        out.push_back(
            fmt::format("{} and {} hold the same values at every sample: one column mapped to both?",
                        signals[i].first, signals[j].first));
    }
  }
  return out;
}

std::vector<std::string> sensor_settings_findings(const SensorSettings& s) {
  std::vector<std::string> out;
  const std::array<std::pair<std::string_view, double>, 5> latencies = {
      {{"yaw_rate_latency_s", s.yaw_rate_latency_s},
       {"ax_latency_s", s.ax_latency_s},
       {"ay_latency_s", s.ay_latency_s},
       {"steer_latency_s", s.steer_latency_s},
       {"speed_latency_s", s.speed_latency_s}}};
  for (const auto& [key, value] : latencies) {
    if (value > kMaxLatencyS)
      out.push_back(
          fmt::format("key 'sensors.{}': {} s (expected at most {} s): a sensor's latency is "
                      "milliseconds; {} ms is {} s",
                      key, value, kMaxLatencyS, value, value / 1000.0));
  }
  if (s.sample_time_jitter_s > kMaxJitterS)
    out.push_back(fmt::format(
        "key 'sensors.sample_time_jitter_s': {} s (expected at most {} s): a logger "
        "clock's jitter is microseconds to milliseconds; {} ms is {} s",
        s.sample_time_jitter_s, kMaxJitterS, s.sample_time_jitter_s, s.sample_time_jitter_s / 1000.0));
  return out;
}

std::vector<std::string> consistency_warnings(const std::vector<std::string>& findings,
                                              InputLimits::Consistency mode, const std::string& source) {
  if (findings.empty()) return {};
  if (mode == InputLimits::Consistency::kStrict)
    throw InputError(
        fmt::format("{}: inconsistent input (input.consistency: strict): {}", source, findings.front()));
  std::vector<std::string> lines;
  for (const std::string& f : findings)
    lines.push_back(
        fmt::format("sideslip: warning: {}: {} (input.consistency: strict refuses it)\n", source, f));
  return lines;
}

}  // namespace sideslip
