#pragma once
// The one interface every sideslip estimator implements. Estimators know nothing about files, JSON or
// the simulator: they are built from VehicleParams and EstimatorSettings and fed Measurements at T.
#include <array>
#include <span>
#include <string_view>

#include "sideslip/signals.hpp"

namespace sideslip {

// One internal state an estimator reports in Estimate::states: its name with its unit ("friction",
// "ay_bias_mps2"), as the trace writes it (state_<name>_<id>), and what it is.
struct InternalState {
  std::string_view name;
  std::string_view meaning;
};

// What an estimator's records carry besides β̂, v̂x, v̂y, σβ and the gates: the innovation slots it
// fills and its internal states, Estimate::states[i] being states[i] (at most kMaxInternalStates).
struct RecordLayout {
  std::array<bool, kInnovationKindCount> innovations{};  // indexed by InnovationKind
  std::span<const InternalState> states;
};

class Estimator {
 public:
  virtual ~Estimator() = default;

  // Short id used in tables and JSON: "aoki", "fw", "ekf", ...
  virtual std::string_view id() const = 0;

  // Start (or restart) from the first measurement: state, covariance and counters. The caller then steps
  // every sample, the first included: reset(m0); step(m0); step(m1); ... step(m_k) returns the estimate
  // at t_k (Aoki, F&W: the state of the forward rule at t_k; EKF: the posterior after y_k).
  virtual void reset(const Measurement& first) = 0;

  // What the run's speed signal measures (signals.hpp), told before reset(). The paper's estimators take
  // it as vx (eq 15) and ignore this; fusion models the steered wheels' share of it.
  virtual void describe_speed(const SpeedSensor&) {}

  // Advance by one sample period T with the measurement at step k and return the record for step k.
  // Must never return a non-finite estimate: invalid input is flagged (GateReason::kFault) and held.
  virtual Estimate step(const Measurement& m) = 0;

  // The innovation slots and internal states this estimator's records fill (none by default).
  virtual RecordLayout record_layout() const { return {}; }

  // After the last step of a run (the runner calls it once). An estimator in another process closes
  // its input and checks its exit here; the built-in ones have nothing to do.
  virtual void finish() {}
};

}  // namespace sideslip
