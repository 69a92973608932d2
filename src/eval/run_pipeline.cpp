#include "sideslip/eval/run_pipeline.hpp"

#include <fmt/format.h>

#include "sideslip/error.hpp"
#include "sideslip/external/estimator_by_id.hpp"
#include "sideslip/sensors/sensor_model.hpp"

namespace sideslip {

TruthAtPeriod truth_at_period(const Trace& raw, const RunConfig& config, std::string_view what) {
  return {resample_window(raw, config.window, config.estimators.period_s, what), raw.size(), {}, {}};
}

EstimatorSet::EstimatorSet(const RunConfig& config, const VehicleParams& vehicle) {
  for (const std::string& id : config.estimator_ids) {
    if (std::unique_ptr<RecordedEstimator> r = make_recorded_estimator(id, config.estimators)) {
      recorded_.push_back(r.get());
      owned_.push_back(std::move(r));
    } else {
      owned_.push_back(make_estimator(id, vehicle, config.estimators));
    }
    pointers_.push_back(owned_.back().get());
  }
}

void EstimatorSet::attach_recorded(const Trace& truth_at_T) {
  for (RecordedEstimator* r : recorded_) {
    const auto series = truth_at_T.recorded_beta_rad.find(std::string(r->id()));
    if (series == truth_at_T.recorded_beta_rad.end() || series->second.size() != truth_at_T.size()) {
      throw InputError(
          fmt::format("{}: no recorded estimate for estimators.recorded.{}", truth_at_T.source, r->id()));
    }
    r->set_series(series->second);
  }
}

void EstimatorSet::describe_speed(const SpeedSensor& sensor) {
  for (Estimator* e : pointers_) e->describe_speed(sensor);
}

MeasuredStream measure(const WindowedTrace& truth, const VehicleParams& vehicle, const RunConfig& config,
                       std::size_t seed_index, const std::string& source) {
  MeasuredStream out;
  out.measurements = make_measurements(truth.trace, config.sensors, vehicle, config.seed, seed_index);
  // On the measured stream (what a logger gives; the whole log's with a window), then removed for every
  // estimator.
  out.calibration =
      calibrate_windowed_run(out.measurements, truth.whole_log, config, vehicle, seed_index, source);
  if (out.calibration.applied) remove_offsets(out.measurements, out.calibration.offsets);
  return out;
}

RunOutcome run_pipeline(const WindowedTrace& truth, const VehicleParams& vehicle, const RunConfig& config,
                        EstimatorSet& estimators, std::size_t seed_index, const std::string& source,
                        TraceSink* sink) {
  estimators.attach_recorded(truth.trace);
  estimators.describe_speed(speed_sensor(truth.trace, config.sensors));
  const MeasuredStream stream = measure(truth, vehicle, config, seed_index, source);
  return {stream.calibration,
          run_lockstep(truth.trace, stream.measurements, estimators.all(), config.metrics, sink)};
}

}  // namespace sideslip
