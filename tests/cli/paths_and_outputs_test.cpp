// Issue 28, items 2, 3 and 5: paths that survive install and outputs handled one way.
// - A relative path inside a config (vehicle, an external estimator's argv, a sweep case's file) is
//   looked up first in the config file's directory; the build-tree binary finds the source tree's data
//   from any directory; the first log line names the vehicle and config files read, by absolute path,
//   and stdout is what it was.
// - Every output's missing directories are created; an output under a file is refused before any work.
// - `-` reads the log from standard input, under the same size cap as a file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {

const std::string kBicycle = kSourceDir + "/tests/data/bicycle_sine_0p025.csv";
const std::string kVehicleFile = kSourceDir + "/configs/vehicles/big_suv.json";

class Paths : public CliTest {
 protected:
  Paths() : CliTest("cli", {}) {}
  std::string first_line(const std::string& text) const { return text.substr(0, text.find('\n')); }
};

TEST_F(Paths, BuildTreeBinaryFindsTheSourceTreesDataFromAnyDirectoryAndNamesIt) {
  const Outcome here = sideslip("run tests/data/bicycle_sine_0p025.csv", kSourceDir);
  ASSERT_EQ(here.code, 0) << here.err;
  const Outcome elsewhere = sideslip("run tests/data/bicycle_sine_0p025.csv", dir_);
  ASSERT_EQ(elsewhere.code, 0) << elsewhere.err;
  EXPECT_EQ(elsewhere.out, here.out);  // the log line goes to stderr only
  EXPECT_EQ(first_line(elsewhere.err),
            "sideslip: vehicle " + kVehicleFile + " (the default), no config (built-in defaults)");
  EXPECT_NE(elsewhere.err.find("sideslip: " + kSourceDir + "/tests/data/bicycle_sine_0p025.csv: 321 rows"),
            std::string::npos)
      << elsewhere.err;
}

TEST_F(Paths, AFileOfTheWorkingDirectoryShadowsTheShippedOneAndTheLogLineSaysSo) {
  fs::create_directories(dir_ / "configs/vehicles");
  fs::copy_file(kVehicleFile, dir_ / "configs/vehicles/big_suv.json");
  const Outcome o = sideslip("run '" + kBicycle + "'", dir_);
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(first_line(o.err), "sideslip: vehicle " + (dir_ / "configs/vehicles/big_suv.json").string() +
                                   " (the default), no config (built-in defaults)");
}

TEST_F(Paths, AConfigsRelativePathsAreLookedUpBesideItFirst) {
  // A config with its own vehicle and estimator script beside it, run from another directory.
  const fs::path mine = dir_ / "mine";
  fs::create_directories(mine);
  fs::create_directories(dir_ / "work");
  fs::copy_file(kVehicleFile, mine / "car.json");
  fs::copy_file(kSourceDir + "/examples/estimators/fw_observer.py", mine / "observer.py");
  write_file(mine / "cfg.json",
             R"({"vehicle": "car.json", "estimators": {"ids": ["fw", "py_fw"], "external": )"
             R"({"py_fw": {"command": ["python3", "observer.py"], "timeout_s": 10}}}})");
  const Outcome o = sideslip("run '" + kBicycle + "' --config '" + (mine / "cfg.json").string() + "'", dir_ / "work");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(first_line(o.err), "sideslip: vehicle " + (mine / "car.json").string() + ", config " +
                                   (mine / "cfg.json").string());
  EXPECT_NE(o.out.find("py_fw"), std::string::npos) << o.out;
  // The effective config names the files found, so that it runs the same from anywhere.
  const Outcome printed =
      sideslip("run --print-config --config '" + (mine / "cfg.json").string() + "'", dir_ / "work");
  ASSERT_EQ(printed.code, 0) << printed.err;
  EXPECT_NE(printed.out.find("\"vehicle\": \"" + (mine / "car.json").string() + "\""), std::string::npos)
      << printed.out;
  EXPECT_NE(printed.out.find("\"" + (mine / "observer.py").string() + "\""), std::string::npos) << printed.out;
  // A bare program name is never a file beside the config: PATH finds it.
  EXPECT_NE(printed.out.find("\"python3\""), std::string::npos) << printed.out;
}

