// docs/config_reference.md is generated from the settings tables (setting_table.hpp): one section per
// table, one row per key, the default read from a default-constructed struct as --print-config prints
// it. The test fails when the committed page differs from what the tables give, and says how to
// regenerate it: SIDESLIP_WRITE_CONFIG_REFERENCE=1 writes the page instead of comparing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "architecture/repository_files.hpp"
#include "sideslip/config/physical_range.hpp"
#include "sideslip/config/replay_case_settings_table.hpp"
#include "sideslip/config/run_config_json.hpp"
#include "sideslip/config/setting_table_json.hpp"
#include "sideslip/config/sim_vehicle_json.hpp"
#include "sideslip/config/sweep_config.hpp"
#include "sideslip/config/vehicle_json.hpp"
#include "sideslip/estimators/estimator_settings_table.hpp"
#include "sideslip/estimators/fusion_settings_table.hpp"
#include "sideslip/eval/calibration_settings_table.hpp"
#include "sideslip/formats/input_settings_table.hpp"
#include "sideslip/sensors/sensor_settings_table.hpp"
#include "sideslip/sim/simulation_bounds.hpp"

namespace sideslip::architecture {
namespace {

constexpr const char* kPage = "docs/config_reference.md";
constexpr const char* kWriteVariable = "SIDESLIP_WRITE_CONFIG_REFERENCE";
constexpr std::string_view kReplaySection = "cases[].replay";

// A table cell: '|' would end it.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

template <typename S>
std::string admitted(const SettingField<S>& field) {
  switch (field.kind) {
    case SettingKind::kNumber:
      return field.bounds.unbounded() ? "any number" : field.bounds.text();
    case SettingKind::kFlag:
      return "`true`, `false`";
    case SettingKind::kChoice:
      return fmt::format("`{}`", choice_names(field.choice, "`, `"));
    case SettingKind::kPath:
      return "a file (relative: as the config's other paths)";
  }
  return "";
}

// "## <section>", a line saying what it is, and the table of its keys.
template <typename S>
std::string section_markdown(std::string_view section, std::string_view about,
                             std::span<const SettingField<S>> table, const S& default_settings) {
  const nlohmann::json defaults = settings_to_json(table, default_settings);
  std::string out = fmt::format(
      "## {}\n\n{}\n\n| key | meaning | unit | admits | default |\n|---|---|---|---|---|\n", section, about);
  for (const SettingField<S>& field : table) {
    const std::string key(field.key);
    const std::string shown = !defaults.contains(key)     ? std::string()  // a path left out
                              : defaults[key].is_string() ? defaults[key].get<std::string>()
                                                          : defaults[key].dump();
    out += fmt::format("| `{}.{}` | {} | {} | {} | {} |\n", section, field.key, cell(field.doc),
                       field.unit.empty() ? "—" : cell(field.unit), cell(admitted(field)),
                       shown.empty() ? "—" : fmt::format("`{}`", shown));
  }
  return out;
}

// Every generated section: fn(section, what it is, table, defaults), in the page's order. The defaults
// are a default RunConfig's (its sensors are the paper's, not SensorSettings{}).
template <typename Fn>
void for_each_section(Fn&& fn) {
  const RunConfig defaults;
  fn("sensors",
     "The sensors between the truth and the estimators (`include/sideslip/sensors/sensor_model.hpp`); the "
     "defaults are the `paper` preset. `sensors.preset` (`paper` or `none`) is applied first, then the keys "
     "beside it.",
     sensor_settings_table(), defaults.sensors);
  fn("estimators", "The settings every paper estimator shares (the blocks below are each estimator's own).",
     estimator_settings_table(), defaults.estimators);
  fn("estimators.aoki",
     "Aoki's observer ([paper_equations.md](paper_equations.md#aoki-observer-eqs-1-5), eqs 1-5). Besides its "
     "bound, each pole must lie above −2/T (stable once discretised at `estimators.period_s`).",
     aoki_settings_table(), defaults.estimators.aoki);
  fn("estimators.fw",
     "The modified Farrelly & Wellstead observer "
     "([paper_equations.md](paper_equations.md#kinematic-observer-eqs-6-11), eqs 6-11).",
     fw_settings_table(), defaults.estimators.fw);
  fn("estimators.ekf",
     "The paper's kinematic EKF ([paper_equations.md](paper_equations.md#kinematic-ekf-eqs-12-26), eqs "
     "12-26).",
     ekf_settings_table(), defaults.estimators.ekf);
  fn("estimators.fusion",
     "The fusion EKF beyond the paper ([fusion.md](fusion.md)); `include/sideslip/estimators/"
     "fusion_settings.hpp` says where each default comes from. Besides each key's bounds, `min_friction` ≤ "
     "`initial_friction` ≤ `max_friction` and `min_cornering_scale` ≤ 1 ≤ `max_cornering_scale`.",
     fusion_settings_table(), defaults.estimators.fusion);
  fn("input",
     "The maneuver log (`include/sideslip/formats/input_limits.hpp`). The block's keys `max_log_mib`, "
     "`max_time_gap_samples` and `time_gaps` are the README's (section \"Config\"); `consistency` is printed "
     "by `--print-config` only when it is not the default.",
     input_settings_table(), defaults.input);
  fn("calibration",
     "Offset calibration from the log itself ([config.md](config.md#offset-calibration), "
     "`include/sideslip/eval/offset_calibration.hpp`). Besides each key's bounds, mode `window` needs "
     "`end_s` > `start_s`.",
     calibration_settings_table(), defaults.calibration);
  fn(kReplaySection,
     "A sweep case's `replay` block ([config.md](config.md#sweep-config), "
     "[validation.md](validation.md#replay-cases-in-a-sweep)): a measured log replayed on the reference "
     "simulator by `simulate --replay`'s one replay, its trace the truth the estimators are scored on. The "
     "case's `run` config reads the log (`columns`, `input`) and cuts it (`window`); the grid's `mu` and "
     "`simulation.<path>` axes apply to it.",
     replay_case_settings_table(), ReplayCase{});
}

// The printed block of `section`: the run config's, or for the sweep case's replay block that of a sweep
// whose one case sets every key the writer may leave out (a path).
nlohmann::json printed_block(std::string_view section, const RunConfig& run) {
  if (section == kReplaySection) {
    SweepConfig sweep;
    SweepCase c;
    c.name = "r";
    c.replay = ReplayCase{};
    c.replay->file = "log.csv";
    c.replay->vehicle = "vehicle.json";
    sweep.cases.push_back(c);
    return sweep_config_to_json(sweep).at("cases").at(0).at("replay");
  }
  std::string pointer = fmt::format("/{}", section);
  std::replace(pointer.begin(), pointer.end(), '.', '/');
  return run_config_to_json(run).at(nlohmann::json::json_pointer(pointer));
}

// Keys a block reads beside its table (older keys the README's Config table documents), and the table
// keys printed only when set (so that configs and results that do not set them print as before).
const std::map<std::string, std::set<std::string>> kKeysBesideTheTable = {
    {"input", {"max_log_mib", "max_time_gap_samples", "time_gaps"}}};
RunConfig config_printing_every_table_key() {
  RunConfig c;
  c.input.consistency = InputLimits::Consistency::kStrict;
  return c;
}

// A bound as the vehicle pages write it: "−5", "0.001", "200 000" above 10⁴, "10⁸" and "2·10⁶" from 10⁶.
std::string bound_text(double v) {
  if (v < 0) return "−" + bound_text(-v);
  const auto exponent = static_cast<int>(std::floor(std::log10(v > 0 ? v : 1.0)));
  const double mantissa = v / std::pow(10.0, exponent);
  if (exponent >= 6 && mantissa == std::round(mantissa)) {
    constexpr const char* kSuperscript[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string power = "10";
    for (const char digit : std::to_string(exponent)) power += kSuperscript[digit - '0'];
    return mantissa == 1.0 ? power : fmt::format("{}·{}", mantissa, power);
  }
  std::string digits = fmt::format("{}", v);
  if (v >= 1e4 && v == std::round(v))
    for (auto at = static_cast<std::ptrdiff_t>(digits.size()) - 3; at > 0; at -= 3)
      digits.insert(static_cast<std::size_t>(at), " ");
  return digits;
}

std::string range_row(const std::string& key, const PhysicalRange& range, std::string_view note = "") {
  return fmt::format("| `{}` | {} … {}{} | {} |\n", key, bound_text(range.min), bound_text(range.max), note,
                     range.unit.empty() ? "—" : range.unit);
}

template <typename S>
void add_range_rows(std::string& out, const std::string& prefix, std::span<const PhysicalKey<S>> keys) {
  for (const PhysicalKey<S>& k : keys) out += range_row(prefix + std::string(k.key), k.range);
}

// The vehicle file's number keys and their physical ranges: the readers' tables (PhysicalKey,
// config/physical_range.hpp) and the optional tire keys' ranges.
std::string vehicle_ranges_markdown() {
  std::string out =
      "## Vehicle file ranges\n\n"
      "The physically possible span of each number of a vehicle file ([config.md](config.md#vehicle-files)), a "
      "50 kg\nmicrocar to a 100 t road train: a value outside is an error naming the key. From the readers' "
      "tables\n(`src/config/vehicle_json.cpp`, the top level; `src/config/sim_vehicle_json.cpp`, the "
      "`simulation` section, where\neach bound's reason is given). The checks across keys (the sprung mass, "
      "the Magic Formula shape and\ncurvature factors, the body standing on its springs) are in\n"
      "[configs/vehicles/README.md](../configs/vehicles/README.md#simulation).\n\n"
      "| key | range | unit |\n|---|---|---|\n";
  add_range_rows<VehicleParams>(out, "", vehicle_physical_keys());
  const sim::SimVehiclePhysicalKeys keys = sim::sim_vehicle_physical_keys();
  add_range_rows<sim::SimVehicle>(out, "simulation.", keys.body);
  add_range_rows<sim::SimVehicle>(out, "simulation.suspension.", keys.suspension);
  add_range_rows<sim::TireParams>(out, "simulation.tire.", keys.tire);
  const PhysicalRange exponent{sim::kStiffnessFrictionExponentBounds.min, sim::kStiffnessFrictionExponentBounds.max,
                               ""};
  out += range_row("simulation.tire.stiffness_friction_exponent", exponent, " (optional)");
  out += fmt::format("| `simulation.tire.reference_friction` | {} (optional) | — |\n",
                     sim::kFrictionBounds.text());
  out += range_row("simulation.tire.cornering_stiffness_peak_load_n", sim::kPeakLoadRange, " (optional)");
  for (const char* axle : {"front", "rear"})
    out += range_row(fmt::format("simulation.tire.axle_cornering_stiffness_{}_n_per_rad", axle),
                     kAxleCorneringStiffnessRange, " (optional)");
  add_range_rows<sim::SimVehicle>(out, "simulation.drivetrain.", keys.drivetrain);
  add_range_rows<sim::SimVehicle>(out, "simulation.resistance.", keys.resistance);
  return out;
}

std::string config_reference_markdown() {
  std::string page = fmt::format(
      "# Config reference\n\n"
      "The keys of the run config's settings blocks and of a sweep case's `replay` block "
      "([config.md](config.md)\nhas the rest), and the ranges of a vehicle file's numbers, generated from\n"
      "the settings tables (`include/sideslip/setting_table.hpp`, one table per settings struct, e.g.\n"
      "`src/estimators/fusion_settings_table.cpp`). The same tables read and write the config and check the\n"
      "values, so this page cannot disagree with the tool: `tests/architecture/config_reference_test.cpp`\n"
      "fails when it differs from the tables. Do not edit it by hand; regenerate it with\n\n"
      "    {}=1 ./build/tests/architecture_tests --gtest_filter='ConfigReference.*'\n\n"
      "Each default is that of a default-constructed settings struct, as `sideslip run --print-config` "
      "prints\n"
      "it; \"admits\" is what the reader accepts (a value outside is an error naming the key, exit 2).\n\n",
      kWriteVariable);
  for_each_section(
      [&page](std::string_view section, std::string_view about, auto table, const auto& defaults) {
        page += section_markdown(section, about, table, defaults);
        page += "\n";
      });
  page += vehicle_ranges_markdown();
  return page;
}

TEST(ConfigReference, TheCommittedPageIsWhatTheSettingsTablesGive) {
  const std::string generated = config_reference_markdown();
  if (std::getenv(kWriteVariable) != nullptr) {
    std::ofstream(kRoot / kPage, std::ios::binary) << generated;
    GTEST_SKIP() << "wrote " << kPage;
  }
  const fs::path page = kRoot / kPage;
  ASSERT_TRUE(fs::exists(page)) << kPage << " is missing; regenerate it with " << kWriteVariable
                                << "=1 ./build/tests/architecture_tests --gtest_filter='ConfigReference.*'";
  // The first line that differs, not two whole pages.
  const std::vector<std::string> committed = split_lines(read_text(page)), wanted = split_lines(generated);
  std::size_t line = 0;
  while (line < committed.size() && line < wanted.size() && committed[line] == wanted[line]) ++line;
  if (line == committed.size() && line == wanted.size()) {
    EXPECT_EQ(read_text(page), generated)
        << kPage << " differs in its line ends; regenerate it with " << kWriteVariable << "=1 (see above)";
    return;
  }
  ADD_FAILURE() << kPage << " differs from the settings tables at line " << line + 1
                << ":\n  committed: " << (line < committed.size() ? committed[line] : "(end of file)")
                << "\n  tables:    " << (line < wanted.size() ? wanted[line] : "(end of file)")
                << "\nregenerate it with " << kWriteVariable
                << "=1 ./build/tests/architecture_tests --gtest_filter='ConfigReference.*'";
}

// The printed config's blocks have exactly the keys the page lists for them: no key written beside a
// table, none documented that the config lacks.
TEST(ConfigReference, EachSectionListsTheKeysThePrintedConfigHas) {
  const std::string page = read_text(kRoot / kPage);
  const RunConfig every_key = config_printing_every_table_key();
  for_each_section([&](std::string_view section, std::string_view, auto, const auto&) {
    std::set<std::string> listed;
    const std::string prefix = fmt::format("| `{}.", section);
    for (const std::string& line : split_lines(page)) {
      if (!line.starts_with(prefix)) continue;
      const std::string rest = line.substr(prefix.size());
      const std::string key = rest.substr(0, rest.find('`'));
      if (key.find('.') == std::string::npos) listed.insert(key);  // not a row of a block below
    }
    // The block's scalar keys (its nested blocks and the user's ids are not this table's).
    std::set<std::string> keys;
    const auto beside = kKeysBesideTheTable.find(std::string(section));
    const nlohmann::json printed = printed_block(section, every_key);  // held: items() does not own it
    for (const auto& [key, value] : printed.items()) {
      if (beside != kKeysBesideTheTable.end() && beside->second.contains(key)) continue;
      if (!value.is_object() && !value.is_array()) keys.insert(key);
    }
    EXPECT_EQ(listed, keys) << section;
  });
}

// The keys read beside a table are printed and documented in the config page's table.
TEST(ConfigReference, KeysBesideATableArePrintedAndOnTheConfigPage) {
  const std::string page = read_text(kRoot / "docs/config.md");
  const nlohmann::json printed = run_config_to_json(RunConfig{});
  for (const auto& [section, keys] : kKeysBesideTheTable) {
    for (const std::string& key : keys) {
      EXPECT_TRUE(printed.at(section).contains(key)) << section << "." << key;
      EXPECT_NE(page.find(fmt::format("| `{}.{}` |", section, key)), std::string::npos)
          << section << "." << key;
    }
  }
}

// One source: the config page's table links to a generated section instead of listing its keys.
TEST(ConfigReference, TheConfigPageListsNoKeyOfAGeneratedSection) {
  const std::vector<std::string> readme = split_lines(read_text(kRoot / "docs/config.md"));
  const auto links_here = [](const std::string& line) {
    return line.find("](config_reference.md") != std::string::npos;
  };
  EXPECT_TRUE(std::any_of(readme.begin(), readme.end(), links_here))
      << "docs/config.md does not link " << kPage;
  for_each_section([&](std::string_view section, std::string_view, auto table, const auto&) {
    for (const auto& field : table) {
      const std::string key = fmt::format("`{}.{}`", section, field.key);
      for (const std::string& line : readme) {
        // The first cell names a row's keys (the others may mention keys as examples).
        if (line.starts_with("| `") && line.substr(0, line.find(" | ", 2)).find(key) != std::string::npos)
          ADD_FAILURE() << "docs/config.md lists " << key << ", which " << kPage << " documents: " << line;
      }
    }
  });
}

// One source: the vehicle pages link to the generated ranges instead of writing them again (a row of the
// generated section's "MIN … MAX" on a line that names its key).
TEST(ConfigReference, TheVehiclePagesWriteNoRangeOfTheGeneratedSection) {
  for (const char* page : {"docs/config.md", "configs/vehicles/README.md"}) {
    const std::string text = read_text(kRoot / page);
    EXPECT_NE(text.find("config_reference.md#vehicle-file-ranges"), std::string::npos) << page;
    for (const std::string& row : split_lines(vehicle_ranges_markdown())) {
      if (!row.starts_with("| `")) continue;
      const std::string key = row.substr(3, row.find('`', 3) - 3);
      const std::string leaf = key.substr(key.rfind('.') + 1);
      const std::size_t from = row.find(" | ") + 3;
      std::string range = row.substr(from, row.find(" | ", from) - from);
      range = range.substr(0, range.find(" (optional)"));
      for (const std::string& line : split_lines(text))
        if (line.find(leaf) != std::string::npos && line.find(range) != std::string::npos)
          ADD_FAILURE() << page << " writes the range of " << key << " (" << range << ") by hand: " << line;
    }
  }
}

}  // namespace
}  // namespace sideslip::architecture
