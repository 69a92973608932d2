// The command line's usage errors in plain words, through the real executable: a mistyped command or
// flag is named with the closest registered name, `help` and `-V`/`--version` work everywhere, range
// errors say what the flag needs, and every usage error is one line and exit 2.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdio>
#include <string>

#include "sideslip/sim/shipped_maneuvers.hpp"
#include "sideslip/version.hpp"
#include "support/cli_runner.hpp"

namespace {

using sideslip::testing::kSourceDir;
using sideslip::testing::Outcome;

const std::string kCsv = kSourceDir + "/tests/data/bicycle_sine_0p025.csv";

class UsageMessages : public sideslip::testing::SourceDirCliTest {
 protected:
  UsageMessages() : SourceDirCliTest("cli") {}

  // A usage error: exit 2, nothing on stdout, exactly one line on stderr, equal to `message`.
  void expect_usage_error(const std::string& args, const std::string& message) const {
    const Outcome o = sideslip(args);
    EXPECT_EQ(o.code, 2) << args << "\n" << o.err;
    EXPECT_TRUE(o.out.empty()) << args << "\n" << o.out;
    EXPECT_EQ(o.err, "sideslip: error: " + message + "\n") << args;
  }
};

TEST_F(UsageMessages, UnknownCommandSuggestsTheClosest) {
  expect_usage_error("rn x.csv", "unknown command 'rn'; did you mean 'run'?");
  expect_usage_error("simualte", "unknown command 'simualte'; did you mean 'simulate'?");
  expect_usage_error("swep configs/paper.json", "unknown command 'swep'; did you mean 'sweep'?");
  expect_usage_error("marge out", "unknown command 'marge'; did you mean 'merge'?");
}

TEST_F(UsageMessages, UnknownCommandFarFromEveryNameListsThem) {
  expect_usage_error("plot",
                     "unknown command 'plot' (known: run, simulate, sweep, merge, identify, inspect, help)");
}

TEST_F(UsageMessages, HelpPrintsTheHelpOfTheAppOrOfACommand) {
  const Outcome app = sideslip("help");
  EXPECT_EQ(app.code, 0) << app.err;
  const Outcome flag = sideslip("--help");
  EXPECT_EQ(app.out, flag.out);
  for (const char* command : {"run", "simulate", "sweep", "merge"})
    EXPECT_NE(app.out.find(command), std::string::npos);
  const Outcome run = sideslip("help run");
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out, sideslip("run --help").out);
  EXPECT_NE(run.out.find("--seed"), std::string::npos) << run.out;
  expect_usage_error("help rn", "unknown command 'rn'; did you mean 'run'?");
}

TEST_F(UsageMessages, VersionEverywhereIsTheLibrarysVersionAndCommit) {
  const std::string line = "sideslip " + std::string(sideslip::version()) + " (commit " +
                           std::string(sideslip::git_commit()) + ")\n";
  for (const char* args : {"--version", "-V", "run --version", "run -V", "simulate --version",
                           "sweep --version", "merge --version"}) {
    const Outcome o = sideslip(args);
    EXPECT_EQ(o.code, 0) << args << "\n" << o.err;
    EXPECT_EQ(o.out, line) << args;
  }
}

TEST_F(UsageMessages, VersionComesFromCMakeAndTheCommitFromGit) {
  // The version is CMake's project(VERSION) (three numbers); the commit is HEAD of this checkout.
  const std::string v(sideslip::version());
  EXPECT_EQ(std::count(v.begin(), v.end(), '.'), 2) << v;
  EXPECT_EQ(v.find_first_not_of("0123456789."), std::string::npos) << v;
  const std::string commit(sideslip::git_commit());
  FILE* git = ::popen(("git -C '" + kSourceDir + "' rev-parse --short=12 HEAD 2>/dev/null").c_str(), "r");
  ASSERT_NE(git, nullptr);
  char buffer[64] = {};
  const bool got = std::fgets(buffer, sizeof buffer, git) != nullptr;
  const int status = ::pclose(git);
  if (!got || status != 0) {
    EXPECT_EQ(commit, "unknown");
    return;
  }
  std::string head(buffer);
  head.erase(head.find_last_not_of("\n") + 1);
  ASSERT_EQ(head.size(), 12u);
  // The build saw HEAD (a commit made after the build would make this test fail until rebuilt, as
  // it should: the binary would report the wrong commit).
  EXPECT_TRUE(commit == head || commit == head + "-dirty") << commit << " vs HEAD " << head;
}

