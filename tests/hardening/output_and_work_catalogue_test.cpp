// The output and work-bound catalogue (issue 16): output targets that must not be clobbered, lost
// results on stdout, error reporting with stderr closed or full, a sweep's files as one set, temporaries
// left between link and rename, sweep names that escape out/, work bounds, no scored steps, unstable
// F&W gains, seeds beyond 64 bits. Entries of the first kind follow bad_input_catalogue_test.cpp: exit 2,
// one located message, nothing on stdout, nothing written (the entry form and its regex search:
// bad_input_check.hpp).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "bad_input_check.hpp"
#include "sideslip/formats/atomic_file.hpp"
#include "sideslip/reports/sweep_manifest.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {


std::vector<std::string> run_with_config(const std::string& config) {
  return {"run", kGoodCsv, "--vehicle", kBigSuvFile, "--config", config};
}

// A one-case sweep of the shipped DLC log; `extra` is spliced into the top-level object.
std::string sweep_json(const std::string& extra, const std::string& case_extra = "") {
  return "{\"seeds\": 1, \"proposed\": \"fw\", \"run\": {\"estimators\": {\"ids\": [\"aoki\", \"fw\"]}}, "
         "\"cases\": [{\"name\": "
         "\"dlc\", \"file\": \"" +
         kDlc + "\"" + case_extra + "}]" + extra + "}";
}

std::string simulated_sweep_json(const std::string& simulate_extra) {
  return "{\"seeds\": 1, \"cases\": [{\"name\": \"sim\", \"simulate\": {\"maneuver\": \"dlc\", "
         "\"speed_kmh\": 80" +
         simulate_extra + "}}]}";
}

