// The replay report's measures (eval/replay_validation.hpp) against what follows from their definitions:
// a perfect copy scores 0 / R² 1 / lag 0, a copy scaled by (1 + ε) has nrms = |ε| exactly, a delayed copy
// is found at its delay, R² is 1 − SSE/SST.
#include "sideslip/eval/replay_validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sideslip {
namespace {

constexpr double kDt = 0.01;

// A band-limited test signal: two sines, zero over the first and last second (quiet ends, as a
// straight before and after a manoeuvre), 10 s at 100 Hz.
std::vector<double> manoeuvre(double delay_s = 0.0) {
  std::vector<double> v;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * kDt - delay_s;
    v.push_back(t < 1.0 || t > 9.0 ? 0.0 : std::sin(0.8 * (t - 1.0)) * std::sin(2.1 * (t - 1.0)));
  }
  return v;
}

TEST(ReplayValidation, APerfectCopyHasNoErrorFullR2AndNoLag) {
  const std::vector<double> m = manoeuvre();
  const SignalAgreement a = signal_agreement(m, m, kDt);
  EXPECT_EQ(a.rms_error, 0.0);
  EXPECT_EQ(a.max_abs_error, 0.0);
  EXPECT_EQ(a.normalised_rms, 0.0);
  EXPECT_EQ(a.r_squared, 1.0);
  EXPECT_EQ(a.lag_s, 0.0);
}

TEST(ReplayValidation, AScaledCopyHasTheScaleErrorAsNrms) {
  const std::vector<double> m = manoeuvre();
  std::vector<double> s = m;
  for (double& x : s) x *= 1.1;  // e = 0.1 m: rms e / rms m = 0.1 whatever m is
  const SignalAgreement a = signal_agreement(s, m, kDt);
  EXPECT_NEAR(a.normalised_rms, 0.1, 1e-12);
  double sse = 0.0, sst = 0.0, mean = 0.0, max_m = 0.0;
  for (double x : m) mean += x / static_cast<double>(m.size());
  for (double x : m) {
    sse += 0.01 * x * x;
    sst += (x - mean) * (x - mean);
    max_m = std::max(max_m, std::abs(x));
  }
  EXPECT_NEAR(a.r_squared, 1.0 - sse / sst, 1e-12);
  EXPECT_NEAR(a.max_abs_error, 0.1 * max_m, 1e-12);
  EXPECT_EQ(a.lag_s, 0.0);  // a gain error is no delay
}

TEST(ReplayValidation, ADelayedCopyIsFoundAtItsDelayEitherWay) {
  const std::vector<double> m = manoeuvre();
  EXPECT_NEAR(signal_agreement(manoeuvre(0.13), m, kDt).lag_s, 0.13, 1e-12);    // the simulation lags
  EXPECT_NEAR(signal_agreement(manoeuvre(-0.27), m, kDt).lag_s, -0.27, 1e-12);  // it leads
  // Beyond the searched ±1 s the lag stays inside it.
  EXPECT_LE(std::abs(signal_agreement(manoeuvre(1.5), m, kDt).lag_s), kMaxLag_s);
}

TEST(ReplayValidation, AConstantOffsetIsItsOwnRmsAndMaxError) {
  const std::vector<double> m = manoeuvre();
  std::vector<double> s = m;
  for (double& x : s) x += 0.25;
  const SignalAgreement a = signal_agreement(s, m, kDt);
  EXPECT_NEAR(a.rms_error, 0.25, 1e-12);
  EXPECT_NEAR(a.max_abs_error, 0.25, 1e-12);
  EXPECT_EQ(a.lag_s, 0.0);  // the covariance removes the means
}

TEST(ReplayValidation, AMeasuredZeroHasNoNrmsOrR2) {
  const std::vector<double> zero(50, 0.0), s(50, 0.1);
  const SignalAgreement a = signal_agreement(s, zero, kDt);
  EXPECT_TRUE(std::isnan(a.normalised_rms));
  EXPECT_TRUE(std::isnan(a.r_squared));
  EXPECT_NEAR(a.rms_error, 0.1, 1e-15);
}

TEST(ReplayValidation, TheMeasuredLogIsInterpolatedAtTheSimulatedTimes) {
  // Measured at 20 ms, simulated at 10 ms on a linear signal: interpolation is exact, so no error.
  Trace measured, simulated;
  for (int i = 0; i <= 100; ++i) {
    const double t = 5.0 + 0.02 * i;
    measured.time_s.push_back(t);
    for (auto* v : {&measured.yaw_rate_rad_s, &measured.ay_mps2, &measured.beta_rad, &measured.vy_mps})
      v->push_back(0.5 + 0.1 * t);
  }
  for (int i = 0; i <= 210; ++i) {  // runs past the log's end: those samples are not compared
    const double t = 5.0 + 0.01 * i;
    simulated.time_s.push_back(t);
    for (auto* v : {&simulated.yaw_rate_rad_s, &simulated.ay_mps2, &simulated.beta_rad, &simulated.vy_mps})
      v->push_back(0.5 + 0.1 * t);
  }
  const ReplayComparison c = compare_replay(simulated, measured);
  EXPECT_EQ(c.time_s.size(), 201u);
  ASSERT_EQ(c.signals.size(), replay_signals().size());
  for (const SignalAgreement& a : c.signals) EXPECT_LT(a.rms_error, 1e-12);
}

}  // namespace
}  // namespace sideslip
