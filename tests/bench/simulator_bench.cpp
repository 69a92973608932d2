// Speed of the reference simulator: simulated seconds per wall second on the paper's scenarios
// (goal ≥ 500× real time). Measured, never asserted.
#include <benchmark/benchmark.h>

#include <optional>
#include <string>

#include "sideslip/config/maneuver_json.hpp"
#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/sim/maneuver.hpp"
#include "sideslip/sim/sim_vehicle.hpp"
#include "sideslip/sim/simulator.hpp"
#include "sideslip/units.hpp"

namespace {

using namespace sideslip;

const sim::SimVehicle& vehicle() {
  static const sim::SimVehicle v =
      sim::load_sim_vehicle(std::string(SIDESLIP_SOURCE_DIR) + "/configs/vehicles/big_suv.json");
  return v;
}

void simulate(benchmark::State& state, const char* maneuver, double mu_left, double mu_right,
              double speed_kmh, std::optional<double> stiffness_friction_exponent = std::nullopt) {
  const sim::ManeuverSpec spec =
      sim::load_maneuver(std::string(SIDESLIP_SOURCE_DIR) + "/configs/maneuvers/" + maneuver + ".json");
  sim::SimOptions options;
  options.entry_speed_mps = units::kmh_to_mps(speed_kmh);
  options.stiffness_friction_exponent = stiffness_friction_exponent;
  double simulated_s = 0.0;
  for (auto _ : state) {
    const sim::SimulationResult r = sim::run_simulation(vehicle(), spec, {mu_left, mu_right}, options);
    simulated_s += r.summary.simulated_s;
    benchmark::DoNotOptimize(r.trace.time_s.data());
  }
  // Simulated seconds per wall second: the real-time factor.
  state.counters["realtime_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}

void BM_SimulateDlcHighMu(benchmark::State& s) { simulate(s, "dlc", 0.85, 0.85, 80); }
void BM_SimulateSlalomHighMu(benchmark::State& s) { simulate(s, "slalom", 0.85, 0.85, 90); }
void BM_SimulateSlalomSplitMu(benchmark::State& s) { simulate(s, "slalom", 0.35, 0.85, 55); }
// The friction-scaled stiffness costs one pow per wheel and evaluation; the bank two sines.
void BM_SimulateSlalomSplitMuScaledStiffness(benchmark::State& s) {
  simulate(s, "slalom", 0.35, 0.85, 55, 1.0);
}
void BM_SimulateStraightBank(benchmark::State& s) { simulate(s, "straight_bank", 0.85, 0.85, 72); }
BENCHMARK(BM_SimulateDlcHighMu)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateSlalomSplitMuScaledStiffness)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateStraightBank)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateSlalomHighMu)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateSlalomSplitMu)->Unit(benchmark::kMillisecond);

}  // namespace
