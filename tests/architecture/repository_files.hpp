#pragma once
// Walking the source tree for the architecture tests: the files under a folder (skipping build output
// and the git metadata) and their lines, with paths relative to the repository root for the messages.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sideslip::architecture {

namespace fs = std::filesystem;

// The repository root the architecture tests read.
inline const fs::path kRoot = fs::path(SIDESLIP_SOURCE_DIR);

// Lines joined into one text, each ended by a newline.
inline std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// Folders that are not part of the sources: CMake build trees (build, build-asan, ...), the outputs of
// the scripts (out/) and git's own data.
inline bool is_generated_folder(const fs::path& folder) {
  const std::string name = folder.filename().string();
  return name.starts_with("build") || name == "out" || name == ".git";
}

// Every regular file under `root` (recursively, generated folders skipped), sorted so that the failure
// messages come in a stable order.
inline std::vector<fs::path> files_under(const fs::path& root) {
  std::vector<fs::path> files;
  if (!fs::is_directory(root)) return files;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && is_generated_folder(it->path())) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The lines of a text, without their line ends ("\n" or "\r\n").
inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// `file` relative to `root` in generic form ("src/eval/metrics.cpp"), for messages and classification.
inline std::string relative_name(const fs::path& file, const fs::path& root) {
  return fs::relative(file, root).generic_string();
}

}  // namespace sideslip::architecture
