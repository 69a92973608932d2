#include "sideslip/formats/maneuver_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <unordered_set>
#include <utility>
#include <vector>

#include "sideslip/error.hpp"
#include "sideslip/formats/ascii_case.hpp"
#include "sideslip/formats/data_files.hpp"
#include "sideslip/formats/message_text.hpp"
#include "sideslip/formats/number_text.hpp"
#include "sideslip/formats/text_lines.hpp"
#include "sideslip/formats/trace_from_table.hpp"
#include "sideslip/formats/vbo_reader.hpp"

namespace sideslip {
namespace {

struct Cell {
  std::string text;    // trimmed, quotes removed ("" inside quotes is one ")
  std::size_t column;  // 1-based character column of the cell's first character
};

bool is_space(char c) { return c == ' ' || c == '\t'; }

// Splits one line at `separator` (',', ';' or a tab), trimming blanks around each cell (a tab is a
// blank unless it separates). A cell may be quoted as in RFC 4180: "a, b" is one cell holding a
// comma, "" inside quotes is a quote.
std::vector<Cell> split_cells(std::string_view line, char separator = ',') {
  const auto blank = [separator](char c) { return c == ' ' || (c == '\t' && separator != '\t'); };
  std::vector<Cell> cells;
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && blank(line[i])) ++i;
    Cell cell{{}, i + 1};
    if (i < line.size() && line[i] == '"') {
      std::size_t j = i + 1;
      bool closed = false;
      for (; j < line.size(); ++j) {
        if (line[j] != '"') {
          cell.text += line[j];
        } else if (j + 1 < line.size() && line[j + 1] == '"') {
          cell.text += '"';
          ++j;
        } else {
          closed = true;
          ++j;
          break;
        }
      }
      // An unclosed quote keeps the cell as written; it fails as "not a number" where it matters.
      if (!closed) cell.text = std::string(line.substr(i));
      i = j;
      while (i < line.size() && line[i] != separator) cell.text += line[i++];  // after the closing quote
      while (!cell.text.empty() && blank(cell.text.back())) cell.text.pop_back();
    } else {
      const std::size_t end = std::min(line.find(separator, i), line.size());
      std::size_t e = end;
      while (e > i && blank(line[e - 1])) --e;
      cell.text = std::string(line.substr(i, e - i));
      i = end;
    }
    cells.push_back(std::move(cell));
    if (i >= line.size()) break;
    ++i;  // the separator
  }
  return cells;
}

// The decimal mark of a number cell in a ';' or tab file: '.', ',' (Excel in many European
// locales), or none (an integer, or a cell that is not a number).
enum class DecimalMark { kNone, kPoint, kComma };

// A cell of a ';' or tab file: "0,04" is 0.04 (one comma, no point); "0.04" is 0.04 too. A cell that
// would be a number but holds more than one mark ("1,234,5", "1.234,5", "1.000.000": digit grouping,
// which this reader does not guess) is ambiguous.
NumberStatus parse_localized_number(std::string_view text, double& value, DecimalMark& mark) {
  mark = DecimalMark::kNone;
  std::size_t commas = 0, points = 0;
  for (const char c : text) {
    commas += c == ',';
    points += c == '.';
  }
  if (commas + points > 1) {
    const bool numeric_characters = std::all_of(text.begin(), text.end(), [](char c) {
      return (c >= '0' && c <= '9') || c == ',' || c == '.' || c == '+' || c == '-' || c == 'e' || c == 'E';
    });
    const bool any_digit = std::any_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    return numeric_characters && any_digit ? NumberStatus::kAmbiguous : NumberStatus::kNotANumber;
  }
  if (commas == 0) {
    const NumberStatus status = parse_number(text, value);
    if (points > 0 && status != NumberStatus::kNotANumber) mark = DecimalMark::kPoint;
    return status;
  }
  // The same text with a point, on the stack for any real number (a long cell goes to the heap).
  char buffer[64];
  std::string long_cell;
  char* with_point = buffer;
  if (text.size() > sizeof buffer) {
    long_cell.assign(text);
    with_point = long_cell.data();
  } else {
    std::copy(text.begin(), text.end(), buffer);
  }
  with_point[text.find(',')] = '.';
  const NumberStatus status = parse_number(std::string_view(with_point, text.size()), value);
  if (status != NumberStatus::kNotANumber) mark = DecimalMark::kComma;
  return status;
}

struct Line {
  std::string_view text;
  std::size_t number;  // 1-based
};

