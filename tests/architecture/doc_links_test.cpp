// The repository stands alone (issue 15): every relative Markdown link resolves to a file inside it
// (and its #anchor to a heading there), and no file refers to the documents a fresh clone lacks. Code,
// tests and scripts cite the docs by path and anchor (`docs/formats.md#units`, issue 25): every such
// citation resolves the same way, and none cites a README section by its title, which nothing checks.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "architecture/markdown_links.hpp"
#include "architecture/repository_files.hpp"

namespace sideslip::architecture {
namespace {


bool is_inside(const fs::path& file, const fs::path& root) {
  const fs::path rel = fs::weakly_canonical(file).lexically_relative(fs::weakly_canonical(root));
  return !rel.empty() && *rel.begin() != "..";
}

// The Markdown file a link to `target` shows: a folder shows its README.md.
fs::path shown_file(const fs::path& target) {
  return fs::is_directory(target) ? target / "README.md" : target;
}

// Why the link `target`, written in `from` (a Markdown file under `root`), does not resolve; empty when
// it does. Anchors are read from the target's headings (`anchors_of` caches them per file).
std::string broken_link_reason(const fs::path& root, const fs::path& from, const std::string& target,
                               std::map<fs::path, std::set<std::string>>& anchors_of) {
  const std::size_t hash = target.find('#');
  const std::string path_part = percent_decoded(target.substr(0, hash));
  const std::string anchor = hash == std::string::npos ? "" : percent_decoded(target.substr(hash + 1));
  fs::path resolved = from;
  if (!path_part.empty()) {
    resolved = path_part.front() == '/' ? root / path_part.substr(1) : from.parent_path() / path_part;
  }
  resolved = resolved.lexically_normal();
  if (!is_inside(resolved, root)) return "points outside the repository";
  if (!fs::exists(resolved)) return "no such file";
  if (anchor.empty()) return "";
  const fs::path shown = shown_file(resolved);
  if (shown.extension() != ".md" || !fs::is_regular_file(shown))
    return "an anchor into a file that is not Markdown";
  auto it = anchors_of.find(shown);
  if (it == anchors_of.end())
    it = anchors_of.emplace(shown, markdown_anchors(split_lines(read_text(shown)))).first;
  if (!it->second.contains(anchor)) return "no heading with anchor #" + anchor;
  return "";
}

std::vector<std::string> broken_links_under(const fs::path& root) {
  std::vector<std::string> broken;
  std::map<fs::path, std::set<std::string>> anchors_of;
  for (const fs::path& file : files_under(root)) {
    if (file.extension() != ".md") continue;
    for (const MarkdownLink& link : markdown_links(split_lines(read_text(file)))) {
      if (is_external(link.target)) continue;
      const std::string reason = broken_link_reason(root, file, link.target, anchors_of);
      if (!reason.empty()) {
        broken.push_back(relative_name(file, root) + ":" + std::to_string(link.line) + ": link '" +
                         link.target + "': " + reason);
      }
    }
  }
  return broken;
}

// The texts that name documents outside the repository.
// Spelt in two pieces so that this file does not itself hold the references it looks for.
const std::vector<std::string> kOutsideReferences = {std::string("..") + "/shared",
                                                     std::string("DESIGN") + ".md"};

bool is_scanned_text(const fs::path& file, const std::string& text) {
  if (file.extension() == ".csv") return false;  // data, not prose
  return text.find('\0') == std::string::npos;   // binary files hold NUL bytes
}

// The files a reader of the sources sees: code, tests, docs, configs, scripts, the data folders' READMEs
// and the top-level README and CMakeLists. This test folder itself names the texts and is skipped.
std::vector<fs::path> scanned_files(const fs::path& root) {
  std::vector<fs::path> files;
  for (const char* folder : {"src", "include", "tests", "docs", "configs", "scripts"}) {
    for (const fs::path& f : files_under(root / folder)) {
      if (relative_name(f, root).starts_with("tests/architecture/")) continue;
      files.push_back(f);
    }
  }
  if (fs::is_directory(root / "data")) {
    for (const auto& entry : fs::directory_iterator(root / "data")) {
      if (!entry.is_directory()) continue;
      for (const auto& inner : fs::directory_iterator(entry.path())) {
        if (inner.is_regular_file() && inner.path().filename().string().starts_with("README")) {
          files.push_back(inner.path());
        }
      }
    }
  }
  for (const char* top : {"README.md", "CMakeLists.txt"}) {
    if (fs::is_regular_file(root / top)) files.push_back(root / top);
  }
  return files;
}

std::vector<std::string> outside_references_under(const fs::path& root) {
  std::vector<std::string> found;
  for (const fs::path& file : scanned_files(root)) {
    const std::string text = read_text(file);
    if (!is_scanned_text(file, text)) continue;
    const std::vector<std::string> lines = split_lines(text);
    for (std::size_t k = 0; k < lines.size(); ++k) {
      for (const std::string& needle : kOutsideReferences) {
        if (lines[k].find(needle) != std::string::npos) {
          found.push_back(relative_name(file, root) + ":" + std::to_string(k + 1) + ": refers to '" + needle +
                          "', which a fresh clone does not have");
        }
      }
    }
  }
  return found;
}

// The citations of docs by anchor in the code, tests and scripts: `docs/NAME.md#anchor` and
// `README.md#anchor` resolve from the repository root; a README cited by section title
// (README "Config", README section "…") is named too, since no anchor holds it to a heading.
std::vector<std::string> broken_citations_under(const fs::path& root) {
  static const std::regex cited(R"re(((?:docs/[\w/.-]+|README)\.md)#([\w.-]+))re");
  static const std::regex by_title(R"re(\bREADME(?:'s)?,? (?:section |sections )?"|\bREADME,? section\b)re");
  std::vector<std::string> broken;
  std::map<fs::path, std::set<std::string>> anchors_of;
  for (const fs::path& file : scanned_files(root)) {
    if (file.extension() == ".md") continue;  // Markdown links are checked above
    const std::string text = read_text(file);
    if (!is_scanned_text(file, text)) continue;
    const std::vector<std::string> lines = split_lines(text);
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const std::string where = relative_name(file, root) + ":" + std::to_string(k + 1) + ": ";
      for (auto m = std::sregex_iterator(lines[k].begin(), lines[k].end(), cited);
           m != std::sregex_iterator(); ++m) {
        const std::string target = (*m)[1].str() + "#" + (*m)[2].str();
        const std::string reason = broken_link_reason(root, root / "CITING", target, anchors_of);
        if (!reason.empty()) broken.push_back(where + "cites '" + target + "': " + reason);
      }
      if (std::regex_search(lines[k], by_title))
        broken.push_back(where + "cites a README section by its title; cite docs/PAGE.md#anchor");
    }
  }
  return broken;
}


// ---- The checker on hand-made input (so that the live tests below can fail).

TEST(GithubSlug, FollowsGithubRules) {
  EXPECT_EQ(github_slug("`sideslip run`"), "sideslip-run");
  EXPECT_EQ(github_slug("Aoki observer (eqs 1-5)"), "aoki-observer-eqs-1-5");
  EXPECT_EQ(github_slug("Beyond one machine: shards"), "beyond-one-machine-shards");
  EXPECT_EQ(github_slug("Kinematic EKF (eqs 12-26)"), "kinematic-ekf-eqs-12-26");
  EXPECT_EQ(github_slug("Low µ — split µ"), "low-µ--split-µ");  // the dash goes, both spaces stay
  EXPECT_EQ(github_slug("A [link](x.md) here"), "a-link-here");
  EXPECT_EQ(github_slug("snake_case key"), "snake_case-key");
}

TEST(MarkdownAnchors, NumbersDuplicatesAndIgnoresCode) {
  const std::set<std::string> anchors =
      markdown_anchors({"# Title", "## Usage", "```", "## Not a heading", "```", "## Usage", "Setext",
                        "===", "<a id=\"explicit\"></a>"});
  EXPECT_EQ(anchors, (std::set<std::string>{"title", "usage", "usage-1", "setext", "explicit"}));
}

TEST(MarkdownLinks, FindsLinksOutsideCodeOnly) {
  const std::vector<MarkdownLink> links = markdown_links(
      {"See [a](docs/a.md) and ![img](fig.png \"t\").", "`[code](no.md)` and [b](<b c.md#x>)", "```",
       "[fenced](no.md)", "```", "", "    [indented](no.md)", "[ref]: docs/ref.md", "[web](https://x.org)",
       "[C]: a correction, not a definition", "[t]: <t.md> \"title\""});
  std::vector<std::string> targets;
  for (const auto& l : links) targets.push_back(std::to_string(l.line) + " " + l.target);
  EXPECT_EQ(targets, (std::vector<std::string>{"1 docs/a.md", "1 fig.png", "2 b c.md#x", "8 docs/ref.md",
                                               "9 https://x.org", "11 t.md"}));
  EXPECT_TRUE(is_external("https://x.org"));
  EXPECT_FALSE(is_external("docs/a.md#x"));
}

class TempTree : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("sideslip_arch_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "docs");
  }
  void TearDown() override { fs::remove_all(root_); }
  void write(const std::string& name, const std::string& text) {
    fs::create_directories((root_ / name).parent_path());
    std::ofstream(root_ / name, std::ios::binary) << text;
  }
  fs::path root_;
};

