#include "sideslip/sim/sim_vehicle.hpp"

#include <fmt/format.h>

#include <cmath>

#include "sideslip/error.hpp"
#include "sideslip/units.hpp"

namespace sideslip::sim {

double SimVehicle::sprung_cg_height_m() const {
  return (nominal.mass_kg * nominal.cg_height_m - unsprung_mass_kg() * nominal.wheel_radius_m) /
         sprung_mass_kg;
}

double SimVehicle::roll_axis_height_m() const {
  return roll_centre_height_front_m * nominal.cg_to_rear_axle_m / wheelbase_m() +
         roll_centre_height_rear_m * nominal.cg_to_front_axle_m / wheelbase_m();
}

double SimVehicle::static_load_front_n() const {
  return 0.5 * nominal.mass_kg * units::kStandardGravity_mps2 * nominal.cg_to_rear_axle_m / wheelbase_m();
}

double SimVehicle::static_load_rear_n() const {
  return 0.5 * nominal.mass_kg * units::kStandardGravity_mps2 * nominal.cg_to_front_axle_m / wheelbase_m();
}

// Fits c1, c2 of Kα = c1 sin(2 atan(Fz/c2)) = c1 · 2q/(1+q²), q = Fz/c2, through the two static points.
// With z = 1/c2², K_f/K_r = R and F_f/F_r = ρ: R (1 + F_f² z) = ρ (1 + F_r² z).
TireParams SimVehicle::rear_tire_params() const {
  TireParams rear = tire;
  if (rear_tire.separate) {
    rear.cornering_stiffness_c1_n_per_rad = rear_tire.cornering_stiffness_c1_n_per_rad;
    rear.shape_lateral = rear_tire.shape_lateral;
    rear.curvature_lateral = rear_tire.curvature_lateral;
  }
  return rear;
}

void fit_cornering_stiffness(SimVehicle& v, const std::string& source) {
  const double load_f = v.static_load_front_n(), load_r = v.static_load_rear_n();
  const double k_f = 0.5 * v.nominal.cornering_stiffness_front_n_per_rad;
  const double k_r = 0.5 * v.nominal.cornering_stiffness_rear_n_per_rad;
  // c1 of the curve c1 · 2q/(1+q²) through (Fz, K) for a given c2.
  const auto c1_through = [](double k, double load, double c2) {
    const double q = load / c2;
    return k * (1.0 + q * q) / (2.0 * q);
  };
  if (v.rear_tire.separate) {
    const double c2 = v.tire.cornering_stiffness_c2_n;
    const double fitted_f = v.rear_tire.axle_stiffness_front_n_per_rad;
    const double fitted_r = v.rear_tire.axle_stiffness_rear_n_per_rad;
    v.tire.cornering_stiffness_c1_n_per_rad = c1_through(fitted_f > 0.0 ? 0.5 * fitted_f : k_f, load_f, c2);
    v.rear_tire.cornering_stiffness_c1_n_per_rad =
        c1_through(fitted_r > 0.0 ? 0.5 * fitted_r : k_r, load_r, c2);
    return;
  }
  const double ratio_k = k_f / k_r, ratio_load = load_f / load_r;
  const double z = (ratio_load - ratio_k) / (ratio_k * load_f * load_f - ratio_load * load_r * load_r);
  if (!(z > 0.0) || !std::isfinite(z)) {
    throw InputError(fmt::format(
        "{}: cornering stiffnesses {} / {} N/rad at static loads {:.0f} / {:.0f} N per tire: no curve "
        "c1 sin(2 atan(Fz/c2)) with one tire on both axles passes through both (per-load stiffness must "
        "not grow with load)",
        source, 2 * k_f, 2 * k_r, load_f, load_r));
  }
  const double c2 = 1.0 / std::sqrt(z);
  const double q = load_f / c2;
  v.tire.cornering_stiffness_c2_n = c2;
  v.tire.cornering_stiffness_c1_n_per_rad = k_f * (1.0 + q * q) / (2.0 * q);
}

}  // namespace sideslip::sim
