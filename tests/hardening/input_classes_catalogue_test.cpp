// The bad-input catalogue, second round (issue 16, the input classes): units rows, holes in the time
// column, physical vehicle ranges, duplicate JSON keys, size caps and endless inputs, and messages that
// used to mislead. Each entry must exit 2 with one located message (bad_input_check.hpp). The inputs
// that used to be rejected wrongly (CR-only line ends, a comment above the header, quoted commas, an
// unused text column, units the reader now knows) must give the same table as the plain file.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hardening/bad_input_check.hpp"

namespace sideslip::testing {
namespace {


// `rows` rows at 25 Hz, 80 km/h, a gentle yaw; `hole_after` > 0 removes the samples between that row
// and 1 s later (a logger drop-out).
std::string rows_csv(int rows, int hole_after = -1, const std::string& header = kHeader) {
  std::string out = header;
  double t = 0.0;
  for (int i = 0; i < rows; ++i) {
    out += std::to_string(t) + ", 80, 0, 1, 0, 0.1, 0.5, 0.5\n";
    t += i == hole_after ? 1.0 : 0.04;
  }
  return out;
}

std::vector<std::string> run_with_config(const std::string& csv, const std::string& config) {
  return {"run", csv, "--vehicle", kBigSuvFile, "--config", config};
}
std::vector<std::string> run_with_vehicle(const std::string& vehicle) {
  return {"run", kGoodCsv, "--vehicle", vehicle};
}

// The shipped vehicle with one key's value replaced by `value` (the text as written; the key names are
// unique in the file, nested ones included).
std::string replace_value(const std::string& vehicle, const std::string& key, const std::string& value);
std::string vehicle_with(const std::string& key, const std::string& value) {
  return replace_value(slurp(kBigSuvFile), key, value);
}

// `vehicle` (text) with the value of its key `key` (a unique name, nested or not) replaced.
std::string replace_value(const std::string& vehicle, const std::string& key, const std::string& value) {
  const std::size_t at = vehicle.find("\"" + key + "\"");
  const std::size_t colon = vehicle.find(':', at), end = vehicle.find_first_of(",\n}", colon);
  return vehicle.substr(0, colon + 1) + " " + value + vehicle.substr(end);
}

std::vector<std::string> simulate_with_vehicle(const ScratchDir& d, const std::string& vehicle) {
  return {"simulate",  "--maneuver", "dlc", "--speed-kmh", "80", "-o", (d / "sim.csv").string(),
          "--vehicle", vehicle};
}

const std::vector<BadInput>& input_classes_catalogue() {
  static const std::vector<BadInput> cases = {
      // --- 1. units rows: every entry of a mapped column is a known unit of its quantity ---
      {"UnitsRowUnknownUnit",
       [](const ScratchDir& d) {
         return run_csv(file(d, "u.csv",
                             kHeader + "s, furlong/fortnight, km/h, deg/s, g, g, deg, deg\n" +
                                 rows_csv(5).substr(kHeader.size())));
       },
       "u\\.csv:2:4: units row: unknown unit 'furlong/fortnight' for column 'Vx' \\(signal 'vx'; known: "
       "m/s, "},
      {"UnitsRowWrongQuantity",
       [](const ScratchDir& d) {
         return run_csv(
             file(d, "u.csv",
                  kHeader + "s, km/h, km/h, km/h, g, g, deg, deg\n" + rows_csv(5).substr(kHeader.size())));
       },
       "u\\.csv:2:16: units row: unit of the wrong kind 'km/h' for column 'AVz' \\(signal 'yaw_rate'"},
      {"UnitsRowUnknownTimeUnit",
       [](const ScratchDir& d) {
         return run_csv(file(
             d, "u.csv",
             kHeader + "ticks, km/h, km/h, deg/s, g, g, deg, deg\n" + rows_csv(5).substr(kHeader.size())));
       },
       "u\\.csv:2:1: units row: unknown unit 'ticks' for column 'Time' \\(signal 'time'; known: s, sec, ms"},
      {"UnitsRowAngleForSteer",
       [](const ScratchDir& d) {
         return run_csv(
             file(d, "u.csv",
                  kHeader + "s, km/h, km/h, deg/s, g, g, deg/s, deg\n" + rows_csv(5).substr(kHeader.size())));
       },
       "u\\.csv:2:[0-9]+: units row: unit of the wrong kind 'deg/s' for column 'Steer_L1'"},
      {"ColumnMapUnknownUnit",
       [](const ScratchDir& d) {
         return run_with_config(kGoodCsv, file(d, "c.json", R"({"columns": {"vx": {"unit": "furlong"}}})"));
       },
       "c\\.json: key 'columns\\.vx\\.unit': unknown unit 'furlong' \\(known for 'vx': m/s, km/h, kph, "},
      // --- 2. holes in the time column ---
      {"TimeHoleMidFile", [](const ScratchDir& d) { return run_csv(file(d, "h.csv", rows_csv(60, 30))); },
       "h\\.csv:33: hole in the time column: 1 s after t = 1\\.2 s \\(line 32\\), more than 5 x the median "
       "step "
       "0\\.04 s"},
      {"TimeHoleBeyondAConfiguredLimit",
       [](const ScratchDir& d) {
         return run_with_config(file(d, "h.csv", rows_csv(60, 30)),
                                file(d, "c.json", R"({"input": {"max_time_gap_samples": 20}})"));
       },
       "h\\.csv:33: hole in the time column: 1 s .* more than 20 x the median step"},
      {"TimeHoleInASweepCase",
       [](const ScratchDir& d) {
         const std::string csv = file(d, "h.csv", rows_csv(60, 30));
         return std::vector<std::string>{
             "sweep",
             file(d, "s.json",
                  R"({"name": "holes", "run": {"vehicle": ")" + kBigSuvFile +
                      R"("}, "cases": [{"name": "a", "file": ")" + csv + R"("}]})"),
             "--out", (d / "out").string()};
       },
       "h\\.csv:33: hole in the time column"},
      {"TimeGapsUnknownPolicy",
       [](const ScratchDir& d) {
         return run_with_config(kGoodCsv, file(d, "c.json", R"({"input": {"time_gaps": "skip"}})"));
       },
       "c\\.json: key 'input\\.time_gaps': unknown value 'skip' \\(known: error, accept\\)"},
      {"TimeGapLimitBelowOneSample",
       [](const ScratchDir& d) {
         return run_with_config(kGoodCsv, file(d, "c.json", R"({"input": {"max_time_gap_samples": 0.5}})"));
       },
       "c\\.json: key 'input\\.max_time_gap_samples': must be >= 1"},
      // --- 3. physical ranges of every vehicle key ---
      {"VehicleMassBeyond64Bits",
       [](const ScratchDir& d) {
         return run_with_vehicle(file(d, "v.json", vehicle_with("mass_kg", "18446744073709551615")));
       },
       "v\\.json: key 'mass_kg': 1\\.8446744073709552e\\+19 is outside the physical range of a road vehicle, "
       "50 to "
       "100000 kg"},
      {"VehicleMassTooLight",
       [](const ScratchDir& d) {
         return run_with_vehicle(file(d, "v.json", vehicle_with("mass_kg", "1e-300")));
       },
       "v\\.json: key 'mass_kg': 1e-300 is outside the physical range"},
      {"VehicleYawInertiaHuge",
       [](const ScratchDir& d) {
         return run_with_vehicle(file(d, "v.json", vehicle_with("yaw_inertia_kgm2", "1e300")));
       },
       "v\\.json: key 'yaw_inertia_kgm2': 1e\\+300 is outside the physical range"},
      {"VehicleStiffnessTiny",
       [](const ScratchDir& d) {
         return run_with_vehicle(
             file(d, "v.json", vehicle_with("cornering_stiffness_rear_n_per_rad", "1e-9")));
       },
       "v\\.json: key 'cornering_stiffness_rear_n_per_rad': 1e-09 is outside the physical range"},
      {"VehicleSteeringRatioAbsurd",
       [](const ScratchDir& d) {
         return run_with_vehicle(file(d, "v.json", vehicle_with("steering_ratio", "1000")));
       },
       "v\\.json: key 'steering_ratio': 1000 is outside the physical range of a road vehicle, 1 to 50"},
      {"VehicleWheelRadiusZero",
       [](const ScratchDir& d) {
         return run_with_vehicle(file(d, "v.json", vehicle_with("wheel_radius_m", "0")));
       },
       "v\\.json: key 'wheel_radius_m': 0 is outside the physical range"},
      {"VehicleExtremeAxleDistance",
       [](const ScratchDir& d) {
         return run_with_vehicle(file(d, "v.json", vehicle_with("cg_to_front_axle_m", "1e-200")));
       },
       "v\\.json: key 'cg_to_front_axle_m': 1e-200 is outside the physical range"},
      // --- 3b. physical ranges of the simulation section (simulate, sweep patches and grids) ---
      {"SimSprungMassBeyondTheVehicle",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("sprung_mass_kg", "1e300")));
       },
       "v\\.json: key 'simulation\\.sprung_mass_kg': 1e\\+300 is outside the physical range, 0\\.3 x "
       "mass_kg = 558 kg to less than mass_kg = 1860 kg"},
      {"SimSprungMassTooLight",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("sprung_mass_kg", "1")));
       },
       "v\\.json: key 'simulation\\.sprung_mass_kg': 1 is outside the physical range"},
      {"SimRollInertiaNegative",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("roll_inertia_kgm2", "-894.4")));
       },
       "v\\.json: key 'simulation\\.roll_inertia_kgm2': -894\\.4 is outside the physical range of a road "
       "vehicle, 1 to 2000000 kg m2"},
      {"SimWheelInertiaZero",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("wheel_spin_inertia_kgm2", "0")));
       },
       "v\\.json: key 'simulation\\.wheel_spin_inertia_kgm2': 0 is outside the physical range"},
      // Inside the ranges, too stiff for the 1 ms RK4 step: refused before the run, naming the mode
      // (integration_stability.hpp); it used to blow up, finite, and end as a spin-out.
      {"SimWheelTooLightForTheStep",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("wheel_spin_inertia_kgm2", "0.01")));
       },
       "v\\.json: integration step: 0\\.001 s is too long for the wheel spin mode of this vehicle .*set by "
       "simulation\\.wheel_spin_inertia_kgm2.*RK4 is stable on it only up to 5\\.43e-05 s: use 5e-05 s "
       "\\(--integration-step-s, simulate\\.integration_step_s\\) or check those keys"},
      {"SimRollDamperTooStiffForTheStep",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(
             d, file(d, "v.json", vehicle_with("roll_damping_front_nms_per_rad", "1e7")));
       },
       "v\\.json: integration step: 0\\.001 s is too long for the roll mode of this vehicle"},
      {"SimLoadTransferLagZero",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("load_transfer_lag_s", "0")));
       },
       "v\\.json: key 'simulation\\.suspension\\.load_transfer_lag_s': 0 is outside the physical range of "
       "a road vehicle, 0\\.001 to 1 s"},
      {"SimLoadTransferLagTiny",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("load_transfer_lag_s", "1e-300")));
       },
       "key 'simulation\\.suspension\\.load_transfer_lag_s': 1e-300 is outside"},
      {"SimNominalLoadZero",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("nominal_load_n", "0")));
       },
       "key 'simulation\\.tire\\.nominal_load_n': 0 is outside the physical range of a road vehicle, 100 to "
       "200000 N"},
      {"SimRollStiffnessHuge",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(
             d, file(d, "v.json", vehicle_with("roll_stiffness_front_nm_per_rad", "1e300")));
       },
       "key 'simulation\\.suspension\\.roll_stiffness_front_nm_per_rad': 1e\\+300 is outside"},
      {"SimRollStiffnessDoesNotHoldTheBody",
       [](const ScratchDir& d) {
         std::string v = vehicle_with("roll_stiffness_front_nm_per_rad", "200");
         v = replace_value(v, "roll_stiffness_rear_nm_per_rad", "200");
         return simulate_with_vehicle(d, file(d, "v.json", v));
       },
       "key 'simulation\\.suspension\\.roll_stiffness_rear_nm_per_rad': front \\+ rear roll stiffness 400 "
       "N m/rad does not hold the body up: it must exceed ms g h' = [0-9]+ N m/rad"},
      {"SimPitchStiffnessDoesNotHoldTheBody",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d,
                                      file(d, "v.json", vehicle_with("pitch_stiffness_nm_per_rad", "5000")));
       },
       "key 'simulation\\.suspension\\.pitch_stiffness_nm_per_rad': 5000 N m/rad does not hold the body up"},
      {"SimSprungCgAboveAnyBody",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("cg_height_m", "5")));
       },
       "key 'simulation\\.sprung_mass_kg': puts the sprung-mass CG at 5\\.78 m .*outside 0\\.05 to 5 m"},
      {"SimCurvatureWithoutPeak",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("curvature_lateral", "1")));
       },
       "key 'simulation\\.tire\\.curvature_lateral': must be < 1 \\(E = 1 has no peak\\)"},
      {"SimCurvatureHugeNegative",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("curvature_longitudinal", "-1e300")));
       },
       "key 'simulation\\.tire\\.curvature_longitudinal': -1e\\+300 is outside the physical range of a "
       "road vehicle, -10 to 1"},
      {"SimAirDensityNegative",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("air_density_kg_m3", "-1.204")));
       },
       "key 'simulation\\.resistance\\.air_density_kg_m3': -1\\.204 is outside"},
      {"SimDragAreaHuge",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(
             d, file(d, "v.json", vehicle_with("drag_area_m2", "1.7976931348623157e308")));
       },
       "key 'simulation\\.resistance\\.drag_area_m2': 1\\.7976931348623157e\\+308 is outside"},
      {"SimDriveTorqueZero",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("max_drive_torque_nm", "0")));
       },
       "key 'simulation\\.drivetrain\\.max_drive_torque_nm': 0 is outside the physical range of a road "
       "vehicle, 10 to 1000000 N m"},
      {"SimBrakeShareAboveOne",
       [](const ScratchDir& d) {
         return simulate_with_vehicle(d, file(d, "v.json", vehicle_with("brake_share_front", "1.5")));
       },
       "key 'simulation\\.drivetrain\\.brake_share_front': 1\\.5 is outside"},
      {"SimRangeInASweepPatch",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "sweep",
             file(d, "s.json",
                  R"({"name": "patch", "run": {"vehicle": ")" + kBigSuvFile +
                      R"("}, "cases": [{"name": "a", "simulate": {"maneuver": "dlc", "speed_kmh": 80,
                      "vehicle_simulation_patch": {"tire": {"slip_stiffness_per_load": 1e-300}}}}]})"),
             "--out", (d / "out").string()};
       },
       "key 'simulation\\.tire\\.slip_stiffness_per_load': 1e-300 is outside the physical range"},
      {"SimRangeInASweepGrid",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "sweep",
             file(d, "s.json",
                  R"({"name": "grid", "run": {"vehicle": ")" + kBigSuvFile +
                      R"("}, "cases": [{"name": "a", "simulate": {"maneuver": "dlc", "speed_kmh": 80}}],
                      "grid": [{"key": "simulation.tire.friction_load_sensitivity", "values": [-1e300]}]})"),
             "--out", (d / "out").string()};
       },
       "key 'simulation\\.tire\\.friction_load_sensitivity': -1e\\+300 is outside"},
      // --- 4. duplicate JSON keys, in every JSON input ---
      {"DuplicateKeyRunConfig",
       [](const ScratchDir& d) {
         return run_with_config(kGoodCsv, file(d, "c.json", "{\"seed\": 1, \"seed\": 2}"));
       },
       "c\\.json:1:13: duplicate key 'seed' \\(first at line 1, column 2\\)"},
      {"DuplicateKeyNestedAfterNewline",
       [](const ScratchDir& d) {
         return run_with_config(
             kGoodCsv, file(d, "c.json",
                            "{\n  \"sensors\": {\"ax_noise_mps2\": 0.1,\n    \"ax_noise_mps2\": 0.2}\n}\n"));
       },
       "c\\.json:3:5: duplicate key 'ax_noise_mps2' \\(first at line 2, column 15\\)"},
      {"DuplicateKeyEscaped",
       [](const ScratchDir& d) {
         return run_with_config(kGoodCsv, file(d, "c.json", R"({"seed": 1, "s\u0065ed": 2})"));
       },
       "c\\.json:1:13: duplicate key 'seed'"},
      {"DuplicateKeyVehicle",
       [](const ScratchDir& d) {
         std::string v = slurp(kBigSuvFile);
         v.insert(v.find('{') + 1, "\n  \"mass_kg\": 2000,");
         return run_with_vehicle(file(d, "v.json", v));
       },
       "v\\.json:[0-9]+:3: duplicate key 'mass_kg' \\(first at line 2, column 3\\)"},
      {"DuplicateKeySweepConfig",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"sweep",
                                         file(d, "s.json", R"({"name": "a", "name": "b", "cases": []})"),
                                         "--out", (d / "out").string()};
       },
       "s\\.json:1:15: duplicate key 'name'"},
      {"DuplicateKeyManeuverConfig",
       [](const ScratchDir& d) {
         std::string m = slurp(kSourceDir + "/configs/maneuvers/dlc.json");
         m.insert(m.find('{') + 1, "\n  \"name\": \"x\", \"name\": \"y\",");
         return std::vector<std::string>{
             "simulate",    "--maneuver", "dlc", "--maneuver-config",      file(d, "m.json", m),
             "--speed-kmh", "80",         "-o",  (d / "sim.csv").string(), "--vehicle",
             kBigSuvFile};
       },
       "m\\.json:2:16: duplicate key 'name'"},
      {"DuplicateKeyShardFile",
       [](const ScratchDir& d) {
         fs::create_directories(d / "shards");
         file(d, "shards/shard_1_of_1.json",
              R"({"sideslip_sweep_shard": 1, "total_runs": 0, "total_runs": 1})");
         return std::vector<std::string>{"merge", (d / "shards").string()};
       },
       "shard_1_of_1\\.json:1:46: duplicate key 'total_runs' \\(first at line 1, column 29\\)"},
      // --- 5. size caps, endless and non-regular inputs ---
      {"LogIsDevZero", [](const ScratchDir&) { return run_csv("/dev/zero"); },
       "/dev/zero: cannot read file: is a character device, not a regular file"},
      {"ConfigIsDevZero", [](const ScratchDir&) { return run_with_config(kGoodCsv, "/dev/zero"); },
       "/dev/zero: cannot read file: is a character device"},
      {"VehicleIsDevUrandom", [](const ScratchDir&) { return run_with_vehicle("/dev/urandom"); },
       "/dev/urandom: cannot read file: is a character device"},
      {"ConfigLargerThan16MiB",
       [](const ScratchDir& d) {
         return run_with_config(kGoodCsv, file(d, "c.json", "{" + std::string((16 << 20) + 1, ' ') + "}"));
       },
       "c\\.json: file too large: more than 16 MiB"},
      {"LogLargerThanTheConfiguredCap",
       [](const ScratchDir& d) {
         return run_with_config(file(d, "big.csv", rows_csv(30000)),
                                file(d, "c.json", R"({"input": {"max_log_mib": 1}})"));
       },
       "big\\.csv: file too large: more than 1 MiB"},
      {"LogCapNotPositive",
       [](const ScratchDir& d) {
         return run_with_config(kGoodCsv, file(d, "c.json", R"({"input": {"max_log_mib": 0}})"));
       },
       "c\\.json: key 'input\\.max_log_mib': must be > 0"},
      // --- 7. messages that used to mislead ---
      // ';' and tab files are read (',' or '.' decimals, one per file); their ambiguities are errors.
      {"SemicolonDigitGrouping",
       [](const ScratchDir& d) {
         return run_csv(
             file(d, "semi.csv", "Time;Vx;Vy;AVz;Ax;Ay;Steer_L1\n0;80;0;0;0;0;0\n0,04;1,234,5;0;0;0;0;0\n"));
       },
       "semi\\.csv:3:6: ambiguous number: more than one decimal mark \\(digit grouping is not read\\): "
       "'1,234,5' \\(column 'Vx'\\)"},
      {"SemicolonPointAndCommaInOneCell",
       [](const ScratchDir& d) {
         return run_csv(
             file(d, "semi.csv", "Time;Vx;Vy;AVz;Ax;Ay;Steer_L1\n0;80;0;0;0;0;0\n0,04;80;0;1.234,5;0;0;0\n"));
       },
       "semi\\.csv:3:11: ambiguous number: .*'1\\.234,5' \\(column 'AVz'\\)"},
      {"SemicolonMixedDecimalMarks",
       [](const ScratchDir& d) {
         return run_csv(
             file(d, "semi.csv", "Time;Vx;Vy;AVz;Ax;Ay;Steer_L1\n0;80,5;0;0;0;0;0\n0.04;80;0;0;0;0;0\n"));
       },
       "semi\\.csv:3:1: decimal mark '\\.' in '0\\.04' \\(column 'Time'\\), but the file's first decimal "
       "number \\(line 2, column 3\\) uses ',': a file must use one decimal mark"},
      {"SemicolonMixedMarksInAnUnusedColumn",
       [](const ScratchDir& d) {
         return run_csv(
             file(d, "semi.csv",
                  "Time;Vx;Vy;AVz;Ax;Ay;Steer_L1;Note\n0;80;0;0;0;0;0;1,5\n0,04;80;0;0;0;0;0;2.5\n"));
       },
       "semi\\.csv:3:[0-9]+: decimal mark '\\.' in '2\\.5' \\(column 'Note'\\)"},
      {"SemicolonRaggedRow",
       [](const ScratchDir& d) {
         return run_csv(
             file(d, "semi.csv", "Time;Vx;Vy;AVz;Ax;Ay;Steer_L1\n0;80;0;0;0;0;0\n0,04;80,0;0;0;0;0\n"));
       },
       "semi\\.csv:3: ragged row: 6 cells, the header has 7"},
      {"SemicolonHeaderCommaRows",
       [](const ScratchDir& d) {
         return run_csv(file(d, "semi.csv", "Time;Vx;Vy;AVz;Ax;Ay;Steer_L1\n0,80,0,0,0,0,0\n"));
       },
       "semi\\.csv:2: ragged row: 1 cells, the header has 7"},
      {"TabMixedDecimalMarks",
       [](const ScratchDir& d) {
         return run_csv(file(d, "tab.csv",
                             "Time\tVx\tVy\tAVz\tAx\tAy\tSteer_L1\n0\t80.5\t0\t0\t0\t0\t0\n"
                             "0,04\t80\t0\t0\t0\t0\t0\n"));
       },
       "tab\\.csv:3:1: decimal mark ',' in '0,04' \\(column 'Time'\\), but the file's first decimal number "
       "\\(line 2, column 3\\) uses '\\.'"},
      {"TabDigitGrouping",
       [](const ScratchDir& d) {
         return run_csv(file(d, "tab.csv",
                             "Time\tVx\tVy\tAVz\tAx\tAy\tSteer_L1\n0\t80\t0\t0\t0\t0\t0\n"
                             "0.04\t80\t0\t0\t0\t1.000.5\t0\n"));
       },
       "tab\\.csv:3:[0-9]+: ambiguous number: .*'1\\.000\\.5' \\(column 'Ay'\\)"},
      {"NumberBeyondADouble",
       [](const ScratchDir& d) {
         return run_csv(
             file(d, "n.csv", kHeader + "0, 1e400, 0, 0, 0, 0, 0, 0\n0.04, 80, 0, 0, 0, 0, 0, 0\n"));
       },
       "n\\.csv:2:4: number out of range of a double .*: '1e400' \\(column 'Vx'\\)"},
      {"NumberBelowADouble",
       [](const ScratchDir& d) {
         return run_csv(
             file(d, "n.csv", kHeader + "0, 80, 0, 1e-400, 0, 0, 0, 0\n0.04, 80, 0, 0, 0, 0, 0, 0\n"));
       },
       "n\\.csv:2:11: number out of range of a double .*: '1e-400' \\(column 'AVz'\\)"},
      {"TextInAMappedColumn",
       [](const ScratchDir& d) {
         return run_csv(file(d, "t.csv",
                             "Time, Vx, Vy, AVz, Ax, Ay, Steer_L1, Note\n0, 80, 0, 0, 0, 0, 0, ok\n"
                             "0.04, 80, 0, x, 0, 0, 0, ok\n"));
       },
       "t\\.csv:3:14: not a number: 'x' \\(column 'AVz'\\)"},
      {"PeriodTooLongForTheDefaultPoles",
       [](const ScratchDir& d) {
         return run_with_config(kGoodCsv, file(d, "c.json", R"({"estimators": {"period_s": 5}})"));
       },
       "key 'estimators\\.period_s': T = 5 s is too long for Aoki's pole -10 1/s"},
      {"PoleTooFastForThePeriod",
       [](const ScratchDir& d) {
         return run_with_config(kGoodCsv,
                                file(d, "c.json", R"({"estimators": {"aoki": {"pole2_per_s": -80}}})"));
       },
       "key 'estimators\\.aoki\\.pole2_per_s': pole must be above -2/T = -50 1/s"},
      {"MergeNamesTheOddShard",
       [](const ScratchDir& d) {
         fs::create_directories(d / "shards");
         const std::string shard = R"({"sideslip_sweep_shard": 1, "config": {"name": "a"}, "total_runs": 0,
             "shard": {"index": 1, "count": 2}, "scenarios": [], "runs": []})";
         std::string odd = shard;
         odd.replace(odd.find("\"a\""), 3, "\"b\"");
         odd.replace(odd.find("\"index\": 1"), 10, "\"index\": 2");
         file(d, "shards/shard_1_of_2.json", shard);
         file(d, "shards/shard_2_of_2.json", odd);
         return std::vector<std::string>{"merge", (d / "shards").string()};
       },
       "merge: .*shard_[12]_of_2\\.json \\(shard [12]/2\\) comes from a different sweep config than "
       ".*shard_[12]_of_2\\.json"},
      {"MergeNamesBothFilesOfADuplicate",
       [](const ScratchDir& d) {
         fs::create_directories(d / "a");
         fs::create_directories(d / "b");
         const std::string shard = R"({"sideslip_sweep_shard": 1, "config": {"name": "a"}, "total_runs": 0,
             "shard": {"index": 1, "count": 2}, "scenarios": [], "runs": []})";
         file(d, "a/shard_1_of_2.json", shard);
         file(d, "b/shard_1_of_2.json", shard);
         return std::vector<std::string>{"merge", (d / "a").string(), (d / "b").string()};
       },
       "merge: shard 1/2 given twice: .*a/shard_1_of_2\\.json \\(shard 1/2\\) and .*b/shard_1_of_2\\.json"},
  };
  return cases;
}

