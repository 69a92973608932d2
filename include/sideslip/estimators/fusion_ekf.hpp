#pragma once
// Fusion of the kinematic model with the bicycle/tire model in one extended Kalman filter (issue 8).
//
// Published approach followed: the kinematic model driven by the accelerometers and the yaw-rate gyro,
// corrected by a tire-force model through the lateral acceleration, with the tires' saturation in the
// model, as in Grip, Imsland, Johansen, Kalkkuhl & Suissa, "Vehicle sideslip estimation: design,
// implementation, and experimental validation", IEEE Control Systems Magazine 29(5), 2009; the
// weighting of the model by driving condition (trust the tire model in the linear range, the kinematics
// near the limit) as in Piyabongkarn, Rajamani, Grogg & Lew, IEEE TCST 17(1), 2009. Here both are
// one EKF: the weighting is the pseudo-measurement variance, growing with tire utilisation and with the
// averaged normalised innovation (covariance matching: R. K. Mehra, "Approaches to adaptive filtering",
// IEEE TAC 17(5), 1972).
//
// Models: fusion_model.hpp (state x = [vx, vy, b, s, µ, k, g_y], process f, pseudo-measurement h).
// Measurements: y1 = vx,t = vx + v (R1 = σv²), y2 = ay,m = h(x) + v_tire (R2 below).
// Each step, "current estimator" form as the paper's EKF (eqs 21-24), one method each:
//   1. A sample with a non-finite field: hold x̄, M, flag fault, return the last estimate.
//   1b. measure_input_noise — measured sensor noise (difference_noise_estimator.hpp): σ̂² of r_m, ax,m,
//      ay,m from second differences; Q = diag(σr², σa², σa²) + their excess over the model's white
//      variance (σr², σa², σ0²), e = (σ̂² − σ_ref²) clamp((σ̂²/σ_ref² − 1)/(κ − 1), 0, 1); ay's excess
//      also enters R2.
//   2. hold_at_low_speed — vx,t < min_speed_mps: β̂ = 0, v̄x = vx,t, the rest and M held (low_speed).
//   3. update_speed — scalar: S1 = H1 M H1ᵀ + R1, K1 = M H1ᵀ / S1, x += K1 ν1, Joseph-form P.
//   4. update_tire — scalar: ρ = max axle utilisation at x; R2,nom = σ0² + (σsat ρ²)² + e_ay;
//      S2,nom = H2 P H2ᵀ + R2,nom; λ ← (1 − T/τ) λ + (T/τ) ν2² / S2,nom;  R2 = R2,nom · max(1, λ/λ_th);
//      S2 = H2 P H2ᵀ + R2 (checked positive and finite, else gated), K2 = P H2ᵀ / S2 with the gain of
//      every slow state outside its excitation set to 0 (excitation, below), Joseph-form P (exact for
//      any gain). µ̂, k̂ projected onto [µ_floor, max_friction], [min_cornering_scale, max_cornering_scale].
//   4b. restart — consistency monitor (consistency_monitor.hpp): ε = ν2²/S2,nom into a window of N
//      steps; when Σε > χ²_p(N) or P is not healthy (finite, symmetric, bounded, 2×2 minors ≥ 0) the
//      filter has diverged: v̂y restarts at the dynamic solution (fusion_model.hpp), the slow states keep
//      their values, P = P0, the record says `reset` (counted as reset_steps).
//   5. fill_record — β̂ = atan(v̂y / v̂x), σβ, the innovations, the gates, the internal states.
//   6. predict — x̄' = f(x̂, u) + C ν2 / S2;
//      M' = F P Fᵀ + Γ1 Q Γ1ᵀ + diag(0, 0, σb² T, σs² T, σµ² T, σk² T, σg² T)·[excited] − (F K2 Cᵀ +
//      C K2ᵀ Fᵀ + C Cᵀ / S2), symmetrised. C = Γ1(:, n_ay) σa²: the input noise n_ay is in both the
//      process and v_tire (correlated process and measurement noise, D. Simon, "Optimal State
//      Estimation", Wiley 2006, §7.1); ignoring it made the filter 10% conservative in vy and b (NEES 0.90
//      per state over 1000 runs).
//
// Adapted quantities (issue 22). A slow state outside its excitation is a Schmidt–Kalman consider
// state (S. F. Schmidt 1966): its gain in the tire update is 0 and its random walk is not added, so it
// holds its value and its variance (exactly: the Joseph form's (i, i) term with K_i = 0 is P_ii); its
// correlations with the others stay exact. Only the speed update (3) can still move it, through its
// correlation with vx, which is 0 on a consistent straight. "Tire force" below is
// a_t = |h(x) − b|/(1 + s), the model's lateral acceleration, computed from δ, r and the state; the
// threshold a_c = cornering_excitation_mps2 (1 m/s²) is ~3× what the paper's steering and yaw-rate
// noise give through the tire law.
//   k (cornering-stiffness scale): excited when a_t ≥ a_c (its regressor ∂h/∂k ≈ a_t is then signal, not
//      the noise of δ and r: errors-in-variables, Söderström 2007). Outside: holds. Bounds [0.4, 2].
//   s (ay scale, roll gravity): off by default (adapt_ay_scale; the tuning half's step steers into the
//      limit: 0.55° against 0.28° with it off). In the linear range ∂h/∂s = a_t is k's regressor, at the
//      limit the scale of the saturated force is µ's; switched on, it learns only between, where
//      a_t ≥ a_c and ρ < ρ_µ. Outside: holds. Bounds: none (its prior σ 0.02 keeps it small).
//   b (ay bias): excited when a_t < a_c (straight running: h ≈ b, nothing else explains ay,m); in a
//      corner b, s and k are one direction of the data, so b holds there. Outside: holds. Bounds: none
//      needed (it is observed directly on every straight).
//   g_y (in-plane gravity, a bank): off by default (both its σ 0); on, excited when a_t ≥ a_c, where b
//      holds (on a straight it is b's twin). Outside: holds, which is why it is off: a g_y held from a
//      corner leaves a β̂ offset on the straight after it (fusion_settings.hpp). Bounds: none.
//   µ (friction): excited when ρ ≥ ρ_µ = friction_excitation_utilisation (0.5), where ∂h/∂µ ≠ 0.
//      Outside: holds. Bounds [µ_floor, max_friction]: µ_floor is the peak of |a_m|/g (the tires
//      delivered it, so their peak is at least that; Rajamani 2012, §14) relaxing to min_friction with
//      τ = friction_floor_memory_s (10 s), so that the floor still holds on the straight after a corner
//      (without memory µ̂ could fall to min_friction there, the model saturate at any slip, ∂h/∂vy → 0,
//      and v̂y integrate the bias: issue 22).
//   The noise levels (Q's excess, 1b) and λ (step 4) are not gated: they are measured from the signals
//      at every step and relax to their references with τ = input_noise_window_s (2 s) and
//      innovation_window_s (0.3 s) when the signals are quiet. Bounds: Q ≥ its nominal, R2 ≥ R2,nom.
// Never estimated together where the data cannot separate them: b and g_y (b only on the straight, g_y
// only in a corner); b, s and k in steady cornering (b holds there, s is off by default).
// Invariants held by tests/generalization on every shipped vehicle, tolerances in
// configs/generalization/invariants.json: after 2 s of straight running |β̂| ≤ 0.3°; no adapted state at
// a bound for more than 1 s; over 20 s of straight road with paper noise k̂ and µ̂ move by less than
// 0.05, b̂ by less than 0.05 m/s², ŝ by less than 0.01.
// Record: the speed and the tire (lateral_accel_mps2, S2 with the adapted R2) innovations, the speed
// update's gain column (vx, vy), P's (vx, vy) block, σβ from it by the delta method (signals.hpp), and
// the internal states k̂, µ̂, b̂, ŝ, g_y, λ, Σε (fusion_internal_states).
#include <string_view>

