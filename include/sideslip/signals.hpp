#pragma once
// The signals that flow through the tool, SI units and ISO 8855 axes (x forward, y left, z up):
// a left turn has positive yaw rate, lateral acceleration, steer and sideslip.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace sideslip {

// Index of a wheel in per-wheel arrays, CarSim's naming: L1 front left ... R2 rear right.
enum Wheel : std::size_t { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };

// The recorded truth of one maneuver, column per signal, one entry per sample instant.
// Required signals are always filled; optional ones are empty when the source lacks them. A log
// without a reference (a production car's: no vy, no beta) has vy_mps and beta_rad empty.
struct Trace {
  std::string source;  // file name (or simulator case) for messages and reports

  std::vector<double> time_s;
  std::vector<double> vx_mps;  // CG velocity, vehicle axes
  std::vector<double> vy_mps;
  std::vector<double> beta_rad;  // sideslip at the CG, the truth the estimators are scored on
  std::vector<double> yaw_rate_rad_s;
  std::vector<double> ax_mps2;    // CG acceleration, vehicle axes (kinematic: v̇x − r vy)
  std::vector<double> ay_mps2;    // (kinematic: v̇y + r vx)
  std::vector<double> steer_rad;  // road-wheel angle δ at the front axle

  // Optional signals.
  std::array<std::vector<double>, 4> wheel_spin_rad_s;  // indexed by Wheel
  std::array<std::vector<double>, 4> wheel_speed_mps;   // linear wheel speeds (logs that give km/h)
  std::vector<double> ax_sm_mps2;                       // accelerometer-like, with gravity from roll/pitch
  std::vector<double> ay_sm_mps2;
  std::vector<double> roll_rad, pitch_rad, yaw_rad;
  std::vector<double> x_m, y_m, station_m;
  // Sideslip estimates recorded in the file (ColumnMap::recorded_estimates), by estimator id.
  std::map<std::string, std::vector<double>> recorded_beta_rad;

  std::size_t size() const { return time_s.size(); }
  // Whether the trace carries the reference sideslip the estimators are scored on.
  bool has_reference() const { return !beta_rad.empty(); }
};

// Calls f(in.signal, out.signal) for every signal of a Trace sampled at time_s (all but time_s itself,
// required and optional, empty or not): the one list of the fields, for the code that cuts or
// resamples a trace. A recorded estimate of `in` gets its entry in `out` first.
template <typename F>
void for_each_sampled_signal(const Trace& in, Trace& out, F f) {
  f(in.vx_mps, out.vx_mps);
  f(in.vy_mps, out.vy_mps);
  f(in.beta_rad, out.beta_rad);
  f(in.yaw_rate_rad_s, out.yaw_rate_rad_s);
  f(in.ax_mps2, out.ax_mps2);
  f(in.ay_mps2, out.ay_mps2);
  f(in.steer_rad, out.steer_rad);
  for (std::size_t w = 0; w < 4; ++w) {
    f(in.wheel_spin_rad_s[w], out.wheel_spin_rad_s[w]);
    f(in.wheel_speed_mps[w], out.wheel_speed_mps[w]);
  }
  f(in.ax_sm_mps2, out.ax_sm_mps2);
  f(in.ay_sm_mps2, out.ay_sm_mps2);
  f(in.roll_rad, out.roll_rad);
  f(in.pitch_rad, out.pitch_rad);
  f(in.yaw_rad, out.yaw_rad);
  f(in.x_m, out.x_m);
  f(in.y_m, out.y_m);
  f(in.station_m, out.station_m);
  for (const auto& [id, beta] : in.recorded_beta_rad) f(beta, out.recorded_beta_rad[id]);
}

// One sample of what the estimators see: the sensors as measured, at the estimator period T.
struct Measurement {
  double time_s = 0.0;
  double yaw_rate_rad_s = 0.0;  // r_m (eq 12)
  double ax_mps2 = 0.0;         // a_x,m
  double ay_mps2 = 0.0;         // a_y,m
  double steer_rad = 0.0;       // δ, road-wheel angle
  double speed_mps = 0.0;       // v_x,t: transmission / wheel speed (eq 15), or true vx with an error
};

// What Measurement::speed_mps measures, for one run (Estimator::describe_speed): the mean rolling speed
// of a set of wheels, `steered_share` of them on the steered front axle (the four wheels: 0.5); 0 when it
// is vx itself (the true vx, or the rear axle, whose wheels roll along the body's x axis).
struct SpeedSensor {
  double steered_share = 0.0;
};

// Why a step did not apply an estimator's normal measurement update, one bit per reason
// (Estimate::gates). Every counted step column of the results derives from these bits.
enum class GateReason : std::uint8_t {
  kLowYawFallback = 1u << 0,  // |r| < r_th: the low-yaw physical model (eqs 10-11, 25-26) integrated v̂y
  kLowSpeed = 1u << 1,        // speed below the estimator's minimum: state held, β̂ = 0 or held
  kFault = 1u << 2,           // the input sample was invalid (NaN/Inf, or outside the physical envelope
                              // of src/estimators/estimator_validation.hpp): the estimate was held
  kBadVariance = 1u << 3,     // an innovation variance S was not positive and finite: that update skipped
  kReset = 1u << 4,           // a consistency monitor found the filter diverged and restarted it
};

