#include "sideslip/config/replay_case_settings_table.hpp"

#include "sideslip/sim/simulator.hpp"

namespace sideslip {
namespace {

using S = ReplayCase;

// µ as a `simulate` case's surface admits it (sim/surface.hpp surface_from_name).
constexpr SettingBounds kFriction{0.0, 2.0, true, false};
// The simulator's step bounds (sim/simulator.hpp); the output step must also be a multiple of the RK4 step
// (sim::output_step_problem, checked after the table).
constexpr SettingBounds kIntegrationStep{sim::kMinIntegrationStep_s, sim::kMaxIntegrationStep_s};
constexpr SettingBounds kOutputStep{0.0, sim::kMaxOutputStep_s, true, false};

constexpr SettingField<S> kReplayCaseSettings[] = {
    path_setting(
        "file", &S::file,
        "required: the measured log, read through the case's run config (`columns`, `input`) and cut "
        "to its `window`; its road-wheel angle steers open loop, its speed is the speed loop's target, "
        "its first vx, vy, r the start (docs/validation.md)"),
    path_setting("vehicle", &S::vehicle,
                 "the vehicle file the simulator drives, with a `simulation` section; absent: the run's "
                 "`vehicle`"),
    number_setting("mu", &S::mu, "", kFriction,
                   "road friction, both sides (a log has no course to be left or right of); grid key `mu`"),
    number_setting("output_step_s", &S::output_step_s, "s", kOutputStep,
                   "step of the replayed trace, a whole multiple of `integration_step_s`"),
    number_setting("integration_step_s", &S::integration_step_s, "s", kIntegrationStep,
                   "RK4 step of the simulator (checked against the vehicle's fastest mode)"),
    flag_setting("accelerometer_rotation_terms", &S::accelerometer_rotation_terms,
                 "add the roll/pitch angular-acceleration terms to `Ay_SM`, `Ax_SM` (as `simulate "
                 "--accelerometer-rotation-terms`)"),
    flag_setting(
        "skip_if_spun_out", &S::skip_if_spun_out,
        "`false`: a replay that spins out is an error naming the case, the log and the time; `true`: "
        "the case is reported as spun out and not scored"),
};

}  // namespace

std::span<const SettingField<ReplayCase>> replay_case_settings_table() { return kReplayCaseSettings; }

}  // namespace sideslip
