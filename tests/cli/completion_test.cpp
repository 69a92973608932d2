// scripts/sideslip-completion.bash: it parses (bash -n), completes commands, flags and flag values,
// and offers exactly the flags each command has (its --help), so the script cannot drift from the CLI.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"

namespace {

using sideslip::testing::kSourceDir;
using sideslip::testing::Outcome;
using sideslip::testing::slurp;

const std::string kScript = kSourceDir + "/scripts/sideslip-completion.bash";

class Completion : public sideslip::testing::SourceDirCliTest {
 protected:
  Completion() : SourceDirCliTest("cli") {}

  // The completions bash offers for the command line `words` with the cursor on the last word.
  std::set<std::string> complete(const std::vector<std::string>& words) const {
    std::string array;
    for (const std::string& w : words) array += " '" + w + "'";
    const std::string script = "source '" + kScript + "' && COMP_WORDS=(" + array +
                               ") && COMP_CWORD=" + std::to_string(words.size() - 1) +
                               " && _sideslip && printf '%s\\n' \"${COMPREPLY[@]}\"";
    write("complete.sh", script);
    const std::string command = "bash '" + (dir_ / "complete.sh").string() + "' >'" +
                                (dir_ / "out").string() + "' 2>'" + (dir_ / "err").string() + "'";
    EXPECT_EQ(std::system(command.c_str()), 0) << slurp(dir_ / "err");
    std::set<std::string> offered;
    std::istringstream lines(slurp(dir_ / "out"));
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) offered.insert(line);
    return offered;
  }
};

TEST_F(Completion, ScriptParses) {
  const std::string command = "bash -n '" + kScript + "'";
  EXPECT_EQ(std::system(command.c_str()), 0);
}

TEST_F(Completion, CompletesCommands) {
  EXPECT_EQ(complete({"sideslip", "r"}), std::set<std::string>{"run"});
  EXPECT_EQ(complete({"sideslip", "s"}), (std::set<std::string>{"simulate", "sweep"}));
  EXPECT_EQ(complete({"sideslip", "help", "m"}), std::set<std::string>{"merge"});
}

TEST_F(Completion, CompletesFlagsAndTheirValues) {
  EXPECT_EQ(complete({"sideslip", "run", "x.csv", "--se"}), std::set<std::string>{"--seed"});
  EXPECT_EQ(complete({"sideslip", "sweep", "--s"}), (std::set<std::string>{"--shard", "--seeds"}));
  EXPECT_EQ(complete({"sideslip", "run", "--noise", ""}), (std::set<std::string>{"paper", "none"}));
  EXPECT_EQ(complete({"sideslip", "run", "--format", "j"}), std::set<std::string>{"json"});
  EXPECT_EQ(complete({"sideslip", "simulate", "--maneuver", "sl"}), std::set<std::string>{"slalom"});
}

// The values offered for --format are the set `sideslip COMMAND --help` gives ("--format TEXT:{a,b}").
TEST_F(Completion, OffersExactlyTheFormatsOfEachCommand) {
  for (const std::string command : {"run", "identify", "inspect"}) {
    const Outcome help = sideslip(command + " --help");
    ASSERT_EQ(help.code, 0) << help.err;
    const std::size_t flag = help.out.find("--format TEXT:{");
    ASSERT_NE(flag, std::string::npos) << command << ":\n" << help.out;
    const std::size_t open = help.out.find('{', flag), close = help.out.find('}', open);
    std::set<std::string> formats;
    std::istringstream list(help.out.substr(open + 1, close - open - 1));
    for (std::string f; std::getline(list, f, ',');) formats.insert(f);
    EXPECT_EQ(complete({"sideslip", command, "--format", ""}), formats) << command;
  }
}

// Every flag `sideslip COMMAND --help` lists is offered for COMMAND, and nothing else.
TEST_F(Completion, OffersExactlyTheFlagsOfEachCommand) {
  for (const std::string command : {"run", "simulate", "sweep", "merge", "identify"}) {
    const Outcome help = sideslip(command + " --help");
    ASSERT_EQ(help.code, 0) << help.err;
    std::set<std::string> flags;
    std::istringstream lines(help.out);
    for (std::string line; std::getline(lines, line);) {
      // Option lines start with spaces, then "-x,--long" or "--long", then the type or description.
      const std::size_t start = line.find_first_not_of(' ');
      if (start == std::string::npos || start == 0 || line[start] != '-') continue;
      std::string names = line.substr(start, line.find(' ', start) - start);
      std::istringstream parts(names);
      for (std::string name; std::getline(parts, name, ',');) flags.insert(name);
    }
    ASSERT_FALSE(flags.empty()) << help.out;
    EXPECT_EQ(complete({"sideslip", command, "-"}), flags) << command << " --help:\n" << help.out;
  }
}

}  // namespace
