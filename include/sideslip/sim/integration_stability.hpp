#pragma once
// Is the RK4 step short enough for the vehicle? The explicit integrator is stable on a linear mode
// ẋ = λ x only where its stability function satisfies |R(λ T)| ≤ 1,
//   R(z) = 1 + z + z²/2 + z³/6 + z⁴/24
// (classical Runge-Kutta 4; Hairer & Wanner, "Solving Ordinary Differential Equations II", 2nd ed.,
// Springer 1996, §IV.2: the interval of stability on the negative real axis ends at z ≈ −2.785, the
// imaginary axis is covered to |z| ≈ 2.828). A vehicle file with a very light wheel or a very stiff
// damper puts a mode far outside that region at the default 1 ms: the run blows up within a second and,
// finite but wild, ends as a spin-out. This checks the model's fastest modes in straight running at
// the entry speed before any step is taken, and names the mode, its key and the step it needs.
//
// Modes, linearised about straight running (vehicle_model.cpp):
//   wheel spin   ω̇ = (T − Fx rw)/Jw, Fx = Kκ (ω rw − v)/v:  λ = −Kκ rw² / (Jw v), Kκ at the static load
//                of the more loaded axle and the surface's highest µ (the (µ/µ_ref)^p scaling, tire.hpp);
//   roll         Ix' φ̈ = ms h' g φ − Kφ φ − cφ φ̇:  λ² + (cφ/Ix') λ + (Kφ − ms h' g)/Ix' = 0;
//   pitch        the same with Iy', hp, Kθ, cθ;
//   load transfer lag  λ = −1/τ.
// The lateral and yaw modes of the tires, −(Cf + Cr)/(m v) and alike, are two orders slower for any
// vehicle within the physical ranges (config/physical_range.hpp) and are not checked.
#include <complex>
#include <string>
#include <vector>

#include "sideslip/sim/vehicle_model.hpp"

namespace sideslip::sim {

// R(z) of classical RK4.
std::complex<double> rk4_stability_function(std::complex<double> z);

struct LinearMode {
  std::string name;  // "wheel spin", "roll", …
  std::string keys;  // the vehicle-file keys that set it
  std::complex<double> eigenvalue;  // 1/s
};

// The modes above for `model`'s vehicle in straight running at `speed_mps` on friction up to `max_mu`.
std::vector<LinearMode> straight_running_modes(const VehicleModel& model, double speed_mps, double max_mu);

// The longest step T ≤ upper_bound_s with |R(λ τ)| ≤ 1 for every τ ≤ T (found by bisection to 0.1 %).
double longest_stable_step_s(std::complex<double> eigenvalue, double upper_bound_s);

// The step to suggest below `longest_stable_s`: the largest of 1, 2, 2.5 or 5 × 10^k that is at least
// kMinIntegrationStep_s and divides every one of `multiples` (the output and driver steps) into whole
// steps; 0 when there is none.
double suggested_step_s(double longest_stable_s, const std::vector<double>& multiples);

// Empty when every mode is stable at `step_s`; else the reason, naming the fastest unstable mode, its
// keys, the longest stable step and a step to use that divides `multiples` ("… RK4 is stable on it only
// up to 5.43e-05 s: use 5e-05 s …").
std::string integration_stability_problem(const VehicleModel& model, double speed_mps, double max_mu,
                                          double step_s, const std::vector<double>& multiples);

}  // namespace sideslip::sim
