// End-to-end: estimate-only runs. A log without a reference (the column map disables beta and vy)
// runs every estimator and writes the trace; the results carry the step counts but no error metrics.
// The estimates never depend on the reference, so they must equal, byte for byte, those of the same
// log run with its reference.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {

const std::string kLog = "data/examples/vbox_dlc_high_mu.vbo";

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  if (!line.empty() && line.back() == sep) cells.emplace_back();
  return cells;
}

// The lines of a text that ends with a newline (no empty last element).
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

class EstimateOnlyRun : public SourceDirCliTest {
 protected:
  EstimateOnlyRun() : SourceDirCliTest("cli") {}

  // configs/examples/vbo.json with the reference disabled (and `patch` merged on top).
  std::string config_without_reference(const nlohmann::json& patch = nlohmann::json::object()) const {
    auto config = nlohmann::json::parse(slurp(kSourceDir + "/configs/examples/vbo.json"));
    config["columns"]["beta"] = {{"column", ""}};
    config["columns"]["vy"] = {{"column", ""}};
    config.merge_patch(patch);
    return write("no_reference.json", config.dump()).string();
  }
};

TEST_F(EstimateOnlyRun, TableSaysThereIsNoReferenceAndKeepsTheCounts) {
  const Outcome with = sideslip("run " + kLog + " --config configs/examples/vbo.json");
  const Outcome without = sideslip("run " + kLog + " --config '" + config_without_reference() + "'");
  ASSERT_EQ(with.code, 0) << with.err;
  ASSERT_EQ(without.code, 0) << without.err;
  const auto a = lines_of(with.out), b = lines_of(without.out);
  ASSERT_EQ(b.size(), a.size() + 1);
  EXPECT_EQ(b[0].rfind("no reference: ", 0), 0u) << b[0];
  EXPECT_EQ(b[1], a[0]);  // the same header
  for (std::size_t i = 1; i < a.size(); ++i) {
    // The error and σβ columns are "-"; the counts (fallback … steps, the last 6 fields) are the same.
    std::istringstream ra(a[i]), rb(b[i + 1]);
    std::vector<std::string> fa, fb;
    for (std::string f; ra >> f;) fa.push_back(f);
    for (std::string f; rb >> f;) fb.push_back(f);
    ASSERT_EQ(fa.size(), 14u);
    ASSERT_EQ(fb.size(), 14u);
    EXPECT_EQ(fb[0], fa[0]);
    for (std::size_t k = 1; k <= 7; ++k) EXPECT_EQ(fb[k], "-") << b[i + 1];
    for (std::size_t k = 8; k < 14; ++k) EXPECT_EQ(fb[k], fa[k]) << b[i + 1];
  }
  // The calibration does not need the reference either.
  EXPECT_EQ(with.err.substr(with.err.find("sideslip: calibration")),
            without.err.substr(without.err.find("sideslip: calibration")));
}

TEST_F(EstimateOnlyRun, JsonAndCsvGiveNullAndEmptyErrorMetrics) {
  const std::string config = config_without_reference();
  const Outcome json = sideslip("run " + kLog + " --config '" + config + "' --format json");
  ASSERT_EQ(json.code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["reference"], false);
  ASSERT_EQ(j["results"].size(), 4u);
  for (const auto& r : j["results"]) {
    for (const char* key :
         {"max_abs_deg", "mean_abs_deg", "rms_deg", "bias_deg", "p95_abs_deg", "nees_mean", "coverage_95"}) {
      EXPECT_TRUE(r[key].is_null()) << key;  // σβ is not scored without a reference either
    }
    EXPECT_EQ(r["steps"], 248);
  }
  EXPECT_TRUE(j.contains("calibration"));
  const Outcome with = sideslip("run " + kLog + " --config configs/examples/vbo.json --format json");
  EXPECT_FALSE(nlohmann::json::parse(with.out).contains("reference"));

  const Outcome csv = sideslip("run " + kLog + " --config '" + config + "' --format csv");
  ASSERT_EQ(csv.code, 0) << csv.err;
  const auto rows = lines_of(csv.out);
  ASSERT_EQ(rows.size(), 5u);  // the header and one row per estimator
  EXPECT_EQ(rows[0],
            "estimator,max_abs_deg,mean_abs_deg,rms_deg,bias_deg,p95_abs_deg,nees_mean,coverage_95,"
            "fallback_steps,gated_steps,fault_steps,low_speed_steps,reset_steps,steps");
  EXPECT_EQ(rows[1].rfind("aoki,,,,,,,,", 0), 0u) << rows[1];
  EXPECT_EQ(split(rows[1], ',').size(), 14u);
  EXPECT_EQ(split(rows[1], ',').back(), "248");
}