// The lines that hold more than blanks (formats/text_lines.hpp: LF, CR-LF or CR line ends).
std::vector<Line> non_blank_lines(std::string_view text) {
  std::vector<Line> lines;
  LineReader reader(text);
  std::string_view line;
  while (reader.next(line)) {
    if (!std::all_of(line.begin(), line.end(), is_space)) lines.push_back({line, reader.number()});
  }
  return lines;
}

// The separator is the header's: ',' when it holds a comma outside quotes (a tab there is a
// blank), else ';' when it holds one, else a tab; a header of one name is a comma file.
char separator_of(const Line& header) {
  if (split_cells(header.text, ',').size() > 1) return ',';
  if (header.text.find(';') != std::string_view::npos) return ';';
  if (header.text.find('\t') != std::string_view::npos) return '\t';
  return ',';
}

const char* mark_name(DecimalMark mark) { return mark == DecimalMark::kComma ? "','" : "'.'"; }

}  // namespace

ManeuverTable parse_maneuver_csv(std::string_view text, const std::string& source, const ColumnMap* map) {
  std::vector<Line> lines = non_blank_lines(utf8_text_of(text, source));
  // Comment lines above the header (a logger's preamble: "# VBOX export ...") are skipped.
  std::size_t header_at = 0;
  while (header_at < lines.size() &&
         lines[header_at].text.find_first_not_of(" \t") != std::string_view::npos &&
         lines[header_at].text[lines[header_at].text.find_first_not_of(" \t")] == '#')
    ++header_at;
  lines.erase(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(header_at));
  if (lines.empty()) throw InputError(fmt::format("{}: empty file (expected a header line)", source));

  ManeuverTable table;
  table.source = source;
  const Line& header = lines.front();
  // A ';' or tab file may write its decimals with ',' (one mark for the whole file); a ',' file with '.'.
  const char separator = separator_of(header);
  const bool localized = separator != ',';
  DecimalMark file_mark = DecimalMark::kNone;
  std::size_t mark_line = 0, mark_column = 0;
  const auto parse_cell = [&](const Cell& cell, std::size_t line, const std::string& name, double& value) {
    if (!localized) return parse_number(cell.text, value);
    DecimalMark mark = DecimalMark::kNone;
    const NumberStatus status = parse_localized_number(cell.text, value, mark);
    if (mark == DecimalMark::kNone || mark == file_mark) return status;
    if (file_mark != DecimalMark::kNone) {
      throw InputError(fmt::format(
          "{}:{}:{}: decimal mark {} in '{}' (column '{}'), but the file's first decimal number (line {}, "
          "column {}) uses {}: a file must use one decimal mark",
          source, line, cell.column, mark_name(mark), quoted_for_message(cell.text), quoted_for_message(name),
          mark_line, mark_column, mark_name(file_mark)));
    }
    file_mark = mark;
    mark_line = line;
    mark_column = cell.column;
    return status;
  };
  const std::vector<Cell> header_cells = split_cells(header.text, separator);
  // Hashed, so that a header of 200 000 names is read in linear time (tests/bench/).
  std::unordered_set<std::string> seen;
  seen.reserve(header_cells.size());
  for (const Cell& cell : header_cells) {
    if (cell.text.empty()) {
      throw InputError(
          fmt::format("{}:{}:{}: empty column name in the header", source, header.number, cell.column));
    }
    if (!seen.insert(ascii_lower(cell.text)).second) {
      throw InputError(fmt::format("{}:{}:{}: duplicate column name '{}'", source, header.number, cell.column,
                                   quoted_for_message(cell.text)));
    }
    table.names.push_back(cell.text);
  }
  const std::size_t width = table.names.size();
  table.columns.assign(width, {});
  table.cell_errors.assign(width, {});
  // With the column map known, only its columns are stored: another column costs a scan (its cells are
  // counted, never parsed or kept), so 10⁶ unused columns do not cost 8 bytes a cell (issue 27).
  std::vector<bool> stored(width, true);
  if (map != nullptr)
    for (std::size_t c = 0; c < width; ++c) stored[c] = is_mapped_column(*map, table.names[c]);

  std::size_t first_data = 1;
  if (lines.size() > 1) {
    // A units row: header-like, no cell a number (CarSim writes "s, km/h, ..."), except `1`, the unit
    // of a dimensionless channel (a ratio, a count) when another cell is a known unit: "s, km/h, 1"
    // was read as data and failed on its 's'. A row with a single bad cell among numbers is a data row
    // and fails below with that cell's position.
    const std::vector<Cell> cells = split_cells(lines[1].text, separator);
    bool any_number = false, numbers_all_one = true, any_known_unit = false;
    for (const Cell& cell : cells) {
      double unused = 0.0;
      DecimalMark unused_mark = DecimalMark::kNone;
      const NumberStatus status = localized ? parse_localized_number(cell.text, unused, unused_mark)
                                            : parse_number(cell.text, unused);
      if (status != NumberStatus::kNotANumber) {
        any_number = true;
        numbers_all_one = numbers_all_one && cell.text == "1";
      } else {
        any_known_unit = any_known_unit || find_unit(cell.text).has_value();
      }
    }
    const bool units_row = !any_number || (numbers_all_one && any_known_unit);
    if (units_row && !cells.front().text.empty()) {
      // A header-like line with more cells than the header and no unit in it is the real header under
      // a preamble line (a logger's "Export of 12/12/2026" above it, not a '#' comment): the preamble
      // was taken for the header, and the header was called a units row.
      if (cells.size() > width && !any_known_unit) {
        throw InputError(fmt::format(
            "{}:{}: line {} has {} cells but line {}, read as the header, has {} ('{}'): is line {} a "
            "preamble above the header? start it with '#' (comment lines above the header are skipped) or "
            "remove it",
            source, header.number, lines[1].number, cells.size(), header.number, width,
            quoted_for_message(header.text), header.number));
      }
      if (cells.size() != width) {
        throw InputError(fmt::format("{}:{}: units row has {} cells, the header has {}", source,
                                     lines[1].number, cells.size(), width));
      }
      for (const Cell& cell : cells) {
        table.units.push_back(cell.text);
        table.unit_columns.push_back(cell.column);
        table.unit_lines.push_back(lines[1].number);
      }
      first_data = 2;
    }
  }
  // A required column the file lacks is reported from the header, before any row is read.
  if (map != nullptr) require_mapped_columns(table, *map);
  if (lines.size() <= first_data) {
    throw InputError(fmt::format("{}:{}: header only, no data rows", source, lines.back().number));
  }

  for (std::size_t c = 0; c < width; ++c)
    if (stored[c]) table.columns[c].reserve(lines.size() - first_data);
  table.line_of_row.reserve(lines.size() - first_data);
  for (std::size_t i = first_data; i < lines.size(); ++i) {
    const Line& line = lines[i];
    const std::vector<Cell> cells = split_cells(line.text, separator);
    if (cells.size() != width) {
      throw InputError(fmt::format("{}:{}: ragged row: {} cells, the header has {}", source, line.number,
                                   cells.size(), width));
    }
    for (std::size_t c = 0; c < width; ++c) {
      // One locale a file: a ';'/tab file's marks are checked in every column, so those are parsed.
      if (!stored[c] && !localized) continue;
      double value = 0.0;
      const NumberStatus status = parse_cell(cells[c], line.number, table.names[c], value);
      // A bad cell is an error only if the column is used (trace_from_table): the first one of each
      // column is kept, its value is NaN.
      if (status != NumberStatus::kOk && table.cell_errors[c].empty()) {
        table.cell_errors[c] = fmt::format(
            "{}:{}:{}: {}: '{}' (column '{}')", source, line.number, cells[c].column, number_problem(status),
            quoted_for_message(cells[c].text), quoted_for_message(table.names[c]));
      }
      if (stored[c]) table.columns[c].push_back(status == NumberStatus::kOk ? value : std::nan(""));
    }
    table.line_of_row.push_back(line.number);
  }
  return table;
}

ManeuverTable read_maneuver_table(const std::string& path, std::uint64_t max_bytes, const ColumnMap* map) {
  const InputFile file = read_input_file(path, max_bytes);
  // A VBOX log is recognised by its content (formats/vbo_reader.hpp), whatever the file is called.
  if (looks_like_vbo(file.text)) return parse_vbo(file.text, file.path);
  return parse_maneuver_csv(file.text, file.path, map);
}

Trace read_maneuver_file(const std::string& path, const ColumnMap& map, const VehicleParams& vehicle,
                         const InputLimits& limits, std::vector<TimeGap>* accepted_gaps) {
  return trace_from_table(read_maneuver_table(path, limits.max_log_bytes, &map), map, vehicle, limits,
                          accepted_gaps);
}

}  // namespace sideslip