TEST_F(UsageMessages, UnknownFlagSuggestsTheClosestFlagOfItsCommand) {
  expect_usage_error("run '" + kCsv + "' --sed 3",
                     "unknown option '--sed' for 'run'; did you mean '--seed'?");
  expect_usage_error("run '" + kCsv + "' --formt=json",
                     "unknown option '--formt' for 'run'; did you mean '--format'?");
  expect_usage_error("sweep configs/paper.json --job 2",
                     "unknown option '--job' for 'sweep'; did you mean '--jobs'?");
  expect_usage_error("simulate --maneuver dlc -o x.csv --speed-kmph 80",
                     "unknown option '--speed-kmph' for 'simulate'; did you mean '--speed-kmh'?");
  expect_usage_error("--verison",
                     "unknown option '--verison' before the command; did you mean '--version'? "
                     "(usage: sideslip COMMAND [OPTIONS], see --help)");
}

TEST_F(UsageMessages, RangeErrorsInPlainWords) {
  expect_usage_error("sweep configs/paper.json --jobs 0", "--jobs must be >= 1 (got 0)");
  expect_usage_error("sweep configs/paper.json --seeds 0", "--seeds must be >= 1 (got 0)");
  expect_usage_error("sweep configs/paper.json --jobs two", "--jobs must be a whole number >= 1 (got 'two')");
  expect_usage_error("run '" + kCsv + "' --seed ''", "--seed must be a whole number >= 0 (got '')");
  expect_usage_error("run '" + kCsv + "' --seed -1", "--seed must be a whole number >= 0 (got '-1')");
  expect_usage_error("run '" + kCsv + "' --seed 1.5", "--seed must be a whole number >= 0 (got '1.5')");
}

TEST_F(UsageMessages, MistypedEnumeratedValuesSuggestTheClosest) {
  expect_usage_error("run '" + kCsv + "' --format jsn",
                     "--format: 'jsn' is not one of table, json, csv; did you mean 'json'?");
  expect_usage_error("run '" + kCsv + "' --noise papr",
                     "--noise: 'papr' is not one of paper, none; did you mean 'paper'?");
  expect_usage_error("inspect '" + kCsv + "' --format tabl",
                     "--format: 'tabl' is not one of table, json; did you mean 'table'?");
  expect_usage_error(
      "simulate --maneuver dlx -o x.csv",
      fmt::format("--maneuver: 'dlx' is not one of {}; did you mean 'dlc'?",
                  fmt::join(sideslip::sim::kShippedManeuvers, ", ")));
  expect_usage_error("simulate --maneuver dlc --mu hgh -o x.csv",
                     "--mu: 'hgh' is not high, low, split, or a friction value; did you mean 'high'?");
  // Far from every value: the list alone.
  expect_usage_error("run '" + kCsv + "' --format xml", "--format: 'xml' is not one of table, json, csv");
}

TEST_F(UsageMessages, ARemovedEstimatorIdSaysWhenAndWhy) {
  expect_usage_error("run '" + kCsv + "' --estimators aoki,ukf",
                     "--estimators: estimator id 'ukf' was removed in 0.2.0: it equalled 'ekf' on this model "
                     "(known: aoki, fw, ekf, fusion)");
}

TEST_F(UsageMessages, RunWithSeveralFilesPointsToSweep) {
  expect_usage_error(
      "run '" + kCsv + "' '" + kCsv + "'",
      "'run' takes one maneuver file, '" + kCsv +
          "' is one more; several files are run by 'sideslip sweep' (a sweep config lists them "
          "as cases, see 'sideslip help sweep')");
  expect_usage_error("identify '" + kCsv + "' extra -o x.json",
                     "unexpected argument 'extra' for 'identify' (see 'sideslip help identify')");
}

TEST_F(UsageMessages, AValidFlagValueStillRuns) {
  const Outcome o = sideslip("run '" + kCsv + "' --seed 0 --format csv");
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.out.rfind("estimator,", 0), 0u) << o.out;
}

}  // namespace
