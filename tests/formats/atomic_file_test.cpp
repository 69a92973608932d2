#include "sideslip/formats/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sideslip/error.hpp"

namespace sideslip {
namespace {

TEST(WriteFileAtomically, ReplacesTheTargetAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "sideslip_atomic_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto target = (dir / "out.txt").string();
  write_file_atomically(target, "first");
  write_file_atomically(target, "second\n");
  std::ifstream in(target);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "second\n");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(WriteFileAtomically, MissingDirectoriesAreCreatedAndAFileInTheWayIsAnInputError) {
  const auto dir = std::filesystem::temp_directory_path() / ("sideslip_atomic_dirs_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  write_file_atomically((dir / "a" / "b" / "x.txt").string(), "x\n");
  std::ifstream in(dir / "a" / "b" / "x.txt");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "x\n");
  // A regular file where a directory of the path must be: refused by the check and by the write, which
  // leave nothing behind.
  const std::string under_file = (dir / "a" / "b" / "x.txt" / "c" / "y.txt").string();
  try {
    check_output_target(under_file);
    ADD_FAILURE() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), under_file + ": cannot create the output directory: '" +
                                         (dir / "a" / "b" / "x.txt").string() + "' is not a directory");
  }
  EXPECT_THROW(write_file_atomically(under_file, "x"), InputError);
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::recursive_directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 3);  // a, a/b, a/b/x.txt
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sideslip
