#include "sideslip/formats/json_reader.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sideslip/error.hpp"
#include "sideslip/formats/data_files.hpp"
#include "sideslip/formats/message_text.hpp"
#include "sideslip/formats/number_text.hpp"
#include "sideslip/formats/text_file.hpp"
#include "sideslip/formats/text_lines.hpp"

namespace sideslip {
namespace {

// nlohmann reports a byte offset; users want line:column.
std::pair<std::size_t, std::size_t> line_and_column(std::string_view text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

std::string_view type_name(const nlohmann::json& j) { return j.type_name(); }

// Where a value sits, for the messages: "cases[0].speed_kmh" ("" at the top level).
struct TokenFrame {
  bool object;
  bool expect_key;
  std::unordered_map<std::string, std::pair<std::size_t, std::size_t>> keys;  // key → line, column
  std::string key;          // object: the key of the value being read
  std::size_t index = 0;    // array: the index of the value being read
};

std::string value_path(const std::vector<TokenFrame>& stack) {
  std::string path;
  for (const TokenFrame& f : stack)
    path += f.object ? fmt::format("{}{}", path.empty() ? "" : ".", f.key) : fmt::format("[{}]", f.index);
  return path;
}

bool is_number_char(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

// Two checks nlohmann does not make, on text it has accepted (so the token structure is valid JSON):
// - two equal keys in one object (nlohmann keeps the last; a config that says "seed" twice is a mistake);
// - a number whose magnitude is below the smallest double (1e-400: nlohmann reads 0): the number reader's
//   "out of range" (formats/number_text.hpp), as a CSV or VBO cell says it, naming the key. (Beyond the
//   largest double, 1e999, nlohmann itself throws: parse_json_text.)
void check_keys_and_numbers(std::string_view text, const std::string& source) {
  std::vector<TokenFrame> stack;
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      const std::size_t start = i, start_line = line, start_column = column;
      bool escaped = false;
      for (++i, ++column; i < text.size(); ++i, ++column) {
        if (text[i] == '\\') {
          ++i, ++column;
          escaped = true;
        } else if (text[i] == '"') {
          break;
        }
      }
      ++column;
      if (!stack.empty() && stack.back().object && stack.back().expect_key) {
        const std::string_view raw = text.substr(start + 1, i - start - 1);
        const std::string key =
            escaped ? nlohmann::json::parse(text.substr(start, i - start + 1)).get<std::string>()
                    : std::string(raw);
        const auto [it, inserted] = stack.back().keys.emplace(key, std::pair{start_line, start_column});
        if (!inserted) {
          throw InputError(fmt::format("{}:{}:{}: duplicate key '{}' (first at line {}, column {})", source,
                                       start_line, start_column, quoted_for_message(key), it->second.first,
                                       it->second.second));
        }
        stack.back().key = key;
        stack.back().expect_key = false;
      }
      continue;
    }
    if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t end = i;
      while (end < text.size() && is_number_char(text[end])) ++end;
      const std::string_view number = text.substr(i, end - i);
      double value = 0.0;
      if (parse_number(number, value) == NumberStatus::kOutOfRange) {
        const std::string path = value_path(stack);
        throw InputError(fmt::format("{}:{}:{}: {}{}: '{}'", source, line, column,
                                     path.empty() ? "" : fmt::format("key '{}': ", quoted_for_message(path)),
                                     number_problem(NumberStatus::kOutOfRange), quoted_for_message(number, 200)));
      }
      column += end - i;
      i = end - 1;
      continue;
    }
    if (c == '{' || c == '[') {
      stack.push_back({c == '{', c == '{', {}, {}, 0});
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
    } else if (c == ',' && !stack.empty()) {
      if (stack.back().object)
        stack.back().expect_key = true;
      else
        ++stack.back().index;
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}

// Refuses nesting beyond kMaxJsonNestingDepth before nlohmann builds the value (its parser keeps its
// own stack, but every later walk of the value recurses per level).
void reject_deep_nesting(std::string_view text, const std::string& source) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      if (++depth > kMaxJsonNestingDepth) {
        const auto [line, column] = line_and_column(text, i);
        throw InputError(fmt::format("{}:{}:{}: JSON nested deeper than {} levels of objects and arrays",
                                     source, line, column, kMaxJsonNestingDepth));
      }
    } else if ((c == '}' || c == ']') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace

nlohmann::json parse_json_text(std::string_view text, const std::string& source) {
  // A UTF-8 byte-order mark is accepted (editors on Windows write one); UTF-16 and UTF-32 are named.
  text = utf8_text_of(text, source);
  reject_deep_nesting(text, source);
  try {
    nlohmann::json j = nlohmann::json::parse(text.begin(), text.end());
    check_keys_and_numbers(text, source);
    return j;
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points one past the offending character.
    const auto [line, column] = line_and_column(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    if (const auto pos = what.find("syntax error"); pos != std::string::npos) what = what.substr(pos);
    throw InputError(
        fmt::format("{}:{}:{}: invalid JSON: {}", source, line, column, quoted_for_message(what, 200)));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double (1e999, "number overflow parsing '1e999'") is not a syntax error
    // and carries no position: locate its text, quoted in nlohmann's message, in the input (found by the
    // catalogue: it was an internal error), and say what a CSV or VBO cell says (formats/number_text.hpp).
    const std::string what = e.what();
    std::string number;
    std::size_t at = 0;
    if (const auto open = what.find('\''), close = what.rfind('\'');
        open != std::string::npos && close > open) {
      number = what.substr(open + 1, close - open - 1);
      const auto found = text.find(number);
      if (found != std::string_view::npos) at = found;
    }
    const auto [line, column] = line_and_column(text, at);
    throw InputError(fmt::format("{}:{}:{}: {}: '{}'", source, line, column,
                                 number_problem(NumberStatus::kOutOfRange), quoted_for_message(number, 200)));
  }
}

nlohmann::json parse_json_file(const std::string& path, std::uint64_t max_bytes) {
  const InputFile file = read_input_file(path, max_bytes);
  return parse_json_text(file.text, file.path);
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& object, std::string source, std::string path)
    : object_(object), source_(std::move(source)), path_(std::move(path)) {
  if (!object_.is_object()) {
    throw InputError(fmt::format("{}: {}: expected an object, got {}", source_,
                                 path_.empty() ? "top level" : fmt::format("key '{}'", path_),
                                 type_name(object_)));
  }
}

std::string JsonObjectReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

void JsonObjectReader::fail(std::string_view key, std::string_view what) const {
  throw InputError(fmt::format("{}: key '{}': {}", source_, quoted_for_message(key_path(key), 120), what));
}

bool JsonObjectReader::has(std::string_view key) const { return object_.contains(key); }

const nlohmann::json* JsonObjectReader::find(std::string_view key) {
  const auto it = object_.find(key);
  if (it == object_.end()) return nullptr;
  seen_.emplace(key);
  return &*it;
}

const nlohmann::json& JsonObjectReader::require(std::string_view key) {
  const nlohmann::json* j = find(key);
  if (j == nullptr) fail(key, "required key is missing");
  return *j;
}

const nlohmann::json& JsonObjectReader::value(std::string_view key) { return require(key); }

static double checked_number(const JsonObjectReader& r, std::string_view key, const nlohmann::json& j) {
  if (!j.is_number()) r.fail(key, fmt::format("expected a number, got {}", type_name(j)));
  const double v = j.get<double>();
  if (!std::isfinite(v)) r.fail(key, "expected a finite number");
  return v;
}

double JsonObjectReader::number(std::string_view key) { return checked_number(*this, key, require(key)); }

double JsonObjectReader::number_or(std::string_view key, double fallback) {
  const nlohmann::json* j = find(key);
  return j == nullptr ? fallback : checked_number(*this, key, *j);
}

double JsonObjectReader::positive_number(std::string_view key) {
  const double v = number(key);
  if (!(v > 0.0)) fail(key, fmt::format("must be > 0 (got {})", v));
  return v;
}

double JsonObjectReader::positive_number_or(std::string_view key, double fallback) {
  const double v = number_or(key, fallback);
  if (!(v > 0.0)) fail(key, fmt::format("must be > 0 (got {})", v));
  return v;
}

double JsonObjectReader::non_negative_number_or(std::string_view key, double fallback) {
  const double v = number_or(key, fallback);
  if (!(v >= 0.0)) fail(key, fmt::format("must be >= 0 (got {})", v));
  return v;
}

long long JsonObjectReader::integer_or(std::string_view key, long long fallback) {
  const nlohmann::json* j = find(key);
  if (j == nullptr) return fallback;
  if (j->is_number_float() && std::isfinite(j->get<double>()) &&
      j->get<double>() == std::floor(j->get<double>()) && std::abs(j->get<double>()) < 9.2e18) {
    fail(key, fmt::format("expected an integer, got {} (written with a fraction or exponent: write {:.0f})",
                          j->dump(), j->get<double>()));
  }
  if (!j->is_number_integer()) fail(key, fmt::format("expected an integer, got {}", type_name(*j)));
  // nlohmann keeps integers above 2^63 - 1 unsigned: reading them as long long would wrap them negative.
  if (j->is_number_unsigned() && j->get<std::uint64_t>() > static_cast<std::uint64_t>(LLONG_MAX))
    fail(key, fmt::format("must be <= {} (got {})", LLONG_MAX, j->get<std::uint64_t>()));
  return j->get<long long>();
}

std::uint64_t JsonObjectReader::unsigned_integer_or(std::string_view key, std::uint64_t fallback) {
  const nlohmann::json* j = find(key);
  if (j == nullptr) return fallback;
  if (j->is_number_float()) {
    // An integer beyond 2^64 - 1 is parsed as a double: say so rather than "not an integer".
    const double v = j->get<double>();
    // 2^64 is the first double beyond; below it an integral value was written with a fraction or an
    // exponent (1e3): name that, not the bound ("must be <= 18446744073709551615 (got 1000.0)").
    if (v == std::floor(v) && v >= 18446744073709551616.0)
      fail(key, fmt::format("must be <= {} (got {})", UINT64_MAX, j->dump()));
    if (v == std::floor(v) && v >= 0.0)
      fail(key, fmt::format("expected an integer, got {} (written with a fraction or exponent: write {:.0f})",
                            j->dump(), v));
  }
  if (!j->is_number_integer()) fail(key, fmt::format("expected an integer, got {}", type_name(*j)));
  if (!j->is_number_unsigned()) fail(key, fmt::format("must be >= 0 (got {})", j->get<long long>()));
  return j->get<std::uint64_t>();
}

bool JsonObjectReader::boolean_or(std::string_view key, bool fallback) {
  const nlohmann::json* j = find(key);
  if (j == nullptr) return fallback;
  if (!j->is_boolean()) fail(key, fmt::format("expected true or false, got {}", type_name(*j)));
  return j->get<bool>();
}

std::string JsonObjectReader::string(std::string_view key) {
  const nlohmann::json& j = require(key);
  if (!j.is_string()) fail(key, fmt::format("expected a string, got {}", type_name(j)));
  return j.get<std::string>();
}

std::string JsonObjectReader::string_or(std::string_view key, std::string fallback) {
  if (!has(key)) return fallback;
  return string(key);
}

std::optional<JsonObjectReader> JsonObjectReader::object(std::string_view key) {
  const nlohmann::json* j = find(key);
  if (j == nullptr) return std::nullopt;
  if (!j->is_object()) fail(key, fmt::format("expected an object, got {}", type_name(*j)));
  JsonObjectReader child(*j, source_, key_path(key));
  child.look_up_paths_in(paths_directory_);
  return child;
}

std::string JsonObjectReader::path_in_file(const std::string& written) const {
  namespace fs = std::filesystem;
  if (paths_directory_.empty() || written.empty() || fs::path(written).is_absolute()) return written;
  const fs::path candidate = fs::path(paths_directory_) / written;
  struct stat info {};
  if (::lstat(candidate.c_str(), &info) != 0) return written;
  std::error_code error;
  if (fs::equivalent(candidate, fs::path(written), error) && !error) return written;  // the same file
  return candidate.lexically_normal().string();
}

std::string JsonObjectReader::path_or(std::string_view key, std::string fallback) {
  if (!has(key)) return fallback;
  return path_in_file(string(key));
}

void JsonObjectReader::finish() const {
  for (const auto& [key, unused] : object_.items()) {
    if (!seen_.contains(key)) fail(key, "unknown key");
  }
}

}  // namespace sideslip