const std::vector<BadInput>& output_and_work_catalogue() {
  static const std::vector<BadInput> cases = {
      // --- class 1: output targets ---
      {"TraceOntoTheInput",
       [](const ScratchDir& d) {
         const std::string in = file(d, "in.csv", slurp(kGoodCsv));
         return std::vector<std::string>{"run", in, "--vehicle", kBigSuvFile, "--trace", in};
       },
       "in\\.csv: is the input file '.*in\\.csv'; an output never overwrites an input"},
      {"TraceThroughASymlinkOntoTheInput",
       [](const ScratchDir& d) {
         const std::string in = file(d, "in.csv", slurp(kGoodCsv));
         fs::create_symlink("in.csv", d / "link.csv");
         return std::vector<std::string>{"run",    in,        "--vehicle",
                                         kBigSuvFile, "--trace", (d / "link.csv").string()};
       },
       "link\\.csv: is the input file '.*in\\.csv'"},
      {"TraceOntoTheVehicleFile",
       [](const ScratchDir& d) {
         const std::string v = file(d, "v.json", slurp(kBigSuvFile));
         return std::vector<std::string>{"run", kGoodCsv, "--vehicle", v, "--trace", v};
       },
       "v\\.json: is the input file"},
      {"TraceOntoTheConfigFile",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", "{\"seed\": 3}");
         return std::vector<std::string>{"run", kGoodCsv, "--vehicle", kBigSuvFile, "--config", c, "--trace", c};
       },
       "c\\.json: is the input file"},
      {"TraceOntoADirectory",
       [](const ScratchDir& d) {
         fs::create_directories(d / "adir");
         return std::vector<std::string>{"run",    kGoodCsv,  "--vehicle",
                                         kBigSuvFile, "--trace", (d / "adir").string()};
       },
       "adir: cannot write file: is a directory"},
      {"SimulateOutputOntoItsVehicle",
       [](const ScratchDir& d) {
         const std::string v = file(d, "v.json", slurp(kBigSuvFile));
         return std::vector<std::string>{"simulate", "--maneuver", "dlc", "--speed-kmh", "80", "--vehicle",
                                         v,          "-o",         v};
       },
       "v\\.json: is the input file"},
      {"SweepOutputOntoItsConfig",
       [](const ScratchDir& d) {
         // --out is the directory holding the config, which is named results.json.
         const std::string c = file(d, "results.json", sweep_json(""));
         return std::vector<std::string>{"sweep", c, "--out", d.path().string(), "--jobs", "1"};
       },
       "results\\.json: is the input file"},
      // Issue 27 class 1: identify, merge, a shard, the external estimator's script, stdout.
      {"IdentifyOutputOntoTheLog",
       [](const ScratchDir& d) {
         const std::string in = file(d, "in.csv", slurp(kDlc));
         return std::vector<std::string>{"identify", in, "--vehicle", kBigSuvFile, "-o", in};
       },
       "in\\.csv: is the input file '.*in\\.csv'; an output never overwrites an input"},
      {"IdentifyOutputThroughASymlinkOntoTheLog",
       [](const ScratchDir& d) {
         const std::string in = file(d, "in.csv", slurp(kDlc));
         fs::create_symlink("in.csv", d / "link.json");
         return std::vector<std::string>{"identify", in, "--vehicle", kBigSuvFile, "-o",
                                         (d / "link.json").string()};
       },
       "link\\.json: is the input file '.*in\\.csv'"},
      {"IdentifyOutputOntoTheVehicle",
       [](const ScratchDir& d) {
         const std::string v = file(d, "v.json", slurp(kBigSuvFile));
         return std::vector<std::string>{"identify", kDlc, "--vehicle", v, "-o", v};
       },
       "v\\.json: is the input file"},
      {"IdentifyOutputOntoTheConfig",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", "{\"seed\": 3}");
         return std::vector<std::string>{"identify", kDlc, "--vehicle", kBigSuvFile, "--config", c, "-o", c};
       },
       "c\\.json: is the input file"},
      {"SweepShardOntoItsConfig",
       [](const ScratchDir& d) {
         const std::string c = file(d, "shard_1_of_2.json", sweep_json(""));
         return std::vector<std::string>{"sweep", c, "--out", d.path().string(), "--shard", "1/2"};
       },
       "shard_1_of_2\\.json: is the input file"},
      {"MergeOutputThroughASymlinkOntoAShard",
       [](const ScratchDir& d) {
         fs::create_directories(d / "shards");
         file(d, "shards/shard_1_of_1.json", "{}");
         fs::create_directories(d / "out");
         fs::create_symlink((d / "shards" / "shard_1_of_1.json").string(), d / "out" / "results.csv");
         return std::vector<std::string>{"merge", (d / "shards").string(), "--out", (d / "out").string()};
       },
       "results\\.csv: is the input file '.*shard_1_of_1\\.json'"},
      {"TraceOntoTheExternalEstimatorsScript",
       [](const ScratchDir& d) {
         const std::string script = file(d, "est.py", "print('never run')\n");
         const std::string c = file(d, "c.json",
                                    "{\"estimators\": {\"ids\": [\"x\"], \"external\": {\"x\": "
                                    "{\"command\": [\"python3\", \"" +
                                        script + "\"]}}}}");
         return std::vector<std::string>{"run", kGoodCsv, "--vehicle", kBigSuvFile, "--config", c,
                                         "--trace", script};
       },
       "est\\.py: is the input file"},
      // Issue 27 class 2: a write the estimator never reads is bounded by timeout_s (it hung).
      {"ExternalEstimatorThatNeverReadsItsStdin",
       [](const ScratchDir& d) {
         const std::string c = file(
             d, "c.json",
             "{\"estimators\": {\"ids\": [\"x\"], \"period_s\": 0.01, \"external\": {\"x\": {\"command\": "
             "[\"sh\", \"" + kSourceDir + "/tests/hardening/estimator_processes/never_reads_stdin.sh\", \"" +
                 (d / "pids").string() + "\"], \"timeout_s\": 1}}}}");
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--config", c};
       },
       "external estimator 'x': step [0-9]+ .*: the process did not read the sample within timeout_s = 1 s"},
      // Issue 27 class 3: the JSON nesting limit on every value walked; numeric flags finite.
      {"SweepVehicleSimulationPatchNested100000Deep",
       [](const ScratchDir& d) {
         std::string deep;
         for (int i = 0; i < 100000; ++i) deep += "{\"a\": ";
         deep += "1";
         deep.append(100000, '}');
         return std::vector<std::string>{
             "sweep", file(d, "s.json",
                           simulated_sweep_json(", \"vehicle_simulation_patch\": " + deep))};
       },
       "s\\.json:1:[0-9]+: JSON nested deeper than 64 levels of objects and arrays"},
      {"RunConfigArrayNestedTooDeep",
       [](const ScratchDir& d) {
         return run_with_config(file(d, "c.json", "{\"seed\": " + std::string(65, '[') + std::string(65, ']') + "}"));
       },
       "c\\.json:1:[0-9]+: JSON nested deeper than 64 levels"},
      {"SweepGridKeyWithAThousandDots",
       [](const ScratchDir& d) {
         std::string key = "simulation";
         for (int i = 0; i < 1000; ++i) key += ".a";
         return std::vector<std::string>{
             "sweep", file(d, "s.json",
                           "{\"seeds\": 1, \"grid\": [{\"key\": \"" + key +
                               "\", \"values\": [1]}], \"cases\": [{\"name\": \"sim\", \"simulate\": "
                               "{\"maneuver\": \"dlc\", \"speed_kmh\": 80}}]}")};
       },
       "s\\.json: key 'grid\\[0\\]\\.key': more than 64 dotted components"},
      {"IdentifyDerivativeHalfWindowNaN",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"identify", kDlc, "--vehicle", kBigSuvFile, "-o", (d / "fit.json").string(),
                                         "--derivative-half-window-s", "nan"};
       },
       "--derivative-half-window-s must be a finite number \\(got 'nan'\\)"},
      // Issue 27 class 3: a required column the header lacks is named before any row is read (the
      // ragged row 3 is never reached; the missing column used to be found after every row was parsed).
      {"CsvMissingRequiredColumnBeforeARaggedRow",
       [](const ScratchDir& d) {
         std::string csv = slurp(kGoodCsv);
         const std::size_t header_end = csv.find('\n');
         std::string header = csv.substr(0, header_end);
         const std::size_t avz = header.find("AVz");
         header.replace(avz, 3, "AVq");
         return std::vector<std::string>{
             "run", file(d, "in.csv", header + "\n1,2\n" + csv.substr(header_end + 1)), "--vehicle", kBigSuvFile};
       },
       "in\\.csv: missing required column 'AVz'"},
      // --- class 6: sweep names ---
      {"SweepNameEscapesOut",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"sweep",
                                         file(d, "s.json", sweep_json(", \"name\": \"../../escape\""))};
       },
       "s\\.json: key 'name': '\\.\\./\\.\\./escape' contains '/'"},
      {"SweepNameIsDotDot",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"sweep", file(d, "s.json", sweep_json(", \"name\": \"..\""))};
       },
       "key 'name': '\\.\\.' is a relative directory"},
      {"SweepNameEmpty",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"sweep", file(d, "s.json", sweep_json(", \"name\": \"\""))};
       },
       "key 'name': '' is empty"},
      {"SweepNameWithControlByte",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"sweep", file(d, "s.json", sweep_json(", \"name\": \"a\\nb\""))};
       },
       "key 'name': .* contains a control character"},
      // --- class 8: work bounds ---
      {"SimulateIntegrationStepTooSmall",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"simulate",    "--maneuver", "dlc",
                                         "--speed-kmh", "80",         "--integration-step-s",
                                         "1e-7",        "-o",         (d / "sim.csv").string()};
       },
       "--integration-step-s: must be in \\[1e-05, 0\\.001\\] s \\(got 1e-07\\)"},
      {"SimulateOutputStepTooLarge",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"simulate",    "--maneuver", "dlc",
                                         "--speed-kmh", "80",         "--output-step-s",
                                         "100",         "-o",         (d / "sim.csv").string()};
       },
       "--output-step-s: must be in \\[the integration step 0\\.001 s, 0\\.1 s\\] \\(got 100\\)"},
      {"SimulateOutputStepBelowIntegrationStep",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"simulate",    "--maneuver", "dlc",
                                         "--speed-kmh", "80",         "--output-step-s",
                                         "0.0001",      "-o",         (d / "sim.csv").string()};
       },
       "--output-step-s: must be in"},
      {"SimulateTooManyIntegrationSteps",
       [](const ScratchDir& d) {
         // A 1000 s maneuver at 10 µs: 1e8 steps, five times the bound.
         std::string maneuver = slurp(kSourceDir + "/configs/maneuvers/constant_steer.json");
         return std::vector<std::string>{
             "simulate",
             "--maneuver",
             "constant_steer",
             "--speed-kmh",
             "80",
             "--maneuver-config",
             file(d, "m.json", maneuver.substr(0, maneuver.rfind('}')) + ", \"duration_s\": 1000}"),
             "--integration-step-s",
             "1e-5",
             "-o",
             (d / "sim.csv").string()};
       },
       "integration steps, more than the limit of 20000000|duration_s"},
      {"SweepCaseIntegrationStepTooSmall",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "sweep", file(d, "s.json", simulated_sweep_json(", \"integration_step_s\": 1e-9"))};
       },
       "s\\.json: key 'cases\\[0\\]\\.simulate\\.integration_step_s': must be in \\[1e-05, 0\\.001\\] s"},
      {"SweepCaseOutputStepTooLarge",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"sweep",
                                         file(d, "s.json", simulated_sweep_json(", \"output_step_s\": 5"))};
       },
       "key 'cases\\[0\\]\\.simulate\\.output_step_s': must be in"},
      {"SweepSeedsFlagBeyondTheCap",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"sweep", file(d, "s.json", sweep_json("")), "--seeds", "1000000"};
       },
       "--seeds: must be in \\[1, 100000\\] \\(got 1000000\\)"},
      {"SweepGridOfTooManyRuns",
       [](const ScratchDir& d) {
         // Four axes of 100 valid values each: 10^8 grid points.
         const auto values = [](double first, double step) {
           std::string v = "[";
           for (int i = 0; i < 100; ++i) v += (i ? ", " : "") + std::to_string(first + i * step);
           return v + "]";
         };
         std::string grid = ", \"grid\": [";
         for (const auto& [key, axis] : {std::pair{"noise_scale", values(1.0, 0.01)},
                                         std::pair{"estimators.fw.alpha", values(1.0, 0.01)},
                                         std::pair{"estimators.aoki.pole1_per_s", values(-5.0, -0.01)},
                                         std::pair{"metrics.settling_time_s", values(1.0, 0.01)}})
           grid += std::string(grid.back() == '[' ? "" : ", ") + "{\"key\": \"" + key +
                   "\", \"values\": " + axis + "}";
         grid += "]";
         return std::vector<std::string>{"sweep", file(d, "s.json", sweep_json(grid))};
       },
       "100000000 runs \\(1 cases x 100000000 grid points x seeds\\) is more than the limit of 2000000"},
      {"SweepEstimatedMemoryBeyondTheCap",
       [](const ScratchDir& d) {
         // 200 000 runs (within the run cap) of 100 000 seeds, simulated at 1 ms output: the truths and
         // records are estimated beyond 8 GiB.
         std::string values = "[";
         for (int i = 0; i < 20; ++i) values += (i ? ", " : "") + std::to_string(1.0 + i * 0.01);
         values += "]";
         return std::vector<std::string>{
             "sweep",
             file(d, "s.json",
                  "{\"seeds\": 100000, \"run\": {\"sensors\": {\"preset\": \"paper\"}}, \"cases\": "
                  "[{\"name\": "
                  "\"sim\", \"simulate\": {\"maneuver\": \"dlc\", \"speed_kmh\": 80, \"output_step_s\": "
                  "0.001}}], \"grid\": [{\"key\": \"noise_scale\", \"values\": " +
                      values + "}]}")};
       },
       "the sweep would need about [0-9.]+ GiB of memory, more than the limit of 8 GiB"},
      // --- class 9: no scored steps ---
      {"RunSettlingLongerThanTheManeuver",
       [](const ScratchDir& d) {
         return run_with_config(file(d, "c.json", R"({"metrics": {"settling_time_s": 1000}})"));
       },
       "c\\.json: key 'metrics\\.settling_time_s': 1000 s leaves no scored step"},
      {"RunSettlingEqualToTheSpanPlusOneStep",
       [](const ScratchDir& d) {
         // bicycle_sine_0p025.csv: 0 .. 19.975 s; scored needs t - t0 >= settling.
         return run_with_config(file(d, "c.json", R"({"metrics": {"settling_time_s": 19.99}})"));
       },
       "key 'metrics\\.settling_time_s': 19\\.99 s leaves no scored step"},
      // --- class 10: unstable F&W gains ---
      {"FwAlphaThousand",
       [](const ScratchDir& d) {
         return run_with_config(file(d, "c.json", R"({"estimators": {"fw": {"alpha": 1000}}})"));
       },
       "key 'estimators\\.fw\\.alpha': 1000 makes the observer unstable at T = 0\\.04 s"},
      {"FwAlphaAtTheStabilityLimit",
       [](const ScratchDir& d) {
         // 2 / (0.04 s · 10 rad/s) = 5: the eigenvalue reaches −1 at |r| = 10 rad/s.
         return run_with_config(file(d, "c.json", R"({"estimators": {"fw": {"alpha": 5}}})"));
       },
       "key 'estimators\\.fw\\.alpha': 5 makes the observer unstable .* alpha < 2 / \\(T \\* 10 rad/s\\) = "
       "5"},
      {"FwAlphaUnstableAtAShorterPeriod",
       [](const ScratchDir& d) {
         return run_with_config(
             file(d, "c.json", R"({"estimators": {"period_s": 0.01, "fw": {"alpha": 25}}})"));
       },
       "key 'estimators\\.fw\\.alpha': 25 makes the observer unstable at T = 0\\.01 s.* = 20"},
      // --- class 11: seeds ---
      {"SeedFlagBeyondSixtyFourBits",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run",    kGoodCsv, "--vehicle",
                                         kBigSuvFile, "--seed", "18446744073709551616"};
       },
       "--seed: 18446744073709551616 is beyond 2\\^64 - 1 = 18446744073709551615"},
      {"SeedFlagFarBeyondSixtyFourBits",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run",    kGoodCsv, "--vehicle",
                                         kBigSuvFile, "--seed", "99999999999999999999999"};
       },
       "--seed: 99999999999999999999999 is beyond 2\\^64 - 1"},
      {"SeedConfigBeyondSixtyFourBits",
       [](const ScratchDir& d) {
         return run_with_config(file(d, "c.json", R"({"seed": 18446744073709551616})"));
       },
       "c\\.json: key 'seed': must be <= 18446744073709551615 \\(got 1\\.8446744073709552e\\+19\\)"},
      {"SeedConfigNegative",
       [](const ScratchDir& d) { return run_with_config(file(d, "c.json", R"({"seed": -1})")); },
       "c\\.json: key 'seed': must be >= 0 \\(got -1\\)"},
  };
  return cases;
}

