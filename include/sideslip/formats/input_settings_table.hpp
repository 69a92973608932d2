#pragma once
// The keys of the run config's `input` block that a settings table holds (setting_table.hpp):
// `consistency`. The block's older keys (max_log_mib, max_time_gap_samples, time_gaps) are read and
// written beside it by config/run_config_json.cpp and documented in the README's Config table.
#include <span>

#include "sideslip/formats/input_limits.hpp"
#include "sideslip/setting_table.hpp"

namespace sideslip {

std::span<const SettingField<InputLimits>> input_settings_table();

}  // namespace sideslip
