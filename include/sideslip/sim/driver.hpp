#pragma once
// The closed-loop driver: a multi-point preview steering controller in the spirit of MacAdam's optimal
// preview control (IEEE SMC-11(6), 1981), and a PI speed controller with throttle and brake.
//
// Steering: an internal linear bicycle model (the vehicle's nominal Cf, Cr, m, Iz, a, b at the current
// speed) predicts the lateral position, in the frame of the current heading, at N points over the
// preview time T. With the steering lag δ(t) = δc + (δ0 − δc) e^{−t/τ}, the prediction is affine in the
// command δc: y_k = y_free,k + g_k δc, so the δc minimising Σ_k (e_k − y_k)² over the path offsets e_k
// is δc = Σ g_k (e_k − y_free,k) / Σ g_k² (MacAdam's least-squares preview cost, uniform weights).
// The steering wheel follows the command through the lag τ with angle and rate limits.
#include "sideslip/sim/reference_path.hpp"
#include "sideslip/sim/vehicle_model.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip::sim {

struct PreviewDriverParams {
  double preview_time_s = 1.0;
  int preview_points = 10;
  double lag_s = 0.15;  // driver / steering lag τ
  double max_steering_wheel_rate_rad_s = 0.0;
  double max_steering_wheel_angle_rad = 0.0;
  double prediction_step_s = 0.01;  // Euler step of the internal model
};

class PreviewDriver {
 public:
  PreviewDriver(const PreviewDriverParams& params, const VehicleParams& nominal);
  // The steering-wheel angle command (rad) for the vehicle at state x with road-wheel angle δ0.
  double steering_wheel_command_rad(const VehicleState& x, double road_wheel_angle_rad,
                                    const ReferencePath& path) const;
  // Moves the steering-wheel angle towards the command over dt: first-order lag, rate and angle limits.
  double follow(double steering_wheel_rad, double command_rad, double dt_s) const;
  const PreviewDriverParams& params() const { return params_; }

 private:
  PreviewDriverParams params_;
  VehicleParams nominal_;
};

struct SpeedControllerParams {
  double proportional_gain_per_s = 1.5;  // force = m (Kp e + Ki ∫e) + resistance feed-forward
  double integral_gain_per_s2 = 0.3;
};

// Holds a target speed: positive force demand → drive torque on the driven wheels (equal torque, an open
// differential), negative → brake torque split front/rear by brake_share_front.
class SpeedController {
 public:
  SpeedController(const SpeedControllerParams& params, const VehicleModel& model);
  // Updates the integrator over dt and returns the wheel torques. A target that changes at
  // target_acceleration_mps2 adds the force m·a it needs as a feed-forward (a replayed drive; 0 for a
  // held speed).
  void update(double target_speed_mps, double speed_mps, double dt_s, VehicleInputs& inputs,
              double target_acceleration_mps2 = 0.0);

 private:
  SpeedControllerParams params_;
  const VehicleModel& model_;
  double integral_m_ = 0.0;
};

// Wheel torques for a total drive torque (≥ 0) and a total brake torque (≥ 0), per the drivetrain.
void distribute_torques(const SimVehicle& vehicle, double drive_torque_nm, double brake_torque_nm,
                        VehicleInputs& inputs);

}  // namespace sideslip::sim
