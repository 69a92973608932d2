#pragma once
// The sensors between the truth and the estimators (paper section 4 and eqs 12, 15-16): white Gaussian
// noise (1σ per sample) and a constant bias on yaw rate, accelerations and steering; the speed either
// the true vx with an error, or the wheel speeds (ω·r_w, "transmission speed", eq 15).
// Beyond the paper (issue 8), all off by default: a random-walk drift per sensor, a latency per signal,
// a quantization step per signal, sample-time jitter, and accelerometers at the sprung mass.
// Per signal, in this order: the truth at the sample instant t_k + j_k − latency (linear interpolation;
// an exact shift when the latency is a whole number of samples and there is no jitter; instants before
// the first sample read the first value), + bias + drift_k + σ·n_k, then rounded to the quantization
// step. The measurement keeps the nominal time t_k: the estimators do not know about the jitter.
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "sideslip/signals.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip {

enum class SpeedSource {
  kAuto,    // wheels when the trace has wheel speeds, else the true vx
  kTrueVx,  // vx + bias + noise
  kWheels,  // mean wheel speed of the chosen axle(s) × radius scale, + bias + noise
};
enum class WheelAxle { kBoth, kFront, kRear };
// What the accelerometers read: the kinematic CG accelerations (Ax, Ay), or the sprung-mass readings
// with the gravity component of roll and pitch (Ax_SM, Ay_SM).
enum class AccelerometerSource { kCg, kSprungMass };

struct SensorSettings {
  double yaw_rate_noise_rad_s = 0.0;  // 1σ per sample
  double yaw_rate_bias_rad_s = 0.0;
  double ax_noise_mps2 = 0.0;
  double ax_bias_mps2 = 0.0;
  double ay_noise_mps2 = 0.0;
  double ay_bias_mps2 = 0.0;
  double steer_noise_rad = 0.0;  // road-wheel angle δ
  double steer_bias_rad = 0.0;
  SpeedSource speed_source = SpeedSource::kAuto;
  WheelAxle wheel_axle = WheelAxle::kBoth;
  double wheel_radius_scale = 1.0;  // effective / nominal rolling radius (a scale error of the speed)
  double speed_noise_mps = 0.0;
  double speed_bias_mps = 0.0;

  // Random-walk drift d_k = d_{k−1} + σ √Δt n_k, d_0 = 0: Var d(t) = σ² (t − t0). σ per √s.
  double yaw_rate_drift_rad_s_sqrt_s = 0.0;
  double ax_drift_mps2_sqrt_s = 0.0;
  double ay_drift_mps2_sqrt_s = 0.0;
  double steer_drift_rad_sqrt_s = 0.0;
  double speed_drift_mps_sqrt_s = 0.0;
  // Latency: the signal read at t − latency (s, ≥ 0).
  double yaw_rate_latency_s = 0.0;
  double ax_latency_s = 0.0;
  double ay_latency_s = 0.0;
  double steer_latency_s = 0.0;
  double speed_latency_s = 0.0;
  // Quantization step (0 = none): the reading is the nearest multiple of the step.
  double yaw_rate_quantization_rad_s = 0.0;
  double ax_quantization_mps2 = 0.0;
  double ay_quantization_mps2 = 0.0;
  double steer_quantization_rad = 0.0;
  double speed_quantization_mps = 0.0;
  // Sample-time jitter: every signal of sample k is read at t_k + j_k, j_k ~ N(0, σ²), clamped to the
  // trace's time range (one logger clock for all channels).
  double sample_time_jitter_s = 0.0;
  AccelerometerSource accelerometer_source = AccelerometerSource::kCg;
};

// The paper's sensors (section 4): gyro 0.2 deg/s, accelerometers 0.06 m/s², steering 0.1 deg (1σ),
// speed from the wheels ("transmission") when the trace has them, no bias.
SensorSettings paper_sensor_settings();
// No noise, no bias, speed source auto: the signals as they are (real logs).
SensorSettings no_noise_sensor_settings();

