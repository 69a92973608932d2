#pragma once
// The run config JSON (docs/config.md#run-config) ↔ RunConfig (eval/run_config.hpp). Precedence: built-in
// defaults < config file < command-line flag. run_config_to_json() is what --print-config prints and
// every result embeds; run_config_from_json() reads it back exactly. A sweep config embeds the same object.
#include <nlohmann/json.hpp>
#include <string>

#include "sideslip/eval/run_config.hpp"
#include "sideslip/sensors/sensor_model.hpp"

namespace sideslip {

class JsonObjectReader;

// The sensor preset of `--noise NAME` ("paper" or "none"); InputError naming `what` otherwise.
SensorSettings sensor_preset(const std::string& name, const std::string& what);

// Reads the keys present in `j` (an object at key path `path` of `source`) on top of `base`.
// Unknown keys, wrong types and non-physical values are InputErrors naming the key path. Relative
// paths (vehicle, an external estimator's argv) are looked up first in `paths_directory`
// (JsonObjectReader::path_in_file; "" keeps them as written).
RunConfig run_config_from_json(const nlohmann::json& j, const std::string& source,
                               const std::string& path = "", RunConfig base = {},
                               const std::string& paths_directory = "");
// The same, from an open reader (for configs that embed a run config among their own keys); reads
// only the run keys and leaves finish() to the caller.
RunConfig run_config_from_reader(JsonObjectReader& r, RunConfig base = {});
// A run config file: its relative paths are looked up first in its own directory.
RunConfig load_run_config(const std::string& path, RunConfig base = {});

nlohmann::json run_config_to_json(const RunConfig& config);
// {"start_s": S, "end_s": E}, only the bounds that are set ({} for the whole log).
nlohmann::json time_window_to_json(const TimeWindow& window);
// The run config's "input" block (input.* keys: the log's size and time-gap limits, the table's keys
// where they differ from the defaults).
nlohmann::json input_limits_to_json(const InputLimits& limits);

}  // namespace sideslip
