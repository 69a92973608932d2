#pragma once
// The process and measurement models of the fusion EKF (fusion_ekf.hpp), kept apart from the filter so
// that tests can check them (Jacobians against differences, consistency of generated data).
//
// State x = [vx, vy, b, s, µ, k, g_y]: CG velocity in vehicle axes (m/s), lateral accelerometer bias b (m/s²:
// a sensor offset, in both equations below), lateral accelerometer scale error s (1: the gravity component of
// body roll, g sin φ ≈ g k_φ ay in steady cornering, reads as a scale on ay). The sensor reads
//   ay,m = (1 + s) ay + b + n_ay
// (s multiplies the true ay, which the pseudo-measurement takes from the tire model, never the noisy
// reading itself: regressing ay,m on ay,m would pull s towards 1.) µ is the tire-road friction of the
// brush law (Grip et al. 2009 adapt it likewise): unobservable in the linear range, where it does not
// matter, and observed as the tires approach saturation, where the nominal model is wrong on low µ.
// k (1) scales both axles' cornering stiffness in the tire law, C_eff = k C: the vehicle file's Cf, Cr
// are the user's best guess, and a tire model that trusts them exactly maps a 30 % stiffness error
// straight into vy. Online adaptation of the cornering stiffness beside the sideslip, as in
// Sierra, Tseng, Jain & Peng, "Cornering stiffness estimation based on vehicle lateral dynamics",
// Vehicle System Dynamics 44(sup1), 2006, and Baffet, Charara & Lechner, "Estimation of vehicle
// sideslip, tire force and wheel cornering stiffness", Control Engineering Practice 17(11), 2009 (a
// random-walk stiffness state in the observer). k acts in the linear range (∂Fy/∂C is largest at small
// slip, brush_tire.hpp) and µ near the limit (∂Fy/∂F_max is 0 at small slip), so the two do not trade.
// g_y (m/s²) is gravity's component in the road plane along the vehicle's y axis (g sin θ on a bank θ):
// a real force the tires balance, which an accelerometer does not sense (it reads specific force, the
// tire forces over m), so it enters the kinematics and not the tire pseudo-measurement. The bank as a
// disturbance of the kinematic lateral model, estimated beside the states: Ryu & Gerdes, "Estimation of
// vehicle roll and road bank angle", ACC 2004; Kim, Lee & Choi, Proc. IMechE D 226(6), 2012.
// Inputs: the measurement (r_m, ax,m, ay,m, δ, vx,t); noise w = [n_r, n_ax, n_ay] as the paper's eq (12).
//
// Process, kinematic (paper eqs 6 and 13, forward rectangular rule at T as eqs 18-20):
//   vx' = vx + T (ax,m + r_m vy)                 − T vy n_r − T n_ax
//   vy' = vy + T ((ay,m − b)/(1 + s) + g_y − r_m vx)   + T vx n_r − T n_ay/(1 + s)
//   b'  = b + w_b,   s' = s + w_s,   µ' = µ + w_µ,   k' = k + w_k,   g_y' = g_y + w_g  (random walks)
// Tire-model pseudo-measurement (Grip et al., IEEE CSM 29(5) 2009, eq. "ay = (Fyf cos δ + Fyr)/m"):
//   ay,m = h(x) + v_tire,  h(x) = (1 + s) (Fyf(αf) cos δ + Fyr(αr)) / m + b
//   αf = atan((vy + a r)/vx) − δ,  αr = atan((vy − b_r r)/vx)   (ISO, docs/paper_equations.md "Conventions")
//   Fy: brush law (brush_tire.hpp) with the axle stiffness k C and F_max = µ F_z,static.
//   ∂h/∂k = (1 + s) (C_f ∂Fyf/∂C cos δ + C_r ∂Fyr/∂C) / m,  ∂h/∂µ = (1 + s) (F_zf ∂Fyf/∂F_max cos δ + …) / m.
// Speed measurement: the mean rolling speed of the wheels the run's speed averages (SpeedSensor), a share
// w of them steered by δ. A free-rolling wheel turns at its centre's velocity along its heading, for a
// wheel at (x_i, y_i) from the CG (vx − r y_i) cos δ_i + (vy + r x_i) sin δ_i (the wheel ground-contact
// velocities of Kiencke & Nielsen, "Automotive Control Systems", 2nd ed., Springer 2005); for a left/right
// pair at one δ the track terms cancel, so
//   vx,t = h1(x) + v_speed,  h1(x) = (1 − w) vx + w (vx cos δ + (vy + a r) sin δ)
// (w = 0: H1 = [1 0 …], the paper's eq 15). On a four-wheel mean at 15° of sideslip and 3.4° of road-wheel
// angle the steered term is −0.2 m/s: taken as vx, it bent v̂y through vx' = ax + r vy.
// µ and k are kept inside their ranges by the filter (a projection after each update).
#include <Eigen/Core>

