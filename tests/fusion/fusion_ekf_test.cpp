// The fusion EKF: one step by hand, fixed point and convergence on consistent data, NEES over seeded
// Monte-Carlo runs, bias observability, faults, and robustness to a wrong tire model.
#include "sideslip/estimators/fusion_ekf.hpp"

#include <gtest/gtest.h>

#include <memory>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <vector>

#include "fusion_test_support.hpp"
#include "sideslip/error.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

using fusion::kAyBias;
using fusion::kAyScale;
using fusion::kVx;
using fusion::kVy;

EstimatorSettings base_settings() { return EstimatorSettings{}; }

test::Profile slalom(double amplitude_rad_s, double period_s) {
  return {[=](double t) { return amplitude_rad_s * std::sin(2.0 * units::kPi * t / period_s); }};
}

// Two steps of a fresh filter recomputed by hand from the equations of fusion_ekf.hpp (two, so the
// prediction is checked too). `tire_learns`: the states the tire update moves at this measurement (1) or
// holds (0, a gate); the speed update holds s always, and with the gates on at the first step every slow
// state (nothing has excited them yet), at the second those the first tire update held. The prediction's
// covariance is not the filter's formula but the covariance of the prediction error itself, the linear map
//   e' = F (e − K ν) + Γ1 w − C S⁻¹ ν,  ν = H e + v,  E[n_ay v] = σa² (n_ay is in both w and v),
// of z = [e, w, v], which holds for any gain K: with a held state K ≠ P Hᵀ / S, and the cross term is
// F P Hᵀ S⁻¹ Cᵀ, not F K Cᵀ.
void expect_two_steps_by_hand(const FusionSettings& fs, const Measurement& first,
                              const fusion::State& tire_learns) {
  const VehicleParams v = test::big_suv();
  const EstimatorSettings es = base_settings();
  FusionEkf ekf(v, es, fs);
  ekf.reset(test::first_measurement(20.0));
  const fusion::FusionModel model(v);
  constexpr int n = fusion::kStateSize;

  fusion::State x;
  x << 20.0, 0.0, 0.0, 0.0, 0.85, 1.0, 0.0;
  fusion::Covariance p = fusion::Covariance::Zero();
  p.diagonal() << std::pow(fs.initial_vx_std_mps, 2), std::pow(fs.initial_vy_std_mps, 2),
      std::pow(fs.initial_bias_std_mps2, 2), std::pow(fs.initial_scale_std, 2),
      std::pow(fs.initial_friction_std, 2), std::pow(fs.initial_cornering_scale_std, 2),
      std::pow(fs.initial_road_gravity_std_mps2, 2);
  const double t = es.period_s;
  fusion::State speed_learns = fusion::State::Ones();
  if (fs.excitation_gates) speed_learns << 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0;

  Measurement m = first;
  for (int k = 0; k < 2; ++k) {
    m.time_s = k * t;
    const Estimate e = ekf.step(m);
    // Speed update.
    const double r1 = fs.speed_noise_mps * fs.speed_noise_mps;
    const double s1 = p(0, 0) + r1;
    fusion::State k1 = p.col(kVx).cwiseProduct(speed_learns) / s1;
    k1(kAyScale) = 0.0;  // speed_holds_scale: s is a consider state of the speed update (Schmidt)
    const double nu1 = m.speed_mps - x(kVx);
    x += k1 * nu1;
    fusion::MeasurementRow h1 = fusion::MeasurementRow::Zero();
    h1(kVx) = 1.0;
    const fusion::Covariance a1 = fusion::Covariance::Identity() - k1 * h1;
    p = a1 * p * a1.transpose() + k1 * r1 * k1.transpose();  // Joseph form, for any gain
    EXPECT_NEAR(e.innovation(InnovationKind::kSpeed).value, nu1, 1e-12);
    EXPECT_NEAR(e.innovation(InnovationKind::kSpeed).variance, s1, 1e-15);
    EXPECT_NEAR(e.gain[0], k1(kVx), 1e-12);
    EXPECT_NEAR(e.gain[1], k1(kVy), 1e-12);
    // Tire update.
    const fusion::LateralPrediction lp = model.lateral_accel(x, m);
    const double r2 = fs.tire_model_noise_mps2 * fs.tire_model_noise_mps2 +
                      std::pow(fs.saturation_noise_mps2 * lp.utilisation * lp.utilisation, 2);
    const double nu2 = m.ay_mps2 - lp.ay_mps2;
    const fusion::MeasurementRow h2 = lp.jacobian;
    const double s2 = (h2 * p * h2.transpose())(0, 0) + r2;
    const fusion::State k2 = (p * h2.transpose() / s2).cwiseProduct(tire_learns);
    const fusion::Covariance p_prior = p;
    x += k2 * nu2;
    const fusion::Covariance a2 = fusion::Covariance::Identity() - k2 * h2;
    p = a2 * p * a2.transpose() + k2 * r2 * k2.transpose();
    // Projections: µ ≥ max(µ_min, |a_m|/g), k inside its range.
    const double floor =
        std::clamp(std::hypot(m.ax_mps2, m.ay_mps2) / 9.80665, fs.min_friction, fs.max_friction);
    x(fusion::kFriction) = std::clamp(x(fusion::kFriction), floor, fs.max_friction);
    x(fusion::kCorneringScale) =
        std::clamp(x(fusion::kCorneringScale), fs.min_cornering_scale, fs.max_cornering_scale);
    EXPECT_FALSE(e.gates.reset()) << "step " << k;
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(ekf.state()(i), x(i), 1e-12) << "step " << k << " state " << i;
      for (int j = 0; j < n; ++j) EXPECT_NEAR(ekf.covariance()(i, j), p(i, j), 1e-12) << i << "," << j;
    }
    EXPECT_NEAR(e.beta_rad, std::atan(x(kVy) / x(kVx)), 1e-15);
    // Prediction: x̄ = f(x̂) + C ν2 / S2, written out.
    const double r = m.yaw_rate_rad_s;
    fusion::State xn = x;
    xn(kVx) = x(kVx) + t * (m.ax_mps2 + r * x(kVy));
    const double gain = 1.0 / (1.0 + x(kAyScale));
    xn(kVy) = x(kVy) + t * ((m.ay_mps2 - x(kAyBias)) * gain + x(fusion::kRoadGravity) - r * x(kVx));
    fusion::Covariance f = fusion::Covariance::Identity();
    f(kVx, kVy) = t * r;
    f(kVy, kVx) = -t * r;
    f(kVy, kAyBias) = -t * gain;
    f(kVy, kAyScale) = -t * (m.ay_mps2 - x(kAyBias)) * gain * gain;
    f(kVy, fusion::kRoadGravity) = t;
    fusion::NoiseInput g = fusion::NoiseInput::Zero();
    g(kVx, 0) = -t * x(kVy);
    g(kVx, 1) = -t;
    g(kVy, 0) = t * x(kVx);
    g(kVy, 2) = -t * gain;
    const Eigen::Vector3d q(std::pow(fs.yaw_rate_noise_rad_s, 2), std::pow(fs.accel_noise_mps2, 2),
                            std::pow(fs.accel_noise_mps2, 2));
    const fusion::State c = g.col(2) * q(2);  // C = Γ1(:, n_ay) σa²
    xn += c * nu2 / s2;
    // M = Cov(A z), z = [e (the tire update's prior error), w, v], A = [F (I − K H) − C H / S, Γ1, −F K − C /
    // S].
    Eigen::Matrix<double, n, n + 4> a;
    a.leftCols<n>() = f * (fusion::Covariance::Identity() - k2 * h2) - c * h2 / s2;
    a.block<n, 3>(0, n) = g;
    a.col(n + 3) = -f * k2 - c / s2;
    Eigen::Matrix<double, n + 4, n + 4> cov_z = Eigen::Matrix<double, n + 4, n + 4>::Zero();
    cov_z.topLeftCorner<n, n>() = p_prior;
    cov_z.block<3, 3>(n, n) = q.asDiagonal();
    cov_z(n + 3, n + 3) = r2;
    cov_z(n + 2, n + 3) = cov_z(n + 3, n + 2) = q(2);  // E[n_ay v_tire] = σa²
    p = a * cov_z * a.transpose();
    const double walks[n] = {0.0,
                             0.0,
                             std::pow(fs.bias_random_walk_mps2_sqrt_s, 2),
                             std::pow(fs.scale_random_walk_sqrt_s, 2),
                             std::pow(fs.friction_random_walk_sqrt_s, 2),
                             std::pow(fs.cornering_scale_random_walk_sqrt_s, 2),
                             std::pow(fs.road_gravity_random_walk_mps2_sqrt_s, 2)};
    for (int i = 0; i < n; ++i) {
      if (tire_learns(i) != 0.0 || !fs.excitation_gates) p(i, i) += walks[i] * t;  // a held state: no walk
    }
    x = xn;
    if (fs.excitation_gates) speed_learns = tire_learns;
  }
}