struct GateMask {
  std::uint8_t bits = 0;

  void set(GateReason r) { bits |= static_cast<std::uint8_t>(r); }
  bool has(GateReason r) const { return (bits & static_cast<std::uint8_t>(r)) != 0; }
  bool fallback() const { return has(GateReason::kLowYawFallback); }
  bool low_speed() const { return has(GateReason::kLowSpeed); }
  bool fault() const { return has(GateReason::kFault); }
  bool reset() const { return has(GateReason::kReset); }
  // Gated: the step's measurements did not correct the state as usual, for any reason but a reset (a
  // reset follows an update that was applied and found inconsistent; it is counted on its own).
  bool gated() const { return (bits & ~static_cast<std::uint8_t>(GateReason::kReset)) != 0; }
};

// The measurement kinds an estimator may fuse, one innovation slot each (Estimate::innovations).
enum class InnovationKind : std::size_t { kSpeed = 0, kLateralAccel = 1, kYawRate = 2 };
inline constexpr std::size_t kInnovationKindCount = 3;
// The slots' names and units, indexed by InnovationKind: speed_mps, lateral_accel_mps2, yaw_rate_rad_s.
struct InnovationKindName {
  std::string_view name;
  std::string_view unit;
};
inline constexpr std::array<InnovationKindName, kInnovationKindCount> kInnovationKindNames = {{
    {"speed", "mps"},
    {"lateral_accel", "mps2"},
    {"yaw_rate", "rad_s"},
}};

// One fused measurement of a step: ν = y − ŷ in the kind's unit (m/s, m/s², rad/s) and, where the
// estimator has one, S = H M Hᵀ + R (the unit squared). Empty where the estimator does not fuse it.
struct Innovation {
  enum class Status : std::uint8_t {
    kEmpty,     // not formed this step (or never, by this estimator)
    kUsed,      // it corrected the state
    kRejected,  // formed but not applied: a gate reason of the step (Estimate::gates)
  };
  double value = std::numeric_limits<double>::quiet_NaN();
  double variance = std::numeric_limits<double>::quiet_NaN();
  Status status = Status::kEmpty;

  // The test ratio ν²/S (the normalised innovation squared, χ²₁ for a consistent filter); NaN without S.
  double test_ratio() const { return value * value / variance; }
};

// The most internal states an estimator may report per step (Estimate::states); fusion has 7.
inline constexpr std::size_t kMaxInternalStates = 7;

// The per-step record every estimator emits (one uniform record, no getter per quantity), fixed-size:
// filling it allocates nothing.
struct Estimate {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  double beta_rad = 0.0;
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  // σβ², the variance of β̂ where the estimator has a covariance (NaN elsewhere). The variance, not σβ:
  // the scores need only σβ² and the square root is left to the writers that print σβ.
  double beta_variance_rad2 = kNaN;
  GateMask gates;
  std::array<Innovation, kInnovationKindCount> innovations{};  // indexed by InnovationKind
  // The estimator's named internal states (Estimator::record_layout().states, in that order), NaN beyond.
  std::array<double, kMaxInternalStates> states{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  std::array<double, 2> gain{kNaN, kNaN};              // the column acting on the speed (Aoki: ay) innovation
  std::array<double, 3> covariance{kNaN, kNaN, kNaN};  // P: (vx,vx), (vx,vy), (vy,vy) where it has one

  Innovation& innovation(InnovationKind k) { return innovations[static_cast<std::size_t>(k)]; }
  const Innovation& innovation(InnovationKind k) const { return innovations[static_cast<std::size_t>(k)]; }
};

// σβ² of β = atan(vy/vx) from the covariance of (vx, vy) by the delta method (first-order propagation,
// e.g. Bar-Shalom, Li & Kirubarajan, "Estimation with Applications to Tracking and Navigation", 2001,
// §1.4.16): ∇β = [−vy, vx] / (vx² + vy²), σβ² = ∇β P ∇βᵀ. NaN at vx = vy = 0 or for a P that gives a
// negative σβ² (not positive semi-definite). Written as (vy² pxx − 2 vx vy pxy + vx² pyy) / (vx² + vy²)²:
// one division and no square root on the hot path.
inline double sideslip_variance_rad2(double vx_mps, double vy_mps, double pxx, double pxy, double pyy) {
  const double n2 = vx_mps * vx_mps + vy_mps * vy_mps;
  const double numerator = vy_mps * vy_mps * pxx - 2.0 * vx_mps * vy_mps * pxy + vx_mps * vx_mps * pyy;
  return numerator >= 0.0 ? numerator / (n2 * n2) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace sideslip
