// Issue 27 class 1: no output ever destroys an input, in every command. The table below enumerates each
// command, each of its outputs (the output flags, the files of an output directory, standard output)
// and each of its inputs; every output is pointed at every input in three ways (the same path, a
// symlink, a hard link) and the command must exit 2 naming the input, with the input byte for byte as
// it was. One check function serves them all (formats/atomic_file.hpp check_output_targets).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "bad_input_check.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {


// The inputs of one invocation, copied into the scratch dir under these names.
struct Inputs {
  std::string log, vehicle, config, sweep, shard;
};

Inputs make_inputs(const ScratchDir& d) {
  Inputs in;
  in.log = file(d, "log.csv", slurp(kSineLogFile));
  in.vehicle = file(d, "vehicle.json", slurp(kBigSuvFile));
  in.config = file(d, "config.json", "{\"seed\": 3}");
  in.sweep = file(d, "sweep.json",
                  "{\"seeds\": 1, \"proposed\": \"fw\", \"run\": {\"vehicle\": \"" + in.vehicle +
                      "\", \"estimators\": {\"ids\": [\"fw\"]}}, \"cases\": [{\"name\": \"c\", \"file\": \"" +
                      in.log + "\"}]}");
  in.shard = (d / "shards" / "shard_1_of_2.json").string();
  return in;
}

// One output of one command: `args` builds the command line given the inputs and the output's path
// (for an output directory: the directory, with `file_in_dir` the file of it that is pointed at the
// input); `inputs` names the inputs the command reads.
struct OutputCase {
  std::string name;
  std::function<std::vector<std::string>(const Inputs&, const std::string& out)> args;
  std::vector<std::string Inputs::*> inputs;
  std::string file_in_dir;  // empty: `out` is the output file itself
};

const std::vector<OutputCase>& outputs() {
  static const std::vector<OutputCase> cases = {
      {"RunTrace",
       [](const Inputs& in, const std::string& out) {
         return std::vector<std::string>{"run", in.log, "--vehicle", in.vehicle, "--config", in.config,
                                         "--trace", out};
       },
       {&Inputs::log, &Inputs::vehicle, &Inputs::config},
       ""},
      {"SimulateOutput",
       [](const Inputs& in, const std::string& out) {
         return std::vector<std::string>{"simulate", "--maneuver", "dlc", "--speed-kmh", "80", "--vehicle",
                                         in.vehicle, "-o",         out};
       },
       {&Inputs::vehicle},
       ""},
      {"IdentifyOutput",
       [](const Inputs& in, const std::string& out) {
         return std::vector<std::string>{"identify", in.log, "--vehicle", in.vehicle, "--config", in.config,
                                         "-o",       out};
       },
       {&Inputs::log, &Inputs::vehicle, &Inputs::config},
       ""},
      {"SweepOutResultsJson",
       [](const Inputs& in, const std::string& out) {
         return std::vector<std::string>{"sweep", in.sweep, "--out", out, "--jobs", "1"};
       },
       {&Inputs::sweep, &Inputs::log, &Inputs::vehicle},
       "results.json"},
      {"SweepOutManifest",
       [](const Inputs& in, const std::string& out) {
         return std::vector<std::string>{"sweep", in.sweep, "--out", out, "--jobs", "1"};
       },
       {&Inputs::sweep},
       "manifest.json"},
      {"SweepOutShard",
       [](const Inputs& in, const std::string& out) {
         return std::vector<std::string>{"sweep", in.sweep, "--out", out, "--shard", "1/2", "--jobs", "1"};
       },
       {&Inputs::sweep, &Inputs::log, &Inputs::vehicle},
       "shard_1_of_2.json"},
      {"MergeOutTables",
       [](const Inputs& in, const std::string& out) {
         return std::vector<std::string>{"merge", fs::path(in.shard).parent_path().string(), "--out", out};
       },
       {&Inputs::shard},
       "tables.md"},
  };
  return cases;
}

enum class Way { kSamePath, kSymlink, kHardLink };

std::string way_name(Way w) {
  return w == Way::kSamePath ? "same path" : w == Way::kSymlink ? "symlink" : "hard link";
}

// Makes `target` refer to `input` the given way (kSamePath: `target` is `input` itself).
std::string point_at(const std::string& input, const fs::path& target, Way way) {
  if (way == Way::kSamePath) return input;
  fs::create_directories(target.parent_path());
  if (way == Way::kSymlink) {
    fs::create_symlink(input, target);
  } else {
    fs::create_hard_link(input, target);
  }
  return target.string();
}

// The shard files merge reads, written by a real two-shard sweep.
void write_shards(const Inputs& in, const ScratchDir& d) {
  for (const std::string shard : {"1/2", "2/2"}) {
    const Outcome o = run_sideslip(
        {"sweep", in.sweep, "--out", (d / "shards").string(), "--shard", shard, "--jobs", "1"}, d.path());
    ASSERT_EQ(o.code, 0) << o.err;
  }
}

