#pragma once
// Runs scripts/generalization as the tests of this folder do: with the tree's executable, its output
// directory `work/` below a fresh temporary directory, stdout and stderr into `log.txt` beside it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace sideslip::testing {

// A fresh, empty temporary directory named after `name` and the test's random seed.
inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      fmt::format("sideslip_{}_{}", name, ::testing::UnitTest::GetInstance()->random_seed());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct GeneralizationRun {
  std::string command;
  int status = -1;  // std::system's: 0 when the script exited 0
};

// `arguments` follow --exe and --out (`dir`/work); the output goes to `dir`/log.txt.
inline GeneralizationRun run_generalization(const std::filesystem::path& dir, const std::string& arguments) {
  const std::filesystem::path source = SIDESLIP_SOURCE_DIR;
  GeneralizationRun run;
  run.command = fmt::format("python3 '{}' --exe '{}' --out '{}' {} > '{}' 2>&1",
                            (source / "scripts/generalization").string(), SIDESLIP_EXE,
                            (dir / "work").string(), arguments, (dir / "log.txt").string());
  run.status = std::system(run.command.c_str());
  return run;
}

}  // namespace sideslip::testing
