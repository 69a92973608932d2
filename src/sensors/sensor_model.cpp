#include "sideslip/sensors/sensor_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sideslip/enum_names.hpp"
#include "sideslip/error.hpp"
#include "sideslip/sensors/rng.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

// The wheels an axle choice averages, as Wheel indices.
std::vector<std::size_t> wheels_of(WheelAxle axle) {
  switch (axle) {
    case WheelAxle::kFront:
      return {kFrontLeft, kFrontRight};
    case WheelAxle::kRear:
      return {kRearLeft, kRearRight};
    case WheelAxle::kBoth:
      break;
  }
  return {kFrontLeft, kFrontRight, kRearLeft, kRearRight};
}

bool has_wheel(const Trace& t, std::size_t w) {
  return t.wheel_spin_rad_s[w].size() == t.size() || t.wheel_speed_mps[w].size() == t.size();
}

// Linear speed of wheel w at sample k with the nominal radius: ω r_w (eq 15), or the logged m/s.
double wheel_speed_mps(const Trace& t, std::size_t w, std::size_t k, double wheel_radius_m) {
  if (t.wheel_spin_rad_s[w].size() == t.size()) return t.wheel_spin_rad_s[w][k] * wheel_radius_m;
  return t.wheel_speed_mps[w][k];
}

// The σ stream `id` draws with in `s`: its member in kNoiseStreamSigmas, the one list of them.
double sigma_of(const SensorSettings& s, NoiseStream id) {
  for (const auto& [stream, sigma] : kNoiseStreamSigmas)
    if (stream == id) return s.*sigma;
  throw std::logic_error(
      fmt::format("noise stream {} is not in kNoiseStreamSigmas", static_cast<std::uint64_t>(id)));
}

// Adds bias + σ·N(0,1) from its own stream to every sample of one signal (σ: sigma_of(s, id)).
class NoisyChannel {
 public:
  NoisyChannel(const SensorSettings& s, NoiseStream id, double bias, std::uint64_t seed, std::uint64_t run)
      : noise_(sigma_of(s, id)),
        bias_(bias),
        rng_(derive_stream_seed(seed, run, static_cast<std::uint64_t>(id))) {}
  double operator()(double truth) { return truth + bias_ + (noise_ > 0.0 ? noise_ * rng_.normal() : 0.0); }

 private:
  double noise_, bias_;
  Rng rng_;
};

// A random walk d_k = d_{k−1} + σ √(t_k − t_{k−1}) n_k from d_0 = 0 (a Wiener process sampled at t_k:
// Var d_k = σ² (t_k − t_0)), from its own stream (σ: sigma_of(s, id)).
class DriftChannel {
 public:
  DriftChannel(const SensorSettings& s, NoiseStream id, std::uint64_t seed, std::uint64_t run)
      : sigma_(sigma_of(s, id)), rng_(derive_stream_seed(seed, run, static_cast<std::uint64_t>(id))) {}
  bool active() const { return sigma_ > 0.0; }
  double operator()(double time_s) {
    if (started_) drift_ += sigma_ * std::sqrt(std::max(0.0, time_s - last_time_s_)) * rng_.normal();
    started_ = true;
    last_time_s_ = time_s;
    return drift_;
  }

 private:
  double sigma_;
  Rng rng_;
  bool started_ = false;
  double last_time_s_ = 0.0, drift_ = 0.0;
};

// `series` (sampled at `time_s`) at instant t: linear interpolation; the first (last) value before
// (after) the trace, so a delayed stream starts by repeating its first value.
double value_at(const std::vector<double>& time_s, const std::vector<double>& series, double t) {
  if (t <= time_s.front()) return series.front();
  if (t >= time_s.back()) return series.back();
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(time_s.begin(), time_s.end(), t) - time_s.begin());
  const double w = (t - time_s[i - 1]) / (time_s[i] - time_s[i - 1]);
  return series[i - 1] + w * (series[i] - series[i - 1]);
}

