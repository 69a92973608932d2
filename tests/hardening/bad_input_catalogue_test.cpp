// The bad-input catalogue (issue 6): malformed CSV, configs, vehicles and flags through the real
// executable. Each must exit 2 with exactly one line on stderr, "sideslip: error: " and the location
// (file:line[:column] or the key path or the flag), print nothing on stdout (no partial table), and
// leave no file behind. CRLF line ends and a UTF-8 BOM are accepted and change no output byte.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "hardening/bad_input_check.hpp"

namespace sideslip::testing {
namespace {

const std::string kRow0 = "0, 80, 0, 0, 0, 0, 0, 0\n";
const std::string kRow1 = "0.04, 80, 0, 0, 0, 0, 0, 0\n";

std::vector<std::string> replay_args(const ScratchDir& d, const std::string& log) {
  return {"simulate", "--replay", log, "--vehicle", kBigSuvFile, "-o", (d / "replay.csv").string()};
}

// `sideslip sweep` on a config of one replay case whose block is `replay_block` (JSON), and `rest`
// (more top-level keys, with a leading comma).
std::vector<std::string> replay_case_args(const ScratchDir& d, const std::string& replay_block,
                                          const std::string& rest = "") {
  const std::string config =
      R"({"run": {"sensors": {"preset": "none"}}, "cases": [{"name": "r", "replay": )" + replay_block + "}]" +
      rest + "}";
  return {"sweep", file(d, "replay_sweep.json", config), "--out", (d / "out").string()};
}
const std::string kSlalomLog = kSourceDir + "/data/maneuvers/slalom_high_mu.csv";

// A small VBOX .vbo log (Latin-1 degree signs, CR-LF) with CarSim's channel names and `rows`; line 26
// is "[data]", the rows start on line 27.
const std::string kVboRow0 = "105317.850 +80 +0 +0 +0 +0 +0 +0\r\n";
const std::string kVboRow1 = "105317.900 +80 +0 +0 +0 +0 +0 +0\r\n";
std::string vbo_text(const std::vector<std::string>& rows) {
  std::string text =
      "File created on 16/12/2026 at 10:53:17\r\n\r\n[header]\r\ntime\r\nVx\r\nVy\r\nyaw rate\r\nAx\r\nAy\r\n"
      "steer left\r\nsteer right\r\n\r\n[channel "
      "units]\r\n\r\nkm/h\r\nkm/h\r\n\xB0/s\r\ng\r\ng\r\n\xB0\r\n\xB0\r\n\r\n"
      "[column names]\r\ntime Vx Vy AVz Ax Ay Steer_L1 Steer_R1\r\n\r\n[data]\r\n";
  for (const std::string& row : rows) text += row;
  return text;
}
// vbo_text(rows) without the line `section`.
std::string vbo_without(const std::string& section, const std::vector<std::string>& rows) {
  std::string text = vbo_text(rows);
  text.erase(text.find(section), section.size());
  return text;
}

// 4 s straight at 80 km/h, 0.01 s steps: no lateral excitation.
std::string straight_log() {
  std::string csv = kHeader;
  for (int k = 0; k <= 400; ++k) csv += std::to_string(k * 0.01) + ", 80, 0, 0, 0, 0, 0, 0\n";
  return csv;
}

// tests/data/bicycle_sine_0p025.csv with the Ay column (the 7th) replaced by a signal of another
// frequency: the axle forces no longer follow the slip angles.
std::string foreign_ay_log() {
  return with_lines_edited(slurp(kGoodCsv), [](int line, const std::string& row) {
    if (line < 2) return row;
    std::vector<std::string> cells;
    std::size_t b = 0;
    while (true) {
      const std::size_t c = row.find(',', b);
      cells.push_back(row.substr(b, c == std::string::npos ? std::string::npos : c - b));
      if (c == std::string::npos) break;
      b = c + 1;
    }
    cells[6] = " " + std::to_string(0.2 * std::sin(5.3 * (line - 2) * 0.025));
    std::string edited;
    for (std::size_t i = 0; i < cells.size(); ++i) edited += (i ? "," : "") + cells[i];
    return edited;
  });
}

const std::vector<BadInput>& catalogue() {
  static const std::vector<BadInput> cases = {
      // --- maneuver CSV ---
      {"CsvZeroBytes", [](const ScratchDir& d) { return run_csv(file(d, "zero.csv", "")); },
       "zero\\.csv: empty file"},
      {"CsvMissingFile", [](const ScratchDir& d) { return run_csv((d / "absent.csv").string()); },
       "absent\\.csv: cannot open file: No such file"},
      {"CsvIsADirectory",
       [](const ScratchDir& d) {
         fs::create_directories(d / "dir.csv");
         return run_csv((d / "dir.csv").string());
       },
       "dir\\.csv: cannot read file: is a directory"},
      {"CsvBinaryGarbage",
       [](const ScratchDir& d) { return run_csv(file(d, "bin.csv", binary_garbage(4096))); },
       // Issue 27: a required column the header lacks is named from the header, before any row.
       "bin\\.csv(:[0-9]+(:[0-9]+)?: |: missing required column 'Time' \\(the file has: )"},
      {"CsvDuplicateHeaderName",
       [](const ScratchDir& d) { return run_csv(file(d, "dup.csv", "Time, Vx, vx\n0, 1, 2\n")); },
       "dup\\.csv:1:11: duplicate column name 'vx'"},
      {"CsvHugeLine",
       [](const ScratchDir& d) {
         return run_csv(file(
             d, "huge.csv", kHeader + kRow0 + "0.04, " + std::string(8 << 20, '7') + ", 0, 0, 0, 0, 0, 0\n"));
       },
       "huge\\.csv:3:7: number out of range of a double .*: '7{60}\\.\\.\\. \\(8388608 bytes\\)' \\(column "
       "'Vx'\\)"},
      {"CsvNonNumericCell",
       [](const ScratchDir& d) {
         return run_csv(file(d, "nan.csv", kHeader + kRow0 + "0.04, 80, 0, abc, 0, 0, 0, 0\n"));
       },
       "nan\\.csv:3:14: not a number: 'abc' \\(column 'AVz'\\)"},
      {"CsvRaggedRow",
       [](const ScratchDir& d) { return run_csv(file(d, "rag.csv", kHeader + kRow0 + "0.04, 80\n")); },
       "rag\\.csv:3: ragged row: 2 cells, the header has 8"},
      {"CsvTruthNaN",
       [](const ScratchDir& d) {
         return run_csv(file(d, "beta.csv",
                             "Time, Vx, Beta, AVz, Ax, Ay, Steer_L1\n0, 80, 0, 0, 0, 0, 0\n"
                             "0.04, 80, nan, 0, 0, 0, 0\n0.08, 80, 0, 0, 0, 0, 0\n"));
       },
       "beta\\.csv:3:11: not a finite number: 'nan' \\(column 'Beta'\\)"},
      {"CsvInfinity",
       [](const ScratchDir& d) {
         return run_csv(file(d, "inf.csv", kHeader + kRow0 + "0.04, -inf, 0, 0, 0, 0, 0, 0\n"));
       },
       "inf\\.csv:3:7: not a finite number: '-inf'"},
      {"CsvTimeNotIncreasing",
       [](const ScratchDir& d) {
         return run_csv(file(d, "time.csv", kHeader + kRow0 + kRow1 + "0.04, 80, 0, 0, 0, 0, 0, 0\n"));
       },
       "time\\.csv:4: time not strictly increasing"},
      {"CsvMissingRequiredColumn",
       [](const ScratchDir& d) {
         return run_csv(
             file(d, "col.csv", "Time, Vx, Vy, Ax, Ay, Steer_L1\n0, 80, 0, 0, 0, 0\n0.04, 80, 0, 0, 0, 0\n"));
       },
       "col\\.csv: missing required column 'AVz'"},
      {"CsvHeaderOnly", [](const ScratchDir& d) { return run_csv(file(d, "head.csv", kHeader)); },
       "head\\.csv:1: header only, no data rows"},
      {"CsvValueOverflowsInSi",
       [](const ScratchDir& d) {
         return run_csv(file(d, "big.csv", kHeader + kRow0 + "0.04, 80, 0, 0, 0, 1e308, 0, 0\n"));
       },
       "big\\.csv:3: column 'Ay': 1e\\+308 g is out of range"},
      {"CsvTimeGap",
       [](const ScratchDir& d) {
         return run_csv(file(d, "gap.csv", kHeader + kRow0 + kRow1 + "1e300, 80, 0, 0, 0, 0, 0, 0\n"));
       },
       "gap\\.csv:4: hole in the time column: 1e\\+300 s after t = 0\\.04 s \\(line 3\\)"},
      {"CsvShorterThanOneStep",
       [](const ScratchDir& d) {
         return run_csv(file(d, "short.csv", kHeader + kRow0 + "0.01, 80, 0, 0, 0, 0, 0, 0\n"));
       },
       "short\\.csv: the maneuver lasts 0\\.01 s"},
      {"CsvUnitsRowDisagreesWithMap",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "run",
             file(d, "unit.csv", kHeader + "s, km/h, km/h, deg/s, g, g, deg, deg\n" + kRow0 + kRow1),
             "--vehicle",
             kBigSuvFile,
             "--config",
             file(d, "c.json", R"({"columns": {"vx": {"unit": "m/s"}}})")};
       },
       "unit\\.csv:2:4: column 'Vx': the units row says 'km/h' but the column map says 'm/s'"},
      // --- VBOX .vbo (recognised by content; CarSim's channel names, so the default map reads them) ---
      {"VboMissingDataSection",
       [](const ScratchDir& d) { return run_csv(file(d, "nodata.vbo", vbo_without("[data]\r\n", {}))); },
       "nodata\\.vbo:25: missing section \\[data\\] \\(end of file\\)"},
      {"VboMissingColumnNames",
       [](const ScratchDir& d) {
         return run_csv(file(d, "nonames.vbo", vbo_without("[column names]\r\n", {kVboRow0, kVboRow1})));
       },
       "nonames\\.vbo:25: missing section \\[column names\\] before \\[data\\]"},
      {"VboRaggedRow",
       [](const ScratchDir& d) {
         return run_csv(file(d, "rag.vbo", vbo_text({kVboRow0, "105317.900 +80 +0\r\n"})));
       },
       "rag\\.vbo:28: wrong number of values: 3, \\[column names\\] has 8"},
      {"VboNonNumericValue",
       [](const ScratchDir& d) {
         return run_csv(file(d, "nan.vbo", vbo_text({kVboRow0, "105317.900 +80 +0 abc +0 +0 +0 +0\r\n"})));
       },
       "nan\\.vbo:28:19: not a number: 'abc' \\(column 'AVz'\\)"},
      {"VboNumberBeyondADouble",  // the words of a CSV cell (formats/number_text.hpp), not "not a number"
       [](const ScratchDir& d) {
         return run_csv(file(d, "big.vbo", vbo_text({kVboRow0, "105317.900 +80 +0 1e400 +0 +0 +0 +0\r\n"})));
       },
       "big\\.vbo:28:19: number out of range of a double .*: '1e400' \\(column 'AVz'\\)"},
      {"VboClockNotHhmmss",
       [](const ScratchDir& d) {
         return run_csv(file(d, "clock.vbo", vbo_text({kVboRow0, "10:53:17 +80 +0 +0 +0 +0 +0 +0\r\n"})));
       },
       "clock\\.vbo:28:1: not a VBOX time \\(UTC hhmmss\\.ss\\): '10:53:17' \\(column 'time'\\)"},
      {"VboTimeNotIncreasing",
       [](const ScratchDir& d) {
         return run_csv(file(d, "time.vbo", vbo_text({kVboRow0, kVboRow1, kVboRow1})));
       },
       "time\\.vbo:29: time not strictly increasing in column 'time'"},
      {"VboMappedChannelMissing",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "run",
             file(d, "col.vbo", vbo_text({kVboRow0, kVboRow1})),
             "--vehicle",
             kBigSuvFile,
             "--config",
             file(d, "c.json", R"({"columns": {"yaw_rate": {"column": "Yaw_Rate", "unit": "deg/s"}}})")};
       },
       "col\\.vbo: missing required column 'Yaw_Rate' \\(the file has: ('[A-Za-z0-9_]+', "
       "){7}'[A-Za-z0-9_]+'\\)"},
      {"VboNoDataRows", [](const ScratchDir& d) { return run_csv(file(d, "rows.vbo", vbo_text({}))); },
       "rows\\.vbo:26: section \\[data\\] has no rows"},
      {"VboZeroBytes", [](const ScratchDir& d) { return run_csv(file(d, "empty.vbo", "")); },
       "empty\\.vbo: empty file"},
      // --- run config (--config) ---
      {"ConfigSyntaxError",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "run",    kGoodCsv,   "--vehicle",
             kBigSuvFile, "--config", file(d, "c.json", "{\n  \"seed\": 3,\n  \"sensors\": {,}\n}\n")};
       },
       "c\\.json:3:15: invalid JSON: syntax error"},
      {"ConfigZeroBytes",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"run",    kGoodCsv,   "--vehicle",
                                         kBigSuvFile, "--config", file(d, "c.json", "")};
       },
       "c\\.json:1:1: invalid JSON"},
      {"ConfigMissingFile",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"run",    kGoodCsv,   "--vehicle",
                                         kBigSuvFile, "--config", (d / "none.json").string()};
       },
       "none\\.json: cannot open file"},
      {"ConfigBinaryGarbage",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"run",    kGoodCsv,   "--vehicle",
                                         kBigSuvFile, "--config", file(d, "bin.json", binary_garbage(512))};
       },
       "bin\\.json:[0-9]+:[0-9]+: invalid JSON"},
      {"ConfigUnknownNestedKey",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "run",    kGoodCsv,   "--vehicle",
             kBigSuvFile, "--config", file(d, "c.json", R"({"estimators": {"ekf": {"q_scale": 2}}})")};
       },
       "c\\.json: key 'estimators\\.ekf\\.q_scale': unknown key"},
      {"ConfigWrongType",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"run",    kGoodCsv,   "--vehicle",
                                         kBigSuvFile, "--config", file(d, "c.json", R"({"seed": "seven"})")};
       },
       "c\\.json: key 'seed': expected an integer, got string"},
      {"ConfigOutOfRange",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "run",    kGoodCsv,   "--vehicle",
             kBigSuvFile, "--config", file(d, "c.json", R"({"sensors": {"ay_noise_mps2": -0.1}})")};
       },
       "c\\.json: key 'sensors\\.ay_noise_mps2': must be >= 0"},
      {"ConfigNumberTooLarge",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "run",    kGoodCsv,   "--vehicle",
             kBigSuvFile, "--config", file(d, "c.json", R"({"metrics": {"settling_time_s": 1e999}})")};
       },
       "c\\.json:1:33: number out of range of a double .*: '1e999'"},
      {"ConfigColumnMapBadUnit",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "run",    kGoodCsv,   "--vehicle",
             kBigSuvFile, "--config", file(d, "c.json", R"({"columns": {"yaw_rate": {"unit": "m/s"}}})")};
       },
       "c\\.json: key 'columns\\.yaw_rate\\.unit': unit 'm/s' does not fit signal 'yaw_rate'"},
      // --- vehicle file (--vehicle) ---
      {"VehicleWrongType",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"run", kGoodCsv, "--vehicle",
                                         file(d, "v.json", R"({"mass_kg": "heavy"})")};
       },
       "v\\.json: key 'mass_kg': expected a number, got string"},
      {"VehicleMissingKey",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"run", kGoodCsv, "--vehicle",
                                         file(d, "v.json", R"({"mass_kg": 1860})")};
       },
       "v\\.json: key 'yaw_inertia_kgm2': required key is missing"},
      {"VehicleNotAnObject",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"run", kGoodCsv, "--vehicle", file(d, "v.json", "[1, 2, 3]")};
       },
       "v\\.json: top level: expected an object, got array"},
      // --- command-line flags ---
      {"FlagSeedNotANumber",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kGoodCsv, "--seed", "abc"};
       },
       "--seed"},
      {"FlagSeedNegative",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kGoodCsv, "--seed", "-1"};
       },
       "--seed"},
      {"FlagFormatUnknown",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kGoodCsv, "--format", "xml"};
       },
       "--format"},
      {"FlagNoiseUnknown",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kGoodCsv, "--noise", "loud"};
       },
       "--noise"},
      {"FlagUnknown",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kGoodCsv, "--bogus"};
       },
       "--bogus"},
      {"FlagUnknownCommandSuggestsTheClosest",
       [](const ScratchDir&) {
         return std::vector<std::string>{"rn", kGoodCsv};
       },
       "unknown command 'rn'; did you mean 'run'\\?"},
      {"FlagHelpForAnUnknownCommand",
       [](const ScratchDir&) {
         return std::vector<std::string>{"help", "swep"};
       },
       "unknown command 'swep'; did you mean 'sweep'\\?"},
      {"FlagUnknownSuggestsTheClosest",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kGoodCsv, "--sed", "3"};
       },
       "unknown option '--sed' for 'run'; did you mean '--seed'\\?"},
      {"FlagMistypedRequiredFlagIsNamed",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "simulate", "--maneuver", "dlc", "--speed-kmph", "80", "-o", (d / "sim.csv").string()};
       },
       "unknown option '--speed-kmph' for 'simulate'; did you mean '--speed-kmh'\\?"},
      {"FlagValueMistypedSuggestsTheClosest",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kGoodCsv, "--format", "jsn"};
       },
       "--format: 'jsn' is not one of table, json, csv; did you mean 'json'\\?"},
      {"FlagMuMistypedSuggestsTheClosest",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "simulate", "--maneuver", "dlc", "--mu", "hgh", "-o", (d / "sim.csv").string()};
       },
       "--mu: 'hgh' is not high, low, split, or a friction value; did you mean 'high'\\?"},
      {"FlagEstimatorsRemovedId",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kGoodCsv, "--estimators", "ukf"};
       },
       "--estimators: estimator id 'ukf' was removed in 0.2.0"},
      {"RunSeveralFilesPointsToSweep",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kGoodCsv, kGoodCsv};
       },
       "'run' takes one maneuver file, .* several files are run by 'sideslip sweep'"},
      {"InspectMalformedLog",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"inspect", file(d, "ragged.csv", "Time, Vx\n0, 1\n0.1\n"), "-o",
                                         (d / "draft.json").string()};
       },
       "ragged.csv:3"},
      {"FlagJobsZero",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "sweep", kSourceDir + "/configs/paper.json", "--jobs", "0", "--out", (d / "out").string()};
       },
       "--jobs must be >= 1 \\(got 0\\)"},
      {"FlagSeedEmpty",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kGoodCsv, "--seed", ""};
       },
       "--seed must be a whole number >= 0 \\(got ''\\)"},
      {"FlagNoSubcommand", [](const ScratchDir&) { return std::vector<std::string>{}; },
       "subcommand is required"},
      {"FlagRunWithoutFile", [](const ScratchDir&) { return std::vector<std::string>{"run"}; },
       "a maneuver file is required"},
      // Missing directories of an output are created; a file where a directory must be is refused first.
      {"FlagTraceUnderAFile",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"run", kGoodCsv, "--trace",
                                         (fs::path(file(d, "f.txt", "x")) / "such" / "t.csv").string()};
       },
       "t\\.csv: cannot create the output directory: '.*/f\\.txt' is not a directory"},
      {"SimulateOutputUnderAFile",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"simulate", "--maneuver", "dlc", "--speed-kmh", "60", "-o",
                                         (fs::path(file(d, "f.txt", "x")) / "s.csv").string()};
       },
       "s\\.csv: cannot create the output directory: '.*/f\\.txt' is not a directory"},
      {"SweepOutUnderAFile",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"sweep", kSourceDir + "/configs/paper.json", "--out",
                                         (fs::path(file(d, "f.txt", "x")) / "out").string()};
       },
       "results\\.json: cannot create the output directory: '.*/f\\.txt' is not a directory"},
      {"IdentifyOutputUnderAFile",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"identify", kGoodCsv, "--vehicle", kBigSuvFile, "-o",
                                         (fs::path(file(d, "f.txt", "x")) / "v.json").string()};
       },
       "v\\.json: cannot create the output directory: '.*/f\\.txt' is not a directory"},
      {"FlagVehicleMissing",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"run", kGoodCsv, "--vehicle", (d / "v.json").string()};
       },
       "v\\.json: vehicle file not found \\(an absolute path\\)"},
      {"FlagRelativeVehicleMissingSaysWhereItLooked",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kGoodCsv, "--vehicle", "configs/vehicles/no_such_car.json"};
       },
       "configs/vehicles/no_such_car\\.json: vehicle file not found \\(looked in the current directory "
       "\\(.*\\).*, the source tree \\(.*\\) and the install prefix \\(.*share/sideslip\\); "
       "SIDESLIP_DATA_DIR=DIR adds the directory holding the shipped configs/ and data/\\)"},
      {"FlagVehicleMissingBesideItsConfig",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"run", kGoodCsv, "--config",
                                         file(d, "c.json", R"({"vehicle": "no_such_car.json"})")};
       },
       "no_such_car\\.json: vehicle file not found \\(named by the config, not beside it \\(/.*\\); looked in "
       "the current directory"},
      {"RunFromStandardInputThatIsADevice",
       [](const ScratchDir&) { return std::vector<std::string>{"run", "-", "--vehicle", kBigSuvFile}; },
       "standard input: cannot read file: is a character device, not a regular file"},
      {"FlagManeuverConfigMissingSaysWhereItLooked",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"simulate",
                                         "--maneuver",
                                         "dlc",
                                         "--maneuver-config",
                                         "configs/maneuvers/no_such_maneuver.json",
                                         "--speed-kmh",
                                         "80",
                                         "-o",
                                         (d / "sim.csv").string()};
       },
       "configs/maneuvers/no_such_maneuver\\.json: maneuver config not found \\(looked in the current "
       "directory"},
      {"FlagRunFileMissingSaysWhereItLooked",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", "data/maneuvers/no_such_file.csv"};
       },
       "data/maneuvers/no_such_file\\.csv: cannot open file: No such file or directory \\(looked in the "
       "current "
       "directory"},
      {"MergeWithoutShardsNamesTheFolder",
       [](const ScratchDir& d) {
         fs::create_directories(d / "empty");
         return std::vector<std::string>{"merge", (d / "empty").string()};
       },
       "merge: no shard files \\(shard_K_of_N\\.json, written by `sideslip sweep --shard K/N`\\) in "
       "'.*/empty'"},
      {"SimulateSpeedNotANumber",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "simulate", "--maneuver", "dlc", "--speed-kmh", "fast", "-o", (d / "sim.csv").string()};
       },
       "--speed-kmh"},
      // --- identify (docs/cli.md#sideslip-identify): nothing written, never a bad vehicle file ---
      {"IdentifyNoReference",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "identify",
             kGoodCsv,
             "--vehicle",
             kBigSuvFile,
             "-o",
             (d / "fit.json").string(),
             "--config",
             file(d, "c.json", R"({"columns": {"vy": {"column": ""}, "beta": {"column": ""}}})")};
       },
       "c\\.json: keys 'columns\\.vy\\.column', 'columns\\.beta\\.column': both disabled, identify needs a "
       "reference"},
      {"IdentifyNoLinearRange",
       [](const ScratchDir& d) {
         // Straight driving: no lateral acceleration at all, so no sample below a fraction of its peak.
         return std::vector<std::string>{"identify",  file(d, "straight.csv", straight_log()),
                                         "--vehicle", kBigSuvFile,
                                         "-o",        (d / "fit.json").string()};
       },
       // Issue 27 class 6: it was "no sample in the linear range (|ay| < 0.4 x peak 0.000 m/s2 ...)".
       "straight\\.csv: identify: ay is 0 in all [0-9]+ samples at vx >= 5 m/s: a log without cornering has no "
       "axle force to fit"},
      {"IdentifyTooFewSamples",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "identify", kGoodCsv, "--vehicle", kBigSuvFile, "-o", (d / "fit.json").string(),
             "--from",   "1",      "--to",      "2"};
       },
       // Issue 27 class 6: the window, not the linear range, holds too few samples (it was "36 samples in
       // the linear range (...), at least 100 needed").
       "bicycle_sine_0p025\\.csv: identify: the window 1\\.000 s to 2\\.000 s \\(--from/--to\\) holds 41 "
       "samples at 0\\.025 s, fewer than the 100 a fit needs \\(--min-samples\\), whatever their range: widen "
       "the window \\(the log runs from 0\\.000 s to 8\\.000 s\\)"},
      {"IdentifyRSquaredTooLow",
       [](const ScratchDir& d) {
         // The bicycle file with its lateral acceleration replaced by an unrelated signal.
         return std::vector<std::string>{"identify",
                                         file(d, "foreign.csv", foreign_ay_log()),
                                         "--vehicle",
                                         kBigSuvFile,
                                         "-o",
                                         (d / "fit.json").string(),
                                         "--linear-ay-fraction",
                                         "1"};
       },
       "foreign\\.csv: identify: the (front|rear) axle fit has R² 0\\.[0-9]+, below the threshold 0\\.5"},
      {"IdentifyWindowOutsideTheFile",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "identify", kGoodCsv, "--vehicle", kBigSuvFile, "-o", (d / "fit.json").string(),
             "--from",   "20",     "--to",      "30"};
       },
       "bicycle_sine_0p025\\.csv: --from/--to: start 20 s is outside the log \\(the log spans 0 s to 8 s\\)"},
      {"IdentifyWithoutOutput",
       [](const ScratchDir&) {
         return std::vector<std::string>{"identify", kGoodCsv};
       },
       "--output"},
      {"SimulateUnknownManeuver",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "simulate", "--maneuver", "donut", "--speed-kmh", "80", "-o", (d / "sim.csv").string()};
       },
       "--maneuver"},
      // --- simulate --replay (docs/validation.md) ---
      {"ReplayLogWithoutSteering",
       [](const ScratchDir& d) {
         return replay_args(d, file(d, "nosteer.csv", "Time, Vx, Vy, AVz, Ax, Ay\n0, 80, 0, 0, 0, 0\n"));
       },
       "nosteer\\.csv: missing required column: 'Steer_L1'/'Steer_R1' \\(road-wheel angles\\)"},
      {"ReplayLogWithoutSpeed",
       [](const ScratchDir& d) {
         return replay_args(
             d, file(d, "nospeed.csv", "Time, Vy, AVz, Ax, Ay, Steer_L1, Steer_R1\n0, 0, 0, 0, 0, 0, 0\n"));
       },
       "nospeed\\.csv: missing required column 'Vx'"},
      {"ReplayBadRow",
       [](const ScratchDir& d) {
         return replay_args(d, file(d, "bad.csv", kHeader + kRow0 + "0.04, 80, 0, abc, 0, 0, 0, 0\n"));
       },
       "bad\\.csv:3"},
      {"ReplayWindowOutsideTheLog",
       [](const ScratchDir& d) {
         std::vector<std::string> args = replay_args(d, kGoodCsv);
         args.insert(args.end(), {"--from", "20"});
         return args;
       },
       "--from/--to: start 20 s is outside the log"},
      {"ReplayWithAManeuver",
       [](const ScratchDir& d) {
         std::vector<std::string> args = replay_args(d, kGoodCsv);
         args.insert(args.end(), {"--maneuver", "dlc"});
         return args;
       },
       "--maneuver: does not apply to --replay"},
      {"ReplayFlagWithoutReplay",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"simulate", "--maneuver", "dlc", "--speed-kmh",           "80",
                                         "--from",   "1",          "-o",  (d / "sim.csv").string()};
       },
       "--from: only with --replay LOG"},
      {"ReplayVehicleWithoutSimulationSection",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"simulate",
                                         "--replay",
                                         kGoodCsv,
                                         "--vehicle",
                                         kSourceDir + "/configs/vehicles/mismatch/big_suv_cf_plus30.json",
                                         "-o",
                                         (d / "replay.csv").string()};
       },
       "big_suv_cf_plus30\\.json: key 'simulation': missing"},
      // --- a sweep case replay: {...} (docs/validation.md, "Replay cases in a sweep") ---
      {"ReplayCaseMissingFile",
       [](const ScratchDir& d) { return replay_case_args(d, "{\"file\": \"nope.csv\"}"); },
       "case 'r': key 'cases\\[0\\]\\.replay\\.file': nope\\.csv: cannot open file"},
      {"ReplayCaseWithoutFile",
       [](const ScratchDir& d) { return replay_case_args(d, "{\"mu\": 1}"); },
       "replay_sweep\\.json: key 'cases\\[0\\]\\.replay\\.file': required key is missing"},
      {"ReplayCaseUnknownKey",
       [](const ScratchDir& d) {
         return replay_case_args(d, "{\"file\": \"" + kSlalomLog + "\", \"muu\": 1}");
       },
       "replay_sweep\\.json: key 'cases\\[0\\]\\.replay\\.muu': unknown key"},
      {"ReplayCaseFrictionOutOfRange",
       [](const ScratchDir& d) {
         return replay_case_args(d, "{\"file\": \"" + kSlalomLog + "\", \"mu\": 3}");
       },
       "replay_sweep\\.json: key 'cases\\[0\\]\\.replay\\.mu': must be in \\(0, 2\\] \\(got 3\\)"},
      {"ReplayCaseSpins",
       [](const ScratchDir& d) {
         // The high-µ slalom's steering on ice (as tests/truth/replay_test.cpp).
         return replay_case_args(d, "{\"file\": \"" + kSlalomLog + "\", \"mu\": 0.2}");
       },
       "case 'r': key 'cases\\[0\\]\\.replay\\.file': .*slalom_high_mu\\.csv: the replay spun out at "
       "[0-9]+\\.[0-9]{3} s on configs/vehicles/big_suv\\.json, mu 0\\.2 \\(not scored"},
      {"ReplayCaseGridKeyOfASimulation",
       [](const ScratchDir& d) {
         return replay_case_args(d, "{\"file\": \"" + kSlalomLog + "\"}",
                                 ", \"grid\": [{\"key\": \"speed_kmh\", \"values\": [60]}]");
       },
       "key 'grid\\[0\\]\\.key': 'speed_kmh' does not apply to case 'r', a replay"},
      {"ReplayOutputOntoTheLog",
       [](const ScratchDir& d) {
         const std::string log = file(d, "log.csv", slurp(kGoodCsv));
         return std::vector<std::string>{"simulate", "--replay", log, "--vehicle", kBigSuvFile, "-o", log};
       },
       "log\\.csv: is the input file"},
  };
  return cases;
}

