#include "sideslip/config/estimator_settings_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "sideslip/config/setting_table_json.hpp"
#include "sideslip/estimators/estimator_factory.hpp"
#include "sideslip/estimators/estimator_settings_table.hpp"
#include "sideslip/estimators/fusion_settings_table.hpp"
#include "sideslip/formats/column_map.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

// A user-given estimator id names trace columns (beta_<id>_deg): letters, digits and '_' only, not a
// built-in id, not given twice (in external and recorded).
void check_user_id(JsonObjectReader& block, const std::string& id, const EstimatorSettings& s,
                   std::string_view other_block) {
  const bool plain = !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
  if (!plain) block.fail(id, "an estimator id is made of letters, digits and '_'");
  if (is_built_in_estimator(id)) block.fail(id, fmt::format("'{}' is a built-in estimator id", id));
  const bool twice = other_block == "recorded" ? s.recorded.count(id) > 0 : s.external.count(id) > 0;
  if (twice) block.fail(id, fmt::format("id '{}' is also given in estimators.{}", id, other_block));
}

void external_from_json(JsonObjectReader& block, const nlohmann::json& raw, EstimatorSettings& s) {
  for (const auto& [id, unused] : raw.items()) {
    check_user_id(block, id, s, "recorded");
    auto e = block.object(id);
    if (!e) block.fail(id, "expected an object {\"command\": [...], \"timeout_s\": ...}");
    ExternalEstimatorSettings x = s.external.count(id) ? s.external.at(id) : ExternalEstimatorSettings{};
    if (e->has("command")) {
      const nlohmann::json& c = e->value("command");
      if (!c.is_array() || c.empty())
        e->fail("command", "expected a non-empty array of strings (argv, no shell)");
      x.command.clear();
      for (const auto& arg : c) {
        if (!arg.is_string()) e->fail("command", fmt::format("expected strings, got {}", arg.type_name()));
        // An argument naming a file beside the config (a script) is that file; a bare program name is
        // looked up on PATH, never beside the config.
        const std::string written = arg.get<std::string>();
        const bool program_on_path = x.command.empty() && written.find('/') == std::string::npos;
        x.command.push_back(program_on_path ? written : e->path_in_file(written));
      }
      if (x.command[0].empty()) e->fail("command", "the program name is empty");
    } else if (x.command.empty()) {
      e->fail("command", "required: the program and its arguments");
    }
    x.timeout_s = e->positive_number_or("timeout_s", x.timeout_s);
    e->finish();
    s.external[id] = std::move(x);
  }
  block.finish();
}

void recorded_from_json(JsonObjectReader& block, const nlohmann::json& raw, EstimatorSettings& s) {
  for (const auto& [id, unused] : raw.items()) {
    check_user_id(block, id, s, "external");
    auto e = block.object(id);
    if (!e) block.fail(id, "expected an object {\"column\": ..., \"unit\": ...}");
    RecordedEstimatorSettings x = s.recorded.count(id) ? s.recorded.at(id) : RecordedEstimatorSettings{};
    x.column = e->string_or("column", x.column);
    if (x.column.empty()) e->fail("column", "required: the maneuver file's column of the recorded estimate");
    x.unit = e->string_or("unit", x.unit);
    const auto unit = find_unit(x.unit);
    if (!unit || unit->quantity != Quantity::kAngle)
      e->fail("unit", fmt::format("expected an angle unit, deg or rad (got '{}')", x.unit));
    e->finish();
    s.recorded[id] = std::move(x);
  }
  block.finish();
}

}  // namespace

EstimatorSettings estimator_settings_from_json(JsonObjectReader& r, EstimatorSettings s) {
  read_settings(r, estimator_settings_table(), s);
  if (auto a = r.object("aoki")) {
    read_settings(*a, aoki_settings_table(), s.aoki);
    a->finish();
  }
  if (auto f = r.object("fw")) {
    read_settings(*f, fw_settings_table(), s.fw);
    f->finish();
  }
  if (auto e = r.object("ekf")) {
    read_settings(*e, ekf_settings_table(), s.ekf);
    e->finish();
  }
  if (auto f = r.object("fusion")) {
    // λ's keys (innovation-based inflation of R2) went in 0.2.0: it did not pay its way on the
    // generalization suite's evaluation half (docs/fusion.md#ablation).
    for (const char* key : {"adaptive_tire_noise", "innovation_window_s", "innovation_threshold"})
      if (f->has(key))
        f->fail(key,
                "removed in 0.2.0 (the innovation-based inflation of R2 did not pay its way): delete it");
    // Bounds per key here; the cross-checks (min ≤ µ0 ≤ max) are FusionEkf's, after every layer of a
    // sweep's patches (`run` adds the config file to their message).
    read_settings(*f, fusion_settings_table(), s.fusion);
    f->finish();
  }
  if (r.has("ukf"))
    r.fail("ukf", "the ukf estimator was removed in 0.2.0 (it equalled ekf): delete this block");
  if (auto x = r.object("external")) external_from_json(*x, r.value("external"), s);
  if (auto x = r.object("recorded")) recorded_from_json(*x, r.value("recorded"), s);
  return s;
}

nlohmann::json estimator_settings_to_json(const EstimatorSettings& s) {
  nlohmann::json external = nlohmann::json::object(), recorded = nlohmann::json::object();
  for (const auto& [id, x] : s.external) external[id] = {{"command", x.command}, {"timeout_s", x.timeout_s}};
  for (const auto& [id, x] : s.recorded) recorded[id] = {{"column", x.column}, {"unit", x.unit}};
  nlohmann::json j = settings_to_json(estimator_settings_table(), s);
  j["external"] = external;
  j["recorded"] = recorded;
  j["aoki"] = settings_to_json(aoki_settings_table(), s.aoki);
  j["fw"] = settings_to_json(fw_settings_table(), s.fw);
  j["ekf"] = settings_to_json(ekf_settings_table(), s.ekf);
  j["fusion"] = settings_to_json(fusion_settings_table(), s.fusion);
  return j;
}

}  // namespace sideslip
