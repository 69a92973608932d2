#pragma once
// Fusion of the kinematic model with the bicycle/tire model in one extended Kalman filter (issue 8).
//
// Published approach followed: the kinematic model driven by the accelerometers and the yaw-rate gyro,
// corrected by a tire-force model through the lateral acceleration, with the tires' saturation in the
// model, as in Grip, Imsland, Johansen, Kalkkuhl & Suissa, "Vehicle sideslip estimation: design,
// implementation, and experimental validation", IEEE Control Systems Magazine 29(5), 2009; the
// weighting of the model by driving condition (trust the tire model in the linear range, the kinematics
// near the limit) as in Piyabongkarn, Rajamani, Grogg & Lew, IEEE TCST 17(1), 2009. Here both are
// one EKF: the weighting is the pseudo-measurement variance, growing with tire utilisation. (An
// inflation of it by the averaged normalised innovation, covariance matching after R. K. Mehra, IEEE TAC
// 17(5), 1972, was removed in round 5: it did not pay its way on the evaluation half,
// tests/golden/generalization_ablation.md of round 4.)
//
// Models: fusion_model.hpp (state x = [vx, vy, b, s, µ, k, g_y], process f, pseudo-measurement h).
// Measurements: y1 = vx,t = h1(x) + v (R1 = σv²; h1 the wheels' rolling speed, vx itself for the true vx
// or the rear axle: fusion_model.hpp), y2 = ay,m = h(x) + v_tire (R2 below).
// Each step, "current estimator" form as the paper's EKF (eqs 21-24):
//   1. A sample with a non-finite field: hold x̄, M, flag fault, return the last estimate.
//   1b. Measured sensor noise (difference_noise_estimator.hpp): σ̂² of r_m, ax,m, ay,m from second
//      differences; Q = diag(σr², σa², σa²) + their excess over the model's white variance (σr², σa²,
//      σ0²), e = (σ̂² − σ_ref²) clamp((σ̂²/σ_ref² − 1)/(κ − 1), 0, 1); ay's excess also enters R2.
//   2. vx,t < min_speed_mps: β̂ = 0, v̄x = vx,t, the rest and M held (gated, low_speed).
//   3. Speed update, scalar, ν1 = vx,t − h1(x̄): S1 = H1 M H1ᵀ + R1, K1 = M H1ᵀ / S1, x += K1 ν1,
//      Joseph-form P; the slow states the last tire update held keep a zero gain (below), and so does s
//      always (`speed_holds_scale`: the wheel speed's longitudinal slip would be learned as an ay scale).
//   4. Tire update, scalar: ρ = max axle utilisation at x; R2 = σ0² + (σsat ρ²)² + e_ay;
//      S2 = H2 P H2ᵀ + R2 (checked positive and finite, else gated), K2 = P H2ᵀ / S2, Joseph-form P;
//      Excitation gates: the gain of each slow state its excitation does not reach is 0 (a consider
//      state, Schmidt's filter; Simon 2006, §7.6; the Joseph form holds for any gain), and a held state
//      gets no random walk in step 6: it holds, neither learning nor forgetting (table below). Without
//      the gates (`excitation_gates: false`) only K2(k) = 0 where |∂h/∂k| < σ0.
//      µ̂, k̂ clamped to [min_friction, max_friction], [min_cornering_scale, max_cornering_scale].
//      µ̂ ≥ |a_m|/g: the tires delivered the measured acceleration, so their peak is at least that
//      (the friction a tire uses bounds its peak from below; Rajamani, "Vehicle Dynamics and Control",
//      2nd ed., Springer 2012, §14 friction estimation). Without it µ̂ could fall until the model saturates
//      at small slip, lose every information on vy (∂h/∂vy = 0) and let vy drift (seen on the REVS laps).
//   4b. Consistency monitor (consistency_monitor.hpp): ε = ν2²/S2 into a window of N steps; when
//      Σε > χ²_p(N) or P is not healthy (finite, symmetric, bounded, 2×2 minors ≥ 0) the filter has
//      diverged: v̂y restarts at the dynamic solution (fusion_model.hpp), the slow states keep their
//      values, P = P0, the record says `reset` (counted as reset_steps).
//   5. Emit β̂ = atan(v̂y / v̂x).
//   6. x̄' = f(x̂, u) + C ν2 / S2;
//      M' = F P Fᵀ + Γ1 Q Γ1ᵀ + diag(0, 0, σb² T, σs² T, σµ² T, σk² T, σg² T) − (F G2 Cᵀ + C G2ᵀ Fᵀ + C Cᵀ /
//      S2), symmetrised. C = Γ1(:, n_ay) σa²: the input noise n_ay is in both the process and v_tire
//      (correlated process and measurement noise, D. Simon, "Optimal State Estimation", Wiley 2006, §7.1);
//      ignoring it made the filter 10% conservative in vy and b (NEES 0.90 per state over 1000 runs).
//      (n_ay, v_tire) have a joint covariance only for R2 ≥ σa², hence σ0 ≥ σa, a checked relation.
//      G2 = P⁻ H2ᵀ / S2 (P⁻ before the tire update) is K2 with no state held: the updated error keeps a
//      held state's correlation with ν2, Cov(e⁺, ν2) = P⁻ H2ᵀ − K2 S2, so the cross term takes G2; with K2
//      there M' was not the covariance of any error and could be indefinite (round 8).
//
// Adapted quantities: what excites each, what it does outside that, its bounds (fusion_settings.hpp).
//   k  cornering-stiffness scale: learns while cornering, the model's tire force |∂h/∂k| and |ay,m| both
//      ≥ cornering_accel_mps2 (∂h/∂k comes from the measured δ and r: below that force it is their noise,
//      uncorrelated with ay,m, and regressing on it pulls k̂ towards 0, errors-in-variables attenuation,
//      Söderström, Automatica 43(6), 2007). Outside: holds. Bounds [min, max]_cornering_scale (clamped).
//   s  ay scale (roll gravity, sensor scale): learns as k (s·ay is noise below it) while the tire
//      utilisation ρ < scale_utilisation (near the limit ∂h/∂k vanishes and ∂h/∂s = F/m does not, so the
//      tire law's shape error would be learned as s, fusion_settings.hpp), from the tire update only (the
//      speed update holds it, step 3); outside: holds. No bound; prior σ initial_scale_std. In steady
//      cornering s and k explain one ay together: their sum is what the data sees, the prior splits it.
//   µ  peak friction: learns where ρ ≥ friction_utilisation (the brush law is nearly linear below it
//      and µ invisible); outside: holds. Bounds [min_friction, max_friction] and µ̂ ≥ |a_m|/g always (the
//      tires delivered the measured acceleration; Rajamani, "Vehicle Dynamics and Control", 2nd ed.,
//      Springer 2012, §14): at a held µ̂ too, since a measured acceleration is a fact, not an excitation.
//   b  ay bias: learns at every step (a straight shows it alone: ay,m = b there; in a corner it is one
//      of b, s, k); random walk bias_random_walk_mps2_sqrt_s. No bound; prior σ initial_bias_std_mps2.
//   g_y road's lateral gravity: off by default (prior σ and walk 0): on a straight it is b's twin
//      (ay,m − b against g_y in vy' only), and nothing shipped tells them apart.
//   Measured sensor noise (step 1b): always on; it follows the signals, not an excitation.
//   The drift the gates prevent (configs/generalization/invariants.json): over 20 s of straight road k̂
//   moved 0.07-0.47 without them; with them k̂, ŝ, µ̂ move < 1e-3 and b̂ < 0.05 m/s².
// Record: the speed and the tire (lateral_accel_mps2, S2 with the adapted R2) innovations, the speed
// update's gain column (vx, vy), P's (vx, vy) block, σβ from it by the delta method (signals.hpp), and
// the internal states k̂, µ̂, b̂, ŝ, g_y, Σε (fusion_internal_states).
#include <string_view>