TEST_F(TempTree, BrokenLinksAndAnchorsAreNamedWithFileAndLine) {
  write("README.md",
        "# Top\n[ok](docs/a.md#part-one)\n[self](#top)\n[gone](docs/missing.md)\n"
        "[bad anchor](docs/a.md#part-two)\n[out](../elsewhere/README.md)\n[dir](docs)\n");
  write("docs/a.md", "# A\n## Part one\n[back](../README.md#top)\n");
  EXPECT_EQ(broken_links_under(root_),
            (std::vector<std::string>{
                "README.md:4: link 'docs/missing.md': no such file",
                "README.md:5: link 'docs/a.md#part-two': no heading with anchor #part-two",
                "README.md:6: link '../elsewhere/README.md': points outside the repository"}));
}

TEST_F(TempTree, OutsideReferencesAreNamedWithFileAndLine) {
  write("src/x.cpp", "// fine\n// see " + kOutsideReferences[0] + "/paper/README.md\n");
  write("docs/y.md", kOutsideReferences[1] + " section 3\n");
  write("data/maneuvers/README.md", "from " + kOutsideReferences[0] + "\n");
  write("data/maneuvers/run.csv", kOutsideReferences[1] + "\n");  // data: not scanned
  write("tests/architecture/self_test.cpp",
        "\"" + kOutsideReferences[0] + "\"\n");  // the checker itself: skipped
  EXPECT_EQ(outside_references_under(root_),
            (std::vector<std::string>{
                "src/x.cpp:2: refers to '" + kOutsideReferences[0] + "', which a fresh clone does not have",
                "docs/y.md:1: refers to '" + kOutsideReferences[1] + "', which a fresh clone does not have",
                "data/maneuvers/README.md:1: refers to '" + kOutsideReferences[0] +
                    "', which a fresh clone does not have"}));
}