#include "sideslip/estimators/consistency_monitor.hpp"
#include "sideslip/estimators/difference_noise_estimator.hpp"
#include "sideslip/estimators/estimator.hpp"
#include "sideslip/estimators/estimator_settings.hpp"
#include "sideslip/estimators/fusion_model.hpp"
#include "sideslip/estimators/fusion_settings.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip {

// R2,nom(ρ) = σ0² + (σsat ρ²)², the tire-model variance at utilisation ρ (m/s²)².
double tire_model_variance_mps2(const FusionSettings& settings, double utilisation);
// N = round(consistency_window_s / T), kept in [10, ConsistencyMonitor::kMaxWindowSteps].
std::size_t monitor_window_steps(const FusionSettings& settings, double period_s);
// (σ̂² − σ_ref²) · clamp((σ̂²/σ_ref² − 1)/(κ − 1), 0, 1): the measured variance beyond the model's, all
// of it beyond κ σ_ref², little of it where σ̂² scatters around σ_ref² (fusion_ekf.cpp, step 1b).
double measured_excess_variance(double reference, double measured, double threshold);
// T / input_noise_window_s, at most 1: the weight of one sample in the measured sensor noise.
double noise_weight(const FusionSettings& settings, double period_s);

// The internal states of fusion's records (Estimate::states): k̂, µ̂, b̂, ŝ, g_y, λ and the monitor's sum.
std::span<const InternalState> fusion_internal_states();

