// Every `$ ` example of the README and docs/ prints what the page shows (issue 25): each command is run
// through the shell in a scratch copy of the repository root (the data folders linked, `./build/sideslip`
// the built executable), the commands of one page in order, and its stderr then stdout are compared with
// the lines shown below it. Numbers are compared to the precision the page prints them at; `…` on a page
// stands for one word that varies between runs (a wall time).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "architecture/repository_files.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::architecture {
namespace {


struct Example {
  int line = 0;         // of the `$ ` line, 1-based
  std::string command;  // without the `$ `
  std::vector<std::string> shown;
};

// The examples of a Markdown page: in indented (4 spaces) or fenced code blocks, a line `$ COMMAND`
// followed by the lines it prints, up to the next `$ ` line or the end of the block (a blank line
// followed by an indented one stays in the block).
std::vector<Example> examples_of(const std::vector<std::string>& lines) {
  std::vector<Example> found;
  bool fenced = false, in_example = false;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string& line = lines[k];
    if (line.starts_with("```")) {
      fenced = !fenced;
      in_example = false;
      continue;
    }
    std::string code;
    if (fenced) {
      code = line;
    } else if (line.starts_with("    ")) {
      code = line.substr(4);
    } else if (line.empty() && in_example && k + 1 < lines.size() && lines[k + 1].starts_with("    ")) {
      code = "";  // a blank line inside an indented block
    } else {
      in_example = false;
      continue;
    }
    if (code.starts_with("$ ")) {
      found.push_back({static_cast<int>(k + 1), code.substr(2), {}});
      in_example = true;
    } else if (in_example) {
      found.back().shown.push_back(code);
    }
  }
  return found;
}

int decimals_of(const std::string& number) {
  const std::size_t point = number.find('.');
  if (point == std::string::npos) return 0;
  std::size_t end = point + 1;
  while (end < number.size() && std::isdigit(static_cast<unsigned char>(number[end]))) ++end;
  return static_cast<int>(end - point - 1);
}

std::string collapsed_spaces(const std::string& s) {
  static const std::regex spaces(R"( +)");
  return std::regex_replace(s, spaces, " ");
}

// Whether the printed line matches the shown one: the same words (runs of spaces count as one), each
// number within half a unit of the shown number's last printed digit, `…` any one word.
bool line_matches(const std::string& shown, const std::string& printed) {
  static const std::string kEllipsis = "…";
  if (shown.find(kEllipsis) != std::string::npos) {
    std::string pattern;
    for (const char c : collapsed_spaces(shown)) {
      if (std::string("\\^$.|?*+()[]{}").find(c) != std::string::npos) pattern += '\\';
      pattern += c;
    }
    pattern = std::regex_replace(pattern, std::regex(kEllipsis), "\\S+");
    return std::regex_match(collapsed_spaces(printed), std::regex(pattern));
  }
  static const std::regex number(R"([-+]?\d+(\.\d+)?([eE][-+]?\d+)?)");
  const auto pieces = [](const std::string& s) {
    std::vector<std::string> words, numbers;
    std::size_t at = 0;
    for (auto it = std::sregex_iterator(s.begin(), s.end(), number); it != std::sregex_iterator(); ++it) {
      words.push_back(collapsed_spaces(s.substr(at, it->position() - at)));
      numbers.push_back(it->str());
      at = it->position() + it->length();
    }
    words.push_back(collapsed_spaces(s.substr(at)));
    return std::make_pair(words, numbers);
  };
  const auto [shown_words, shown_numbers] = pieces(shown);
  const auto [printed_words, printed_numbers] = pieces(printed);
  if (shown_words != printed_words || shown_numbers.size() != printed_numbers.size()) return false;
  for (std::size_t i = 0; i < shown_numbers.size(); ++i) {
    const double half_unit = 0.5 * std::pow(10.0, -decimals_of(shown_numbers[i]));
    const double a = std::stod(shown_numbers[i]), b = std::stod(printed_numbers[i]);
    if (!(std::abs(a - b) <= half_unit * (1 + 1e-9))) return false;
  }
  return true;
}

