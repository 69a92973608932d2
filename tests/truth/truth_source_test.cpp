// The truth front end (truth/truth_source.hpp): the input limits hold for every reader of a log, a table
// in memory gives the file's trace, identify's uniform step is the median interval, and a simulation
// request reaches the simulator with its options and names its flag or key in errors.
#include "sideslip/truth/truth_source.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sideslip/error.hpp"
#include "sideslip/formats/maneuver_csv.hpp"
#include "sideslip/formats/text_file.hpp"
#include "support/big_suv_params.hpp"
#include "support/cli_runner.hpp"
#include "support/source_dir.hpp"

namespace sideslip {
namespace {

namespace fs = std::filesystem;
using testing::in_source_dir;

const std::string kHeader = "Time, Vx, Vy, AVz, Ax, Ay, Steer_L1, Steer_R1\n";

// 100 Hz rows; one hole of 1 s after row `hole_after` (-1: none).
std::string rows_csv(int rows, int hole_after = -1) {
  std::string out = kHeader;
  double t = 0.0;
  for (int i = 0; i < rows; ++i) {
    out += std::to_string(t) + ", 80, 0.5, 1, 0, 0.1, 0.5, 0.5\n";
    t += i == hole_after ? 1.0 : 0.01;
  }
  return out;
}

std::string message_of(const auto& body) {
  try {
    body();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class TruthSource : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) const {
    testing::write_file(scratch_.path() / name, text);
    return scratch_.path() / name;
  }
  const testing::ScratchDir scratch_{testing::current_test_dir_name("truth")};
  const VehicleParams vehicle_ = testing::big_suv_params();
};

TEST_F(TruthSource, AHoleIsRefusedUnlessTheLimitsAcceptIt) {
  const std::string path = write("h.csv", rows_csv(60, 30)).string();
  LogFileSpec spec{path, carsim_column_map(), {}};
  EXPECT_NE(message_of([&] { read_log(spec, vehicle_); }).find(path + ":33: hole in the time column"),
            std::string::npos);
  spec.input.accept_time_gaps = true;
  const LogTruth log = read_log(spec, vehicle_);
  ASSERT_EQ(log.accepted_gaps.size(), 1u);
  EXPECT_EQ(log.accepted_gaps[0].line, 33u);
  EXPECT_EQ(log.file_rows, 60u);
  EXPECT_NE(accepted_gap_warning(path, log.accepted_gaps[0]).find(path + ":33: hole in the time column"),
            std::string::npos);
}

TEST_F(TruthSource, TheSizeCapHolds) {
  const std::string path = write("big.csv", rows_csv(2000)).string();
  LogFileSpec spec{path, carsim_column_map(), {}};
  spec.input.max_log_bytes = 1024;
  EXPECT_NE(message_of([&] { read_log(spec, vehicle_); }).find(path + ": file too large"), std::string::npos);
}

TEST_F(TruthSource, ATableInMemoryGivesTheFilesTrace) {
  const std::string text = rows_csv(80);
  const std::string path = write("t.csv", text).string();
  const LogTruth from_file = read_log(LogFileSpec{path, carsim_column_map(), {}}, vehicle_);
  const LogTruth from_table = log_from_table(parse_maneuver_csv(text, path), LogFileSpec{path, carsim_column_map(), {}}, vehicle_);
  EXPECT_EQ(from_table.trace.time_s, from_file.trace.time_s);
  EXPECT_EQ(from_table.trace.vy_mps, from_file.trace.vy_mps);
  EXPECT_EQ(from_table.trace.steer_rad, from_file.trace.steer_rad);
}

TEST_F(TruthSource, TheUniformStepIsTheMedianIntervalOfTheWindow) {
  std::string text = kHeader;  // 100 Hz, then 50 Hz from row 40: the median of the whole is 0.01 s
  double t = 0.0;
  for (int i = 0; i < 70; ++i, t += i < 40 ? 0.01 : 0.02) text += std::to_string(t) + ", 80, 0, 1, 0, 0, 0, 0\n";
  const Trace log = read_log(LogFileSpec{write("u.csv", text).string(), carsim_column_map(), {}}, vehicle_).trace;
  EXPECT_NEAR(uniform_truth(log, {}, "key 'window'").step_s, 0.01, 1e-12);
  TimeWindow late;
  late.start_s = 0.6;  // inside the 50 Hz part
  const UniformTruth part = uniform_truth(log, late, "key 'window'");
  EXPECT_NEAR(part.step_s, 0.02, 1e-12);
  for (std::size_t k = 1; k < part.trace.size(); ++k)
    EXPECT_NEAR(part.trace.time_s[k] - part.trace.time_s[k - 1], part.step_s, 1e-9);
}

SimulationRequest dlc_at(double speed_kmh) {
  SimulationRequest r;
  r.maneuver = "dlc";
  r.speed_kmh = speed_kmh;
  return r;
}

TEST(TruthSimulation, TheRotationTermsChangeOnlyTheSprungMassAccelerometer) {
  in_source_dir([] {
    const SimulationRequest plain = dlc_at(80);
    SimulationRequest rotation = plain;
    rotation.accelerometer_rotation_terms = true;
    const SimulatedTruth a = simulate(plain, "configs/vehicles/big_suv.json", {});
    const SimulatedTruth b = simulate(rotation, "configs/vehicles/big_suv.json", {});
    EXPECT_EQ(a.vehicle_path, "configs/vehicles/big_suv.json");
    const Trace& ta = a.result.trace;
    const Trace& tb = b.result.trace;
    EXPECT_EQ(ta.ay_mps2, tb.ay_mps2);
    EXPECT_EQ(ta.beta_rad, tb.beta_rad);
    EXPECT_NE(ta.ay_sm_mps2, tb.ay_sm_mps2);
    check_not_diverged(a, {});
  });
}

TEST(TruthSimulation, TheRequestsVehicleReplacesTheRunsAndErrorsNameTheirContext) {
  in_source_dir([] {
    SimulationRequest r = dlc_at(60);
    r.vehicle = "configs/vehicles/big_suv.json";
    EXPECT_EQ(simulate(r, "no/such/vehicle.json", {}).vehicle_path, r.vehicle);
    r.integration_step_s = 0.002;
    SimulationNames sweep;  // a sweep case's names (the log and patch fields stay empty)
    sweep.where = "case 'x'";
    sweep.integration_step = "simulate.integration_step_s";
    sweep.output_step = "simulate.output_step_s";
    EXPECT_EQ(message_of([&] { simulate(r, "", sweep); }).rfind("case 'x': simulate.integration_step_s: ", 0),
              0u);
    EXPECT_EQ(message_of([&] { simulate(r, "", {}); }).rfind("--integration-step-s: ", 0), 0u);
    r.integration_step_s = 0.001;
    r.output_step_s = 0.5;  // beyond the longest output step (0.1 s)
    EXPECT_EQ(message_of([&] { simulate(r, "", sweep); }).rfind("case 'x': simulate.output_step_s: ", 0), 0u);
    r.vehicle = "no/such/vehicle.json";
    r.output_step_s = 0.01;
    EXPECT_EQ(message_of([&] { simulate(r, "", sweep); }).rfind("case 'x': no/such/vehicle.json", 0), 0u);
  });
}

}  // namespace
}  // namespace sideslip
