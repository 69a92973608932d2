#pragma once
// Runs the real `sideslip` executable (SIDESLIP_EXE) from the end-to-end tests and captures what it
// did: exit code, signal, stdout and stderr (to files in a scratch directory, read back afterwards).
// Two ways in:
//   run_sideslip_shell  a shell fragment ("run 'a.csv' --format json"): quoting as on the command line;
//   run_sideslip        argv exactly as given, no shell (posix_spawn), plus the child's peak memory;
//                       spawn_sideslip / wait_for_sideslip split it, to signal the child in between.
// ScratchDir gives a test its own directory, removed afterwards; CliTest is a fixture with both.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

extern char** environ;

namespace sideslip::testing {

namespace fs = std::filesystem;

inline const std::string kExe = SIDESLIP_EXE;
inline const std::string kSourceDir = SIDESLIP_SOURCE_DIR;
// The shipped files most end-to-end tests run on: the default vehicle and the README's first log.
inline const std::string kBigSuvFile = kSourceDir + "/configs/vehicles/big_suv.json";
inline const std::string kSineLogFile = kSourceDir + "/tests/data/bicycle_sine_0p025.csv";

struct Outcome {
  int code = -1;          // exit code; -1 when killed by a signal
  int signal = 0;         // the signal that ended the child, 0 if it exited (run_sideslip only)
  std::string out, err;   // stdout, stderr
  long peak_rss_kib = 0;  // ru_maxrss of the child (run_sideslip only)
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const fs::path& p, const std::string& content) {
  std::ofstream out(p, std::ios::binary);
  out << content;
  if (!out) throw std::runtime_error("cannot write test file " + p.string());
}

// A fresh directory <tmp>/sideslip_<name>_<pid>, removed (even when made read-only) on destruction.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("sideslip_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ignored);
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

// Runs `sideslip ARGS` through the shell, in `cwd` (the test's own working directory when empty),
// stdout and stderr to files in `scratch`. ARGS is a shell fragment: quote paths as on a command line.
inline Outcome run_sideslip_shell(const std::string& args, const fs::path& scratch,
                                  const fs::path& cwd = {}) {
  const fs::path out = scratch / "stdout", err = scratch / "stderr";
  std::string command = "'" + kExe + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  if (!cwd.empty()) command = "cd '" + cwd.string() + "' && " + command;
  const int status = std::system(command.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = slurp(out);
  o.err = slurp(err);
  return o;
}

// Starts `sideslip args...` in `cwd` (the source dir by default, where the default vehicle path
// resolves), stdout and stderr to files in `scratch`; returns the child's pid.
inline pid_t spawn_sideslip(const std::vector<std::string>& args, const fs::path& scratch,
                            const fs::path& cwd = kSourceDir) {
  const fs::path out_path = scratch / "child.stdout", err_path = scratch / "child.stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  std::vector<std::string> storage = {kExe};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, kExe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("posix_spawn failed for " + kExe);
  return pid;
}

// Waits for a child started by spawn_sideslip and collects its outcome.
inline Outcome wait_for_sideslip(pid_t pid, const fs::path& scratch) {
  const fs::path out_path = scratch / "child.stdout", err_path = scratch / "child.stderr";
  int status = 0;
  struct rusage usage {};
  if (::wait4(pid, &status, 0, &usage) != pid) throw std::runtime_error("wait4 failed");
  Outcome o;
  if (WIFEXITED(status)) o.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  o.out = slurp(out_path);
  o.err = slurp(err_path);
  o.peak_rss_kib = usage.ru_maxrss;
  return o;
}

inline Outcome run_sideslip(const std::vector<std::string>& args, const fs::path& scratch,
                            const fs::path& cwd = kSourceDir) {
  return wait_for_sideslip(spawn_sideslip(args, scratch, cwd), scratch);
}

// "<area>_<suite>_<test>" of the running test, '/' of parameterised names replaced: a directory name.
inline std::string current_test_dir_name(const std::string& area) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = area + "_" + info->test_suite_name() + "_" + info->name();
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

// A fixture for the end-to-end tests: a fresh scratch directory per test (dir_), created before the
// test body and removed after it, and the CLI through the shell (run_sideslip_shell), run in `cwd`
// unless a call names another directory. `area` keeps the directories of the test folders apart.
class CliTest : public ::testing::Test {
 protected:
  CliTest(const std::string& area, fs::path cwd)
      : scratch_(current_test_dir_name(area)), cwd_(std::move(cwd)) {}

  Outcome sideslip(const std::string& args) const { return run_sideslip_shell(args, dir_, cwd_); }
  Outcome sideslip(const std::string& args, const fs::path& cwd) const {
    return run_sideslip_shell(args, dir_, cwd);
  }

  // Writes `content` to dir_/name and returns that path.
  fs::path write(const std::string& name, const std::string& content) const {
    write_file(dir_ / name, content);
    return dir_ / name;
  }

  const ScratchDir scratch_;
  const fs::path& dir_ = scratch_.path();

 private:
  const fs::path cwd_;
};

// A CliTest run from the repository root: the shipped configs', data's and docs' paths are relative to it.
class SourceDirCliTest : public CliTest {
 protected:
  explicit SourceDirCliTest(const std::string& area) : CliTest(area, kSourceDir) {}
};

}  // namespace sideslip::testing
