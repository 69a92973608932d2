#pragma once
// What `sideslip identify` reports: a table (stderr) or one JSON object, per axle the fitted stiffness,
// its 95 % confidence interval, R², the residual RMS, and the samples used. The interval is
//   Cα ± t_{0.975, n−1} · se(Cα)   (Student t, n the samples used),
// which treats the residuals as independent: samples of a log at 100 Hz are not, so the interval is a
// lower bound on the real uncertainty (docs/identification.md).
#include <nlohmann/json.hpp>
#include <string>

#include "sideslip/eval/stiffness_identification.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip {

// The context of one identification, for the report.
struct IdentificationContext {
  std::string file;
  std::string vehicle_out;      // the vehicle file written
  double window_start_s = 0.0;  // first and last sample of the (cut) log
  double window_end_s = 0.0;
  double step_s = 0.0;
  VehicleParams nominal;  // the vehicle file read: its stiffnesses are the "before"
  StiffnessIdentificationSettings settings;
};

// t_{0.975, n−1} · se: the half width of the 95 % interval of an axle's stiffness.
double stiffness_ci95_half_width(const AxleStiffnessFit& fit, std::size_t samples_used);

// A summary line and one row per axle.
std::string format_identification_table(const IdentificationContext& context,
                                        const StiffnessIdentification& id);
// The same as one JSON object (keys sorted) on one line with a newline.
std::string format_identification_json(const IdentificationContext& context,
                                       const StiffnessIdentification& id);

}  // namespace sideslip
