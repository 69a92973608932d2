#pragma once
// Shared by the sweep tests: a temporary directory per test and the CLI through the shell (both from
// support/cli_runner.hpp), library runs from the repository root (support/source_dir.hpp).
#include <filesystem>
#include <string>

#include "support/cli_runner.hpp"
#include "support/source_dir.hpp"

namespace sweep_test {

namespace fs = std::filesystem;

using sideslip::testing::kSourceDir;
using sideslip::testing::slurp;
using sideslip::testing::write_file;

// `sideslip ARGS` from the repository root (the configs' paths are relative to it).
class TempDirTest : public sideslip::testing::SourceDirCliTest {
 protected:
  TempDirTest() : SourceDirCliTest("sweep") {}
};

using sideslip::testing::in_source_dir;

}  // namespace sweep_test
