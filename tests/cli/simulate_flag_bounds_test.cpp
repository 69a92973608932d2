// `simulate`'s number flags are checked against the bounds of sim/simulation_bounds.hpp, the one source
// the sweep and vehicle binders use too (tests/config/simulation_bounds_test.cpp): just past an end, the
// command exits 2 with the bounds' own reason. (Values inside would run a whole simulation; the binders'
// test covers both sides.)
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

#include "sideslip/sim/simulation_bounds.hpp"
#include "support/cli_runner.hpp"

namespace {

using sideslip::SettingBounds;
using sideslip::testing::Outcome;

class SimulateFlagBounds : public sideslip::testing::SourceDirCliTest {
 protected:
  SimulateFlagBounds() : SourceDirCliTest("cli") {}

  // `args` with `flag` just below the lower and just above the upper end exits 2 with the reason.
  void expect_refused_past_the_ends(const std::string& args, const std::string& flag,
                                    const SettingBounds& bounds) const {
    const double inf = std::numeric_limits<double>::infinity();
    for (const double v : {std::nextafter(bounds.min, -inf), bounds.min, std::nextafter(bounds.max, inf)}) {
      const std::string why = sideslip::out_of_bounds(v, bounds);
      if (why.empty()) continue;  // a closed end is admitted
      const Outcome o = sideslip(fmt::format("{} {} {} -o '{}'", args, flag, v, (dir_ / "out.csv").string()));
      EXPECT_EQ(o.code, 2) << flag << " " << v << "\n" << o.err;
      EXPECT_TRUE(o.err.ends_with(fmt::format("sideslip: error: {}: {}\n", flag, why))) << o.err;
    }
  }
};

TEST_F(SimulateFlagBounds, SpeedFrictionAndExponent) {
  namespace sim = sideslip::sim;
  const std::string dlc = "simulate --maneuver dlc";
  expect_refused_past_the_ends(dlc, "--speed-kmh", sim::kEntrySpeedKmhBounds);
  expect_refused_past_the_ends(dlc + " --speed-kmh 60", "--mu-left", sim::kFrictionBounds);
  expect_refused_past_the_ends(dlc + " --speed-kmh 60", "--mu-right", sim::kFrictionBounds);
  expect_refused_past_the_ends(dlc + " --speed-kmh 60", "--stiffness-friction-exponent",
                               sim::kStiffnessFrictionExponentBounds);
  // --replay checks the exponent as the maneuver mode does.
  expect_refused_past_the_ends("simulate --replay tests/data/bicycle_sine_0p025.csv",
                               "--stiffness-friction-exponent", sim::kStiffnessFrictionExponentBounds);
}

}  // namespace
