#include "sideslip/reports/sweep_manifest.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sideslip/error.hpp"

namespace sideslip {
namespace {

std::optional<std::string> read_whole(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string hex(std::uint64_t h) { return fmt::format("{:016x}", h); }

}  // namespace

namespace {

constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;

std::uint64_t fnv1a64_update(std::uint64_t h, std::string_view bytes) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) { return fnv1a64_update(kFnvOffsetBasis, bytes); }

std::uint64_t fnv1a64_of_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read the file to record its hash", path));
  std::uint64_t h = kFnvOffsetBasis;
  std::string block(1 << 16, '\0');
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    h = fnv1a64_update(h, std::string_view(block.data(), static_cast<std::size_t>(in.gcount())));
  }
  if (in.bad()) throw InputError(fmt::format("{}: read error while recording its hash", path));
  return h;
}

std::string fnv1a64_hex(std::uint64_t hash) { return hex(hash); }

std::string format_sweep_manifest(const std::vector<std::pair<std::string, std::string_view>>& files) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& [name, content] : files)
    list.push_back({{"name", name}, {"bytes", content.size()}, {"fnv1a64", hex(fnv1a64(content))}});
  nlohmann::ordered_json j;
  j["format"] = "sideslip sweep output set 1";
  j["files"] = std::move(list);
  return j.dump(2) + "\n";
}

std::optional<std::string> check_sweep_manifest(const std::string& dir) {
  const std::filesystem::path base(dir);
  const std::optional<std::string> text = read_whole(base / kSweepManifestName);
  if (!text) return fmt::format("no {}: the set is incomplete (an interrupted write)", kSweepManifestName);
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("files") || !j["files"].is_array())
    return fmt::format("{}: not a sweep manifest", kSweepManifestName);
  for (const nlohmann::json& f : j["files"]) {
    if (!f.is_object() || !f.contains("name") || !f["name"].is_string() || !f.contains("bytes") ||
        !f["bytes"].is_number_unsigned() || !f.contains("fnv1a64") || !f["fnv1a64"].is_string())
      return fmt::format("{}: malformed file entry", kSweepManifestName);
    const std::string name = f["name"].get<std::string>();
    const std::optional<std::string> content = read_whole(base / name);
    if (!content) return fmt::format("{}: named by the manifest but missing", name);
    if (content->size() != f["bytes"].get<std::uint64_t>())
      return fmt::format("{}: {} bytes, the manifest says {}", name, content->size(),
                         f["bytes"].get<std::uint64_t>());
    if (hex(fnv1a64(*content)) != f["fnv1a64"].get<std::string>())
      return fmt::format("{}: its hash is not the manifest's (a file of another set)", name);
  }
  return std::nullopt;
}

}  // namespace sideslip