class OutputAndWorkCatalogue : public ::testing::TestWithParam<BadInput> {};

TEST_P(OutputAndWorkCatalogue, ExitsTwoWithOneLocatedMessageAndNoOutput) {
  const BadInput& c = GetParam();
  const ScratchDir dir("out_" + c.name);
  const std::vector<std::string> args = c.make(dir);
  // What the scratch dir holds before the run, with each file's bytes: nothing may change.
  std::vector<std::pair<fs::path, std::string>> before;
  for (const auto& e : fs::recursive_directory_iterator(dir.path()))
    if (e.is_regular_file()) before.emplace_back(e.path(), slurp(e.path()));
  const Outcome o = run_sideslip(args, dir.path());
  EXPECT_EQ(o.signal, 0) << "killed by signal " << o.signal << "\n" << o.err;
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out.substr(0, 2000);
  ASSERT_TRUE(o.err.ends_with("\n")) << o.err.substr(0, 2000);
  const std::size_t last_line = o.err.rfind('\n', o.err.size() - 2) + 1;
  const std::string message = o.err.substr(last_line);
  EXPECT_TRUE(message.starts_with("sideslip: error: ")) << o.err;
  EXPECT_EQ(o.err.find("error"), last_line + std::string("sideslip: ").size()) << o.err;
  EXPECT_TRUE(contains_regex(message, c.location)) << "expected /" << c.location << "/ in:\n" << message;
  for (const auto& [path, content] : before) {
    if (path.filename() == "child.stdout" || path.filename() == "child.stderr") continue;
    EXPECT_EQ(slurp(path), content) << path << " changed";
  }
  for (const auto& e : fs::recursive_directory_iterator(dir.path())) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find("sideslip-tmp"), std::string::npos) << e.path();
    EXPECT_NE(name, "sim.csv");
    EXPECT_NE(name, "manifest.json");
  }
  EXPECT_FALSE(fs::exists(fs::path(kSourceDir).parent_path() / "escape"));
}

