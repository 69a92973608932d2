// The docs against the code they describe (issues 24, 25): each list a reader finds in the README or docs
// is compared with the one the program uses, so that a column, signal, command, maneuver or fuzz target
// added in one place and not the other fails here, naming both lists; the README's headline tables are
// held to the goldens the suite regenerates.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "architecture/cli_help.hpp"
#include "architecture/repository_files.hpp"
#include "sideslip/eval/result_json.hpp"
#include "sideslip/formats/column_map.hpp"
#include "sideslip/reports/run_report.hpp"

namespace sideslip::architecture {
namespace {

using Names = std::set<std::string>;


std::string readme() { return read_text(kRoot / "README.md"); }
// The file formats page: the results of `run`, their columns and the trace.
std::string formats_page() { return read_text(kRoot / "docs/formats.md"); }

// The text between `open` (which must occur in `text`, at or after `from`) and the next `close`.
std::string between(const std::string& text, const std::string& open, const std::string& close,
                    std::size_t from = 0) {
  const std::size_t start = text.find(open, from);
  if (start == std::string::npos) {
    ADD_FAILURE() << "not found: " << open;
    return "";
  }
  const std::size_t begin = start + open.size();
  return text.substr(begin, text.find(close, begin) - begin);
}

std::string without_newlines(std::string s) {
  std::erase(s, '\n');
  return s;
}

// Every match of the first group of `pattern` in `text`.
Names matches(const std::string& text, const std::string& pattern) {
  Names found;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    found.insert((*it)[1].str());
  return found;
}

Names split_words(const std::string& text, char separator = ' ') {
  Names words;
  std::istringstream in(text);
  for (std::string w; std::getline(in, w, separator);)
    if (!w.empty()) words.insert(w);
  return words;
}

// --- results: the CSV header, the JSON record, the column table of docs/formats.md ---

// The writer's header: the first line of a results CSV.
std::string written_csv_header() {
  const std::vector<Metrics> one(1);
  const std::string csv = format_results_csv(one);
  return csv.substr(0, csv.find('\n'));
}

TEST(DocsDrift, TheFormatsPageShowsTheResultsCsvHeaderTheWriterWrites) {
  EXPECT_EQ(without_newlines(between(formats_page(), "`--format csv` prints the header `", "`")),
            written_csv_header());
}

TEST(DocsDrift, TheFormatsPageShowsTheKeysOfAJsonResult) {
  // `"results": [{"estimator": "aoki", "max_abs_deg": …, …}, …]`: the keys of one result record.
  const std::string record = between(formats_page(), "\"results\": [{", "}");
  Names written;
  const nlohmann::json record_written = metrics_to_json(Metrics{});
  for (const auto& [key, unused] : record_written.items()) written.insert(key);
  EXPECT_EQ(matches(record, "\"(\\w+)\":"), written) << record;
}

TEST(DocsDrift, TheFormatsPageExplainsEveryResultColumn) {
  const std::string table = between(formats_page(), "Columns of the results, in every format:", "\n\n`");
  Names explained;
  for (const std::string& line : split_lines(table))
    if (line.starts_with("| `")) explained.merge(matches(line.substr(0, line.find(" | ", 2)), "`(\\w+)`"));
  Names columns = split_words(written_csv_header(), ',');
  columns.erase("estimator");
  EXPECT_EQ(explained, columns);
}

// --- the maneuver CSV's signals: the default column map against the table of docs/formats.md ---

TEST(DocsDrift, TheFormatsPageListsEverySignalWithCarSimsColumnAndUnit) {
  const std::string table = between(formats_page(), "| signal (config key) | CarSim column | unit |", "\n\n");
  std::map<std::string, std::pair<std::string, std::string>> listed;  // key → (column, unit)
  static const std::regex code_span("`(\\w+)`");
  for (const std::string& line : split_lines(table)) {
    if (!line.starts_with("| `")) continue;
    std::vector<std::string> cells;
    std::istringstream in(line.substr(1));
    for (std::string cell; std::getline(in, cell, '|');) cells.push_back(cell);
    ASSERT_GE(cells.size(), 3u) << line;
    std::vector<std::string> keys, columns;
    for (auto [cell, out] : {std::pair{&cells[0], &keys}, std::pair{&cells[1], &columns}})
      for (auto m = std::sregex_iterator(cell->begin(), cell->end(), code_span); m != std::sregex_iterator();
           ++m)
        out->push_back((*m)[1].str());
    ASSERT_EQ(keys.size(), columns.size()) << line;
    std::istringstream unit_cell(cells[2]);
    std::string unit;
    unit_cell >> unit;
    for (std::size_t i = 0; i < keys.size(); ++i) listed[keys[i]] = {columns[i], unit};
  }
  std::map<std::string, std::pair<std::string, std::string>> defaults;
  const ColumnMap carsim = carsim_column_map();
  for (std::size_t i = 0; i < kSignalCount; ++i) {
    const auto s = static_cast<Signal>(i);
    defaults[std::string(signal_key(s))] = {carsim[s].column, std::string(default_unit(s))};
  }
  EXPECT_EQ(listed, defaults);
}

// --- the README's headline results: the figures of the committed goldens the test suite regenerates ---

// The cells of the first table row at or after `from` that starts with `row` ("| DLC |"), without the
// spaces and bold marks the README sets them with.
std::vector<std::string> row_cells(const std::string& text, const std::string& row, std::size_t from = 0) {
  const std::size_t at = text.find("\n" + row, from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no table row " << row;
    return {};
  }
  const std::string line = text.substr(at + 1, text.find('\n', at + 1) - at - 1);
  std::vector<std::string> cells;
  std::istringstream in(line.substr(1));
  for (std::string cell; std::getline(in, cell, '|');) {
    std::erase(cell, ' ');
    std::erase(cell, '*');
    cells.push_back(cell);
  }
  return cells;
}

TEST(DocsDrift, TheReadmesPaperTableIsTheGoldenPaperTables) {
  const std::string golden = read_text(kRoot / "tests/golden/paper_tables.md");
  const std::string readme_text = readme();
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"| high µ DLC 80 |", "| DLC |"},  {"| high µ slalom 90 |", "| slalom |"},
      {"| low µ DLC 60 |", "| DLC |"},   {"| low µ slalom 50 |", "| slalom |"},
      {"| split µ DLC 65 |", "| DLC |"}, {"| split µ slalom 55 |", "| slalom |"}};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::size_t table = golden.find("### Table " + std::to_string(i / 2 + 1));
    ASSERT_NE(table, std::string::npos);
    const std::vector<std::string> shown = row_cells(readme_text, rows[i].first);
    const std::vector<std::string> ours = row_cells(golden, rows[i].second, table);
    const std::vector<std::string> paper = row_cells(golden, "| paper " + rows[i].second.substr(2), table);
    ASSERT_EQ(shown.size(), 7u) << rows[i].first;
    ASSERT_GE(ours.size(), 7u);
    ASSERT_GE(paper.size(), 7u);
    // README: label, then ours and the paper's mean per estimator; goldens: label, then max, mean.
    for (std::size_t e = 0; e < 3; ++e) {
      EXPECT_EQ(shown[1 + 2 * e], ours[2 + 2 * e]) << rows[i].first;
      EXPECT_EQ(shown[2 + 2 * e], paper[2 + 2 * e]) << rows[i].first;
    }
  }
}

