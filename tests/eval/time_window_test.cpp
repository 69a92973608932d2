// Time windows (eval/time_window.hpp): the window keeps the log's own samples, so a windowed run is a run
// on the file cut at the bounds, a window over the whole file is no window, and the step count follows
// from the resampler's grid; the offset calibration of a windowed run may look outside the window.
#include "sideslip/eval/time_window.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sideslip/error.hpp"
#include "sideslip/config/run_config_json.hpp"
#include "sideslip/sensors/sensor_model.hpp"
#include "sideslip/units.hpp"
#include "support/big_suv_params.hpp"
#include "support/synthetic_trace.hpp"

namespace sideslip {
namespace {

// n samples at `step_s` from t = 10 s: straight driving for the first 2 s, then a steady sine steer.
Trace log_at(double step_s, std::size_t n) {
  Trace t = testing::synthetic_trace("log.csv", 10.0, step_s, n, [](double time) {
    const double turn = time < 12.0 ? 0.0 : std::sin(1.3 * (time - 12.0));
    return testing::RequiredSignals{20.0 + 0.01 * time, 0.2 * turn, 0.01 * turn, 0.15 * turn,
                                    0.01,                3.0 * turn, 0.02 * turn};
  });
  for (const double time : t.time_s) t.wheel_spin_rad_s[kFrontLeft].push_back(55.0 + time);
  return t;
}

// Every sampled signal equal, through the one list of the Trace's fields (signals.hpp).
void expect_same_trace(const Trace& a, const Trace& b) {
  EXPECT_EQ(a.time_s, b.time_s);
  Trace b_fields = b;  // for_each_sampled_signal's second trace is writable
  for_each_sampled_signal(a, b_fields, [](const std::vector<double>& x, const std::vector<double>& y) {
    EXPECT_EQ(x, y);
  });
  EXPECT_EQ(a.recorded_beta_rad.size(), b.recorded_beta_rad.size());
}

// The rows i0 .. i1 of `log`, built by hand (the file a user would have cut).
Trace rows_of(const Trace& log, std::size_t i0, std::size_t i1) {
  Trace t;
  t.source = log.source;
  for (std::size_t i = i0; i <= i1; ++i) {
    t.time_s.push_back(log.time_s[i]);
    t.vx_mps.push_back(log.vx_mps[i]);
    t.vy_mps.push_back(log.vy_mps[i]);
    t.beta_rad.push_back(log.beta_rad[i]);
    t.yaw_rate_rad_s.push_back(log.yaw_rate_rad_s[i]);
    t.ax_mps2.push_back(log.ax_mps2[i]);
    t.ay_mps2.push_back(log.ay_mps2[i]);
    t.steer_rad.push_back(log.steer_rad[i]);
    t.wheel_spin_rad_s[kFrontLeft].push_back(log.wheel_spin_rad_s[kFrontLeft][i]);
  }
  return t;
}

std::string window_error_of(const Trace& log, TimeWindow w, double period_s = 0.04) {
  try {
    cut_to_window(log, w, period_s, "key 'window'");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TimeWindow, AWindowOverTheWholeFileIsNoWindow) {
  for (const double step_s : {0.01, 0.025}) {  // decimated and interpolated
    const Trace log = log_at(step_s, 401);
    const TimeWindow whole{log.time_s.front(), log.time_s.back()};
    expect_same_trace(cut_to_window(log, whole, 0.04, "w"), log);
    const WindowedTrace windowed = resample_window(log, whole, 0.04, "w");
    const ResampledTrace plain = resample(log, 0.04);
    expect_same_trace(windowed.trace, plain.trace);
    EXPECT_EQ(windowed.method, plain.method);
    EXPECT_EQ(windowed.rows, log.size());
    // Only the start, or only the end, at the file's bounds: the same.
    expect_same_trace(resample_window(log, {log.time_s.front(), {}}, 0.04, "w").trace, plain.trace);
    expect_same_trace(resample_window(log, {{}, log.time_s.back()}, 0.04, "w").trace, plain.trace);
  }
}

TEST(TimeWindow, TheGridStartsAtTheFirstSampleAtOrAfterTheStart) {
  // Rows at 10.00, 10.01, ...: a start of 11.005 s selects row 101 (t = 11.01 s), no interpolated sample.
  const Trace log = log_at(0.01, 401);
  const WindowedTrace w = resample_window(log, {11.005, 12.505}, 0.04, "w");
  EXPECT_EQ(w.method, ResampleMethod::kDecimation);
  ASSERT_GT(w.trace.size(), 0u);
  EXPECT_EQ(w.trace.time_s.front(), log.time_s[101]);
  EXPECT_EQ(w.trace.steer_rad.front(), log.steer_rad[101]);
  // Exactly the run on the file cut to rows 101 .. 250 (t ≤ 12.505 s).
  std::size_t last = 101;
  while (last + 1 < log.size() && log.time_s[last + 1] <= 12.505) ++last;
  expect_same_trace(w.trace, resample(rows_of(log, 101, last), 0.04).trace);
  EXPECT_EQ(w.rows, last - 101 + 1);
  EXPECT_EQ(w.first_row_s, log.time_s[101]);
  EXPECT_EQ(w.last_row_s, log.time_s[last]);
  EXPECT_EQ(window_note(w, {11.005, 12.505}), ", window 11.010 s to 12.500 s (150 rows)");
  EXPECT_EQ(window_note(w, {}), "");
}

TEST(TimeWindow, StepsFollowFromTheGrid) {
  // Decimation by n = T/dt = 4: the grid takes rows 0, 4, 8, ... of the window: ceil(rows / 4) steps.
  const Trace log = log_at(0.01, 1001);
  const TimeWindow w{12.0, 16.0};
  std::size_t rows = 0;
  for (double t : log.time_s) rows += t >= 12.0 && t <= 16.0 ? 1 : 0;
  const WindowedTrace d = resample_window(log, w, 0.04, "w");
  EXPECT_EQ(d.rows, rows);
  EXPECT_EQ(d.trace.size(), (rows - 1) / 4 + 1);
  // Interpolation (0.025 s rows): t_first + k T up to the window's last row: floor(span / T) + 1 steps.
  const Trace coarse = log_at(0.025, 401);
  const WindowedTrace i = resample_window(coarse, {11.01, 17.3}, 0.04, "w");
  EXPECT_EQ(i.method, ResampleMethod::kInterpolation);
  double first = 0.0, last = 0.0;
  for (double t : coarse.time_s) {
    if (t >= 11.01 && first == 0.0) first = t;
    if (t <= 17.3) last = t;
  }
  EXPECT_EQ(i.trace.time_s.front(), first);  // 11.025 s, the first row at or after 11.01 s
  EXPECT_EQ(i.trace.size(), static_cast<std::size_t>(std::floor((last - first) / 0.04)) + 1);
}

TEST(TimeWindow, WindowsOutsideReversedOrShorterThanAStepAreErrors) {
  const Trace log = log_at(0.01, 401);  // 10 s to 14 s
  std::string e = window_error_of(log, {9.0, 12.0});
  EXPECT_NE(e.find("log.csv: key 'window': start 9 s is outside the log"), std::string::npos) << e;
  EXPECT_NE(e.find("the log spans 10 s to 14 s"), std::string::npos) << e;
  e = window_error_of(log, {11.0, 14.5});
  EXPECT_NE(e.find("end 14.5 s is outside the log"), std::string::npos) << e;
  e = window_error_of(log, {{}, 9.5});
  EXPECT_NE(e.find("end 9.5 s is outside the log"), std::string::npos) << e;
  e = window_error_of(log, {15.0, {}});
  EXPECT_NE(e.find("start 15 s is outside the log"), std::string::npos) << e;
  e = window_error_of(log, {12.0, 11.0});
  EXPECT_NE(e.find("end 11 s is not after start 12 s"), std::string::npos) << e;
  e = window_error_of(log, {12.0, 12.0});
  EXPECT_NE(e.find("is not after start"), std::string::npos) << e;
  // Three rows, 0.02 s, less than T = 0.04 s; one row between two samples holds none at all.
  e = window_error_of(log, {11.995, 12.025});
  EXPECT_NE(e.find("holds 3 samples spanning 0.02 s, less than one estimator step T = 0.04 s"),
            std::string::npos)
      << e;
  e = window_error_of(log, {12.001, 12.009});
  EXPECT_NE(e.find("holds 0 samples"), std::string::npos) << e;
  // Exactly one step: accepted, two grid points.
  EXPECT_EQ(resample_window(log, {11.995, 12.045}, 0.04, "w").trace.size(), 2u);
}

TEST(TimeWindow, TheOffsetCalibrationLooksAtTheWholeLog) {
  // A gyro offset of 0.5 deg/s, no noise; the calibration window [10 s, 11.9 s] is the straight before
  // the run's window [12.5 s, 14 s]: the offset is found from samples outside the window, exactly.
  const Trace log = log_at(0.01, 401);
  const VehicleParams vehicle = testing::big_suv_params();
  RunConfig run;
  run.sensors = no_noise_sensor_settings();
  run.sensors.speed_source = SpeedSource::kTrueVx;
  run.sensors.yaw_rate_bias_rad_s = units::deg_to_rad(0.5);
  run.calibration.mode = CalibrationSettings::Mode::kWindow;
  run.calibration.start_s = 10.0;
  run.calibration.end_s = 11.9;
  run.window = {12.5, 14.0};
  const WindowedTrace w = resample_window(log, run.window, 0.04, "w");
  ASSERT_GT(w.whole_log.size(), w.trace.size());
  const std::vector<Measurement> m = make_measurements(w.trace, run.sensors, vehicle, run.seed, 0);
  const CalibrationResult c = calibrate_windowed_run(m, w.whole_log, run, vehicle, 0, "log.csv");
  ASSERT_TRUE(c.applied);
  EXPECT_NEAR(units::rad_to_deg(c.offsets.yaw_rate_rad_s), 0.5, 1e-12);
  EXPECT_GE(c.start_s, 10.0);
  EXPECT_LE(c.end_s, 11.9);
  // The run's own stream does not reach back there.
  EXPECT_THROW(estimate_offsets(m, run.calibration, "log.csv"), InputError);
  // Without a window the calibration is the run's own stream (whole_log is empty).
  run.window = {};
  const WindowedTrace none = resample_window(log, run.window, 0.04, "w");
  EXPECT_EQ(none.whole_log.size(), 0u);
  const std::vector<Measurement> all = make_measurements(none.trace, run.sensors, vehicle, run.seed, 0);
  const CalibrationResult own = calibrate_windowed_run(all, none.whole_log, run, vehicle, 0, "log.csv");
  const CalibrationResult direct = estimate_offsets(all, run.calibration, "log.csv");
  EXPECT_EQ(own.offsets.yaw_rate_rad_s, direct.offsets.yaw_rate_rad_s);
  EXPECT_EQ(own.samples, direct.samples);
}

}  // namespace
}  // namespace sideslip