INSTANTIATE_TEST_SUITE_P(Hardening, OutputAndWorkCatalogue, ::testing::ValuesIn(output_and_work_catalogue()),
                         [](const auto& info) { return info.param.name; });

// --- class 1: targets that are written through ---

TEST(OutputTargets, ASymlinkIsFollowedAndItsTargetKeepsItsPermissions) {
  const ScratchDir dir("target_symlink");
  const fs::path real = dir / "real.csv";
  write_file(real, "old\n");
  ::chmod(real.c_str(), 0600);
  fs::create_symlink("real.csv", dir / "link.csv");
  const Outcome o = run_sideslip(
      {"run", kGoodCsv, "--vehicle", kBigSuvFile, "--trace", (dir / "link.csv").string()}, dir.path());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(fs::read_symlink(dir / "link.csv"), "real.csv");
  struct stat st {};
  ASSERT_EQ(::stat(real.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_TRUE(slurp(real).starts_with("# sideslip "));
}

TEST(OutputTargets, A0600FileIsReplacedKeepingItsMode) {
  const ScratchDir dir("target_0600");
  const fs::path trace = dir / "trace.csv";
  write_file(trace, "old\n");
  ::chmod(trace.c_str(), 0600);
  ASSERT_EQ(
      run_sideslip({"run", kGoodCsv, "--vehicle", kBigSuvFile, "--trace", trace.string()}, dir.path()).code, 0);
  struct stat st {};
  ASSERT_EQ(::stat(trace.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_NE(slurp(trace), "old\n");
}

TEST(OutputTargets, AFifoIsStreamedNotReplaced) {
  const ScratchDir dir("target_fifo");
  const fs::path fifo = dir / "trace.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const pid_t pid =
      spawn_sideslip({"run", kGoodCsv, "--vehicle", kBigSuvFile, "--trace", fifo.string()}, dir.path());
  const std::string streamed = slurp(fifo);  // opens the reading end, reads to the writer's close
  const Outcome o = wait_for_sideslip(pid, dir.path());
  EXPECT_EQ(o.code, 0) << o.err;
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_TRUE(streamed.starts_with("# sideslip "));
  const fs::path file_trace = dir / "trace.csv";
  ASSERT_EQ(
      run_sideslip({"run", kGoodCsv, "--vehicle", kBigSuvFile, "--trace", file_trace.string()}, dir.path()).code,
      0);
  EXPECT_EQ(streamed, slurp(file_trace));
}

TEST(OutputTargets, ACharacterDeviceStaysOne) {
  const ScratchDir dir("target_devnull");
  for (const std::string& args : {std::string("simulate --maneuver dlc --speed-kmh 80 -o /dev/null"),
                                  "run '" + kGoodCsv + "' --vehicle '" + kBigSuvFile + "' --trace /dev/null"}) {
    const Outcome o = run_sideslip_shell(args, dir.path(), kSourceDir);
    EXPECT_EQ(o.code, 0) << args << "\n" << o.err;
    struct stat st {};
    ASSERT_EQ(::lstat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced by " << args;
  }
}

TEST(OutputTargets, ABlockDeviceIsRefused) {
  std::string device;
  for (const auto& e : fs::directory_iterator("/dev")) {
    struct stat st {};
    if (::lstat(e.path().c_str(), &st) == 0 && S_ISBLK(st.st_mode)) {
      device = e.path().string();
      break;
    }
  }
  if (device.empty()) GTEST_SKIP() << "no block device in /dev";
  const ScratchDir dir("target_block");
  const Outcome o = run_sideslip({"run", kGoodCsv, "--vehicle", kBigSuvFile, "--trace", device}, dir.path());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find(device + ": refusing to write output to a block device"), std::string::npos) << o.err;
}

// --- class 2: results lost on stdout ---

TEST(StandardStreams, AFullOrClosedStdoutIsAnErrorForEveryFormat) {
  const ScratchDir dir("stdout_full");
  for (const std::string format : {"table", "csv", "json"}) {
    for (const std::string redirect : {">/dev/full", ">&-"}) {
      const std::string command = "'" + kExe + "' run '" + kGoodCsv + "' --vehicle '" + kBigSuvFile +
                                  "' --format " + format + " " + redirect + " 2>'" + (dir / "err").string() +
                                  "'";
      const int status = std::system(command.c_str());
      ASSERT_TRUE(WIFEXITED(status)) << command;
      EXPECT_EQ(WEXITSTATUS(status), 2) << command;
      const std::string err = slurp(dir / "err");
      EXPECT_NE(err.find("sideslip: error: standard output: "), std::string::npos) << command << "\n" << err;
      EXPECT_NE(err.find(redirect == ">&-" ? "it is closed" : "No space left on device"), std::string::npos)
          << err;
    }
  }
  // --print-config and --help print results too.
  for (const std::string& args : {std::string("run --print-config"), std::string("sweep --help")}) {
    const int status = std::system(("'" + kExe + "' " + args + " >/dev/full 2>/dev/null").c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2) << args;
  }
}

// --- class 3: error reporting with stderr closed or full ---

TEST(StandardStreams, AClosedOrFullStderrNeverAbortsAndKeepsTheExitCode) {
  const ScratchDir dir("stderr_closed");
  struct Case {
    std::string args;
    int code;
  };
  const std::vector<Case> cases = {
      {"run /nonexistent.csv", 2},
      {"run '" + kGoodCsv + "' --vehicle '" + kBigSuvFile + "' --bogus", 2},
      {"sweep /nonexistent.json", 2},
      {"simulate --maneuver dlc --speed-kmh 80 -o '" + kGoodCsv + "/x.csv'", 2},  // a file in the way
      {"merge /nonexistent_dir", 2},
      {"run '" + kGoodCsv + "' --vehicle '" + kBigSuvFile + "'",
       0},  // the info line on stderr is lost, not fatal
      {"simulate --maneuver dlc --speed-kmh 80 -o '" + (dir / "sim.csv").string() + "'", 0},
  };
  for (const Case& c : cases) {
    for (const std::string redirect : {"2>&-", "2>/dev/full"}) {
      const std::string command = "'" + kExe + "' " + c.args + " >/dev/null " + redirect;
      const int status = std::system(("cd '" + kSourceDir + "' && " + command).c_str());
      ASSERT_TRUE(WIFEXITED(status)) << command;
      EXPECT_EQ(WEXITSTATUS(status), c.code) << command << " (134 = SIGABRT)";
    }
  }
}

// --- classes 4 and 5: the sweep's set, temporaries ---

class FaultPoint {
 public:
  explicit FaultPoint(const char* name) { ::setenv("SIDESLIP_FAULT_POINT", name, 1); }
  ~FaultPoint() { ::unsetenv("SIDESLIP_FAULT_POINT"); }
  FaultPoint(const FaultPoint&) = delete;
  FaultPoint& operator=(const FaultPoint&) = delete;
};

TEST(SweepOutputSet, AFailureMidWriteNeverLeavesAManifestOverAMixedSet) {
  const ScratchDir dir("sweep_set");
  const fs::path out = dir / "out";
  const std::string older = file(dir, "older.json", sweep_json(""));
  const std::string newer = file(dir, "newer.json",
                                 sweep_json("",
                                            ", \"run\": {\"seed\": 7, \"sensors\": "
                                            "{\"preset\": \"paper\"}}"));
  ASSERT_EQ(run_sideslip({"sweep", older, "--out", out.string(), "--jobs", "1"}, dir.path()).code, 0);
  ASSERT_FALSE(check_sweep_manifest(out.string()).has_value()) << *check_sweep_manifest(out.string());
  const std::string older_tables = slurp(out / "tables.md");
  {
    const FaultPoint fault("sweep-set-partial");  // killed after results.json of the new set
    const Outcome killed = run_sideslip({"sweep", newer, "--out", out.string(), "--jobs", "1"}, dir.path());
    EXPECT_EQ(killed.signal, SIGKILL);
  }
  // The directory now mixes the new results.json with the older results.csv and tables.md ...
  EXPECT_EQ(slurp(out / "tables.md"), older_tables);
  // ... and says so: no manifest claims they belong together.
  const std::optional<std::string> problem = check_sweep_manifest(out.string());
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("no manifest.json"), std::string::npos) << *problem;
  // A rerun completes the set.
  ASSERT_EQ(run_sideslip({"sweep", newer, "--out", out.string(), "--jobs", "2"}, dir.path()).code, 0);
  EXPECT_FALSE(check_sweep_manifest(out.string()).has_value());
  EXPECT_NE(slurp(out / "tables.md"), older_tables);
}

TEST(SweepOutputSet, TheManifestDetectsAFileOfAnotherSet) {
  const ScratchDir dir("sweep_manifest");
  const fs::path a = dir / "a", b = dir / "b";
  ASSERT_EQ(
      run_sideslip({"sweep", file(dir, "a.json", sweep_json("")), "--out", a.string()}, dir.path()).code, 0);
  ASSERT_EQ(run_sideslip({"sweep",
                          file(dir, "b.json",
                               sweep_json("",
                                          ", \"run\": {\"seed\": 9, \"sensors\": "
                                          "{\"preset\": \"paper\"}}")),
                          "--out", b.string()},
                         dir.path())
                .code,
            0);
  fs::copy_file(b / "results.csv", a / "results.csv", fs::copy_options::overwrite_existing);
  const std::optional<std::string> problem = check_sweep_manifest(a.string());
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("results.csv"), std::string::npos) << *problem;
}

TEST(SweepOutputSet, ManifestHashIsFnv1a64) {
  // The published FNV-1a 64-bit test vectors (offset basis, and "a").
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(Temporaries, ADeathBetweenLinkAndRenameLeavesANamedTemporaryTheNextRunRemoves) {
  const ScratchDir dir("temporary_after_link");
  const fs::path trace = dir / "trace.csv";
  write_file(trace, "older\n");
  const std::vector<std::string> args = {"run", kGoodCsv, "--vehicle", kBigSuvFile, "--trace", trace.string()};
  pid_t killed_pid = 0;
  {
    const FaultPoint fault("after-link");
    killed_pid = spawn_sideslip(args, dir.path());
    EXPECT_EQ(wait_for_sideslip(killed_pid, dir.path()).signal, SIGKILL);
  }
  EXPECT_EQ(slurp(trace), "older\n");  // the target is untouched
  const fs::path temporary = temporary_name_for(trace.string(), killed_pid);
  ASSERT_TRUE(fs::exists(temporary)) << temporary;
  EXPECT_EQ(temporary.filename().string(), ".trace.csv.sideslip-tmp." + std::to_string(killed_pid));
  // The next write into the directory removes the dead process's temporary and completes.
  const Outcome rerun = run_sideslip(args, dir.path());
  ASSERT_EQ(rerun.code, 0) << rerun.err;
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_TRUE(slurp(trace).starts_with("# sideslip "));
}

// --- class 7: the simulate summary ---

TEST(SimulateSummary, PeaksComeFromEveryIntegrationStepNotTheOutputSamples) {
  const ScratchDir dir("sim_summary");
  const auto peak_beta = [&](const std::string& output_step) {
    const Outcome o = run_sideslip({"simulate", "--maneuver", "dlc", "--speed-kmh", "80", "--output-step-s",
                                    output_step, "-o", (dir / "sim.csv").string()},
                                   dir.path());
    EXPECT_EQ(o.code, 0) << o.err;
    const std::size_t at = o.err.find("peak |beta| ");
    EXPECT_NE(at, std::string::npos) << o.err;
    return std::stod(o.err.substr(at + 12));
  };
  const double fine = peak_beta("0.001"), coarse = peak_beta("0.1");
  EXPECT_GT(fine, 1.0);  // the DLC at 80 km/h peaks near 1.6°
  // Every integration step is in both (the coarse run may end up to one output step later).
  EXPECT_NEAR(coarse, fine, 0.011);
}

// --- class 9: a sweep's unscored cell ---

TEST(NoScoredSteps, ASweepMarksTheCellAndWritesNoZero) {
  const ScratchDir dir("sweep_unscored");
  const fs::path out = dir / "out";
  const std::string config = file(dir, "s.json",
                                  sweep_json(", \"grid\": [{\"key\": \"metrics.settling_time_s\", "
                                             "\"values\": [0, 1000]}]"));
  const Outcome o = run_sideslip({"sweep", config, "--out", out.string()}, dir.path());
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string tables = slurp(out / "tables.md");
  EXPECT_NE(tables.find("n/a: settling time 1000 s, maneuver 9.92 s: no scored step"), std::string::npos)
      << tables;
  EXPECT_EQ(tables.find("0.000"), std::string::npos) << tables;
  // results.csv: rows of the scored grid point only (metrics.settling_time_s=0).
  const std::string csv = slurp(out / "results.csv");
  EXPECT_NE(csv.find(",0,"), std::string::npos);
  std::size_t rows_1000 = 0;
  for (std::size_t at = csv.find("1000"); at != std::string::npos; at = csv.find("1000", at + 1)) ++rows_1000;
  EXPECT_LE(rows_1000, 1u) << "the unscored point has rows:\n" << csv.substr(0, 3000);
}

// --- class 11: the seed round trip ---

TEST(Seeds, TheLargestSeedRoundTripsThroughPrintConfig) {
  const ScratchDir dir("seed_round_trip");
  const std::string config = file(dir, "c.json", R"({"seed": 18446744073709551615})");
  const Outcome first = run_sideslip({"run", "--config", config, "--print-config"}, dir.path());
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_NE(first.out.find("\"seed\": 18446744073709551615"), std::string::npos) << first.out;
  const std::string printed = file(dir, "printed.json", first.out);
  const Outcome second = run_sideslip({"run", "--config", printed, "--print-config"}, dir.path());
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_EQ(second.out, first.out);
  const Outcome flag = run_sideslip({"run", "--seed", "18446744073709551615", "--print-config"}, dir.path());
  EXPECT_EQ(flag.out, first.out);
}

}  // namespace
}  // namespace sideslip::testing

namespace sideslip::testing {
namespace {

// Issue 27 class 7: a 50:50 car runs Aoki with a bounded gain (a = b was refused as singular, b = a +
// 1e-7 m ran with l21 ~ 10⁷). Through the real executable on the shipped DLC: exit 0, every Aoki metric
// finite and of the size the shipped vehicle gets (the light sports car at 0.02 (a + b)).
TEST(AokiNearFiftyFifty, AnEqualAxleSplitRunsWithBoundedErrors) {
  const ScratchDir d("aoki_fifty_fifty");
  const std::string car = slurp(kSourceDir + "/configs/vehicles/light_sports_car.json");
  const std::string rear = "\"cg_to_rear_axle_m\": 1.1776";
  ASSERT_NE(car.find(rear), std::string::npos);
  std::vector<double> max_errors;
  for (const std::string b : {"1.1776", "1.1314", "1.1314001", "1.1313999"}) {
    std::string v = car;
    v.replace(v.find(rear), rear.size(), "\"cg_to_rear_axle_m\": " + b);
    const std::string path = file(d, "v.json", v);
    const Outcome o =
        run_sideslip({"run", kDlc, "--vehicle", path, "--estimators", "aoki", "--format", "csv"}, d.path());
    ASSERT_EQ(o.code, 0) << "b = " << b << ": " << o.err;
    const std::size_t row = o.out.find("\naoki,");
    ASSERT_NE(row, std::string::npos) << o.out;
    const double max_abs_deg = std::stod(o.out.substr(row + 6));
    EXPECT_TRUE(std::isfinite(max_abs_deg)) << b;
    max_errors.push_back(max_abs_deg);
  }
  // Inside the band the errors stay of the shipped split's size (no 10⁷ gain blowing up the noise).
  for (std::size_t i = 1; i < max_errors.size(); ++i)
    EXPECT_LT(max_errors[i], 3.0 * max_errors[0]) << "split " << i << ": " << max_errors[i] << " deg";
}

}  // namespace
}  // namespace sideslip::testing
