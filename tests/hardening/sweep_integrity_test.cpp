// Issue 27 class 5: sweep, shard and merge integrity. One writer per output directory (a held lock
// refuses the second, naming the first); merge refuses records no sweep writes (max below the mean,
// negative errors, non-finite values); user text in tables.md cannot break the Markdown tables.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bad_input_check.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {


std::string sweep_config(const ScratchDir& d, const std::string& case_name = "c") {
  const nlohmann::json j = {{"seeds", 2},
                            {"proposed", "fw"},
                            {"run", {{"vehicle", kBigSuvFile}, {"estimators", {{"ids", {"aoki", "fw"}}}}}},
                            {"cases", {{{"name", case_name}, {"file", kSineLogFile}}}}};
  return file(d, "s.json", j.dump());
}

TEST(SweepIntegrity, ASecondWriterOfTheSameOutRefusesNamingTheFirst) {
  const ScratchDir d("sweep_lock");
  const std::string config = sweep_config(d);
  const fs::path out = d / "out";
  fs::create_directories(out);
  // This process holds the lock, as a running sweep does.
  const int fd = ::open((out / ".sideslip-sweep.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string pid = std::to_string(::getpid());
  ASSERT_EQ(::write(fd, pid.data(), pid.size()), static_cast<ssize_t>(pid.size()));
  const Outcome refused = run_sideslip({"sweep", config, "--out", out.string(), "--jobs", "1"}, d.path());
  EXPECT_EQ(refused.code, 2) << refused.err;
  EXPECT_NE(refused.err.find("another sideslip (pid " + pid + ") is writing this output directory"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(out / "results.json"));
  const Outcome merge = run_sideslip({"merge", d.path().string(), "--out", out.string()}, d.path());
  EXPECT_EQ(merge.code, 2) << merge.err;
  ::close(fd);  // the first writer ends: the lock is free
  const Outcome after = run_sideslip({"sweep", config, "--out", out.string(), "--jobs", "1"}, d.path());
  EXPECT_EQ(after.code, 0) << after.err;
  EXPECT_TRUE(fs::exists(out / "manifest.json"));
}

TEST(SweepIntegrity, MergeRefusesImpossibleRecords) {
  const ScratchDir d("merge_impossible");
  const std::string config = sweep_config(d);
  for (const std::string shard : {"1/2", "2/2"}) {
    const Outcome o = run_sideslip(
        {"sweep", config, "--out", (d / "shards").string(), "--shard", shard, "--jobs", "1"}, d.path());
    ASSERT_EQ(o.code, 0) << o.err;
  }
  const fs::path shard = d / "shards" / "shard_1_of_2.json";
  const std::string original = slurp(shard);
  // The shards as written merge.
  const Outcome good =
      run_sideslip({"merge", (d / "shards").string(), "--out", (d / "ok").string()}, d.path());
  ASSERT_EQ(good.code, 0) << good.err;
  const std::vector<std::pair<std::string, double>> edits = {
      {"max_abs_deg", 0.0}, {"mean_abs_deg", -0.5}, {"rms_deg", 1e-9}, {"p95_abs_deg", -1.0}};
  for (const auto& [key, value] : edits) {
    nlohmann::json j = nlohmann::json::parse(original);
    j["runs"][0]["results"][0][key] = value;
    write_file(shard, j.dump() + "\n");
    const Outcome o =
        run_sideslip({"merge", (d / "shards").string(), "--out", (d / "bad").string()}, d.path());
    EXPECT_EQ(o.code, 2) << key << ": " << o.err;
    EXPECT_NE(o.err.find("shard_1_of_2.json: run "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("impossible record: "), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(d / "bad" / "results.json"));
  }
}

// Each shard records the hash of every input; shards computed on two versions of the case's log do not
// merge (they used to mix into one table), and the shards of one version do.
TEST(SweepIntegrity, MergeRefusesShardsOfTwoVersionsOfAnInput) {
  const ScratchDir d("merge_versions");
  const std::string log = file(d, "log.csv", slurp(kSineLogFile));
  const nlohmann::json j = {{"seeds", 2},
                            {"proposed", "fw"},
                            {"run", {{"vehicle", kBigSuvFile}, {"estimators", {{"ids", {"aoki", "fw"}}}}}},
                            {"cases", {{{"name", "c"}, {"file", log}}}}};
  const std::string config = file(d, "s.json", j.dump());
  const auto shard = [&](const std::string& k) {
    const Outcome o = run_sideslip(
        {"sweep", config, "--out", (d / "shards").string(), "--shard", k, "--jobs", "1"}, d.path());
    ASSERT_EQ(o.code, 0) << o.err;
  };
  shard("1/2");
  shard("2/2");
  const nlohmann::json written = nlohmann::json::parse(slurp(d / "shards" / "shard_1_of_2.json"));
  ASSERT_TRUE(written.contains("inputs"));
  EXPECT_TRUE(written["inputs"].contains(log));
  EXPECT_TRUE(written["inputs"].contains(config));
  const Outcome same =
      run_sideslip({"merge", (d / "shards").string(), "--out", (d / "ok").string()}, d.path());
  ASSERT_EQ(same.code, 0) << same.err;
  // The log edited (one value), then the second shard run again.
  std::string edited = slurp(log);
  const std::size_t at = edited.rfind("80.0");
  ASSERT_NE(at, std::string::npos);
  edited.replace(at, 4, "80.1");
  write_file(log, edited);
  shard("2/2");
  const Outcome mixed =
      run_sideslip({"merge", (d / "shards").string(), "--out", (d / "bad").string()}, d.path());
  EXPECT_EQ(mixed.code, 2) << mixed.err;
  EXPECT_NE(mixed.err.find("shard_1_of_2.json (shard 1/2) and "), std::string::npos) << mixed.err;
  EXPECT_NE(mixed.err.find("were computed on different versions of '" + log + "'"), std::string::npos)
      << mixed.err;
  EXPECT_FALSE(fs::exists(d / "bad" / "results.json"));
}

TEST(SweepIntegrity, APipeOrALineEndInACaseNameCannotBreakTablesMd) {
  const ScratchDir d("tables_escape");
  const Outcome o = run_sideslip(
      {"sweep", sweep_config(d, "left|right\nnext"), "--out", (d / "out").string(), "--jobs", "1"}, d.path());
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string tables = slurp(d / "out" / "tables.md");
  EXPECT_NE(tables.find("| left\\|right next"), std::string::npos) << tables;
  EXPECT_EQ(tables.find("left|right"), std::string::npos) << tables;
  // Every table row has the cell count of its header row.
  std::size_t header_pipes = 0;
  std::size_t start = 0;
  for (std::size_t nl; (nl = tables.find('\n', start)) != std::string::npos; start = nl + 1) {
    const std::string line = tables.substr(start, nl - start);
    if (!line.starts_with("|")) {
      header_pipes = 0;
      continue;
    }
    std::size_t pipes = 0;
    for (std::size_t i = 0; i < line.size(); ++i)
      if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) ++pipes;
    if (header_pipes == 0) header_pipes = pipes;
    EXPECT_EQ(pipes, header_pipes) << line;
  }
}

}  // namespace
}  // namespace sideslip::testing
