#include "sideslip/estimators/fusion_settings_table.hpp"

namespace sideslip {
namespace {

using F = FusionSettings;

// A variance ratio κ: the excess counts fully beyond σ̂² = κ σ_ref², so κ = 1 would divide by zero
// (measured_excess_variance, fusion_ekf.cpp).
constexpr SettingBounds kAboveOne{1.0, kInfinity, true, false};
// p of the χ² bound: at p ≤ 0.5 the bound lies at or below the median of a consistent filter's statistic,
// which would fail every other window.
constexpr SettingBounds kProbabilityAboveHalf{0.5, 1.0, true, true};

constexpr SettingField<F> kFusionSettings[] = {
    degree_setting("yaw_rate_noise_deg_s", &F::yaw_rate_noise_rad_s, "deg/s", kPositive,
                   "σr of the process noise Q (as the paper's EKF)"),
    number_setting("accel_noise_mps2", &F::accel_noise_mps2, "m/s²", kPositive,
                   "σa of the process noise Q (as the paper's EKF)"),
    number_setting("speed_noise_mps", &F::speed_noise_mps, "m/s", kPositive, "σv of the speed measurement"),
    flag_setting("measured_input_noise", &F::measured_input_noise,
                 "estimate r_m's, ax,m's and ay,m's white noise online from their second differences and add "
                 "its excess over σr², σa², σ0² to Q (ay's to R too)"),
    number_setting("input_noise_window_s", &F::input_noise_window_s, "s", kPositive,
                   "τ of that online noise estimate"),
    number_setting("input_noise_threshold", &F::input_noise_threshold, "", kAboveOne,
                   "κ, the variance ratio σ̂²/σ² beyond which the whole excess counts"),
    number_setting("tire_model_noise_mps2", &F::tire_model_noise_mps2, "m/s²", kPositive,
                   "σ0: tire-model (pseudo-measurement of ay) error in the linear range, the "
                   "accelerometer's noise included (≥ accel_noise_mps2)"),
    number_setting("saturation_noise_mps2", &F::saturation_noise_mps2, "m/s²", kNonNegative,
                   "σsat: extra σ at full tire utilisation ρ, R = σ0² + (σsat ρ²)²"),
    number_setting("initial_friction", &F::initial_friction, "", kPositive,
                   "prior mean µ0 of the friction state µ (within [min_friction, max_friction])"),
    number_setting("initial_friction_std", &F::initial_friction_std, "", kNonNegative,
                   "prior σ of the friction state µ"),
    number_setting("friction_random_walk_sqrt_s", &F::friction_random_walk_sqrt_s, "1/√s", kNonNegative,
                   "σ of µ̇ (random walk)"),
    number_setting("min_friction", &F::min_friction, "", kPositive,
                   "lower bound of µ̂ (the brush law's effective peak)"),
    number_setting("max_friction", &F::max_friction, "", kPositive, "upper bound of µ̂ (≥ min_friction)"),
    number_setting("initial_cornering_scale_std", &F::initial_cornering_scale_std, "", kNonNegative,
                   "prior σ of the cornering-stiffness scale k (prior mean 1: the vehicle file's stiffness)"),
    number_setting("cornering_scale_random_walk_sqrt_s", &F::cornering_scale_random_walk_sqrt_s, "1/√s",
                   kNonNegative, "σ of k̇ (0: k is a constant per run)"),
    number_setting("min_cornering_scale", &F::min_cornering_scale, "", kPositive, "lower bound of k̂ (≤ 1)"),
    number_setting("max_cornering_scale", &F::max_cornering_scale, "", kPositive, "upper bound of k̂ (≥ 1)"),
    number_setting("initial_bias_std_mps2", &F::initial_bias_std_mps2, "m/s²", kNonNegative,
                   "prior σ of the ay bias state b (a sensor offset: in the kinematics and the tire "
                   "pseudo-measurement)"),
    number_setting("bias_random_walk_mps2_sqrt_s", &F::bias_random_walk_mps2_sqrt_s, "m/s²/√s", kNonNegative,
                   "σ of ḃ (random walk)"),
    number_setting("initial_scale_std", &F::initial_scale_std, "", kNonNegative,
                   "prior σ of the ay scale state s (roll gravity)"),
    number_setting("scale_random_walk_sqrt_s", &F::scale_random_walk_sqrt_s, "1/√s", kNonNegative,
                   "σ of ṡ (random walk)"),
    number_setting("initial_road_gravity_std_mps2", &F::initial_road_gravity_std_mps2, "m/s²", kNonNegative,
                   "prior σ of the in-plane gravity state g_y (a road bank: in the kinematics only); this "
                   "and its random walk both 0: the state is off"),
    number_setting("road_gravity_random_walk_mps2_sqrt_s", &F::road_gravity_random_walk_mps2_sqrt_s,
                   "m/s²/√s", kNonNegative, "σ of ġ_y (random walk)"),
    flag_setting("consistency_monitor", &F::consistency_monitor,
                 "restart v̂y and reset P when the tire innovations fail a χ² test (counted as reset_steps)"),
    number_setting("consistency_window_s", &F::consistency_window_s, "s", kPositive,
                   "window of the χ² test: N = window / T steps, kept in [10, 512]"),
    number_setting("consistency_probability", &F::consistency_probability, "", kProbabilityAboveHalf,
                   "p of the χ² bound: a false alarm per 1/(1 − p) windows of a consistent filter"),
    flag_setting("excitation_gates", &F::excitation_gates,
                 "each slow state learns only under its excitation, else holds (no gain, no random walk): k "
                 "and s while cornering, µ near the limit; off: k alone gated at |∂h/∂k| < σ0"),
    number_setting("cornering_accel_mps2", &F::cornering_accel_mps2, "m/s²", kPositive,
                   "the model's tire force |∂h/∂k| and |ay,m| at or above which k and s learn"),
    number_setting("friction_utilisation", &F::friction_utilisation, "", kPositive,
                   "the tire utilisation ρ at or above which µ learns"),
    number_setting(
        "scale_utilisation", &F::scale_utilisation, "", kPositive,
        "the tire utilisation ρ at or above which s holds (the tire law's shape error near the limit)"),
    flag_setting(
        "speed_holds_scale", &F::speed_holds_scale,
        "the speed update leaves ŝ where the tire update put it (the wheel speed's longitudinal slip "
        "would be learned as an ay scale); off: it moves ŝ as the tire update allows"),
    flag_setting("steered_wheel_speed", &F::steered_wheel_speed,
                 "model a wheel-speed signal's steered wheels, which roll along their heading "
                 "(vx cos δ + (vy + a r) sin δ); off: the speed is vx"),
    number_setting("initial_vx_std_mps", &F::initial_vx_std_mps, "m/s", kPositive, "P0 of vx"),
    number_setting("initial_vy_std_mps", &F::initial_vy_std_mps, "m/s", kPositive, "P0 of vy"),
};

}  // namespace

std::span<const SettingField<FusionSettings>> fusion_settings_table() { return kFusionSettings; }

}  // namespace sideslip
