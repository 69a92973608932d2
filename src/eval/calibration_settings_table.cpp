#include "sideslip/eval/calibration_settings_table.hpp"

namespace sideslip {
namespace {

using S = CalibrationSettings;

constexpr SettingField<S> kCalibrationSettings[] = {
    choice_setting<&S::mode, kCalibrationModeNames>(
        "mode", "offset calibration: `off`, `window` (the window [start_s, end_s]) or `auto` "
                "([config.md](config.md#offset-calibration))"),
    number_setting("start_s", &S::start_s, "s", kAnyNumber, "mode `window`: start of the window, in the log's time"),
    number_setting("end_s", &S::end_s, "s", kAnyNumber, "mode `window`: end of the window (> start_s)"),
    degree_setting("max_yaw_rate_deg_s", &S::max_yaw_rate_rad_s, "deg/s", kPositive,
                   "mode `auto`: bound on the 1 s centred mean of |r_m|"),
    degree_setting("max_steer_deg", &S::max_steer_rad, "deg", kPositive,
                   "mode `auto`: bound on the 1 s centred mean of |δ_m|"),
    number_setting("max_speed_rate_mps2", &S::max_speed_rate_mps2, "m/s²", kPositive,
                   "mode `auto`: bound on |v(t+0.5 s) − v(t−0.5 s)|/1 s"),
    number_setting("min_duration_s", &S::min_duration_s, "s", kPositive, "mode `auto`: the shortest window accepted"),
};

}  // namespace

std::span<const SettingField<CalibrationSettings>> calibration_settings_table() { return kCalibrationSettings; }

}  // namespace sideslip
