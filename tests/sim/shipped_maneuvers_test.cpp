// kShippedManeuvers (sim/shipped_maneuvers.hpp) is the one list of the maneuvers `simulate --maneuver`
// admits: held to configs/maneuvers/*.json, to the docs that list them and to its own short form.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sideslip/sim/shipped_maneuvers.hpp"
#include "sim_test_support.hpp"

namespace sideslip::sim {
namespace {

using testing::shipped_maneuver;
using testing::source_path;

std::string shipped_file_text(const std::string& relative) {
  std::ifstream in(source_path(relative));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ShippedManeuvers, AreExactlyTheManeuverFilesAndEachLoads) {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("configs/maneuvers")))
    if (entry.path().extension() == ".json") files.insert(entry.path().stem().string());
  const std::vector<std::string> names = shipped_maneuver_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), files);
  EXPECT_EQ(names.size(), files.size()) << "a name listed twice";
  for (const std::string& name : names) EXPECT_NO_THROW(shipped_maneuver(name)) << name;
}

TEST(ShippedManeuvers, SimulatorDocsListThemInOrder) {
  // docs/simulator.md: "NAME is one of `dlc`, `slalom`, … (`configs/maneuvers/<NAME>.json`, …".
  const std::string doc = shipped_file_text("docs/simulator.md");
  const std::size_t start = doc.find("NAME is one of ");
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = doc.find("(`configs/maneuvers/<NAME>.json`", start);
  ASSERT_NE(end, std::string::npos);
  const std::string sentence = doc.substr(start, end - start);
  std::vector<std::string> listed;
  const std::regex code("`([a-z_]+)`");
  for (auto it = std::sregex_iterator(sentence.begin(), sentence.end(), code); it != std::sregex_iterator(); ++it)
    listed.push_back((*it)[1].str());
  EXPECT_EQ(listed, shipped_maneuver_names());
}

TEST(ShippedManeuvers, ManeuverReadmeHasARowForEach) {
  // configs/maneuvers/README.md, "The shipped maneuvers": one row "| <name>.json | … |" per maneuver.
  const std::string readme = shipped_file_text("configs/maneuvers/README.md");
  std::set<std::string> rows;
  const std::regex row(R"(\n\| ([a-z_]+)\.json \|)");
  for (auto it = std::sregex_iterator(readme.begin(), readme.end(), row); it != std::sregex_iterator(); ++it)
    rows.insert((*it)[1].str());
  const std::vector<std::string> names = shipped_maneuver_names();
  EXPECT_EQ(rows, std::set<std::string>(names.begin(), names.end()));
}

TEST(ShippedManeuvers, SummaryExpandsBackToTheList) {
  // "a | b[_x|_y]" names a, b, b_x, b_y in this order: the short form loses and reorders nothing.
  const std::string summary = shipped_maneuvers_summary();
  std::vector<std::string> names;
  for (std::size_t from = 0; from <= summary.size();) {
    const std::size_t to = std::min(summary.find(" | ", from), summary.size());
    const std::string group = summary.substr(from, to - from);
    from = to + 3;
    const std::size_t open = group.find('[');
    names.push_back(group.substr(0, open));
    if (open == std::string::npos) continue;
    ASSERT_EQ(group.back(), ']') << group;
    std::stringstream variants(group.substr(open + 1, group.size() - open - 2));
    for (std::string variant; std::getline(variants, variant, '|');) names.push_back(group.substr(0, open) + variant);
  }
  EXPECT_EQ(names, shipped_maneuver_names());
  EXPECT_EQ(summary.rfind("dlc | slalom | constant_steer[_mild|_limit] | ", 0), 0u);
}

}  // namespace
}  // namespace sideslip::sim