class InputClassesCatalogue : public ::testing::TestWithParam<BadInput> {};

TEST_P(InputClassesCatalogue, ExitsTwoWithOneLocatedMessageAndNoOutput) {
  expect_one_located_error(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Hardening, InputClassesCatalogue, ::testing::ValuesIn(input_classes_catalogue()),
                         [](const auto& info) { return info.param.name; });

TEST(InputClassesCatalogue, HasSeveralEntriesPerClass) { EXPECT_GE(input_classes_catalogue().size(), 60u); }

// Files the reader used to reject (or misread) that carry the same data as the plain file: each gives
// the plain file's table, byte for byte.
TEST(AcceptedInputs, VariantsOfThePlainFileGiveItsTable) {
  const ScratchDir dir("accepted_variants");
  const std::string plain_text = slurp(kGoodCsv);
  const std::size_t header_end = plain_text.find('\n') + 1;
  const std::size_t units_end = plain_text.find('\n', header_end) + 1;
  const std::string header = plain_text.substr(0, header_end),
                    units = plain_text.substr(header_end, units_end - header_end),
                    data = plain_text.substr(units_end);
  const auto replace_all = [](std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
    return s;
  };
  // A text column (unused) and a quoted cell holding a comma appended to every line.
  std::string with_text;
  for (std::size_t b = 0; b < plain_text.size();) {
    const std::size_t e = plain_text.find('\n', b);
    const std::string line = plain_text.substr(b, e - b);
    with_text += line + (b == 0            ? ", Note, \"Driver, comment\"\n"
                         : b == header_end ? ", -, -\n"
                                           : ", lap, \"a, b\"\n");
    b = e + 1;
  }
  // Unicode and bracketed spellings of the same units, and a comment preamble.
  const std::string unicode_units =
      "[s], kph, kmh, \u00b0, \u00b0/s, G, g, degrees, deg, deg, rev/min, rpm, RPM, 1/min\n";
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"cr_only.csv", replace_all(plain_text, "\n", "\r")},
      {"comment_above_header.csv", "# exported by a logger\n# second comment line\n" + plain_text},
      {"unused_text_and_quoted_comma.csv", with_text},
      {"unicode_units.csv", header + unicode_units + data},
  };
  const Outcome plain = run_sideslip(run_csv(kGoodCsv), dir.path());
  ASSERT_EQ(plain.code, 0) << plain.err;
  for (const auto& [name, content] : variants) {
    const Outcome o = run_sideslip(run_csv(file(dir, name, content)), dir.path());
    EXPECT_EQ(o.code, 0) << name << ": " << o.err;
    EXPECT_EQ(o.out, plain.out) << name;
  }
  (void)units;
}

