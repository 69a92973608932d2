// docs/cli.md lists every flag of every command, and only those (issue 25): the flags of each command's
// table are compared with the options CLI11 prints for `sideslip COMMAND --help`, the option table the
// program parses with.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>
#include <vector>

#include "architecture/cli_help.hpp"
#include "architecture/repository_files.hpp"

namespace sideslip::architecture {
namespace {

using Flags = std::set<std::string>;


std::string help_of(const std::string& command) { return sideslip_stdout(command + " --help"); }

// The names of a "-o,--output TEXT" cell: every comma-separated word of its first word.
Flags names_of(const std::string& spec) {
  Flags names;
  const std::string first = spec.substr(0, spec.find(' '));
  std::size_t at = 0;
  while (at <= first.size()) {
    const std::size_t comma = first.find(',', at);
    const std::string name = first.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    if (name.starts_with("-")) names.insert(name);
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return names;
}

// The options `--help` lists (two-space indented lines under "Options:"), help and version left out.
Flags flags_in_help(const std::string& help) {
  Flags flags;
  bool listing = false;
  for (const std::string& line : split_lines(help)) {
    if (line == "Options:") {
      listing = true;
    } else if (listing && line.starts_with("  -")) {
      flags.merge(names_of(line.substr(2)));
    } else if (listing && !line.empty() && !line.starts_with(" ")) {
      listing = false;
    }
  }
  for (const char* common : {"-h", "--help", "-V", "--version"}) flags.erase(common);
  return flags;
}

// The flags in the first cells of the tables of the section "## `sideslip COMMAND`" of docs/cli.md.
Flags flags_in_page(const std::string& command) {
  const std::vector<std::string> lines = split_lines(read_text(kRoot / "docs/cli.md"));
  const auto heading = std::find(lines.begin(), lines.end(), "## `sideslip " + command + "`");
  EXPECT_NE(heading, lines.end()) << "docs/cli.md has no section '## `sideslip " << command << "`'";
  Flags flags;
  static const std::regex code_span("`([^`]+)`");
  for (auto it = heading; it != lines.end(); ++it) {
    if (it != heading && it->starts_with("## ")) break;
    if (!it->starts_with("| `")) continue;
    const std::string cell = it->substr(0, it->find(" | ", 2));
    for (auto m = std::sregex_iterator(cell.begin(), cell.end(), code_span); m != std::sregex_iterator(); ++m)
      flags.merge(names_of((*m)[1].str()));
  }
  return flags;
}

TEST(CliReference, ReadsFlagNamesFromHelpLinesAndTableCells) {
  EXPECT_EQ(names_of("-o,--output TEXT REQUIRED   output CSV"), (Flags{"-o", "--output"}));
  EXPECT_EQ(names_of("--from S"), (Flags{"--from"}));
  EXPECT_EQ(names_of("FILE"), Flags{});
  EXPECT_EQ(
      flags_in_help("Usage: x\n\nOptions:\n  -h,--help  Print\n  --seed UINT  Seed\n"
                    "                              continued\n  --trace TEXT\n\nSubcommands:\n  --not\n"),
      (Flags{"--seed", "--trace"}));
}

TEST(CliReference, TheCliPageListsEveryFlagOfEveryCommandAndNoOther) {
  const std::vector<std::string> commands = registered_subcommands();
  ASSERT_GE(commands.size(), 6u);
  for (const std::string& command : commands)
    EXPECT_EQ(flags_in_page(command), flags_in_help(help_of(command)))
        << "docs/cli.md, section `sideslip " << command << "`, against `sideslip " << command << " --help`";
}

}  // namespace
}  // namespace sideslip::architecture
