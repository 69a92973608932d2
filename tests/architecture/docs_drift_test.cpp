// The docs against the code they describe (issue 24): each list a reader finds in the README or docs is
// compared with the one the program uses, so that a column, command, maneuver or fuzz target added in
// one place and not the other fails here, naming both lists.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "architecture/repository_files.hpp"
#include "sideslip/eval/result_json.hpp"
#include "sideslip/reports/run_report.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::architecture {
namespace {

using Names = std::set<std::string>;

const fs::path kRoot = fs::path(SIDESLIP_SOURCE_DIR);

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

std::string sideslip_stdout(const std::string& args) {
  testing::ScratchDir scratch("docs_drift");
  const testing::Outcome o = testing::run_sideslip_shell(args, scratch.path());
  EXPECT_EQ(o.code, 0) << args << ": " << o.err;
  return o.out;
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

// --- the subcommands: the CLI's registration, the README, the completion script ---

// The subcommands `sideslip --help` lists (CLI11 prints what main() registered).
Names registered_commands() {
  const std::string help = sideslip_stdout("--help");
  Names commands;
  bool listing = false;
  for (const std::string& line : split_lines(help)) {
    if (line == "Subcommands:") {
      listing = true;
    } else if (listing && line.starts_with("  ") && line.find_first_not_of(' ') == 2) {
      commands.insert(line.substr(2, line.find(' ', 2) - 2));
    } else if (listing && line.empty()) {
      break;
    }
  }
  return commands;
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
