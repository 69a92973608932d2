#include "sideslip/estimators/fusion_ekf.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "estimator_validation.hpp"
#include "sideslip/error.hpp"
#include "sideslip/estimators/fusion_settings_table.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

double square(double x) { return x * x; }

// The states the model moves: vx and vy (fusion_model.hpp). The rows of F below them are the identity's
// (random walks) and those of Γ1 are zero, so the prediction touches only their rows and columns.
constexpr int kMoving = 2;
static_assert(fusion::kVx == 0 && fusion::kVy == 1, "vx, vy lead the state");

using fusion::Covariance;
using fusion::State;

// Each key's bounds are the table's (fusion_settings_table.cpp); the relations between keys are here.
const FusionSettings& checked(const FusionSettings& f) {
  check_settings(fusion_settings_table(), f, "estimators.fusion");
  if (f.max_friction < f.min_friction) {
    throw InputError(fmt::format(
        "key 'estimators.fusion.max_friction': must be >= estimators.fusion.min_friction = {}, got {}",
        f.min_friction, f.max_friction));
  }
  if (f.initial_friction < f.min_friction || f.initial_friction > f.max_friction) {
    throw InputError(
        fmt::format("key 'estimators.fusion.initial_friction': must lie in [estimators.fusion.min_friction, "
                    "estimators.fusion.max_friction] = [{}, {}], got {}",
                    f.min_friction, f.max_friction, f.initial_friction));
  }
  // The tire pseudo-measurement's noise contains the accelerometer's (v_tire ⊇ n_ay, the cross-covariance
  // C of step 6): the joint covariance [[σa², σa²], [σa², R2]] of (n_ay, v_tire) is one only for R2 ≥ σa².
  // With σ0 < σa the predicted covariance goes indefinite (σa 0.6 against σ0 0.3: a restart every other
  // step).
  if (f.tire_model_noise_mps2 < f.accel_noise_mps2) {
    throw InputError(fmt::format(
        "key 'estimators.fusion.tire_model_noise_mps2': must be >= estimators.fusion.accel_noise_mps2 = {} "
        "(the tire model's error includes the accelerometer's noise), got {}",
        f.accel_noise_mps2, f.tire_model_noise_mps2));
  }
  if (!(f.min_cornering_scale <= 1.0 && 1.0 <= f.max_cornering_scale)) {
    throw InputError(fmt::format(
        "key 'estimators.fusion.min_cornering_scale': [min_cornering_scale, max_cornering_scale] = [{}, {}] "
        "must contain 1 (the vehicle file's stiffness)",
        f.min_cornering_scale, f.max_cornering_scale));
  }
  return f;
}

// One scalar measurement update in Joseph form, P = (I − K H) P (I − K H)ᵀ + K R Kᵀ, which keeps P
// symmetric positive semi-definite whatever the rounding. Expanded, with ph = P Hᵀ and S = H ph + R,
//   P = P − K phᵀ − ph Kᵀ + S K Kᵀ
// exactly for any gain K (no K = ph/S assumed), in n² operations instead of two n³ products, and
// symmetric by construction. Returns false (no update) when S is not a positive finite number.
struct ScalarUpdate {
  bool valid = false;
  double innovation_variance = 0.0;
  State gain = State::Zero();
  State full_gain = State::Zero();  // P Hᵀ / S, the gain had no state been held
};
// `learns`: 1 for a state this measurement updates, 0 for one it holds (a consider state, Schmidt's
// filter: its gain is 0, the others' stay optimal, and its covariance with them follows from the Joseph
// form; Simon, "Optimal State Estimation", Wiley 2006, §7.6).
ScalarUpdate scalar_update(State& x, Covariance& p, const State& ph, double h_ph, double innovation,
                           double variance, const State& learns) {
  ScalarUpdate out;
  out.innovation_variance = h_ph + variance;  // S = H P Hᵀ + R
  if (!(out.innovation_variance > 0.0) || !std::isfinite(out.innovation_variance)) return out;
  out.full_gain = ph / out.innovation_variance;
  out.gain = out.full_gain.cwiseProduct(learns);  // K
  x += out.gain * innovation;
  const State s_gain = out.innovation_variance * out.gain;  // S K
  for (int j = 0; j < fusion::kStateSize; ++j) {
    for (int i = j; i < fusion::kStateSize; ++i) {
      const double value = p(i, j) - out.gain(i) * ph(j) - ph(i) * out.gain(j) + s_gain(i) * out.gain(j);
      p(i, j) = value;
      p(j, i) = value;
    }
  }
  out.valid = true;
  return out;
}

