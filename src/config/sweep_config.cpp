#include "sideslip/config/sweep_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "sideslip/config/replay_case_settings_table.hpp"
#include "sideslip/config/setting_table_json.hpp"
#include "sideslip/error.hpp"
#include "sideslip/formats/data_files.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "sideslip/formats/message_text.hpp"
#include "sideslip/sim/simulation_bounds.hpp"
#include "sideslip/sim/simulator.hpp"
#include "sideslip/sim/surface.hpp"

namespace sideslip {
namespace {

bool is_simulation_key(const std::string& key) {
  return key == "mu" || key == "mu_left" || key == "mu_right" || key == "speed_kmh" ||
         key.rfind("simulation.", 0) == 0;
}

// {"a": {"b": value}} from "a.b".
nlohmann::json nested_object(const std::string& dotted_key, const nlohmann::json& value) {
  nlohmann::json j = value;
  std::string rest = dotted_key;
  for (std::size_t dot = rest.rfind('.');; dot = rest.rfind('.')) {
    const std::string last = dot == std::string::npos ? rest : rest.substr(dot + 1);
    j = nlohmann::json{{last, std::move(j)}};
    if (dot == std::string::npos) break;
    rest.resize(dot);
  }
  return j;
}

// The steps checked as a simulated case's are: the step alone here, against the log's length by the run.
void check_simulation_steps(JsonObjectReader& r, double integration_step_s, double output_step_s) {
  if (const std::string why = sim::integration_step_problem(integration_step_s, 0.0); !why.empty())
    r.fail("integration_step_s", why);
  if (const std::string why = sim::output_step_problem(output_step_s, integration_step_s); !why.empty())
    r.fail("output_step_s", why);
}

double number_within(JsonObjectReader& r, std::string_view key, double fallback, const SettingBounds& bounds) {
  const double v = r.number_or(key, fallback);
  if (const std::string why = out_of_bounds(v, bounds); !why.empty()) r.fail(key, why);
  return v;
}

SimulatedCase simulated_case_from_json(JsonObjectReader& r) {
  SimulatedCase s;
  s.maneuver = r.string_or("maneuver", "");
  s.maneuver_config = r.path_or("maneuver_config", "");
  if (s.maneuver.empty() && s.maneuver_config.empty())
    r.fail("maneuver", "name a maneuver (dlc, slalom, ...) or a maneuver_config file");
  if (r.has("surface")) {
    const sim::SurfaceSpec surface = sim::surface_from_name(
        r.string("surface"), fmt::format("{}: key '{}'", r.source(), r.key_path("surface")));
    s.mu_left = surface.mu_left;
    s.mu_right = surface.mu_right;
  }
  s.mu_left = number_within(r, "mu_left", s.mu_left, sim::kFrictionBounds);
  s.mu_right = number_within(r, "mu_right", s.mu_right, sim::kFrictionBounds);
  if (!r.has("speed_kmh")) r.fail("speed_kmh", "required key is missing");
  s.speed_kmh = number_within(r, "speed_kmh", 0.0, sim::kEntrySpeedKmhBounds);
  s.output_step_s = r.positive_number_or("output_step_s", s.output_step_s);
  s.integration_step_s = r.positive_number_or("integration_step_s", s.integration_step_s);
  // The maneuver's duration is known only when it is loaded: here the step alone; the run checks the total.
  check_simulation_steps(r, s.integration_step_s, s.output_step_s);
  s.vehicle = r.path_or("vehicle", "");
  if (r.has("vehicle") && s.vehicle.empty())
    r.fail("vehicle", "must name a vehicle file (or leave the key out)");
  if (r.has("vehicle_simulation_patch")) {
    s.vehicle_simulation_patch = r.value("vehicle_simulation_patch");
    if (!s.vehicle_simulation_patch.is_object())
      r.fail("vehicle_simulation_patch", "expected an object (a JSON merge patch of the simulation section)");
  }
  s.accelerometer_rotation_terms =
      r.boolean_or("accelerometer_rotation_terms", s.accelerometer_rotation_terms);
  s.skip_if_spun_out = r.boolean_or("skip_if_spun_out", s.skip_if_spun_out);
  r.finish();
  return s;
}

nlohmann::json simulated_case_to_json(const SimulatedCase& s) {
  nlohmann::json j = {{"mu_left", s.mu_left},
                      {"mu_right", s.mu_right},
                      {"speed_kmh", s.speed_kmh},
                      {"output_step_s", s.output_step_s},
                      {"integration_step_s", s.integration_step_s},
                      {"vehicle_simulation_patch", s.vehicle_simulation_patch},
                      {"skip_if_spun_out", s.skip_if_spun_out}};
  if (!s.maneuver.empty()) j["maneuver"] = s.maneuver;
  if (!s.maneuver_config.empty()) j["maneuver_config"] = s.maneuver_config;
  if (!s.vehicle.empty()) j["vehicle"] = s.vehicle;
  // Written only when on, so that the configs embedded in earlier result files read the same.
  if (s.accelerometer_rotation_terms) j["accelerometer_rotation_terms"] = true;
  return j;
}

ReplayCase replay_case_from_json(JsonObjectReader& r) {
  ReplayCase c;
  read_settings(r, replay_case_settings_table(), c);
  if (c.file.empty()) r.fail("file", "required key is missing (the measured log to replay)");
  check_simulation_steps(r, c.integration_step_s, c.output_step_s);
  r.finish();
  return c;
}

std::size_t seed_count(JsonObjectReader& r, std::string_view key, std::size_t fallback) {
  const long long n = r.integer_or(key, static_cast<long long>(fallback));
  if (n < 1 || n > static_cast<long long>(kMaxSweepSeeds))
    r.fail(key, fmt::format("must be in [1, {}] (got {})", kMaxSweepSeeds, n));
  return static_cast<std::size_t>(n);
}

// Applies one grid value of a simulation key to the simulator options of a case.
void apply_simulation_value(SimulatedCase& s, const std::string& key, const nlohmann::json& value,
                            const std::string& what) {
  if (key.rfind("simulation.", 0) == 0) {
    s.vehicle_simulation_patch.merge_patch(nested_object(key.substr(11), value));
    return;
  }
  if (!value.is_number()) throw InputError(fmt::format("{}: expected a number, got {}", what, value.dump()));
  const double v = value.get<double>();
  const std::string why = out_of_bounds(v, key == "speed_kmh" ? sim::kEntrySpeedKmhBounds : sim::kFrictionBounds);
  if (!why.empty()) throw InputError(fmt::format("{}: {}", what, why));
  if (key == "mu") {
    s.mu_left = s.mu_right = v;
  } else if (key == "mu_left") {
    s.mu_left = v;
  } else if (key == "mu_right") {
    s.mu_right = v;
  } else {
    s.speed_kmh = v;
  }
}

// Applies one grid value of a simulation key to a replayed case: `mu` and `simulation.<path>` only (its
// log sets the speed, and a log has no course to be left or right of).
void apply_replay_value(ReplayCase& c, const std::string& key, const nlohmann::json& value,
                        const std::string& what) {
  if (key.rfind("simulation.", 0) == 0) {
    c.vehicle_simulation_patch.merge_patch(nested_object(key.substr(11), value));
    return;
  }
  SimulatedCase s;
  apply_simulation_value(s, key, value, what);  // the same type and range checks as a simulated case's
  c.mu = s.mu_left;
}

double noise_scale_value(const nlohmann::json& value, const std::string& what) {
  if (!value.is_number() || !(value.get<double>() >= 0.0))
    throw InputError(fmt::format("{}: noise_scale must be a number >= 0 (got {})", what, value.dump()));
  return value.get<double>();
}

std::string grid_value_what(const std::string& source, std::size_t axis, std::size_t value) {
  return fmt::format("{}: key 'grid[{}].values[{}]'", source, axis, value);
}

RunConfig apply_run_patch(const nlohmann::json& patch, const std::string& source, const std::string& path,
                          RunConfig base, const std::string& paths_directory) {
  return run_config_from_json(patch, source, path, std::move(base), paths_directory);
}

// Calls fn(reader, path) for each element of the array at `key` (absent: nothing, unless `required`),
// each an object read strictly (finish() after fn) with its key path "key[i]".
template <typename Fn>
void for_each_object(JsonObjectReader& parent, std::string_view key, bool required, Fn&& fn) {
  if (!parent.has(key)) {
    if (required) parent.fail(key, "required key is missing");
    return;
  }
  const nlohmann::json& array = parent.value(key);
  if (!array.is_array() || (required && array.empty()))
    parent.fail(key, required ? "expected a non-empty array of objects" : "expected an array of objects");
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string path = fmt::format("{}[{}]", parent.key_path(key), i);
    if (!array[i].is_object())
      throw InputError(fmt::format("{}: key '{}': expected an object", parent.source(), path));
    JsonObjectReader element(array[i], parent.source(), path);
    element.look_up_paths_in(parent.paths_directory());
    fn(element, path);
    element.finish();
  }
}

}  // namespace