#include "sideslip/signals.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip::fusion {

// Named state indices (int: Eigen's sizes and indices), kStateSize the count.
enum StateIndex : int { kVx, kVy, kAyBias, kAyScale, kFriction, kCorneringScale, kRoadGravity, kStateSize };

// Named indices of the input noise w, kInputNoiseSize the count.
enum InputNoiseIndex : int { kYawRateNoise, kAxNoise, kAyNoise, kInputNoiseSize };

using State = Eigen::Matrix<double, kStateSize, 1>;
using Covariance = Eigen::Matrix<double, kStateSize, kStateSize>;
using NoiseInput = Eigen::Matrix<double, kStateSize, kInputNoiseSize>;
using MeasurementRow = Eigen::Matrix<double, 1, kStateSize>;

// h(x), its Jacobian H and the largest axle utilisation ρ = |Fy|/F_max, for one measurement.
struct LateralPrediction {
  double ay_mps2 = 0.0;
  MeasurementRow jacobian = MeasurementRow::Zero();
  double utilisation = 0.0;
};

// h1(x) and H1 = ∂h1/∂x.
struct SpeedPrediction {
  double speed_mps = 0.0;
  MeasurementRow jacobian = MeasurementRow::Zero();
};

class FusionModel {
 public:
  explicit FusionModel(const VehicleParams& vehicle);

  // f(x, u): the noise-free process step.
  State predict(const State& x, const Measurement& m, double period_s) const;
  // F = ∂f/∂x.
  Covariance transition_jacobian(const State& x, const Measurement& m, double period_s) const;
  // Γ1 = ∂f/∂w, evaluated at x.
  NoiseInput noise_input(const State& x, double period_s) const;
  // h(x) and H = ∂h/∂x. Requires x(kVx) > 0 (callers guard low speed).
  LateralPrediction lateral_accel(const State& x, const Measurement& m) const;
  // h1(x), H1 for a speed signal with steered share w (SpeedSensor::steered_share).
  SpeedPrediction wheel_speed(const State& x, const Measurement& m, double steered_share) const;
  // The dynamic (steady-state linear bicycle) solution for vy from one measurement, the filter's restart
  // point after a reset: m ay = −Cf ((vy + a r)/vx − δ) − Cr (vy − b r)/vx solved for vy,
  //   vy = (vx (Cf δ − m ay,m) − (Cf a − Cr b) r) / (Cf + Cr)   (small angles, cos δ ≈ 1; Aoki's model).
  double linear_lateral_velocity_mps(const Measurement& m, double vx_mps) const;
  // The tire part (Fyf cos δ + Fyr)/m alone, m/s² (used by tests to generate consistent data).
  double tire_lateral_accel_mps2(double vx_mps, double vy_mps, double yaw_rate_rad_s, double steer_rad,
                                 double friction, double cornering_scale = 1.0) const;

 private:
  double mass_kg_;
  double front_m_;
  double rear_m_;
  double stiffness_front_n_per_rad_;
  double stiffness_rear_n_per_rad_;
  double load_front_n_;  // static axle loads F_z
  double load_rear_n_;
};

}  // namespace sideslip::fusion
