#pragma once
// EstimatorSettings ⇄ the config's "estimators" block, units at the edge (deg/s in the file, rad/s
// inside). Every field of estimator_settings.hpp has a key; unknown keys are errors naming the path.
#include <nlohmann/json.hpp>

#include "sideslip/config/setting_table_json.hpp"
#include "sideslip/estimators/estimator_settings.hpp"

namespace sideslip {

class JsonObjectReader;

// Reads the keys present on top of `base` (absent keys keep base's value). Does not call finish().
EstimatorSettings estimator_settings_from_json(JsonObjectReader& r, EstimatorSettings base);
nlohmann::json estimator_settings_to_json(const EstimatorSettings& s);

}  // namespace sideslip
