// The floors of the house (issue 15): the component graph of src/ and include/sideslip/ has no cycle, and
// every include goes down the floor table below.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "architecture/component_graph.hpp"
#include "architecture/repository_files.hpp"

namespace sideslip::architecture {
namespace {

// The floors, lowest first. docs/architecture.md, section "The floors", draws the same floors
// (TheReadmeDrawsTheSameFloors holds it to this table). A component may include itself and anything on a
// lower floor, nothing beside or above it.
const std::map<std::string, int> kFloorOf = {
    {"core", 0},                                                    // units, signals, vehicle, error
    {"formats", 1}, {"models", 1},                                  // file formats; the single-track model
    {"estimators", 2}, {"sensors", 2}, {"signals", 2}, {"sim", 2},  // the parts, beside each other
    {"external", 3},                                                // processes, recorded estimates
    {"eval", 4},                                                    // one run: lockstep, metrics
    {"config", 5},                                                  // JSON → every part's settings
    {"truth", 6},                                                   // a log or a simulation → truth
    {"sweep", 7},                                                   // cases × grid × seeds
    {"reports", 8},                                                 // tables, traces, result files
    {"cli", 9},                                                     // the commands
};


ComponentGraph graph_of(const std::vector<std::pair<std::string, std::string>>& edges) {
  ComponentGraph g;
  int line = 1;
  for (const auto& [from, to] : edges) {
    g[from].try_emplace(to, IncludeSite{"src/" + from + "/x.cpp", line++});
    g.try_emplace(to);
  }
  return g;
}

// ---- The graph logic on hand-made graphs (so that the live tests below can fail).

TEST(ComponentOf, FirstFolderOrCore) {
  EXPECT_EQ(component_of_file("src/eval/metrics.cpp"), "eval");
  EXPECT_EQ(component_of_file("src/cli/main.cpp"), "cli");
  EXPECT_EQ(component_of_file("include/sideslip/estimators/aoki_observer.hpp"), "estimators");
  EXPECT_EQ(component_of_file("include/sideslip/units.hpp"), "core");
  EXPECT_EQ(component_of_file("tests/eval/metrics_test.cpp"), std::nullopt);
  EXPECT_EQ(component_of_include("formats/maneuver_csv.hpp"), "formats");
  EXPECT_EQ(component_of_include("signals.hpp"), "core");
}

TEST(ComponentOf, ReadsOnlyProjectIncludes) {
  ComponentGraph g;
  add_includes(g, "eval", "src/eval/runner.cpp",
               {"#include \"sideslip/eval/runner.hpp\"", "#include <vector>", "#include \"local.hpp\"",
                "  #  include \"sideslip/signals.hpp\"", "// #include \"sideslip/cli/x.hpp\" (a comment)",
                "#include \"sideslip/estimators/estimator.hpp\""});
  ASSERT_EQ(g.at("eval").size(), 3u);
  EXPECT_EQ(g.at("eval").at("core").line, 4);
  EXPECT_EQ(g.at("eval").at("estimators").file, "src/eval/runner.cpp");
  EXPECT_TRUE(g.at("eval").contains("eval"));
  EXPECT_FALSE(g.contains("cli"));
}

TEST(FindCycles, FindsACycleAndPrintsIt) {
  const ComponentGraph g = graph_of({{"eval", "io"}, {"io", "eval"}, {"io", "core"}, {"eval", "eval"}});
  EXPECT_EQ(find_cycles(g), (std::vector<std::string>{"eval -> io -> eval"}));
  const ComponentGraph longer = graph_of({{"a", "b"}, {"b", "c"}, {"c", "a"}, {"c", "d"}});
  EXPECT_EQ(find_cycles(longer), (std::vector<std::string>{"a -> b -> c -> a"}));
}

TEST(FindCycles, AcyclicGraphWithSelfEdgesAndDiamondsPasses) {
  const ComponentGraph g = graph_of({{"cli", "eval"},
                                     {"cli", "sim"},
                                     {"eval", "sim"},
                                     {"sim", "core"},
                                     {"eval", "core"},
                                     {"core", "core"}});
  EXPECT_TRUE(find_cycles(g).empty()) << joined(find_cycles(g));
}

TEST(FloorViolations, FlagsSameFloorUpwardAndUnknown) {
  const ComponentGraph g = graph_of({{"cli", "eval"},        // down: fine
                                     {"sim", "estimators"},  // same floor
                                     {"formats", "eval"},    // up
                                     {"io", "core"}});       // io has no floor
  EXPECT_EQ(
      floor_violations(g, kFloorOf),
      (std::vector<std::string>{
          "component 'io' (e.g. src/io/x.cpp) has no floor in the table: place the new folder on a floor "
          "deliberately",
          "formats (floor 1) includes eval (floor 4), a higher floor: src/formats/x.cpp:3",
          "sim (floor 2) includes estimators (floor 2), the same floor: src/sim/x.cpp:2"}));
  EXPECT_TRUE(
      floor_violations(graph_of({{"cli", "reports"}, {"reports", "core"}, {"core", "core"}}), kFloorOf)
          .empty());
}

// ---- The tree itself.


TEST(IncludeGraph, HasNoCycle) {
  const ComponentGraph graph = component_graph_of(kRoot);
  ASSERT_TRUE(graph.contains("core")) << "no sources found under " << kRoot;
  const std::vector<std::string> cycles = find_cycles(graph);
  EXPECT_TRUE(cycles.empty()) << "cycles in the component graph:\n" << joined(cycles);
}

TEST(IncludeGraph, EveryIncludeGoesDownTheFloors) {
  const std::vector<std::string> violations = floor_violations(component_graph_of(kRoot), kFloorOf);
  EXPECT_TRUE(violations.empty()) << joined(violations);
}

// docs/architecture.md ("The floors") draws the floors of kFloorOf: every folder on its floor (" 4  eval",
// several on one line for a shared floor), nothing more.
TEST(IncludeGraph, TheArchitecturePageDrawsTheSameFloors) {
  const std::vector<std::string> lines = split_lines(read_text(kRoot / "docs/architecture.md"));
  const auto heading = std::find(lines.begin(), lines.end(), "## The floors");
  ASSERT_NE(heading, lines.end()) << "docs/architecture.md has no '## The floors' section";
  auto open = std::find(heading, lines.end(), "```");
  ASSERT_NE(open, lines.end());
  static const std::regex floor_line(R"re(^\s*(\d+)\s+(.*)$)re");
  static const std::regex folder(R"re(^[a-z]+$)re");
  std::map<std::string, int> drawn;
  for (auto it = open + 1; it != lines.end() && *it != "```"; ++it) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(*it, m, floor_line)) << "not a floor line: " << *it;
    // The folders, then the description: cells two or more spaces apart, a folder one lowercase word.
    static const std::regex cell(R"re(\S+(?: \S+)*)re");
    const std::string rest = m[2].str();
    for (auto c = std::sregex_iterator(rest.begin(), rest.end(), cell); c != std::sregex_iterator(); ++c) {
      if (!std::regex_match(c->str(), folder)) break;
      drawn[c->str()] = std::stoi(m[1].str());
    }
  }
  EXPECT_EQ(drawn, kFloorOf);
}