Measurement sample(double yaw_rate_rad_s, double ax_mps2, double ay_mps2, double steer_rad,
                   double speed_mps) {
  Measurement m;
  m.yaw_rate_rad_s = yaw_rate_rad_s;
  m.ax_mps2 = ax_mps2;
  m.ay_mps2 = ay_mps2;
  m.steer_rad = steer_rad;
  m.speed_mps = speed_mps;
  return m;
}

TEST(FusionEkf, TwoStepsRecomputedByHand) {
  FusionSettings fs;
  fs.excitation_gates = false;  // the equations without the gates' masks (the test below)
  expect_two_steps_by_hand(fs, sample(0.1, 0.2, 2.1, 0.02, 20.05), fusion::State::Ones());
}

// The same with the gates on, on a straight (|ay,m| and the model's force below cornering_accel_mps2,
// ρ below friction_utilisation): the tire update moves vx, vy, b (and g_y, off) and holds s, µ and k.
// With the held states' gain 0 the prediction's cross term needs P Hᵀ / S, not K (with K the filter's M
// differs from the error's covariance; on a slalom with k's prior σ 0 its (vy, µ) 2×2 minor went negative,
// which the health check takes for divergence: AStateStartedExactlyKnown… below).
TEST(FusionEkf, TwoStepsWithHeldStatesRecomputedByHand) {
  FusionSettings fs;
  ASSERT_TRUE(fs.excitation_gates);
  expect_two_steps_by_hand(fs, sample(0.01, 0.2, 0.2, 0.002, 20.05),
                           (fusion::State() << 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0).finished());
}

// Noise-free data of the filter's own model, a 20 s slalom started at the state reset() starts from; the
// speed vx or the four wheels' mean (the front pair rolling along δ, test::four_wheel_mean_speed).
std::vector<test::Sample> consistent_slalom(const VehicleParams& v, const FusionSettings& fs,
                                            bool four_wheel_speed) {
  test::GeneratorOptions o;
  o.noise = false;
  o.random_walks = false;
  o.duration_s = 20.0;
  o.four_wheel_speed = four_wheel_speed;
  o.initial << 20.0, 0.0, 0.0, 0.0, 0.85, 1.0, 0.0;
  return test::generate(v, fs, slalom(0.25, 4.0), o);
}

// The largest |x̂ − x| over the run of a filter started at the truth and told the speed's steered share.
double worst_state_error(const VehicleParams& v, const FusionSettings& fs,
                         const std::vector<test::Sample>& data, double steered_share) {
  FusionEkf ekf(v, base_settings(), fs);
  ekf.describe_speed(SpeedSensor{steered_share});
  ekf.reset(test::first_measurement(20.0));
  double worst = 0.0;
  for (const auto& s : data) {
    ekf.step(s.measurement);
    worst = std::max(worst, (ekf.state() - s.truth).cwiseAbs().maxCoeff());
  }
  return worst;
}

// Started exactly at the truth on noise-free data from its own model, the filter stays there: the truth
// is a fixed point of the recursion (every innovation is zero), whatever P does.
TEST(FusionEkf, TruthIsAFixedPointOnNoiseFreeConsistentData) {
  const VehicleParams v = test::big_suv();
  const FusionSettings fs;
  EXPECT_LT(worst_state_error(v, fs, consistent_slalom(v, fs, false), 0.0), 1e-9);
}

// The same with the speed a four-wheel mean: told so (SpeedSensor, share 0.5) the filter's h1 is that
// speed and the truth stays a fixed point. Taken as vx (not told, or steered_wheel_speed off, both the
// paper's eq 15) it is not: the speed innovation (vy + a r) sin δ / 2 moves the state.
TEST(FusionEkf, TruthIsAFixedPointWithAFourWheelSpeedWhenTheFilterIsToldSo) {
  const VehicleParams v = test::big_suv();
  const FusionSettings fs;
  const std::vector<test::Sample> data = consistent_slalom(v, fs, true);
  EXPECT_LT(worst_state_error(v, fs, data, 0.5), 1e-9);
  EXPECT_GT(worst_state_error(v, fs, data, 0.0), 1e-3);
  FusionSettings off = fs;
  off.steered_wheel_speed = false;
  EXPECT_EQ(worst_state_error(v, off, data, 0.5), worst_state_error(v, fs, data, 0.0));
  EXPECT_THROW(FusionEkf(v, base_settings(), fs).describe_speed(SpeedSensor{1.5}), std::invalid_argument);
}