SensorSettings scale_sensor_noise(SensorSettings s, double scale) {
  // Every random draw (white noise, random-walk drift, sample-time jitter): scale 0 is a sensor without
  // any random draw. Biases, latencies and quantization steps are deterministic: unchanged.
  for (const auto& stream_sigma : kNoiseStreamSigmas) s.*stream_sigma.second *= scale;
  return s;
}

// Empty when `name` is a plain file-name component (POSIX: no '/', not "." or "..", at most 255 bytes),
// also free of control bytes; otherwise why not.
static std::string file_name_component_problem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name == "." || name == "..") return "is a relative directory";
  if (name.find('/') != std::string::npos) return "contains '/'";
  if (name.size() > 255) return "is longer than 255 bytes";
  for (const char ch : name)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) return "contains a control character";
  return {};
}

SweepConfig sweep_config_from_json(const nlohmann::json& j, const std::string& source,
                                   const std::string& paths_directory) {
  if (!j.is_object()) throw InputError(fmt::format("{}: a sweep config is a JSON object", source));
  JsonObjectReader r(j, source);
  r.look_up_paths_in(paths_directory);
  SweepConfig c;
  c.paths_directory = paths_directory;
  c.source = source;
  c.name = r.string_or("name", std::filesystem::path(source).stem().string());
  // The name becomes the directory out/<name>: one plain file-name component, so it cannot leave out/
  // (`--out` is the way to write elsewhere).
  if (const std::string why = file_name_component_problem(c.name); !why.empty())
    r.fail("name", fmt::format("'{}' {}: the sweep name is a plain directory name under out/ (use --out to "
                               "write elsewhere)",
                               quoted_for_message(c.name), why));
  if (auto run = r.object("run")) {
    c.run = run_config_from_reader(*run);
    run->finish();
  }
  c.seeds = seed_count(r, "seeds", c.seeds);
  c.proposed = r.string_or("proposed", c.proposed);

  std::set<std::string> names;
  for_each_object(r, "cases", true, [&](JsonObjectReader& cr, const std::string& path) {
    SweepCase sc;
    sc.name = cr.string("name");
    if (sc.name.empty() || !names.insert(sc.name).second)
      cr.fail("name", fmt::format("case names must be unique and non-empty ('{}')", sc.name));
    sc.file = cr.path_or("file", "");
    if (auto sim = cr.object("simulate")) sc.simulate = simulated_case_from_json(*sim);
    if (auto replay = cr.object("replay")) sc.replay = replay_case_from_json(*replay);
    if (cr.has("run")) {
      sc.run_patch = cr.value("run");
      // Validated here, so that a bad key is reported before any run.
      apply_run_patch(sc.run_patch, source, path + ".run", c.run, paths_directory);
    }
    if (cr.has("seeds")) sc.seeds = seed_count(cr, "seeds", c.seeds);
    cr.finish();  // a misspelt key ("fle") is the cause of a missing file: report it first
    if (!sc.file.empty() + sc.simulate.has_value() + sc.replay.has_value() != 1)
      cr.fail("file", "a case has exactly one of a 'file', a 'simulate' or a 'replay' block");
    c.cases.push_back(std::move(sc));
  });

  for_each_object(r, "grid", false, [&](JsonObjectReader& ar, const std::string&) {
    GridAxis axis;
    axis.key = ar.string("key");
    // A dotted key becomes one nested object per component (nested_object): the JSON nesting limit.
    if (static_cast<std::size_t>(std::count(axis.key.begin(), axis.key.end(), '.')) >= kMaxJsonNestingDepth)
      ar.fail("key",
              fmt::format("more than {} dotted components (the JSON nesting limit)", kMaxJsonNestingDepth));
    const nlohmann::json& values = ar.value("values");
    if (!values.is_array() || values.empty()) ar.fail("values", "expected a non-empty array");
    axis.values.assign(values.begin(), values.end());
    for (const GridAxis& other : c.grid)
      if (other.key == axis.key) ar.fail("key", fmt::format("'{}' is already an axis", axis.key));
    c.grid.push_back(std::move(axis));
  });

  for_each_object(r, "tables", false, [&](JsonObjectReader& tr, const std::string&) {
    TableSpec spec;
    spec.title = tr.string("title");
    spec.note = tr.string_or("note", "");
    spec.group = tr.string_or("group", "");
    const long long paper = tr.integer_or("paper_table", 0);
    if (paper < 0 || paper > 3) tr.fail("paper_table", "must be 1, 2 or 3 (or 0: none)");
    spec.paper_table = static_cast<int>(paper);
    for_each_object(tr, "rows", true, [&](JsonObjectReader& rr, const std::string&) {
      TableRow row{rr.string("label"), rr.string("case")};
      if (!names.contains(row.case_name)) rr.fail("case", fmt::format("no case named '{}'", row.case_name));
      spec.rows.push_back(std::move(row));
    });
    if (spec.paper_table != 0 && spec.rows.size() != 2)
      tr.fail("rows", "a table compared with the paper has two rows (DLC, slalom)");
    c.tables.push_back(std::move(spec));
  });
  r.finish();

  // Every grid value is applied once here, so that a bad value fails before any run.
  for (std::size_t a = 0; a < c.grid.size(); ++a) {
    const GridAxis& axis = c.grid[a];
    for (std::size_t v = 0; v < axis.values.size(); ++v) {
      const std::string what = grid_value_what(source, a, v);
      if (axis.key == "noise_scale") {
        noise_scale_value(axis.values[v], what);
      } else if (is_simulation_key(axis.key)) {
        for (const SweepCase& sc : c.cases) {
          if (sc.replay) {
            if (axis.key != "mu" && axis.key.rfind("simulation.", 0) != 0)
              throw InputError(fmt::format("{}: key 'grid[{}].key': '{}' does not apply to case '{}', a "
                                           "replay (its log sets the speed, and a log has no course to be "
                                           "left or right of)",
                                           source, a, axis.key, sc.name));
            ReplayCase rc = *sc.replay;
            apply_replay_value(rc, axis.key, axis.values[v], what);
            continue;
          }
          if (!sc.simulate)
            throw InputError(
                fmt::format("{}: key 'grid[{}].key': '{}' needs simulated cases, case '{}' is a file", source,
                            a, axis.key, sc.name));
          SimulatedCase s = *sc.simulate;
          apply_simulation_value(s, axis.key, axis.values[v], what);
        }
      } else {
        apply_run_patch(nested_object(axis.key, axis.values[v]), source, fmt::format("grid[{}]", a), c.run,
                        paths_directory);
      }
    }
  }
  if (std::find(c.run.estimator_ids.begin(), c.run.estimator_ids.end(), c.proposed) ==
      c.run.estimator_ids.end()) {
    throw InputError(
        fmt::format("{}: key 'proposed': '{}' is not among run.estimators.ids", source, c.proposed));
  }
  return c;
}