const State kAllStates = State::Ones();
const State kVelocitiesOnly = (State() << 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0).finished();
static_assert(fusion::kStateSize == 7, "kVelocitiesOnly lists every state");

// F P Fᵀ for the fusion model's F, whose rows below kVy are those of the identity (random walks):
// F = I + E with E nonzero in its first two rows only, so F P Fᵀ = P + E P + P Eᵀ + E P Eᵀ, and only
// the first two rows and columns change. 4n² operations instead of two n³ products.
Covariance propagate_covariance(const Covariance& f, const Covariance& p) {
  Eigen::Matrix<double, kMoving, fusion::kStateSize> e = f.topRows<kMoving>();
  e.leftCols<kMoving>() -= Eigen::Matrix<double, kMoving, kMoving>::Identity();
  const Eigen::Matrix<double, kMoving, fusion::kStateSize> ep = e * p;  // E P
  Covariance out = p;
  out.topRows<kMoving>() += ep;
  out.leftCols<kMoving>() += ep.transpose();
  out.topLeftCorner<kMoving, kMoving>() += ep * e.transpose();
  return out;
}

// The variance each slow state's random walk adds per second, σw² (0 for vx and vy, whose process noise
// is Γ1 Q Γ1ᵀ).
State random_walk_variance_per_s(const FusionSettings& f) {
  State out = State::Zero();
  out(fusion::kAyBias) = square(f.bias_random_walk_mps2_sqrt_s);
  out(fusion::kAyScale) = square(f.scale_random_walk_sqrt_s);
  out(fusion::kFriction) = square(f.friction_random_walk_sqrt_s);
  out(fusion::kCorneringScale) = square(f.cornering_scale_random_walk_sqrt_s);
  out(fusion::kRoadGravity) = square(f.road_gravity_random_walk_mps2_sqrt_s);
  return out;
}

// The internal states of the record, in the order of fill_states (the one list; the trace names them).
constexpr std::array<InternalState, 6> kFusionStates = {{
    {"cornering_scale", "k̂, the cornering-stiffness scale (1)"},
    {"friction", "µ̂, the peak friction (1)"},
    {"ay_bias_mps2", "b̂, the lateral accelerometer's bias (m/s²)"},
    {"ay_scale", "ŝ, the lateral accelerometer's scale error (1)"},
    {"road_gravity_mps2", "g_y, the road's lateral gravity component (m/s²)"},
    {"monitor_nis_sum", "Σε, the consistency monitor's windowed NIS sum"},
}};
static_assert(kFusionStates.size() <= kMaxInternalStates);

}  // namespace

// |a_m| / g: the friction the tires are using right now, a lower bound of their peak.
double utilised_friction(const Measurement& m) {
  return std::hypot(m.ax_mps2, m.ay_mps2) / units::kStandardGravity_mps2;
}

// Which slow states the tire update may move (fusion_settings.hpp, excitation gates): k and s where
// the model's tire force and the measured ay are cornering, µ near the limit, b and g_y always (a
// straight shows b: ay,m = b there). Without the gates every state but k, which only where the tire force
// it scales is signal: ∂h/∂k is computed from the measured δ and r, so on a straight it is their noise
// alone, uncorrelated with ay,m, and regressing ay,m on it pulls k towards 0 (errors-in-variables
// attenuation, var(g)/(var(g) + var(n)); Söderström, "Errors-in-variables methods in system
// identification", Automatica 43(6), 2007); below |∂h/∂k| = σ0, the linear-range model error, k's gain is
// 0. Seen on configs/mismatch.json: k̂ fell from 1 to 0.71 on the 5 s straight before the first steer of
// the µ = 1.0 slalom at 50 km/h (truth k = 1.18).
// What learns when nothing excites the slow states: with the gates vx and vy alone, without them all.
State FusionEkf::unexcited_states() const { return fusion_.excitation_gates ? kVelocitiesOnly : kAllStates; }

