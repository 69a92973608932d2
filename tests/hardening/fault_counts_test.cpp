// The invalid-sample policy end to end: a log whose gyro reads 2000 deg/s for five samples (outside the
// physical envelope, src/estimators/estimator_validation.hpp) runs, every estimator flags and skips
// exactly those five steps, the result carries the count, and every printed number is finite.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {

TEST(FaultCounts, SamplesOutsideTheEnvelopeAreCountedAndSkipped) {
  const ScratchDir dir("fault_counts");
  std::string csv = "Time, Vx, Vy, AVz, Ax, Ay, Steer_L1, Steer_R1\n";
  for (int k = 0; k < 100; ++k) {  // at T = 0.04 s exactly: one row per estimator step
    const double yaw_rate_deg_s = (k >= 30 && k < 35) ? 2000.0 : 0.0;
    csv += std::to_string(0.04 * k) + ", 72, 0, " + std::to_string(yaw_rate_deg_s) + ", 0, 0, 0, 0\n";
  }
  write_file(dir / "spikes.csv", csv);
  for (const std::string noise : {"none", "paper"}) {
    const Outcome o = run_sideslip(
        {"run", (dir / "spikes.csv").string(), "--noise", noise, "--format", "json"}, dir.path());
    ASSERT_EQ(o.code, 0) << o.err;
    const auto j = nlohmann::json::parse(o.out);
    ASSERT_EQ(j.at("results").size(), 3u);
    for (const auto& r : j.at("results")) {
      EXPECT_EQ(r.at("fault_steps").get<int>(), 5) << noise << " " << r.dump();
      EXPECT_EQ(r.at("steps").get<int>(), 100) << r.dump();
      for (const char* key : {"max_abs_deg", "mean_abs_deg", "rms_deg", "bias_deg", "p95_abs_deg"}) {
        EXPECT_TRUE(std::isfinite(r.at(key).get<double>())) << key << " " << r.dump();
      }
      // On this straight run (β = 0 throughout) the skipped samples leave no trace: the error stays
      // at the noise level, far from what a 2000 deg/s yaw rate would do to the kinematic models.
      EXPECT_LT(r.at("max_abs_deg").get<double>(), 1.0) << noise << " " << r.dump();
    }
  }
}

}  // namespace
}  // namespace sideslip::testing