// Excel exports in many European locales: ';' separators with ',' decimals (and ';' with '.', tabs with
// either) give the table of their comma twin, byte for byte, as the .vbo reader's twin does.
TEST(AcceptedInputs, SemicolonAndTabTwinsGiveThePlainTable) {
  const ScratchDir dir("localized_twins");
  const std::string plain_text = slurp(kGoodCsv);
  const auto map_chars = [&](const std::function<std::string(char)>& f) {
    std::string out;
    for (char c : plain_text) out += f(c);
    return out;
  };
  const std::vector<std::pair<std::string, std::string>> twins = {
      {"semicolon_decimal_comma.csv", map_chars([](char c) {
         return std::string(1, c == ',' ? ';' : c == '.' ? ',' : c);
       })},
      {"semicolon_decimal_point.csv", map_chars([](char c) { return std::string(1, c == ',' ? ';' : c); })},
      {"tab_decimal_comma.csv", map_chars([](char c) {
         return c == ' ' ? std::string() : std::string(1, c == ',' ? '\t' : c == '.' ? ',' : c);
       })},
      {"tab_decimal_point.csv",
       map_chars([](char c) { return c == ' ' ? std::string() : std::string(1, c == ',' ? '\t' : c); })},
      {"semicolon_decimal_comma_crlf.csv", map_chars([](char c) {
         return c == '\n' ? std::string("\r\n") : std::string(1, c == ',' ? ';' : c == '.' ? ',' : c);
       })},
  };
  const fs::path plain_trace = dir / "plain_trace.csv";
  const Outcome plain =
      run_sideslip({"run", kGoodCsv, "--vehicle", kBigSuvFile, "--trace", plain_trace.string()}, dir.path());
  ASSERT_EQ(plain.code, 0) << plain.err;
  for (const auto& [name, content] : twins) {
    ASSERT_NE(content, plain_text) << name;
    if (name.find("point") != std::string::npos) {
      ASSERT_EQ(content.find(','), std::string::npos) << name;
    }
    const fs::path trace = dir / (name + ".trace.csv");
    const Outcome o = run_sideslip(
        {"run", file(dir, name, content), "--vehicle", kBigSuvFile, "--trace", trace.string()}, dir.path());
    EXPECT_EQ(o.code, 0) << name << ": " << o.err;
    EXPECT_EQ(o.out, plain.out) << name;
    EXPECT_EQ(slurp(trace), slurp(plain_trace)) << name;
  }
}

