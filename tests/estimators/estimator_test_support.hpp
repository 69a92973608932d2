#pragma once
// Shared fixtures of the estimator tests: the paper's vehicle and trajectories that are exactly
// consistent with the estimators' discrete models (so that the only error left is the estimator's).
#include "support/big_suv_params.hpp"
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "sideslip/estimators/aoki_observer.hpp"
#include "sideslip/estimators/estimator_settings.hpp"
#include "sideslip/signals.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip::test {

// configs/vehicles/big_suv.json (public CarSim E-Class SUV data), unequal axle stiffnesses.
inline VehicleParams big_suv() { return sideslip::testing::big_suv_params(); }

struct KinematicTruth {
  std::vector<double> vx_mps, vy_mps, beta_rad;
  std::vector<Measurement> measurements;
};

// Truth vx(t), vy(t), r(t) given analytically; the accelerations are the forward differences of the
// discrete kinematic model (eqs 18-19): a_x,k = (vx_{k+1} − vx_k)/T − r_k vy_k, a_y,k = (vy_{k+1} − vy_k)/T
// + r_k vx_k, so x_{k+1} = Φ(r_k) x_k + Γ u_k holds exactly. Noise-free: speed_mps = vx.
inline KinematicTruth consistent_kinematic_trajectory(const std::function<double(double)>& vx,
                                                      const std::function<double(double)>& vy,
                                                      const std::function<double(double)>& r,
                                                      const std::function<double(double)>& steer,
                                                      double period_s, int steps) {
  KinematicTruth truth;
  for (int k = 0; k < steps; ++k) {
    const double t = k * period_s, t_next = (k + 1) * period_s;
    Measurement m;
    m.time_s = t;
    m.yaw_rate_rad_s = r(t);
    m.ax_mps2 = (vx(t_next) - vx(t)) / period_s - r(t) * vy(t);
    m.ay_mps2 = (vy(t_next) - vy(t)) / period_s + r(t) * vx(t);
    m.steer_rad = steer(t);
    m.speed_mps = vx(t);
    truth.vx_mps.push_back(vx(t));
    truth.vy_mps.push_back(vy(t));
    truth.beta_rad.push_back(std::atan(vy(t) / vx(t)));
    truth.measurements.push_back(m);
  }
  return truth;
}

// A circle at constant speed with vy offset, then sinusoidal lateral velocity, speed and yaw rate
// (|r| ≥ 0.3 rad/s throughout, above the low-yaw gate).
inline KinematicTruth circle_then_sinusoid(double period_s, double circle_s, double total_s) {
  auto vx = [circle_s](double t) {
    return t < circle_s ? 20.0 : 20.0 + 3.0 * std::sin(0.2 * (t - circle_s));
  };
  auto vy = [circle_s](double t) { return t < circle_s ? 0.5 : 0.5 + 0.8 * std::sin(0.7 * (t - circle_s)); };
  auto r = [circle_s](double t) { return t < circle_s ? 0.5 : 0.5 + 0.2 * std::sin(0.5 * (t - circle_s)); };
  auto steer = [](double) { return 0.03; };
  return consistent_kinematic_trajectory(vx, vy, r, steer, period_s, static_cast<int>(total_s / period_s));
}

// `estimator` run over `truth` from its first measurement converges: |β̂ − β| at the first step is above
// `first_error_above` (it had something to converge from) and from `late_from_s` on below
// `late_error_below`. `check` sees every estimate first (a fatal failure in it ends the run).
template <typename E>
void expect_converges(E& estimator, const KinematicTruth& truth, double late_from_s, double first_error_above,
                      double late_error_below, const std::function<void(const Estimate&)>& check) {
  estimator.reset(truth.measurements.front());
  double first_error = 0.0, max_late_error = 0.0;
  for (std::size_t k = 0; k < truth.measurements.size(); ++k) {
    const Estimate e = estimator.step(truth.measurements[k]);
    check(e);
    if (::testing::Test::HasFatalFailure()) return;
    const double error = std::abs(e.beta_rad - truth.beta_rad[k]);
    if (k == 0) first_error = error;
    if (truth.measurements[k].time_s >= late_from_s) max_late_error = std::max(max_late_error, error);
  }
  EXPECT_GT(first_error, first_error_above);
  EXPECT_LT(max_late_error, late_error_below);
}

// Aoki's observer on a trajectory of its own linear model: the forward-rectangular bicycle model
// x_{k+1} = x_k + T (A_b x_k + B_b δ_k) at a varying speed, outputs y_k = C_b x_k + D_b δ_k, from
// x_0 = (β, r) = (0.02, 0.1), 500 steps. `visit` sees each measurement, the true β and the estimate.
inline void run_aoki_on_its_own_model(
    const VehicleParams& v, const EstimatorSettings& s,
    const std::function<void(const Measurement&, double beta_true_rad, const Estimate&)>& visit) {
  AokiObserver observer(v, s);
  Eigen::Vector2d x(0.02, 0.1);
  for (int k = 0; k < 500; ++k) {
    const double t = k * s.period_s;
    const double vx = 25.0 + 5.0 * std::sin(0.1 * t);
    const double steer = 0.02 * std::sin(1.5 * t) + 0.01 * std::sin(0.37 * t);
    const AokiModel model = aoki_model(v, vx);
    const Eigen::Vector2d y = model.c * x + model.d * steer;
    Measurement m;
    m.time_s = t;
    m.ay_mps2 = y(aoki::kAy);
    m.yaw_rate_rad_s = y(aoki::kR);
    m.steer_rad = steer;
    m.speed_mps = vx;
    if (k == 0) observer.reset(m);
    visit(m, x(aoki::kBeta), observer.step(m));
    x += s.period_s * (model.a * x + model.b * steer);
  }
}

}  // namespace sideslip::test
