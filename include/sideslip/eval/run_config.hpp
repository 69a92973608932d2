#pragma once
// The settings of one run (docs/config.md#run-config): vehicle file, seed, sensors, estimators and their
// settings, metrics window, column map, offset calibration. Plain data: config/run_config_json.hpp
// binds it to JSON; eval/run_pipeline.hpp runs it.
#include <cstdint>
#include <string>
#include <vector>

#include "sideslip/estimators/estimator_settings.hpp"
#include "sideslip/eval/metrics.hpp"
#include "sideslip/eval/offset_calibration.hpp"
#include "sideslip/eval/time_window.hpp"
#include "sideslip/formats/column_map.hpp"
#include "sideslip/formats/input_limits.hpp"
#include "sideslip/sensors/sensor_model.hpp"

namespace sideslip {

struct RunConfig {
  std::string vehicle_path = "configs/vehicles/big_suv.json";  // relative to the current directory
  std::uint64_t seed = 1;
  SensorSettings sensors = paper_sensor_settings();
  std::vector<std::string> estimator_ids = {"aoki", "fw", "ekf"};
  EstimatorSettings estimators;
  MetricsOptions metrics;
  ColumnMap columns = carsim_column_map();
  CalibrationSettings calibration;  // offset calibration from the log (off by default)
  TimeWindow window;                // the part of the log run and scored (absent: the whole log)
  InputLimits input;                // size cap and time-hole limit of the maneuver log
};

}  // namespace sideslip