// The restarts (reset gates) of `ekf` over 20 s of a noisy slalom of its own model, the truth at the
// priors (the generator's defaults: vx 20 m/s, µ 0.85, k 1, b = s = g_y = 0), its slow states not walking.
constexpr double kNoisySlalomDuration_s = 20.0;
int restarts_on_a_noisy_slalom(FusionEkf& ekf, const VehicleParams& v, const FusionSettings& fs) {
  test::GeneratorOptions o;
  o.random_walks = false;
  o.duration_s = kNoisySlalomDuration_s;
  ekf.reset(test::first_measurement(o.vx0_mps));
  int restarts = 0;
  for (const auto& s : test::generate(v, fs, slalom(0.25, 4.0), o)) {
    restarts += ekf.step(s.measurement).gates.has(GateReason::kReset) ? 1 : 0;
  }
  return restarts;
}

// A slow state started exactly known (prior σ 0, a legal setting) but allowed to walk: its variance is
// the walk's alone, σw² t at most. The health bound of diag(P) (10⁴ × the prior) must not be 0 for it, or
// the filter restarts at every step the walk has moved it (seen: initial_scale_std 0 gave a reset at every
// cornering step and 3.5° mean error on a step steer). Consistent noisy slalom, the truth at the priors.
TEST(FusionEkf, AStateStartedExactlyKnownMayWalkWithoutRestartingTheFilter) {
  const VehicleParams v = test::big_suv();
  struct Case {
    const char* name;
    int index;
    double FusionSettings::*prior_std;
    double FusionSettings::*walk;
  };
  const Case cases[] = {
      {"b", fusion::kAyBias, &FusionSettings::initial_bias_std_mps2,
       &FusionSettings::bias_random_walk_mps2_sqrt_s},
      {"s", fusion::kAyScale, &FusionSettings::initial_scale_std, &FusionSettings::scale_random_walk_sqrt_s},
      {"mu", fusion::kFriction, &FusionSettings::initial_friction_std,
       &FusionSettings::friction_random_walk_sqrt_s},
      {"k", fusion::kCorneringScale, &FusionSettings::initial_cornering_scale_std,
       &FusionSettings::cornering_scale_random_walk_sqrt_s},
      {"g_y", fusion::kRoadGravity, &FusionSettings::initial_road_gravity_std_mps2,
       &FusionSettings::road_gravity_random_walk_mps2_sqrt_s},
  };
  for (const Case& c : cases) {
    FusionSettings fs;
    fs.*(c.prior_std) = 0.0;
    fs.*(c.walk) = 0.01;
    FusionEkf ekf(v, base_settings(), fs);
    EXPECT_EQ(restarts_on_a_noisy_slalom(ekf, v, fs), 0) << c.name;
    const double variance = ekf.covariance()(c.index, c.index);
    EXPECT_GT(variance, 0.0) << c.name << ": the walk did not act";
    EXPECT_LE(variance, 0.01 * 0.01 * kNoisySlalomDuration_s) << c.name;
  }
}

// The tire pseudo-measurement's noise contains the accelerometer's (v_tire ⊇ n_ay): the joint covariance
// of (n_ay, v_tire), [[σa², σa²], [σa², R2]], is one only for R2 ≥ σa², so σ0 < σa is refused. At the
// boundary σ0 = σa (a noisy accelerometer told, the model error all sensor noise) the filter stays
// consistent: no restart on the generator's data. Before the check σa 0.6 against σ0 0.3 left the (vy, b)
// minor of P negative after the first step and restarted the filter at every second step.
TEST(FusionEkf, TheTireModelsNoiseContainsTheAccelerometersNoise) {
  const VehicleParams v = test::big_suv();
  FusionSettings fs;
  fs.accel_noise_mps2 = 0.6;
  EXPECT_THROW(FusionEkf(v, base_settings(), fs), InputError);
  fs.tire_model_noise_mps2 = fs.accel_noise_mps2;
  FusionEkf ekf(v, base_settings(), fs);
  EXPECT_EQ(restarts_on_a_noisy_slalom(ekf, v, fs), 0);
}

// Noise-free consistent data, wrong initial vy, bias, scale, friction and stiffness scale (k = 0.8): the
// error converges below 1e-6. µ and k are the slow pair (both act on the force near the limit; at 60 s
// they are still 8e-5 and 3e-5 off), hence 150 s.
TEST(FusionEkf, ConvergesOnNoiseFreeConsistentDataFromWrongStart) {
  const VehicleParams v = test::big_suv();
  FusionSettings fs;
  test::GeneratorOptions o;
  o.noise = false;
  o.duration_s = 150.0;
  // With k constant (the default random walk 0) its variance falls like 1/t and so does its gain: the
  // error then decays like 1/t, not exponentially. A random walk keeps the gain, as for b and s.
  fs.cornering_scale_random_walk_sqrt_s = 0.01;
  // The equations' convergence: without the gates, every state learns at every step of the slalom (the
  // gates hold k, s at its zero crossings and µ below ρ = 0.4: ExcitationGates* below).
  fs.excitation_gates = false;
  o.initial << 20.0, -0.3, 0.4, 0.04, 0.7, 0.8, 0.0;  // filter starts at vy = b = s = 0, µ = 0.85, k = 1
  const auto data = test::generate(v, fs, slalom(0.25, 4.0), o);
  FusionEkf ekf(v, base_settings(), fs);
  ekf.reset(test::first_measurement(20.5));
  fusion::State error_at_5s = fusion::State::Zero();
  for (const auto& s : data) {
    ekf.step(s.measurement);
    if (std::abs(s.measurement.time_s - 5.0) < 1e-9) error_at_5s = ekf.state() - s.truth;
  }
  const fusion::State final_error = ekf.state() - data.back().truth;
  EXPECT_LT(final_error.cwiseAbs().maxCoeff(), 1e-6) << final_error.transpose();
  EXPECT_LT(final_error.cwiseAbs().maxCoeff(), 1e-3 * error_at_5s.cwiseAbs().maxCoeff());
}

// 95% interval of the mean of N χ²(d) variables: Wilson-Hilferty approximation of χ²(N d) / N.
std::pair<double, double> nees_interval(int runs, int dim) {
  const double k = runs * dim;
  const double z = 1.959964;
  auto quantile = [&](double zz) {
    const double c = 2.0 / (9.0 * k);
    return k * std::pow(1.0 - c + zz * std::sqrt(c), 3) / runs;
  };
  return {quantile(-z), quantile(z)};
}

