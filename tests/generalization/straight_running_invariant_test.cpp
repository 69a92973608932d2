// The invariants of the generalization suite (configs/generalization/invariants.json, issue 22), on fusion
// driving every shipped vehicle that has a simulation section, told its published file, with paper noise:
//   - after settle_s of straight running (|δm|, |rm|, |ay,m| below the file's limits), |β̂| ≤
//   max_abs_beta_deg;
//   - over straight_s of straight road from settle_s into it, the adapted states k̂, µ̂, ŝ, b̂ move by less
//   than max_change;
//   - no adapted state with a bound (µ̂, k̂) sits at it for longer than clamp.max_duration_s.
// The truths are the suite's own maneuvers: a 500 m straight before a DLC (80 km/h) and a chirp to the
// limit followed by 12 s of straight road (60 km/h). scripts/generalization checks the same file's limits on
// every case of both halves from `sideslip run --trace`. Each test prints its measured figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sideslip/config/maneuver_json.hpp"
#include "sideslip/config/run_config_json.hpp"
#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/estimators/fusion_ekf.hpp"
#include "sideslip/estimators/fusion_model.hpp"
#include "sideslip/eval/run_pipeline.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "sideslip/formats/maneuver_csv.hpp"
#include "sideslip/sim/simulator.hpp"
#include "sideslip/units.hpp"
#include "support/source_dir.hpp"

