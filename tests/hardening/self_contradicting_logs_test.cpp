// Issue 27 class 4 through the real executable: a log that contradicts itself (a units row that lies, a
// steer in rad with no units row, a wheel radius off, one column mapped to ax and ay) and sensor settings
// implausible in size each run with a warning on stderr naming the signals and the likely mistake, and
// with `input.consistency: strict` are one error (exit 2, nothing on stdout, nothing written). The shipped
// logs pass the same checks (tests/truth/log_consistency_test.cpp).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "bad_input_check.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {

// A units row: s, km/h, km/h, deg, deg/s, g, g, deg, deg, deg, rpm × 4.
const std::string kWithUnits = kSourceDir + "/tests/data/bicycle_sine_0p025.csv";
// No units row (CarSim's default units: km/h, deg, deg/s, g, rpm).
const std::string kNoUnits = kSourceDir + "/data/maneuvers/dlc_high_mu.csv";

// `csv` with each data cell of the named columns replaced by edit(cell, data row index) (the header, a
// units row and comment lines are kept).
std::string edit_columns(const std::string& csv, const std::vector<std::string>& columns,
                         const std::function<std::string(const std::string&, std::size_t)>& edit) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> chosen;
  std::size_t row = 0;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    for (std::string c; std::getline(cells_in, c, ',');) cells.push_back(c);
    if (header) {
      for (const std::string& c : cells)
        chosen.push_back(std::find(columns.begin(), columns.end(), c.substr(c.find_first_not_of(' '))) !=
                         columns.end());
      header = false;
    } else if (!cells.empty() &&
               (std::isdigit(static_cast<unsigned char>(cells[0][0])) != 0 || cells[0][0] == '-')) {
      for (std::size_t i = 0; i < cells.size() && i < chosen.size(); ++i)
        if (chosen[i]) cells[i] = edit(cells[i], row);
      ++row;
    }
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += "\n";
  }
  return out;
}

// The values of the named columns multiplied by `factor`.
std::string scaled_columns(const std::string& csv, const std::vector<std::string>& columns, double factor) {
  return edit_columns(csv, columns, [&](const std::string& cell, std::size_t) {
    return fmt::format("{:.9g}", std::stod(cell) * factor);
  });
}

// Every value of the named columns from data row `from_row` on replaced by `value`.
std::string set_columns(const std::string& csv, const std::vector<std::string>& columns,
                        const std::string& value, std::size_t from_row = 0) {
  return edit_columns(
      csv, columns, [&](const std::string& cell, std::size_t row) { return row >= from_row ? value : cell; });
}

struct Contradiction {
  std::string name;
  // Writes the files into the scratch dir; returns the arguments of `sideslip run` but the config.
  std::function<std::vector<std::string>(const ScratchDir&)> make;
  std::string config_json;  // the run config's own keys ("" none), merged with the strict setting
  std::string warning;      // a regex the warning (and the strict error) must contain
};

void PrintTo(const Contradiction& c, std::ostream* os) { *os << c.name; }

const double kRadPerDeg = 3.14159265358979323846 / 180.0;

