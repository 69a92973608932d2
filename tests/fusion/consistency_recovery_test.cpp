// No silent divergence, on the project's simulator rather than on the filter's own model: a wrong vehicle
// file and an unmodelled bank. The truth is the Big SUV on the 3° banked double lane change at 80 km/h
// (configs/beyond/dlc_bank.json; accelerometers on the sprung mass, so they read g sin(bank + roll)),
// fusion is told a front cornering stiffness 30 % above the truth's (configs/vehicles/mismatch/
// big_suv_cf_plus30.json) and has its in-plane gravity state off (the default), so the bank's force is in
// neither of its models. Without the consistency monitor the filter absorbs the conflict into its slow
// states while cornering and stays wrong; with it, it detects the inconsistency (reset_steps > 0) and
// recovers, to about the error of a run told the right vehicle file.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "sideslip/sweep/sweep.hpp"
#include "sideslip/config/sweep_config.hpp"
#include "support/source_dir.hpp"

namespace sideslip {
namespace {

constexpr std::size_t kSeeds = 5;

// Fusion's metrics per seed on the banked DLC, told `vehicle`, with the monitor on or off.
std::vector<Metrics> banked_dlc(const std::string& vehicle, bool monitor) {
  const nlohmann::json j = {
      {"name", "recovery"},
      {"seeds", kSeeds},
      {"proposed", "fusion"},
      {"run",
       {{"vehicle", vehicle},
        {"sensors", {{"preset", "paper"}, {"speed_source", "wheels"}, {"accelerometer_source", "sprung_mass"}}},
        {"estimators", {{"ids", {"fusion"}}, {"fusion", {{"consistency_monitor", monitor}}}}}}},
      {"cases",
       {{{"name", "dlc_bank"},
         {"simulate",
          {{"maneuver_config", "configs/beyond/dlc_bank.json"},
           {"surface", "high"},
           {"speed_kmh", 80},
           {"vehicle", "configs/vehicles/big_suv.json"}}}}}}};
  std::vector<Metrics> out;
  testing::in_source_dir([&] {
    const SweepResults results = run_sweep(sweep_config_from_json(j, "recovery.json"), {});
    for (const RunRecord& r : results.runs) out.push_back(r.metrics.at(0));
  });
  return out;
}

TEST(FusionConsistency, RecoversFromAWrongVehicleFileOnAnUnmodelledBankOnEverySeed) {
  const std::string wrong = "configs/vehicles/mismatch/big_suv_cf_plus30.json";
  const std::vector<Metrics> on = banked_dlc(wrong, true);
  const std::vector<Metrics> off = banked_dlc(wrong, false);
  const std::vector<Metrics> right = banked_dlc("configs/vehicles/big_suv.json", true);
  ASSERT_EQ(on.size(), kSeeds);
  for (std::size_t s = 0; s < kSeeds; ++s) {
    std::printf("seed %zu: mean |beta error| monitor on %.3f deg (%zu reset steps), off %.3f deg; right file %.3f\n",
                s, on[s].mean_abs_deg, on[s].counts.reset_steps, off[s].mean_abs_deg, right[s].mean_abs_deg);
    EXPECT_GT(on[s].counts.reset_steps, 0u) << "seed " << s << ": the inconsistency went unnoticed";
    EXPECT_EQ(off[s].counts.reset_steps, 0u);
    // Recovered: measured 0.20-0.22 deg on against 0.34-0.54 off, and 0.20-0.22 with the right file.
    // Before the excitation gates the run without the monitor was 0.93-1.42 (its slow states absorbed
    // the conflict everywhere; now only while cornering), so the monitor's margin over it shrank.
    EXPECT_LT(on[s].mean_abs_deg, off[s].mean_abs_deg) << "seed " << s;
    EXPECT_LT(on[s].mean_abs_deg, 1.25 * right[s].mean_abs_deg) << "seed " << s;
  }
}

}  // namespace
}  // namespace sideslip
