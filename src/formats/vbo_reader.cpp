#include "sideslip/formats/vbo_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <vector>

#include "sideslip/error.hpp"
#include "sideslip/formats/ascii_case.hpp"
#include "sideslip/formats/message_text.hpp"
#include "sideslip/formats/number_text.hpp"
#include "sideslip/formats/text_encoding.hpp"
#include "sideslip/formats/text_lines.hpp"

namespace sideslip {
namespace {

constexpr std::uint64_t kSecondsPerDay = 86400;
// A VBOX clock that falls back by more than half a day has passed midnight; a smaller step back is a
// broken log and is left for the "time not strictly increasing" check to report with its line.
constexpr std::uint64_t kMidnightJumpS = 43200;

bool is_blank_char(char c) { return c == ' ' || c == '\t'; }

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (is_blank_char(s.front()) || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (is_blank_char(s.back()) || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// "[Column Names]" → "column names"; "" when the line is not a section name.
std::string section_name(std::string_view line) {
  const std::string_view t = trimmed(line);
  if (t.size() < 2 || t.front() != '[' || t.back() != ']') return "";
  return ascii_lower(t.substr(1, t.size() - 2));
}

struct NumberedLine {
  std::string_view text;
  std::size_t number;
};

bool all_digits(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

bool looks_like_vbo(std::string_view text) {
  LineReader lines(without_utf8_bom(text));
  std::string_view line;
  while (lines.next(line)) {
    const std::string_view t = trimmed(line);
    if (t.empty()) continue;
    return istarts_with(t, "File created") || !section_name(t).empty();
  }
  return false;
}

namespace {

// A VBOX clock reading: whole seconds since midnight and the decimal digits after the point.
struct ClockReading {
  std::uint64_t whole_s;
  std::string_view fraction_digits;
};

std::optional<ClockReading> read_clock(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const std::size_t dot = text.find('.');
  const std::string_view whole = text.substr(0, dot);
  const std::string_view fraction = dot == std::string_view::npos ? std::string_view{} : text.substr(dot + 1);
  if (whole.empty() || whole.size() > 6 || !all_digits(whole) || !all_digits(fraction)) return std::nullopt;
  unsigned hhmmss = 0;
  std::from_chars(whole.data(), whole.data() + whole.size(), hhmmss);
  const unsigned hours = hhmmss / 10000, minutes = hhmmss / 100 % 100, seconds = hhmmss % 100;
  if (hours >= 24 || minutes >= 60 || seconds >= 60) return std::nullopt;
  return ClockReading{hours * 3600u + minutes * 60u + seconds, fraction};
}

// whole_s + 0.fraction as one correctly rounded conversion of the decimal "whole_s.fraction": the same
// double a CSV reader gets from the text "39197.850".
double decimal_seconds(std::uint64_t whole_s, std::string_view fraction_digits) {
  char buffer[96];
  char* p = std::to_chars(buffer, buffer + 24, whole_s).ptr;
  const std::size_t digits = std::min<std::size_t>(fraction_digits.size(), 64);
  if (digits > 0) {
    *p++ = '.';
    p = std::copy_n(fraction_digits.data(), digits, p);
  }
  double value = 0.0;
  std::from_chars(buffer, p, value);
  return value;
}

}  // namespace

std::optional<double> vbo_time_to_seconds(std::string_view text) {
  const auto clock = read_clock(text);
  if (!clock) return std::nullopt;
  return decimal_seconds(clock->whole_s, clock->fraction_digits);
}

ManeuverTable parse_vbo(std::string_view text, const std::string& source) {
  text = utf8_text_of(text, source);

  // Every section before [data] (kept as lines); [data] runs to the end of the file.
  std::vector<NumberedLine> header, units, column_names;
  std::size_t header_line = 0, units_line = 0, column_names_line = 0, data_line = 0, last_line = 0;
  std::vector<NumberedLine>* current = nullptr;
  LineReader lines(text);
  std::string_view line;
  while (lines.next(line)) {
    last_line = lines.number();
    const std::string name = section_name(line);
    if (name.empty()) {
      if (current != nullptr) current->push_back({line, lines.number()});
      continue;
    }
    current = nullptr;
    if (name == "header") {
      current = &header, header_line = lines.number();
    } else if (name == "channel units") {
      current = &units, units_line = lines.number();
    } else if (name == "column names") {
      current = &column_names, column_names_line = lines.number();
    } else if (name == "data") {
      data_line = lines.number();
      break;
    }
  }
  if (data_line == 0) {
    throw InputError(fmt::format("{}:{}: missing section [data] (end of file)", source, last_line));
  }
  const auto require = [&](std::size_t line_number, std::string_view section) {
    if (line_number == 0) {
      throw InputError(fmt::format("{}:{}: missing section [{}] before [data]", source, data_line, section));
    }
  };
  require(header_line, "header");
  require(column_names_line, "column names");

  ManeuverTable table;
  table.source = source;
  // [column names]: the first non-blank line of the section, names separated by spaces.
  const auto names_it = std::find_if(column_names.begin(), column_names.end(),
                                     [](const NumberedLine& l) { return !trimmed(l.text).empty(); });
  if (names_it == column_names.end()) {
    throw InputError(fmt::format("{}:{}: section [column names] is empty", source, column_names_line));
  }
  {
    const std::string_view names_text = names_it->text;
    std::size_t i = 0;
    while (i < names_text.size()) {
      while (i < names_text.size() && (is_blank_char(names_text[i]) || names_text[i] == '\r')) ++i;
      if (i >= names_text.size()) break;
      const std::size_t start = i;
      while (i < names_text.size() && !is_blank_char(names_text[i]) && names_text[i] != '\r') ++i;
      table.names.push_back(utf8_from_utf8_or_latin1(names_text.substr(start, i - start)));
      if (table.find(table.names.back()) != table.names.size() - 1) {
        throw InputError(fmt::format("{}:{}:{}: duplicate column name '{}'", source, names_it->number,
                                     start + 1, quoted_for_message(table.names.back())));
      }
    }
  }
  const std::size_t width = table.names.size();

  // [header]: one description per channel (trailing blank lines are the section separator).
  std::size_t header_count = header.size();
  while (header_count > 0 && trimmed(header[header_count - 1].text).empty()) --header_count;
  if (header_count != width) {
    throw InputError(fmt::format("{}:{}: section [header] lists {} channels, [column names] (line {}) {}",
                                 source, header_line, header_count, names_it->number, width));
  }
  // [channel units]: aligned with [header] when it has a line (blank or not) for every channel; the
  // lines after those must be blank. Each unit is located by its own line, so a misaligned section is
  // reported where a unit lands on a signal of another kind. Racelogic's own files may list units for
  // the module channels only: then the alignment is unknown and no unit is used, never silently (issue
  // 27: a section one line short was skipped, and m/s² read as g): a consistency warning names its lines.
  table.units_name = "section [channel units]";
  if (units.size() >= width) {
    for (std::size_t i = width; i < units.size(); ++i) {
      if (!trimmed(units[i].text).empty()) {
        throw InputError(fmt::format("{}:{}: section [channel units] has more lines than [header] ({})",
                                     source, units[i].number, width));
      }
    }
    for (std::size_t i = 0; i < width; ++i) {
      const std::string_view text = units[i].text;
      table.units.push_back(utf8_from_utf8_or_latin1(trimmed(text)));
      table.unit_lines.push_back(units[i].number);
      table.unit_columns.push_back(std::min(text.find_first_not_of(" \t"), text.size()) + 1);
    }
  } else if (std::any_of(units.begin(), units.end(),
                         [](const NumberedLine& l) { return !trimmed(l.text).empty(); })) {
    table.reader_findings.push_back(fmt::format(
        "line {}: section [channel units] has {} lines for the {} channels of [header] (line {}), so which "
        "unit is whose is unknown and none is used (the column map's units are): if a line is missing, add "
        "it (a blank line for a channel without a unit)",
        units_line, units.size(), width, header_line));
  }
  const std::size_t time_column = table.find("time");
  if (time_column != ManeuverTable::npos && !table.units.empty())
    table.units[time_column].assign(1, 's');  // "s" (assign: GCC 12 -Wrestrict false positive)

  // [data]: space-separated values, one row per non-blank line.
  table.columns.assign(width, {});
  const std::string_view data = lines.rest();
  const std::size_t expected_rows = static_cast<std::size_t>(std::count(data.begin(), data.end(), '\n')) + 1;
  for (auto& column : table.columns) column.reserve(expected_rows);
  table.line_of_row.reserve(expected_rows);
  std::uint64_t day_offset_s = 0, previous_whole_s = 0;
  std::string_view row;
  while (lines.next(row)) {
    const std::size_t line_number = lines.number();
    std::size_t c = 0, i = 0;
    while (true) {
      while (i < row.size() && is_blank_char(row[i])) ++i;
      if (i >= row.size()) break;
      const std::size_t start = i;
      while (i < row.size() && !is_blank_char(row[i])) ++i;
      if (c >= width) {
        ++c;
        continue;  // counted for the message below
      }
      const std::string_view cell = row.substr(start, i - start);
      double value = 0.0;
      if (c == time_column) {
        const auto clock = read_clock(cell);
        if (!clock) {
          throw InputError(fmt::format("{}:{}:{}: not a VBOX time (UTC hhmmss.ss): '{}' (column '{}')",
                                       source, line_number, start + 1, quoted_for_message(cell),
                                       quoted_for_message(table.names[c])));
        }
        // Unwrap across midnight in whole seconds (exact): a clock that falls back by more than half a
        // day has passed midnight.
        std::uint64_t whole_s = clock->whole_s + day_offset_s;
        if (whole_s + kMidnightJumpS < previous_whole_s) {
          day_offset_s += kSecondsPerDay;
          whole_s += kSecondsPerDay;
        }
        previous_whole_s = whole_s;
        value = decimal_seconds(whole_s, clock->fraction_digits);
      } else {
        if (const NumberStatus status = parse_number(cell, value); status != NumberStatus::kOk) {
          throw InputError(fmt::format("{}:{}:{}: {}: '{}' (column '{}')", source, line_number, start + 1,
                                       number_problem(status), quoted_for_message(cell),
                                       quoted_for_message(table.names[c])));
        }
      }
      table.columns[c].push_back(value);
      ++c;
    }
    if (c == 0) continue;  // blank line
    if (c != width) {
      throw InputError(fmt::format("{}:{}: wrong number of values: {}, [column names] has {}", source,
                                   line_number, c, width));
    }
    table.line_of_row.push_back(line_number);
  }
  if (table.rows() == 0) {
    throw InputError(fmt::format("{}:{}: section [data] has no rows", source, data_line));
  }
  return table;
}

}  // namespace sideslip