// estimator.hpp promises that estimators are pure math: they include only core, each other and the
// vehicle models (models/, pure math too, where the tree has it), and no header that opens files,
// processes or pipes (those live in external/, one floor up).
TEST(IncludeGraph, EstimatorsArePureMath) {
  static const std::regex system_include(R"re(^\s*#\s*include\s*<([^>]+)>)re");
  const std::set<std::string> io_headers = {"fstream", "iostream", "cstdio",   "filesystem", "unistd.h",
                                            "spawn.h", "poll.h",   "fcntl.h",  "signal.h",   "sys/wait.h",
                                            "thread",  "nlohmann/json.hpp"};
  std::vector<std::string> found;
  for (const char* folder : {"src/estimators", "include/sideslip/estimators"}) {
    for (const fs::path& file : files_under(kRoot / folder)) {
      const std::vector<std::string> lines = split_lines(read_text(file));
      ComponentGraph g;
      add_includes(g, "estimators", relative_name(file, kRoot), lines);
      for (const auto& [to, site] : g.at("estimators")) {
        if (to != "estimators" && to != kCoreComponent && to != "models")
          found.push_back(site.file + ":" + std::to_string(site.line) + " includes " + to);
      }
      for (std::size_t k = 0; k < lines.size(); ++k) {
        std::smatch m;
        if (std::regex_search(lines[k], m, system_include) && io_headers.contains(m[1].str()))
          found.push_back(relative_name(file, kRoot) + ":" + std::to_string(k + 1) + " includes <" +
                          m[1].str() + ">");
      }
    }
  }
  EXPECT_TRUE(found.empty()) << joined(found);
}

}  // namespace
}  // namespace sideslip::architecture
