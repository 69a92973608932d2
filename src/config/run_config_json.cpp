#include "sideslip/config/run_config_json.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "sideslip/config/estimator_settings_json.hpp"
#include "sideslip/config/setting_table_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/eval/calibration_settings_table.hpp"
#include "sideslip/formats/data_files.hpp"
#include "sideslip/formats/input_settings_table.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "sideslip/sensors/sensor_settings_table.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

SensorSettings sensors_from_json(JsonObjectReader& r, SensorSettings s) {
  // A preset first, then the keys given on top of it.
  if (r.has("preset"))
    s = sensor_preset(r.string("preset"), fmt::format("{}: key '{}'", r.source(), r.key_path("preset")));
  read_settings(r, sensor_settings_table(), s);
  r.finish();
  return s;
}

CalibrationSettings calibration_from_json(JsonObjectReader& r, CalibrationSettings c) {
  read_settings(r, calibration_settings_table(), c);
  if (c.mode == CalibrationSettings::Mode::kWindow && !(c.end_s > c.start_s))
    r.fail("end_s", fmt::format("must be > start_s in mode 'window' (got {} and {})", c.start_s, c.end_s));
  r.finish();
  return c;
}

nlohmann::json calibration_to_json(const CalibrationSettings& c) {
  return settings_to_json(calibration_settings_table(), c);
}

TimeWindow window_from_json(JsonObjectReader& r, TimeWindow w) {
  if (r.has("start_s")) w.start_s = r.number("start_s");
  if (r.has("end_s")) w.end_s = r.number("end_s");
  if (w.start_s && w.end_s && !(*w.end_s > *w.start_s))
    r.fail("end_s", fmt::format("must be > start_s (got start_s {} and end_s {})", *w.start_s, *w.end_s));
  r.finish();
  return w;
}

std::vector<std::string> ids_from_json(JsonObjectReader& r, std::string_view key) {
  const nlohmann::json& j = r.value(key);
  if (!j.is_array() || j.empty()) r.fail(key, "expected a non-empty array of estimator ids");
  std::vector<std::string> ids;
  for (const auto& item : j) {
    if (!item.is_string()) r.fail(key, fmt::format("expected strings, got {}", item.type_name()));
    const std::string id = item.get<std::string>();
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) r.fail(key, fmt::format("duplicate id '{}'", id));
    ids.push_back(id);
  }
  return ids;
}

InputLimits input_limits_from_json(JsonObjectReader& r, InputLimits limits) {
  constexpr double kMaxLogMib = 1 << 20;  // 1 TiB: beyond any memory
  const double mib = r.positive_number_or("max_log_mib", static_cast<double>(limits.max_log_bytes >> 20));
  if (mib > kMaxLogMib) r.fail("max_log_mib", fmt::format("must be <= {} (got {})", kMaxLogMib, mib));
  limits.max_log_bytes = static_cast<std::uint64_t>(mib * static_cast<double>(1 << 20));
  limits.max_time_gap_samples = r.positive_number_or("max_time_gap_samples", limits.max_time_gap_samples);
  if (!(limits.max_time_gap_samples >= 1.0))
    r.fail("max_time_gap_samples", fmt::format("must be >= 1 (a multiple of the median file step; got {})",
                                               limits.max_time_gap_samples));
  if (r.has("time_gaps")) {
    const std::string v = r.string("time_gaps");
    if (v == "error") {
      limits.accept_time_gaps = false;
    } else if (v == "accept") {
      limits.accept_time_gaps = true;
    } else {
      r.fail("time_gaps", fmt::format("unknown value '{}' (known: error, accept)", v));
    }
  }
  read_settings(r, input_settings_table(), limits);
  r.finish();
  return limits;
}


}  // namespace

SensorSettings sensor_preset(const std::string& name, const std::string& what) {
  if (name == "paper") return paper_sensor_settings();
  if (name == "none") return no_noise_sensor_settings();
  throw InputError(fmt::format("{}: unknown noise preset '{}' (known: paper, none)", what, name));
}

