#include "sideslip/eval/runner.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sideslip/error.hpp"

namespace sideslip {
namespace {

struct Tally {
  std::vector<double> errors_rad;
  std::vector<double> beta_variance_rad2;  // σβ² of the same steps (NaN where the estimator has none)
  StepCounts counts;
};

}  // namespace

RunResult run_lockstep(const Trace& truth, std::span<const Measurement> measurements,
                       std::span<Estimator* const> estimators, const MetricsOptions& options,
                       TraceSink* sink) {
  const std::size_t n = measurements.size();
  // A truth without a reference (estimate-only) is run and counted, not scored.
  const bool scoring = truth.has_reference();
  if (truth.size() != n || (scoring && truth.beta_rad.size() != n)) {
    throw std::invalid_argument(
        fmt::format("run_lockstep: {} truth samples for {} measurements", truth.size(), n));
  }
  // Scoring against a NaN truth would print a NaN metric: reject the run, naming the sample.
  for (std::size_t k = 0; k < n; ++k) {
    if ((scoring && !std::isfinite(truth.beta_rad[k])) || !std::isfinite(truth.time_s[k])) {
      throw InputError(fmt::format("{}: the truth (sideslip angle) is not finite at sample {} (t = {} s)",
                                   truth.source, k, truth.time_s[k]));
    }
  }
  std::vector<Tally> tallies(estimators.size());
  for (Tally& t : tallies) {
    t.errors_rad.reserve(scoring ? n : 0);
    t.beta_variance_rad2.reserve(scoring ? n : 0);
  }
  std::vector<Estimate> estimates(estimators.size());
  if (n > 0) {
    for (Estimator* e : estimators) e->reset(measurements[0]);
  }
  const double t0 = n > 0 ? truth.time_s[0] : 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const bool scored = truth.time_s[k] - t0 >= options.settling_time_s;
    for (std::size_t i = 0; i < estimators.size(); ++i) {
      estimates[i] = estimators[i]->step(measurements[k]);
      // The interface promises a finite β̂; a broken promise is an internal failure, not a NaN metric.
      if (!std::isfinite(estimates[i].beta_rad)) {
        throw std::runtime_error(
            fmt::format("estimator '{}' returned a non-finite beta at step {} (t = {} s)",
                        estimators[i]->id(), k, truth.time_s[k]));
      }
      if (!scored) continue;
      Tally& t = tallies[i];
      t.counts.add(estimates[i].gates);
      if (scoring) {
        t.errors_rad.push_back(estimates[i].beta_rad - truth.beta_rad[k]);
        t.beta_variance_rad2.push_back(estimates[i].beta_variance_rad2);
      }
    }
    if (sink != nullptr) sink->on_step(k, measurements[k], estimates);
  }
  if (n > 0) {
    for (Estimator* e : estimators) e->finish();
  }
  RunResult result;
  result.metrics.reserve(estimators.size());
  for (std::size_t i = 0; i < estimators.size(); ++i) {
    Tally& t = tallies[i];
    std::string id(estimators[i]->id());
    result.metrics.push_back(
        scoring ? metrics_from_errors(std::move(id), t.errors_rad, t.beta_variance_rad2, t.counts)
                : metrics_without_reference(std::move(id), t.counts));
  }
  return result;
}

}  // namespace sideslip
