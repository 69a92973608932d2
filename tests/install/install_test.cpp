// `cmake --install` into a temporary prefix, then the installed tool used as a user would: from a
// directory that holds none of the repository's files, the built-in defaults and the shipped configs
// found in the installed data (formats/data_files.hpp), and the Debian package of the same install.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>

#include "support/cli_runner.hpp"

namespace sideslip::testing {
namespace {

const std::string kBuildDir = SIDESLIP_BUILD_DIR;
const std::string kCmake = SIDESLIP_CMAKE_COMMAND;
const std::string kCpack = SIDESLIP_CPACK_COMMAND;

struct Shell {
  int code = -1;
  std::string out, err;
};

// `command` through the shell in `cwd`, stdout and stderr captured in `scratch`.
Shell shell(const std::string& command, const fs::path& cwd, const fs::path& scratch) {
  const fs::path out = scratch / "shell.stdout", err = scratch / "shell.stderr";
  const std::string line =
      "cd '" + cwd.string() + "' && " + command + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(line.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

bool is_executable(const fs::path& p) { return ::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p); }

class Installed : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new ScratchDir("install");
    prefix_ = new fs::path(scratch_->path() / "prefix");
    const Shell s =
        shell("'" + kCmake + "' --install '" + kBuildDir + "' --prefix '" + prefix_->string() + "'",
              scratch_->path(), scratch_->path());
    install_code_ = s.code;
    install_err_ = s.err;
  }
  static void TearDownTestSuite() {
    delete prefix_;
    delete scratch_;
  }
  void SetUp() override {
    ASSERT_EQ(install_code_, 0) << install_err_;
    // A working directory without configs/ or data/: only the installed data can be found.
    work_ = scratch_->path() / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(work_);
  }

  // The installed binary, run in work_ with the environment `env` (e.g. "SIDESLIP_DATA_DIR=/x").
  Shell installed(const std::string& args, const std::string& env = "") const {
    return shell(
        env + (env.empty() ? "" : " ") + "'" + (*prefix_ / "bin" / "sideslip").string() + "' " + args, work_,
        work_);
  }

