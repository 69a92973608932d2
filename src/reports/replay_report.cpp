#include "sideslip/reports/replay_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace sideslip {
namespace {

// NaN (a measured signal that is zero throughout) as JSON null.
nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

std::string format_replay_table(const std::string& log, const ReplayedTruth& replayed,
                                const ReplayComparison& comparison) {
  const ReplayOutcome outcome = replay_outcome(replayed);
  const Trace& m = replayed.measured;
  std::string out = fmt::format("replay of {} from {:.3f} s to {:.3f} s on {}, mu left {} / right {}: ", log,
                                m.time_s.front(), m.time_s.back(), replayed.simulated.vehicle_path,
                                replayed.simulated.surface.mu_left, replayed.simulated.surface.mu_right);
  if (outcome.status != "completed") {
    return out + fmt::format("{} at {:.3f} s; not scored\n",
                             outcome.status == "spun_out" ? "SPUN OUT" : "DIVERGED", outcome.at_s);
  }
  out += fmt::format("completed, {} samples compared\n", comparison.time_s.size());
  out += fmt::format("{:<10} {:>6} {:>10} {:>10} {:>7} {:>7} {:>7}\n", "signal", "unit", "rms_err", "max_err",
                     "nrms", "r2", "lag_s");
  for (std::size_t i = 0; i < replay_signals().size(); ++i) {
    const ReplaySignal& signal = replay_signals()[i];
    const SignalAgreement& a = comparison.signals[i];
    out += fmt::format("{:<10} {:>6} {:>10.4f} {:>10.4f} {:>7.3f} {:>7.3f} {:>7.2f}\n", signal.name,
                       signal.unit, a.rms_error * signal.report_scale, a.max_abs_error * signal.report_scale,
                       a.normalised_rms, a.r_squared, a.lag_s);
  }
  return out;
}

std::string format_replay_json(const std::string& log, const ReplayedTruth& replayed,
                               const ReplayComparison& comparison) {
  const ReplayOutcome outcome = replay_outcome(replayed);
  const Trace& m = replayed.measured;
  nlohmann::json j = {{"log", log},
                      {"from_s", m.time_s.front()},
                      {"to_s", m.time_s.back()},
                      {"vehicle", replayed.simulated.vehicle_path},
                      {"mu_left", replayed.simulated.surface.mu_left},
                      {"mu_right", replayed.simulated.surface.mu_right},
                      {"status", outcome.status},
                      {"ended_at_s", outcome.at_s}};
  nlohmann::json signals = nlohmann::json::array();
  if (outcome.status == "completed") {
    j["samples"] = comparison.time_s.size();
    for (std::size_t i = 0; i < replay_signals().size(); ++i) {
      const ReplaySignal& signal = replay_signals()[i];
      const SignalAgreement& a = comparison.signals[i];
      signals.push_back({{"signal", signal.name},
                         {"unit", signal.unit},
                         {"rms_error", a.rms_error * signal.report_scale},
                         {"max_error", a.max_abs_error * signal.report_scale},
                         {"nrms", number_or_null(a.normalised_rms)},
                         {"r2", number_or_null(a.r_squared)},
                         {"lag_s", a.lag_s}});
    }
  }
  j["signals"] = signals;
  return j.dump() + "\n";
}

}  // namespace sideslip
