#pragma once
// Library tests of configs whose paths are relative to the repository root: run a body from there.
#include <filesystem>
#include <string>

namespace sideslip::testing {

// Runs `body` with the repository root as the current directory, and restores the previous one.
template <typename Body>
void in_source_dir(Body&& body) {
  const std::filesystem::path previous = std::filesystem::current_path();
  std::filesystem::current_path(SIDESLIP_SOURCE_DIR);
  try {
    body();
  } catch (...) {
    std::filesystem::current_path(previous);
    throw;
  }
  std::filesystem::current_path(previous);
}

}  // namespace sideslip::testing
