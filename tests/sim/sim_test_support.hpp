#pragma once
// Shared fixtures of the simulator tests: the shipped Big SUV and maneuver configs, and open-loop specs.
#include <string>
#include <vector>

#include "sideslip/config/maneuver_json.hpp"
#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/signals.hpp"
#include "sideslip/sim/maneuver.hpp"
#include "sideslip/sim/sim_vehicle.hpp"
#include "sideslip/sim/simulator.hpp"

namespace sideslip::sim::testing {

inline std::string source_path(const std::string& relative) {
  return std::string(SIDESLIP_SOURCE_DIR) + "/" + relative;
}

inline const SimVehicle& big_suv() {
  static const SimVehicle v = load_sim_vehicle(source_path("configs/vehicles/big_suv.json"));
  return v;
}

inline ManeuverSpec shipped_maneuver(const std::string& name) {
  return load_maneuver(source_path("configs/maneuvers/" + name + ".json"));
}

// Straight, open-loop: constant steering-wheel angle from start_s (no ramp), speed held.
inline ManeuverSpec open_loop_constant(double steering_wheel_rad, double start_s, double duration_s) {
  ManeuverSpec m;
  m.name = "test constant steer";
  m.steering = SteeringMode::kOpenLoop;
  m.duration_s = duration_s;
  m.open_loop.kind = OpenLoopSteerKind::kConstant;
  m.open_loop.start_s = start_s;
  m.open_loop.amplitude_rad = steering_wheel_rad;
  return m;
}

inline SimOptions options_at(double speed_mps) {
  SimOptions o;
  o.entry_speed_mps = speed_mps;
  return o;
}

// Whether two runs recorded the same samples, number for number: the time, every signal of the trace
// and the steering-wheel angle.
inline bool same_samples(const SimulationResult& a, const SimulationResult& b) {
  bool same = a.trace.time_s == b.trace.time_s && a.steering_wheel_rad == b.steering_wheel_rad;
  Trace other = b.trace;  // for_each_sampled_signal's second trace is written to
  for_each_sampled_signal(a.trace, other, [&](const std::vector<double>& x, const std::vector<double>& y) {
    same = same && x == y;
  });
  return same;
}

}  // namespace sideslip::sim::testing
