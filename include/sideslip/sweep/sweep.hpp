#pragma once
// Running a sweep: the run list is every case × grid point × Monte Carlo seed (in that order, seeds
// fastest); run index i is its position. Each scenario's truth (a CSV file read once, or a simulator run
// in memory) is prepared once and shared; each run draws its noise once (make_measurements with the
// config's base seed and run index = its seed index, so replicate j of every case and grid point sees the
// same random draws: common random numbers) and runs every estimator in lockstep on it. The work is one
// task tree (task_tree.hpp): truths first, simulations before file reads, and a truth's summaries and runs
// as soon as it is ready. Results are stored by index: --jobs never changes a byte.
#include <cstddef>
#include <functional>
#include <vector>

#include "sideslip/config/sweep_config.hpp"
#include "sideslip/signals.hpp"
#include "sideslip/sweep/sweep_results.hpp"

namespace sideslip {

struct PlannedRun {
  std::size_t case_index = 0;
  std::size_t grid_point = 0;
  std::size_t seed_index = 0;
};

std::vector<PlannedRun> plan_runs(const SweepConfig& config);

// Work bounds of a sweep (docs/hardening.md "Work bounds"), checked by run_sweep before anything runs:
// at most kMaxSweepRuns runs, and an estimated peak memory of at most kMaxSweepMemoryBytes.
inline constexpr std::size_t kMaxSweepRuns = 2'000'000;
inline constexpr std::size_t kMaxSweepMemoryBytes = std::size_t{8} << 30;  // 8 GiB of the machine's 24

// Worker threads of a sweep, at most (`--jobs`; the default, all cores, is held to it too). The runs are
// CPU-bound: threads beyond the cores add no speed, only a stack each (8 MiB of address space) and the
// risk of the process limit (`--jobs 1000` was an "internal error"). The outputs are the same for any count.
inline constexpr std::size_t kMaxSweepJobs = 256;

struct SweepWorkEstimate {
  std::size_t runs = 0;          // cases × grid points × seeds, saturating at SIZE_MAX
  std::size_t grid_points = 0;   // saturating
  std::size_t memory_bytes = 0;  // run records, their result text, and the scenarios' truths
};
SweepWorkEstimate estimate_sweep_work(const SweepConfig& config);
// InputError naming the figure when the estimate is beyond a bound.
void check_sweep_work(const SweepConfig& config);

struct SweepOptions {
  std::size_t jobs = 1;  // worker threads (≥ 1)
  ShardSpec shard;       // runs i with i mod N = K − 1
  // Called after each finished run with (done, total of this shard), from a worker thread, serialised.
  std::function<void(std::size_t, std::size_t)> progress;
};

// The truth of case `case_index` at grid point `point` at the estimator period, before any sensor, as
// every run of that scenario is scored against (a spun-out one up to the spin); errors as run_sweep's.
Trace scenario_truth(const SweepConfig& config, std::size_t case_index, std::size_t point);

// The runs of the shard, ordered by run index. Bad input (missing file, spin-out of a simulated case,
// bad vehicle) is an InputError naming the case; a truth's error comes before any run's, and among
// truths (or runs) the first by run order is rethrown.
SweepResults run_sweep(const SweepConfig& config, const SweepOptions& options);

}  // namespace sideslip