#include "sideslip/estimators/consistency_monitor.hpp"
#include "sideslip/estimators/difference_noise_estimator.hpp"
#include "sideslip/estimators/estimator.hpp"
#include "sideslip/estimators/estimator_settings.hpp"
#include "sideslip/estimators/fusion_model.hpp"
#include "sideslip/estimators/fusion_settings.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip {

// σ0² + (σsat ρ²)², the tire-model variance at utilisation ρ (m/s²)².
double tire_model_variance_mps2(const FusionSettings& settings, double utilisation);
// N = round(consistency_window_s / T), kept in [10, ConsistencyMonitor::kMaxWindowSteps].
std::size_t monitor_window_steps(const FusionSettings& settings, double period_s);
// (σ̂² − σ_ref²) · clamp((σ̂²/σ_ref² − 1)/(κ − 1), 0, 1): the measured variance beyond the model's, all
// of it beyond κ σ_ref², little of it where σ̂² scatters around σ_ref² (fusion_ekf.cpp, step 1b).
double measured_excess_variance(double reference, double measured, double threshold);
// T / input_noise_window_s, at most 1: the weight of one sample in the measured sensor noise.
double noise_weight(const FusionSettings& settings, double period_s);

// The internal states of fusion's records (Estimate::states): k̂, µ̂, b̂, ŝ, g_y and the monitor's sum.
std::span<const InternalState> fusion_internal_states();

class FusionEkf final : public Estimator {
 public:
  // Throws InputError naming the setting ("fusion.tire_model_noise_mps2: must be > 0") or vehicle key.
  FusionEkf(const VehicleParams& vehicle, const EstimatorSettings& settings, const FusionSettings& fusion);