// The units row is converted: time in milliseconds and speeds in mph give the table of the same log in
// seconds and km/h (values rescaled exactly where binary fractions allow: ms = s × 1000).
TEST(AcceptedInputs, UnitsRowIsConverted) {
  const ScratchDir dir("units_converted");
  std::string seconds =
      "Time, Vx, Vy, AVz, Ax, Ay, Steer_L1, Steer_R1\ns, m/s, m/s, rad/s, m/s2, m/s2, rad, rad\n";
  std::string millis =
      "Time, Vx, Vy, AVz, Ax, Ay, Steer_L1, Steer_R1\nms, m/s, m/s, rad/s, m/s^2, m/s\u00b2, rad, rad\n";
  for (int i = 0; i < 250; ++i) {
    const double r = 0.2 * std::sin(0.05 * i);
    const std::string rest = fmt::format(", 20, {:.6f}, {:.6f}, 0, {:.6f}, {:.6f}, {:.6f}\n", -0.05 * 20 * r,
                                         r, 20 * r, 0.1 * r, 0.1 * r);
    seconds += fmt::format("{}", i / 100.0) + rest;  // 100 Hz
    millis += fmt::format("{}", i * 10) + rest;
  }
  const Outcome s = run_sideslip(run_csv(file(dir, "s.csv", seconds)), dir.path());
  const Outcome ms = run_sideslip(run_csv(file(dir, "ms.csv", millis)), dir.path());
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(ms.code, 0) << ms.err;
  EXPECT_EQ(ms.out, s.out);
}