  static inline ScratchDir* scratch_ = nullptr;
  static inline fs::path* prefix_ = nullptr;
  static inline int install_code_ = -1;
  static inline std::string install_err_;
  fs::path work_;
};

TEST_F(Installed, LaysOutTheBinaryDataCompletionAndDocuments) {
  const fs::path& p = *prefix_;
  EXPECT_TRUE(is_executable(p / "bin" / "sideslip"));
  const fs::path data = p / "share" / "sideslip";
  for (const char* file :
       {"configs/vehicles/big_suv.json", "configs/maneuvers/dlc.json", "configs/paper.json",
        "configs/mismatch.json", "configs/real.json", "data/maneuvers/dlc_high_mu.csv",
        "data/real/revs_ferrari250lm_laps1-2.csv", "examples/estimators/fw_observer.py"}) {
    EXPECT_TRUE(fs::is_regular_file(data / file)) << file;
  }
  // The measured laps travel with their licence notice.
  EXPECT_NE(slurp(data / "data/real/README.md").find("MIT"), std::string::npos);
  EXPECT_TRUE(is_executable(data / "scripts" / "plot"));
  EXPECT_TRUE(fs::is_regular_file(p / "share/bash-completion/completions/sideslip"));
  for (const char* doc : {"LICENSE", "README.md", "CHANGELOG.md", "docs/hardening.md"})
    EXPECT_TRUE(fs::is_regular_file(p / "share/doc/sideslip" / doc)) << doc;
}

TEST_F(Installed, RunFromAnotherDirectoryPrintsWhatTheSourceTreeRunPrints) {
  const Shell s = installed("run data/maneuvers/dlc_high_mu.csv");
  ASSERT_EQ(s.code, 0) << s.err;
  // The default vehicle and the maneuver came from the installed data; the numbers are the tree's own.
  EXPECT_NE(s.err.find((*prefix_ / "share/sideslip/data/maneuvers/dlc_high_mu.csv").string()),
            std::string::npos)
      << s.err;
  const Outcome tree = run_sideslip({"run", "data/maneuvers/dlc_high_mu.csv"}, work_);  // in the source tree
  ASSERT_EQ(tree.code, 0) << tree.err;
  EXPECT_EQ(s.out, tree.out);
}

TEST_F(Installed, SimulateFromAnotherDirectoryWritesWhereItRuns) {
  const Shell s = installed("simulate --maneuver dlc --mu high --speed-kmh 80 -o dlc80.csv");
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_NE(slurp(work_ / "dlc80.csv").find("Time"), std::string::npos);
}

TEST_F(Installed, SweepOfAnInstalledConfigWritesUnderTheWorkingDirectory) {
  const Shell s = installed("sweep configs/paper.json --seeds 2 --jobs 2");
  ASSERT_EQ(s.code, 0) << s.err;
  for (const char* file : {"out/paper/tables.md", "out/paper/results.json", "out/paper/results.csv"})
    EXPECT_TRUE(fs::is_regular_file(work_ / file)) << file;
  EXPECT_FALSE(fs::exists(*prefix_ / "share/sideslip/out"));
}

TEST_F(Installed, DataDirectoryFromTheEnvironmentAndAMessageSayingWhereItLooked) {
  // A copy of the binary away from its prefix finds the data only through SIDESLIP_DATA_DIR.
  const fs::path lone = work_ / "elsewhere" / "bin" / "sideslip";
  fs::create_directories(lone.parent_path());
  fs::copy_file(*prefix_ / "bin" / "sideslip", lone);
  const std::string data = (*prefix_ / "share" / "sideslip").string();
  const Shell found = shell("SIDESLIP_DATA_DIR='" + data + "' '" + lone.string() +
                                "' simulate --maneuver slalom --mu low --speed-kmh 50 -o s.csv",
                            work_, work_);
  EXPECT_EQ(found.code, 0) << found.err;

  const Shell missing = shell("SIDESLIP_DATA_DIR='" + (work_ / "empty").string() + "' '" + lone.string() +
                                  "' simulate --maneuver slalom --mu low --speed-kmh 50 -o s.csv",
                              work_, work_);
  if (fs::exists("/usr/local/share/sideslip/configs/vehicles/big_suv.json"))
    GTEST_SKIP() << "a sideslip is installed in /usr/local on this machine";
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("configs/vehicles/big_suv.json: vehicle file not found (the built-in default; "
                             "--vehicle names another; looked in the current directory (" +
                             work_.string() + "), SIDESLIP_DATA_DIR (" + (work_ / "empty").string() + ")"),
            std::string::npos)
      << missing.err;
  // Without SIDESLIP_DATA_DIR, the message says how to point the tool at its data.
  const Shell unset = shell("'" + lone.string() + "' run data/maneuvers/dlc_high_mu.csv", work_, work_);
  EXPECT_EQ(unset.code, 2);
  EXPECT_NE(unset.err.find("configs/vehicles/big_suv.json: vehicle file not found (the built-in default; "
                           "--vehicle or the config's 'vehicle' names another; looked in"),
            std::string::npos)
      << unset.err;
  EXPECT_NE(unset.err.find("SIDESLIP_DATA_DIR=DIR adds the directory holding the shipped configs/ and data/)"),
            std::string::npos)
      << unset.err;
  EXPECT_NE(missing.err.find("beside the executable (" + (work_ / "elsewhere/share/sideslip").string() + ")"),
            std::string::npos)
      << missing.err;
}

TEST_F(Installed, TheReadmesExamplesAndTheExternalEstimatorRunFromAnyDirectory) {
  const std::string data = (*prefix_ / "share/sideslip").string();
  const Shell example = installed("run tests/data/bicycle_sine_0p025.csv");
  ASSERT_EQ(example.code, 0) << example.err;
  EXPECT_EQ(example.err.substr(0, example.err.find('\n')),
            "sideslip: vehicle " + data + "/configs/vehicles/big_suv.json (the default), no config (built-in defaults)");
  // The example config's argv names examples/estimators/fw_observer.py: found in the installed data.
  const Shell external = installed("run data/maneuvers/dlc_high_mu.csv --config configs/examples/external_fw.json");
  ASSERT_EQ(external.code, 0) << external.err;
  EXPECT_EQ(external.err.substr(0, external.err.find('\n')),
            "sideslip: vehicle " + data + "/configs/vehicles/big_suv.json (the default), config " + data +
                "/configs/examples/external_fw.json");
  EXPECT_NE(external.out.find("py_fw "), std::string::npos) << external.out;
  const Shell fit = installed("identify tests/data/bicycle_sine_0p025.csv -o out/suv_fitted.json");
  EXPECT_EQ(fit.code, 0) << fit.err;
  EXPECT_TRUE(fs::is_regular_file(work_ / "out/suv_fitted.json"));
}

