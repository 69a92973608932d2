#pragma once
// Offset calibration from the log itself (issue 8): the sensor offsets of yaw rate, ax, ay and steer
// estimated as means over a standstill or straight-driving window and removed before the estimators run.
//
// On a window where the vehicle drives straight (true r ≈ 0, δ ≈ 0) at a steady speed, the kinematics of
// the CG (ax = v̇x − r vy, ay = v̇y + r vx, docs/paper_equations.md "Conventions") with v̇y ≈ 0 give
//   b_r  = mean(r_m)                                   (true r ≈ 0)
//   b_δ  = mean(δ_m)                                   (true δ ≈ 0 on a straight)
//   b_ax = mean(ax_m) − (v_m,end − v_m,start) / (t_end − t_start)   (true ax = v̇x, from the speed)
//   b_ay = mean(ay_m − (r_m − b_r) v_m)                (true ay = r vx, r vx ≈ 0)
// Each is the mean of N samples of white noise σ around the offset: its error is σ/√N (+ the speed's
// 2σv/duration for b_ax).
//
// Auto window: the longest run of samples, at least min_duration_s long, where the centred 1 s moving
// averages satisfy |r̄_m| ≤ max_yaw_rate, |δ̄_m| ≤ max_steer and |v_m(t+0.5 s) − v_m(t−0.5 s)| / 1 s ≤
// max_speed_rate (all measured signals: the offsets are still in them, so the thresholds must exceed the
// offsets one expects). Ties: the earliest window.
#include <span>
#include <string_view>
#include <vector>

#include "sideslip/enum_names.hpp"
#include "sideslip/signals.hpp"

namespace sideslip {

struct CalibrationSettings {
  enum class Mode { kOff, kWindow, kAuto };
  Mode mode = Mode::kOff;
  double start_s = 0.0;  // window mode: the window [start_s, end_s] in the log's time
  double end_s = 0.0;
  // Auto mode criteria.
  double max_yaw_rate_rad_s = 0.0174532925199433;  // 1 deg/s
  double max_steer_rad = 0.00872664625997165;      // 0.5 deg road-wheel angle
  double max_speed_rate_mps2 = 0.3;
  double min_duration_s = 1.0;
};

struct SensorOffsets {
  double yaw_rate_rad_s = 0.0;
  double ax_mps2 = 0.0;
  double ay_mps2 = 0.0;
  double steer_rad = 0.0;
};

struct CalibrationResult {
  bool applied = false;  // false in mode off
  double start_s = 0.0;  // the window used (first and last sample time)
  double end_s = 0.0;
  std::size_t samples = 0;  // N
  SensorOffsets offsets;
};

// The window of `measurements` that `settings` selects (start and end sample index, inclusive) and the
// offsets over it. InputError when the window holds fewer than 2 samples or lies outside the log, or
// when auto finds no window meeting the criteria (`source` names the log in the message).
CalibrationResult estimate_offsets(std::span<const Measurement> measurements,
                                   const CalibrationSettings& settings, std::string_view source);

// Subtracts the offsets from every sample (yaw rate, ax, ay, steer); speed and time untouched.
void remove_offsets(std::span<Measurement> measurements, const SensorOffsets& offsets);

// The modes' names in configs and reports (to_string, and the calibration table's choice,
// calibration_settings_table.cpp).
inline constexpr EnumName<CalibrationSettings::Mode> kCalibrationModeNames[] = {
    {"off", CalibrationSettings::Mode::kOff},
    {"window", CalibrationSettings::Mode::kWindow},
    {"auto", CalibrationSettings::Mode::kAuto}};

std::string_view to_string(CalibrationSettings::Mode mode);

}  // namespace sideslip
