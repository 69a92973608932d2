// Fault scenarios for every built-in estimator (GIVEN a drive, WHEN a fault is injected, THEN the
// estimates stay finite, the record says what happened, and nothing crashes).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "estimator_test_support.hpp"
#include "sideslip/estimators/estimator_factory.hpp"
#include "sideslip/external/estimator_by_id.hpp"

namespace sideslip {
namespace {

bool finite(const Estimate& e) {
  return std::isfinite(e.beta_rad) && std::isfinite(e.vx_mps) && std::isfinite(e.vy_mps);
}

std::vector<Estimate> run(std::string_view id, const std::vector<Measurement>& ms,
                          const EstimatorSettings& s = EstimatorSettings{}) {
  auto estimator = make_estimator(id, test::big_suv(), s);
  estimator->reset(ms.front());
  std::vector<Estimate> out;
  for (const Measurement& m : ms) out.push_back(estimator->step(m));
  return out;
}

// A turning drive of 40 s at 20 m/s, consistent with the kinematic model.
test::KinematicTruth turning_drive() { return test::circle_then_sinusoid(0.04, 10.0, 40.0); }

class FaultScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(FaultScenario, StandstillKeepsEstimatesFiniteAndFlagsLowSpeed) {
  // vx ramps from 20 m/s to 0 in 10 s, then the car stands for 10 s.
  auto vx = [](double t) { return std::max(20.0 - 2.0 * t, 0.0); };
  auto vy = [&](double t) { return 0.02 * vx(t) * std::sin(0.5 * t); };
  auto r = [&](double t) { return 0.02 * vx(t) * (1.0 + std::sin(0.3 * t)); };
  auto steer = [](double) { return 0.02; };
  const auto truth = test::consistent_kinematic_trajectory(vx, vy, r, steer, 0.04, 500);
  const auto estimates = run(GetParam(), truth.measurements);
  bool low_speed_seen = false;
  for (std::size_t k = 0; k < estimates.size(); ++k) {
    ASSERT_TRUE(finite(estimates[k])) << k;
    EXPECT_LT(std::abs(estimates[k].beta_rad), 0.5) << k;
    if (truth.measurements[k].speed_mps == 0.0) {
      EXPECT_TRUE(estimates[k].gates.low_speed()) << k;
      EXPECT_TRUE(estimates[k].gates.gated()) << k;
    }
    if (truth.measurements[k].speed_mps > 6.0) {
      EXPECT_FALSE(estimates[k].gates.low_speed()) << k;
    }
    low_speed_seen = low_speed_seen || estimates[k].gates.low_speed();
  }
  EXPECT_TRUE(low_speed_seen);
}

TEST_P(FaultScenario, ZeroYawRateForSixtySecondsUsesTheFallbackAndStaysBounded) {
  // 10 s of turning (vy ≈ 0.5 m/s), then 60 s straight: r = 0, vy = 0, ay = 0 exactly.
  auto vx = [](double) { return 20.0; };
  auto vy = [](double t) { return t < 10.0 ? 0.5 : 0.0; };
  auto r = [](double t) { return t < 10.0 ? 0.5 : 0.0; };
  auto steer = [](double) { return 0.0; };
  const auto truth = test::consistent_kinematic_trajectory(vx, vy, r, steer, 0.04, 1750);
  const auto estimates = run(GetParam(), truth.measurements);
  // fw and the EKF integrate vy with the low-yaw fallback; Aoki and fusion observe vy through their
  // tire model at any yaw rate, so they never need it.
  const bool kinematic = GetParam() == "fw" || GetParam() == "ekf";
  for (std::size_t k = 0; k < estimates.size(); ++k) {
    ASSERT_TRUE(finite(estimates[k])) << k;
    if (truth.measurements[k].time_s > 10.0) {
      EXPECT_EQ(estimates[k].gates.fallback(), kinematic) << k;
      // The low-yaw fallback gates the measurement update of both kinematic estimators.
      if (kinematic) {
        EXPECT_TRUE(estimates[k].gates.gated()) << k;
      }
    }
  }
  // Straight and steady: the physical fallback's fixed point is vy = 0 (and Aoki's and fusion's β = 0).
  EXPECT_LT(std::abs(estimates.back().beta_rad), 1e-6);
  // Fusion updates vx with the measured speed at every step (no gate): it ends on the 20 m/s driven.
  if (GetParam() == "fusion") {
    EXPECT_NEAR(estimates.back().vx_mps, 20.0, 1e-6);
  }
  if (kinematic) {
    // Default gated_speed = kinematic [A]: without update, v̂x integrates v̇x = r vy + ax = 0 on the
    // straight, so whatever vx error it had at the gate's entry is frozen, not corrected.
    const std::size_t k_settled = 270;  // t = 10.8 s, a few steps into the straight
    EXPECT_NEAR(estimates.back().vx_mps, estimates[k_settled].vx_mps, 1e-9);
    EstimatorSettings measured;
    measured.gated_speed = EstimatorSettings::GatedSpeed::kMeasured;
    const auto with_measured_speed = run(GetParam(), truth.measurements, measured);
    EXPECT_DOUBLE_EQ(with_measured_speed.back().vx_mps, 20.0);
    EXPECT_LT(std::abs(with_measured_speed.back().beta_rad), 1e-6);
  }
}

TEST_P(FaultScenario, NonFiniteSamplesAreFlaggedAndHeld) {
  auto truth = turning_drive();
  const auto clean = run(GetParam(), truth.measurements);
  const std::size_t k_nan = 500, k_inf = 600;
  truth.measurements[k_nan].ay_mps2 = std::numeric_limits<double>::quiet_NaN();
  truth.measurements[k_inf].speed_mps = std::numeric_limits<double>::infinity();
  const auto faulty = run(GetParam(), truth.measurements);
  for (std::size_t k = 0; k < faulty.size(); ++k) {
    ASSERT_TRUE(finite(faulty[k])) << k;
    EXPECT_EQ(faulty[k].gates.fault(), k == k_nan || k == k_inf) << k;
  }
  EXPECT_EQ(faulty[k_nan].beta_rad, faulty[k_nan - 1].beta_rad);
  EXPECT_EQ(faulty[k_inf].vx_mps, faulty[k_inf - 1].vx_mps);
  // One lost sample is a small perturbation: the estimate is back on the clean run within 10 s. This
  // drive is the paper estimators' kinematic model, not fusion's tire model (its β̂ is off by up to
  // 0.05 rad here and its consistency monitor restarts it 17 times in 40 s): a lost sample shifts those
  // restarts, and the two runs part by 1e-3 rad and more at times, so the recovery is asserted for the
  // estimators whose model the drive is.
  if (GetParam() != "fusion") {
    EXPECT_LT(std::abs(faulty.back().beta_rad - clean.back().beta_rad), 1e-4);
  }
}

TEST_P(FaultScenario, SpikesOfTenTimesTheNoiseShowInTheInnovationAndDecay) {
  auto truth = turning_drive();
  const auto clean = run(GetParam(), truth.measurements);
  const std::size_t k_speed = 400, k_ay = 450;
  truth.measurements[k_speed].speed_mps += 10.0 * 0.1;  // 10 σv
  truth.measurements[k_ay].ay_mps2 += 10.0 * 0.06;      // 10 σa
  const auto spiked = run(GetParam(), truth.measurements);
  for (const Estimate& e : spiked) ASSERT_TRUE(finite(e));
  if (GetParam() == "ekf") {
    // The normalised innovation of the speed spike is far outside its 3σ band.
    EXPECT_GT(std::abs(spiked[k_speed].innovation(InnovationKind::kSpeed).value) /
                  std::sqrt(spiked[k_speed].innovation(InnovationKind::kSpeed).variance),
              5.0);
  } else if (GetParam() == "fw" || GetParam() == "fusion") {  // the speed innovation, vx,t − v̂x
    EXPECT_NEAR(spiked[k_speed].innovation(InnovationKind::kSpeed).value -
                    clean[k_speed].innovation(InnovationKind::kSpeed).value,
                1.0, 1e-9);
  } else {
    EXPECT_NEAR(spiked[k_ay].innovation(InnovationKind::kLateralAccel).value -
                    clean[k_ay].innovation(InnovationKind::kLateralAccel).value,
                0.6, 1e-9);
  }
  // The spikes decay: the end is back on the clean run. Not asserted for fusion, for the reason of the
  // lost-sample test above: on this drive its consistency monitor restarts it 16 times, and the ay spike
  // shifts those restarts (15 in the spiked run, the first apart at step 453, three after the spike).
  if (GetParam() != "fusion") {
    EXPECT_LT(std::abs(spiked.back().beta_rad - clean.back().beta_rad), 1e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryEstimator, FaultScenario, ::testing::ValuesIn(all_estimator_ids()));

}  // namespace
}  // namespace sideslip