const std::vector<Contradiction>& contradictions() {
  static const std::vector<Contradiction> cases = {
      {"VxInMpsUnderKmh",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             file(d, "log.csv", scaled_columns(slurp(kWithUnits), {"Vx", "Vy"}, 1.0 / 3.6)), "--vehicle",
             kBigSuvFile};
       },
       "", "Vx looks like m/s labelled km/h: the wheel speeds agree with Vx × 3\\.6"},
      {"YawRateInRadPerSecondUnderDegPerSecond",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             file(d, "log.csv", scaled_columns(slurp(kWithUnits), {"AVz"}, kRadPerDeg)), "--vehicle",
             kBigSuvFile};
       },
       "", "ay against r·vx: .*the yaw rate looks like rad/s labelled deg/s"},
      {"AccelerationsInMps2UnderG",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             file(d, "log.csv", scaled_columns(slurp(kWithUnits), {"Ax", "Ay"}, 9.80665)), "--vehicle",
             kBigSuvFile};
       },
       "", "ay against r·vx: .*ay looks like m/s² labelled g"},
      {"SteerInRadWithoutAUnitsRow",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             file(d, "log.csv", scaled_columns(slurp(kNoUnits), {"Steer_L1", "Steer_R1"}, kRadPerDeg)),
             "--vehicle", kBigSuvFile};
       },
       "", "steer against r·L/vx in mild driving: .*the steer looks like rad read as deg"},
      {"WheelRadius3p8TimesTheLogs",
       [](const ScratchDir& d) {
         std::string v = slurp(kBigSuvFile);
         const std::size_t at = v.find("\"wheel_radius_m\"");
         const std::size_t colon = v.find(':', at), end = v.find_first_of(",}\n", colon);
         const double radius = std::stod(v.substr(colon + 1, end - colon - 1));
         v.replace(colon + 1, end - colon - 1, fmt::format(" {}", radius * 3.8));
         return std::vector<std::string>{kWithUnits, "--vehicle", file(d, "v.json", v)};
       },
       "", "wheel_radius_m \\([0-9.]+ m\\) looks 3\\.8× too large for this log's wheels"},
      {"AxAndAyMappedToOneColumn",
       [](const ScratchDir&) {
         return std::vector<std::string>{kWithUnits, "--vehicle", kBigSuvFile};
       },
       "\"columns\": {\"ax\": {\"column\": \"Ay\"}}", "ax and ay hold the same values at every sample"},
      {"LatencyOf40Seconds",
       [](const ScratchDir&) {
         return std::vector<std::string>{kWithUnits, "--vehicle", kBigSuvFile};
       },
       "\"sensors\": {\"yaw_rate_latency_s\": 40}",
       "key 'sensors\\.yaw_rate_latency_s': 40 s .*40 ms is 0\\.04 s"},
      {"JitterOf2Seconds",
       [](const ScratchDir&) {
         return std::vector<std::string>{kWithUnits, "--vehicle", kBigSuvFile};
       },
       "\"sensors\": {\"sample_time_jitter_s\": 2}", "key 'sensors\\.sample_time_jitter_s': 2 s"},
  };
  return cases;
}

class SelfContradictingLog : public ::testing::TestWithParam<Contradiction> {};

std::vector<std::string> with_config(std::vector<std::string> args, const ScratchDir& d,
                                     const std::string& keys, bool strict) {
  std::string json = "{" + keys;
  if (strict) json += std::string(keys.empty() ? "" : ", ") + "\"input\": {\"consistency\": \"strict\"}";
  json += "}";
  args.insert(args.begin(), "run");
  args.push_back("--config");
  args.push_back(file(d, strict ? "strict.json" : "warn.json", json));
  return args;
}

TEST_P(SelfContradictingLog, IsAWarningNamingTheMistake) {
  const Contradiction& c = GetParam();
  const ScratchDir dir(c.name + "_warn");
  const Outcome o = run_sideslip(with_config(c.make(dir), dir, c.config_json, false), dir.path());
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_FALSE(o.out.empty());
  EXPECT_TRUE(contains_regex(
      o.err, "sideslip: warning: [^\n]*" + c.warning + "[^\n]*\\(input\\.consistency: strict refuses it\\)"))
      << "expected /" << c.warning << "/ in a warning:\n"
      << o.err;
}

TEST_P(SelfContradictingLog, IsAnErrorWithStrictConsistency) {
  const Contradiction& c = GetParam();
  expect_one_located_error(
      {c.name, [&](const ScratchDir& d) { return with_config(c.make(d), d, c.config_json, true); },
       "inconsistent input \\(input\\.consistency: strict\\): .*" + c.warning});
}

INSTANTIATE_TEST_SUITE_P(Issue27, SelfContradictingLog, ::testing::ValuesIn(contradictions()),
                         [](const auto& info) { return info.param.name; });

