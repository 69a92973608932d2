#pragma once
// Where an input named by a relative path is found: the current directory first, then the shipped
// data of an installed tool (configs/, data/ under share/sideslip), so that the built-in defaults
// (configs/vehicles/big_suv.json, configs/maneuvers/<name>.json) and the shipped configs and
// maneuvers work from any directory (docs/cli.md#paths-where-inputs-are-found).
#include <cstdint>
#include <string>
#include <vector>

namespace sideslip {

// The data directories, in the order they are searched after the current directory:
//   1. $SIDESLIP_DATA_DIR, when set and not empty;
//   2. <directory of the executable>/../share/sideslip (an install moved or made with --prefix);
//   3. the source tree, for the binary in the build tree it was made in (./build/sideslip from anywhere);
//   4. the install prefix's data directory the tool was built for (CMAKE_INSTALL_FULL_DATADIR/sideslip).
// Each one appears once; directories that do not exist are kept (the message lists them as searched).
struct DataDirectory {
  std::string path;
  std::string origin;  // "SIDESLIP_DATA_DIR", "beside the executable", "the source tree", "the install prefix"
};
std::vector<DataDirectory> data_directories();

// `path` itself when it is absolute or names something relative to the current directory; otherwise
// the first data directory holding it (DIR/path); otherwise `path` unchanged (the reader's error then
// says where it looked, see looked_in).
std::string locate_input_file(const std::string& path);

// "looked in the current directory (/tmp/x), SIDESLIP_DATA_DIR (/opt/d) and the install prefix
// (/usr/local/share/sideslip)": for the message of a relative path that was found nowhere; when
// SIDESLIP_DATA_DIR is not set, followed by how to set it.
std::string looked_in();

// locate_input_file for an input that must exist before anything runs: the path found, or InputError
// "PATH: WHAT not found (NOTE; looked in …)", e.g. WHAT = "vehicle file", NOTE = "the built-in default;
// --vehicle names another" (left out when empty).
std::string require_input_file(const std::string& path, const std::string& what, const std::string& note = "");

// The directory relative paths inside the config file `path` are looked up in first: the directory of
// the file locate_input_file finds ("" when that is the current directory).
std::string config_file_directory(const std::string& path);

// "-": the log is read from standard input (run, identify, inspect).
bool is_standard_input(const std::string& path);

// How a file the tool read is named in its log line, given the path it was read from (what the lookup
// above resolved): a relative path is the current directory's and is shown as it is (lexically
// normal), so the README's examples read the same on every machine; a file found in a data directory
// has an absolute path and is shown by it; "standard input" for "-".
std::string shown_path(const std::string& path);

// An input file read through the lookup above: its bytes and the path they came from (for messages).
// A relative path found nowhere gives InputError "PATH: cannot open file: No such file or directory
// (looked in …)"; every other failure is read_text_file's (formats/text_file.hpp). "-" reads standard
// input once (path "standard input"); a later read of "-" gets the same bytes.
struct InputFile {
  std::string path;
  std::string text;
};
InputFile read_input_file(const std::string& path, std::uint64_t max_bytes);

}  // namespace sideslip
