#pragma once
// Reading a whole input file, with the reason in the message when it cannot be read: missing,
// unreadable, a directory, a device, too large, an I/O error. Shared by the CSV and JSON readers.
#include <cstdint>
#include <string>

namespace sideslip {

// The size caps of the inputs (docs/config.md#run-config, docs/hardening.md): a JSON
// file (run config, sweep config, vehicle, maneuver, shard) holds at most 16 MiB; a maneuver log
// at most 2 GiB unless the run config's "input.max_log_mib" says otherwise.
inline constexpr std::uint64_t kMaxJsonFileBytes = std::uint64_t{16} << 20;
inline constexpr std::uint64_t kDefaultMaxLogBytes = std::uint64_t{2} << 30;
// A shard file of `sweep --shard` is the tool's own output, read back by `merge`: 1 GiB (about 2 kB a run
// and estimator: 500 000 of them). `sweep` refuses to write a larger shard (naming --shard), so every
// shard it writes can be merged (a 30 MB shard used to be refused by the 16 MiB JSON cap).
inline constexpr std::uint64_t kMaxShardFileBytes = std::uint64_t{1} << 30;

// The file's bytes, at most `max_bytes` of them. A regular file or a FIFO/pipe (process
// substitution) is read; a directory, character or block device or socket is refused before reading.
// InputError "PATH: cannot open file: REASON" / "PATH: cannot read file: REASON" /
// "PATH: file too large: more than N bytes (…)".
std::string read_text_file(const std::string& path, std::uint64_t max_bytes);

// How standard input is named in messages ("standard input:3:5: ...").
inline constexpr const char* kStandardInputName = "standard input";

// Standard input's bytes (a pipe or a redirected file), at most `max_bytes`, under the same checks and
// messages as read_text_file, naming it kStandardInputName; a terminal is refused (a character device).
std::string read_standard_input(std::uint64_t max_bytes);

// InputError "NAME: file too large: more than N bytes (…)": the message of every capped input.
[[noreturn]] void fail_too_large(const std::string& name, std::uint64_t max_bytes);

}  // namespace sideslip
