#pragma once
// The keys of the run config's `calibration` block (setting_table.hpp): one row per
// CalibrationSettings member, in the struct's order. The reader and the writer
// (config/run_config_json.cpp) and docs/config_reference.md read this table; the reader adds the one
// check across keys (mode `window`: end_s > start_s).
#include <span>

#include "sideslip/eval/offset_calibration.hpp"
#include "sideslip/setting_table.hpp"

namespace sideslip {

std::span<const SettingField<CalibrationSettings>> calibration_settings_table();

}  // namespace sideslip
