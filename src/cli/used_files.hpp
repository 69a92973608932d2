#pragma once
// The first log line of a command (stderr): the vehicle file(s) and the config it actually reads, as
// resolved (formats/data_files.hpp shown_path: relative to the current directory, or the absolute path
// in a data directory), so that a file of the same name in the current directory, in
// $SIDESLIP_DATA_DIR or in the installed data is never taken for another (docs/paths.md).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sideslip::cli {

// "PREFIX: vehicle configs/vehicles/v.json (the default), config /abs/c.json\n"; "no config (built-in defaults)"
// without a config. `vehicle_is_default`: the built-in default path, neither --vehicle nor the config's.
std::string used_files_line(std::string_view prefix, const std::string& vehicle, bool vehicle_is_default,
                            const std::optional<std::string>& config);

// The note of a missing vehicle file: "the built-in default; …" when nobody named it, "named by the
// config, not beside it (DIR)" when the config did; empty for --vehicle.
std::string vehicle_note(bool from_flag, const std::string& vehicle_path, const std::optional<std::string>& config);

// "sweep: config /abs/s.json, vehicle /abs/v.json\n" ("vehicles A, B" when the cases use several).
std::string sweep_used_files_line(const std::string& config, const std::vector<std::string>& vehicles);

}  // namespace sideslip::cli
