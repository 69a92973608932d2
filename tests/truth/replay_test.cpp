// `simulate --replay` through the truth front end (truth/truth_source.hpp, replay): replaying the
// simulator's own output with the same vehicle reproduces it, a replay that spins out is reported with
// its time, and a log without steering or speed is refused naming the column.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sideslip/error.hpp"
#include "sideslip/eval/replay_validation.hpp"
#include "sideslip/formats/maneuver_csv_writer.hpp"
#include "sideslip/reports/replay_report.hpp"
#include "sideslip/sim/simulation_table.hpp"
#include "sideslip/truth/truth_source.hpp"
#include "support/cli_runner.hpp"
#include "support/replay_reproduction.hpp"
#include "support/source_dir.hpp"

namespace sideslip {
namespace {

namespace fs = std::filesystem;
const std::string kVehicle = "configs/vehicles/big_suv.json";

class Replay : public ::testing::Test {
 protected:
  // The simulator's own run of `maneuver` at `speed_kmh`, written as its CSV.
  std::string simulated_log(const std::string& maneuver, double speed_kmh) const {
    SimulationRequest r;
    r.maneuver = maneuver;
    r.speed_kmh = speed_kmh;
    const SimulatedTruth truth = simulate(r, kVehicle, {});
    const fs::path path = scratch_.path() / (maneuver + ".csv");
    testing::write_file(path, format_maneuver_csv(sim::simulation_table(truth.result)));
    return path.string();
  }
  ReplayRequest request(const std::string& log) const {
    ReplayRequest r;
    r.log.path = log;
    r.vehicle = kVehicle;
    return r;
  }
  const testing::ScratchDir scratch_{testing::current_test_dir_name("replay")};
};

// The bound and why it holds: support/replay_reproduction.hpp.
TEST_F(Replay, TheSimulatorsOwnOutputIsReproducedWithinIntegrationError) {
  testing::in_source_dir([&] {
    for (const auto& [maneuver, speed] : {std::pair{"dlc", 80.0}, std::pair{"slalom", 90.0}}) {
      SCOPED_TRACE(maneuver);
      const ReplayedTruth replayed = replay(request(simulated_log(maneuver, speed)), {});
      EXPECT_EQ(replay_outcome(replayed).status, "completed");
      const ReplayComparison c =
          compare_replay(replayed.simulated.result.trace, replayed.measured);
      EXPECT_GT(c.time_s.size(), 900u);
      testing::expect_within_integration_error(c);
    }
  });
}

TEST_F(Replay, TheLogsClockAndWindowCarryOver) {
  testing::in_source_dir([&] {
    ReplayRequest r = request(simulated_log("dlc", 80.0));
    r.window.start_s = 2.0;
    r.window.end_s = 6.0;
    const ReplayedTruth replayed = replay(r, {});
    const std::vector<double>& time = replayed.simulated.result.trace.time_s;
    EXPECT_NEAR(time.front(), 2.0, 1e-9);
    EXPECT_NEAR(time.back(), 6.0, 1e-9);
    EXPECT_NEAR(replayed.measured.time_s.front(), 2.0, 1e-9);
  });
}

TEST_F(Replay, ASpinIsReportedWithItsTimeAndNotScored) {
  testing::in_source_dir([&] {
    ReplayRequest r = request(simulated_log("slalom", 90.0));
    r.surface.mu_left = r.surface.mu_right = 0.2;  // the high-µ slalom's steering on ice
    const ReplayedTruth replayed = replay(r, {});
    const ReplayOutcome outcome = replay_outcome(replayed);
    EXPECT_EQ(outcome.status, "spun_out");
    EXPECT_GT(outcome.at_s, 1.0);
    EXPECT_LT(outcome.at_s, 11.0);
    const std::string table = format_replay_table(r.log.path, replayed, {});
    EXPECT_NE(table.find("SPUN OUT at"), std::string::npos);
    EXPECT_EQ(table.find("rms_err"), std::string::npos);  // no scores
  });
}

TEST_F(Replay, ALogWithoutSteeringOrSpeedIsRefusedNamingTheColumn) {
  testing::in_source_dir([&] {
    const fs::path no_steer = scratch_.path() / "no_steer.csv";
    testing::write_file(no_steer, "Time, Vx, Vy, AVz, Ax, Ay\n0, 80, 0, 0, 0, 0\n0.01, 80, 0, 0, 0, 0\n");
    const fs::path no_speed = scratch_.path() / "no_speed.csv";
    testing::write_file(no_speed, "Time, Vy, AVz, Ax, Ay, Steer_L1, Steer_R1\n0, 0, 0, 0, 0, 0, 0\n");
    const auto message = [&](const fs::path& p) {
      try {
        replay(request(p.string()), {});
      } catch (const InputError& e) {
        return std::string(e.what());
      }
      return std::string();
    };
    EXPECT_NE(message(no_steer).find("'Steer_L1'/'Steer_R1' (road-wheel angles)"), std::string::npos);
    EXPECT_NE(message(no_speed).find("missing required column 'Vx'"), std::string::npos);
  });
}

}  // namespace
}  // namespace sideslip
