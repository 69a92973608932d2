#include "sideslip/signals/resample.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sideslip/error.hpp"
#include "support/synthetic_trace.hpp"

namespace sideslip {
namespace {

// A trace at `step_s` whose signals are affine in time (linear interpolation is exact on them) except
// steer, a sine (to see that decimation copies samples rather than interpolating).
Trace affine_trace(double step_s, std::size_t n) {
  Trace t = testing::synthetic_trace("affine", 0.5, step_s, n, [](double time) {
    return testing::RequiredSignals{20.0 + 0.5 * time, -0.1 * time, 0.01 * time,          0.2 - 0.03 * time,
                                    0.5,               2.0 * time,  std::sin(7.0 * time)};
  });
  for (const double time : t.time_s) t.wheel_spin_rad_s[kRearRight].push_back(50.0 + time);
  return t;
}

TEST(Resample, DecimatesWhenThePeriodIsAMultipleOfTheStep) {
  const Trace in = affine_trace(0.01, 401);
  const ResampledTrace out = resample(in, 0.04);
  EXPECT_EQ(out.method, ResampleMethod::kDecimation);
  ASSERT_EQ(out.trace.size(), 101u);
  for (std::size_t k = 0; k < out.trace.size(); ++k) {
    EXPECT_EQ(out.trace.time_s[k], in.time_s[4 * k]);
    EXPECT_EQ(out.trace.steer_rad[k], in.steer_rad[4 * k]);
  }
  EXPECT_EQ(out.trace.wheel_spin_rad_s[kRearRight].size(), 101u);
  EXPECT_TRUE(out.trace.wheel_spin_rad_s[kFrontLeft].empty());
}

TEST(Resample, InterpolatesCarSimDefaultStepExactlyOnAffineSignals) {
  // 0.025 s (CarSim's default export step) to 0.04 s: not a multiple, so interpolation.
  const Trace in = affine_trace(0.025, 321);  // 8 s
  const ResampledTrace out = resample(in, 0.04);
  EXPECT_EQ(out.method, ResampleMethod::kInterpolation);
  ASSERT_EQ(out.trace.size(), 201u);
  for (std::size_t k = 0; k < out.trace.size(); ++k) {
    const double t = out.trace.time_s[k];
    EXPECT_NEAR(t, 0.5 + 0.04 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(out.trace.vx_mps[k], 20.0 + 0.5 * t, 1e-10);
    EXPECT_NEAR(out.trace.ay_mps2[k], 2.0 * t, 1e-10);
    EXPECT_NEAR(out.trace.wheel_spin_rad_s[kRearRight][k], 50.0 + t, 1e-10);
  }
}

TEST(Resample, InterpolationAgreesWithDecimationOnTheSameGrid) {
  // Non-uniform file steps force interpolation; at instants that are file samples it must return them.
  Trace in = affine_trace(0.01, 401);
  in.time_s[3] += 0.002;  // one odd step: not uniform any more (sample 3 is not on the 0.04 grid)
  const ResampledTrace out = resample(in, 0.04);
  EXPECT_EQ(out.method, ResampleMethod::kInterpolation);
  const ResampledTrace reference = resample(affine_trace(0.01, 401), 0.04);
  ASSERT_EQ(out.trace.size(), reference.trace.size());
  for (std::size_t k = 0; k < out.trace.size(); ++k) {
    EXPECT_NEAR(out.trace.steer_rad[k], reference.trace.steer_rad[k], 1e-9) << k;
  }
}

TEST(Resample, ShorterThanOneStepIsAnInputError) {
  const Trace in = affine_trace(0.01, 3);  // 0.02 s long
  try {
    resample(in, 0.04);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "affine: the maneuver lasts 0.02 s (3 rows), shorter than one estimator step T = 0.04 s");
  }
  EXPECT_THROW(resample(affine_trace(0.01, 1), 0.04), InputError);
  EXPECT_NO_THROW(resample(affine_trace(0.01, 5), 0.04));  // exactly one step: two samples
  EXPECT_EQ(resample(affine_trace(0.01, 5), 0.04).trace.size(), 2u);
}

}  // namespace
}  // namespace sideslip