TEST(DocsDrift, TheReadmesMeasuredTableIsTheGoldenRealTables) {
  const std::string golden = read_text(kRoot / "tests/golden/real_tables.md");
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"| the source's stiffnesses |", "### Evaluation part (t >= 278.5 s), signals as measured\n"},
      {"| stiffnesses identified on the calibration part |",
       "### Evaluation part (t >= 278.5 s), signals as measured, stiffnesses identified on the calibration "
       "part\n"}};
  for (const auto& [readme_row, section] : rows) {
    const std::size_t at = golden.find(section);
    ASSERT_NE(at, std::string::npos) << section;
    const std::vector<std::string> shown = row_cells(readme(), readme_row);
    const std::vector<std::string> golden_row = row_cells(golden, "| laps", at);
    ASSERT_EQ(shown.size(), 5u) << readme_row;
    ASSERT_GE(golden_row.size(), 9u);
    // README: "mean / max" per estimator (aoki, fw, ekf, fusion); goldens: max, mean per estimator.
    for (std::size_t e = 0; e < 4; ++e)
      EXPECT_EQ(shown[1 + e], golden_row[2 + 2 * e] + "/" + golden_row[1 + 2 * e]) << readme_row;
  }
}

// --- the subcommands: the CLI's registration, the README, the completion script ---