State FusionEkf::excited_states(const fusion::LateralPrediction& lateral, const Measurement& m) const {
  State learns = kAllStates;
  if (!fusion_.excitation_gates) {
    if (std::abs(lateral.jacobian(fusion::kCorneringScale)) < fusion_.tire_model_noise_mps2) {
      learns(fusion::kCorneringScale) = 0.0;
    }
    return learns;
  }
  const bool cornering = std::abs(lateral.jacobian(fusion::kCorneringScale)) >= fusion_.cornering_accel_mps2 &&
                         std::abs(m.ay_mps2) >= fusion_.cornering_accel_mps2;
  if (!cornering) {
    learns(fusion::kCorneringScale) = 0.0;
    learns(fusion::kAyScale) = 0.0;
  }
  if (lateral.utilisation < fusion_.friction_utilisation) learns(fusion::kFriction) = 0.0;
  if (lateral.utilisation >= fusion_.scale_utilisation) learns(fusion::kAyScale) = 0.0;
  return learns;
}

std::size_t monitor_window_steps(const FusionSettings& settings, double period_s) {
  const double steps = std::round(settings.consistency_window_s / period_s);
  return static_cast<std::size_t>(
      std::clamp(steps, 10.0, static_cast<double>(ConsistencyMonitor::kMaxWindowSteps)));
}

// The excess of a measured white variance over the model's, (σ̂² − σ_ref²) · clamp((q − 1)/(κ − 1), 0, 1)
// with q = σ̂²/σ_ref² (fusion_ekf.cpp, step 1b).
double measured_excess_variance(double reference, double measured, double threshold) {
  const double ratio = measured / reference;
  return std::max(0.0, measured - reference) * std::clamp((ratio - 1.0) / (threshold - 1.0), 0.0, 1.0);
}

double noise_weight(const FusionSettings& settings, double period_s) {
  return std::min(1.0, period_s / settings.input_noise_window_s);
}

double tire_model_variance_mps2(const FusionSettings& settings, double utilisation) {
  const double saturation_std = settings.saturation_noise_mps2 * utilisation * utilisation;
  return settings.tire_model_noise_mps2 * settings.tire_model_noise_mps2 + saturation_std * saturation_std;
}

FusionEkf::FusionEkf(const VehicleParams& vehicle, const EstimatorSettings& settings,
                     const FusionSettings& fusion)
    : settings_(settings),
      fusion_(checked(fusion)),
      model_(vehicle),
      monitor_(monitor_window_steps(fusion, settings.period_s), fusion.consistency_probability),
      yaw_rate_noise_(square(fusion.yaw_rate_noise_rad_s), noise_weight(fusion, settings.period_s)),
      ax_noise_(square(fusion.accel_noise_mps2), noise_weight(fusion, settings.period_s)),
      ay_noise_(square(fusion.tire_model_noise_mps2), noise_weight(fusion, settings.period_s)) {
  detail::validate_common(vehicle, settings);
  nominal_input_noise_ = Eigen::Vector3d(square(fusion.yaw_rate_noise_rad_s), square(fusion.accel_noise_mps2),
                                         square(fusion.accel_noise_mps2));
  input_noise_ = nominal_input_noise_;
  walk_variance_per_s_ = random_walk_variance_per_s(fusion_);
}