namespace sideslip {
namespace {

constexpr std::size_t kSeeds = 3;
const char* const kVehicles[] = {"big_suv", "light_sports_car", "mpv_van", "front_heavy_sedan"};

struct Limits {
  double max_steer_rad, max_yaw_rate_rad_s, max_ay_mps2, settle_s, max_beta_rad;
  double clamp_s;
  double straight_s;
  std::map<int, double> max_change;  // by fusion state index
};

const Limits& limits() {
  static const Limits l = [] {
    const nlohmann::json j =
        parse_json_file(std::string(SIDESLIP_SOURCE_DIR) + "/configs/generalization/invariants.json");
    const nlohmann::json& s = j.at("straight_running");
    const nlohmann::json& d = j.at("drift").at("max_change");
    return Limits{units::deg_to_rad(s.at("max_abs_steer_deg").get<double>()),
                  units::deg_to_rad(s.at("max_abs_yaw_rate_deg_s").get<double>()),
                  s.at("max_abs_ay_mps2").get<double>(),
                  s.at("settle_s").get<double>(),
                  units::deg_to_rad(s.at("max_abs_beta_deg").get<double>()),
                  j.at("clamp").at("max_duration_s").get<double>(),
                  j.at("drift").at("straight_s").get<double>(),
                  {{fusion::kCorneringScale, d.at("cornering_scale").get<double>()},
                   {fusion::kFriction, d.at("friction").get<double>()},
                   {fusion::kAyScale, d.at("ay_scale").get<double>()},
                   {fusion::kAyBias, d.at("ay_bias_mps2").get<double>()}}};
  }();
  return l;
}

struct Step {
  Measurement m;
  double beta_hat_rad;
  fusion::State state;
};

struct FusionRun {
  std::vector<Step> steps;
  FusionSettings settings;
};

// The simulator drives `vehicle` through the maneuver at 0.85; fusion, told the same file, runs on the
// paper's sensors (replicate seed_index, as in a sweep) step by step, its state read after every step.
FusionRun run_fusion(const std::string& vehicle, const std::string& maneuver, double speed_kmh,
                     std::size_t seed_index) {
  FusionRun out;
  testing::in_source_dir([&] {
    const std::string vehicle_path = "configs/vehicles/" + vehicle + ".json";
    const sim::SimVehicle sv = sim::load_sim_vehicle(vehicle_path);
    sim::SimOptions options;
    options.entry_speed_mps = units::kmh_to_mps(speed_kmh);
    const sim::SimulationResult sim =
        sim::run_simulation(sv, sim::load_maneuver(maneuver), sim::SurfaceSpec{}, options);
    ASSERT_TRUE(sim.summary.completed) << vehicle << " " << maneuver;
    const RunConfig config =
        run_config_from_json({{"vehicle", vehicle_path},
                              {"sensors", {{"preset", "paper"}, {"speed_source", "wheels"}}},
                              {"estimators", {{"ids", {"fusion"}}}}},
                             "invariant test");
    const TruthAtPeriod truth = truth_at_period(sim.trace,
                                                config, "invariant test");
    const MeasuredStream stream = measure(truth.at_period, sv.nominal, config, seed_index, "invariant test");
    out.settings = config.estimators.fusion;
    FusionEkf filter(sv.nominal, config.estimators, config.estimators.fusion);
    filter.reset(stream.measurements.front());
    for (const Measurement& m : stream.measurements) {
      const Estimate e = filter.step(m);
      out.steps.push_back({m, e.beta_rad, filter.state()});
    }
  });
  return out;
}

bool straight(const Measurement& m) {
  const Limits& l = limits();
  return std::abs(m.steer_rad) < l.max_steer_rad && std::abs(m.yaw_rate_rad_s) < l.max_yaw_rate_rad_s &&
         std::abs(m.ay_mps2) < l.max_ay_mps2;
}

// Seconds of uninterrupted straight running up to each step (−1 where not straight).
std::vector<double> straight_ages(const FusionRun& run) {
  std::vector<double> ages;
  double start = -1.0;
  for (const Step& s : run.steps) {
    if (!straight(s.m)) {
      start = -1.0;
      ages.push_back(-1.0);
      continue;
    }
    if (start < 0.0) start = s.m.time_s;
    ages.push_back(s.m.time_s - start);
  }
  return ages;
}

struct Case {
  const char* maneuver;
  double speed_kmh;
};
const Case kLongStraight = {"configs/generalization/maneuvers/dlc_long_straight.json", 80.0};
const Case kChirp = {"configs/generalization/maneuvers/chirp_to_limit.json", 60.0};

// Fusion on every shipped vehicle × case × seed, each run handed to `check`.
template <typename Check>
void for_each_run(std::initializer_list<Case> cases, Check&& check) {
  for (const char* vehicle : kVehicles) {
    for (const Case& c : cases) {
      for (std::size_t seed = 0; seed < kSeeds; ++seed) {
        check(vehicle, c, seed, run_fusion(vehicle, c.maneuver, c.speed_kmh, seed));
      }
    }
  }
}

// Passes on fusion as of main eec9f1f: the worst |β̂| after 2 s of straight running over the 24 runs is
// 0.104° (front_heavy_sedan, long straight, seed 0), the limit 0.3°.
TEST(GeneralizationInvariants, BetaHatStaysNearZeroAfterTwoSecondsOfStraightRunning) {
  const Limits& l = limits();
  for_each_run({kLongStraight, kChirp}, [&](const char* vehicle, const Case& c, std::size_t seed,
                                            const FusionRun& run) {
    const std::vector<double> ages = straight_ages(run);
    double worst = 0.0, worst_t = 0.0;
    std::size_t checked = 0;
    for (std::size_t k = 0; k < run.steps.size(); ++k) {
      if (ages[k] < l.settle_s) continue;
      ++checked;
      if (std::abs(run.steps[k].beta_hat_rad) > worst) {
        worst = std::abs(run.steps[k].beta_hat_rad);
        worst_t = run.steps[k].m.time_s;
      }
    }
    std::printf("%-18s %-22s seed %zu: %4zu straight steps, max |beta_hat| %.3f deg at %.2f s\n", vehicle,
                c.maneuver + 33, seed, checked, units::rad_to_deg(worst), worst_t);
    EXPECT_GT(checked, 100u) << vehicle << " " << c.maneuver << ": too little straight running to check";
    EXPECT_LE(worst, l.max_beta_rad) << vehicle << " " << c.maneuver << " seed " << seed << " at " << worst_t
                                     << " s";
  });
}

// Over straight_s of the 500 m straight at 80 km/h, from settle_s after its start (the first settle_s is
// b̂ converging from its prior: a straight is b's excitation, ay,m = b there), the excitation gates hold
// k̂, ŝ and µ̂ (fusion_settings.hpp). Before them k̂ moved 0.15-0.49 over the same stretch (errors-in-
// variables attenuation towards 0) and b̂ 0.10-0.26 m/s² from the filter's start.
TEST(GeneralizationInvariants, AdaptedStatesHoldOverTwentySecondsOfStraightRoad) {
  const Limits& l = limits();
  for_each_run(
      {kLongStraight}, [&](const char* vehicle, const Case&, std::size_t seed, const FusionRun& run) {
        const std::vector<double> ages = straight_ages(run);
        // The first stretch of straight running of settle_s + straight_s, from settle_s into it.
        std::size_t end = 0;
        while (end < ages.size() && ages[end] < l.settle_s + l.straight_s) ++end;
        ASSERT_LT(end, ages.size()) << vehicle << ": no " << l.settle_s + l.straight_s
                                    << " s of straight running";
        std::size_t begin = end;
        while (begin > 0 && ages[begin - 1] >= l.settle_s) --begin;
        for (const auto& [index, tolerance] : l.max_change) {
          double lo = run.steps[begin].state(index), hi = lo;
          for (std::size_t k = begin; k <= end; ++k) {
            lo = std::min(lo, run.steps[k].state(index));
            hi = std::max(hi, run.steps[k].state(index));
          }
          std::printf("%-18s seed %zu: state %d moved %.4f over %.1f-%.1f s (tolerance %.3f)\n", vehicle,
                      seed, index, hi - lo, run.steps[begin].m.time_s, run.steps[end].m.time_s, tolerance);
          EXPECT_LT(hi - lo, tolerance) << vehicle << " seed " << seed << " state " << index;
        }
      });
}

TEST(GeneralizationInvariants, NoAdaptedStateSitsAtAClampForLongerThanASecond) {
  const Limits& l = limits();
  for_each_run({kLongStraight, kChirp}, [&](const char* vehicle, const Case& c, std::size_t seed,
                                            const FusionRun& run) {
    const FusionSettings& f = run.settings;
    const std::pair<int, std::pair<double, double>> bounded[] = {
        {fusion::kFriction, {f.min_friction, f.max_friction}},
        {fusion::kCorneringScale, {f.min_cornering_scale, f.max_cornering_scale}}};
    for (const auto& [index, bounds] : bounded) {
      double longest = 0.0, since = -1.0;
      for (const Step& s : run.steps) {
        const double x = s.state(index);
        const bool at = x <= bounds.first || x >= bounds.second;
        if (!at) {
          since = -1.0;
          continue;
        }
        if (since < 0.0) since = s.m.time_s;
        longest = std::max(longest, s.m.time_s - since);
      }
      if (longest > 0.0) {
        std::printf("%-18s %-22s seed %zu: state %d at a bound for %.2f s\n", vehicle, c.maneuver + 33, seed,
                    index, longest);
      }
      EXPECT_LE(longest, l.clamp_s) << vehicle << " " << c.maneuver << " seed " << seed << " state " << index;
    }
  });
}

}  // namespace
}  // namespace sideslip
