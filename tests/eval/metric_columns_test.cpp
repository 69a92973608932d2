// kMetricColumns is the one list of result columns: every format writes it in its order, and the column
// table of docs/formats.md and its descriptions of the JSON and CSV outputs name exactly those columns.
#include "sideslip/eval/metric_columns.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sideslip/eval/result_json.hpp"
#include "sideslip/reports/run_report.hpp"

namespace sideslip {
namespace {

// docs/formats.md, where the results' columns are described.
std::string formats_page() {
  std::ifstream in(std::string(SIDESLIP_SOURCE_DIR) + "/docs/formats.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> column_keys() {
  std::vector<std::string> keys;
  for (const MetricColumn& c : kMetricColumns) keys.emplace_back(c.key);
  return keys;
}

// The text after `marker` up to the next blank line, with line breaks read as nothing (wrapped code spans).
std::string paragraph_after(const std::string& text, const std::string& marker) {
  const std::size_t at = text.find(marker);
  if (at == std::string::npos) return "";
  const std::size_t end = text.find("\n\n", at);
  std::string p = text.substr(at + marker.size(), end - at - marker.size());
  std::string joined;
  for (char ch : p)
    if (ch != '\n') joined += ch;
  return joined;
}

TEST(MetricColumns, KeysAreUniqueAndEachColumnHasItsField) {
  std::set<std::string> seen;
  for (const MetricColumn& c : kMetricColumns) {
    EXPECT_TRUE(seen.insert(std::string(c.key)).second) << c.key;
    EXPECT_EQ(!c.is_count(), c.statistic != nullptr) << c.key;
    EXPECT_EQ(c.is_count(), c.count != nullptr) << c.key;
    EXPECT_GE(c.table_width, c.table_header.size()) << c.key;
  }
}

TEST(MetricColumns, EveryFormatWritesEveryColumnInOrder) {
  Metrics m;
  m.estimator = "x";
  const std::string csv = format_results_csv(std::span<const Metrics>(&m, 1));
  std::string expected = "estimator";
  for (const std::string& k : column_keys()) expected += "," + k;
  EXPECT_EQ(csv.substr(0, csv.find('\n')), expected);
  const nlohmann::json j = metrics_to_json(m);
  EXPECT_EQ(j.size(), kMetricColumns.size() + 1);
  for (const std::string& k : column_keys()) EXPECT_TRUE(j.contains(k)) << k;
  // The shard files read back what they wrote.
  m.max_abs_deg = 1.5;
  m.counts.reset_steps = 7;
  m.counts.steps = 9;
  const Metrics back = metrics_from_json(metrics_to_json(m));
  EXPECT_EQ(back.max_abs_deg, 1.5);
  EXPECT_EQ(back.counts, m.counts);
  // Without σβ the uncertainty scores are null and come back as NaN; with one, as written.
  EXPECT_TRUE(metrics_to_json(m).at("nees_mean").is_null());
  EXPECT_TRUE(std::isnan(back.nees_mean));
  m.nees_mean = 1.25;
  m.coverage_95 = 0.9;
  EXPECT_EQ(metrics_from_json(metrics_to_json(m)).nees_mean, 1.25);
  EXPECT_EQ(metrics_from_json(metrics_to_json(m)).coverage_95, 0.9);
}

TEST(MetricColumns, FormatsPageTableNamesEveryColumnInOrder) {
  const std::string text = formats_page();
  const std::size_t at = text.find("Columns of the results, in every format:");
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = text.find("\n\n", text.find("|---|", at));
  std::istringstream table(text.substr(at, end - at));
  std::vector<std::string> named;
  const std::regex code("`([a-z0-9_]+)`");
  for (std::string line; std::getline(table, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string first_cell = line.substr(0, line.find('|', 1));
    for (auto it = std::sregex_iterator(first_cell.begin(), first_cell.end(), code);
         it != std::sregex_iterator(); ++it)
      named.push_back((*it)[1]);
  }
  EXPECT_EQ(named, column_keys());
}

TEST(MetricColumns, FormatsPageJsonAndCsvDescriptionsNameEveryColumn) {
  const std::string text = formats_page();
  const std::string csv = paragraph_after(text, "`--format csv` prints the header `");
  std::string expected = "estimator";
  for (const std::string& k : column_keys()) expected += "," + k;
  EXPECT_EQ(csv.substr(0, csv.find('`')), expected);
  const std::string json = paragraph_after(text, "`--format json` prints one object on one line:");
  for (const std::string& k : column_keys()) EXPECT_NE(json.find("\"" + k + "\": …"), std::string::npos) << k;
}

}  // namespace
}  // namespace sideslip
