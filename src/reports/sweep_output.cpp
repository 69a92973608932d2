#include "sideslip/reports/sweep_output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string_view>
#include <system_error>
#include <thread>

#include "sideslip/error.hpp"
#include "sideslip/formats/atomic_file.hpp"
#include "sideslip/formats/fault_point.hpp"
#include "sideslip/formats/text_file.hpp"
#include "sideslip/reports/paper_tables.hpp"
#include "sideslip/reports/sweep_manifest.hpp"
#include "sideslip/reports/sweep_result_files.hpp"

namespace sideslip {
namespace {

// The set's files, in the order they are written (the manifest after them).
constexpr std::array<std::string_view, 3> kSweepFileNames = {"results.json", "results.csv", "tables.md"};

void make_directory(const std::string& dir) { make_output_directory(dir); }

// shard_<digits>_of_<digits>.json, the names write_shard_output gives.
bool is_shard_file_name(std::string_view name) {
  const auto digits = [&](std::string_view& rest) {
    std::size_t n = 0;
    while (n < rest.size() && rest[n] >= '0' && rest[n] <= '9') ++n;
    rest.remove_prefix(n);
    return n > 0;
  };
  const auto literal = [&](std::string_view& rest, std::string_view text) {
    if (!rest.starts_with(text)) return false;
    rest.remove_prefix(text.size());
    return true;
  };
  std::string_view rest = name;
  return literal(rest, "shard_") && digits(rest) && literal(rest, "_of_") && digits(rest) &&
         literal(rest, ".json") && rest.empty();
}

// Removes the manifest of an older set, durably (the directory is synced), before any file of the new set
// is written. Only a regular file (or a symlink to one: the link goes) is removed; nothing there is fine.
void remove_manifest(const std::string& manifest) {
  struct stat st {};
  if (::lstat(manifest.c_str(), &st) != 0) return;
  if (::unlink(manifest.c_str()) != 0)
    throw InputError(fmt::format("{}: cannot remove the older manifest: {}", manifest, std::strerror(errno)));
  const std::string dir = std::filesystem::path(manifest).parent_path().string();
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

std::vector<std::string> sweep_output_paths(const std::string& dir) {
  const std::filesystem::path base(dir);
  std::vector<std::string> paths;
  for (const std::string_view name : kSweepFileNames) paths.push_back((base / name).string());
  paths.push_back((base / kSweepManifestName).string());
  return paths;
}

std::string shard_output_path(const std::string& dir, std::size_t index, std::size_t count) {
  return (std::filesystem::path(dir) / fmt::format("shard_{}_of_{}.json", index, count)).string();
}

std::vector<std::string> write_sweep_outputs(const std::string& dir, const SweepResults& results,
                                             std::size_t jobs, std::span<const std::string> inputs) {
  make_directory(dir);
  const std::array<std::string (*)(const SweepResults&), 3> formatters = {
      format_results_json, format_results_long_csv, format_tables_markdown};
  std::vector<std::string> written = sweep_output_paths(dir);
  const std::string manifest = written.back();
  written.pop_back();
  for (const std::string& path : written) check_output_target(path, inputs);
  check_output_target(manifest, inputs);
  // The set protocol (header): the old manifest goes first, so that from here until the new manifest is
  // written the directory holds no claim that its files belong together.
  remove_manifest(manifest);
  // One thread per file when jobs > 1, each formatting and then writing (fsync'ed: 2-10 ms a file), so
  // that the small files are on disk while results.json is still being formatted. Every file is
  // complete or absent; an error in one leaves the others as written, and no manifest.
  std::array<std::string, 3> contents;
  std::array<std::exception_ptr, 3> errors;
  {
    std::vector<std::jthread> threads;
    for (std::size_t i = 0; i < kSweepFileNames.size(); ++i) {
      auto format_and_write = [&, i] {
        try {
          contents[i] = formatters[i](results);
          write_file_atomically(written[i], contents[i], inputs);
          if (i == 0) fault_point("sweep-set-partial");
        } catch (...) {
          errors[i] = std::current_exception();
        }
      };
      if (jobs <= 1) {
        format_and_write();
        continue;
      }
      try {
        threads.emplace_back(format_and_write);
      } catch (const std::system_error&) {  // no thread to spare (ulimit -u): written on this one
        format_and_write();
      }
    }
  }  // joined here
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  std::vector<std::pair<std::string, std::string_view>> files;
  for (std::size_t i = 0; i < kSweepFileNames.size(); ++i)
    files.emplace_back(std::string(kSweepFileNames[i]), contents[i]);
  write_file_atomically(manifest, format_sweep_manifest(files), inputs);
  written.push_back(manifest);
  return written;
}

std::string write_shard_output(const std::string& dir, const SweepResults& results,
                               std::span<const std::string> inputs) {
  make_directory(dir);
  const std::string path = shard_output_path(dir, results.shard.index, results.shard.count);
  const std::string text = format_shard_json(results);
  if (text.size() > kMaxShardFileBytes) {
    throw InputError(fmt::format(
        "{}: the shard would hold {} bytes, more than merge reads ({} bytes): split the sweep into more "
        "shards (--shard K/N with a larger N)",
        path, text.size(), kMaxShardFileBytes));
  }
  write_file_atomically(path, text, inputs);
  return path;
}

std::vector<std::string> find_shard_files(const std::vector<std::string>& dirs) {
  std::vector<std::string> files;
  for (const std::string& dir : dirs) {
    if (!std::filesystem::is_directory(dir)) throw InputError(fmt::format("{}: not a directory", dir));
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file() && is_shard_file_name(name)) files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace sideslip
