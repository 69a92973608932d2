#include "sideslip/sim/vehicle_model.hpp"

#include <algorithm>
#include <cmath>

#include "sideslip/units.hpp"

namespace sideslip::sim {
namespace {

constexpr double kG = units::kStandardGravity_mps2;

bool is_front(std::size_t w) { return w == kFrontLeft || w == kFrontRight; }
bool is_left(std::size_t w) { return w == kFrontLeft || w == kRearLeft; }

// sign(x) smoothed over |x| ≲ scale: x / sqrt(x² + scale²) (cheaper than tanh, same role).
double smooth_sign(double x, double scale) { return x / std::sqrt(x * x + scale * scale); }

}  // namespace

VehicleModel::VehicleModel(const SimVehicle& vehicle)
    : vehicle_(vehicle), tire_(vehicle.tire), rear_tire_(vehicle.rear_tire_params()) {
  const VehicleParams& p = vehicle_.nominal;
  const double half_track = 0.5 * p.track_width_m;
  for (std::size_t w = 0; w < 4; ++w) {
    wheel_x_[w] = is_front(w) ? p.cg_to_front_axle_m : -p.cg_to_rear_axle_m;
    wheel_y_[w] = is_left(w) ? half_track : -half_track;
  }
  static_load_front_n_ = vehicle_.static_load_front_n();
  static_load_rear_n_ = vehicle_.static_load_rear_n();
  const double wheelbase = vehicle_.wheelbase_m();
  sprung_share_front_ = p.cg_to_rear_axle_m / wheelbase;
  const double hs = vehicle_.sprung_cg_height_m();
  roll_arm_m_ = hs - vehicle_.roll_axis_height_m();
  pitch_arm_m_ = hs - vehicle_.pitch_centre_height_m;
  roll_inertia_axis_kgm2_ = vehicle_.roll_inertia_kgm2 + vehicle_.sprung_mass_kg * roll_arm_m_ * roll_arm_m_;
  pitch_inertia_axis_kgm2_ =
      vehicle_.pitch_inertia_kgm2 + vehicle_.sprung_mass_kg * pitch_arm_m_ * pitch_arm_m_;
}

double VehicleModel::resistance_force_n(double speed_mps) const {
  return 0.5 * vehicle_.air_density_kg_m3 * vehicle_.drag_area_m2 * speed_mps * std::abs(speed_mps) +
         vehicle_.rolling_resistance_coefficient * vehicle_.nominal.mass_kg * kG *
             smooth_sign(speed_mps / vehicle_.nominal.wheel_radius_m, kSpinSignScale_rad_s);  // free rolling
}

double VehicleModel::equivalent_mass_kg() const {
  const double rw = vehicle_.nominal.wheel_radius_m;
  return vehicle_.nominal.mass_kg + 4.0 * vehicle_.wheel_spin_inertia_kgm2 / (rw * rw);
}

VehicleState VehicleModel::straight_running_state(double speed_mps, const VehicleInputs& torques) const {
  VehicleState x{};
  x[kVx] = speed_mps;
  const double rw = vehicle_.nominal.wheel_radius_m;
  for (std::size_t w = 0; w < 4; ++w) {
    // Jw ω̇ = 0: T − Fx rw − fr Fz rw = 0, and Fx = Kκ κ in the linear range.
    const double load = is_front(w) ? static_load_front_n_ : static_load_rear_n_;
    const double force = (torques.drive_torque_nm[w] - torques.brake_torque_nm[w]) / rw -
                         vehicle_.rolling_resistance_coefficient * load;
    const double kappa = force / tire_of(w).slip_stiffness_n(load);
    x[kSpinFrontLeft + w] = speed_mps * (1.0 + kappa) / rw;
  }
  return x;
}

void VehicleModel::evaluate(const VehicleState& x, const VehicleInputs& u, VehicleOutputs& out) const {
  const VehicleParams& p = vehicle_.nominal;
  const double m = p.mass_kg, rw = p.wheel_radius_m, track = p.track_width_m;
  const double vx = x[kVx], vy = x[kVy], r = x[kYawRate];
  const double roll = x[kRoll], roll_rate = x[kRollRate];
  // Bank: gravity's normal part carries the loads; its in-plane part acts in the planar equations.
  // For θb = 0 the factors are exactly 1 and 0, so a level road is bit for bit the model without bank.
  const double bank_cos = std::cos(u.road_bank_rad), bank_sin = std::sin(u.road_bank_rad);
  const double gravity_x = -kG * bank_sin * std::sin(x[kYaw]);
  const double gravity_y = -kG * bank_sin * std::cos(x[kYaw]);
  const double g_normal = kG * bank_cos;

  // Wheel loads (Milliken & Milliken 1995, ch. 18): longitudinal transfer m h ax / L over the axles;
  // lateral transfer per axle through the roll springs and dampers (elastic), the roll centres
  // (geometric) and the unsprung masses.
  const double ax_lt = x[kAxLagged], ay_lt = x[kAyLagged];
  const double long_transfer = m * p.cg_height_m * ax_lt / vehicle_.wheelbase_m();  // per axle
  const double ms = vehicle_.sprung_mass_kg, mu_total = vehicle_.unsprung_mass_kg();
  const double ms_front = ms * sprung_share_front_, ms_rear = ms - ms_front;
  const double lat_front =
      (vehicle_.roll_stiffness_front_nm_per_rad * roll + vehicle_.roll_damping_front_nms_per_rad * roll_rate +
       ms_front * ay_lt * vehicle_.roll_centre_height_front_m + 0.5 * mu_total * ay_lt * rw) /
      track;
  const double lat_rear =
      (vehicle_.roll_stiffness_rear_nm_per_rad * roll + vehicle_.roll_damping_rear_nms_per_rad * roll_rate +
       ms_rear * ay_lt * vehicle_.roll_centre_height_rear_m + 0.5 * mu_total * ay_lt * rw) /
      track;
  // Static loads carry the normal component of gravity, m g cos θb.
  const double load_front = static_load_front_n_ * bank_cos, load_rear = static_load_rear_n_ * bank_cos;
  out.load_n[kFrontLeft] = load_front - 0.5 * long_transfer - lat_front;
  out.load_n[kFrontRight] = load_front - 0.5 * long_transfer + lat_front;
  out.load_n[kRearLeft] = load_rear + 0.5 * long_transfer - lat_rear;
  out.load_n[kRearRight] = load_rear + 0.5 * long_transfer + lat_rear;

  double sum_fx = 0.0, sum_fy = 0.0, yaw_moment = 0.0;
  VehicleState& dx = out.derivative;
  const double cos_steer = std::cos(u.steer_front_rad), sin_steer = std::sin(u.steer_front_rad);
  for (std::size_t w = 0; w < 4; ++w) {
    const double load = std::max(0.0, out.load_n[w]);  // a lifted wheel carries nothing
    out.load_n[w] = load;
    const double c = is_front(w) ? cos_steer : 1.0, s = is_front(w) ? sin_steer : 0.0;
    // Contact-point velocity in vehicle axes, then in the wheel frame.
    const double vx_w = vx - r * wheel_y_[w], vy_w = vy + r * wheel_x_[w];
    const double v_long = vx_w * c + vy_w * s, v_lat = -vx_w * s + vy_w * c;
    const double speed_ref = std::max(std::abs(v_long), kSlipSpeedFloor_mps);
    const double spin = x[kSpinFrontLeft + w];
    const double alpha = std::atan(v_lat / speed_ref);  // ISO slip angle (speed_ref > 0)
    const double kappa = (spin * rw - v_long) / speed_ref;
    const TireForces f = tire_of(w).forces(alpha, kappa, load, u.road_mu[w]);
    out.slip_angle_rad[w] = alpha;
    out.slip_ratio[w] = kappa;
    out.force_x_n[w] = f.longitudinal_n;
    out.force_y_n[w] = f.lateral_n;
    const double fx = f.longitudinal_n * c - f.lateral_n * s, fy = f.longitudinal_n * s + f.lateral_n * c;
    sum_fx += fx;
    sum_fy += fy;
    yaw_moment += wheel_x_[w] * fy - wheel_y_[w] * fx;
    const double spin_sign = smooth_sign(spin, kSpinSignScale_rad_s);
    dx[kSpinFrontLeft + w] =
        (u.drive_torque_nm[w] - u.brake_torque_nm[w] * spin_sign - f.longitudinal_n * rw -
         vehicle_.rolling_resistance_coefficient * load * rw * spin_sign) /
        vehicle_.wheel_spin_inertia_kgm2;
  }
  const double drag = 0.5 * vehicle_.air_density_kg_m3 * vehicle_.drag_area_m2 * vx * std::abs(vx);
  out.specific_force_x_mps2 = (sum_fx - drag) / m;
  out.specific_force_y_mps2 = sum_fy / m;
  // m (v̇x − r vy) = Σ Fx − drag + m gx,road and m (v̇y + r vx) = Σ Fy + m gy,road.
  out.ax_mps2 = out.specific_force_x_mps2 + gravity_x;
  out.ay_mps2 = out.specific_force_y_mps2 + gravity_y;
  const double fx_specific = out.specific_force_x_mps2, fy_specific = out.specific_force_y_mps2;

  const double cos_yaw = std::cos(x[kYaw]), sin_yaw = std::sin(x[kYaw]);
  dx[kPosX] = vx * cos_yaw - vy * sin_yaw;
  dx[kPosY] = vx * sin_yaw + vy * cos_yaw;
  dx[kYaw] = r;
  dx[kVx] = out.ax_mps2 + r * vy;
  dx[kVy] = out.ay_mps2 - r * vx;
  dx[kYawRate] = yaw_moment / p.yaw_inertia_kgm2;

  const double roll_stiffness =
      vehicle_.roll_stiffness_front_nm_per_rad + vehicle_.roll_stiffness_rear_nm_per_rad;
  const double roll_damping =
      vehicle_.roll_damping_front_nms_per_rad + vehicle_.roll_damping_rear_nms_per_rad;
  dx[kRoll] = roll_rate;
  // Roll and pitch of the sprung mass relative to the road: driven by the specific force in the road
  // plane and by the normal gravity g cos θb (on a level road f = a and g cos θb = g).
  dx[kRollRate] = (ms * roll_arm_m_ * (fy_specific * std::cos(roll) + g_normal * std::sin(roll)) -
                   roll_stiffness * roll - roll_damping * roll_rate) /
                  roll_inertia_axis_kgm2_;
  const double pitch = x[kPitch], pitch_rate = x[kPitchRate];
  dx[kPitch] = pitch_rate;
  dx[kPitchRate] =
      (ms * pitch_arm_m_ * (-fx_specific * std::cos(pitch) + g_normal * std::sin(pitch)) -
       vehicle_.pitch_stiffness_nm_per_rad * pitch - vehicle_.pitch_damping_nms_per_rad * pitch_rate) /
      pitch_inertia_axis_kgm2_;
  // The load transfer follows the specific force (the lagged states hold f, = a on a level road).
  dx[kAxLagged] = (fx_specific - ax_lt) / vehicle_.load_transfer_lag_s;
  dx[kAyLagged] = (fy_specific - ay_lt) / vehicle_.load_transfer_lag_s;
  dx[kDistance] = std::sqrt(vx * vx + vy * vy);
}

void VehicleModel::step_rk4(VehicleState& x, const VehicleInputs& u, double dt_s,
                            VehicleOutputs* at_start) const {
  VehicleOutputs o;
  VehicleState k1, k2, k3, k4, tmp;
  evaluate(x, u, o);
  if (at_start != nullptr) *at_start = o;
  k1 = o.derivative;
  for (std::size_t i = 0; i < kStateSize; ++i) tmp[i] = x[i] + 0.5 * dt_s * k1[i];
  evaluate(tmp, u, o);
  k2 = o.derivative;
  for (std::size_t i = 0; i < kStateSize; ++i) tmp[i] = x[i] + 0.5 * dt_s * k2[i];
  evaluate(tmp, u, o);
  k3 = o.derivative;
  for (std::size_t i = 0; i < kStateSize; ++i) tmp[i] = x[i] + dt_s * k3[i];
  evaluate(tmp, u, o);
  k4 = o.derivative;
  for (std::size_t i = 0; i < kStateSize; ++i)
    x[i] += dt_s / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

}  // namespace sideslip::sim
