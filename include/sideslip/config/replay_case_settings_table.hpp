#pragma once
// The keys of a sweep case's `replay` block (config/sweep_config.hpp ReplayCase), one row each
// (setting_table.hpp): the sweep config's reader and writer and docs/config_reference.md read this table.
#include <span>

#include "sideslip/config/sweep_config.hpp"
#include "sideslip/setting_table.hpp"

namespace sideslip {

std::span<const SettingField<ReplayCase>> replay_case_settings_table();

}  // namespace sideslip