// Monte-Carlo NEES over 200 seeded runs on data consistent with the filter's own model (adaptive
// inflation off: it is a deliberate departure from the model; µ known, σµ = 0, because µ is unobservable
// in the linear range where a consistent run stays, so its P would only carry the prior). GIVEN the
// error of (vx, vy, b, s) and its block of P_k WHEN averaged over runs at t = 2, 5, 10 s THEN the mean
// lies in the 95% χ²(4) interval.
// The mean NEES of (vx, vy, b, s) at 2, 5 and 10 s over 200 runs of a consistent truth (slalom, 20 m/s),
// each run starting from the prior; `truth_walks`: b and s follow the filter's random walks.
void expect_consistent_nees(const FusionSettings& fs, bool truth_walks) {
  const VehicleParams v = test::big_suv();
  const int runs = 200;
  constexpr int kDim = 4;
  const std::vector<double> check_times{2.0, 5.0, 10.0};
  std::vector<double> nees_sum(check_times.size(), 0.0);
  for (int run = 0; run < runs; ++run) {
    Rng init(derive_stream_seed(7, run, 99));
    test::GeneratorOptions o;
    o.random_walks = truth_walks;
    o.seed = derive_stream_seed(7, run, 1);
    o.duration_s = 10.04;
    o.initial << 20.0 + fs.initial_vx_std_mps * init.normal(), fs.initial_vy_std_mps * init.normal(),
        fs.initial_bias_std_mps2 * init.normal(), fs.initial_scale_std * init.normal(), fs.initial_friction,
        1.0 + fs.initial_cornering_scale_std * init.normal(), 0.0;
    const auto data = test::generate(v, fs, slalom(0.1, 4.0), o);
    FusionEkf ekf(v, base_settings(), fs);
    ekf.reset(test::first_measurement(20.0));
    for (const auto& s : data) {
      ekf.step(s.measurement);
      for (std::size_t c = 0; c < check_times.size(); ++c) {
        if (std::abs(s.measurement.time_s - check_times[c]) < 1e-9) {
          const Eigen::Vector4d e = (ekf.state() - s.truth).head<kDim>();
          const Eigen::Matrix4d p = ekf.covariance().topLeftCorner<kDim, kDim>();
          nees_sum[c] += e.dot(p.ldlt().solve(e));
        }
      }
    }
  }
  const auto [low, high] = nees_interval(runs, kDim);
  for (std::size_t c = 0; c < check_times.size(); ++c) {
    const double mean = nees_sum[c] / runs;
    EXPECT_GT(mean, low) << "t = " << check_times[c];
    EXPECT_LT(mean, high) << "t = " << check_times[c];
    std::printf("NEES at t = %.0f s: %.3f (95%% interval [%.3f, %.3f])\n", check_times[c], mean, low, high);
  }
}

// The settings of the NEES tests: the filter's model is the truth's, µ and k known.
FusionSettings consistency_test_settings() {
  FusionSettings fs;
  // The measured sensor noise is a departure from the model too: its estimate scatters around the
  // expected white variance and inflates Q a little (NEES 3.50-3.81 with it); tested on its own below.
  fs.measured_input_noise = false;
  fs.initial_friction_std = 0.0;
  fs.friction_random_walk_sqrt_s = 0.0;
  // k known too: with σk0 = 0.3 the first-order linearisation of the bilinear k·α(vy) term makes the EKF
  // overconfident (measured mean NEES 14-72 at these times), a limit of the EKF, not of the data.
  fs.initial_cornering_scale_std = 0.0;
  fs.cornering_scale_random_walk_sqrt_s = 0.0;
  return fs;
}

TEST(FusionEkf, NeesIsInsideTheChiSquareIntervalOnConsistentData) {
  FusionSettings fs = consistency_test_settings();
  // The truth's b and s random-walk at every step; the gates hold s (no walk) at the slalom's zero
  // crossings, a model the truth does not follow (NEES 4.7 at 10 s with them).
  fs.excitation_gates = false;
  expect_consistent_nees(fs, true);
}

// A held state is a consider state (Schmidt): its gain is 0 and the Joseph form keeps P the covariance
// of the filter actually run, so with slow states that are truly constant where they are held (here b
// and s constant, no random walks in truth or filter) the gated filter is as consistent as the ungated.
TEST(FusionEkf, ExcitationGatesKeepTheFilterConsistentOnConstantSlowStates) {
  FusionSettings fs = consistency_test_settings();
  fs.bias_random_walk_mps2_sqrt_s = 0.0;
  fs.scale_random_walk_sqrt_s = 0.0;
  ASSERT_TRUE(fs.excitation_gates);
  expect_consistent_nees(fs, false);
}

// Straight road with the paper's steering and yaw-rate noise (the generator's sensors) and a wrong µ
// prior: nothing excites k, s or µ, so they hold exactly at their priors, their variances neither shrink
// nor grow, while b (a straight is its excitation) learns. Without the gates k̂ moves (errors-in-
// variables attenuation) and µ̂'s variance grows by its random walk.
TEST(FusionEkf, ExcitationGatesHoldUnexcitedStatesExactlyOnAStraight) {
  const VehicleParams v = test::big_suv();
  std::size_t moved = 0;  // steps at which a held state or its variance changed (gated run)
  auto run = [&](bool gates) {
    FusionSettings fs;
    fs.excitation_gates = gates;
    test::GeneratorOptions o;
    o.duration_s = 20.0;
    o.random_walks = false;
    o.truth_friction = 0.5;
    o.initial << 20.0, 0.0, 0.2, 0.0, 0.5, 1.0, 0.0;  // a 0.2 m/s² offset for b to find
    const auto data = test::generate(v, fs, {[](double) { return 0.0; }}, o);
    auto ekf = std::make_unique<FusionEkf>(v, base_settings(), fs);
    ekf->reset(test::first_measurement(20.0));
    const fusion::State x0 = ekf->state();
    const fusion::Covariance p0 = ekf->covariance();
    for (const auto& s : data) {
      ekf->step(s.measurement);
      for (int i : {fusion::kAyScale, fusion::kFriction, fusion::kCorneringScale}) {
        if (gates && (ekf->state()(i) != x0(i) || ekf->covariance()(i, i) != p0(i, i))) ++moved;
      }
    }
    return ekf;
  };
  const auto gated = run(true);
  const auto ungated = run(false);
  std::printf("straight 20 s: b gated %.3f, ungated %.3f m/s2; k ungated %.4f; var mu gated %.4f, ungated %.4f\n",
              gated->state()(fusion::kAyBias), ungated->state()(fusion::kAyBias),
              ungated->state()(fusion::kCorneringScale), gated->covariance()(fusion::kFriction, fusion::kFriction),
              ungated->covariance()(fusion::kFriction, fusion::kFriction));
  EXPECT_EQ(moved, 0u);
  EXPECT_NEAR(gated->state()(fusion::kAyBias), 0.2, 0.05);  // b learned
  EXPECT_GT(ungated->covariance()(fusion::kFriction, fusion::kFriction),
            gated->covariance()(fusion::kFriction, fusion::kFriction));
}

