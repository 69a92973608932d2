#include "used_files.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "sideslip/formats/data_files.hpp"

namespace sideslip::cli {

std::string used_files_line(std::string_view prefix, const std::string& vehicle, bool vehicle_is_default,
                            const std::optional<std::string>& config) {
  return fmt::format("{}: vehicle {}{}, {}\n", prefix, shown_path(vehicle), vehicle_is_default ? " (the default)" : "",
                     config ? "config " + shown_path(*config) : std::string("no config (built-in defaults)"));
}

std::string default_vehicle_note(bool vehicle_is_default) {
  return vehicle_is_default ? "the built-in default; --vehicle or the config's 'vehicle' names another" : "";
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
