// `sideslip inspect LOG [--config C.json] [-o DRAFT.json]`: what the tool makes of a log
// (docs/cli.md#sideslip-inspect): its columns, its time base, the column map that would be used and what
// it lacks, guesses for the rest (signal_guesses.hpp), and a draft "columns" block to edit.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "console.hpp"
#include "member_flag.hpp"
#include "sideslip/config/run_config_json.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/enum_names.hpp"
#include "sideslip/error.hpp"
#include "sideslip/formats/atomic_file.hpp"
#include "sideslip/formats/data_files.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "sideslip/formats/maneuver_csv.hpp"
#include "sideslip/formats/vbo_reader.hpp"
#include "signal_guesses.hpp"
#include "used_files.hpp"

namespace sideslip::cli {
namespace {

struct InspectOptions {
  std::string file;
  std::optional<std::string> config;
  std::optional<std::string> vehicle;
  std::optional<std::string> draft;
  std::string format = "table";
};

struct ColumnSummary {
  std::string name, unit;  // unit "" when neither the units row nor the name says
  std::size_t finite = 0;
  double min = NAN, max = NAN;
  double updates_per_s = NAN;  // value changes per second of the time span (a held signal updates less)
};

// The time base: the column, its span and steps (in seconds), holes, repeated and backward stamps.
struct TimeBase {
  std::string column, unit;
  double start_s = NAN, end_s = NAN, median_step_s = NAN;
  std::vector<std::size_t> hole_lines, duplicate_lines, backward_lines;  // file lines (after the step)
};

enum class MapStatus { kFound, kUnitGuessed, kMissingRequired, kMissing, kDisabled, kGuessed };

constexpr EnumName<MapStatus> kMapStatusNames[] = {
    {"found", MapStatus::kFound},
    {"found, unit guessed", MapStatus::kUnitGuessed},
    {"MISSING (required)", MapStatus::kMissingRequired},
    {"absent (optional)", MapStatus::kMissing},
    {"disabled", MapStatus::kDisabled},
    {"guessed", MapStatus::kGuessed}};

std::string_view to_string(MapStatus s) { return name_of(kMapStatusNames, s); }

std::size_t file_line(const ManeuverTable& table, std::size_t row) {
  return row < table.line_of_row.size() ? table.line_of_row[row] : row + 2;
}

// The lower median of the positive steps (robust to the holes and repeats themselves).
double median_positive_step(const std::vector<double>& t) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] > t[i - 1]) steps.push_back(t[i] - t[i - 1]);
  if (steps.empty()) return NAN;
  const auto mid = steps.begin() + static_cast<std::ptrdiff_t>((steps.size() - 1) / 2);
  std::nth_element(steps.begin(), mid, steps.end());
  return *mid;
}

std::optional<TimeBase> time_base(const ManeuverTable& table, std::size_t column, const std::string& unit,
                                  const InputLimits& limits) {
  const auto u = find_unit(unit);
  if (column == ManeuverTable::npos || !u || u->quantity != Quantity::kTime) return std::nullopt;
  std::vector<double> t = table.columns[column];
  for (double& v : t) v *= u->to_si;
  TimeBase base;
  base.column = table.names[column];
  base.unit = u->name;
  if (t.empty()) return base;
  base.start_s = t.front();
  base.end_s = t.back();
  base.median_step_s = median_positive_step(t);
  // A hole as trace_from_table sees it (formats/maneuver_csv.cpp): a step over max_time_gap_samples ×
  // the median step.
  const double hole_s = limits.max_time_gap_samples * base.median_step_s;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double step = t[i] - t[i - 1];
    if (step == 0.0) base.duplicate_lines.push_back(file_line(table, i));
    if (step < 0.0) base.backward_lines.push_back(file_line(table, i));
    if (step > hole_s) base.hole_lines.push_back(file_line(table, i));
  }
  return base;
}

std::vector<ColumnSummary> summarize_columns(const ManeuverTable& table,
                                             const std::optional<TimeBase>& base) {
  const double span_s = base ? base->end_s - base->start_s : NAN;
  std::vector<ColumnSummary> out;
  for (std::size_t c = 0; c < table.names.size(); ++c) {
    ColumnSummary s;
    s.name = table.names[c];
    s.unit = unit_of_column(table, c);
    std::size_t changes = 0;
    std::optional<double> last;
    for (const double v : table.columns[c]) {
      if (!std::isfinite(v)) continue;
      s.min = s.finite == 0 ? v : std::min(s.min, v);
      s.max = s.finite == 0 ? v : std::max(s.max, v);
      ++s.finite;
      if (last && v != *last) ++changes;
      last = v;
    }
    if (span_s > 0.0) s.updates_per_s = static_cast<double>(changes) / span_s;
    out.push_back(std::move(s));
  }
  return out;
}