TEST_F(TempTree, CitationsInCodeAreCheckedLikeLinks) {
  write("docs/a.md", "# A\n## Part one\n");
  write("src/x.cpp",
        "// docs/a.md#part-one fine\n// docs/a.md#part-two\n// docs/b.md#x\n// (README \"Config\")\n"
        "// README section \"Install\"\n// the README's \"Config\" section\n// a README.md of a folder\n");
  EXPECT_EQ(broken_citations_under(root_),
            (std::vector<std::string>{
                "src/x.cpp:2: cites 'docs/a.md#part-two': no heading with anchor #part-two",
                "src/x.cpp:3: cites 'docs/b.md#x': no such file",
                "src/x.cpp:4: cites a README section by its title; cite docs/PAGE.md#anchor",
                "src/x.cpp:5: cites a README section by its title; cite docs/PAGE.md#anchor",
                "src/x.cpp:6: cites a README section by its title; cite docs/PAGE.md#anchor"}));
}

// ---- The repository itself.

TEST(Repository, EveryDocsCitationInTheCodeResolves) {
  const std::vector<std::string> broken = broken_citations_under(kRoot);
  EXPECT_TRUE(broken.empty()) << joined(broken);
}

TEST(Repository, EveryRelativeMarkdownLinkResolves) {
  const std::vector<std::string> broken = broken_links_under(kRoot);
  EXPECT_TRUE(broken.empty()) << joined(broken);
}

TEST(Repository, NoFileRefersToDocumentsOutsideIt) {
  const std::vector<std::string> found = outside_references_under(kRoot);
  EXPECT_TRUE(found.empty()) << joined(found);
}

}  // namespace
}  // namespace sideslip::architecture