// One signal as the sensor reads it in time: at t_k + j_k − latency. Without jitter and with a
// latency of a whole number n of (uniform) samples, exactly the stream shifted by n samples.
std::vector<double> read_in_time(const std::vector<double>& time_s, const std::vector<double>& series,
                                 const std::vector<double>& instants_s, bool jitter, double latency_s) {
  const std::size_t n = series.size();
  if (n == 0 || (!jitter && latency_s == 0.0)) return series;
  if (!jitter && n > 1) {
    const double step_s = (time_s.back() - time_s.front()) / static_cast<double>(n - 1);
    const double samples = latency_s / step_s;
    const double whole = std::round(samples);
    if (std::abs(samples - whole) <= 1e-9 * std::max(1.0, whole)) {
      const auto shift = static_cast<std::size_t>(whole);
      std::vector<double> out(n);
      for (std::size_t k = 0; k < n; ++k) out[k] = series[k >= shift ? k - shift : 0];
      return out;
    }
  }
  std::vector<double> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = value_at(time_s, series, instants_s[k] - latency_s);
  return out;
}

}  // namespace

SensorSettings paper_sensor_settings() {
  SensorSettings s;
  s.yaw_rate_noise_rad_s = units::deg_to_rad(0.2);
  s.ax_noise_mps2 = 0.06;
  s.ay_noise_mps2 = 0.06;
  s.steer_noise_rad = units::deg_to_rad(0.1);
  s.speed_source = SpeedSource::kAuto;
  return s;
}

SensorSettings no_noise_sensor_settings() { return SensorSettings{}; }

bool has_wheel_speeds(const Trace& truth, WheelAxle axle) {
  for (std::size_t w : wheels_of(axle)) {
    if (!has_wheel(truth, w)) return false;
  }
  return true;
}

SpeedSource resolve_speed_source(const Trace& truth, const SensorSettings& settings) {
  if (settings.speed_source != SpeedSource::kAuto) return settings.speed_source;
  return has_wheel_speeds(truth, settings.wheel_axle) ? SpeedSource::kWheels : SpeedSource::kTrueVx;
}

SpeedSensor speed_sensor(const Trace& truth, const SensorSettings& settings) {
  SpeedSensor out;
  if (resolve_speed_source(truth, settings) != SpeedSource::kWheels) return out;
  const std::vector<std::size_t> wheels = wheels_of(settings.wheel_axle);
  const auto steered = std::count_if(wheels.begin(), wheels.end(),
                                     [](std::size_t w) { return w == kFrontLeft || w == kFrontRight; });
  out.steered_share = static_cast<double>(steered) / static_cast<double>(wheels.size());
  return out;
}

double quantize(double value, double step) { return step > 0.0 ? step * std::round(value / step) : value; }

