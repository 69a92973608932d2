#pragma once
// Reading maneuver files (docs/formats.md#maneuver-csv): CarSim-style CSV → ManeuverTable (file
// units, every error with file:line:column); a VBOX .vbo log likewise (formats/vbo_reader.hpp); then
// → Trace (SI units, converted once at the edge: formats/trace_from_table.hpp).
#include <string>
#include <string_view>
#include <vector>

#include "sideslip/formats/column_map.hpp"
#include "sideslip/formats/input_limits.hpp"
#include "sideslip/formats/maneuver_table.hpp"
#include "sideslip/formats/trace_from_table.hpp"
#include "sideslip/signals.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip {

// Parses CSV text: comment lines ('#') above the header, one header line of names, an optional units
// row (the second line, when none of its cells is a number), then numeric rows. Commas separate cells
// (RFC 4180 quotes may hold one), spaces around them are ignored, blank lines and LF, CR-LF or CR line
// ends are accepted. Throws InputError naming `source`, line and column for: empty file, header only,
// a header separated by ';' or tabs, empty or duplicate column name, ragged row. A cell that is not a
// finite number is recorded in ManeuverTable::cell_errors (an error only for a mapped column).
// With `map`, only the columns it names are stored (the others are counted, so a ragged row is still
// an error) and a required column it names but the header lacks is reported before any row is read.
ManeuverTable parse_maneuver_csv(std::string_view text, const std::string& source,
                                 const ColumnMap* map = nullptr);
// Reads a file (at most `max_bytes`) and parses it, as a VBOX .vbo log when its content is one
// (formats/vbo_reader.hpp), else as CSV; an unreadable file is an InputError.
ManeuverTable read_maneuver_table(const std::string& path, std::uint64_t max_bytes = kDefaultMaxLogBytes,
                                  const ColumnMap* map = nullptr);

// read_maneuver_table + trace_from_table.
Trace read_maneuver_file(const std::string& path, const ColumnMap& map, const VehicleParams& vehicle,
                         const InputLimits& limits = {}, std::vector<TimeGap>* accepted_gaps = nullptr);

}  // namespace sideslip