Names registered_commands() {
  const std::vector<std::string> listed = registered_subcommands();
  return Names(listed.begin(), listed.end());
}

TEST(DocsDrift, TheReadmeCommandsLineNamesEverySubcommand) {
  const Names registered = registered_commands();
  ASSERT_FALSE(registered.empty());
  const std::string line = between(readme(), "\nCommands: ", "\n\n");
  EXPECT_EQ(matches(line, "`sideslip (\\w+)`"), registered) << line;
}

TEST(DocsDrift, TheCompletionScriptOffersEverySubcommand) {
  const std::string script = read_text(kRoot / "scripts/sideslip-completion.bash");
  Names offered = split_words(between(script, "local commands=\"", "\""));
  EXPECT_TRUE(offered.erase("help")) << "the completion's command list lacks `help`";
  EXPECT_EQ(offered, registered_commands());
}

// --- the maneuvers: configs/maneuvers/*.json, the CLI, the completion, docs/simulator.md ---

Names shipped_maneuvers() {
  Names names;
  for (const fs::path& file : files_under(kRoot / "configs/maneuvers"))
    if (file.extension() == ".json") names.insert(file.stem().string());
  return names;
}

TEST(DocsDrift, EveryListOfManeuversIsTheShippedConfigs) {
  const Names shipped = shipped_maneuvers();
  ASSERT_FALSE(shipped.empty());
  // simulate --help: "--maneuver TEXT:{dlc,slalom,…}".
  EXPECT_EQ(split_words(between(sideslip_stdout("simulate --help"), "--maneuver TEXT:{", "}"), ','), shipped)
      << "src/cli/simulate_command.cpp";
  const std::string script = read_text(kRoot / "scripts/sideslip-completion.bash");
  const std::string values = between(script, "    --maneuver)\n", ";;");
  Names completed;
  for (const std::string& quoted : {between(values, "values=\"", "\""), between(values, "values+=\"", "\"")})
    completed.merge(split_words(quoted));
  EXPECT_EQ(completed, shipped) << "scripts/sideslip-completion.bash";
  const std::string doc = between(read_text(kRoot / "docs/simulator.md"), "NAME is one of ", "(`configs");
  EXPECT_EQ(matches(doc, "`(\\w+)`"), shipped) << "docs/simulator.md: " << doc;
  const std::string listed =
      between(read_text(kRoot / "configs/maneuvers/README.md"), "## The shipped maneuvers\n\n", "\n\n");
  EXPECT_EQ(matches(listed, "\n\\| (\\w+)\\.json \\|"), shipped) << "configs/maneuvers/README.md";
}

// --- the fuzz targets: tests/fuzz/CMakeLists.txt, their sources and corpora, the docs, scripts/fuzz ---

Names built_fuzz_targets() {
  const std::string cmake = read_text(kRoot / "tests/fuzz/CMakeLists.txt");
  return split_words(between(cmake, "foreach(target ", ")"));
}

TEST(DocsDrift, EveryFuzzTargetIsDocumentedSeededAndRun) {
  const Names built = built_fuzz_targets();
  ASSERT_FALSE(built.empty());
  Names sources, corpora;
  for (const fs::path& file : files_under(kRoot / "tests/fuzz")) {
    if (file.parent_path() == kRoot / "tests/fuzz" && file.extension() == ".cpp")
      sources.insert(file.stem().string());
    if (file.parent_path().parent_path() == kRoot / "tests/fuzz/corpus")
      corpora.insert(file.parent_path().filename().string());
  }
  EXPECT_EQ(sources, built) << "tests/fuzz/*.cpp";
  EXPECT_EQ(corpora, built) << "tests/fuzz/corpus/<target>/";
  EXPECT_EQ(matches(read_text(kRoot / "docs/hardening.md"), "`(\\w+_fuzz)`"), built) << "docs/hardening.md";
  EXPECT_EQ(split_words(between(read_text(kRoot / "scripts/fuzz"), "|| targets=(", ")")), built)
      << "scripts/fuzz's default targets";
}

}  // namespace
}  // namespace sideslip::architecture