// Values no metric may be computed from: exit 2 with one located message, never an inf, a 300-digit
// number or a row of zeros.
const std::vector<BadInput>& absurd_values() {
  static const std::vector<BadInput> cases = {
      {"TruthBeta1e308Deg",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "run", file(d, "log.csv", set_columns(slurp(kWithUnits), {"Beta"}, "1e308", 100)), "--vehicle",
             kBigSuvFile};
       },
       "log\\.csv:103: beta \\(column 'Beta'\\) is 1e\\+308 deg: a sideslip angle lies within ±180 deg"},
      {"RecordedEstimateBeyond180Deg",
       [](const ScratchDir& d) {
         std::string csv = slurp(kWithUnits);
         csv = set_columns(csv, {"Steer_SW"}, "400", 50);  // the recorded estimate's column, in deg
         const std::string c = file(d, "c.json",
                                    "{\"estimators\": {\"ids\": [\"rec\"], \"recorded\": {\"rec\": "
                                    "{\"column\": \"Steer_SW\", \"unit\": \"deg\"}}}}");
         return std::vector<std::string>{"run", file(d, "log.csv", csv), "--vehicle", kBigSuvFile, "--config",
                                         c};
       },
       "log\\.csv:53: estimators\\.recorded\\.rec \\(column 'Steer_SW'\\) is 400 deg"},
      {"ExternalEstimatorAnswers1e300",
       [](const ScratchDir& d) {
         const std::string script = file(d, "est.sh", "#!/bin/sh\nwhile read line; do echo 1e300; done\n");
         fs::permissions(script, fs::perms::owner_all);
         const std::string c = file(d, "c.json",
                                    "{\"estimators\": {\"ids\": [\"x\"], \"external\": {\"x\": "
                                    "{\"command\": [\"" +
                                        script + "\"]}}}}");
         return std::vector<std::string>{"run", kWithUnits, "--vehicle", kBigSuvFile, "--config", c};
       },
       "beta_rad 1e\\+300 is not a sideslip angle"},
      {"EveryStepBelowTheMinimumSpeed",
       [](const ScratchDir& d) {
         const std::string csv = set_columns(
             slurp(kWithUnits), {"Vx", "Vy", "Beta", "AVy_L1", "AVy_R1", "AVy_L2", "AVy_R2"}, "0");
         return std::vector<std::string>{"run",     file(d, "log.csv", csv),   "--vehicle", kBigSuvFile,
                                         "--trace", (d / "trace.csv").string()};
       },
       "log\\.csv: no valid step to score: every scored step of every estimator was a fault \\(0 of 201\\) "
       "or "
       "below the estimator's minimum speed \\(201 of 201"},
      {"EveryStepBelowTheMinimumSpeedInASweep",
       [](const ScratchDir& d) {
         const std::string csv = set_columns(
             slurp(kWithUnits), {"Vx", "Vy", "Beta", "AVy_L1", "AVy_R1", "AVy_L2", "AVy_R2"}, "0");
         const std::string log = file(d, "log.csv", csv);
         const std::string c = file(
             d, "s.json", "{\"seeds\": 1, \"cases\": [{\"name\": \"stop\", \"file\": \"" + log + "\"}]}");
         return std::vector<std::string>{"sweep", c, "--out", (d / "out").string(), "--jobs", "1"};
       },
       "case 'stop', seed index 0: no valid step to score"},
  };
  return cases;
}

class AbsurdValue : public ::testing::TestWithParam<BadInput> {};
TEST_P(AbsurdValue, IsOneLocatedError) { expect_one_located_error(GetParam()); }
INSTANTIATE_TEST_SUITE_P(Issue27, AbsurdValue, ::testing::ValuesIn(absurd_values()),
                         [](const auto& info) { return info.param.name; });

// The shipped logs run without a consistency warning, with the default config and strict alike.
TEST(SelfContradictingLog, TheShippedLogsRunWithoutAWarning) {
  for (const std::string& log : {kWithUnits, kNoUnits}) {
    const ScratchDir dir("shipped");
    const Outcome o = run_sideslip(with_config({log, "--vehicle", kBigSuvFile}, dir, "", true), dir.path());
    EXPECT_EQ(o.code, 0) << o.err;
    EXPECT_EQ(o.err.find("warning"), std::string::npos) << o.err;
  }
}

}  // namespace
}  // namespace sideslip::testing