void FusionEkf::reset(const Measurement& first) {
  prior_state_ = State::Zero();
  prior_state_(fusion::kVx) = std::isfinite(first.speed_mps) ? std::max(first.speed_mps, 0.0) : 0.0;
  prior_covariance_ = Covariance::Zero();
  prior_covariance_(fusion::kVx, fusion::kVx) = fusion_.initial_vx_std_mps * fusion_.initial_vx_std_mps;
  prior_covariance_(fusion::kVy, fusion::kVy) = fusion_.initial_vy_std_mps * fusion_.initial_vy_std_mps;
  prior_covariance_(fusion::kAyBias, fusion::kAyBias) =
      fusion_.initial_bias_std_mps2 * fusion_.initial_bias_std_mps2;
  prior_covariance_(fusion::kAyScale, fusion::kAyScale) =
      fusion_.initial_scale_std * fusion_.initial_scale_std;
  prior_covariance_(fusion::kRoadGravity, fusion::kRoadGravity) =
      fusion_.initial_road_gravity_std_mps2 * fusion_.initial_road_gravity_std_mps2;
  prior_state_(fusion::kFriction) = fusion_.initial_friction;
  prior_covariance_(fusion::kFriction, fusion::kFriction) =
      fusion_.initial_friction_std * fusion_.initial_friction_std;
  prior_state_(fusion::kCorneringScale) = 1.0;
  prior_covariance_(fusion::kCorneringScale, fusion::kCorneringScale) =
      fusion_.initial_cornering_scale_std * fusion_.initial_cornering_scale_std;
  posterior_state_ = prior_state_;
  posterior_covariance_ = prior_covariance_;
  initial_covariance_ = prior_covariance_;
  // Health bound: no variance may grow beyond 10⁴ × its prior (σ 100 × the prior's), vx and vy at least
  // to (10 m/s)²: beyond that the filter knows nothing and says so only through P.
  // A state started exactly known (prior σ 0) that may walk takes the walk's variance over 1 s as its
  // scale: a bound of 0 would restart the filter at every step once the walk had moved it.
  max_variance_ = 1e4 * prior_covariance_.diagonal().cwiseMax(walk_variance_per_s_);
  max_variance_(fusion::kVx) = std::max(max_variance_(fusion::kVx), 100.0);
  max_variance_(fusion::kVy) = std::max(max_variance_(fusion::kVy), 100.0);
  monitor_.clear();
  learns_ = unexcited_states();  // nothing has excited them yet
  yaw_rate_noise_.reset();
  ax_noise_.reset();
  ay_noise_.reset();
  input_noise_ = nominal_input_noise_;
  ay_excess_noise_ = 0.0;
  last_ = Estimate{};
  last_.vx_mps = prior_state_(fusion::kVx);
}

void FusionEkf::describe_speed(const SpeedSensor& sensor) {
  if (!(sensor.steered_share >= 0.0 && sensor.steered_share <= 1.0)) {
    throw std::invalid_argument("fusion: the speed's steered-wheel share must lie in [0, 1]");
  }
  speed_steered_share_ = fusion_.steered_wheel_speed ? sensor.steered_share : 0.0;
}

Estimate FusionEkf::step(const Measurement& m) {
  // 1. Invalid input: hold everything.
  if (!detail::valid_sample(m)) return detail::held_after_fault(last_);
  measure_input_noise(m);                                                  // 1b
  if (m.speed_mps < settings_.min_speed_mps) return hold_at_low_speed(m);  // 2
  State x = prior_state_;
  Covariance p = prior_covariance_;
  const FusedMeasurement speed = update_speed(x, p, m);  // 3
  FusedMeasurement tire = update_tire(x, p, m);          // 4
  if (!x.allFinite() || !p.allFinite()) return restart_after_breakdown(m);
  Estimate out;
  if (restart_if_diverged(x, p, m, tire)) {  // 4b
    tire.applied = false;  // the prediction then carries no correlated-noise term of a discarded update
    out.gates.set(GateReason::kReset);
  }
  posterior_state_ = x;
  posterior_covariance_ = p;
  fill_record(out, x, p, speed, tire);  // 5
  predict(x, p, m, tire);               // 6
  last_ = out;
  return out;
}

