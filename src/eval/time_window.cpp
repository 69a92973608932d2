#include "sideslip/eval/time_window.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "sideslip/error.hpp"
#include "sideslip/eval/run_config.hpp"
#include "sideslip/sensors/sensor_model.hpp"

namespace sideslip {
namespace {

// resample()'s own criterion for "at least one estimator step" (signals/resample.cpp), checked here first
// so that a too short window is reported as a window, with the key that set it.
constexpr double kRelativeTolerance = 1e-6;

// Copies rows [first, last] of every signal present (required or optional) from `in` to `out`.
void copy_rows(const Trace& in, Trace& out, std::size_t first, std::size_t last) {
  const std::size_t n = in.size();
  const auto slice = [&](const std::vector<double>& from, std::vector<double>& to) {
    if (from.size() != n) return;  // an optional signal the log lacks
    to.assign(from.begin() + static_cast<std::ptrdiff_t>(first),
              from.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  };
  slice(in.time_s, out.time_s);
  for_each_sampled_signal(in, out, slice);
}

// `samples` (the log or its window) at the period: the resampled trace, how, and the rows it came from.
WindowedTrace resampled_rows(const Trace& samples, double period_s) {
  WindowedTrace out;
  ResampledTrace r = resample(samples, period_s);
  out.trace = std::move(r.trace);
  out.method = r.method;
  out.rows = samples.size();
  out.first_row_s = samples.time_s.front();
  out.last_row_s = samples.time_s.back();
  return out;
}

}  // namespace

Trace cut_to_window(const Trace& log, const TimeWindow& window, double period_s, std::string_view what) {
  if (window.is_whole_log()) return log;
  const std::vector<double>& t = log.time_s;
  if (t.empty()) throw InputError(fmt::format("{}: {}: the log has no samples", log.source, what));
  const double first_s = t.front(), last_s = t.back();
  const std::string range = fmt::format("the log spans {:.10g} s to {:.10g} s", first_s, last_s);
  const double start_s = window.start_s.value_or(first_s);
  const double end_s = window.end_s.value_or(last_s);
  if (window.start_s && !(start_s >= first_s && start_s <= last_s))
    throw InputError(
        fmt::format("{}: {}: start {} s is outside the log ({})", log.source, what, start_s, range));
  if (window.end_s && !(end_s >= first_s && end_s <= last_s))
    throw InputError(fmt::format("{}: {}: end {} s is outside the log ({})", log.source, what, end_s, range));
  if (!(end_s > start_s)) {
    throw InputError(fmt::format("{}: {}: end {} s is not after start {} s ({})", log.source, what, end_s,
                                 start_s, range));
  }
  // First sample at or after start_s, last sample at or before end_s (the time column is increasing).
  const auto first = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), start_s) - t.begin());
  const auto past_last = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), end_s) - t.begin());
  const std::size_t rows = past_last > first ? past_last - first : 0;
  const double span_s = rows >= 2 ? t[past_last - 1] - t[first] : 0.0;
  if (rows < 2 || span_s < period_s * (1.0 - kRelativeTolerance)) {
    throw InputError(
        fmt::format("{}: {}: the window [{:.10g} s, {:.10g} s] holds {} samples spanning {:.6g} s, less than "
                    "one estimator step "
                    "T = {:.6g} s ({})",
                    log.source, what, start_s, end_s, rows, span_s, period_s, range));
  }
  Trace out;
  out.source = log.source;
  copy_rows(log, out, first, past_last - 1);
  return out;
}

WindowedTrace resample_window(const Trace& log, const TimeWindow& window, double period_s,
                              std::string_view what) {
  if (window.is_whole_log()) return resampled_rows(log, period_s);
  WindowedTrace out = resampled_rows(cut_to_window(log, window, period_s, what), period_s);
  out.whole_log = resample(log, period_s).trace;
  return out;
}

std::string window_note(const WindowedTrace& windowed, const TimeWindow& window) {
  if (window.is_whole_log()) return "";
  return fmt::format(", window {:.3f} s to {:.3f} s ({} rows)", windowed.first_row_s, windowed.last_row_s,
                     windowed.rows);
}

CalibrationResult calibrate_windowed_run(std::span<const Measurement> run_measurements,
                                         const Trace& whole_log, const RunConfig& run,
                                         const VehicleParams& vehicle, std::size_t run_index,
                                         std::string_view source) {
  if (whole_log.size() == 0 || run.calibration.mode == CalibrationSettings::Mode::kOff)
    return estimate_offsets(run_measurements, run.calibration, source);
  const std::vector<Measurement> whole =
      make_measurements(whole_log, run.sensors, vehicle, run.seed, run_index);
  return estimate_offsets(whole, run.calibration, source);
}

}  // namespace sideslip