SweepConfig load_sweep_config(const std::string& path) {
  return sweep_config_from_json(parse_json_file(path), path, config_file_directory(path));
}

nlohmann::json sweep_config_to_json(const SweepConfig& c) {
  nlohmann::json cases = nlohmann::json::array();
  for (const SweepCase& sc : c.cases) {
    nlohmann::json j = {{"name", sc.name}};
    if (!sc.file.empty()) j["file"] = sc.file;
    if (sc.simulate) j["simulate"] = simulated_case_to_json(*sc.simulate);
    if (sc.replay) j["replay"] = settings_to_json(replay_case_settings_table(), *sc.replay);
    if (!sc.run_patch.empty()) j["run"] = sc.run_patch;
    if (sc.seeds) j["seeds"] = *sc.seeds;
    cases.push_back(std::move(j));
  }
  nlohmann::json grid = nlohmann::json::array();
  for (const GridAxis& a : c.grid) grid.push_back({{"key", a.key}, {"values", a.values}});
  nlohmann::json tables = nlohmann::json::array();
  for (const TableSpec& t : c.tables) {
    nlohmann::json rows = nlohmann::json::array();
    for (const TableRow& row : t.rows) rows.push_back({{"label", row.label}, {"case", row.case_name}});
    nlohmann::json j = {{"title", t.title}, {"rows", rows}, {"paper_table", t.paper_table}};
    if (!t.note.empty()) j["note"] = t.note;
    if (!t.group.empty()) j["group"] = t.group;
    tables.push_back(std::move(j));
  }
  return {{"name", c.name},   {"run", run_config_to_json(c.run)},
          {"seeds", c.seeds}, {"proposed", c.proposed},
          {"cases", cases},   {"grid", grid},
          {"tables", tables}};
}

