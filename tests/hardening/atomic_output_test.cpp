// Atomic outputs (issue 6): a `sideslip run --trace` killed with SIGKILL at any moment leaves either
// no trace file or the complete one, never a partial file or a temporary; a rerun completes and
// writes the same bytes as an uninterrupted run. (The sweep's own SIGKILL test needs `sideslip sweep`.)
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <iterator>
#include <thread>

#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {

// Ten minutes at 100 Hz of a consistent turn-and-straight pattern, CarSim units.
std::string ten_minute_csv() {
  std::string out = "Time, Vx, Vy, AVz, Ax, Ay, Steer_L1, Steer_R1\n";
  constexpr double kPi = 3.14159265358979323846, g = 9.80665;
  for (int i = 0; i < 60000; ++i) {
    const double t = i * 0.01, vx = 20.0, r = 0.2 * std::sin(2 * kPi * t / 5.0);
    const double vy = -0.05 * vx * r, dvy = -0.05 * vx * 0.2 * (2 * kPi / 5.0) * std::cos(2 * kPi * t / 5.0);
    fmt::format_to(std::back_inserter(out),
                   "{:.2f}, {:.5f}, {:.6f}, {:.6f}, {:.7f}, {:.7f}, {:.6f}, {:.6f}\n", t, vx * 3.6, vy * 3.6,
                   r * 180 / kPi, -r * vy / g, (dvy + r * vx) / g, 2.9 * r / vx * 180 / kPi,
                   2.9 * r / vx * 180 / kPi);
  }
  return out;
}

// Names in `dir` that are neither inputs nor the captures: temporaries and partial results.
std::vector<std::string> leftovers(const fs::path& dir, const std::string& allowed_output) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name == "in.csv" || name == "child.stdout" || name == "child.stderr" || name == allowed_output)
      continue;
    names.push_back(name);
  }
  return names;
}

TEST(AtomicOutput, SigkillAtAnyMomentLeavesNoPartialTraceAndARerunCompletes) {
  const ScratchDir dir("sigkill");
  const std::string csv = (dir / "in.csv").string();
  write_file(csv, ten_minute_csv());
  const std::string trace = (dir / "trace.csv").string();
  const std::vector<std::string> args = {"run", csv, "--trace", trace};

  const auto start = std::chrono::steady_clock::now();
  const Outcome reference_run = run_sideslip(args, dir.path());
  const auto duration = std::chrono::steady_clock::now() - start;
  ASSERT_EQ(reference_run.code, 0) << reference_run.err;
  const std::string reference = slurp(trace);
  ASSERT_GT(reference.size(), 1000u);

  // Kill at 2 % … 100 % of the run time, denser near the end where the file is written.
  for (double fraction : {0.02, 0.1, 0.3, 0.5, 0.7, 0.8, 0.85, 0.9, 0.93, 0.96, 0.98, 0.99, 1.0}) {
    fs::remove(trace);
    const pid_t pid = spawn_sideslip(args, dir.path());
    std::this_thread::sleep_for(std::chrono::duration_cast<std::chrono::microseconds>(duration * fraction));
    ::kill(pid, SIGKILL);
    const Outcome killed = wait_for_sideslip(pid, dir.path());
    EXPECT_TRUE(killed.signal == SIGKILL || killed.code == 0) << fraction;
    if (fs::exists(trace)) {
      EXPECT_EQ(slurp(trace), reference) << "partial trace after a kill at " << fraction;
    }
    EXPECT_TRUE(leftovers(dir.path(), "trace.csv").empty())
        << "left behind after a kill at " << fraction << ": "
        << ::testing::PrintToString(leftovers(dir.path(), "trace.csv"));
  }
  const Outcome rerun = run_sideslip(args, dir.path());
  EXPECT_EQ(rerun.code, 0) << rerun.err;
  EXPECT_EQ(slurp(trace), reference);
  EXPECT_EQ(rerun.out, reference_run.out);
}

}  // namespace
}  // namespace sideslip::testing