TEST_F(Installed, PlotIsOnThePathAndTheManPageHoldsTheHelp) {
  const fs::path plot = *prefix_ / "bin" / "sideslip-plot";
  ASSERT_TRUE(is_executable(plot));
  const Shell help = shell("'" + plot.string() + "' --help", work_, work_);
  EXPECT_EQ(help.code, 0) << help.err;
  EXPECT_NE(help.out.find("--against KEY"), std::string::npos) << help.out;
  // The man page: every line of the help of the tool and of each command, troff-escaped.
  std::string page = slurp(*prefix_ / "share/man/man1/sideslip.1");
  ASSERT_FALSE(page.empty());
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"\\-", "-"}, {"\\e", "\\"}, {"\\&", ""}}) {
    for (std::size_t at = page.find(from); at != std::string::npos; at = page.find(from, at + to.size()))
      page.replace(at, from.size(), to);
  }
  for (const char* command : {"", "run", "simulate", "sweep", "merge", "identify", "inspect"}) {
    const Shell h = installed(std::string("help ") + command);
    ASSERT_EQ(h.code, 0) << command;
    std::istringstream lines(h.out);
    for (std::string line; std::getline(lines, line);)
      EXPECT_NE(page.find(line), std::string::npos) << "sideslip help " << command << ": '" << line << "'";
  }
  EXPECT_TRUE(fs::is_regular_file(*prefix_ / "share/doc/sideslip/copyright"));
}

TEST_F(Installed, AFileInTheWorkingDirectoryWinsOverTheInstalledOne) {
  // A user's own configs/vehicles/big_suv.json is the one read: a broken one gives its own error.
  fs::create_directories(work_ / "configs" / "vehicles");
  write_file(work_ / "configs/vehicles/big_suv.json", "{\"mass_kg\": }");
  const Shell s = installed("run data/maneuvers/dlc_high_mu.csv");
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.err.find("configs/vehicles/big_suv.json:1:"), std::string::npos) << s.err;
}

TEST_F(Installed, TheLogLineNamesTheShadowingFile) {
  fs::create_directories(work_ / "configs" / "vehicles");
  fs::copy_file(*prefix_ / "share/sideslip/configs/vehicles/big_suv.json", work_ / "configs/vehicles/big_suv.json");
  const Shell s = installed("run data/maneuvers/dlc_high_mu.csv");
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(s.err.substr(0, s.err.find('\n')), "sideslip: vehicle " + (work_ / "configs/vehicles/big_suv.json").string() +
                                                   " (the default), no config (built-in defaults)");
}

TEST(DebianPackage, HoldsTheInstallUnderUsr) {
  if (std::system("command -v dpkg-deb >/dev/null && command -v dpkg-shlibdeps >/dev/null") != 0)
    GTEST_SKIP() << "dpkg-deb or dpkg-shlibdeps (dpkg-dev) not installed";
  const ScratchDir dir("deb");
  const Shell s = shell("'" + kCpack + "' --config '" + kBuildDir + "/CPackConfig.cmake' -G DEB -B '" +
                            dir.path().string() + "'",
                        dir.path(), dir.path());
  ASSERT_EQ(s.code, 0) << s.out << s.err;
  fs::path deb;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    if (entry.path().extension() == ".deb") deb = entry.path();
  ASSERT_FALSE(deb.empty()) << s.out;
  const Shell contents = shell("dpkg-deb --contents '" + deb.string() + "'", dir.path(), dir.path());
  ASSERT_EQ(contents.code, 0) << contents.err;
  for (const char* file :
       {"./usr/bin/sideslip", "./usr/share/sideslip/configs/paper.json",
        "./usr/share/bash-completion/completions/sideslip", "./usr/share/doc/sideslip/LICENSE"})
    EXPECT_NE(contents.out.find(file), std::string::npos) << file;
  const Shell depends = shell("dpkg-deb --field '" + deb.string() + "' Depends", dir.path(), dir.path());
  EXPECT_NE(depends.out.find("libfmt"), std::string::npos) << depends.out;
  for (const char* file : {"./usr/bin/sideslip-plot", "./usr/share/man/man1/sideslip.1",
                           "./usr/share/doc/sideslip/copyright", "./usr/share/sideslip/tests/data/bicycle_sine_0p025.csv"})
    EXPECT_NE(contents.out.find(file), std::string::npos) << file;
  // The packaged binary is stripped: no symbol table.
  const Shell x = shell("dpkg-deb -x '" + deb.string() + "' root && readelf -S root/usr/bin/sideslip", dir.path(),
                        dir.path());
  ASSERT_EQ(x.code, 0) << x.err;
  EXPECT_NE(x.out.find(".text"), std::string::npos) << x.out;
  EXPECT_EQ(x.out.find(".symtab"), std::string::npos) << "not stripped";
  const Shell copyright = shell("cat root/usr/share/doc/sideslip/copyright", dir.path(), dir.path());
  EXPECT_NE(copyright.out.find("Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/"),
            std::string::npos);
}

}  // namespace
}  // namespace sideslip::testing
