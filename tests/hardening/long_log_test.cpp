// Long logs (issue 6): a one-hour log at 100 Hz (360 000 rows) runs end to end, and the peak resident
// memory of `sideslip run` is bounded by a multiple of the file size and does not grow with the number
// of estimators beyond their O(steps) error record. The file is generated once per test binary run.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "support/address_sanitizer.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {

constexpr int kRows = 360000;  // one hour at 100 Hz
constexpr double kStep_s = 0.01;
constexpr std::size_t kStepsAtT = 90000;  // rows span 3599.99 s: floor(3599.99 / 0.04) + 1

// A consistent plane trajectory in CarSim units: speed 72 km/h with a slow speed wave, a sinusoidal
// yaw rate (never below the gate for long) and the lateral velocity of a steady bicycle model, with
// ax = v̇x − r vy, ay = v̇y + r vx (the kinematic identities of the paper's README).
std::string one_hour_csv() {
  std::string out = "Time, Vx, Vy, AVz, Ax, Ay, Steer_L1, Steer_R1, AVy_L1, AVy_R1, AVy_L2, AVy_R2\n";
  out.reserve(static_cast<std::size_t>(kRows) * 110);
  constexpr double kPi = 3.14159265358979323846, g = 9.80665, wheel_radius_m = 0.38;
  for (int i = 0; i < kRows; ++i) {
    const double t = i * kStep_s;
    const double w_r = 2 * kPi / 7.0, w_v = 2 * kPi / 600.0;
    const double vx = 20.0 + 2.0 * std::sin(w_v * t), dvx = 2.0 * w_v * std::cos(w_v * t);
    const double r = 0.25 * std::sin(w_r * t), vy = -0.05 * vx * r,
                 dvy = -0.05 * (dvx * r + vx * 0.25 * w_r * std::cos(w_r * t));
    const double ax = dvx - r * vy, ay = dvy + r * vx, steer = 2.9 * r / vx;
    const double rpm = vx / wheel_radius_m * 60.0 / (2 * kPi);
    fmt::format_to(
        std::back_inserter(out),
        "{:.2f}, {:.6f}, {:.6f}, {:.6f}, {:.7f}, {:.7f}, {:.6f}, {:.6f}, {:.4f}, {:.4f}, {:.4f}, {:.4f}\n", t,
        vx * 3.6, vy * 3.6, r * 180 / kPi, ax / g, ay / g, steer * 180 / kPi, steer * 180 / kPi, rpm, rpm,
        rpm, rpm);
  }
  return out;
}

class LongLog : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir("long_log");
    csv_ = (*dir_ / "one_hour_100hz.csv").string();
    write_file(csv_, one_hour_csv());
    file_bytes_ = fs::file_size(csv_);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string config(const std::string& name, const std::string& ids) {
    const fs::path p = *dir_ / name;
    write_file(p, fmt::format(R"({{"estimators": {{"ids": [{}]}}}})", ids));
    return p.string();
  }
  static inline ScratchDir* dir_ = nullptr;
  static inline std::string csv_;
  static inline std::uintmax_t file_bytes_ = 0;
};

TEST_F(LongLog, OneHourAt100HzRunsEveryStep) {
  const Outcome o = run_sideslip({"run", csv_, "--format", "json"}, dir_->path());
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  ASSERT_EQ(j.at("results").size(), 3u);
  for (const auto& r : j.at("results")) {
    EXPECT_EQ(r.at("steps").get<std::size_t>(), kStepsAtT) << r.dump();
    EXPECT_EQ(r.at("fault_steps").get<std::size_t>(), 0u) << r.dump();
    EXPECT_TRUE(std::isfinite(r.at("max_abs_deg").get<double>())) << r.dump();
  }
  RecordProperty("peak_rss_kib", std::to_string(o.peak_rss_kib));
  RecordProperty("file_bytes", std::to_string(file_bytes_));
}

