#include "used_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "sideslip/eval/run_config.hpp"

#include "sideslip/formats/data_files.hpp"

namespace sideslip::cli {

std::string used_files_line(std::string_view prefix, const std::string& vehicle, bool vehicle_is_default,
                            const std::optional<std::string>& config) {
  return fmt::format("{}: vehicle {}{}, {}\n", prefix, shown_path(vehicle), vehicle_is_default ? " (the default)" : "",
                     config ? "config " + shown_path(*config) : std::string("no config (built-in defaults)"));
}

std::string vehicle_note(bool from_flag, const std::string& vehicle_path, const std::optional<std::string>& config) {
  if (from_flag) return "";
  if (vehicle_path == RunConfig{}.vehicle_path)
    return "the built-in default; --vehicle or the config's 'vehicle' names another";
  if (!config || std::filesystem::path(vehicle_path).is_absolute()) return "";
  return fmt::format("named by the config, not beside it ({})",
                     shown_path(std::filesystem::path(*config).parent_path().string()));
}

std::string sweep_used_files_line(const std::string& config, const std::vector<std::string>& vehicles) {
  std::vector<std::string> shown;
  for (const std::string& v : vehicles) {
    const std::string s = shown_path(v);
    if (std::find(shown.begin(), shown.end(), s) == shown.end()) shown.push_back(s);
  }
  return fmt::format("sweep: config {}, vehicle{} {}\n", shown_path(config), shown.size() == 1 ? "" : "s",
                     fmt::join(shown, ", "));
}

}  // namespace sideslip::cli