namespace fusion {
// One scalar measurement update's outcome (fusion_ekf.cpp, scalar_update).
struct ScalarUpdate {
  bool valid = false;
  double innovation_variance = 0.0;
  State gain = State::Zero();
};
}  // namespace fusion

class FusionEkf final : public Estimator {
 public:
  // Throws InputError naming the setting ("fusion.tire_model_noise_mps2: must be > 0") or vehicle key.
  FusionEkf(const VehicleParams& vehicle, const EstimatorSettings& settings, const FusionSettings& fusion);

  std::string_view id() const override { return "fusion"; }
  void reset(const Measurement& first) override;
  Estimate step(const Measurement& m) override;
  RecordLayout record_layout() const override {
    return {.innovations = {true, true, false}, .states = fusion_internal_states()};
  }

  // The full filter state after the last step (diagnostics and tests): x̂_k, P_k, λ.
  const fusion::State& state() const { return posterior_state_; }
  const fusion::Covariance& covariance() const { return posterior_covariance_; }
  double innovation_ratio() const { return innovation_ratio_; }
  // Which slow states the last tire update could see (step 4), and µ̂'s floor then.
  const fusion::StateMask& excited() const { return excited_; }
  double friction_floor() const { return friction_floor_; }

 private:
  // One scalar update of the step as the record shows it: ν (NaN: not formed), S, S positive and finite,
  // applied (not when S was bad, nor when a reset discarded it).
  struct FusedMeasurement {
    double innovation;
    double variance;
    bool valid;
    bool applied;
  };
  struct TireUpdate {  // step 4's result, used by 4b, 5 and 6
    bool valid = false;
    bool diverged = false;                  // the consistency monitor's alarm
    double innovation = Estimate::kNaN;     // ν2 (NaN: not formed, v̂x below the minimum speed)
    double innovation_variance = 0.0;       // S2
    fusion::State gain = fusion::State::Zero();
  };
  // One method per step of the header.
  void measure_input_noise(const Measurement& m);                                                   // 1b
  Estimate hold_at_low_speed(const Measurement& m);                                                 // 2
  fusion::ScalarUpdate update_speed(const Measurement& m, fusion::State& x, fusion::Covariance& p) const;  // 3
  TireUpdate update_tire(const Measurement& m, fusion::State& x, fusion::Covariance& p);            // 4
  fusion::StateMask excitation(const fusion::LateralPrediction& lateral, const fusion::State& x) const;
  void restart(const Measurement& m, fusion::State& x, fusion::Covariance& p);                       // 4b
  void fill_record(Estimate& out, const fusion::State& x, const fusion::Covariance& p,              // 5
                   const FusedMeasurement& speed, const FusedMeasurement& tire) const;
  void fill_states(Estimate& out) const;
  void predict(const Measurement& m, const TireUpdate& tire, bool tire_applied);                    // 6
  double measured_excess(double reference, double measured) const {
    return measured_excess_variance(reference, measured, fusion_.input_noise_threshold);
  }
  EstimatorSettings settings_;
  FusionSettings fusion_;
  fusion::FusionModel model_;
  Eigen::Vector3d nominal_input_noise_;                // diag of Q from the settings: σr², σa², σa²
  Eigen::Vector3d input_noise_;                        // diag of Q this step (measured_input_noise)
  double ay_excess_noise_ = 0.0;                       // measured ay,m variance beyond the model's, (m/s²)²
  fusion::State prior_state_ = fusion::State::Zero();  // x̄_k
  fusion::Covariance prior_covariance_ = fusion::Covariance::Zero();      // M_k
  fusion::State posterior_state_ = fusion::State::Zero();                 // x̂_k
  fusion::Covariance posterior_covariance_ = fusion::Covariance::Zero();  // P_k
  double innovation_ratio_ = 1.0;                                         // λ
  fusion::StateMask excited_{};  // step 4's excitation of each state (vx, vy always)
  double friction_floor_ = 0.0;  // µ̂'s floor: the decaying peak of |a_m|/g
  ConsistencyMonitor monitor_;
  DifferenceNoiseEstimator yaw_rate_noise_;                             // σ̂r² of r_m
  DifferenceNoiseEstimator ax_noise_;                                   // σ̂ax² of ax,m
  DifferenceNoiseEstimator ay_noise_;                                   // σ̂ay² of ay,m
  fusion::Covariance initial_covariance_ = fusion::Covariance::Zero();  // P0, the reset's covariance
  fusion::State max_variance_ = fusion::State::Zero();                  // health bound of diag(P)
  Estimate last_{};
};

}  // namespace sideslip