// 1b. The sensors' noise as measured (difference_noise_estimator.hpp). Each signal's white variance
// σ̂² against the one the model expects, σ_ref²: σr², σa², and for ay,m the linear-range tire-model
// variance σ0² (v_tire contains n_ay; the saturation part (σsat ρ²)² stands for the brush law's
// systematic error near the limit, slow on a real car, not in second differences; on the REVS
// calibration part σ0² as the reference gave 0.255 / 1.31°, σ0² + (σsat ρ²)² averaged alike 0.395 / 3.18°).
// With q = σ̂²/σ_ref², the excess
//   (σ̂² − σ_ref²) · clamp((q − 1)/(κ − 1), 0, 1)
// is noise the settings do not know of, added to Q (and for ay to R2): all of it beyond q = κ,
// continuous, and only (q − 1)² σ_ref²/(κ − 1) where σ̂² scatters around σ_ref² on consistent data
// (about ±20 %; a plain max(0, σ̂² − σ_ref²) would inflate Q there).
void FusionEkf::measure_input_noise(const Measurement& m) {
  if (!fusion_.measured_input_noise) return;
  input_noise_(fusion::kYawRateNoise) =
      nominal_input_noise_(fusion::kYawRateNoise) +
      measured_excess(nominal_input_noise_(fusion::kYawRateNoise), yaw_rate_noise_.add(m.yaw_rate_rad_s));
  input_noise_(fusion::kAxNoise) =
      nominal_input_noise_(fusion::kAxNoise) +
      measured_excess(nominal_input_noise_(fusion::kAxNoise), ax_noise_.add(m.ax_mps2));
  ay_excess_noise_ = measured_excess(square(fusion_.tire_model_noise_mps2), ay_noise_.add(m.ay_mps2));
  input_noise_(fusion::kAyNoise) = nominal_input_noise_(fusion::kAyNoise) + ay_excess_noise_;
}

// 2. Low speed: slip angles and β = vy/vx are meaningless.
Estimate FusionEkf::hold_at_low_speed(const Measurement& m) {
  prior_state_(fusion::kVx) = std::max(m.speed_mps, 0.0);
  posterior_state_ = prior_state_;
  posterior_covariance_ = prior_covariance_;
  Estimate out;
  out.vx_mps = prior_state_(fusion::kVx);
  out.vy_mps = prior_state_(fusion::kVy);
  out.beta_rad = 0.0;
  out.gates.set(GateReason::kLowSpeed);
  fill_states(out);
  last_ = out;
  return out;
}

// 3. Speed update: y1 = vx,t, h1 and H1 from fusion_model.hpp (the paper's H1 = [1 0 …] for w = 0),
// R1 = σv² (paper eqs 15-17, 22-24). A slow state the last tire update held is held here too (on a
// curve vx' = ax + r·vy makes vx tell vy, and through vy the excited slow states; an unexcited one
// would move only through the correlation the tire update's linearisation left). Holding every slow
// state here, a first design, gave 13× the best paper estimator's error on a circle; holding none, 4.6×
// on a step steer (the tuning half). s is held here always (`speed_holds_scale`): the wheel speed's
// longitudinal slip, which the model has not, would be learned as an ay scale (fusion_settings.hpp).
FusionEkf::FusedMeasurement FusionEkf::update_speed(State& x, Covariance& p, const Measurement& m) const {
  const fusion::SpeedPrediction predicted = model_.wheel_speed(x, m, speed_steered_share_);
  const double innovation = m.speed_mps - predicted.speed_mps;
  // P H1ᵀ: H1 is nonzero in vx and vy only (fusion_model.hpp), e_vx where the speed is vx.
  const State p_h = speed_steered_share_ == 0.0 ? State(p.col(fusion::kVx))
                                                : State(p.col(fusion::kVx) * predicted.jacobian(fusion::kVx) +
                                                        p.col(fusion::kVy) * predicted.jacobian(fusion::kVy));
  const double h_p_h =
      predicted.jacobian(fusion::kVx) * p_h(fusion::kVx) + predicted.jacobian(fusion::kVy) * p_h(fusion::kVy);
  State learns = learns_;
  if (fusion_.speed_holds_scale) learns(fusion::kAyScale) = 0.0;
  const ScalarUpdate speed =
      scalar_update(x, p, p_h, h_p_h, innovation, fusion_.speed_noise_mps * fusion_.speed_noise_mps, learns);
  return {innovation, speed.innovation_variance, speed.valid, speed.valid, speed.gain};
}