bool is_reference(Signal s) { return s == Signal::kVy || s == Signal::kBeta; }
bool is_steering(Signal s) {
  return s == Signal::kSteerFrontLeft || s == Signal::kSteerFrontRight || s == Signal::kSteeringWheel;
}
bool is_required_alone(Signal s) {
  return s == Signal::kTime || s == Signal::kVx || s == Signal::kYawRate || s == Signal::kAx ||
         s == Signal::kAy;
}

struct MapRow {
  Signal signal;
  ColumnSpec spec;
  MapStatus status;
};

// The map the tool would use, each signal's status in this file, and the draft: found signals kept,
// guesses filled in, absent optional ones disabled, the one-of groups (reference, steering) completed.
struct MapReport {
  std::vector<MapRow> rows;
  std::vector<std::string> missing;  // required signals (or groups) neither found nor guessed
  ColumnMap draft;
};

MapReport map_report(const ManeuverTable& table, const ColumnMap& map,
                     const std::vector<SignalGuess>& guesses) {
  MapReport report{{}, {}, map};
  const auto found = [&](Signal s) {
    return !map[s].column.empty() && table.find(map[s].column) != ManeuverTable::npos;
  };
  const auto guessed = [&](Signal s) -> const SignalGuess* {
    for (const SignalGuess& g : guesses)
      if (g.signal == s) return &g;
    return nullptr;
  };
  const auto known = [&](Signal s) { return found(s) || guessed(s) != nullptr; };
  const bool reference_known = known(Signal::kVy) || known(Signal::kBeta);
  const bool reference_disabled = map[Signal::kVy].column.empty() && map[Signal::kBeta].column.empty();
  const bool steering_known =
      known(Signal::kSteerFrontLeft) || known(Signal::kSteerFrontRight) || known(Signal::kSteeringWheel);
  for (std::size_t i = 0; i < kSignalCount; ++i) {
    const Signal s = static_cast<Signal>(i);
    ColumnSpec& draft = report.draft[s];
    MapStatus status;
    if (map[s].column.empty()) {
      status = MapStatus::kDisabled;
    } else if (found(s)) {
      status = MapStatus::kFound;
      // The units row's unit where it has one (a config's other unit would contradict it).
      const std::string written = unit_of_column(table, table.find(map[s].column));
      if (!written.empty() && unit_fits_signal(s, *find_unit(written))) draft.unit = written;
      if (const SignalGuess* g = guessed(s)) {
        status = MapStatus::kUnitGuessed;
        draft.unit = g->unit;
      }
    } else if (const SignalGuess* g = guessed(s)) {
      status = MapStatus::kGuessed;
      draft = {g->column, g->unit};
    } else {
      const bool required = is_required_alone(s) ||
                            (is_reference(s) && !reference_known && !reference_disabled) ||
                            (is_steering(s) && !steering_known);
      status = required ? MapStatus::kMissingRequired : MapStatus::kMissing;
      if (!required || is_reference(s)) draft = {"", ""};  // a reference-less draft: an estimate-only run
    }
    if (status != MapStatus::kFound && status != MapStatus::kUnitGuessed && status != MapStatus::kGuessed &&
        !is_required_alone(s) && !is_reference(s) && !is_steering(s))
      draft = {"", ""};
    report.rows.push_back({s, map[s], status});
  }
  // The other members of a one-of group are disabled once one is known, so the draft reads one column.
  if (steering_known) {
    for (const Signal s : {Signal::kSteerFrontLeft, Signal::kSteerFrontRight, Signal::kSteeringWheel})
      if (!known(s)) report.draft[s] = {"", ""};
  }
  if (reference_known) {
    for (const Signal s : {Signal::kVy, Signal::kBeta})
      if (!known(s)) report.draft[s] = {"", ""};
  }
  for (const Signal s : {Signal::kTime, Signal::kVx, Signal::kYawRate, Signal::kAx, Signal::kAy})
    if (!known(s)) report.missing.push_back(fmt::format("{} ('{}')", signal_key(s), map[s].column));
  if (!steering_known) {
    report.missing.push_back(
        fmt::format("steering: steer_front_left/right ('{}'/'{}') or steering_wheel ('{}')",
                    map[Signal::kSteerFrontLeft].column, map[Signal::kSteerFrontRight].column,
                    map[Signal::kSteeringWheel].column));
  }
  return report;
}

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "-"; }