std::size_t grid_point_count(const SweepConfig& c) {
  std::size_t n = 1;
  for (const GridAxis& a : c.grid) n *= a.values.size();
  return n;
}

std::vector<nlohmann::json> grid_point_values(const SweepConfig& c, std::size_t point) {
  std::vector<nlohmann::json> values(c.grid.size());
  for (std::size_t a = c.grid.size(); a-- > 0;) {  // the last axis varies fastest
    const std::size_t n = c.grid[a].values.size();
    values[a] = c.grid[a].values[point % n];
    point /= n;
  }
  return values;
}

std::string grid_point_label(const SweepConfig& c, std::size_t point) {
  const std::vector<nlohmann::json> values = grid_point_values(c, point);
  std::string label;
  for (std::size_t a = 0; a < values.size(); ++a) {
    if (a > 0) label += ", ";
    label += fmt::format("{}={}", c.grid[a].key,
                         values[a].is_string() ? values[a].get<std::string>() : values[a].dump());
  }
  return label;
}

RunConfig scenario_run_config(const SweepConfig& c, std::size_t case_index, std::size_t point) {
  const SweepCase& sc = c.cases.at(case_index);
  RunConfig run = c.run;
  if (!sc.run_patch.empty())
    run = apply_run_patch(sc.run_patch, c.name, fmt::format("cases[{}].run", case_index), run,
                          c.paths_directory);
  const std::vector<nlohmann::json> values = grid_point_values(c, point);
  double noise_scale = 1.0;
  for (std::size_t a = 0; a < c.grid.size(); ++a) {
    const std::string& key = c.grid[a].key;
    if (key == "noise_scale") {
      noise_scale = noise_scale_value(values[a], grid_value_what(c.name, a, 0));
    } else if (!is_simulation_key(key)) {
      run = apply_run_patch(nested_object(key, values[a]), c.name, fmt::format("grid[{}]", a), run,
                            c.paths_directory);
    }
  }
  run.sensors = scale_sensor_noise(run.sensors, noise_scale);
  return run;
}