  std::string_view id() const override { return "fusion"; }
  void reset(const Measurement& first) override;
  // The steered wheels' share of the speed (fusion_model.hpp, h1), unless `steered_wheel_speed` is off.
  void describe_speed(const SpeedSensor& sensor) override;
  Estimate step(const Measurement& m) override;
  RecordLayout record_layout() const override {
    return {.innovations = {true, true, false}, .states = fusion_internal_states()};
  }

  // The full filter state after the last step (diagnostics and tests): x̂_k, P_k.
  const fusion::State& state() const { return posterior_state_; }
  const fusion::Covariance& covariance() const { return posterior_covariance_; }

 private:
  // One scalar update of the step as the record shows it: ν (NaN: not formed), S, S positive and finite,
  // applied (not when S was bad, nor when a reset discarded it), and its gain K (0 when not applied).
  struct FusedMeasurement {
    double innovation = Estimate::kNaN;
    double variance = 0.0;
    bool valid = false;
    bool applied = false;
    fusion::State gain = fusion::State::Zero();
    fusion::State full_gain = fusion::State::Zero();  // P Hᵀ / S: the gain had no state been held
  };
  // The steps of step(), numbered as in the header comment above.
  // Step 1b: Q and ay's excess variance this step from the measured sensor noise.
  void measure_input_noise(const Measurement& m);
  // Step 2: the record below the minimum speed (β̂ = 0, v̄x = vx,t, the rest and M held).
  Estimate hold_at_low_speed(const Measurement& m);
  // Step 3: the speed update of x, P.
  FusedMeasurement update_speed(fusion::State& x, fusion::Covariance& p, const Measurement& m) const;
  // Step 4: the tire update of x, P (the excitation gates' mask, the projections of µ̂ and k̂).
  FusedMeasurement update_tire(fusion::State& x, fusion::Covariance& p, const Measurement& m);
  // Between steps 4 and 4b: x or P not finite, the filter restarts (reset) and the record is a fault.
  Estimate restart_after_breakdown(const Measurement& m);
  // Step 4b: ε into the consistency monitor; true when it, or P's health, said diverged and x, P restarted.
  bool restart_if_diverged(fusion::State& x, fusion::Covariance& p, const Measurement& m,
                           const FusedMeasurement& tire);
  // Step 5: β̂, v̂, σβ (delta method on P's (vx, vy) block), the gates, the innovation slots, the speed
  // update's gain, the states.
  void fill_record(Estimate& out, const fusion::State& x, const fusion::Covariance& p,
                   const FusedMeasurement& speed, const FusedMeasurement& tire) const;
  void fill_states(Estimate& out) const;
  // Step 6: x̄, M of the next step from x̂, P with this step's inputs.
  void predict(const fusion::State& x, const fusion::Covariance& p, const Measurement& m,
               const FusedMeasurement& tire);
  // 1 per state the tire update may move this step, 0 per held state (the excitation gates).
  fusion::State excited_states(const fusion::LateralPrediction& lateral, const Measurement& m) const;
  fusion::State unexcited_states() const;  // the mask where no tire update is formed
  double measured_excess(double reference, double measured) const {
    return measured_excess_variance(reference, measured, fusion_.input_noise_threshold);
  }
  EstimatorSettings settings_;
  FusionSettings fusion_;
  fusion::FusionModel model_;
  Eigen::Vector3d nominal_input_noise_;                // diag of Q from the settings: σr², σa², σa²
  Eigen::Vector3d input_noise_;                        // diag of Q this step (measured_input_noise)
  fusion::State learns_ = fusion::State::Ones();       // this step's gate mask (excited_states)
  double speed_steered_share_ = 0.0;                   // w of h1 (describe_speed)
  double ay_excess_noise_ = 0.0;                       // measured ay,m variance beyond the model's, (m/s²)²
  fusion::State prior_state_ = fusion::State::Zero();  // x̄_k
  fusion::Covariance prior_covariance_ = fusion::Covariance::Zero();      // M_k
  fusion::State posterior_state_ = fusion::State::Zero();                 // x̂_k
  fusion::Covariance posterior_covariance_ = fusion::Covariance::Zero();  // P_k
  ConsistencyMonitor monitor_;
  DifferenceNoiseEstimator yaw_rate_noise_;                             // σ̂r² of r_m
  DifferenceNoiseEstimator ax_noise_;                                   // σ̂ax² of ax,m
  DifferenceNoiseEstimator ay_noise_;                                   // σ̂ay² of ay,m
  fusion::Covariance initial_covariance_ = fusion::Covariance::Zero();  // P0, the reset's covariance
  fusion::State max_variance_ = fusion::State::Zero();                  // health bound of diag(P)
  fusion::State walk_variance_per_s_ = fusion::State::Zero();           // σw² per second, each slow state
  Estimate last_{};
};

}  // namespace sideslip