// 4. Tire-model pseudo-measurement: y2 = ay,m, h(x), H2 from fusion_model.hpp. Not formed (ν2 NaN)
// where v̂x is below the minimum speed.
FusionEkf::FusedMeasurement FusionEkf::update_tire(State& x, Covariance& p, const Measurement& m) {
  learns_ = unexcited_states();  // no tire update (v̂x below the minimum speed)
  if (!(x(fusion::kVx) >= settings_.min_speed_mps)) return {};
  const fusion::LateralPrediction lateral = model_.lateral_accel(x, m);
  // R2, the tire model's variance plus the accelerometer's measured excess noise (n_ay is part of
  // v_tire; step 1b).
  const double variance = tire_model_variance_mps2(fusion_, lateral.utilisation) + ay_excess_noise_;
  const double innovation = m.ay_mps2 - lateral.ay_mps2;  // ν2
  const State p_h = p * lateral.jacobian.transpose();  // P H2ᵀ
  const double h_p_h = lateral.jacobian.dot(p_h);
  learns_ = excited_states(lateral, m);  // a held state's gain is 0: the Joseph form holds for any gain
  const ScalarUpdate tire = scalar_update(x, p, p_h, h_p_h, innovation, variance, learns_);
  // Projection of µ onto its physical range (the constrained estimate; Simon 2006, §7.5).
  // The tires delivered the measured acceleration, so their peak is at least that: µ ≥ |a_m|/g.
  const double friction_floor = std::clamp(utilised_friction(m), fusion_.min_friction, fusion_.max_friction);
  x(fusion::kFriction) = std::clamp(x(fusion::kFriction), friction_floor, fusion_.max_friction);
  x(fusion::kCorneringScale) =
      std::clamp(x(fusion::kCorneringScale), fusion_.min_cornering_scale, fusion_.max_cornering_scale);
  return {innovation, tire.innovation_variance, tire.valid, tire.valid, tire.gain, tire.full_gain};
}

// Numerical breakdown (not expected): restart from the measurement rather than emit NaN.
Estimate FusionEkf::restart_after_breakdown(const Measurement& m) {
  reset(m);
  Estimate out = last_;
  out.gates.set(GateReason::kFault);
  return out;
}

// 4b. The consistency monitor: ε = ν2²/S2 into its window. When the windowed NIS left its χ² bound
// or P is unhealthy the filter has diverged. vy, the fast state that went wrong, restarts at the dynamic
// solution from this measurement; the slow parameters (b, s, µ, k, g_y) keep what they learned, their
// covariance back to the prior's so that they re-learn quickly; the window refills before the next test.
// (Restarting them at the prior too, the first design, gave 31 instead of 33 of 40 lowest in
// configs/beyond.json at the time. On the simulator's banked DLC told a wrong stiffness the restart
// brings the error back to that of a run told the right one: tests/fusion/consistency_recovery_test.cpp.
// Where no state can resolve the conflict it fires once per window and does not help:
// fusion_ekf_test.cpp.)
bool FusionEkf::restart_if_diverged(State& x, Covariance& p, const Measurement& m,
                                    const FusedMeasurement& tire) {
  if (!fusion_.consistency_monitor) return false;
  const bool nis_exceeded = tire.variance > 0.0 && std::isfinite(tire.variance) &&
                            monitor_.add(tire.innovation * tire.innovation / tire.variance);
  if (!nis_exceeded && covariance_healthy(p, max_variance_)) return false;
  const double vx = x(fusion::kVx);
  x(fusion::kVy) = model_.linear_lateral_velocity_mps(m, vx);
  p = initial_covariance_;
  p(fusion::kVx, fusion::kVx) = fusion_.speed_noise_mps * fusion_.speed_noise_mps;
  monitor_.clear();
  return true;
}