TEST_F(Paths, ASweepCasesFileIsLookedUpBesideTheSweepConfig) {
  const fs::path mine = dir_ / "mine";
  fs::create_directories(mine);
  fs::copy_file(kBicycle, mine / "log.csv");
  write_file(mine / "s.json", R"({"name": "s", "cases": [{"name": "a", "file": "log.csv"}]})");
  const Outcome o = sideslip("sweep '" + (mine / "s.json").string() + "' --jobs 1 --out out", dir_);
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(first_line(o.err), "sweep: config " + (mine / "s.json").string() + ", vehicle " + kVehicleFile);
  EXPECT_NE(slurp(dir_ / "out/results.json").find((mine / "log.csv").string()), std::string::npos);
}

TEST_F(Paths, EveryOutputsMissingDirectoriesAreCreated) {
  const Outcome run = sideslip("run '" + kBicycle + "' --trace new/traces/t.csv", dir_);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "new/traces/t.csv"));
  const Outcome sim = sideslip("simulate --maneuver dlc --mu high --speed-kmh 60 -o sim/a/b.csv", dir_);
  ASSERT_EQ(sim.code, 0) << sim.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "sim/a/b.csv"));
  const Outcome fit = sideslip("identify '" + kBicycle + "' -o fit/x/car.json", dir_);
  ASSERT_EQ(fit.code, 0) << fit.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "fit/x/car.json"));
  const Outcome draft = sideslip("inspect '" + kBicycle + "' -o drafts/d/m.json", dir_);
  ASSERT_EQ(draft.code, 0) << draft.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "drafts/d/m.json"));
}

TEST_F(Paths, AnOutputUnderAFileIsRefusedBeforeAnyWork) {
  write("file.txt", "x");
  for (const std::string& args : std::vector<std::string>{"run '" + kBicycle + "' --trace file.txt/t/x.csv",
                                                         "simulate --maneuver dlc --speed-kmh 60 -o file.txt/x.csv",
                                                         "sweep configs/paper.json --out file.txt/out"}) {
    const Outcome o = sideslip(args, dir_);
    EXPECT_EQ(o.code, 2) << args;
    // One line: the refusal, before the run's log of its file and before any simulation.
    EXPECT_EQ(o.err.find('\n'), o.err.size() - 1) << args << "\n" << o.err;
    EXPECT_NE(o.err.find("cannot create the output directory: 'file.txt' is not a directory"), std::string::npos)
        << o.err;
  }
}

TEST_F(Paths, DashReadsTheLogFromStandardInput) {
  const Outcome file = sideslip("run '" + kBicycle + "'", dir_);
  const Outcome piped = sideslip("run - < '" + kBicycle + "'", dir_);
  ASSERT_EQ(piped.code, 0) << piped.err;
  EXPECT_EQ(piped.out, file.out);
  EXPECT_NE(piped.err.find("sideslip: standard input: 321 rows"), std::string::npos) << piped.err;
  const Outcome through_pipe = sideslip("run - --format json < '" + kBicycle + "'", dir_);
  EXPECT_EQ(through_pipe.code, 0) << through_pipe.err;
  const Outcome inspected = sideslip("inspect - < '" + kBicycle + "'", dir_);
  EXPECT_EQ(inspected.code, 0) << inspected.err;
  EXPECT_NE(inspected.out.find("CSV"), std::string::npos) << inspected.out;
  // The cap of a log holds for standard input too (input.max_log_mib, here 1 KiB).
  write("small.json", R"({"input": {"max_log_mib": 0.0009765625}})");
  const Outcome big = sideslip("run - --config small.json < '" + kBicycle + "'", dir_);
  EXPECT_EQ(big.code, 2);
  EXPECT_NE(big.err.find("standard input: file too large: more than 1024 bytes"), std::string::npos) << big.err;
}

}  // namespace
}  // namespace sideslip::testing
