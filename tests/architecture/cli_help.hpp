#pragma once
// What the CLI says about itself, for the tests that hold the docs to it: a command's stdout (its
// --help), and the subcommands `sideslip --help` lists (CLI11 prints what main() registered).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "architecture/repository_files.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::architecture {

inline std::string sideslip_stdout(const std::string& args) {
  testing::ScratchDir scratch("cli_help");
  const testing::Outcome o = testing::run_sideslip_shell(args, scratch.path());
  EXPECT_EQ(o.code, 0) << args << ": " << o.err;
  return o.out;
}

// The subcommands under "Subcommands:" in `sideslip --help`, in the order it lists them.
inline std::vector<std::string> registered_subcommands() {
  std::vector<std::string> commands;
  bool listing = false;
  for (const std::string& line : split_lines(sideslip_stdout("--help"))) {
    if (line == "Subcommands:") {
      listing = true;
    } else if (listing && line.starts_with("  ") && line.find_first_not_of(' ') == 2) {
      commands.push_back(line.substr(2, line.find(' ', 2) - 2));
    } else if (listing && line.empty()) {
      break;
    }
  }
  return commands;
}

}  // namespace sideslip::architecture
