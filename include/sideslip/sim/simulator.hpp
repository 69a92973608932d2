#pragma once
// Runs a maneuver on the reference vehicle: fixed-step RK4 of the vehicle model (default 1 ms), the
// driver and speed controller at a lower rate (default 100 Hz, zero-order hold in between), and a SI
// Trace sampled every output step (default 0.01 s; ISO 8855 signs). `simulate -o` writes it as a
// CarSim-unit table (sim/simulation_table.hpp).
#include <optional>
#include <string>
#include <vector>

#include "sideslip/signals.hpp"
#include "sideslip/sim/maneuver.hpp"
#include "sideslip/sim/sim_vehicle.hpp"
#include "sideslip/sim/surface.hpp"

namespace sideslip::sim {

// Work bounds (docs/hardening.md "Work bounds"): the RK4 step in [10 µs, 1 ms] (below 10 µs rounding, not
// truncation, dominates and a run takes minutes), the output step in [integration step, 0.1 s] (a slower
// log cannot resolve a lane change), and at most 20 million integration steps per run (200 s at 10 µs).
inline constexpr double kMinIntegrationStep_s = 1e-5;
inline constexpr double kMaxIntegrationStep_s = 1e-3;
inline constexpr double kMaxOutputStep_s = 0.1;
inline constexpr long long kMaxIntegrationSteps = 20'000'000;

// Empty when the steps are within the bounds above for a maneuver of `duration_s`; else the reason, to
// be prefixed with the flag or key ("must be in [1e-05, 0.001] s (got 1e-07)").
std::string integration_step_problem(double integration_step_s, double duration_s);
std::string output_step_problem(double output_step_s, double integration_step_s);

struct SimOptions {
  double entry_speed_mps = 0.0;  // the run-up starts at this speed and the controller holds it
  double output_step_s = 0.01;   // a whole multiple of integration_step_s
  double integration_step_s = 0.001;
  double driver_step_s = 0.01;  // a whole multiple of integration_step_s
  // Overrides the vehicle's simulation.tire.stiffness_friction_exponent p ∈ [0, 1] when set: the slip
  // stiffnesses scale by (µ/µ_ref)^p per wheel (tire.hpp). Lets a sweep vary p without a vehicle file.
  std::optional<double> stiffness_friction_exponent;
  // Adds the accelerometer's own motion about the roll axis and the pitch centre to Ay_SM, Ax_SM: the
  // sprung-mass CG turns at h' (hp) about the axis, so Ay_SM gains −h' φ̈ and Ax_SM gains +hp θ̈ (the
  // tangential acceleration, along the body axis). Off by default (the committed data are without).
  bool accelerometer_rotation_terms = false;
};

// Scalar results of one run, for the tests and the closing note.
struct SimSummary {
  bool completed = false;  // reached the end without spinning out
  bool spun_out = false;   // |β| exceeded kSpinOutBeta_rad or vx fell below 2 m/s
  // A state became non-finite (then spun_out is set too): not a spin-out but a breakdown of the
  // model or the integration (a NaN from the tire law, a step that overflows at once). A step too long
  // for the vehicle's fastest modes at the entry is refused before the run (integration_stability.hpp);
  // a mode that stiffens later can still blow up, trip the spin-out checks first and read as spun_out.
  bool diverged = false;
  double simulated_s = 0.0;
  double peak_abs_beta_rad = 0.0;
  double peak_abs_ay_mps2 = 0.0;
  double peak_abs_slip_angle_front_rad = 0.0;  // over both wheels of the axle
  double peak_abs_slip_angle_rear_rad = 0.0;
  double max_path_deviation_m = 0.0;    // |Y − Y_path(X)| over the course
  double min_lane_margin_m = 0.0;       // smallest distance of a body corner inside its lane (< 0: out)
  std::string min_lane_margin_section;  // which lane section
  double peak_abs_steering_wheel_rad = 0.0;
};

struct SimulationResult {
  // The recorded samples in SI: every signal of a Trace but the wheel speeds and recorded estimates,
  // source the maneuver's name. steer_rad is the road-wheel angle δ, the same at both front wheels.
  Trace trace;
  std::vector<double> steering_wheel_rad;  // the driver's steering-wheel angle (δ × ratio), per sample
  SimSummary summary;
};

inline constexpr double kSpinOutBeta_rad = 0.5236;  // 30°: no driver recovers from there

// Throws InputError on inconsistent options (steps not multiples, non-positive speed, exponent outside
// [0, 1]).
SimulationResult run_simulation(const SimVehicle& vehicle, const ManeuverSpec& maneuver,
                                const SurfaceSpec& surface, const SimOptions& options);

}  // namespace sideslip::sim
