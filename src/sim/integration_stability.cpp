#include "sideslip/sim/integration_stability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "sideslip/sim/simulator.hpp"
#include "sideslip/units.hpp"

namespace sideslip::sim {
namespace {

// The roots of λ² + c λ + k = 0 (c = damping / inertia, k = net stiffness / inertia).
std::pair<std::complex<double>, std::complex<double>> second_order_roots(double c, double k) {
  const std::complex<double> root = std::sqrt(std::complex<double>(c * c - 4.0 * k, 0.0));
  return {0.5 * (-c + root), 0.5 * (-c - root)};
}

bool stable(std::complex<double> eigenvalue, double step_s) {
  return std::abs(rk4_stability_function(eigenvalue * step_s)) <= 1.0 + 1e-12;
}

}  // namespace

std::complex<double> rk4_stability_function(std::complex<double> z) {
  return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));  // Horner form of R(z)
}

std::vector<LinearMode> straight_running_modes(const VehicleModel& model, double speed_mps, double max_mu) {
  const SimVehicle& vehicle = model.vehicle();
  std::vector<LinearMode> modes;
  const double rw = vehicle.nominal.wheel_radius_m;
  const double load_n = std::max(vehicle.static_load_front_n(), vehicle.static_load_rear_n());
  const double slip_stiffness_n = model.tire().slip_stiffness_n(load_n, max_mu);
  modes.push_back({"wheel spin", "simulation.wheel_spin_inertia_kgm2, simulation.tire.slip_stiffness_per_load",
                   -slip_stiffness_n * rw * rw / (vehicle.wheel_spin_inertia_kgm2 * speed_mps)});
  const double g = units::kStandardGravity_mps2;
  const double ms = vehicle.sprung_mass_kg;
  const double roll_inertia = model.roll_inertia_axis_kgm2();
  const auto roll = second_order_roots(
      (vehicle.roll_damping_front_nms_per_rad + vehicle.roll_damping_rear_nms_per_rad) / roll_inertia,
      (vehicle.roll_stiffness_front_nm_per_rad + vehicle.roll_stiffness_rear_nm_per_rad -
       ms * model.roll_arm_m() * g) /
          roll_inertia);
  const std::string roll_keys =
      "simulation.suspension.roll_stiffness_*, roll_damping_*, simulation.roll_inertia_kgm2";
  modes.push_back({"roll", roll_keys, roll.first});
  modes.push_back({"roll", roll_keys, roll.second});
  const double pitch_inertia = model.pitch_inertia_axis_kgm2();
  const auto pitch = second_order_roots(
      vehicle.pitch_damping_nms_per_rad / pitch_inertia,
      (vehicle.pitch_stiffness_nm_per_rad - ms * model.pitch_arm_m() * g) / pitch_inertia);
  const std::string pitch_keys =
      "simulation.suspension.pitch_stiffness_nm_per_rad, pitch_damping_nms_per_rad, "
      "simulation.pitch_inertia_kgm2";
  modes.push_back({"pitch", pitch_keys, pitch.first});
  modes.push_back({"pitch", pitch_keys, pitch.second});
  modes.push_back({"load transfer", "simulation.suspension.load_transfer_lag_s",
                   -1.0 / vehicle.load_transfer_lag_s});
  return modes;
}

double longest_stable_step_s(std::complex<double> eigenvalue, double upper_bound_s) {
  if (stable(eigenvalue, upper_bound_s)) return upper_bound_s;
  double lo = 0.0, hi = upper_bound_s;
  while (hi - lo > 1e-3 * hi) {
    const double mid = 0.5 * (lo + hi);
    (stable(eigenvalue, mid) ? lo : hi) = mid;
  }
  return lo;
}

double suggested_step_s(double longest_stable_s, const std::vector<double>& multiples) {
  for (int exponent = static_cast<int>(std::floor(std::log10(longest_stable_s))); exponent >= -5; --exponent) {
    for (const double mantissa : {5.0, 2.5, 2.0, 1.0}) {
      const double step = mantissa * std::pow(10.0, exponent);
      if (step > longest_stable_s || step < kMinIntegrationStep_s * (1.0 - 1e-9)) continue;
      const bool divides = std::all_of(multiples.begin(), multiples.end(), [&](double m) {
        const double n = m / step;
        return n >= 1.0 - 1e-9 && std::abs(n - std::round(n)) <= 1e-9 * n;
      });
      if (divides) return step;
    }
  }
  return 0.0;
}

std::string integration_stability_problem(const VehicleModel& model, double speed_mps, double max_mu,
                                          double step_s, const std::vector<double>& multiples) {
  const LinearMode* fastest = nullptr;
  double longest = step_s;
  const std::vector<LinearMode> modes = straight_running_modes(model, speed_mps, max_mu);
  for (const LinearMode& mode : modes) {
    // A mode growing in the model itself (Re λ > 0) is physics, not the integrator's; the joint checks
    // of the vehicle file exclude it (config/physical_range.hpp).
    if (mode.eigenvalue.real() > 0.0) continue;
    const double mode_step = longest_stable_step_s(mode.eigenvalue, step_s);
    if (mode_step < longest) {
      longest = mode_step;
      fastest = &mode;
    }
  }
  if (fastest == nullptr) return "";
  const std::complex<double> l = fastest->eigenvalue;
  const std::string eigenvalue =
      l.imag() == 0.0 ? fmt::format("{:.4g}", l.real())
                      : fmt::format("{:.4g} {} {:.4g}i", l.real(), l.imag() < 0.0 ? "-" : "+", std::abs(l.imag()));
  const double suggestion = suggested_step_s(longest, multiples);
  const std::string advice =
      suggestion > 0.0
          ? fmt::format("use {:g} s (--integration-step-s, simulate.integration_step_s) or check those keys",
                        suggestion)
          : fmt::format("no step of at least {:g} s is stable; check those keys", kMinIntegrationStep_s);
  return fmt::format(
      "{} s is too long for the {} mode of this vehicle (eigenvalue {} 1/s in straight running at {:.3g} m/s; "
      "set by {}): RK4 is stable on it only up to {:.3g} s: {}",
      step_s, fastest->name, eigenvalue, speed_mps, fastest->keys, longest, advice);
}

}  // namespace sideslip::sim