TEST(OutputsNeverDestroyInputs, EveryOutputOfEveryCommandRefusesEveryInputEveryWay) {
  int checked = 0;
  for (const OutputCase& c : outputs()) {
    for (const auto member : c.inputs) {
      // An output directory's file cannot have an input's path unless --out holds the input (the
      // catalogue's SweepOutputOntoItsConfig): links only.
      for (const Way way : {Way::kSamePath, Way::kSymlink, Way::kHardLink}) {
        if (!c.file_in_dir.empty() && way == Way::kSamePath) continue;
        const ScratchDir d("no_clobber_" + std::to_string(checked));
        const Inputs in = make_inputs(d);
        if (member == &Inputs::shard) write_shards(in, d);
        const std::string input = in.*member;
        const std::string before = slurp(input);
        const std::string out = c.file_in_dir.empty()
                                    ? point_at(input, d / "out" / "target", way)
                                    : (point_at(input, d / "out" / c.file_in_dir, way), (d / "out").string());
        const Outcome o = run_sideslip(c.args(in, out), d.path());
        EXPECT_EQ(o.signal, 0) << c.name;
        EXPECT_EQ(o.code, 2) << c.name << " onto " << input << " (" << way_name(way) << "): " << o.err;
        EXPECT_NE(o.err.find("is the input file"), std::string::npos) << c.name << ": " << o.err;
        EXPECT_TRUE(o.out.empty()) << c.name;
        EXPECT_EQ(slurp(input), before) << c.name << " (" << way_name(way) << ") changed " << input;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 3 * (3 + 1 + 3) + 2 * (3 + 1 + 3 + 1));
}

// Standard output appended to an input (`run LOG >> LOG`): every command that reads a file refuses
// before its work, and the input keeps its bytes.
TEST(OutputsNeverDestroyInputs, StandardOutputOntoAnInputIsRefusedByEveryCommand) {
  const ScratchDir d("no_clobber_stdout");
  const Inputs in = make_inputs(d);
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"run '" + in.log + "' --vehicle '" + in.vehicle + "'", in.log},
      {"run '" + in.log + "' --vehicle '" + in.vehicle + "' --config '" + in.config + "'", in.config},
      {"identify '" + in.log + "' --vehicle '" + in.vehicle + "' -o '" + (d / "fit.json").string() +
           "' --format json",
       in.vehicle},
      {"simulate --maneuver dlc --speed-kmh 80 --vehicle '" + in.vehicle + "' -o '" +
           (d / "sim.csv").string() + "'",
       in.vehicle},
      {"sweep '" + in.sweep + "' --out '" + (d / "sw").string() + "' --jobs 1", in.sweep},
  };
  for (const auto& [args, input] : commands) {
    const std::string before = slurp(input);
    // simulate's maneuver file is a shipped one: found through the data directory from any cwd.
    const std::string command = "SIDESLIP_DATA_DIR='" + std::string(SIDESLIP_SOURCE_DIR) + "' '" + kExe + "' " + args +
                                " >>'" + input + "' 2>'" + (d / "err").string() + "'";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << args;
    EXPECT_EQ(WEXITSTATUS(status), 2) << args << "\n" << slurp(d / "err");
    EXPECT_NE(slurp(d / "err").find("standard output: is the input file '" + input + "'"), std::string::npos)
        << slurp(d / "err");
    EXPECT_EQ(slurp(input), before) << args;
    EXPECT_FALSE(fs::exists(d / "fit.json"));
    EXPECT_FALSE(fs::exists(d / "sim.csv"));
  }
}

// `--trace /dev/stdout` with stdout redirected to a file: the descriptor is continued, so the file holds
// the trace and then the results (the atomic rename used to replace it with the trace alone). Into a
// pipe it streams the same bytes.
TEST(OutputsNeverDestroyInputs, TraceToDevStdoutKeepsTheResultsInARedirectedFileAndAPipe) {
  const ScratchDir d("trace_dev_stdout");
  const std::string base = "'" + kExe + "' run '" + kSineLogFile + "' --vehicle '" + kBigSuvFile + "' --format csv";
  ASSERT_EQ(std::system((base + " --trace '" + (d / "trace.csv").string() + "' >'" +
                         (d / "results.csv").string() + "' 2>/dev/null")
                            .c_str()),
            0);
  const std::string expected = slurp(d / "trace.csv") + slurp(d / "results.csv");
  ASSERT_EQ(std::system((base + " --trace /dev/stdout >'" + (d / "out.txt").string() + "' 2>/dev/null").c_str()),
            0);
  EXPECT_EQ(slurp(d / "out.txt"), expected);
  ASSERT_EQ(std::system((base + " --trace /dev/stdout 2>/dev/null | cat >'" + (d / "piped.txt").string() + "'")
                            .c_str()),
            0);
  EXPECT_EQ(slurp(d / "piped.txt"), expected);
  // /dev/fd/1 and /proc/self/fd/1 are the same descriptor.
  ASSERT_EQ(std::system((base + " --trace /dev/fd/1 >'" + (d / "fd.txt").string() + "' 2>/dev/null").c_str()), 0);
  EXPECT_EQ(slurp(d / "fd.txt"), expected);
}

}  // namespace
}  // namespace sideslip::testing
