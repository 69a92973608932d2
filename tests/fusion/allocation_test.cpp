// step() of the fusion EKF allocates nothing (fixed-size Eigen): counted by the replaced
// global operator new of support/counting_new.hpp, which this file alone of the fusion test binary includes.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "fusion_test_support.hpp"
#include "sideslip/estimators/fusion_ekf.hpp"
#include "support/counting_new.hpp"

namespace sideslip {
namespace {

using testing::allocation_count;

template <class Filter>
std::size_t allocations_in_steps(Filter& filter, const std::vector<test::Sample>& data) {
  filter.reset(data.front().measurement);
  const std::size_t before = allocation_count();
  for (const auto& s : data) filter.step(s.measurement);
  return allocation_count() - before;
}

TEST(Allocation, StepDoesNotAllocate) {
  const VehicleParams v = test::big_suv();
  test::GeneratorOptions o;
  o.duration_s = 5.0;
  const auto data = test::generate(v, FusionSettings{}, {[](double t) { return 0.2 * std::sin(t); }}, o);
  // Verify the counter counts.
  const std::size_t before = allocation_count();
  int* volatile probe = new int(3);
  delete probe;
  ASSERT_EQ(allocation_count() - before, 1u);

  FusionEkf fusion(v, EstimatorSettings{}, FusionSettings{});
  EXPECT_EQ(allocations_in_steps(fusion, data), 0u);
}

}  // namespace
}  // namespace sideslip