// Sensors ten times noisier than the settings say (σa 0.6 m/s² against 0.06, on ax and ay; the data's
// tire-model error as the filter's R2 assumes): with the sensors' noise measured online
// (measured_input_noise) the filter is consistent again, E[ẽ²] = P for vy: over 200 seeded runs and
// the steps of 10-20 s (the estimate settled, τ = 2 s), √(Σ ẽvy² / Σ Pvy) is within 10 % of 1; with the
// nominal noise the filter's σvy is more than two times too small (measured 2.3).
TEST(FusionEkf, MeasuredSensorNoiseKeepsTheFilterConsistentOnNoisierSensors) {
  const VehicleParams v = test::big_suv();
  FusionSettings filter;
  filter.consistency_monitor = false;  // its resets would hide the inconsistency being measured
  filter.initial_friction_std = 0.0;
  filter.friction_random_walk_sqrt_s = 0.0;
  filter.initial_cornering_scale_std = 0.0;
  filter.cornering_scale_random_walk_sqrt_s = 0.0;
  FusionSettings data = filter;
  data.accel_noise_mps2 = 0.6;
  // Model error variance R2 − σa² equal in both: σ0,data² − 0.6² = σ0,filter² − 0.06².
  data.tire_model_noise_mps2 =
      std::sqrt(filter.tire_model_noise_mps2 * filter.tire_model_noise_mps2 - 0.06 * 0.06 + 0.6 * 0.6);
  const int runs = 200;
  for (const bool measured : {true, false}) {
    filter.measured_input_noise = measured;
    double error_sq = 0.0, variance = 0.0;
    for (int run = 0; run < runs; ++run) {
      Rng init(derive_stream_seed(11, run, 99));
      test::GeneratorOptions o;
      o.seed = derive_stream_seed(11, run, 1);
      o.duration_s = 20.04;
      o.initial << 20.0 + filter.initial_vx_std_mps * init.normal(),
          filter.initial_vy_std_mps * init.normal(), filter.initial_bias_std_mps2 * init.normal(),
          filter.initial_scale_std * init.normal(), filter.initial_friction, 1.0, 0.0;
      const auto samples = test::generate(v, data, slalom(0.1, 4.0), o);
      FusionEkf ekf(v, base_settings(), filter);
      ekf.reset(test::first_measurement(20.0));
      for (const auto& s : samples) {
        ekf.step(s.measurement);
        if (s.measurement.time_s >= 10.0) {
          error_sq += std::pow(ekf.state()(kVy) - s.truth(kVy), 2);
          variance += ekf.covariance()(kVy, kVy);
        }
      }
    }
    const double ratio = std::sqrt(error_sq / variance);
    std::printf("measured noise %s: rms vy error / filter sigma_vy = %.3f\n", measured ? "on" : "off", ratio);
    if (measured) {
      EXPECT_NEAR(ratio, 1.0, 0.1);
    } else {
      EXPECT_GT(ratio, 2.0);
    }
  }
}

// A constant lateral accelerometer bias during steady cornering (scale state off, so that b alone is
// the offset): with sensor and model noise, the estimate averaged over 5-10 s is within 0.03 m/s² of it,
// and every sample after 5 s within 3.5 of the filter's own σb (the random walk keeps b̂ ≈ 0.05 m/s² noisy).
TEST(FusionEkf, ConstantAyBiasDuringSteadyCorneringIsObserved) {
  const VehicleParams v = test::big_suv();
  FusionSettings fs;
  fs.initial_scale_std = 0.0;
  fs.scale_random_walk_sqrt_s = 0.0;
  test::GeneratorOptions o;
  o.duration_s = 10.0;
  o.random_walks = false;
  o.initial << 20.0, 0.0, 0.3, 0.0, 0.85, 1.0, 0.0;
  const auto data = test::generate(v, fs, {[](double) { return 0.2; }}, o);
  FusionEkf ekf(v, base_settings(), fs);
  ekf.reset(test::first_measurement(20.0));
  double worst_normalised = 0.0, sum = 0.0;
  int count = 0;
  for (const auto& s : data) {
    ekf.step(s.measurement);
    if (s.measurement.time_s >= 5.0) {
      const double error = ekf.state()(kAyBias) - 0.3;
      worst_normalised =
          std::max(worst_normalised, std::abs(error) / std::sqrt(ekf.covariance()(kAyBias, kAyBias)));
      sum += ekf.state()(kAyBias);
      ++count;
    }
  }
  EXPECT_NEAR(sum / count, 0.3, 0.03);
  EXPECT_LT(worst_normalised, 3.5);
}

// With the scale state on, steady cornering cannot split b from s·ay (only their sum is observable);
// that sum converges to the true offset. In a slalom ay varies and both converge separately.
TEST(FusionEkf, BiasAndScaleAreSeparatedOnlyWhenAyVaries) {
  const VehicleParams v = test::big_suv();
  FusionSettings fs;
  test::GeneratorOptions o;
  o.duration_s = 20.0;
  o.random_walks = false;
  o.initial << 20.0, 0.0, 0.3, 0.0, 0.85, 1.0, 0.0;
  {
    const auto data = test::generate(v, fs, {[](double) { return 0.2; }}, o);
    FusionEkf ekf(v, base_settings(), fs);
    ekf.reset(test::first_measurement(20.0));
    for (const auto& s : data) ekf.step(s.measurement);
    const double combined = ekf.state()(kAyBias) + ekf.state()(kAyScale) * 0.2 * 20.0;  // b + s ay
    EXPECT_NEAR(combined, 0.3, 0.03);
  }
  o.initial << 20.0, 0.0, 0.3, 0.04, 0.85, 1.0, 0.0;  // offset and roll-gravity scale together
  const auto data = test::generate(v, fs, slalom(0.25, 4.0), o);
  FusionEkf ekf(v, base_settings(), fs);
  ekf.reset(test::first_measurement(20.0));
  for (const auto& s : data) ekf.step(s.measurement);
  EXPECT_NEAR(ekf.state()(kAyBias), 0.3, 0.03);
  EXPECT_NEAR(ekf.state()(kAyScale), 0.04, 0.01);
}