std::vector<Measurement> make_measurements(const Trace& truth, const SensorSettings& s,
                                           const VehicleParams& vehicle, std::uint64_t seed,
                                           std::uint64_t run_index) {
  const SpeedSource source = resolve_speed_source(truth, s);
  const std::vector<std::size_t> wheels = wheels_of(s.wheel_axle);
  if (source == SpeedSource::kWheels && !has_wheel_speeds(truth, s.wheel_axle)) {
    throw InputError(
        fmt::format("{}: speed source 'wheels' ({} axle) needs the wheel-speed columns "
                    "(AVy_L1 ... AVy_R2 or a column map)",
                    truth.source, to_string(s.wheel_axle)));
  }
  const bool sprung_mass = s.accelerometer_source == AccelerometerSource::kSprungMass;
  if (sprung_mass && (truth.ax_sm_mps2.size() != truth.size() || truth.ay_sm_mps2.size() != truth.size())) {
    throw InputError(
        fmt::format("{}: sensors.accelerometer_source 'sprung_mass' needs the sprung-mass accelerations "
                    "(columns Ax_SM and Ay_SM, or columns.ax_sprung_mass / ay_sprung_mass in the column map)",
                    truth.source));
  }
  const std::size_t n = truth.size();

  // The speed sensor's signal at the nominal instants: v_x,t = ω r_w (eq 15) with the effective radius
  // r_w × scale, mean over the chosen wheels; or the true vx.
  std::vector<double> speed_truth = truth.vx_mps;
  if (source == SpeedSource::kWheels) {
    for (std::size_t k = 0; k < n; ++k) {
      double sum = 0.0;
      for (std::size_t w : wheels) sum += wheel_speed_mps(truth, w, k, vehicle.wheel_radius_m);
      speed_truth[k] = s.wheel_radius_scale * sum / static_cast<double>(wheels.size());
    }
  }

  // Sample instants t_k + j_k of the logger clock (clamped to the trace).
  const double jitter_s = sigma_of(s, NoiseStream::kSampleTimeJitter);
  const bool jitter = jitter_s > 0.0;
  std::vector<double> instants_s = truth.time_s;
  if (jitter && n > 0) {
    Rng rng(derive_stream_seed(seed, run_index, static_cast<std::uint64_t>(NoiseStream::kSampleTimeJitter)));
    for (double& t : instants_s)
      t = std::clamp(t + jitter_s * rng.normal(), truth.time_s.front(), truth.time_s.back());
  }
  const auto timed = [&](const std::vector<double>& series, double latency_s) {
    return read_in_time(truth.time_s, series, instants_s, jitter, latency_s);
  };
  const std::vector<double> yaw_rate_in = timed(truth.yaw_rate_rad_s, s.yaw_rate_latency_s);
  const std::vector<double> ax_in = timed(sprung_mass ? truth.ax_sm_mps2 : truth.ax_mps2, s.ax_latency_s);
  const std::vector<double> ay_in = timed(sprung_mass ? truth.ay_sm_mps2 : truth.ay_mps2, s.ay_latency_s);
  const std::vector<double> steer_in = timed(truth.steer_rad, s.steer_latency_s);
  const std::vector<double> speed_in = timed(speed_truth, s.speed_latency_s);

  NoisyChannel yaw_rate(s, NoiseStream::kYawRate, s.yaw_rate_bias_rad_s, seed, run_index);
  NoisyChannel ax(s, NoiseStream::kAx, s.ax_bias_mps2, seed, run_index);
  NoisyChannel ay(s, NoiseStream::kAy, s.ay_bias_mps2, seed, run_index);
  NoisyChannel steer(s, NoiseStream::kSteer, s.steer_bias_rad, seed, run_index);
  NoisyChannel speed(s, NoiseStream::kSpeed, s.speed_bias_mps, seed, run_index);
  DriftChannel yaw_rate_drift(s, NoiseStream::kYawRateDrift, seed, run_index);
  DriftChannel ax_drift(s, NoiseStream::kAxDrift, seed, run_index);
  DriftChannel ay_drift(s, NoiseStream::kAyDrift, seed, run_index);
  DriftChannel steer_drift(s, NoiseStream::kSteerDrift, seed, run_index);
  DriftChannel speed_drift(s, NoiseStream::kSpeedDrift, seed, run_index);
  // reading = Q(truth + bias + σ n [+ drift]); the drift is added only when on, so that the paper's
  // numbers stay bit for bit.
  const auto read = [](NoisyChannel& channel, DriftChannel& drift, double truth_value, double time_s,
                       double step) {
    double v = channel(truth_value);
    if (drift.active()) v += drift(time_s);
    return quantize(v, step);
  };

  std::vector<Measurement> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    Measurement& m = out[k];
    const double t = truth.time_s[k];
    m.time_s = t;
    m.yaw_rate_rad_s = read(yaw_rate, yaw_rate_drift, yaw_rate_in[k], t,
                            s.yaw_rate_quantization_rad_s);  // r_m = r + r_n (eq 12)
    m.ax_mps2 = read(ax, ax_drift, ax_in[k], t, s.ax_quantization_mps2);
    m.ay_mps2 = read(ay, ay_drift, ay_in[k], t, s.ay_quantization_mps2);
    m.steer_rad = read(steer, steer_drift, steer_in[k], t, s.steer_quantization_rad);
    m.speed_mps = read(speed, speed_drift, speed_in[k], t, s.speed_quantization_mps);
  }
  return out;
}

std::string_view to_string(SpeedSource s) { return name_of(kSpeedSourceNames, s); }
std::string_view to_string(WheelAxle a) { return name_of(kWheelAxleNames, a); }
std::string_view to_string(AccelerometerSource a) { return name_of(kAccelerometerSourceNames, a); }

}  // namespace sideslip
