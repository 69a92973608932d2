// End-to-end on the measured REVS laps (data/real/): `sideslip run` with time windows (--from/--to and
// the run config's "window"), through the shell, from the repository root.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"

namespace {

using sideslip::testing::kSourceDir;
using sideslip::testing::Outcome;
using sideslip::testing::slurp;

const std::string kLog = "data/real/revs_ferrari250lm_laps1-2.csv";
const std::string kConfig = "configs/real/revs_ferrari250lm.json";
const std::string kRun = "run " + kLog + " --config " + kConfig;

class RevsWindow : public sideslip::testing::SourceDirCliTest {
 protected:
  RevsWindow() : SourceDirCliTest("real") {}

  Outcome ok(const std::string& args) const {
    const Outcome o = sideslip(args);
    EXPECT_EQ(o.code, 0) << args << "\n" << o.err;
    return o;
  }

  void expect_bad_input(const std::string& args, const std::vector<std::string>& parts) const {
    const Outcome o = sideslip(args);
    EXPECT_EQ(o.code, 2) << args << "\n" << o.err;
    for (const std::string& part : parts)
      EXPECT_NE(o.err.find(part), std::string::npos) << "expected '" << part << "' in: " << o.err;
    EXPECT_TRUE(o.out.empty()) << o.out;
  }
};

// The log's lines after the header, and the header.
struct LogLines {
  std::string header;
  std::vector<std::string> rows;
  std::vector<double> time_s;
};

LogLines read_log() {
  std::ifstream in(kSourceDir + "/" + kLog);
  LogLines log;
  std::getline(in, log.header);
  for (std::string line; std::getline(in, line);) {
    log.rows.push_back(line);
    log.time_s.push_back(std::stod(line.substr(0, line.find(','))));
  }
  return log;
}

// The trace file without its first line (the effective config, which names the window).
std::string trace_body(const std::string& trace) { return trace.substr(trace.find('\n') + 1); }

TEST_F(RevsWindow, AWindowOverTheWholeFileGivesTheSameBytesAsNoWindow) {
  const Outcome plain = ok(kRun + " --format csv --trace '" + (dir_ / "plain.csv").string() + "'");
  const Outcome whole =
      ok(kRun + " --format csv --from 149.99 --to 379.39 --trace '" + (dir_ / "whole.csv").string() + "'");
  ASSERT_FALSE(plain.out.empty());
  EXPECT_EQ(whole.out, plain.out);
  EXPECT_EQ(trace_body(slurp(dir_ / "whole.csv")), trace_body(slurp(dir_ / "plain.csv")));
  EXPECT_NE(whole.err.find("window 149.990 s to 379.390 s (22941 rows)"), std::string::npos) << whole.err;
  EXPECT_EQ(plain.err.find("window"), std::string::npos) << plain.err;
}

TEST_F(RevsWindow, AWindowIsTheFileCutToIt) {
  // The evaluation part: rows with t >= 278.5 s, written out as their own file, run without a window.
  const LogLines log = read_log();
  std::string cut = log.header + "\n";
  std::size_t rows = 0;
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    if (log.time_s[i] >= 278.5) {
      cut += log.rows[i] + "\n";
      ++rows;
    }
  }
  const auto cut_path = dir_ / "evaluation_part.csv";
  sideslip::testing::write_file(cut_path, cut);
  const Outcome windowed = ok(kRun + " --format csv --from 278.5");
  const Outcome file = ok("run '" + cut_path.string() + "' --config " + kConfig + " --format csv");
  ASSERT_FALSE(windowed.out.empty());
  EXPECT_EQ(windowed.out, file.out);
  // Steps: 100 Hz rows decimated by T / dt = 4 from the first row of the window: ceil(rows / 4).
  const std::size_t steps = (rows - 1) / 4 + 1;
  EXPECT_EQ(rows, 10090u);
  const auto j = nlohmann::json::parse(ok(kRun + " --format json --from 278.5").out);
  for (const auto& r : j["results"]) EXPECT_EQ(r["steps"], steps) << r["estimator"];
  EXPECT_EQ(j["config"]["window"], nlohmann::json({{"start_s", 278.5}}));
  EXPECT_NE(
      windowed.err.find(", window 278.500 s to 379.390 s (10090 rows), 2523 steps at T = 0.04 s (decimated)"),
      std::string::npos)
      << windowed.err;
}

TEST_F(RevsWindow, TheConfigKeyAndTheFlagsAgreeAndPrintConfigRoundTrips) {
  const Outcome printed = ok(kRun + " --from 150.5 --to 278.49 --print-config");
  const auto config = nlohmann::json::parse(printed.out);
  EXPECT_EQ(config["window"], nlohmann::json({{"start_s", 150.5}, {"end_s", 278.49}}));
  const auto path = dir_ / "printed.json";
  sideslip::testing::write_file(path, printed.out);
  const Outcome from_flags = ok(kRun + " --from 150.5 --to 278.49 --format csv");
  const Outcome from_file = ok("run " + kLog + " --config '" + path.string() + "' --format csv");
  EXPECT_EQ(from_file.out, from_flags.out);
  // The flags replace the config's bounds one by one.
  const Outcome mixed = ok("run " + kLog + " --config '" + path.string() + "' --from 160 --print-config");
  EXPECT_EQ(nlohmann::json::parse(mixed.out)["window"],
            nlohmann::json({{"start_s", 160.0}, {"end_s", 278.49}}));
}

TEST_F(RevsWindow, WindowsOutsideTheLogReversedOrEmptyAreErrors) {
  const std::string range = "the log spans 149.99 s to 379.39 s";
  expect_bad_input(kRun + " --from 100", {kLog, "--from/--to: start 100 s is outside the log", range});
  expect_bad_input(kRun + " --to 400", {"--from/--to: end 400 s is outside the log", range});
  expect_bad_input(kRun + " --from 300 --to 200",
                   {"--from/--to: the window end 200 s is not after its start 300 s"});
  expect_bad_input(
      kRun + " --from 200 --to 200.02",
      {"--from/--to: the window [200 s, 200.02 s] holds 3 samples spanning 0.02 s, less than one "
       "estimator step T = 0.04 s",
       range});
  auto late = nlohmann::json::parse(slurp(kSourceDir + "/" + kConfig));
  late["window"] = {{"start_s", 380}};
  const auto config = dir_ / "late.json";
  sideslip::testing::write_file(config, late.dump());
  expect_bad_input("run " + kLog + " --config '" + config.string() + "'",
                   {"key 'window': start 380 s is outside the log", range});
}

}  // namespace