// The trace in memory is a few copies of the file's numbers (text, table, SI trace, resampled trace);
// nothing may scale with anything else. Bound: 8 × the file size (measured: see the hardening notes).
TEST_F(LongLog, PeakMemoryIsBoundedByTheTraceSize) {
  if (kUnderAsan) GTEST_SKIP() << "RSS under AddressSanitizer says nothing about the program";
  const Outcome o = run_sideslip({"run", csv_}, dir_->path());
  ASSERT_EQ(o.code, 0) << o.err;
  const double peak_bytes = 1024.0 * static_cast<double>(o.peak_rss_kib);
  EXPECT_LT(peak_bytes, 8.0 * static_cast<double>(file_bytes_))
      << "peak RSS " << o.peak_rss_kib << " KiB for a file of " << file_bytes_ << " bytes";
}

// One estimator or three: the only per-estimator memory is the error record, 8 bytes per scored step.
TEST_F(LongLog, PeakMemoryDoesNotGrowWithTheNumberOfEstimators) {
  if (kUnderAsan) GTEST_SKIP() << "RSS under AddressSanitizer says nothing about the program";
  const Outcome one = run_sideslip({"run", csv_, "--config", config("one.json", R"("ekf")")}, dir_->path());
  const Outcome three =
      run_sideslip({"run", csv_, "--config", config("three.json", R"("aoki", "fw", "ekf")")}, dir_->path());
  ASSERT_EQ(one.code, 0) << one.err;
  ASSERT_EQ(three.code, 0) << three.err;
  const double per_estimator_record_kib = 8.0 * kStepsAtT / 1024.0;
  const double allowed_kib = 2 * (2.0 * per_estimator_record_kib) + 4096.0;  // 2 more estimators, 4 MiB slack
  EXPECT_LT(static_cast<double>(three.peak_rss_kib - one.peak_rss_kib), allowed_kib)
      << "one estimator " << one.peak_rss_kib << " KiB, three " << three.peak_rss_kib << " KiB";
}

// A sweep of the one-hour log: 1 run or 12 runs (2 noise scales × 6 seeds) at --jobs 1 peak at the
// same memory (the truth is loaded once, each run's measurements are freed after it).
TEST_F(LongLog, SweepMemoryDoesNotGrowWithTheNumberOfSweepPoints) {
  if (kUnderAsan) GTEST_SKIP() << "RSS under AddressSanitizer says nothing about the program";
  const auto sweep = [&](const std::string& name, int seeds, const std::string& scales) {
    const fs::path config = *dir_ / (name + ".json");
    write_file(config,
               fmt::format(R"({{"name": "{}", "seeds": {}, "run": {{"sensors": {{"preset": "paper"}}}},
      "cases": [{{"name": "hour", "file": "{}"}}], "grid": [{{"key": "noise_scale", "values": [{}]}}],
      "tables": [{{"title": "t", "rows": [{{"label": "hour", "case": "hour"}}]}}]}})",
                           name, seeds, csv_, scales));
    return run_sideslip({"sweep", config.string(), "--out", (*dir_ / name).string(), "--jobs", "1"},
                        dir_->path());
  };
  const Outcome one = sweep("one_point", 1, "1");
  const Outcome twelve = sweep("twelve_points", 6, "0.5, 2");
  ASSERT_EQ(one.code, 0) << one.err;
  ASSERT_EQ(twelve.code, 0) << twelve.err;
  RecordProperty("sweep_1_run_peak_rss_kib", std::to_string(one.peak_rss_kib));
  RecordProperty("sweep_12_runs_peak_rss_kib", std::to_string(twelve.peak_rss_kib));
  EXPECT_LT(static_cast<double>(twelve.peak_rss_kib) - static_cast<double>(one.peak_rss_kib), 4096.0)
      << "one run " << one.peak_rss_kib << " KiB, twelve runs " << twelve.peak_rss_kib << " KiB";
  EXPECT_LT(1024.0 * static_cast<double>(twelve.peak_rss_kib), 8.0 * static_cast<double>(file_bytes_));
}

}  // namespace
}  // namespace sideslip::testing
