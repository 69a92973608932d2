// Where the end-to-end tests find the built `sideslip` and the source tree. The paths are defined once,
// in a source file tests/CMakeLists.txt generates into the build tree, and not on every test's command
// line: a test's object then does not depend on where the checkout lives, so ccache shares it between
// checkouts. Every test executable is compiled with `-include` of this header.
#pragma once

namespace sideslip::testing {
const char* built_exe_path();   // the `sideslip` of this build tree
const char* source_dir_path();  // the repository root
}  // namespace sideslip::testing

#define SIDESLIP_EXE (::sideslip::testing::built_exe_path())
#define SIDESLIP_SOURCE_DIR (::sideslip::testing::source_dir_path())
