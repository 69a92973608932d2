#pragma once
// The one front end that turns a TruthSpec (eval/truth_spec.hpp) into truth: `run`, `sweep`, `identify`,
// `simulate` and the fuzz targets load through it, so that the input limits, the simulator's setup and
// its messages are the same everywhere.
//   log file   → the table read within input.max_log_mib → Trace (SI) through the column map, holes in the
//                time column refused or bridged as input.time_gaps says (reported as accepted_gaps)
//   simulation → the vehicle (with its simulation patch) and the maneuver loaded, the steps checked against
//                the maneuver's length, the run; a diverged run is one message (check_not_diverged)
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sideslip/eval/run_config.hpp"
#include "sideslip/eval/run_pipeline.hpp"
#include "sideslip/eval/time_window.hpp"
#include "sideslip/eval/truth_spec.hpp"
#include "sideslip/formats/maneuver_csv.hpp"
#include "sideslip/formats/maneuver_table.hpp"
#include "sideslip/signals.hpp"
#include "sideslip/sim/maneuver.hpp"
#include "sideslip/sim/simulator.hpp"
#include "sideslip/sim/surface.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip {

// The log file of a run: `path` read with the run's column map and input limits.
LogFileSpec log_file_spec(const std::string& path, const RunConfig& run);

// A log as read, in SI units, before any window or resampling.
struct LogTruth {
  Trace trace;
  std::size_t file_rows = 0;           // samples of the whole log
  std::vector<TimeGap> accepted_gaps;  // holes bridged because input.time_gaps is "accept"
  // The warning lines of its failed consistency checks (truth/log_consistency.hpp); with
  // input.consistency strict a failed check is an InputError instead.
  std::vector<std::string> consistency_warnings;
};
// Reads spec.path within spec.input (InputError naming file, line and column).
LogTruth read_log(const LogFileSpec& spec, const VehicleParams& vehicle);
// The same from a table already in memory (spec.path is not opened): what read_log does after reading.
LogTruth log_from_table(const ManeuverTable& table, const LogFileSpec& spec, const VehicleParams& vehicle);
// The warning line of one bridged hole, for stderr.
std::string accepted_gap_warning(const std::string& file, const TimeGap& gap);

// read_log, then the run's window at T (eval/run_pipeline.hpp); `what` names where the window came from.
TruthAtPeriod read_truth(const LogFileSpec& spec, const RunConfig& run, const VehicleParams& vehicle,
                         std::string_view what);

// A log cut to `window` and brought to one uniform step, its median sample interval (identify's
// derivative needs uniform samples, not the estimator period).
struct UniformTruth {
  Trace trace;
  double step_s = 0.0;
};
UniformTruth uniform_truth(const Trace& log, const TimeWindow& window, std::string_view what);

// How the messages of a simulation name their context: `where` prefixes every message ("" or
// "case 'dlc'"), `integration_step` and `output_step` name the steps' flags or keys, and `log` follows
// `where` in the messages about a replayed log ("" or "key 'cases[0].replay.file'").
struct SimulationNames {
  std::string where;
  std::string integration_step = "--integration-step-s";
  std::string output_step = "--output-step-s";
  std::string log;
  // Where the request's vehicle_simulation_patch comes from ("" for none or unnamed): an error of the
  // patched vehicle names it beside the vehicle file, which alone may be valid.
  std::string patch;
};

struct SimulatedTruth {
  sim::SimulationResult result;  // the SI trace, the summary
  sim::ManeuverSpec maneuver;
  sim::SurfaceSpec surface;
  sim::SimOptions options;
  std::string vehicle_path;  // the file the simulator drove
};
// Loads request.vehicle (else `run_vehicle_path`) with its simulation patch and the maneuver, checks the
// steps against the maneuver's length and runs it. InputError naming the file, the flag or the key.
// A diverged or spun-out run is returned: the caller decides what is written first.
SimulatedTruth simulate(const SimulationRequest& request, const std::string& run_vehicle_path,
                        const SimulationNames& names);
// InputError when the run diverged (a state became non-finite, not a spin-out).
void check_not_diverged(const SimulatedTruth& truth, const SimulationNames& names);
// A measured drive replayed on the simulator (`simulate --replay`, docs/validation.md): the log read
// through the run's column map and limits, cut to `window`, steers the vehicle open loop and sets the
// speed controller's target; the run starts from the log's first vx, vy, r on the surface `surface`.
struct ReplayRequest {
  LogFileSpec log;
  TimeWindow window;
  std::string window_what = "--from/--to";  // names the window's origin in messages
  std::string vehicle;                      // the vehicle file with its simulation section
  nlohmann::json vehicle_simulation_patch = nlohmann::json::object();  // merged into that section first
  sim::SurfaceSpec surface;
  double output_step_s = 0.01;
  double integration_step_s = 0.001;
  std::optional<double> stiffness_friction_exponent;
  bool accelerometer_rotation_terms = false;
};
struct ReplayedTruth {
  Trace measured;            // the window of the log (SI), what the replay is compared with
  SimulatedTruth simulated;  // its time in the log's clock (from the window's first sample)
};
// InputError naming the log (line, column), the vehicle file or the flag, like `run` and `simulate`.
// A spun-out or diverged replay is returned: the caller reports it (replay_outcome below).
ReplayedTruth replay(const ReplayRequest& request, const SimulationNames& names);

// What happened to the replay, and when (log clock, s).
struct ReplayOutcome {
  std::string status;  // "completed", "spun_out" or "diverged"
  double at_s = 0.0;   // the time the replay ended
};
ReplayOutcome replay_outcome(const ReplayedTruth& replayed);

}  // namespace sideslip
