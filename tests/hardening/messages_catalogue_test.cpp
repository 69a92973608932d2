// Issue 27 class 6: messages that named the wrong culprit or no culprit. Each entry is one bad input run
// through the real executable: exit 2, one located message (bad_input_check.hpp) that now says what is
// wrong and where.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bad_input_check.hpp"
#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {


const std::vector<BadInput>& messages_catalogue() {
  static const std::vector<BadInput> cases = {
      // "must be <= 18446744073709551615 (got 1000.0)" for a count well inside the bound.
      {"SweepSeedsWrittenWithAnExponent",
       [](const ScratchDir& d) {
         const std::string c = file(
             d, "s.json", "{\"seeds\": 1e3, \"cases\": [{\"name\": \"a\", \"file\": \"" + kDlc + "\"}]}");
         return std::vector<std::string>{"sweep", c, "--out", (d / "out").string()};
       },
       "s\\.json: key 'seeds': expected an integer, got 1000\\.0 \\(written with a fraction or exponent: "
       "write 1000\\)"},
      {"RunSeedWrittenWithAnExponent",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", "{\"seed\": 2.5e1}");
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--config", c};
       },
       "c\\.json: key 'seed': expected an integer, got 25\\.0 \\(written with a fraction or exponent: write "
       "25\\)"},
      {"SeedBeyond64BitsStillNamesTheBound",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", "{\"seed\": 1e20}");
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--config", c};
       },
       "c\\.json: key 'seed': must be <= 18446744073709551615"},
      // "cannot create the output directory: File exists" for a symlink whose target is missing.
      {"DanglingOutSymlink",
       [](const ScratchDir& d) {
         const std::string c =
             file(d, "s.json", "{\"seeds\": 1, \"cases\": [{\"name\": \"a\", \"file\": \"" + kDlc + "\"}]}");
         fs::create_symlink(d / "missing" / "dir", d / "out");
         return std::vector<std::string>{"sweep", c, "--out", (d / "out").string()};
       },
       "out: is a symlink to '.*missing/dir', which does not exist"},
      // The config's window.end_s outside the log was blamed on --from/--to.
      {"ConfigWindowEndWithAFromFlag",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", "{\"window\": {\"end_s\": 1000}}");
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--config", c, "--from", "1"};
       },
       "--from and key 'window\\.end_s': end 1000 s is outside the log"},
      {"ConfigWindowStartWithAToFlag",
       [](const ScratchDir& d) {
         const std::string c = file(d, "c.json", "{\"window\": {\"start_s\": -5}}");
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--config", c, "--to", "5"};
       },
       "key 'window\\.start_s' and --to: start -5 s is outside the log"},
      {"FlagsAloneStillNameTheFlags",
       [](const ScratchDir&) {
         return std::vector<std::string>{"run", kDlc, "--vehicle", kBigSuvFile, "--to", "1000"};
       },
       "--from/--to: end 1000 s is outside the log"},
  };
  return cases;
}

class MessageCatalogue : public ::testing::TestWithParam<BadInput> {};
TEST_P(MessageCatalogue, NamesTheCulprit) { expect_one_located_error(GetParam()); }
INSTANTIATE_TEST_SUITE_P(Issue27, MessageCatalogue, ::testing::ValuesIn(messages_catalogue()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace sideslip::testing
