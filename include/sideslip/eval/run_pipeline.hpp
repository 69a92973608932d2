#pragma once
// One run, the same for `sideslip run` and for every run of a sweep (so replicate j of a sweep is
// `sideslip run --seed <run.seed>` with run index j, by construction):
//   truth at the estimator period T (a file read through the column map, or a simulated table, cut to
//   the run's time window)
//   → the sensor model's measurement stream (noise drawn once, shared by every estimator)
//   → the offset calibration (estimated on the measured stream and removed, when configured)
//   → the estimators in lockstep → the metrics against the truth.
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sideslip/estimators/estimator.hpp"
#include "sideslip/external/recorded_estimator.hpp"
#include "sideslip/eval/offset_calibration.hpp"
#include "sideslip/eval/run_config.hpp"
#include "sideslip/eval/runner.hpp"
#include "sideslip/eval/time_window.hpp"
#include "sideslip/formats/maneuver_csv.hpp"
#include "sideslip/signals.hpp"
#include "sideslip/signals/resample.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip {

// The truth a run is scored against: the log's samples in the run's time window at T (and the whole
// log at T, for the offset calibration of a windowed run; eval/time_window.hpp).
struct TruthAtPeriod {
  WindowedTrace at_period;
  std::size_t file_rows = 0;           // samples of the whole log before resampling
  std::vector<TimeGap> accepted_gaps;  // holes bridged because input.time_gaps is "accept"
  std::vector<std::string> consistency_warnings;  // lines for stderr (truth/log_consistency.hpp)
};

// A trace in SI units (a log read, or a simulated table; truth/truth_source.hpp loads both) cut to
// config.window and resampled to T; `what` names where the window came from in errors (a key or the flags).
TruthAtPeriod truth_at_period(const Trace& raw, const RunConfig& config, std::string_view what);

// The estimators of a run, in the order of config.estimator_ids; built (and their settings and the
// vehicle checked: InputError) before any file is read.
class EstimatorSet {
 public:
  EstimatorSet(const RunConfig& config, const VehicleParams& vehicle);
  std::span<Estimator* const> all() const { return pointers_; }
  // Gives each recorded estimator (estimators.recorded) its series from the truth at T; run_pipeline
  // calls it. InputError when the truth lacks it (a trace not read through the run's column map).
  void attach_recorded(const Trace& truth_at_T);
  // Tells every estimator what the run's speed signal measures (Estimator::describe_speed).
  void describe_speed(const SpeedSensor& sensor);

 private:
  std::vector<std::unique_ptr<Estimator>> owned_;
  std::vector<RecordedEstimator*> recorded_;
  std::vector<Estimator*> pointers_;
};

// What the estimators see in replicate `seed_index`: the measurements after noise and calibration.
struct MeasuredStream {
  std::vector<Measurement> measurements;
  CalibrationResult calibration;  // applied = false when calibration is off
};
// `source` names the file (or case) in calibration errors.
MeasuredStream measure(const WindowedTrace& truth, const VehicleParams& vehicle, const RunConfig& config,
                       std::size_t seed_index, const std::string& source);

struct RunOutcome {
  CalibrationResult calibration;
  RunResult result;
};
// measure() then the estimators in lockstep, scored with config.metrics; `sink` sees every step.
RunOutcome run_pipeline(const WindowedTrace& truth, const VehicleParams& vehicle, const RunConfig& config,
                        EstimatorSet& estimators, std::size_t seed_index, const std::string& source,
                        TraceSink* sink = nullptr);

}  // namespace sideslip