// 6. Prediction to k+1 with the inputs of step k.
void FusionEkf::predict(const State& x, const Covariance& p, const Measurement& m,
                        const FusedMeasurement& tire) {
  const Covariance f = model_.transition_jacobian(x, m, settings_.period_s);  // F
  const fusion::NoiseInput g = model_.noise_input(x, settings_.period_s);     // Γ1
  prior_state_ = model_.predict(x, m, settings_.period_s);
  prior_covariance_ = propagate_covariance(f, p);
  // Γ1 Q Γ1ᵀ: Γ1 is nonzero in the vx, vy rows only (fusion_model.cpp), Q diagonal.
  const Eigen::Matrix<double, kMoving, fusion::kInputNoiseSize> g_moving = g.topRows<kMoving>();
  prior_covariance_.topLeftCorner<kMoving, kMoving>() +=
      g_moving * input_noise_.asDiagonal() * g_moving.transpose();
  if (tire.applied) {
    // n_ay is in both w_k and v_tire,k: C = E[Γ1 w v_tire] = Γ1(:, n_ay) σa². Conditioning x_{k+1} on
    // ν2 with that cross-covariance adds C S2⁻¹ ν2 to the mean and −(F G2 Cᵀ + C G2ᵀ Fᵀ + C S2⁻¹ Cᵀ) to M,
    // G2 = P⁻ H2ᵀ / S2 the gain with no state held (a held state's error stays correlated with ν2).
    // C is nonzero in the vx, vy rows only (those of Γ1), so the three terms touch those rows/columns.
    const Eigen::Matrix<double, kMoving, 1> c =
        g_moving.col(fusion::kAyNoise) * input_noise_(fusion::kAyNoise);
    const fusion::State fk = f * tire.full_gain;
    prior_state_.head<kMoving>() += c * (tire.innovation / tire.variance);
    prior_covariance_.leftCols<kMoving>() -= fk * c.transpose();
    prior_covariance_.topRows<kMoving>() -= c * fk.transpose();
    prior_covariance_.topLeftCorner<kMoving, kMoving>() -= c * c.transpose() / tire.variance;
  }
  // The slow states' random walks, a held state's omitted: it holds, its variance neither shrinks
  // (no update) nor grows, so it does not learn at once whatever the next excitation brings.
  const double period = settings_.period_s;
  for (int i = kMoving; i < fusion::kStateSize; ++i) {
    if (learns_(i) != 0.0 || !fusion_.excitation_gates) {
      prior_covariance_(i, i) += walk_variance_per_s_(i) * period;
    }
  }
  prior_covariance_ = 0.5 * (prior_covariance_ + prior_covariance_.transpose()).eval();
}

std::span<const InternalState> fusion_internal_states() { return kFusionStates; }

void FusionEkf::fill_states(Estimate& out) const {
  const fusion::State& x = posterior_state_;
  out.states = {x(fusion::kCorneringScale), x(fusion::kFriction), x(fusion::kAyBias),   x(fusion::kAyScale),
                x(fusion::kRoadGravity),    monitor_.window_sum()};
}

void FusionEkf::fill_record(Estimate& out, const fusion::State& x, const fusion::Covariance& p,
                            const FusedMeasurement& speed, const FusedMeasurement& tire) const {
  out.vx_mps = x(fusion::kVx);
  out.vy_mps = x(fusion::kVy);
  out.beta_rad = x(fusion::kVx) > 0.0 ? std::atan(x(fusion::kVy) / x(fusion::kVx)) : 0.0;
  if (x(fusion::kVx) > 0.0) {
    out.beta_variance_rad2 = sideslip_variance_rad2(x(fusion::kVx), x(fusion::kVy), p(fusion::kVx, fusion::kVx),
                                                    p(fusion::kVx, fusion::kVy), p(fusion::kVy, fusion::kVy));
  }
  out.covariance = {p(fusion::kVx, fusion::kVx), p(fusion::kVx, fusion::kVy), p(fusion::kVy, fusion::kVy)};
  const bool tire_formed = std::isfinite(tire.innovation);
  if (!speed.valid || (tire_formed && !tire.valid)) out.gates.set(GateReason::kBadVariance);
  if (!tire_formed) out.gates.set(GateReason::kLowSpeed);  // v̂x below the minimum speed: no tire model
  const auto slot = [&](const FusedMeasurement& f) {
    return Innovation{f.innovation, f.variance,
                      f.applied ? Innovation::Status::kUsed : Innovation::Status::kRejected};
  };
  out.innovation(InnovationKind::kSpeed) = slot(speed);
  if (tire_formed) out.innovation(InnovationKind::kLateralAccel) = slot(tire);
  out.gain = {speed.gain(fusion::kVx), speed.gain(fusion::kVy)};
  fill_states(out);
}

}  // namespace sideslip
