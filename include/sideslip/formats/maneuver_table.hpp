#pragma once
// A maneuver file as columns: names as in the header, values in the file's own units (CarSim: km/h,
// g, deg, deg/s, rpm). The CSV reader fills one from text; a simulation's file form is one
// (sim/simulation_table.hpp) and the writer prints it; trace_from_table() (formats/trace_from_table.hpp)
// converts one to a SI Trace.
#include <cstddef>
#include <string>
#include <vector>

namespace sideslip {

struct ManeuverTable {
  std::string source;                     // file name for messages
  std::vector<std::string> names;         // header, first is "Time"
  std::vector<std::string> units;         // optional units row (empty when absent)
  std::vector<std::size_t> unit_columns;  // 1-based character column of each units-row entry
  std::vector<std::size_t> unit_lines;    // 1-based file line of each units entry (a VBO has one a line)
  std::string units_name = "units row";   // what holds the units, for messages
  // What the reader noticed but could read past, for the log's consistency warnings
  // (truth/log_consistency.hpp; an error with input.consistency: strict), without the file's name.
  std::vector<std::string> reader_findings;
  std::vector<std::vector<double>> columns;  // columns[c][row]; empty for a column the reader skipped
  std::vector<std::size_t> line_of_row;      // 1-based file line of each row, for messages (may be empty)
  // Per column: the message of its first cell that is not a finite number ("" when clean; the cell
  // reads as NaN). Only columns the column map uses must be clean (may be empty: all clean).
  std::vector<std::string> cell_errors;

  std::size_t rows() const {
    if (!line_of_row.empty()) return line_of_row.size();  // a read file (some columns may be skipped)
    return columns.empty() ? 0 : columns.front().size();
  }
  // Index of a column by case-insensitive name, or npos.
  std::size_t find(std::string_view name) const;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

}  // namespace sideslip
