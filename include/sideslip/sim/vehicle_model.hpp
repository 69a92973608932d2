#pragma once
// The reference vehicle: a two-track body (vx, vy, r) with roll and pitch of the sprung mass, four
// wheel-spin degrees of freedom and combined-slip Magic Formula tires. Yaw-frame equations (ISO 8855,
// x forward, y left, z up; Gillespie, "Fundamentals of Vehicle Dynamics" 1992, ch. 6 and 8; Milliken &
// Milliken, "Race Car Vehicle Dynamics" 1995, ch. 18 for the load transfer):
//   m (v̇x − r vy) = Σ Fx − ½ ρ CdA vx|vx|,   m (v̇y + r vx) = Σ Fy,   Iz ṙ = Σ (xi Fy,i − yi Fx,i)
//   (Ixs + ms h'²) φ̈ = ms h' (ay cos φ + g sin φ) − Kφ φ − Dφ φ̇          (roll, > 0 left side up)
//   (Iys + ms hp²) θ̈ = ms hp (−ax cos θ + g sin θ) − Kθ θ − Dθ θ̇         (pitch, > 0 nose down)
//   Jw ω̇i = Tdrive,i − Tbrake,i s(ωi) − Fx,i rw − fr Fz,i rw s(ωi)          (s: smooth sign)
// Wheel loads: static + longitudinal transfer m h ax/L + per-axle lateral transfer
//   ΔFz,i = (Kφi φ + Dφi φ̇ + ms,i ay hrc,i + mu,i ay rw) / t,
// with ax, ay seen through a first-order lag (the load_transfer_lag_s states) so that the loads never
// form an algebraic loop with the forces they produce.
// Road bank θb (VehicleInputs::road_bank_rad; ISO 8855 sense, like roll: θb > 0 is a positive rotation of
// the road plane about the course's x axis, left side up; docs/simulator.md): gravity has the in-plane
// component g_road = (0, −g sin θb) in course axes, i.e. (−g sin θb sin ψ, −g sin θb cos ψ) in vehicle
// axes, which adds to Σ F / m in the planar equations, and the normal component g cos θb that carries
// the loads. Load transfer, roll and pitch are driven by the specific force f = Σ F_tire / m = a − g_road
// (what an accelerometer in the road plane reads), not by the kinematic a = (v̇x − r vy, v̇y + r vx).
// Simplifications (docs/simulator.md): the roll and pitch inertia reactions are not fed back into the
// planar equations, parallel steer (no Ackermann), no compliance steer, camber or aligning moment; the
// bank tilts the road plane as a whole (no vertical curvature, the vehicle stays in the road plane).
#include <array>
#include <cstddef>

#include "sideslip/signals.hpp"
#include "sideslip/sim/sim_vehicle.hpp"
#include "sideslip/sim/tire.hpp"

namespace sideslip::sim {

// Named indices of the state vector.
enum StateIndex : std::size_t {
  kPosX = 0,  // X of the CG, earth frame (m)
  kPosY,      // Y of the CG (m)
  kYaw,       // ψ (rad)
  kVx,        // CG velocity, vehicle axes (m/s)
  kVy,
  kYawRate,  // r (rad/s)
  kRoll,     // φ (rad)
  kRollRate,
  kPitch,  // θ (rad)
  kPitchRate,
  kSpinFrontLeft,  // wheel spin ω (rad/s), order as sideslip::Wheel
  kSpinFrontRight,
  kSpinRearLeft,
  kSpinRearRight,
  kAxLagged,  // specific force fx, fy (= ax, ay on a level road) through the load-transfer lag (m/s²)
  kAyLagged,
  kDistance,  // distance travelled by the CG (m)
  kStateSize
};

using VehicleState = std::array<double, kStateSize>;

// Inputs held over one integration step.
struct VehicleInputs {
  double steer_front_rad = 0.0;             // road-wheel angle of both front wheels
  std::array<double, 4> drive_torque_nm{};  // at each wheel, indexed by Wheel
  std::array<double, 4> brake_torque_nm{};  // magnitudes ≥ 0
  std::array<double, 4> road_mu{};          // friction under each wheel
  double road_bank_rad = 0.0;               // θb, > 0 left side up (ISO 8855 sense of a roll)
};

// Everything the model computes at one state, for the derivative and for the output.
struct VehicleOutputs {
  VehicleState derivative{};
  double ax_mps2 = 0.0;  // CG acceleration in the yaw frame: v̇x − r vy
  double ay_mps2 = 0.0;  // v̇y + r vx
  // Specific force Σ F_tire / m − drag (road plane, vehicle axes): a − g_road; equals ax, ay on a level road.
  double specific_force_x_mps2 = 0.0;
  double specific_force_y_mps2 = 0.0;
  std::array<double, 4> load_n{};
  std::array<double, 4> slip_angle_rad{};
  std::array<double, 4> slip_ratio{};
  std::array<double, 4> force_x_n{};  // wheel frame
  std::array<double, 4> force_y_n{};
};

class VehicleModel {
 public:
  explicit VehicleModel(const SimVehicle& vehicle);

