#pragma once
// Shared by the sweep tests: a temporary directory per test and the CLI through the shell (both from
// support/cli_runner.hpp), library runs from the repository root.
#include <filesystem>
#include <string>

#include "support/cli_runner.hpp"

namespace sweep_test {

namespace fs = std::filesystem;

using sideslip::testing::kSourceDir;
using sideslip::testing::slurp;
using sideslip::testing::write_file;

// `sideslip ARGS` from the repository root (the configs' paths are relative to it).
class TempDirTest : public sideslip::testing::CliTest {
 protected:
  TempDirTest() : CliTest("sweep", kSourceDir) {}
};

// Runs `body` with the repository root as the current directory (library tests of cwd-relative configs).
template <typename Body>
void in_source_dir(Body&& body) {
  const fs::path previous = fs::current_path();
  fs::current_path(kSourceDir);
  try {
    body();
  } catch (...) {
    fs::current_path(previous);
    throw;
  }
  fs::current_path(previous);
}

}  // namespace sweep_test
