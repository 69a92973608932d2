// Issue 27 class 6: messages that named the wrong culprit or no culprit. Each entry is one bad input run
// through the real executable: exit 2, one located message (bad_input_check.hpp) that now says what is
// wrong and where.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bad_input_check.hpp"
#include "support/address_sanitizer.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {

const std::string kVboExample = kSourceDir + "/data/examples/vbox_dlc_high_mu.vbo";
const std::string kVboConfig = kSourceDir + "/configs/examples/vbo.json";

// `text` (ASCII or Latin-1 bytes, each one code point) in UTF-16 or UTF-32 of either byte order, with or
// without the byte-order mark U+FEFF: what PowerShell's `>` or Excel's "Unicode text" writes.
std::string wide_text(const std::string& text, int unit_bytes, bool little_endian, bool mark) {
  std::string out;
  const auto put = [&](unsigned code) {
    for (int k = 0; k < unit_bytes; ++k) {
      const int shift = 8 * (little_endian ? k : unit_bytes - 1 - k);
      out += static_cast<char>((code >> shift) & 0xffu);
    }
  };
  if (mark) put(0xFEFF);
  for (const char c : text) put(static_cast<unsigned char>(c));
  return out;
}

// `text` without its line `number` (1-based).
std::string text_without_line(const std::string& text, std::size_t number) {
  std::size_t begin = 0;
  for (std::size_t line = 1; line < number; ++line) begin = text.find('\n', begin) + 1;
  return text.substr(0, begin) + text.substr(text.find('\n', begin) + 1);
}

// The README's first log with its units row's last entry (AVy_R2's 'rpm', a wheel speed the default map
// reads) replaced by `unit`, or with an extra unmapped column 'Count' whose unit is `unit`.
std::string sine_log_with_unit(const std::string& unit, bool extra_column) {
  return with_lines_edited(slurp(kGoodCsv), [&](int line, const std::string& row) {
    if (line == 1) return extra_column ? row + ", " + unit : row.substr(0, row.rfind(", ") + 2) + unit;
    if (!extra_column) return row;
    return row + (line == 0 ? ", Count" : ", 7");
  });
}

