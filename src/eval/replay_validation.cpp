#include "sideslip/eval/replay_validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "sideslip/error.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// Cross-covariance of s shifted by k samples against m, the biased estimate (divided by n, not by the
// overlap; Box & Jenkins, "Time Series Analysis", §12.1.3): c(k) = (1/n) Σ_i (s[i + k] − s̄)(m[i] − m̄).
// Dividing by the overlap would favour large |k| whenever the ends are quiet (straight running).
double cross_covariance(const std::vector<double>& s, const std::vector<double>& m, double s_mean,
                        double m_mean, long long k) {
  const auto n = static_cast<long long>(m.size());
  const long long first = std::max(0LL, -k), past_last = std::min(n, n - k);
  double sum = 0.0;
  for (long long i = first; i < past_last; ++i)
    sum += (s[static_cast<std::size_t>(i + k)] - s_mean) * (m[static_cast<std::size_t>(i)] - m_mean);
  return sum / static_cast<double>(n);
}

// y(t) on the polyline through (time, values); t inside [time.front(), time.back()].
double at_time(const std::vector<double>& time, const std::vector<double>& values, double t) {
  const auto upper = std::upper_bound(time.begin(), time.end(), t);
  if (upper == time.end()) return values.back();
  if (upper == time.begin()) return values.front();
  const auto i = static_cast<std::size_t>(upper - time.begin());
  const double w = (t - time[i - 1]) / (time[i] - time[i - 1]);
  return values[i - 1] + w * (values[i] - values[i - 1]);
}

}  // namespace

const std::vector<ReplaySignal>& replay_signals() {
  static const std::vector<ReplaySignal> signals{{"yaw_rate", "deg/s", units::rad_to_deg(1.0),
                                                  [](const Trace& t) -> const auto& {return t.yaw_rate_rad_s;
}
}  // namespace sideslip
, {"ay", "m/s2", 1.0, [](const Trace& t) -> const auto& {return t.ay_mps2;
}
}
, {"beta", "deg", units::rad_to_deg(1.0), [](const Trace& t) -> const auto& {return t.beta_rad;
}
}
, {"vy", "m/s", 1.0, [](const Trace& t) -> const auto& {return t.vy_mps;
}
}
,
}
;
return signals;
}

SignalAgreement signal_agreement(const std::vector<double>& simulated, const std::vector<double>& measured,
                                 double dt_s) {
  if (simulated.size() != measured.size() || measured.size() < 2)
    throw InputError("signal_agreement: two series of the same length, at least 2, are needed");
  const std::size_t n = measured.size();
  SignalAgreement a;
  double sse = 0.0, sum_m2 = 0.0, sst = 0.0;
  const double m_mean = mean_of(measured), s_mean = mean_of(simulated);
  for (std::size_t i = 0; i < n; ++i) {
    const double e = simulated[i] - measured[i];
    sse += e * e;
    a.max_abs_error = std::max(a.max_abs_error, std::abs(e));
    sum_m2 += measured[i] * measured[i];
    sst += (measured[i] - m_mean) * (measured[i] - m_mean);
  }
  a.rms_error = std::sqrt(sse / static_cast<double>(n));
  // A measured signal that is zero throughout has no scale: nrms and R² are undefined (NaN).
  a.normalised_rms = sum_m2 > 0.0 ? a.rms_error / std::sqrt(sum_m2 / static_cast<double>(n))
                                  : std::numeric_limits<double>::quiet_NaN();
  a.r_squared = sst > 0.0 ? 1.0 - sse / sst : std::numeric_limits<double>::quiet_NaN();
  // The lag: argmax_k c(k) over |k| dt ≤ kMaxLag_s and at most half the series (the overlap stays long).
  const auto max_k =
      std::min(static_cast<long long>(std::floor(kMaxLag_s / dt_s + 1e-9)), static_cast<long long>(n / 2));
  long long best_k = 0;
  double best = cross_covariance(simulated, measured, s_mean, m_mean, 0);
  for (long long k = 1; k <= max_k; ++k) {
    for (const long long candidate : {k, -k}) {
      const double c = cross_covariance(simulated, measured, s_mean, m_mean, candidate);
      if (c > best) {
        best = c;
        best_k = candidate;
      }
    }
  }
  a.lag_s = static_cast<double>(best_k) * dt_s;
  return a;
}

ReplayComparison compare_replay(const Trace& simulated, const Trace& measured) {
  ReplayComparison out;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < simulated.size(); ++i) {
    const double t = simulated.time_s[i];
    if (t >= measured.time_s.front() && t <= measured.time_s.back()) {
      rows.push_back(i);
      out.time_s.push_back(t);
    }
  }
  if (rows.size() < 2) throw InputError("the replay and the log share fewer than two samples");
  const double dt = (out.time_s.back() - out.time_s.front()) / static_cast<double>(out.time_s.size() - 1);
  for (const ReplaySignal& signal : replay_signals()) {
    const std::vector<double>& s_all = signal.samples(simulated);
    const std::vector<double>& m_all = signal.samples(measured);
    std::vector<double> s, m;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      s.push_back(s_all[rows[k]]);
      m.push_back(at_time(measured.time_s, m_all, out.time_s[k]));
    }
    out.signals.push_back(signal_agreement(s, m, dt));
  }
  return out;
}

}  // namespace sideslip