std::string lines_text(const std::vector<std::size_t>& lines) {
  if (lines.empty()) return "none";
  std::vector<std::size_t> shown(
      lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(lines.size(), 5)));
  return fmt::format("{} (line {}{})", lines.size(), fmt::join(shown, ", "),
                     lines.size() > shown.size() ? ", ..." : "");
}

struct Inspection {
  std::string file, map_source, format;
  std::size_t rows = 0;
  bool units_row = false;
  std::optional<TimeBase> time;
  std::vector<ColumnSummary> columns;
  MapReport map;
  std::vector<SignalGuess> guesses;
};

std::string format_table(const Inspection& in, const std::optional<std::string>& draft) {
  std::string out = fmt::format("{}: {} log, {} columns, {} rows, units {}\n", in.file, in.format,
                                in.columns.size(), in.rows, in.units_row ? "from the file" : "row absent");
  if (in.time) {
    const TimeBase& t = *in.time;
    out += fmt::format("time: column '{}' ({}), {} s to {} s, median step {} s ({} Hz)\n", t.column, t.unit,
                       number(t.start_s), number(t.end_s), number(t.median_step_s),
                       number(1.0 / t.median_step_s));
    out += fmt::format("  holes: {}; duplicated stamps: {}; backward stamps: {}\n", lines_text(t.hole_lines),
                       lines_text(t.duplicate_lines), lines_text(t.backward_lines));
  } else {
    out += "time: no time column found (see the column map below)\n";
  }
  std::size_t width = 6;
  for (const ColumnSummary& c : in.columns) width = std::max(width, c.name.size());
  out += fmt::format("\n{:<{}}  {:<6}  {:>12}  {:>12}  {:>9}\n", "column", width, "unit", "min", "max",
                     "updates/s");
  for (const ColumnSummary& c : in.columns) {
    out += fmt::format("{:<{}}  {:<6}  {:>12}  {:>12}  {:>9}\n", c.name, width, c.unit.empty() ? "-" : c.unit,
                       number(c.min), number(c.max),
                       std::isfinite(c.updates_per_s) ? fmt::format("{:.4g}", c.updates_per_s) : "-");
  }
  const auto spec_text = [](const ColumnSpec& spec) {
    return spec.column.empty() ? std::string("-") : fmt::format("'{}' [{}]", spec.column, spec.unit);
  };
  out += fmt::format("\ncolumn map ({}) and the draft:\n", in.map_source);
  out += fmt::format("  {:<18} {:<26} {:<20} {}\n", "signal", "map", "status", "draft");
  for (std::size_t i = 0; i < in.map.rows.size(); ++i) {
    const MapRow& r = in.map.rows[i];
    out += fmt::format("  {:<18} {:<26} {:<20} {}\n", signal_key(r.signal), spec_text(r.spec),
                       to_string(r.status), spec_text(in.map.draft.specs[i]));
  }
  out += in.map.missing.empty()
             ? "required signals: all found or guessed\n"
             : fmt::format("required signals missing: {}\n", fmt::join(in.map.missing, "; "));
  out += "\nguesses for unmapped signals:\n";
  if (in.guesses.empty()) out += "  none\n";
  for (const SignalGuess& g : in.guesses) {
    out += fmt::format("  {:<18} '{}' [{}]: {}\n", signal_key(g.signal), g.column, g.unit, g.evidence);
  }
  if (draft)
    out += fmt::format("\ndraft column map written to {} (check it, then: sideslip run {} --config {})\n",
                       *draft, in.file, *draft);
  return out;
}

nlohmann::json to_json(const Inspection& in) {
  nlohmann::json j;
  j["file"] = in.file;
  j["format"] = in.format;
  j["rows"] = in.rows;
  nlohmann::json columns = nlohmann::json::array();
  for (const ColumnSummary& c : in.columns) {
    const auto value = [](double v) {
      return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    };
    columns.push_back({{"name", c.name},
                       {"unit", c.unit},
                       {"min", value(c.min)},
                       {"max", value(c.max)},
                       {"updates_per_s", value(c.updates_per_s)}});
  }
  j["columns"] = columns;
  if (in.time) {
    const TimeBase& t = *in.time;
    j["time"] = {{"column", t.column},
                 {"unit", t.unit},
                 {"start_s", t.start_s},
                 {"end_s", t.end_s},
                 {"median_step_s", t.median_step_s},
                 {"hole_lines", t.hole_lines},
                 {"duplicate_lines", t.duplicate_lines},
                 {"backward_lines", t.backward_lines}};
  } else {
    j["time"] = nullptr;
  }
  nlohmann::json map = nlohmann::json::object();
  for (const MapRow& r : in.map.rows) {
    map[std::string(signal_key(r.signal))] = {
        {"column", r.spec.column}, {"unit", r.spec.unit}, {"status", std::string(to_string(r.status))}};
  }
  j["column_map"] = {{"source", in.map_source}, {"signals", map}, {"missing", in.map.missing}};
  nlohmann::json guesses = nlohmann::json::array();
  for (const SignalGuess& g : in.guesses) {
    guesses.push_back({{"signal", std::string(signal_key(g.signal))},
                       {"column", g.column},
                       {"unit", g.unit},
                       {"evidence", g.evidence}});
  }
  j["guesses"] = guesses;
  j["draft_columns"] = column_map_to_json(in.map.draft);
  for (auto& [key, spec] : j["draft_columns"].items())
    if (spec["column"] == "") spec.erase("unit");
  return j;
}