const std::vector<BadInput>& messages_catalogue() {
  static const std::vector<BadInput> cases = {
      // "must be <= 18446744073709551615 (got 1000.0)" for a count well inside the bound.
      {"SweepSeedsWrittenWithAnExponent",
       [](const ScratchDir& d) {
         const std::string c = file(
             d, "s.json", "{\"seeds\": 1e3, \"cases\": [{\"name\": \"a\", \"file\": \"" + kDlc + "\"}]}");
         return std::vector<std::string>{"sweep", c, "--out", (d / "out").string()};
       },
       "s\\.json: key 'seeds': expected an integer, got 1000\\.0 \\(written with a fraction or exponent: "
       "write 1000\\)"},
      {"RunSeedWrittenWithAnExponent",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", "{\"seed\": 2.5e1}");
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--config", c};
       },
       "c\\.json: key 'seed': expected an integer, got 25\\.0 \\(written with a fraction or exponent: write "
       "25\\)"},
      {"SeedBeyond64BitsStillNamesTheBound",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", "{\"seed\": 1e20}");
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--config", c};
       },
       "c\\.json: key 'seed': must be <= 18446744073709551615"},
      // "cannot create the output directory: File exists" for a symlink whose target is missing.
      {"DanglingOutSymlink",
       [](const ScratchDir& d) {
         const std::string c =
             file(d, "s.json", "{\"seeds\": 1, \"cases\": [{\"name\": \"a\", \"file\": \"" + kDlc + "\"}]}");
         fs::create_symlink(d / "missing" / "dir", d / "out");
         return std::vector<std::string>{"sweep", c, "--out", (d / "out").string()};
       },
       "out: is a symlink to '.*missing/dir', which does not exist"},
      // The config's window.end_s outside the log was blamed on --from/--to.
      {"ConfigWindowEndWithAFromFlag",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", "{\"window\": {\"end_s\": 1000}}");
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--config", c, "--from", "1"};
       },
       "--from and key 'window\\.end_s': end 1000 s is outside the log"},
      {"ConfigWindowStartWithAToFlag",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", "{\"window\": {\"start_s\": -5}}");
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--config", c, "--to", "5"};
       },
       "key 'window\\.start_s' and --to: start -5 s is outside the log"},
      // A UTF-16 or UTF-32 file (Windows' "Unicode") was a ragged row, a missing column or an invalid
      // JSON literal of its NUL bytes: the encoding is named, from the byte-order mark or the NULs.
      {"Utf16LittleEndianCsvWithMark",
       [](const ScratchDir& d) { return run_csv(file(d, "w.csv", wide_text(slurp(kDlc), 2, true, true))); },
       "w\\.csv: the file is UTF-16 \\(little-endian\\); save it as UTF-8"},
      {"Utf16BigEndianCsvWithoutMark",
       [](const ScratchDir& d) { return run_csv(file(d, "w.csv", wide_text(slurp(kDlc), 2, false, false))); },
       "w\\.csv: the file is UTF-16 \\(big-endian\\); save it as UTF-8"},
      {"Utf16LittleEndianCsvWithoutMark",
       [](const ScratchDir& d) { return run_csv(file(d, "w.csv", wide_text(slurp(kDlc), 2, true, false))); },
       "w\\.csv: the file is UTF-16 \\(little-endian\\)"},
      {"Utf32LittleEndianCsvWithMark",
       [](const ScratchDir& d) { return run_csv(file(d, "w.csv", wide_text(slurp(kDlc), 4, true, true))); },
       "w\\.csv: the file is UTF-32 \\(little-endian\\)"},
      {"Utf32BigEndianCsvWithoutMark",
       [](const ScratchDir& d) { return run_csv(file(d, "w.csv", wide_text(slurp(kDlc), 4, false, false))); },
       "w\\.csv: the file is UTF-32 \\(big-endian\\)"},
      {"Utf16VboLog",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "run", file(d, "w.vbo", wide_text(slurp(kVboExample), 2, true, true)), "--config", kVboConfig};
       },
       "w\\.vbo: the file is UTF-16 \\(little-endian\\)"},
      {"Utf16RunConfig",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", wide_text("{\"seed\": 3}\n", 2, true, true));
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--config", c};
       },
       "c\\.json: the file is UTF-16 \\(little-endian\\)"},
      {"Utf16Vehicle",
       [](const ScratchDir& d) {
         const std::string v = file(d, "v.json", wide_text(slurp(kBigSuvFile), 2, false, true));
         return std::vector<std::string>{"run", kDlc, "--vehicle", v};
       },
       "v\\.json: the file is UTF-16 \\(big-endian\\)"},
      {"Utf16SweepConfig",
       [](const ScratchDir& d) {
         const std::string c =
             file(d, "s.json",
                  wide_text("{\"seeds\": 1, \"cases\": [{\"name\": \"a\", \"file\": \"" + kDlc + "\"}]}", 2,
                            true, true));
         return std::vector<std::string>{"sweep", c, "--out", (d / "out").string()};
       },
       "s\\.json: the file is UTF-16 \\(little-endian\\)"},
      // A units row holding `1` (a dimensionless channel) was read as data ("not a number: 's'"); on a
      // mapped column it is an unknown unit at its own position.
      {"UnitsRowWithOneOnAMappedColumn",
       [](const ScratchDir& d) { return run_csv(file(d, "u.csv", sine_log_with_unit("1", false))); },
       "u\\.csv:2:[0-9]+: units row: unknown unit '1' for column 'AVy_R2'"},
      // A preamble line above the header made the header be called "units row has 14 cells".
      {"PreambleLineAboveTheHeader",
       [](const ScratchDir& d) { return run_csv(file(d, "p.csv", "Logger export v2\n" + slurp(kGoodCsv))); },
       "p\\.csv:1: line 2 has 14 cells but line 1, read as the header, has 1 \\('Logger export v2'\\): is "
       "line 1 a preamble above the header\\? start it with '#'"},
      {"PreambleLineAboveAHeaderWithoutUnits",
       [](const ScratchDir& d) {
         return run_csv(file(d, "p.csv", "Exported by logger, version 2\n" + slurp(kDlc)));
       },
       "p\\.csv:1: line 2 has [0-9]+ cells but line 1, read as the header, has 2 .*preamble"},
      // A VBO [channel units] section with a line missing was reported at line 0:0 as a "units row".
      {"VboChannelUnitsMisaligned",
       [](const ScratchDir& d) {
         return std::vector<std::string>{"run", file(d, "m.vbo", text_without_line(slurp(kVboExample), 29)),
                                         "--config", kVboConfig};
       },
       "m\\.vbo:32:1: section \\[channel units\\]: unit of the wrong kind 'g' for column 'Yaw_Rate'"},
      // One line short and no blank line after it (the [channel units] of lines 22-39 without 29 and 40):
      // the units were skipped in silence (m/s² read as g). A warning; with strict the error.
      {"VboChannelUnitsOneLineShortStrict",
       [](const ScratchDir& d) {
         std::string config = slurp(kVboConfig);
         config.insert(config.find('{') + 1, "\"input\": {\"consistency\": \"strict\"},");
         return std::vector<std::string>{
             "run", file(d, "s.vbo", text_without_line(text_without_line(slurp(kVboExample), 40), 29)),
             "--config", file(d, "c.json", config)};
       },
       "s\\.vbo: inconsistent input \\(input\\.consistency: strict\\): line 22: section \\[channel units\\] "
       "has 16 lines for the 17 channels"},
      // A typo in a sweep's vehicle patch was blamed on the untouched vehicle file.
      {"SweepVehiclePatchTypo",
       [](const ScratchDir& d) {
         const std::string c = file(
             d, "s.json",
             "{\"seeds\": 1, \"cases\": [{\"name\": \"a\", \"simulate\": {\"maneuver\": \"dlc\", "
             "\"speed_kmh\": 80, \"vehicle_simulation_patch\": {\"tire\": {\"shape_lateal\": 1.15}}}}]}");
         return std::vector<std::string>{"sweep", c, "--out", (d / "out").string()};
       },
       "s\\.json: key 'cases\\[0\\]\\.simulate\\.vehicle_simulation_patch' applied to .*big_suv\\.json: key "
       "'simulation\\.tire\\.shape_lateal': unknown key"},
      {"SweepGridPatchOutOfRange",
       [](const ScratchDir& d) {
         const std::string c = file(d, "s.json",
                                    "{\"seeds\": 1, \"grid\": [{\"key\": \"simulation.tire.shape_lateral\", "
                                    "\"values\": [1.1, 3]}], \"cases\": [{\"name\": \"a\", \"simulate\": "
                                    "{\"maneuver\": \"dlc\", \"speed_kmh\": 80}}]}");
         return std::vector<std::string>{"sweep", c, "--out", (d / "out").string()};
       },
       "s\\.json: grid point simulation\\.tire\\.shape_lateral=3 applied to .*big_suv\\.json: key "
       "'simulation\\.tire\\.shape_lateral': must be in"},
      // identify: a window with fewer samples than --min-samples was "N samples in the linear range";
      // a fit's error inside a window names the window.
      {"IdentifyConfigWindowShorterThanMinSamples",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", "{\"window\": {\"start_s\": 2, \"end_s\": 3}}");
         return std::vector<std::string>{"identify", kGoodCsv, "--config",
                                         c,          "-o",     (d / "fit.json").string()};
       },
       "bicycle_sine_0p025\\.csv: identify: the window 2\\.000 s to 3\\.000 s \\(key 'window'\\) holds 41 "
       "samples "
       "at 0\\.025 s, fewer than the 100 a fit needs \\(--min-samples\\)"},
      {"IdentifyFitErrorInAWindowNamesIt",
       [](const ScratchDir& d) {
         return std::vector<std::string>{
             "identify",        kGoodCsv,     "--from", "1",
             "--min-r-squared", "0.99999999", "-o",     (d / "fit.json").string()};
       },
       "identify: the front axle fit has R² .* \\(--min-r-squared\\).* \\(in the window 1\\.000 s to 8\\.000 "
       "s "
       "\\(--from/--to\\)\\)"},
      // An external estimator's error in a sweep named neither the case nor the seed. (The child reads on
      // after its answer, so the tool's next write cannot meet a closed pipe first.)
      {"SweepExternalEstimatorErrorNamesTheRun",
       [](const ScratchDir& d) {
         const std::string script = file(d, "garbage.sh", "read line\necho garbage\ncat >/dev/null\n");
         const std::string c = file(
             d, "s.json",
             "{\"seeds\": 1, \"proposed\": \"fw\", \"run\": {\"estimators\": {\"ids\": [\"fw\", \"bad\"], "
             "\"external\": {\"bad\": {\"command\": [\"sh\", \"" +
                 script +
                 "\"], \"timeout_s\": 10}}}}, "
                 "\"cases\": [{\"name\": \"dlc\", \"file\": \"" +
                 kDlc + "\"}]}");
         return std::vector<std::string>{"sweep", c, "--out", (d / "out").string()};
       },
       "case 'dlc', seed index 0: external estimator 'bad': step 0 \\(t = 0 s\\): .*received 'garbage'"},
      // --jobs over the process limit was "internal error: Resource temporarily unavailable".
      {"SweepJobsAboveTheBound",
       [](const ScratchDir& d) {
         const std::string c =
             file(d, "s.json", "{\"seeds\": 1, \"cases\": [{\"name\": \"a\", \"file\": \"" + kDlc + "\"}]}");
         return std::vector<std::string>{"sweep", c, "--jobs", "1000", "--out", (d / "out").string()};
       },
       "--jobs must be <= 256 \\(got 1000\\): threads beyond the cores add no speed"},
      {"FlagsAloneStillNameTheFlags",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--to", "1000"};
       },
       "--from/--to: end 1000 s is outside the log"},
  };
  return cases;
}

