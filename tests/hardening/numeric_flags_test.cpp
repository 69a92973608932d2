// Issue 27 class 3: every numeric flag of every command refuses NaN and infinity. The flags are not
// listed here: they are read from each command's --help (every option whose type is FLOAT, INT or UINT),
// so a flag added later is walked too. Each gets nan, inf, -inf and an overflowing 1e999; the run must
// exit 2 with one error line naming the flag, never a crash (`identify --derivative-half-window-s nan`
// was SIGSEGV).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bad_input_check.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {


// The numeric flags of one command, from its help: lines "  --name TYPE..." (short aliases "-o,--x").
std::vector<std::string> numeric_flags(const std::string& command, const ScratchDir& d) {
  const Outcome help = run_sideslip({command, "--help"}, d.path());
  EXPECT_EQ(help.code, 0) << help.err;
  std::vector<std::string> flags;
  std::istringstream in(help.out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string names, type;
    words >> names >> type;
    if (names.rfind("-", 0) != 0) continue;
    if (type.rfind("FLOAT", 0) != 0 && type.rfind("INT", 0) != 0 && type.rfind("UINT", 0) != 0) continue;
    flags.push_back(names.substr(names.rfind(',') == std::string::npos ? 0 : names.rfind(',') + 1));
  }
  return flags;
}

// Arguments that make the command otherwise valid, as (flag, value) pairs (an empty flag: positional).
std::vector<std::pair<std::string, std::string>> base_arguments(const std::string& command,
                                                                const ScratchDir& d) {
  if (command == "run") return {{"", kSineLogFile}};
  if (command == "identify") return {{"", kSineLogFile}, {"-o", (d / "fit.json").string()}};
  if (command == "simulate")
    return {{"--maneuver", "dlc"}, {"--speed-kmh", "80"}, {"-o", (d / "sim.csv").string()}};
  if (command == "sweep") return {{"", kSourceDir + "/configs/paper.json"}, {"--out", (d / "out").string()}};
  return {{"", d.path().string()}};  // merge
}

TEST(NumericFlags, EveryNumericFlagOfEveryCommandRefusesNanAndInfinity) {
  std::size_t walked = 0;
  for (const std::string command : {"run", "simulate", "sweep", "merge", "identify"}) {
    const ScratchDir d("numeric_flags_" + command);
    for (const std::string& flag : numeric_flags(command, d)) {
      ++walked;
      for (const std::string value : {"nan", "NaN", "inf", "-inf", "infinity", "1e999"}) {
        std::vector<std::string> args = {command};
        for (const auto& [f, v] : base_arguments(command, d)) {
          if (f == flag) continue;
          if (!f.empty()) args.push_back(f);
          args.push_back(v);
        }
        args.push_back(flag);
        args.push_back(value);
        const Outcome o = run_sideslip(args, d.path());
        EXPECT_EQ(o.signal, 0) << command << " " << flag << " " << value << ": killed\n" << o.err;
        EXPECT_EQ(o.code, 2) << command << " " << flag << " " << value << "\n" << o.err;
        EXPECT_TRUE(o.out.empty()) << command << " " << flag << " " << value;
        EXPECT_NE(o.err.find(flag), std::string::npos) << command << " " << flag << " " << value << ": "
                                                         << o.err;
        EXPECT_EQ(o.err.find("sideslip: error: "), 0u) << o.err;
        EXPECT_FALSE(fs::exists(d / "fit.json") || fs::exists(d / "sim.csv") || fs::exists(d / "out"));
      }
    }
  }
  // run: --seed --from --to; simulate: 6; sweep: --jobs --seeds; identify: 7 (a floor: more are walked).
  EXPECT_GE(walked, 3u + 6u + 2u + 7u);
}

}  // namespace
}  // namespace sideslip::testing
