// Per-step cost of the fusion EKF and of the unscented kinematic filter on a seeded slalom.
#include "support/big_suv_params.hpp"
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "sideslip/estimators/estimator_settings.hpp"
#include "sideslip/estimators/fusion_ekf.hpp"
#include "sideslip/estimators/fusion_settings.hpp"
#include "sideslip/sensors/rng.hpp"

namespace {

sideslip::VehicleParams big_suv() { return sideslip::testing::big_suv_params(); }

// A 40 s slalom at 20 m/s with sensor noise (kinematically rough but exercising every branch).
std::vector<sideslip::Measurement> slalom() {
  sideslip::Rng rng(2024);
  std::vector<sideslip::Measurement> out;
  for (int k = 0; k < 1000; ++k) {
    sideslip::Measurement m;
    m.time_s = 0.04 * k;
    const double r = 0.3 * std::sin(0.5 * m.time_s);
    m.yaw_rate_rad_s = r + 0.0035 * rng.normal();
    m.ay_mps2 = 20.0 * r + 0.06 * rng.normal();
    m.ax_mps2 = 0.06 * rng.normal();
    m.steer_rad = 0.15 * r;
    m.speed_mps = 20.0 + 0.1 * rng.normal();
    out.push_back(m);
  }
  return out;
}

template <class Filter>
void run(benchmark::State& state, Filter& filter) {
  const std::vector<sideslip::Measurement> data = slalom();
  filter.reset(data.front());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(filter.step(data[k]));
    if (++k == data.size()) {
      k = 0;
      filter.reset(data.front());
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_FusionEkfStep(benchmark::State& state) {
  sideslip::FusionEkf filter(big_suv(), sideslip::EstimatorSettings{}, sideslip::FusionSettings{});
  run(state, filter);
}
BENCHMARK(BM_FusionEkfStep);

// The same with the speed a four-wheel mean (SpeedSensor share 0.5): the steered-wheel speed model.
void BM_FusionEkfStepFourWheelSpeed(benchmark::State& state) {
  sideslip::FusionEkf filter(big_suv(), sideslip::EstimatorSettings{}, sideslip::FusionSettings{});
  filter.describe_speed(sideslip::SpeedSensor{0.5});
  run(state, filter);
}
BENCHMARK(BM_FusionEkfStepFourWheelSpeed);

}  // namespace
