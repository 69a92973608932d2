#pragma once
// Parameters of the paper's three estimators, SI units, defaults from docs/paper_equations.md
// (marks there: [A] an assumption the paper leaves open, [C] a correction of the printed equations).
#include <map>
#include <numbers>
#include <string>

#include "sideslip/estimators/external_settings.hpp"
#include "sideslip/estimators/fusion_settings.hpp"

namespace sideslip {

struct AokiSettings {
  // general: exact pole placement for unequal axle stiffnesses [C]; printed: eq (5) as printed,
  // Cαf read per tire (axle stiffness 2Cαf).
  enum class Gain { kGeneral, kPrinted };
  Gain gain = Gain::kGeneral;
  double pole1_per_s = -10.0;  // λ1 [A]
  double pole2_per_s = -12.0;  // λ2 [A]
  double min_speed_mps = 3.0;  // below this the model (1/vx terms) is meaningless: hold the estimate
};

struct FwSettings {
  double alpha = 1.0;  // eq (9) corrected: L = [2α|r|; (α²−1) r], double pole at −α|r| [A: α = 1]
};

struct EkfSettings {
  // current_estimator: the two-step form of Franklin, Powell & Workman (default);
  // literal: eq (21) as printed, one predictor equation with gain L_k.
  enum class Form { kCurrentEstimator, kLiteral };
  // physical: Γ1 = [−vy T, −T, 0; vx T, 0, −T] [C]; printed: vx and vy swapped as in eq (20).
  enum class Gamma1 { kPhysical, kPrinted };
  Form form = Form::kCurrentEstimator;
  Gamma1 gamma1 = Gamma1::kPhysical;
  double yaw_rate_noise_rad_s = 0.2 * std::numbers::pi / 180.0;  // σr in Q
  double accel_noise_mps2 = 0.06;                                // σa in Q (both axes)
  double speed_noise_mps = 0.1;                                  // σv, R = σv² [A]
  double initial_vx_std_mps = 0.1;                               // P0 = diag(σ0x², σ0y²) [A]
  double initial_vy_std_mps = 0.1;
};

struct EstimatorSettings {
  double period_s = 0.04;                  // T, the paper's sample period
  double yaw_rate_threshold_rad_s = 0.02;  // r_th, the low-yaw gate of F&W and the EKF [A]
  double min_speed_mps = 1.0;              // below this β = vy/vx is not formed: β̂ = 0, vy held
  // What v̂x does while the low-yaw gate is active (F&W and EKF) [A]: kinematic = keeps its kinematic
  // equation without measurement update (the literal reading, default); measured = v̂x = vx,m.
  enum class GatedSpeed { kKinematic, kMeasured };
  GatedSpeed gated_speed = GatedSpeed::kKinematic;
  AokiSettings aoki;
  FwSettings fw;
  EkfSettings ekf;
  FusionSettings fusion;  // beyond the paper (issue 8), fusion_settings.hpp
  // Estimators the user brings, by id (issue 14, external_settings.hpp).
  std::map<std::string, ExternalEstimatorSettings> external;
  std::map<std::string, RecordedEstimatorSettings> recorded;
};

}  // namespace sideslip
