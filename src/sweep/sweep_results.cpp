#include "sideslip/sweep/sweep_results.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <map>

#include "sideslip/config/sweep_config.hpp"
#include "sideslip/error.hpp"
#include "sideslip/eval/result_json.hpp"

namespace sideslip {
namespace {

nlohmann::json record_to_json(const RunRecord& r) {
  nlohmann::json metrics = nlohmann::json::array();
  for (const Metrics& m : r.metrics) metrics.push_back(metrics_to_json(m));
  nlohmann::json j = {{"run", r.run},
                      {"scenario", r.scenario},
                      {"case_index", r.case_index},
                      {"grid_point", r.grid_point},
                      {"seed_index", r.seed_index},
                      {"results", metrics}};
  if (!r.calibration.is_null()) j["calibration"] = r.calibration;
  return j;
}

RunRecord record_from_json(const nlohmann::json& j) {
  RunRecord r;
  r.run = j.at("run").get<std::size_t>();
  r.scenario = j.at("scenario").get<std::size_t>();
  r.case_index = j.at("case_index").get<std::size_t>();
  r.grid_point = j.at("grid_point").get<std::size_t>();
  r.seed_index = j.at("seed_index").get<std::size_t>();
  for (const nlohmann::json& m : j.at("results")) r.metrics.push_back(metrics_from_json(m));
  if (j.contains("calibration")) r.calibration = j.at("calibration");
  return r;
}

ScenarioSummary summary_from_json(const nlohmann::json& j) {
  ScenarioSummary s;
  s.scenario = j.at("scenario").get<std::size_t>();
  s.source = j.at("source").get<std::string>();
  s.speed_source = j.at("speed_source").get<std::string>();
  s.steps = j.at("steps").get<std::size_t>();
  s.duration_s = j.at("duration_s").get<double>();
  s.peak_abs_beta_deg = j.at("peak_abs_beta_deg").get<double>();
  s.peak_abs_ay_mps2 = j.at("peak_abs_ay_mps2").get<double>();
  s.peak_abs_yaw_rate_deg_s = j.at("peak_abs_yaw_rate_deg_s").get<double>();
  s.peak_abs_slip_front_deg = j.at("peak_abs_slip_front_deg").get<double>();
  s.peak_abs_slip_rear_deg = j.at("peak_abs_slip_rear_deg").get<double>();
  s.speed_error_mean_mps = j.at("speed_error_mean_mps").get<double>();
  s.speed_error_max_abs_mps = j.at("speed_error_max_abs_mps").get<double>();
  s.low_yaw_steps = j.at("low_yaw_steps").get<std::size_t>();
  s.spun_out = j.at("spun_out").get<bool>();
  s.spun_out_at_s = j.at("spun_out_at_s").get<double>();
  return s;
}

}  // namespace

nlohmann::json summary_to_json(const ScenarioSummary& s) {
  return {{"scenario", s.scenario},
          {"source", s.source},
          {"speed_source", s.speed_source},
          {"steps", s.steps},
          {"duration_s", s.duration_s},
          {"peak_abs_beta_deg", s.peak_abs_beta_deg},
          {"peak_abs_ay_mps2", s.peak_abs_ay_mps2},
          {"peak_abs_yaw_rate_deg_s", s.peak_abs_yaw_rate_deg_s},
          {"peak_abs_slip_front_deg", s.peak_abs_slip_front_deg},
          {"peak_abs_slip_rear_deg", s.peak_abs_slip_rear_deg},
          {"speed_error_mean_mps", s.speed_error_mean_mps},
          {"speed_error_max_abs_mps", s.speed_error_max_abs_mps},
          {"low_yaw_steps", s.low_yaw_steps},
          {"spun_out", s.spun_out},
          {"spun_out_at_s", s.spun_out_at_s}};
}

nlohmann::json grid_object(const SweepConfig& config, std::size_t point) {
  nlohmann::json j = nlohmann::json::object();
  const std::vector<nlohmann::json> values = grid_point_values(config, point);
  for (std::size_t a = 0; a < values.size(); ++a) j[config.grid[a].key] = values[a];
  return j;
}

ShardSpec parse_shard(const std::string& text, const std::string& what) {
  const std::size_t slash = text.find('/');
  ShardSpec s{0, 0};
  const auto parse = [](std::string_view part, std::size_t& out) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return ec == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  if (slash == std::string::npos || !parse(std::string_view(text).substr(0, slash), s.index) ||
      !parse(std::string_view(text).substr(slash + 1), s.count) || s.count < 1 || s.index < 1 ||
      s.index > s.count) {
    throw InputError(fmt::format("{}: '{}' is not K/N with 1 <= K <= N", what, text));
  }
  return s;
}

std::string format_shard_json(const SweepResults& results) {
  nlohmann::json runs = nlohmann::json::array();
  for (const RunRecord& r : results.runs) runs.push_back(record_to_json(r));
  nlohmann::json scenarios = nlohmann::json::array();
  for (const ScenarioSummary& s : results.scenarios) scenarios.push_back(summary_to_json(s));
  const nlohmann::json j = {{"sideslip_sweep_shard", 1},
                            {"config", results.config},
                            {"total_runs", results.total_runs},
                            {"shard", {{"index", results.shard.index}, {"count", results.shard.count}}},
                            {"scenarios", scenarios},
                            {"runs", runs}};
  nlohmann::json out = j;
  if (!results.input_hashes.empty()) out["inputs"] = results.input_hashes;
  return out.dump() + "\n";
}

namespace {

// What the error statistics of one series must satisfy (eval/metrics.hpp), or "" when they do:
// finite, max ≥ p95 ≥ 0 and max ≥ rms ≥ mean |e| ≥ |bias| (power means; |mean e| ≤ mean |e|). Each
// inequality allows a relative 1e-12 for the rounding of the sums. A record breaking one was not written
// by sweep: merge refuses it rather than average it into the tables.
std::string metrics_contradiction(const Metrics& m) {
  if (!m.has_reference) return {};
  const std::array<std::pair<const char*, double>, 5> values = {{{"max_abs_deg", m.max_abs_deg},
                                                                 {"mean_abs_deg", m.mean_abs_deg},
                                                                 {"rms_deg", m.rms_deg},
                                                                 {"bias_deg", m.bias_deg},
                                                                 {"p95_abs_deg", m.p95_abs_deg}}};
  for (const auto& [name, value] : values)
    if (!std::isfinite(value)) return fmt::format("{} is not finite", name);
  const auto at_least = [](double big, double small) { return big >= small - 1e-12 * std::abs(big); };
  if (!(m.p95_abs_deg >= 0.0)) return fmt::format("p95_abs_deg {} is negative", m.p95_abs_deg);
  if (!(m.mean_abs_deg >= 0.0)) return fmt::format("mean_abs_deg {} is negative", m.mean_abs_deg);
  if (!at_least(m.max_abs_deg, m.p95_abs_deg))
    return fmt::format("max_abs_deg {} is below p95_abs_deg {}", m.max_abs_deg, m.p95_abs_deg);
  if (!at_least(m.max_abs_deg, m.rms_deg))
    return fmt::format("max_abs_deg {} is below rms_deg {}", m.max_abs_deg, m.rms_deg);
  if (!at_least(m.rms_deg, m.mean_abs_deg))
    return fmt::format("rms_deg {} is below mean_abs_deg {}", m.rms_deg, m.mean_abs_deg);
  if (!at_least(m.mean_abs_deg, std::abs(m.bias_deg)))
    return fmt::format("mean_abs_deg {} is below |bias_deg| {}", m.mean_abs_deg, std::abs(m.bias_deg));
  return {};
}

}  // namespace

SweepResults parse_shard_json(const nlohmann::json& j, const std::string& source) {
  try {
    if (!j.is_object() || !j.contains("sideslip_sweep_shard"))
      throw InputError(fmt::format("{}: not a shard file of sideslip sweep", source));
    SweepResults r;
    r.source = source;
    r.config = j.at("config");
    r.total_runs = j.at("total_runs").get<std::size_t>();
    r.shard.index = j.at("shard").at("index").get<std::size_t>();
    r.shard.count = j.at("shard").at("count").get<std::size_t>();
    for (const nlohmann::json& s : j.at("scenarios")) r.scenarios.push_back(summary_from_json(s));
    for (const nlohmann::json& run : j.at("runs")) r.runs.push_back(record_from_json(run));
    // Shards written before the hashes were recorded have none: nothing to compare.
    if (j.contains("inputs")) r.input_hashes = j.at("inputs").get<std::map<std::string, std::string>>();
    for (const RunRecord& run : r.runs) {
      for (const Metrics& m : run.metrics) {
        if (const std::string why = metrics_contradiction(m); !why.empty())
          throw InputError(fmt::format("{}: run {} estimator '{}': impossible record: {}", source, run.run,
                                       m.estimator, why));
      }
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: malformed shard file: {}", source, e.what()));
  }
}

namespace {

std::string shard_name(const SweepResults& s) {
  return s.source.empty() ? fmt::format("shard {}/{}", s.shard.index, s.shard.count)
                          : fmt::format("{} (shard {}/{})", s.source, s.shard.index, s.shard.count);
}

}  // namespace

SweepResults merge_shards(std::vector<SweepResults> shards) {
  if (shards.empty()) throw InputError("merge: no shard files found");
  // The reference is the config (and split) most shards share, so that one odd file is the one named.
  std::size_t reference = 0, best = 0;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    std::size_t same = 0;
    for (const SweepResults& other : shards) {
      same += other.config == shards[i].config && other.total_runs == shards[i].total_runs &&
              other.shard.count == shards[i].shard.count;
    }
    if (same > best) best = same, reference = i;
  }
  const SweepResults& ref = shards[reference];
  const std::size_t count = ref.shard.count;
  std::vector<const SweepResults*> holder(count + 1, nullptr);
  for (const SweepResults& s : shards) {
    if (s.config != ref.config || s.total_runs != ref.total_runs)
      throw InputError(fmt::format("merge: {} comes from a different sweep config than {}", shard_name(s),
                                   shard_name(ref)));
    if (s.shard.count != count)
      throw InputError(fmt::format("merge: {} does not belong to a split into {} like {}", shard_name(s),
                                   count, shard_name(ref)));
    if (s.shard.index < 1 || s.shard.index > count)
      throw InputError(fmt::format("merge: {}: shard index out of 1..{}", shard_name(s), count));
    if (holder[s.shard.index] != nullptr)
      throw InputError(fmt::format("merge: shard {}/{} given twice: {} and {}", s.shard.index, count,
                                   shard_name(*holder[s.shard.index]), shard_name(s)));
    holder[s.shard.index] = &s;
  }
  // One version of each input: the first shard that recorded a file's hash is the reference for it.
  std::map<std::string, const SweepResults*> hash_holder;
  for (const SweepResults& s : shards) {
    for (const auto& [path, hash] : s.input_hashes) {
      const auto [it, inserted] = hash_holder.emplace(path, &s);
      const std::string& first = it->second->input_hashes.at(path);
      if (!inserted && first != hash)
        throw InputError(
            fmt::format("merge: {} and {} were computed on different versions of '{}' (fnv1a64 {} and {}): "
                        "run every shard "
                        "on one version",
                        shard_name(*it->second), shard_name(s), path, first, hash));
    }
  }
  for (std::size_t k = 1; k <= count; ++k)
    if (holder[k] == nullptr)
      throw InputError(
          fmt::format("merge: shard {}/{} is missing (the split of {})", k, count, shard_name(ref)));
  // Which file holds each run, to name it when a run index is duplicated or out of range.
  std::map<std::size_t, const SweepResults*> run_holder;
  for (const SweepResults& s : shards) {
    for (const RunRecord& r : s.runs) {
      if (r.run >= ref.total_runs)
        throw InputError(fmt::format("merge: {}: run {} is beyond the sweep's {} runs", shard_name(s), r.run,
                                     ref.total_runs));
      const auto [it, inserted] = run_holder.emplace(r.run, &s);
      if (!inserted)
        throw InputError(fmt::format("merge: run {} appears in {} and in {}", r.run, shard_name(*it->second),
                                     shard_name(s)));
    }
  }

  SweepResults merged;
  merged.config = shards.front().config;
  merged.total_runs = shards.front().total_runs;
  std::map<std::size_t, ScenarioSummary> scenarios;
  for (SweepResults& s : shards) {
    for (RunRecord& r : s.runs) merged.runs.push_back(std::move(r));
    for (ScenarioSummary& sc : s.scenarios) scenarios.emplace(sc.scenario, std::move(sc));
  }
  std::sort(merged.runs.begin(), merged.runs.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
  for (std::size_t i = 0; i < merged.runs.size(); ++i)
    if (merged.runs[i].run != i)
      throw InputError(fmt::format("merge: run {} is missing from every shard file", i));
  if (merged.runs.size() != merged.total_runs)
    throw InputError(fmt::format("merge: the shard files hold {} runs for a sweep of {}", merged.runs.size(),
                                 merged.total_runs));
  for (auto& [index, s] : scenarios) merged.scenarios.push_back(std::move(s));
  return merged;
}

}  // namespace sideslip