class BadInputCatalogue : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputCatalogue, ExitsTwoWithOneLocatedMessageAndNoOutput) { expect_one_located_error(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Hardening, BadInputCatalogue, ::testing::ValuesIn(catalogue()),
                         [](const auto& info) { return info.param.name; });

TEST(BadInputCatalogue, HasAtLeastTwentyEntries) { EXPECT_GE(catalogue().size(), 20u); }

TEST(BadInputCatalogue, UnreadableFileNamesTheReason) {
  if (::geteuid() == 0)
    GTEST_SKIP() << "root reads a mode-000 file; the directory case covers unreadable input";
  const ScratchDir dir("unreadable");
  const fs::path csv = dir / "locked.csv";
  write_file(csv, slurp(kGoodCsv));
  fs::permissions(csv, fs::perms::none);
  const Outcome o = run_sideslip(run_csv(csv.string()), dir.path());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("locked.csv: cannot open file: Permission denied"), std::string::npos) << o.err;
  EXPECT_TRUE(o.out.empty());
}

// CRLF line ends and a UTF-8 byte-order mark (Windows editors and exports) are accepted: the table is
// byte-identical to the one of the plain file.
TEST(WindowsFiles, CrlfAndBomGiveTheSameTable) {
  const ScratchDir dir("windows");
  const std::string lf = slurp(kGoodCsv);
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::string bom = "\xEF\xBB\xBF";
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"crlf.csv", crlf}, {"bom.csv", bom + lf}, {"bom_crlf.csv", bom + crlf}};
  const Outcome plain = run_sideslip(run_csv(kGoodCsv), dir.path());
  ASSERT_EQ(plain.code, 0) << plain.err;
  ASSERT_FALSE(plain.out.empty());
  for (const auto& [name, content] : variants) {
    const Outcome o = run_sideslip(run_csv(file(dir, name, content)), dir.path());
    EXPECT_EQ(o.code, 0) << name << ": " << o.err;
    EXPECT_EQ(o.out, plain.out) << name;
  }
}

TEST(WindowsFiles, CrlfAndBomConfigAndVehicleAreAccepted) {
  const ScratchDir dir("windows_json");
  const std::string bom = "\xEF\xBB\xBF";
  std::string vehicle;
  for (char c : slurp(kBigSuvFile)) vehicle += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::string v = file(dir, "v.json", bom + vehicle);
  const std::string c = file(dir, "c.json", bom + "{\r\n  \"seed\": 3\r\n}\r\n");
  const Outcome plain = run_sideslip({"run", kGoodCsv, "--vehicle", kBigSuvFile, "--seed", "3"}, dir.path());
  const Outcome windows = run_sideslip({"run", kGoodCsv, "--vehicle", v, "--config", c}, dir.path());
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(windows.code, 0) << windows.err;
  EXPECT_EQ(windows.out, plain.out);
}

}  // namespace
}  // namespace sideslip::testing