namespace {

// A case's simulate or replay block with the simulation keys of grid point `point` applied by `apply`
// (apply_simulation_value, apply_replay_value); nullopt when the case has no such block.
template <typename Block, typename Apply>
std::optional<Block> at_grid_point(const SweepConfig& c, const std::optional<Block>& block, std::size_t point,
                                   Apply apply) {
  if (!block) return std::nullopt;
  Block out = *block;
  const std::vector<nlohmann::json> values = grid_point_values(c, point);
  for (std::size_t a = 0; a < c.grid.size(); ++a) {
    if (is_simulation_key(c.grid[a].key)) apply(out, c.grid[a].key, values[a], grid_value_what(c.name, a, 0));
  }
  return out;
}

}  // namespace

std::optional<SimulatedCase> scenario_simulation(const SweepConfig& c, std::size_t case_index,
                                                 std::size_t point) {
  return at_grid_point(c, c.cases.at(case_index).simulate, point, apply_simulation_value);
}

std::optional<ReplayCase> scenario_replay(const SweepConfig& c, std::size_t case_index, std::size_t point) {
  return at_grid_point(c, c.cases.at(case_index).replay, point, apply_replay_value);
}

std::size_t case_seed_count(const SweepConfig& c, std::size_t case_index) {
  return c.cases.at(case_index).seeds.value_or(c.seeds);
}

}  // namespace sideslip