// Fixed signal ids of the noise streams: derive_stream_seed(seed, run, id). Never renumber them.
// New streams get new ids, so that existing numbers do not change.
enum class NoiseStream : std::uint64_t {
  kYawRate = 1,
  kAx = 2,
  kAy = 3,
  kSteer = 4,
  kSpeed = 5,
  kYawRateDrift = 6,
  kAxDrift = 7,
  kAyDrift = 8,
  kSteerDrift = 9,
  kSpeedDrift = 10,
  kSampleTimeJitter = 11,
};

// The σ each noise stream draws with: the sensor errors that are random. Biases, latencies and
// quantization steps are deterministic and have no stream. The sweep's `noise_scale` scales exactly
// these members (scale_sensor_noise, sweep_config.hpp).
inline constexpr std::pair<NoiseStream, double SensorSettings::*> kNoiseStreamSigmas[] = {
    {NoiseStream::kYawRate, &SensorSettings::yaw_rate_noise_rad_s},
    {NoiseStream::kAx, &SensorSettings::ax_noise_mps2},
    {NoiseStream::kAy, &SensorSettings::ay_noise_mps2},
    {NoiseStream::kSteer, &SensorSettings::steer_noise_rad},
    {NoiseStream::kSpeed, &SensorSettings::speed_noise_mps},
    {NoiseStream::kYawRateDrift, &SensorSettings::yaw_rate_drift_rad_s_sqrt_s},
    {NoiseStream::kAxDrift, &SensorSettings::ax_drift_mps2_sqrt_s},
    {NoiseStream::kAyDrift, &SensorSettings::ay_drift_mps2_sqrt_s},
    {NoiseStream::kSteerDrift, &SensorSettings::steer_drift_rad_sqrt_s},
    {NoiseStream::kSpeedDrift, &SensorSettings::speed_drift_mps_sqrt_s},
    {NoiseStream::kSampleTimeJitter, &SensorSettings::sample_time_jitter_s},
};

// The nearest multiple of `step` (step > 0), or `value` itself when step is 0.
double quantize(double value, double step);

// Whether the trace carries a full set of wheel speeds for `axle` (angular or linear).
bool has_wheel_speeds(const Trace& truth, WheelAxle axle);
// The speed source that `settings` resolves to on this trace (kAuto → kWheels or kTrueVx).
SpeedSource resolve_speed_source(const Trace& truth, const SensorSettings& settings);
// What the speed make_measurements gives measures: the steered (front) wheels' share of the averaged
// wheels for the wheel source, 0 for the true vx.
SpeedSensor speed_sensor(const Trace& truth, const SensorSettings& settings);

// One Measurement per sample of `truth_at_T`. Each signal's noise comes from its own stream, seeded by
// derive_stream_seed(seed, run_index, NoiseStream), so signals do not shift one another. Throws
// InputError when the speed source is kWheels and the trace lacks the wheel speeds, or when the
// accelerometer source is kSprungMass and the trace lacks Ax_SM / Ay_SM.
std::vector<Measurement> make_measurements(const Trace& truth_at_T, const SensorSettings& settings,
                                           const VehicleParams& vehicle, std::uint64_t seed,
                                           std::uint64_t run_index);

// The names of the enums in configs and reports, in the order the docs list them (to_string, and the
// sensors table's choices, sensor_settings_table.cpp).
inline constexpr std::pair<std::string_view, SpeedSource> kSpeedSourceNames[] = {
    {"auto", SpeedSource::kAuto}, {"true_vx", SpeedSource::kTrueVx}, {"wheels", SpeedSource::kWheels}};
inline constexpr std::pair<std::string_view, WheelAxle> kWheelAxleNames[] = {
    {"both", WheelAxle::kBoth}, {"front", WheelAxle::kFront}, {"rear", WheelAxle::kRear}};
inline constexpr std::pair<std::string_view, AccelerometerSource> kAccelerometerSourceNames[] = {
    {"cg", AccelerometerSource::kCg}, {"sprung_mass", AccelerometerSource::kSprungMass}};

std::string_view to_string(SpeedSource s);
std::string_view to_string(WheelAxle a);
std::string_view to_string(AccelerometerSource a);

}  // namespace sideslip
