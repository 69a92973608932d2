#pragma once
// The form of a bad-input catalogue entry and its check, shared by the catalogue files
// (bad_input_catalogue_test.cpp, input_classes_catalogue_test.cpp): the real executable must exit 2
// with exactly one line on stderr, "sideslip: error: " and the location (file:line[:column], the key
// path or the flag), print nothing on stdout (no partial table), and leave no file behind.
#include <gtest/gtest.h>
#include <regex.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"

namespace sideslip::testing {

// The inputs the catalogues vary: the README's first log, the paper's DLC and the CarSim header; a run
// of a CSV with the default vehicle.
inline const std::string kGoodCsv = kSineLogFile;
inline const std::string kDlc = kSourceDir + "/data/maneuvers/dlc_high_mu.csv";
inline const std::string kHeader = "Time, Vx, Vy, AVz, Ax, Ay, Steer_L1, Steer_R1\n";
inline std::vector<std::string> run_csv(const std::string& csv) {
  return {"run", csv, "--vehicle", kBigSuvFile};
}

// One catalogue entry: `make` writes its files into the scratch dir and returns the arguments;
// `location` is a regex the single error line must contain.
struct BadInput {
  std::string name;
  std::function<std::vector<std::string>(const ScratchDir&)> make;
  std::string location;
};

inline void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

// `text` with each line (0-based index, without its '\n') replaced by edit(index, line), each ended by '\n'.
inline std::string with_lines_edited(const std::string& text,
                                     const std::function<std::string(int, const std::string&)>& edit) {
  std::string out;
  std::size_t begin = 0;
  for (int line = 0; begin < text.size(); ++line) {
    const std::size_t end = text.find('\n', begin);
    out += edit(line, text.substr(begin, end - begin)) + "\n";
    begin = end == std::string::npos ? text.size() : end + 1;
  }
  return out;
}

inline std::string file(const ScratchDir& dir, const std::string& name, const std::string& content) {
  const fs::path p = dir / name;
  write_file(p, content);
  return p.string();
}

// POSIX extended regex search (std::regex trips a -Wmaybe-uninitialized false positive in GCC 12's
// libstdc++ at -O1 with ASan).
inline bool contains_regex(const std::string& text, const std::string& pattern) {
  regex_t re;
  if (::regcomp(&re, pattern.c_str(), REG_EXTENDED | REG_NOSUB) != 0) {
    ADD_FAILURE() << "bad pattern " << pattern;
    return false;
  }
  const bool found = ::regexec(&re, text.c_str(), 0, nullptr, 0) == 0;
  ::regfree(&re);
  return found;
}

// Deterministic garbage: every byte value, NULs and line feeds included.
inline std::string binary_garbage(std::size_t size) {
  std::string bytes(size, '\0');
  std::uint32_t x = 2463534242u;
  for (char& c : bytes) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    c = static_cast<char>(x & 0xff);
  }
  return bytes;
}

inline void expect_one_located_error(const BadInput& c) {
  const ScratchDir dir(c.name);
  const Outcome o = run_sideslip(c.make(dir), dir.path());
  EXPECT_EQ(o.signal, 0) << "killed by signal " << o.signal << "\n" << o.err;
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(o.out.empty()) << "partial output on stdout:\n" << o.out.substr(0, 2000);
  // One message: a single error line, the last one (a progress line may precede it), short even
  // when the input is a binary or an 8 MB line.
  ASSERT_TRUE(o.err.ends_with("\n")) << o.err.substr(0, 2000);
  const std::size_t last_line = o.err.rfind('\n', o.err.size() - 2) + 1;  // npos + 1 = 0
  const std::string message = o.err.substr(last_line);
  EXPECT_TRUE(message.starts_with("sideslip: error: ")) << o.err.substr(0, 2000);
  EXPECT_EQ(o.err.find("error"), last_line + std::string("sideslip: ").size()) << "more than one error:\n"
                                                                               << o.err.substr(0, 2000);
  EXPECT_LT(message.size(), 600u) << message.substr(0, 2000);
  EXPECT_TRUE(contains_regex(message, c.location)) << "expected /" << c.location << "/ in:\n"
                                                   << message.substr(0, 2000);
  // Nothing written: no result, no temporary (the scratch dir holds only the inputs and captures).
  for (const auto& entry : fs::recursive_directory_iterator(dir.path())) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << entry.path();
    EXPECT_NE(name, "sim.csv");
    EXPECT_NE(name, "fit.json");  // identify writes nothing on bad input
  }
}

}  // namespace sideslip::testing