// The in-plane gravity state g_y (a bank): off by default, it stays exactly 0 with a zero row and column
// in P, whatever the data.
TEST(FusionEkf, RoadGravityStateOffStaysExactlyZero) {
  const VehicleParams v = test::big_suv();
  FusionSettings fs;
  test::GeneratorOptions o;
  o.initial << 20.0, 0.1, 0.2, 0.0, 0.85, 1.0, 0.4;  // a bank in the data
  const auto data = test::generate(v, fs, slalom(0.2, 4.0), o);
  FusionEkf ekf(v, base_settings(), fs);
  ekf.reset(test::first_measurement(20.0));
  for (const auto& s : data) ekf.step(s.measurement);
  EXPECT_EQ(ekf.state()(fusion::kRoadGravity), 0.0);
  EXPECT_EQ(ekf.covariance().row(fusion::kRoadGravity).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(ekf.covariance().col(fusion::kRoadGravity).cwiseAbs().maxCoeff(), 0.0);
}

// GIVEN noise-free consistent data on a bank (g_y = 0.5 m/s², no sensor offset) with a slalom, WHEN the
// bank state is off THEN b̂ takes the bank into the tire equation too and v̂y is wrong; WHEN it is on THEN
// ĝ_y finds the bank, b̂ stays near 0 and v̂y converges. And a true sensor offset is still found as b.
TEST(FusionEkf, RoadGravityStateTellsABankFromASensorOffsetWhileCornering) {
  const VehicleParams v = test::big_suv();
  const auto final_error = [&](const FusionSettings& fs, double bias, double bank) {
    test::GeneratorOptions o;
    o.noise = false;
    o.random_walks = false;
    o.duration_s = 60.0;
    o.initial << 20.0, 0.0, bias, 0.0, 0.85, 1.0, bank;
    const auto data = test::generate(v, fs, slalom(0.2, 4.0), o);
    FusionEkf ekf(v, base_settings(), fs);
    ekf.reset(test::first_measurement(20.0));
    double worst_vy_last_10s = 0.0;  // over 50-60 s
    for (const auto& s : data) {
      ekf.step(s.measurement);
      if (s.measurement.time_s >= 50.0)
        worst_vy_last_10s = std::max(worst_vy_last_10s, std::abs(ekf.state()(kVy) - s.truth(kVy)));
    }
    return std::make_tuple(worst_vy_last_10s, ekf.state()(kAyBias), ekf.state()(fusion::kRoadGravity));
  };
  FusionSettings off;
  FusionSettings on;
  on.initial_road_gravity_std_mps2 = 0.5;
  const auto [vy_off, b_off, g_off] = final_error(off, 0.0, 0.5);
  const auto [vy_on, b_on, g_on] = final_error(on, 0.0, 0.5);
  std::printf("bank 0.5: off |vy err| %.4f b %.3f; on |vy err| %.4f b %.3f g %.3f\n", vy_off, b_off, vy_on,
              b_on, g_on);
  EXPECT_GT(vy_off, 0.02);
  EXPECT_LT(vy_on, 0.1 * vy_off);
  EXPECT_NEAR(g_on, 0.5, 0.02);
  EXPECT_NEAR(b_on, 0.0, 0.02);
  const auto [vy_offset, b_offset, g_offset] = final_error(on, 0.3, 0.0);
  std::printf("offset 0.3: on |vy err| %.4f b %.3f g %.3f\n", vy_offset, b_offset, g_offset);
  EXPECT_LT(vy_offset, 0.1 * vy_off);
  EXPECT_NEAR(b_offset, 0.3, 0.02);
  EXPECT_NEAR(g_offset, 0.0, 0.02);
}

TEST(FusionEkf, NonFiniteSampleIsHeldAndFlagged) {
  const VehicleParams v = test::big_suv();
  FusionEkf ekf(v, base_settings(), FusionSettings{});
  test::GeneratorOptions o;
  o.duration_s = 4.0;
  const auto data = test::generate(v, FusionSettings{}, slalom(0.2, 4.0), o);
  ekf.reset(data.front().measurement);
  Estimate before;
  for (std::size_t k = 0; k < data.size(); ++k) {
    Measurement m = data[k].measurement;
    if (k == 50) m.ay_mps2 = std::numeric_limits<double>::quiet_NaN();
    if (k == 51) m.speed_mps = std::numeric_limits<double>::infinity();
    const Estimate e = ekf.step(m);
    if (k == 50 || k == 51) {
      EXPECT_TRUE(e.gates.fault());
      EXPECT_EQ(e.beta_rad, before.beta_rad);
    } else {
      EXPECT_FALSE(e.gates.fault());
      before = e;
    }
    EXPECT_TRUE(std::isfinite(e.beta_rad) && std::isfinite(e.vx_mps) && std::isfinite(e.vy_mps));
  }
  EXPECT_LT(std::abs(before.vy_mps - data.back().truth(kVy)), 0.1);
}

// Speed ramping to zero and back: no NaN, β̂ = 0 below min_speed_mps.
TEST(FusionEkf, SpeedThroughZeroStaysFinite) {
  const VehicleParams v = test::big_suv();
  const EstimatorSettings es = base_settings();
  FusionEkf ekf(v, es, FusionSettings{});
  ekf.reset(test::first_measurement(5.0));
  for (int k = 0; k < 500; ++k) {
    Measurement m;
    m.time_s = k * 0.04;
    m.speed_mps = std::abs(5.0 - 0.02 * k);  // 5 → 0 → 5 m/s
    m.ax_mps2 = k < 250 ? -0.5 : 0.5;
    m.yaw_rate_rad_s = 0.05;
    m.ay_mps2 = 0.05 * m.speed_mps;
    m.steer_rad = 0.01;
    const Estimate e = ekf.step(m);
    ASSERT_TRUE(std::isfinite(e.beta_rad) && std::isfinite(e.vx_mps) && std::isfinite(e.vy_mps)) << k;
    ASSERT_TRUE(ekf.covariance().allFinite());
    if (m.speed_mps < es.min_speed_mps) {
      EXPECT_EQ(e.beta_rad, 0.0);
      EXPECT_TRUE(e.gates.gated());
    }
    EXPECT_LT(std::abs(e.beta_rad), 0.2);
  }
}

// Straight driving, r = 0 for 60 s, with an accelerometer offset: the paper's kinematic filters are
// unobservable here, the fusion filter is not (the tire model says ay = 0, so ay,m is the offset).
TEST(FusionEkf, ZeroYawRateForSixtySecondsKeepsVyAndFindsTheOffset) {
  const VehicleParams v = test::big_suv();
  FusionSettings fs;
  test::GeneratorOptions o;
  o.duration_s = 60.0;
  o.random_walks = false;
  o.initial << 25.0, 0.0, -0.4, 0.0, 0.85, 1.0, 0.0;
  const auto data = test::generate(v, fs, {[](double) { return 0.0; }}, o);
  FusionEkf ekf(v, base_settings(), fs);
  ekf.reset(test::first_measurement(25.0));
  double worst_vy = 0.0;
  for (const auto& s : data) {
    const Estimate e = ekf.step(s.measurement);
    worst_vy = std::max(worst_vy, std::abs(e.vy_mps - s.truth(kVy)));
    ASSERT_TRUE(ekf.covariance().allFinite());
  }
  EXPECT_LT(worst_vy, 0.1);
  EXPECT_NEAR(ekf.state()(kAyBias), -0.4, 0.03);
  // P stays symmetric positive definite on the states that are on (g_y is off by default: its row and
  // column are exactly zero, RoadGravityStateOffStaysExactlyZero).
  constexpr int kOn = fusion::kRoadGravity;
  static_assert(kOn == fusion::kStateSize - 1, "the optional state is the last one");
  const Eigen::Matrix<double, kOn, kOn> active = ekf.covariance().topLeftCorner<kOn, kOn>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kOn, kOn>> eig(active);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

// Low µ (0.35) near the limit while the filter starts from the nominal µ0 = 0.85: the friction state
// learns the road (µ̂ within 0.05 of 0.35 over the last 4 s) and the mean |β error| is less than half
// that of the same filter with µ frozen at 0.85.
// s holds where the tire utilisation ρ ≥ scale_utilisation (fusion_settings.hpp: towards the limit ∂h/∂k
// vanishes and ∂h/∂s = F/m does not, so the tire law's error there would be learned as s). A held state
// is exact (no gain in either update, no random walk): with the threshold at 0 ŝ and its variance never
// move on a low-µ slalom to the limit; at the default ŝ learns in the linear range and holds at the
// peaks (model ρ ≥ 0.95 at the posterior).
TEST(FusionEkf, AyScaleHoldsExactlyNearTheLimit) {
  const VehicleParams v = test::big_suv();
  FusionSettings fs;
  test::GeneratorOptions o;
  o.duration_s = 12.0;
  o.vx0_mps = 15.0;
  o.truth_friction = 0.35;
  o.random_walks = false;
  o.tire_model_error = false;
  const auto data = test::generate(v, fs, slalom(0.3, 5.0), o);
  struct Counts {
    int moved = 0;            // steps at which ŝ or its variance changed
    int held_at_limit = 0;    // steps at which both held while the model's ρ ≥ 0.95
  };
  auto count = [&](double scale_utilisation) {
    FusionSettings f = fs;
    f.scale_utilisation = scale_utilisation;
    FusionEkf ekf(v, base_settings(), f);
    ekf.reset(test::first_measurement(15.0));
    const fusion::FusionModel model(v);
    Counts c;
    for (const auto& s : data) {
      const double before = ekf.state()(fusion::kAyScale);
      const double variance_before = ekf.covariance()(fusion::kAyScale, fusion::kAyScale);
      ekf.step(s.measurement);
      const bool held = ekf.state()(fusion::kAyScale) == before &&
                        ekf.covariance()(fusion::kAyScale, fusion::kAyScale) == variance_before;
      if (!held) ++c.moved;
      if (held && model.lateral_accel(ekf.state(), s.measurement).utilisation >= 0.95) ++c.held_at_limit;
    }
    return c;
  };
  const Counts never = count(1e-12);
  const Counts by_default = count(fs.scale_utilisation);
  std::printf("low-mu slalom to the limit: s moved on %d steps (default threshold), %d (threshold 0); "
              "held at rho >= 0.95 on %d\n", by_default.moved, never.moved, by_default.held_at_limit);
  EXPECT_EQ(never.moved, 0);
  EXPECT_GT(by_default.moved, 0);
  EXPECT_GT(by_default.held_at_limit, 0);
}

// The wheel speed's longitudinal slip is not in the model: a step of it (driving to coasting, the speed
// 0.15 m/s below vx from 4 s on) under steady cornering on otherwise consistent, noise-free data (truth
// s = 0). The speed update reaches s only through s → vy' → vy → r·vy → vx, so what it would learn there
// is the slip, not the scale; with `speed_holds_scale` ŝ moves only through the tire update and stays
// closer to the truth than when the speed update may move it.
TEST(FusionEkf, AyScaleIsNotLearnedFromTheWheelSpeedsLongitudinalSlip) {
  const VehicleParams v = test::big_suv();
  FusionSettings fs;
  test::GeneratorOptions o;
  o.duration_s = 12.0;
  o.noise = false;
  o.random_walks = false;
  o.tire_model_error = false;
  const auto consistent = test::generate(v, fs, {[](double t) { return t < 2.0 ? 0.0 : 0.25; }}, o);
  auto slipping = consistent;
  for (auto& s : slipping) {
    if (s.measurement.time_s >= 4.0) s.measurement.speed_mps -= 0.15;
  }
  auto worst_scale = [&](const std::vector<test::Sample>& data, bool holds) {
    FusionSettings f = fs;
    f.speed_holds_scale = holds;
    FusionEkf ekf(v, base_settings(), f);
    ekf.reset(test::first_measurement(o.vx0_mps));
    double worst = 0.0;
    for (const auto& s : data) {
      ekf.step(s.measurement);
      worst = std::max(worst, std::abs(ekf.state()(kAyScale)));
    }
    return worst;
  };
  // Without the slip the truth is a fixed point either way: what ŝ does below is the slip's.
  EXPECT_LT(worst_scale(consistent, true), 1e-9);
  EXPECT_LT(worst_scale(consistent, false), 1e-9);
  const double held = worst_scale(slipping, true);
  const double moved = worst_scale(slipping, false);
  std::printf("speed 0.15 m/s below vx from 4 s: max |s_hat| %.5f held in the speed update, %.5f not\n", held,
              moved);
  EXPECT_GT(moved, 0.01);  // allowed, the speed update learns the slip as an ay scale of 1 %
  EXPECT_LT(held, 0.6 * moved);
}

TEST(FusionEkf, FrictionIsLearnedNearTheLimitOnLowFriction) {
  const VehicleParams v = test::big_suv();
  FusionSettings fs;
  fs.initial_cornering_scale_std = 0.0;  // the stiffness is right here: the test isolates µ
  fs.cornering_scale_random_walk_sqrt_s = 0.0;
  test::GeneratorOptions o;
  o.duration_s = 12.0;
  o.vx0_mps = 15.0;
  o.truth_friction = 0.35;
  o.random_walks = false;
  o.tire_model_error = false;  // sensor noise only: the model error here is the wrong µ itself
  const auto data = test::generate(v, fs, slalom(0.21, 5.0), o);
  double worst_friction_error = 0.0;
  auto mean_error_deg = [&](bool learn_friction) {
    FusionSettings f = fs;
    if (!learn_friction) {
      f.initial_friction_std = 0.0;
      f.friction_random_walk_sqrt_s = 0.0;
    }
    FusionEkf ekf(v, base_settings(), f);
    ekf.reset(test::first_measurement(15.0));
    double sum = 0.0;
    for (const auto& s : data) {
      const Estimate e = ekf.step(s.measurement);
      sum += std::abs(e.beta_rad - std::atan(s.truth(kVy) / s.truth(kVx)));
      if (learn_friction && s.measurement.time_s >= 8.0) {
        worst_friction_error =
            std::max(worst_friction_error, std::abs(ekf.state()(fusion::kFriction) - 0.35));
      }
    }
    return units::rad_to_deg(sum / data.size());
  };
  double peak_ay = 0.0;
  for (const auto& s : data) peak_ay = std::max(peak_ay, std::abs(s.measurement.ay_mps2));
  const double learned = mean_error_deg(true);
  const double frozen = mean_error_deg(false);
  std::printf(
      "low mu: peak |ay| %.2f m/s2 (mu g = %.2f), mean |beta error| learned mu %.3f deg, frozen %.3f deg, "
      "worst |mu error| after 8 s %.3f\n",
      peak_ay, 0.35 * units::kStandardGravity_mps2, learned, frozen, worst_friction_error);
  EXPECT_GT(peak_ay, 0.8 * 0.35 * units::kStandardGravity_mps2);  // really near the limit
  EXPECT_LT(learned, 0.5 * frozen);
  EXPECT_LT(worst_friction_error, 0.05);
}

TEST(FusionEkf, SameInputsGiveIdenticalOutputs) {
  const VehicleParams v = test::big_suv();
  test::GeneratorOptions o;
  const auto data = test::generate(v, FusionSettings{}, slalom(0.2, 4.0), o);
  std::vector<double> first, second;
  for (auto* out : {&first, &second}) {
    FusionEkf ekf(v, base_settings(), FusionSettings{});
    ekf.reset(data.front().measurement);
    for (const auto& s : data) out->push_back(ekf.step(s.measurement).beta_rad);
  }
  EXPECT_EQ(first, second);
}

TEST(FusionEkf, InvalidSettingsNameTheKey) {
  FusionSettings fs;
  fs.tire_model_noise_mps2 = 0.0;
  try {
    FusionEkf ekf(test::big_suv(), base_settings(), fs);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fusion.tire_model_noise_mps2"), std::string::npos) << e.what();
  }
  VehicleParams v = test::big_suv();
  v.mass_kg = -1.0;
  EXPECT_THROW(FusionEkf(v, base_settings(), FusionSettings{}), InputError);
}

// No silent divergence, on data of the filter's own model: a wrong vehicle file (the truth's tires have
// half the stiffness the filter is told, and less grip) and an unmodelled bank (g_y = 1 m/s² in the truth,
// the filter's g_y state off). The consistency monitor sees the windowed NIS leave its χ² bound and
// restarts v̂y at the dynamic solution, keeping what the slow states learned (reset_steps > 0), on every
// seed; the estimate stays finite and bounded and the resets do not come every step. What this test does
// not claim: that the resets lower the error here. The conflict cannot be resolved by any state (the
// bank's force is in neither model), so the filter stays inconsistent, the monitor fires once per
// refilled window, and each restart costs a transient: over seeds 1-5 the last-3-s error is 1.20-3.06°
// with the monitor against 1.11-1.24° without (a former version of this test asserted on < off on seed 1
// alone, where it held by 1 %). Recovery is shown on the simulator, where the restart meets a filter
// that can become consistent again (consistency_recovery_test.cpp).
TEST(FusionEkf, ConsistencyMonitorDetectsAWrongVehicleAndAnUnmodelledBankAndStaysBounded) {
  const VehicleParams v = test::big_suv();
  FusionSettings fs;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    test::GeneratorOptions o;
    o.duration_s = 20.0;
    o.vx0_mps = 20.0;
    o.truth_friction = 0.5;
    o.truth_stiffness_scale = 0.5;
    o.random_walks = false;
    o.seed = seed;
    o.initial << 20.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0;  // g_y = 1 m/s²: a 6° bank
    const auto data = test::generate(v, fs, slalom(0.3, 5.0), o);
    auto run = [&](bool monitor, std::size_t& resets) {
      FusionSettings f = fs;
      f.consistency_monitor = monitor;
      // The generator's tire-model error is white and grows with the utilisation (σsat ρ², up to 2 m/s²
      // here); the measured sensor noise would take it for accelerometer noise and widen R2 until nothing
      // is inconsistent (0 resets). This test is about the monitor, so the noise stays as told.
      f.measured_input_noise = false;
      FusionEkf ekf(v, base_settings(), f);
      ekf.reset(test::first_measurement(20.0));
      double sum = 0.0;
      int n = 0;
      resets = 0;
      for (const auto& s : data) {
        const Estimate e = ekf.step(s.measurement);
        resets += e.gates.reset() ? 1 : 0;
        if (s.measurement.time_s >= 17.0) {
          sum += std::abs(e.beta_rad - std::atan(s.truth(kVy) / s.truth(kVx)));
          ++n;
        }
        EXPECT_TRUE(std::isfinite(e.beta_rad));
      }
      return units::rad_to_deg(sum / n);
    };
    std::size_t resets_on = 0, resets_off = 0;
    const double on = run(true, resets_on);
    const double off = run(false, resets_off);
    std::printf(
        "seed %llu, wrong vehicle + bank: last-3-s mean |beta error| monitor on %.3f deg (%zu resets), "
        "off %.3f deg\n",
        static_cast<unsigned long long>(seed), on, resets_on, off);
    EXPECT_GT(resets_on, 0u) << "seed " << seed;
    EXPECT_LT(resets_on, data.size() / 50);  // one per refilled window at most, not a reset every step
    EXPECT_EQ(resets_off, 0u);
    EXPECT_LT(on, 5.0) << "seed " << seed;  // bounded: the filter did not run away
  }
}

// k̂ regresses ay,m on ∂h/∂k, computed from the measured δ and r. On a straight their noise alone makes
// ∂h/∂k nonzero, uncorrelated with ay,m, and an ungated update drives k̂ towards 0 (errors-in-variables
// attenuation; k̂ fell from 1 to 0.7 in 5 s on the simulator). The excitation gates hold k where the
// model's tire force is below cornering_accel_mps2, so on a straight with the paper's steering noise
// (0.1°) k̂ stays exactly at its prior, while transient cornering on tires 18 % stiffer than the vehicle
// file teaches it the truth (noise-free consistent data: the filter's own convergence, not a noise
// figure). A steady circle would not: one ay for two unknowns, k and vy (k̂ ends at 1.02 there with µ̂
// held at the truth's, 1.13 when µ̂ may move with it).
TEST(FusionEkf, CorneringScaleIsLearnedFromCorneringNotFromSteeringNoiseOnAStraight) {
  const VehicleParams v = test::big_suv();
  FusionSettings fs;
  auto run = [&](double yaw_rate_amplitude_rad_s, bool noise) {
    test::GeneratorOptions o;
    o.duration_s = noise ? 20.0 : 60.0;
    o.noise = noise;
    o.random_walks = false;
    o.tire_model_error = false;
    o.truth_stiffness_scale = 1.18;  // the truth's tires; its state k stays 1 (the two would multiply)
    o.initial << 14.0, 0.0, 0.0, 0.0, 0.85, 1.0, 0.0;
    const auto data = test::generate(v, fs, slalom(yaw_rate_amplitude_rad_s, 4.0), o);
    Rng steer_noise(7);
    FusionEkf ekf(v, base_settings(), fs);
    ekf.reset(test::first_measurement(14.0));
    for (const auto& s : data) {
      Measurement m = s.measurement;
      if (noise) m.steer_rad += units::deg_to_rad(0.1) * steer_noise.normal();
      ekf.step(m);
    }
    std::printf("yaw rate amplitude %.2f rad/s, noise %d: k %.4f\n", yaw_rate_amplitude_rad_s, noise,
                ekf.state()(fusion::kCorneringScale));
    return ekf.state()(fusion::kCorneringScale);
  };
  EXPECT_EQ(run(0.0, true), 1.0);               // nothing to learn from: held at the prior
  EXPECT_NEAR(run(0.15, false), 1.18, 0.01);    // ay up to 2.1 m/s², transient: learned
}

}  // namespace
}  // namespace sideslip