class MessageCatalogue : public ::testing::TestWithParam<BadInput> {};
TEST_P(MessageCatalogue, NamesTheCulprit) { expect_one_located_error(GetParam()); }
INSTANTIATE_TEST_SUITE_P(Issue27, MessageCatalogue, ::testing::ValuesIn(messages_catalogue()),
                         [](const auto& info) { return info.param.name; });

// The accepted neighbours: `1` in the units row of a column the map does not use reads as a unit (the
// plain file's table), and a VBO [channel units] one line short is read with a warning naming its lines.
TEST(MessageCatalogueAccepted, UnitsRowWithOneOnAnUnmappedColumnGivesThePlainTable) {
  const ScratchDir dir("units_one");
  const Outcome plain = run_sideslip(run_csv(kGoodCsv), dir.path());
  const Outcome one = run_sideslip(run_csv(file(dir, "u.csv", sine_log_with_unit("1", true))), dir.path());
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(one.code, 0) << one.err;
  EXPECT_FALSE(plain.out.empty());
  EXPECT_EQ(one.out, plain.out);
}

// Worker threads the system cannot start (here: an address-space limit that holds 8 MiB stacks for
// fewer than --jobs threads) leave the work to those that started: the sweep's files are those of
// --jobs 1 byte for byte (it was "internal error: Resource temporarily unavailable", nothing written).
TEST(MessageCatalogueAccepted, ThreadsTheSystemCannotStartLeaveTheWorkToTheOthers) {
  if (kUnderAsan) GTEST_SKIP() << "AddressSanitizer's shadow memory does not fit under ulimit -v";
  const ScratchDir dir("jobs_limit");
  const std::string c = file(dir, "s.json",
                             "{\"seeds\": 3, \"cases\": [{\"name\": \"a\", \"file\": \"" + kDlc +
                                 "\"}, {\"name\": "
                                 "\"b\", \"file\": \"" +
                                 kGoodCsv + "\"}]}");
  const Outcome one = run_sideslip({"sweep", c, "--jobs", "1", "--out", (dir / "one").string()}, dir.path());
  ASSERT_EQ(one.code, 0) << one.err;
  // 300 MB of address space: the process and a few stacks, never 200 of them (1.6 GB).
  const std::string command = "ulimit -v 300000 && '" + kExe + "' sweep '" + c + "' --jobs 200 --out '" +
                              (dir / "limited").string() + "' 2>'" + (dir / "limited.err").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << slurp(dir / "limited.err");
  for (const std::string name : {"results.json", "results.csv", "tables.md", "manifest.json"})
    EXPECT_EQ(slurp(dir / "limited" / name), slurp(dir / "one" / name)) << name;
}

TEST(MessageCatalogueAccepted, VboChannelUnitsOneLineShortWarns) {
  const ScratchDir dir("vbo_short");
  const std::string vbo =
      file(dir, "s.vbo", text_without_line(text_without_line(slurp(kVboExample), 40), 29));
  const Outcome o = run_sideslip({"run", vbo, "--config", kVboConfig}, dir.path());
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_FALSE(o.out.empty());
  EXPECT_TRUE(contains_regex(o.err,
                             "sideslip: warning: .*s\\.vbo: line 22: section \\[channel units\\] has 16 "
                             "lines for the 17 channels of \\[header\\] \\(line 3\\)"))
      << o.err;
  // The complete section warns of nothing.
  const Outcome complete = run_sideslip({"run", kVboExample, "--config", kVboConfig}, dir.path());
  EXPECT_EQ(complete.code, 0) << complete.err;
  EXPECT_EQ(complete.err.find("warning"), std::string::npos) << complete.err;
}

}  // namespace
}  // namespace sideslip::testing