// The same test read_maneuver_table applies (formats/vbo_reader.hpp), on the file's first bytes.
bool is_vbo_file(const std::string& path, std::uint64_t max_bytes) {
  // Standard input was read once already: its bytes are held (formats/data_files.hpp).
  if (is_standard_input(path)) return looks_like_vbo(read_input_file(path, max_bytes).text);
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return looks_like_vbo(head);
}

void inspect(const InspectOptions& o) {
  RunConfig config;
  if (o.config) config = load_run_config(*o.config);
  if (o.vehicle) config.vehicle_path = *o.vehicle;
  const std::string file = locate_input_file(o.file);
  std::vector<std::string> inputs = {file};
  if (o.config) inputs.push_back(locate_input_file(*o.config));
  if (o.draft) check_output_target(*o.draft, inputs);
  const ManeuverTable table = read_maneuver_table(file, config.input.max_log_bytes);
  // The vehicle's wheelbase and steering ratio scale the steering guess.
  const VehicleParams vehicle =
      load_vehicle_file(require_input_file(config.vehicle_path, "vehicle file",
                                           vehicle_note(o.vehicle.has_value(), config.vehicle_path,
                                                        o.config ? std::optional<std::string>(locate_input_file(*o.config))
                                                                 : std::nullopt)))
          .params;

  Inspection in;
  in.file = o.file;
  in.map_source = o.config ? "config " + *o.config : "default: CarSim names and units";
  in.format = is_vbo_file(file, config.input.max_log_bytes) ? "VBOX .vbo" : "CSV";
  in.rows = table.rows();
  in.units_row = !table.units.empty();
  in.guesses = guess_signals(table, config.columns, vehicle);
  in.map = map_report(table, config.columns, in.guesses);
  const ColumnSpec& time_spec = in.map.draft[Signal::kTime];
  in.time = time_base(table, time_spec.column.empty() ? ManeuverTable::npos : table.find(time_spec.column),
                      time_spec.unit, config.input);
  in.columns = summarize_columns(table, in.time);

  if (o.draft) {
    // The given config with its column map replaced (its other keys kept), else a columns block alone.
    nlohmann::json draft =
        o.config ? parse_json_file(locate_input_file(*o.config)) : nlohmann::json::object();
    draft["columns"] = column_map_to_json(in.map.draft);
    for (auto& [key, spec] : draft["columns"].items())
      if (spec["column"] == "") spec.erase("unit");  // a disabled signal has no unit to check
    // What is written reads back as a run config (the reader's own checks, naming the key).
    run_config_from_json(draft, *o.draft);
    const std::string text = draft.dump(2) + "\n";
    write_file_atomically(*o.draft, text, inputs);
  }
  if (o.format == "json") {
    print_result(to_json(in).dump(2) + "\n");
  } else {
    print_result(format_table(in, o.draft));
  }
}

}  // namespace

void add_inspect_command(CLI::App& app) {
  auto options = std::make_shared<InspectOptions>();
  CLI::App* cmd = app.add_subcommand(
      "inspect",
      "Show a log's columns, time base and column map, guess unmapped signals, draft a column map");
  cmd->add_option("file", options->file, "Log: CSV or VBOX .vbo (recognised by content); - reads standard input")->required();
  cmd->add_option("--config", options->config,
                  "Run config JSON whose column map is checked (default: CarSim's)");
  cmd->add_option(
      "--vehicle", options->vehicle,
      "Vehicle JSON whose wheelbase and steering ratio scale the steering guess (default: the config's)");
  cmd->add_option("-o,--output", options->draft,
                  "Write a draft run config (its \"columns\" block, guesses filled in) here (missing "
                  "directories are created)");
  cmd->add_option("--format", options->format, "Output: table (default) or json")
      ->check(one_of("--format", {"table", "json"}));
  cmd->callback([options] { inspect(*options); });
}

}  // namespace sideslip::cli
