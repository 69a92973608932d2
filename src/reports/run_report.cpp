#include "sideslip/reports/run_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string_view>

#include "sideslip/eval/metric_columns.hpp"
#include "sideslip/eval/result_json.hpp"
#include "sideslip/units.hpp"
#include "sideslip/version.hpp"

namespace sideslip {
namespace {

// 3 decimals without a "-0.000": a bias of −1e-5 deg is zero at this precision.
std::string fixed3(double v) {
  std::string s = fmt::format("{:.3f}", v);
  return s == "-0.000" ? "0.000" : s;
}

bool without_reference(std::span<const Metrics> results) {
  return std::any_of(results.begin(), results.end(), [](const Metrics& m) { return !m.has_reference; });
}

constexpr std::string_view kNoReferenceNote =
    "no reference: the column map disables beta and vy, so the estimates are not scored (no error "
    "metrics)\n";

}  // namespace

std::string format_results_table(std::span<const Metrics> results) {
  std::string out = without_reference(results) ? std::string(kNoReferenceNote) : "";
  fmt::format_to(std::back_inserter(out), "{:<10}", "estimator");
  for (const MetricColumn& c : kMetricColumns)
    fmt::format_to(std::back_inserter(out), " {:>{}}", c.table_header, c.table_width);
  out += '\n';
  for (const Metrics& m : results) {
    fmt::format_to(std::back_inserter(out), "{:<10}", m.estimator);
    for (const MetricColumn& c : kMetricColumns) {
      const std::string cell = c.is_count()     ? fmt::format("{}", c.count_value(m))
                               : c.available(m) ? fixed3(c.statistic_value(m))
                                                : std::string("-");
      fmt::format_to(std::back_inserter(out), " {:>{}}", cell, c.table_width);
    }
    out += '\n';
  }
  return out;
}

std::string format_results_json(const std::string& file, const nlohmann::json& config,
                                const nlohmann::json& vehicle, std::span<const Metrics> results) {
  nlohmann::json j = {{"file", file}, {"config", config}, {"tool", tool_provenance()}};
  if (!vehicle.is_null()) j["vehicle"] = vehicle;
  nlohmann::json rows = nlohmann::json::array();
  for (const Metrics& m : results) rows.push_back(metrics_to_json(m));
  j["results"] = std::move(rows);
  if (without_reference(results)) j["reference"] = false;
  return j.dump() + "\n";
}

std::string format_results_csv(std::span<const Metrics> results) {
  std::string out = "estimator";
  for (const MetricColumn& c : kMetricColumns) fmt::format_to(std::back_inserter(out), ",{}", c.key);
  out += '\n';
  for (const Metrics& m : results) {
    out += m.estimator;
    for (const MetricColumn& c : kMetricColumns) {
      out += ',';
      if (c.is_count()) {
        fmt::format_to(std::back_inserter(out), "{}", c.count_value(m));
      } else if (c.available(m)) {  // otherwise an empty cell: estimate-only, or no σβ
        fmt::format_to(std::back_inserter(out), "{:.6f}", c.statistic_value(m));
      }
    }
    out += '\n';
  }
  return out;
}

TraceRecorder::TraceRecorder(const Trace& truth_at_T, std::span<Estimator* const> estimators)
    : truth_(truth_at_T),
      measurements_(truth_at_T.size()),
      estimates_(truth_at_T.size() * estimators.size()) {
  for (const Estimator* e : estimators) {
    ids_.emplace_back(e->id());
    layouts_.push_back(e->record_layout());
  }
}

void TraceRecorder::on_step(std::size_t k, const Measurement& measurement,
                            std::span<const Estimate> estimates) {
  if (k >= measurements_.size() || estimates.size() != ids_.size()) {
    throw std::invalid_argument("TraceRecorder: step outside the trace or wrong estimator count");
  }
  measurements_[k] = measurement;
  std::copy(estimates.begin(), estimates.end(),
            estimates_.begin() + static_cast<std::ptrdiff_t>(k * ids_.size()));
  steps_ = std::max(steps_, k + 1);
}

namespace {

// ",value" at 9 significant digits, or "," for a NaN (not available this step).
void append_cell(std::string& out, double v) {
  if (std::isnan(v)) {
    out += ',';
  } else {
    fmt::format_to(std::back_inserter(out), ",{:.9g}", v);
  }
}

void append_header(std::string& out, const std::string& id, const RecordLayout& layout) {
  fmt::format_to(std::back_inserter(out),
                 ",beta_{0}_deg,fallback_{0},gated_{0},fault_{0},sigma_beta_deg_{0},gates_{0}", id);
  for (std::size_t s = 0; s < kInnovationKindCount; ++s) {
    if (!layout.innovations[s]) continue;
    const auto& [name, unit] = kInnovationKindNames[s];
    fmt::format_to(std::back_inserter(out),
                   ",innovation_{1}_{2}_{0},innovation_std_{1}_{2}_{0},test_ratio_{1}_{0},used_{1}_{0}", id,
                   name, unit);
  }
  for (const InternalState& state : layout.states)
    fmt::format_to(std::back_inserter(out), ",state_{}_{}", state.name, id);
}

void append_estimate(std::string& out, const Estimate& e, const RecordLayout& layout) {
  fmt::format_to(std::back_inserter(out), ",{:.9g},{:d},{:d},{:d}", units::rad_to_deg(e.beta_rad),
                 e.gates.fallback() ? 1 : 0, e.gates.gated() ? 1 : 0, e.gates.fault() ? 1 : 0);
  append_cell(out, units::rad_to_deg(std::sqrt(e.beta_variance_rad2)));  // σβ from the record's σβ²
  fmt::format_to(std::back_inserter(out), ",{:d}", e.gates.bits);
  for (std::size_t s = 0; s < kInnovationKindCount; ++s) {
    if (!layout.innovations[s]) continue;
    const Innovation& in = e.innovations[s];
    const bool formed = in.status != Innovation::Status::kEmpty;
    append_cell(out, formed ? in.value : Estimate::kNaN);
    append_cell(out, formed ? std::sqrt(in.variance) : Estimate::kNaN);
    append_cell(out, formed ? in.test_ratio() : Estimate::kNaN);
    out += formed ? (in.status == Innovation::Status::kUsed ? ",1" : ",0") : ",";
  }
  for (std::size_t i = 0; i < layout.states.size(); ++i) append_cell(out, e.states[i]);
}

}  // namespace

std::string TraceRecorder::to_csv(const nlohmann::json& config) const {
  // One comment line (readers skip it): the tool's version and commit, then the config of the run.
  std::string out =
      fmt::format("# sideslip {} (commit {}) run config: {}\n", version(), git_commit(), config.dump());
  out +=
      "time_s,beta_true_deg,vx_true_mps,vy_true_mps,yaw_rate_m_deg_s,ax_m_mps2,ay_m_mps2,steer_m_deg,speed_m_"
      "mps";
  for (std::size_t i = 0; i < ids_.size(); ++i) append_header(out, ids_[i], layouts_[i]);
  out += '\n';
  for (std::size_t k = 0; k < steps_; ++k) {
    const Measurement& m = measurements_[k];
    if (truth_.has_reference()) {
      fmt::format_to(std::back_inserter(out), "{:.6f},{:.9g},{:.9g},{:.9g}", truth_.time_s[k],
                     units::rad_to_deg(truth_.beta_rad[k]), truth_.vx_mps[k], truth_.vy_mps[k]);
    } else {  // estimate-only: beta_true_deg and vy_true_mps empty, the columns kept
      fmt::format_to(std::back_inserter(out), "{:.6f},,{:.9g},", truth_.time_s[k], truth_.vx_mps[k]);
    }
    fmt::format_to(std::back_inserter(out), ",{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}",
                   units::rad_to_deg(m.yaw_rate_rad_s), m.ax_mps2, m.ay_mps2, units::rad_to_deg(m.steer_rad),
                   m.speed_mps);
    for (std::size_t i = 0; i < ids_.size(); ++i)
      append_estimate(out, estimates_[k * ids_.size() + i], layouts_[i]);
    out += '\n';
  }
  return out;
}

}  // namespace sideslip