// With "time_gaps": "accept" a hole is bridged and reported on stderr (one warning naming the line).
TEST(AcceptedInputs, AcceptedHoleIsReported) {
  const ScratchDir dir("accepted_hole");
  const std::string csv = file(dir, "h.csv", rows_csv(60, 30));
  const Outcome o = run_sideslip(
      run_with_config(csv, file(dir, "c.json", R"({"input": {"time_gaps": "accept"}})")), dir.path());
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_FALSE(o.out.empty());
  EXPECT_NE(o.err.find("sideslip: warning: " + csv +
                       ":33: hole in the time column of 1 s after t = 1.2 s, bridged"),
            std::string::npos)
      << o.err;
}

// A config value below the smallest normal double (2.2e-308) is a number like any other: no
// "internal error: stod" on the way to --print-config.
TEST(AcceptedInputs, SubnormalConfigValueRoundTrips) {
  const ScratchDir dir("subnormal");
  const std::string c = file(dir, "c.json", R"({"sensors": {"yaw_rate_noise_deg_s": 1e-310}})");
  const Outcome o = run_sideslip({"run", "--config", c, "--print-config"}, dir.path());
  EXPECT_EQ(o.code, 0) << o.err;
  // A subnormal keeps only a few significant bits through the radian conversion: 1.00000000000054e-310.
  const std::size_t at = o.out.find("\"yaw_rate_noise_deg_s\": 1.0000000000");
  ASSERT_NE(at, std::string::npos) << o.out;
  EXPECT_EQ(o.out.substr(at, o.out.find(',', at) - at)
                .substr(o.out.substr(at, o.out.find(',', at) - at).size() - 5),
            "e-310");
}

}  // namespace
}  // namespace sideslip::testing
