#pragma once
// Strict, typed reading of JSON configs: every key read is recorded, finish() rejects the rest, and
// every error names the file and the key path ("cfg.json: key 'sensors.yaw_rate_noise_deg_s': ...").
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "sideslip/formats/text_file.hpp"

namespace sideslip {

// The deepest nesting of objects and arrays any JSON input may have (the shipped configs reach 6).
// Every walk of a JSON value (copy, merge_patch, dump) recurses once per level: the limit keeps them far
// inside the stack, whatever value the tool builds from the inputs (sweep patches, dotted keys).
inline constexpr std::size_t kMaxJsonNestingDepth = 64;

// Parses a JSON file; a syntax error names file, line and column. Missing/unreadable file: InputError.
// Nesting deeper than kMaxJsonNestingDepth is an error at the line:column of the first bracket beyond.
nlohmann::json parse_json_file(const std::string& path, std::uint64_t max_bytes = kMaxJsonFileBytes);
// Same for text already in memory; `source` names it in messages.
nlohmann::json parse_json_text(std::string_view text, const std::string& source);

class JsonObjectReader {
 public:
  // `path` is the dotted key path of this object inside the file ("" for the top level).
  JsonObjectReader(const nlohmann::json& object, std::string source, std::string path = "");

  bool has(std::string_view key) const;

  double number(std::string_view key);
  double number_or(std::string_view key, double fallback);
  double positive_number(std::string_view key);                                     // required, > 0
  double positive_number_or(std::string_view key, double fallback);                 // > 0
  double non_negative_number_or(std::string_view key, double fallback);             // ≥ 0
  long long integer_or(std::string_view key, long long fallback);                   // in [-2^63, 2^63 - 1]
  std::uint64_t unsigned_integer_or(std::string_view key, std::uint64_t fallback);  // in [0, 2^64 - 1]
  bool boolean_or(std::string_view key, bool fallback);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, std::string fallback);
  // The raw value (any type); marks the key as known.
  const nlohmann::json& value(std::string_view key);
  std::optional<JsonObjectReader> object(std::string_view key);  // nullopt when absent (inherits the
                                                                 // paths directory below)

  // Relative paths written in a config file are looked up first in that file's directory
  // (docs/paths.md): `directory` is it ("" for JSON not read from a file, or a file in the
  // current directory: its paths stay as written). Readers made by object() inherit it.
  void look_up_paths_in(std::string directory) { paths_directory_ = std::move(directory); }
  const std::string& paths_directory() const { return paths_directory_; }
  // A path written in this object's file: DIR/written when the file's directory DIR holds it (and it is
  // not the same file as `written` from the current directory), else `written` unchanged (the current
  // directory and the data directories are searched where the file is opened, formats/data_files.hpp).
  std::string path_in_file(const std::string& written) const;
  // string_or for a key that names a file: path_in_file of the value (the fallback as it is).
  std::string path_or(std::string_view key, std::string fallback);

  // Throws InputError naming the first key that was never read.
  void finish() const;

  // An error about `key` of this object, in the house format.
  [[noreturn]] void fail(std::string_view key, std::string_view what) const;
  std::string key_path(std::string_view key) const;
  const std::string& source() const { return source_; }

 private:
  const nlohmann::json& require(std::string_view key);
  const nlohmann::json* find(std::string_view key);

  const nlohmann::json& object_;
  std::string source_;
  std::string path_;
  std::string paths_directory_;
  std::set<std::string, std::less<>> seen_;
};

}  // namespace sideslip
