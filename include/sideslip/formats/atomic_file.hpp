#pragma once
// Every output file of the tool goes through write_file_atomically, which applies one output-target
// policy (docs/hardening.md "Output targets"):
// - absent path: a new file (0644 less the umask), complete or absent; its missing parent directories
//   are created (as mkdir -p) when it is written; before that, the nearest existing one must be a
//   directory the process may write into (else refused: "cannot create the output directory: 'X' is
//   not a directory", "cannot write into 'X': Permission denied");
// - regular file: replaced atomically (temporary beside it, renamed over it), keeping its permission
//   bits (and, as root, its owner);
// - symlink: followed (to the end of the chain); its target is handled as above, the link is kept;
// - FIFO or character device (`/dev/null`, a terminal): opened and streamed, never replaced;
// - a descriptor of the process (`/dev/stdout`, `/dev/fd/N`, `/proc/self/fd/N`): written at its position
//   whatever it is (a pipe, a terminal, a regular file the shell redirected to), never replaced;
// - directory, block device, socket: refused (InputError, exit 2);
// - the same file (device + inode) as any of `inputs`: refused, an input is never overwritten.
// Linux: the content is written to an unnamed O_TMPFILE, linked to a recognisable temporary name
// (".<name>.sideslip-tmp.<pid>") only once complete and renamed over the target. A process killed in the
// microseconds between link and rename leaves that name; the next write into the same directory removes
// every such temporary whose process is gone.
#include <span>
#include <string>
#include <string_view>

namespace sideslip {

// Throws InputError when the target is refused, or cannot be written (with the system's reason).
void write_file_atomically(const std::string& path, std::string_view content,
                           std::span<const std::string> inputs = {});

// Throws InputError (naming `path`) when `path` resolves to the same file as one of `inputs`, or is
// a kind of file the policy refuses. Commands call it before their work, so that a refused target
// costs no computation; write_file_atomically checks again.
void check_output_target(const std::string& path, std::span<const std::string> inputs = {});

// The one check of a command's outputs, called once before its work: every path in `outputs` as above,
// and standard output (a regular file that is one of `inputs` is refused: `run LOG >> LOG`).
void check_output_targets(std::span<const std::string> outputs, std::span<const std::string> inputs);

// The temporary name of `path` while it is linked but not yet renamed (tests look for it).
std::string temporary_name_for(const std::string& path, long pid);

// Creates `dir` and its parents (an existing directory is fine). InputError naming the directory: a
// dangling symlink is named as one with its target (create_directories said "File exists").
void make_output_directory(const std::string& dir);

}  // namespace sideslip
