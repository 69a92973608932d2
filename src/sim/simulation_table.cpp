#include "sideslip/sim/simulation_table.hpp"

#include "sideslip/units.hpp"

namespace sideslip::sim {

const std::vector<std::string>& simulator_column_names() {
  static const std::vector<std::string> names{
      "Time",  "Vx",       "Vy",       "Beta",     "AVz",    "Ax",     "Ay",     "Ax_SM",
      "Ay_SM", "Steer_L1", "Steer_R1", "Steer_SW", "AVy_L1", "AVy_R1", "AVy_L2", "AVy_R2",
      "Roll",  "Pitch",    "Yaw",      "Xo",       "Yo",     "Station"};
  return names;
}

ManeuverTable simulation_table(const SimulationResult& result) {
  const Trace& t = result.trace;
  const auto converted = [](const std::vector<double>& si, double (*to_file_unit)(double)) {
    std::vector<double> out(si.size());
    for (std::size_t i = 0; i < si.size(); ++i) out[i] = to_file_unit(si[i]);
    return out;
  };
  const auto deg = [&](const std::vector<double>& rad) { return converted(rad, units::rad_to_deg); };
  const auto g = [&](const std::vector<double>& a) { return converted(a, units::mps2_to_g); };
  const auto rpm = [&](const std::vector<double>& w) { return converted(w, units::rad_s_to_rpm); };
  ManeuverTable table;
  table.source = t.source;
  table.names = simulator_column_names();
  // In the order of simulator_column_names; the front road-wheel angle is δ at both wheels.
  table.columns = {t.time_s,
                   converted(t.vx_mps, units::mps_to_kmh),
                   converted(t.vy_mps, units::mps_to_kmh),
                   deg(t.beta_rad),
                   deg(t.yaw_rate_rad_s),
                   g(t.ax_mps2),
                   g(t.ay_mps2),
                   g(t.ax_sm_mps2),
                   g(t.ay_sm_mps2),
                   deg(t.steer_rad),
                   deg(t.steer_rad),
                   deg(result.steering_wheel_rad),
                   rpm(t.wheel_spin_rad_s[kFrontLeft]),
                   rpm(t.wheel_spin_rad_s[kFrontRight]),
                   rpm(t.wheel_spin_rad_s[kRearLeft]),
                   rpm(t.wheel_spin_rad_s[kRearRight]),
                   deg(t.roll_rad),
                   deg(t.pitch_rad),
                   deg(t.yaw_rad),
                   t.x_m,
                   t.y_m,
                   t.station_m};
  return table;
}

}  // namespace sideslip::sim