TEST_F(EstimateOnlyRun, TraceHasTheSameEstimatesAndEmptyTruthColumns) {
  const std::string with_trace = (dir_ / "with.csv").string(),
                    without_trace = (dir_ / "without.csv").string();
  for (const std::string speed : {"wheels", "true_vx"}) {
    const std::string patch = R"({"sensors": {"speed_source": ")" + speed + R"("}})";
    const std::string config = config_without_reference(nlohmann::json::parse(patch));
    auto referenced = nlohmann::json::parse(slurp(kSourceDir + "/configs/examples/vbo.json"));
    referenced.merge_patch(nlohmann::json::parse(patch));
    const std::string with_config = write("with.json", referenced.dump()).string();
    const Outcome a =
        sideslip("run " + kLog + " --config '" + with_config + "' --trace '" + with_trace + "'");
    const Outcome b = sideslip("run " + kLog + " --config '" + config + "' --trace '" + without_trace + "'");
    ASSERT_EQ(a.code, 0) << a.err;
    ASSERT_EQ(b.code, 0) << b.err;
    EXPECT_NE(b.err.find("speed source " + speed), std::string::npos) << b.err;
    const auto ta = lines_of(slurp(with_trace)), tb = lines_of(slurp(without_trace));
    ASSERT_EQ(ta.size(), tb.size());
    ASSERT_EQ(ta.size(), 2u + 248u);
    EXPECT_EQ(ta[1], tb[1]);  // the same header
    for (std::size_t k = 2; k < ta.size(); ++k) {
      auto ca = split(ta[k], ','), cb = split(tb[k], ',');
      ASSERT_EQ(ca.size(), cb.size()) << tb[k];
      EXPECT_EQ(cb[1], "") << tb[k];  // beta_true_deg
      EXPECT_EQ(cb[3], "") << tb[k];  // vy_true_mps
      EXPECT_FALSE(ca[1].empty());
      ca[1] = ca[3] = "";
      EXPECT_EQ(ca, cb) << "step " << k - 2;
    }
  }
}

TEST_F(EstimateOnlyRun, ShippedConfigIsTheVboMapWithoutReference) {
  // configs/examples/vbo_estimate_only.json (the example of
  // docs/formats.md#logs-without-a-reference-estimate-only-runs) is vbo.json with beta disabled.
  auto expected = nlohmann::json::parse(slurp(kSourceDir + "/configs/examples/vbo.json"));
  expected["columns"]["beta"] = {{"column", ""}};
  EXPECT_EQ(nlohmann::json::parse(slurp(kSourceDir + "/configs/examples/vbo_estimate_only.json")), expected);
  const Outcome o = sideslip("run " + kLog + " --config configs/examples/vbo_estimate_only.json");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.out.rfind("no reference: ", 0), 0u) << o.out;
}

TEST_F(EstimateOnlyRun, SweepCaseWithoutReferenceIsAnErrorNamingTheCase) {
  auto run = nlohmann::json::parse(slurp(kSourceDir + "/configs/examples/vbo.json"));
  run["columns"]["beta"] = {{"column", ""}};
  const nlohmann::json sweep = {
      {"name", "no_reference"}, {"run", run}, {"cases", {{{"name", "road_log"}, {"file", kLog}}}}};
  const std::string path = write("sweep.json", sweep.dump()).string();
  const Outcome o = sideslip("sweep '" + path + "' --out '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("case 'road_log': " + kLog + ": no reference sideslip"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "results.json"));
}

}  // namespace
}  // namespace sideslip::testing