std::vector<fs::path> pages() {
  std::vector<fs::path> found = {kRoot / "README.md"};
  for (const fs::path& file : files_under(kRoot / "docs"))
    if (file.extension() == ".md") found.push_back(file);
  return found;
}

// A scratch directory that looks like the repository root: the folders the examples read, linked.
void populate(const fs::path& scratch) {
  for (const char* folder : {"configs", "data", "docs", "examples", "scripts", "tests"})
    fs::create_directory_symlink(kRoot / folder, scratch / folder);
  fs::create_directories(scratch / "build");
  fs::create_symlink(testing::kExe, scratch / "build/sideslip");
}

TEST(DocExamples, TheMatcherComparesNumbersToTheirPrintedPrecision) {
  EXPECT_TRUE(line_matches("aoki   0.089  x", "aoki 0.0894 x"));
  EXPECT_TRUE(line_matches("peak 1.6 deg", "peak 1.649 deg"));
  EXPECT_FALSE(line_matches("peak 1.6 deg", "peak 1.651 deg"));
  EXPECT_FALSE(line_matches("aoki 0.089", "fw 0.089"));
  EXPECT_FALSE(line_matches("a 1 2", "a 1"));
  EXPECT_TRUE(line_matches("runs in … s with 2 jobs", "runs in 0.08 s with 2 jobs"));
  EXPECT_FALSE(line_matches("runs in … s with 2 jobs", "runs in 0.08 s with 3 jobs"));
}

TEST(DocExamples, FindsTheExamplesOfAPage) {
  const std::vector<Example> found =
      examples_of({"text", "", "    $ a", "    out 1", "    $ b", "", "text", "    not an example", "```",
                   "$ c", "out 2", "```", "    $ d", "    x", "", "    y"});
  ASSERT_EQ(found.size(), 4u);
  EXPECT_EQ(found[0].command, "a");
  EXPECT_EQ(found[0].shown, std::vector<std::string>{"out 1"});
  EXPECT_TRUE(found[1].shown.empty());
  EXPECT_EQ(found[2].command, "c");
  EXPECT_EQ(found[2].shown, std::vector<std::string>{"out 2"});
  EXPECT_EQ(found[3].line, 13);
  EXPECT_EQ(found[3].shown, (std::vector<std::string>{"x", "", "y"}));
}

TEST(DocExamples, EveryExamplePrintsWhatItsPageShows) {
  int run = 0;
  for (const fs::path& page : pages()) {
    const std::vector<Example> examples = examples_of(split_lines(read_text(page)));
    if (examples.empty()) continue;
    testing::ScratchDir scratch("doc_examples_" + page.stem().string());
    populate(scratch.path());
    const fs::path out = scratch / ".stdout", err = scratch / ".stderr";
    for (const Example& e : examples) {
      const std::string where =
          relative_name(page, kRoot) + ":" + std::to_string(e.line) + ": $ " + e.command;
      const std::string shell = "cd '" + scratch.path().string() + "' && (" + e.command + ") >'" +
                                out.string() + "' 2>'" + err.string() + "' </dev/null";
      std::system(shell.c_str());  // the exit code is not shown: an error example exits 2
      const std::vector<std::string> printed = split_lines(testing::slurp(err) + testing::slurp(out));
      ++run;
      if (printed.size() != e.shown.size()) {
        ADD_FAILURE() << where << ": the page shows " << e.shown.size() << " lines, it printed "
                      << printed.size() << ":\n"
                      << testing::slurp(err) << testing::slurp(out);
        continue;
      }
      for (std::size_t i = 0; i < printed.size(); ++i)
        EXPECT_TRUE(line_matches(e.shown[i], printed[i]))
            << where << ", line " << i + 1 << ":\n  shown:   " << e.shown[i] << "\n  printed: " << printed[i];
    }
  }
  EXPECT_GT(run, 10) << "the pages hold fewer examples than expected: is the parser broken?";
}

}  // namespace
}  // namespace sideslip::architecture
