// `sideslip sweep CONFIG.json`: every case × grid point × seed of a sweep config, in parallel and
// deterministic, into --out DIR (results.json, results.csv, tables.md), or one shard of it (--shard K/N
// writes shard_K_of_N.json for `sideslip merge`).
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "console.hpp"
#include "estimator_input_files.hpp"
#include "sideslip/config/sweep_config.hpp"
#include "sideslip/error.hpp"
#include "sideslip/formats/atomic_file.hpp"
#include "sideslip/formats/data_files.hpp"
#include "sideslip/reports/sweep_manifest.hpp"
#include "sideslip/reports/sweep_output.hpp"
#include "sideslip/reports/sweep_output_lock.hpp"
#include "sideslip/sweep/sweep.hpp"
#include "used_files.hpp"
#include "whole_number_flag.hpp"

namespace sideslip::cli {
namespace {

struct SweepArgs {
  std::string config;
  std::optional<std::string> out;
  std::size_t jobs = 0;  // 0: all cores
  std::optional<std::string> shard;
  std::optional<std::size_t> seeds;
  bool print_config = false;
};

// Every file the sweep reads (its config, vehicles, maneuver CSVs and configs): no output may be one.
std::vector<std::string> sweep_input_files(const std::string& config_path, const SweepConfig& config) {
  std::vector<std::string> files = {config_path, config.run.vehicle_path};
  for (const std::string& f : estimator_input_files(config.run.estimators)) files.push_back(f);
  for (const SweepCase& c : config.cases) {
    if (!c.file.empty()) files.push_back(c.file);
    if (c.simulate) {
      if (!c.simulate->vehicle.empty()) files.push_back(c.simulate->vehicle);
      if (!c.simulate->maneuver_config.empty()) files.push_back(c.simulate->maneuver_config);
    }
    if (c.replay) {
      files.push_back(c.replay->file);
      if (!c.replay->vehicle.empty()) files.push_back(c.replay->vehicle);
    }
  }
  return files;
}

// Every vehicle file the sweep's scenarios read (the estimators' and the simulated ones), as found.
std::vector<std::string> sweep_vehicle_files(const SweepConfig& config) {
  std::vector<std::string> files;
  const auto add = [&files](const std::string& path) {
    const std::string found = locate_input_file(path);
    if (std::find(files.begin(), files.end(), found) == files.end()) files.push_back(found);
  };
  // Only a grid axis of key "vehicle" changes it: its values, the other axes at their first (the grid may
  // be far too large to walk; the run count is checked later).
  std::vector<std::size_t> points = {0};
  std::size_t stride = 1;
  for (std::size_t a = config.grid.size(); a-- > 0;) {
    if (config.grid[a].key == "vehicle")
      for (std::size_t v = 1; v < config.grid[a].values.size(); ++v) points.push_back(v * stride);
    stride *= config.grid[a].values.size();
  }
  for (std::size_t c = 0; c < config.cases.size(); ++c) {
    for (const std::size_t g : points) {
      add(scenario_run_config(config, c, g).vehicle_path);
      if (const auto sim = scenario_simulation(config, c, g); sim && !sim->vehicle.empty()) add(sim->vehicle);
      if (const auto& replay = config.cases[c].replay; replay && !replay->vehicle.empty())
        add(replay->vehicle);
    }
  }
  return files;
}

void run_sweep_command(const SweepArgs& args) {
  if (args.jobs > kMaxSweepJobs) {
    throw InputError(fmt::format(
        "--jobs must be <= {} (got {}): threads beyond the cores add no speed (this machine has {}); the "
        "outputs are the same for any --jobs",
        kMaxSweepJobs, args.jobs, std::thread::hardware_concurrency()));
  }
  SweepConfig config = load_sweep_config(args.config);
  if (args.seeds) {
    // The same cap as the config's "seeds" (sweep/sweep_config.hpp), so the flag cannot bypass it.
    if (*args.seeds < 1 || *args.seeds > kMaxSweepSeeds)
      throw InputError(fmt::format("--seeds: must be in [1, {}] (got {})", kMaxSweepSeeds, *args.seeds));
    config.seeds = *args.seeds;
    for (SweepCase& c : config.cases)
      if (c.seeds && *c.seeds > 1) c.seeds = *args.seeds;  // a one-seed (noise-free) case stays one seed
  }
  if (args.print_config) {
    print_result(fmt::format("{}\n", sweep_config_to_json(config).dump(2)));
    return;
  }
  SweepOptions options;
  options.jobs =
      args.jobs > 0 ? args.jobs
                    : std::min<std::size_t>(kMaxSweepJobs, std::max(1u, std::thread::hardware_concurrency()));
  if (args.shard) options.shard = parse_shard(*args.shard, "--shard");
  const std::string out = args.out.value_or(fmt::format("out/{}", config.name));
  const std::vector<std::string> inputs = sweep_input_files(args.config, config);
  check_output_targets(options.shard.count > 1 ? std::vector<std::string>{shard_output_path(
                                                     out, options.shard.index, options.shard.count)}
                                               : sweep_output_paths(out),
                       inputs);
  print_log(sweep_used_files_line(locate_input_file(args.config), sweep_vehicle_files(config)));
  const bool tty = isatty(fileno(stderr)) != 0;
  if (tty) {
    options.progress = [](std::size_t done, std::size_t total) {
      if (done == total || done % 16 == 0) print_log(fmt::format("\rsweep: {}/{} runs", done, total));
      if (done == total) print_log(fmt::format("\n"));
    };
  }
  // One writer of the set per --out, from before the runs to the last file. Shards write files of their
  // own (shard_K_of_N.json), so the shards of one sweep may run side by side into one directory.
  std::optional<SweepOutputLock> lock;
  if (options.shard.count == 1) lock.emplace(out);
  // A shard records each input's hash (taken before the runs read them), so that merge refuses shards
  // computed on two versions of one file.
  std::map<std::string, std::string> input_hashes;
  if (options.shard.count > 1)
    for (const std::string& f : inputs) input_hashes.try_emplace(f, fnv1a64_hex(fnv1a64_of_file(f)));
  const auto start = std::chrono::steady_clock::now();
  SweepResults results = run_sweep(config, options);
  for (const std::string& line : results.warnings) print_log(line);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.shard.count > 1) {
    results.input_hashes = std::move(input_hashes);
    const std::string path = write_shard_output(out, results, inputs);
    print_log(fmt::format("sweep: shard {}/{}: {} of {} runs in {:.2f} s with {} jobs -> {}\n",
                          options.shard.index, options.shard.count, results.runs.size(), results.total_runs,
                          wall_s, options.jobs, path));
    return;
  }
  const auto written_start = std::chrono::steady_clock::now();
  const std::vector<std::string> written = write_sweep_outputs(out, results, options.jobs, inputs);
  const double write_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - written_start).count();
  print_log(fmt::format("sweep: {} runs in {:.2f} s with {} jobs, outputs written in {:.2f} s -> {}\n",
                        results.runs.size(), wall_s, options.jobs, write_s, fmt::join(written, ", ")));
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd =
      app.add_subcommand("sweep", "Run a sweep config (cases x grid x seeds) in parallel, write tables");
  cmd->add_option("config", args->config, "Sweep config JSON (e.g. configs/paper.json)")->required();
  cmd->add_option("--out", args->out, "Output directory, created when missing (default out/<config name>)");
  cmd->add_option("--jobs", args->jobs, "Worker threads (default: all cores)")
      ->check(whole_number_at_least("--jobs", 1));
  cmd->add_option("--shard", args->shard,
                  "Run only the K-th of N deterministic slices (K/N), for sideslip merge");
  cmd->add_option("--seeds", args->seeds, "Override the Monte Carlo seed count")
      ->check(whole_number_at_least("--seeds", 1));
  cmd->add_flag("--print-config", args->print_config, "Print the effective sweep config as JSON and exit");
  cmd->callback([args] { run_sweep_command(*args); });
}

}  // namespace sideslip::cli
