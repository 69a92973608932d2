// The consistency checks of a log (truth/log_consistency.hpp): every shipped log passes them with the
// run config and vehicle it ships with (the figures are printed, so the margin to each band is seen),
// and each usual mistake (a units row that lies, a column mapped twice, a wheel radius off, a steer in rad
// read as deg) applied to a shipped log is found and named. The bands follow from kinematics, so a
// property test: scaling the signal the mistake scales moves the figure by exactly that factor.
#include "sideslip/truth/log_consistency.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sideslip/config/run_config_json.hpp"
#include "sideslip/config/sweep_config.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/truth/truth_source.hpp"
#include "sideslip/units.hpp"
#include "support/source_dir.hpp"

namespace sideslip {
namespace {

namespace fs = std::filesystem;
using testing::in_source_dir;

struct ShippedLog {
  std::string log;
  RunConfig run;
  std::string what;  // where it is shipped (the sweep config and case, or the example config)
};

// Every log a shipped config reads (the sweep configs' file cases, the example run configs) and the
// test logs with the default config, each with its run config; the paths are the repository's.
std::vector<ShippedLog> shipped_logs() {
  std::vector<ShippedLog> out;
  std::vector<fs::path> sweeps;
  for (const char* dir : {"configs", "configs/sweeps", "configs/beyond", "configs/generalization"})
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".json") sweeps.push_back(e.path());
  std::sort(sweeps.begin(), sweeps.end());
  for (const fs::path& p : sweeps) {
    SweepConfig config;
    try {
      config = load_sweep_config(p.string());
    } catch (const InputError&) {
      continue;  // not a sweep config (configs/beyond/*.json are maneuvers)
    }
    for (std::size_t c = 0; c < config.cases.size(); ++c) {
      for (std::size_t point = 0; point < grid_point_count(config); ++point) {
        const RunConfig run = scenario_run_config(config, c, point);
        // Every grid point's sensor settings; the log once per case (the grid does not remap columns).
        EXPECT_TRUE(sensor_settings_findings(run.sensors).empty())
            << p << " case " << config.cases[c].name << " point " << point << ": "
            << sensor_settings_findings(run.sensors).front();
        if (point == 0 && !config.cases[c].file.empty())
          out.push_back(
              {config.cases[c].file, run, fmt::format("{} case '{}'", p.string(), config.cases[c].name)});
      }
    }
  }
  const auto example = [&](const std::string& log, const std::string& config) {
    out.push_back({log, load_run_config(config), config});
  };
  example("data/examples/vbox_dlc_high_mu.vbo", "configs/examples/vbo.json");
  example("data/examples/vbox_dlc_high_mu.vbo", "configs/examples/vbo_estimate_only.json");
  example("data/examples/vbox_dlc_high_mu.csv", "configs/examples/vbox.json");
  example("data/maneuvers/dlc_high_mu.csv", "configs/examples/external_fw.json");
  for (const char* log : {"tests/data/bicycle_sine_0p01.csv", "tests/data/bicycle_sine_0p025.csv"})
    out.push_back({log, RunConfig{}, "default config"});
  for (const char* log : {"data/maneuvers/dlc_high_mu.csv", "data/maneuvers/dlc_low_mu.csv",
                          "data/maneuvers/dlc_split_mu.csv", "data/maneuvers/slalom_high_mu.csv",
                          "data/maneuvers/slalom_low_mu.csv", "data/maneuvers/slalom_split_mu.csv"})
    out.push_back({log, RunConfig{}, "default config"});
  return out;
}

std::string figure(const std::optional<double>& v) { return v ? fmt::format("{:.3f}", *v) : "-"; }

TEST(LogConsistency, EveryShippedLogPassesEveryCheck) {
  in_source_dir([] {
    const std::vector<ShippedLog> logs = shipped_logs();
    ASSERT_GE(logs.size(), 20u);
    for (const ShippedLog& s : logs) {
      const VehicleParams vehicle = load_vehicle_file(s.run.vehicle_path).params;
      const LogTruth log = read_log(log_file_spec(s.log, s.run), vehicle);
      const LogConsistencyFigures f = log_consistency_figures(log.trace, vehicle);
      std::cout << fmt::format(
          "{} ({}): wheels/vx {}, ay/(r vx) {}, ax/(dvx/dt - r vy) {}, steer/(r L/vx) {}; p99 |ax| {:.1f}, "
          "|ay| {:.1f} m/s2, |r| {:.1f} deg/s, |steer| {:.1f} deg, vx {:.1f} m/s\n",
          s.log, s.what, figure(f.wheel_over_vx), figure(f.ay_over_r_vx), figure(f.ax_over_dvx_dt),
          figure(f.steer_over_kinematic), f.p99_abs_ax_mps2, f.p99_abs_ay_mps2,
          units::rad_to_deg(f.p99_abs_yaw_rate_rad_s), units::rad_to_deg(f.p99_abs_steer_rad), f.p99_vx_mps);
      const std::vector<std::string> findings = log_consistency_findings(log.trace, vehicle);
      EXPECT_TRUE(findings.empty()) << s.log << " (" << s.what << "): " << findings.front();
      EXPECT_TRUE(log.consistency_warnings.empty());
    }
  });
}

// The shipped DLC (CarSim, wheel spin in rpm) and the vehicle the paper's sweeps tell the estimators.
struct Dlc {
  VehicleParams vehicle;
  Trace trace;
};
Dlc dlc() {
  Dlc d;
  in_source_dir([&] {
    d.vehicle = load_vehicle_file("configs/vehicles/big_suv.json").params;
    d.trace = read_log(log_file_spec("data/maneuvers/dlc_high_mu.csv", RunConfig{}), d.vehicle).trace;
  });
  return d;
}

void scale(std::vector<double>& v, double factor) {
  for (double& x : v) x *= factor;
}

// The one finding about `signal`, which must contain `mistake`.
void expect_finding(const Trace& t, const VehicleParams& v, const std::string& signal,
                    const std::string& mistake) {
  const std::vector<std::string> findings = log_consistency_findings(t, v);
  bool found = false;
  for (const std::string& f : findings)
    found = found || (f.starts_with(signal) && f.find(mistake) != std::string::npos);
  std::string all;
  for (const std::string& f : findings) all += "\n  " + f;
  EXPECT_TRUE(found) << "expected '" << signal << "...: " << mistake << "' among:" << all;
}

// The committed DLC with one signal scaled by `factor` (a unit or sign mistake): the finding about
// `signal` names `mistake`.
void expect_finding_when_scaled(std::vector<double> Trace::*scaled, double factor, const std::string& signal,
                                const std::string& mistake) {
  Dlc d = dlc();
  scale(d.trace.*scaled, factor);
  expect_finding(d.trace, d.vehicle, signal, mistake);
}

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

// The figures are ratios of one signal to kinematics: scaling the subject by c moves its figure by c
// (exactly for the wheels and the steer, whose samples are chosen on other signals; ay's samples are
// chosen on ay too, so within a few per cent).
TEST(LogConsistency, FiguresScaleWithTheSignalTheyCompare) {
  const Dlc d = dlc();
  const LogConsistencyFigures base = log_consistency_figures(d.trace, d.vehicle);
  ASSERT_TRUE(base.wheel_over_vx && base.ay_over_r_vx && base.steer_over_kinematic);
  for (const double c : {0.5, 2.0, 1.0 / kDegPerRad, 9.80665}) {
    Trace t = d.trace;
    for (auto& w : t.wheel_spin_rad_s) scale(w, c);
    scale(t.steer_rad, c);
    const LogConsistencyFigures f = log_consistency_figures(t, d.vehicle);
    EXPECT_NEAR(*f.wheel_over_vx / *base.wheel_over_vx, c, 1e-12 * c);
    EXPECT_NEAR(*f.steer_over_kinematic / *base.steer_over_kinematic, c, 1e-12 * c);
    Trace a = d.trace;
    scale(a.ay_mps2, c);
    EXPECT_NEAR(*log_consistency_figures(a, d.vehicle).ay_over_r_vx / *base.ay_over_r_vx, c, 0.05 * c);
  }
}

TEST(LogConsistency, VxInMpsLabelledKmhIsNamed) {
  // 1 / 3.6: what a km/h units row does to values in m/s.
  expect_finding_when_scaled(&Trace::vx_mps, 1.0 / 3.6, "Vx against the wheel speeds",
                             "Vx looks like m/s labelled km/h: the wheel speeds agree with Vx × 3.6");
}

TEST(LogConsistency, WheelSpeedsInMpsLabelledKmhAreNamed) {
  Dlc d = dlc();
  for (std::size_t w = 0; w < 4; ++w) {
    d.trace.wheel_speed_mps[w] = d.trace.wheel_spin_rad_s[w];
    scale(d.trace.wheel_speed_mps[w], d.vehicle.wheel_radius_m / 3.6);  // linear speeds read as km/h
    d.trace.wheel_spin_rad_s[w].clear();
  }
  expect_finding(d.trace, d.vehicle, "Vx against the wheel speeds",
                 "the wheel speeds look like m/s labelled km/h");
}

TEST(LogConsistency, AWheelRadiusOffIsNamedWithItsFactor) {
  Dlc d = dlc();
  d.vehicle.wheel_radius_m *= 3.8;
  expect_finding(d.trace, d.vehicle, "Vx against the wheel speeds", "wheel_radius_m");
  expect_finding(d.trace, d.vehicle, "Vx against the wheel speeds",
                 "looks 3.8× too large for this log's wheels");
}

TEST(LogConsistency, YawRateInRadPerSecondLabelledDegPerSecondIsNamed) {
  expect_finding_when_scaled(&Trace::yaw_rate_rad_s, 1.0 / kDegPerRad, "ay against r·vx",
                             "the yaw rate looks like rad/s labelled deg/s");
}

TEST(LogConsistency, AccelerationsInMps2LabelledGAreNamed) {
  Dlc d = dlc();
  scale(d.trace.ay_mps2, 9.80665);
  scale(d.trace.ax_mps2, 9.80665);
  expect_finding(d.trace, d.vehicle, "ay against r·vx", "ay looks like m/s² labelled g");
  expect_finding(d.trace, d.vehicle, "ay:", "m/s² labelled g?");
  // The DLC runs at constant speed: ax has no change of Vx to compare with. The REVS laps brake and
  // accelerate.
  in_source_dir([] {
    RunConfig run = load_sweep_config("configs/real.json").run;
    const VehicleParams v = load_vehicle_file(run.vehicle_path).params;
    Trace t = read_log(log_file_spec("data/real/revs_ferrari250lm_laps1-2.csv", run), v).trace;
    ASSERT_TRUE(log_consistency_findings(t, v).empty());
    scale(t.ax_mps2, 9.80665);
    expect_finding(t, v, "ax against dVx/dt", "ax looks like m/s² labelled g");
  });
}

TEST(LogConsistency, SteerInRadReadAsDegIsNamed) {
  expect_finding_when_scaled(&Trace::steer_rad, 1.0 / kDegPerRad, "steer against r·L/vx",
                             "the steer looks like rad read as deg");
}

TEST(LogConsistency, SteeringWheelAngleAsRoadWheelAngleIsNamed) {
  Dlc d = dlc();
  scale(d.trace.steer_rad, d.vehicle.steering_ratio);
  expect_finding(d.trace, d.vehicle, "steer against r·L/vx", "steering-wheel angle");
}

TEST(LogConsistency, AnAxisConventionFlipIsNamed) {
  expect_finding_when_scaled(&Trace::ay_mps2, -1.0, "ay against r·vx", "opposite signs");
}

TEST(LogConsistency, OneColumnMappedToAxAndAyIsNamed) {
  Dlc d = dlc();
  d.trace.ax_mps2 = d.trace.ay_mps2;
  expect_finding(d.trace, d.vehicle, "ax and ay", "hold the same values at every sample");
}

TEST(LogConsistency, AStraightLogSkipsTheChecksItCannotMake) {
  Dlc d = dlc();
  const std::size_t n = d.trace.size();
  d.trace.yaw_rate_rad_s.assign(n, 0.0);
  d.trace.ay_mps2.assign(n, 0.0);
  d.trace.steer_rad.assign(n, 0.0);
  const LogConsistencyFigures f = log_consistency_figures(d.trace, d.vehicle);
  EXPECT_FALSE(f.ay_over_r_vx);
  EXPECT_FALSE(f.steer_over_kinematic);
  EXPECT_TRUE(log_consistency_findings(d.trace, d.vehicle).empty());
}

TEST(LogConsistency, LatencyAndJitterImplausibleInSizeNameTheirKeys) {
  SensorSettings s = paper_sensor_settings();
  EXPECT_TRUE(sensor_settings_findings(s).empty());
  s.ay_latency_s = 40.0;
  s.sample_time_jitter_s = 2.0;
  const std::vector<std::string> f = sensor_settings_findings(s);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NE(f[0].find("key 'sensors.ay_latency_s': 40 s"), std::string::npos) << f[0];
  EXPECT_NE(f[0].find("40 ms is 0.04 s"), std::string::npos) << f[0];
  EXPECT_NE(f[1].find("key 'sensors.sample_time_jitter_s': 2 s"), std::string::npos) << f[1];
}

TEST(LogConsistency, StrictMakesTheFirstFindingAnErrorNamingTheSource) {
  const std::vector<std::string> findings = {"ay against r·vx: first", "second"};
  const std::vector<std::string> warn =
      consistency_warnings(findings, InputLimits::Consistency::kWarn, "log.csv");
  ASSERT_EQ(warn.size(), 2u);
  EXPECT_EQ(warn[0],
            "sideslip: warning: log.csv: ay against r·vx: first (input.consistency: strict refuses it)\n");
  try {
    consistency_warnings(findings, InputLimits::Consistency::kStrict, "log.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "log.csv: inconsistent input (input.consistency: strict): ay against r·vx: first");
  }
}

}  // namespace
}  // namespace sideslip
