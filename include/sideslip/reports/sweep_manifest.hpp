#pragma once
// manifest.json of a sweep's output directory: the files that form one set (results.json, results.csv,
// tables.md) with each one's byte count and FNV-1a 64-bit hash. It is written last and removed first
// (reports/sweep_output.hpp), so a directory whose manifest matches its files holds one complete set, and
// a directory without one holds an interrupted write. Readers check it with check_sweep_manifest.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sideslip {

inline constexpr std::string_view kSweepManifestName = "manifest.json";

// FNV-1a, 64 bits (Fowler, Noll, Vo; offset basis 14695981039346656037, prime 1099511628211): a cheap
// check that a file is the one the manifest describes (not a defence against a deliberate forgery).
std::uint64_t fnv1a64(std::string_view bytes);
// The same hash of a file's bytes, read in blocks (a log may be gigabytes); InputError naming the file
// when it cannot be read.
std::uint64_t fnv1a64_of_file(const std::string& path);
// "%016x": how the manifest and the shard files write a hash.
std::string fnv1a64_hex(std::uint64_t hash);

// The manifest text of the named contents, in the given order.
std::string format_sweep_manifest(const std::vector<std::pair<std::string, std::string_view>>& files);

// Empty when `dir` holds a manifest and every file it names has the size and hash it gives; otherwise
// what is wrong ("no manifest.json: ...", "results.csv: 812 bytes, the manifest says 790").
std::optional<std::string> check_sweep_manifest(const std::string& dir);

}  // namespace sideslip
