#include "sideslip/formats/input_settings_table.hpp"

namespace sideslip {
namespace {

using S = InputLimits;

constexpr SettingField<S> kInputSettings[] = {
    choice_setting<&S::consistency, kConsistencyNames>(
        "consistency",
        "a log that contradicts itself (Vx against the wheel speeds, ay against r·vx, the steer against "
        "r·L/vx, "
        "signal sizes against their units: docs/hardening.md) or a sensor setting implausible in size is a "
        "`warn`ing on stderr, or with `strict` an error (exit 2)"),
};

}  // namespace

std::span<const SettingField<InputLimits>> input_settings_table() { return kInputSettings; }

}  // namespace sideslip