RunConfig run_config_from_reader(JsonObjectReader& r, RunConfig c) {
  c.vehicle_path = r.path_or("vehicle", c.vehicle_path);
  if (c.vehicle_path.empty()) r.fail("vehicle", "must name a vehicle file");
  c.seed = r.unsigned_integer_or("seed", c.seed);
  if (auto s = r.object("sensors")) c.sensors = sensors_from_json(*s, c.sensors);
  if (auto e = r.object("estimators")) {
    if (e->has("ids")) c.estimator_ids = ids_from_json(*e, "ids");
    c.estimators = estimator_settings_from_json(*e, c.estimators);
    e->finish();
  }
  if (auto m = r.object("metrics")) {
    c.metrics.settling_time_s = m->non_negative_number_or("settling_time_s", c.metrics.settling_time_s);
    m->finish();
  }
  if (auto columns = r.object("columns")) c.columns = column_map_from_json(*columns, c.columns);
  if (auto cal = r.object("calibration")) c.calibration = calibration_from_json(*cal, c.calibration);
  if (auto w = r.object("window")) c.window = window_from_json(*w, c.window);
  if (auto input = r.object("input")) c.input = input_limits_from_json(*input, c.input);
  // Recorded estimates are read with the maneuver file, through the column map.
  c.columns.recorded_estimates.clear();
  for (const auto& [id, rec] : c.estimators.recorded)
    c.columns.recorded_estimates[id] = {rec.column, rec.unit};
  return c;
}

RunConfig run_config_from_json(const nlohmann::json& j, const std::string& source, const std::string& path,
                               RunConfig base, const std::string& paths_directory) {
  JsonObjectReader r(j, source, path);
  r.look_up_paths_in(paths_directory);
  RunConfig c = run_config_from_reader(r, std::move(base));
  r.finish();
  return c;
}

RunConfig load_run_config(const std::string& path, RunConfig base) {
  return run_config_from_json(parse_json_file(path), path, "", std::move(base), config_file_directory(path));
}

nlohmann::json run_config_to_json(const RunConfig& c) {
  nlohmann::json estimators = estimator_settings_to_json(c.estimators);
  estimators["ids"] = c.estimator_ids;
  nlohmann::json j = {{"vehicle", c.vehicle_path},
                      {"seed", c.seed},
                      {"sensors", settings_to_json(sensor_settings_table(), c.sensors)},
                      {"estimators", estimators},
                      {"metrics", {{"settling_time_s", c.metrics.settling_time_s}}},
                      {"columns", column_map_to_json(c.columns)},
                      {"calibration", calibration_to_json(c.calibration)},
                      {"input", input_limits_to_json(c.input)}};
  // Only when set: configs and results without a window read and print as before.
  if (!c.window.is_whole_log()) j["window"] = time_window_to_json(c.window);
  return j;
}

nlohmann::json time_window_to_json(const TimeWindow& w) {
  nlohmann::json j = nlohmann::json::object();
  if (w.start_s) j["start_s"] = *w.start_s;
  if (w.end_s) j["end_s"] = *w.end_s;
  return j;
}

nlohmann::json input_limits_to_json(const InputLimits& limits) {
  nlohmann::json j = {
      {"max_log_mib", static_cast<double>(limits.max_log_bytes) / static_cast<double>(1 << 20)},
      {"max_time_gap_samples", limits.max_time_gap_samples},
      {"time_gaps", limits.accept_time_gaps ? "accept" : "error"}};
  // The table's keys only when they differ from the default: configs and results that do not set them
  // print as before the keys existed (results bit-identical).
  const nlohmann::json table = settings_to_json(input_settings_table(), limits);
  const nlohmann::json defaults = settings_to_json(input_settings_table(), InputLimits{});
  for (const auto& [key, value] : table.items())
    if (value != defaults.at(key)) j[key] = value;
  return j;
}

}  // namespace sideslip
