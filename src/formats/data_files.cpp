#include "sideslip/formats/data_files.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>
#include <system_error>

#include "sideslip/error.hpp"
#include "sideslip/formats/text_file.hpp"

#ifndef SIDESLIP_INSTALLED_DATA_DIR
#define SIDESLIP_INSTALLED_DATA_DIR ""
#endif
// The build tree this binary was made in and the source tree it was made from (CMakeLists.txt).
#ifndef SIDESLIP_BUILD_TREE_DIR
#define SIDESLIP_BUILD_TREE_DIR ""
#endif
#ifndef SIDESLIP_SOURCE_TREE_DIR
#define SIDESLIP_SOURCE_TREE_DIR ""
#endif

namespace sideslip {
namespace {

namespace fs = std::filesystem;

// lstat, not stat: a dangling symlink in the current directory is the user's file (its reader says why
// it cannot be opened), not a reason to read another file of the same name.
bool names_something(const std::string& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0;
}

bool same_directory(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return false;
  std::error_code error;
  return fs::equivalent(fs::path(a), fs::path(b), error) && !error;
}

std::string executable_directory() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error || exe.empty()) return {};
  return exe.parent_path().string();
}

}  // namespace

std::vector<DataDirectory> data_directories() {
  std::vector<DataDirectory> dirs;
  auto add = [&dirs](std::string path, std::string origin) {
    if (path.empty()) return;
    std::error_code error;
    const fs::path normal = fs::weakly_canonical(fs::path(path), error);
    if (!error) path = normal.string();
    const bool seen =
        std::any_of(dirs.begin(), dirs.end(), [&](const DataDirectory& d) { return d.path == path; });
    if (!seen) dirs.push_back({std::move(path), std::move(origin)});
  };
  if (const char* env = std::getenv("SIDESLIP_DATA_DIR"); env != nullptr) add(env, "SIDESLIP_DATA_DIR");
  if (const std::string exe_dir = executable_directory(); !exe_dir.empty())
    add((fs::path(exe_dir) / ".." / "share" / "sideslip").string(), "beside the executable");
  // The binary in its own build tree (not an installed copy, not a test executable) reads the data of
  // the source tree it was built from, so that ./build/sideslip works from any directory.
  if (same_directory(executable_directory(), SIDESLIP_BUILD_TREE_DIR)) add(SIDESLIP_SOURCE_TREE_DIR, "the source tree");
  add(SIDESLIP_INSTALLED_DATA_DIR, "the install prefix");
  return dirs;
}

std::string locate_input_file(const std::string& path) {
  if (path.empty() || is_standard_input(path) || fs::path(path).is_absolute() || names_something(path)) return path;
  for (const DataDirectory& dir : data_directories()) {
    const std::string candidate = (fs::path(dir.path) / path).string();
    if (names_something(candidate)) return candidate;
  }
  return path;
}

std::string looked_in() {
  std::error_code error;
  const fs::path cwd = fs::current_path(error);
  std::string text = fmt::format("looked in the current directory ({})", error ? "?" : cwd.string());
  const std::vector<DataDirectory> dirs = data_directories();
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    text += i + 1 == dirs.size() ? " and " : ", ";
    text += fmt::format("{} ({})", dirs[i].origin, dirs[i].path);
  }
  // The one way to point an installed or copied binary at its data (README "Install").
  if (std::getenv("SIDESLIP_DATA_DIR") == nullptr || *std::getenv("SIDESLIP_DATA_DIR") == '\0')
    text += "; SIDESLIP_DATA_DIR=DIR adds the directory holding the shipped configs/ and data/";
  return text;
}

std::string require_input_file(const std::string& path, const std::string& what, const std::string& note) {
  const std::string found = locate_input_file(path);
  if (!names_something(found)) {
    const std::string where = fs::path(path).is_absolute() ? std::string("an absolute path") : looked_in();
    throw InputError(fmt::format("{}: {} not found ({}{})", path, what, note.empty() ? "" : note + "; ", where));
  }
  return found;
}

bool is_standard_input(const std::string& path) { return path == "-"; }

std::string config_file_directory(const std::string& path) {
  return fs::path(locate_input_file(path)).parent_path().string();
}

std::string shown_path(const std::string& path) {
  if (is_standard_input(path)) return kStandardInputName;
  return fs::path(path).lexically_normal().string();
}

InputFile read_input_file(const std::string& path, std::uint64_t max_bytes) {
  if (is_standard_input(path)) {
    // Standard input can be read once: every later read of "-" (inspect looks at the log twice) gets
    // the same bytes, held to the cap of that read.
    static std::mutex mutex;
    static std::optional<std::string> bytes;
    const std::lock_guard<std::mutex> lock(mutex);
    if (!bytes) bytes = read_standard_input(max_bytes);
    if (bytes->size() > max_bytes) fail_too_large(kStandardInputName, max_bytes);
    return {kStandardInputName, *bytes};
  }
  const std::string found = locate_input_file(path);
  if (!found.empty() && !fs::path(found).is_absolute() && !names_something(found))
    throw InputError(fmt::format("{}: cannot open file: {} ({})", path, std::strerror(ENOENT), looked_in()));
  return {found, read_text_file(found, max_bytes)};
}

}  // namespace sideslip
