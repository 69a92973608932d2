// Issue 27 class 2: external estimator processes never outlive the tool or hang it. Real children (the
// shell scripts in estimator_processes/) that never read, leave helpers holding stdout or running in
// the background, or are waiting when the tool gets SIGTERM/SIGINT. Each script writes its pids; after
// the tool ends, none may be alive (kill(pid, 0) and /proc state, as ps shows), within bounded time.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bad_input_check.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {

using Clock = std::chrono::steady_clock;

const std::string kScripts = kSourceDir + "/tests/hardening/estimator_processes/";

// Alive as ps shows it: the pid exists and is not a zombie (an orphan's zombie waits for a reaper that a
// container's init may never be).
bool alive(pid_t pid) {
  if (::kill(pid, 0) != 0) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')');
  return close == std::string::npos || close + 2 >= text.size() || text[close + 2] != 'Z';
}

std::vector<pid_t> pids_in(const fs::path& file) {
  std::vector<pid_t> pids;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.find_first_not_of("0123456789") == std::string::npos)
      pids.push_back(static_cast<pid_t>(std::stol(line)));
  return pids;
}

// Every pid gone within 5 s (SIGKILL is immediate; the bound absorbs a loaded machine).
void expect_no_survivor(const fs::path& pid_file, std::size_t expected_count) {
  const std::vector<pid_t> pids = pids_in(pid_file);
  EXPECT_EQ(pids.size(), expected_count) << slurp(pid_file);
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  for (const pid_t pid : pids) {
    while (alive(pid) && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_FALSE(alive(pid)) << "process " << pid << " survived the tool";
    if (alive(pid)) ::kill(pid, SIGKILL);  // do not leave it to the next test
  }
}

std::string external_config(const ScratchDir& d, const std::string& script, const fs::path& pid_file,
                            double timeout_s, const std::string& extra = "") {
  return file(d, "c.json",
              "{\"estimators\": {\"ids\": [\"x\"], " + extra + "\"external\": {\"x\": {\"command\": [\"sh\", \"" +
                  kScripts + script + "\", \"" + pid_file.string() + "\"], \"timeout_s\": " +
                  std::to_string(timeout_s) + "}}}}");
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

TEST(EstimatorProcesses, AChildThatNeverReadsIsATimeoutOfTheWriteNotAHang) {
  const ScratchDir d("never_reads");
  // T = 0.01 s on the DLC: about 990 step lines of ~110 bytes, more than a 64 KiB pipe holds.
  const std::string c = external_config(d, "never_reads_stdin.sh", d / "pids", 1.0, "\"period_s\": 0.01, ");
  const auto start = Clock::now();
  const Outcome o = run_sideslip({"run", kDlc, "--vehicle", kBigSuvFile, "--config", c}, d.path());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("external estimator 'x': step "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("the process did not read the sample within timeout_s = 1 s"), std::string::npos)
      << o.err;
  EXPECT_LT(seconds_since(start), 8.0);
  expect_no_survivor(d / "pids", 2);
}

TEST(EstimatorProcesses, AHelperHoldingStdoutNeitherBlocksNorIsCalledANonExit) {
  const ScratchDir d("holds_stdout");
  const std::string c = external_config(d, "helper_holds_stdout.sh", d / "pids", 5.0);
  const auto start = Clock::now();
  const Outcome o =
      run_sideslip({"run", kSineLogFile, "--vehicle", kBigSuvFile, "--config", c, "--estimators", "x"}, d.path());
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.err.find("did not exit"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("sideslip: warning: external estimator 'x': the process exited, but a process it "
                       "started still held its standard output; that process group was ended"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.out.find("\nx "), std::string::npos) << o.out;
  EXPECT_LT(seconds_since(start), 5.0);  // not timeout_s, not the helper's 30 s
  expect_no_survivor(d / "pids", 2);
}

TEST(EstimatorProcesses, ASuccessfulRunEndsTheHelpersItsEstimatorStarted) {
  const ScratchDir d("helper_run");
  const std::string c = external_config(d, "helper_in_background.sh", d / "pids", 5.0);
  const Outcome o =
      run_sideslip({"run", kSineLogFile, "--vehicle", kBigSuvFile, "--config", c, "--estimators", "x"}, d.path());
  EXPECT_EQ(o.code, 0) << o.err;
  expect_no_survivor(d / "pids", 2);
}

TEST(EstimatorProcesses, ASuccessfulSweepEndsEveryRunsHelpers) {
  const ScratchDir d("helper_sweep");
  const std::string sweep = file(
      d, "s.json",
      "{\"seeds\": 3, \"proposed\": \"x\", \"run\": {\"vehicle\": \"" + kBigSuvFile +
          "\", \"estimators\": {\"ids\": [\"x\"], \"external\": {\"x\": {\"command\": [\"sh\", \"" + kScripts +
          "helper_in_background.sh\", \"" + (d / "pids").string() + "\"]}}}}, \"cases\": [{\"name\": \"c\", "
          "\"file\": \"" + kSineLogFile + "\"}]}");
  const Outcome o = run_sideslip({"sweep", sweep, "--out", (d / "out").string(), "--jobs", "2"}, d.path());
  EXPECT_EQ(o.code, 0) << o.err;
  expect_no_survivor(d / "pids", 6);  // 3 runs × (the shell, its helper)
}

// SIGTERM and SIGINT (what Ctrl-C sends to the tool; the estimator's own group does not get it) while
// the tool waits for an answer: the tool dies of the signal and takes the estimator's group with it.
TEST(EstimatorProcesses, SigtermAndSigintToTheToolEndTheEstimatorsGroup) {
  for (const int signal_number : {SIGTERM, SIGINT}) {
    const ScratchDir d("signal_" + std::to_string(signal_number));
    const std::string c = external_config(d, "slow_to_answer.sh", d / "pids", 60.0);
    const pid_t tool =
        spawn_sideslip({"run", kSineLogFile, "--vehicle", kBigSuvFile, "--config", c, "--estimators", "x"}, d.path());
    const auto deadline = Clock::now() + std::chrono::seconds(20);
    while (slurp(d / "pids").find("ready") == std::string::npos && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_NE(slurp(d / "pids").find("ready"), std::string::npos) << "the estimator never started";
    const auto start = Clock::now();
    ASSERT_EQ(::kill(tool, signal_number), 0);
    const Outcome o = wait_for_sideslip(tool, d.path());
    EXPECT_EQ(o.signal, signal_number) << o.err;
    EXPECT_LT(seconds_since(start), 5.0);
    expect_no_survivor(d / "pids", 2);
  }
}

}  // namespace
}  // namespace sideslip::testing