  void evaluate(const VehicleState& x, const VehicleInputs& u, VehicleOutputs& out) const;
  // One classical Runge-Kutta 4 step of length dt with the inputs held.
  // `at_start` (optional) receives the outputs at the step's start state (RK4's first stage), for free.
  void step_rk4(VehicleState& x, const VehicleInputs& u, double dt_s,
                VehicleOutputs* at_start = nullptr) const;

  // The state of steady straight running at speed v with the given wheel drive torques: each wheel
  // spins at the slip that balances its torque against rolling resistance (linear slip range, static
  // loads, body level). Without torques the wheels roll freely.
  VehicleState straight_running_state(double speed_mps, const VehicleInputs& torques = {}) const;

  // Wheel-centre position in vehicle axes.
  double wheel_x_m(std::size_t wheel) const { return wheel_x_[wheel]; }
  double wheel_y_m(std::size_t wheel) const { return wheel_y_[wheel]; }
  const Tire& tire() const { return tire_; }  // the front wheels' (the rear's too unless rear_tire.separate)
  const Tire& tire_of(std::size_t wheel) const {
    return wheel == kRearLeft || wheel == kRearRight ? rear_tire_ : tire_;
  }
  double roll_arm_m() const { return roll_arm_m_; }    // h': sprung CG above the roll axis
  double pitch_arm_m() const { return pitch_arm_m_; }  // hp: sprung CG above the pitch centre
  double roll_inertia_axis_kgm2() const { return roll_inertia_axis_kgm2_; }    // Ixs + ms h'²
  double pitch_inertia_axis_kgm2() const { return pitch_inertia_axis_kgm2_; }  // Iys + ms hp²
  const SimVehicle& vehicle() const { return vehicle_; }

  // Axle cornering stiffness of the simulator's own tires at the given per-tire load.
  double axle_cornering_stiffness_n_per_rad(double load_per_tire_n) const {
    return 2.0 * tire_.cornering_stiffness_n_per_rad(load_per_tire_n);
  }
  // The resistance force (N) of drag plus rolling resistance at speed v on a level road.
  double resistance_force_n(double speed_mps) const;
  // m + Σ Jw / rw²: the mass the longitudinal forces accelerate when the wheels roll freely.
  double equivalent_mass_kg() const;

 private:
  SimVehicle vehicle_;
  Tire tire_;
  Tire rear_tire_;
  std::array<double, 4> wheel_x_{}, wheel_y_{};
  double static_load_front_n_, static_load_rear_n_;
  double sprung_share_front_;       // ms,f / ms
  double roll_arm_m_;               // h': sprung CG above the roll axis
  double pitch_arm_m_;              // hp: sprung CG above the pitch centre
  double roll_inertia_axis_kgm2_;   // Ixs + ms h'²
  double pitch_inertia_axis_kgm2_;  // Iys + ms hp²
};

// Spin-rate scale of the smooth sign that replaces sign(ω) in brakes and rolling resistance: large
// enough to keep a locked wheel stable in RK4 at 1 ms, small against rolling wheels (≈ 50 rad/s).
inline constexpr double kSpinSignScale_rad_s = 1.0;
// Speed below which slips are computed against this floor instead of the wheel's own speed.
inline constexpr double kSlipSpeedFloor_mps = 1.0;

}  // namespace sideslip::sim
