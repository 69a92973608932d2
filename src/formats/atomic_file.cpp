#include "sideslip/formats/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "sideslip/error.hpp"
#include "sideslip/formats/fault_point.hpp"

namespace sideslip {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kTemporaryMark = ".sideslip-tmp.";

// Writes all of `content` to `fd`; false with errno set on failure.
bool write_all(int fd, std::string_view content) {
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    written += static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void fail(const std::string& path, std::string_view what, int err) {
  throw InputError(fmt::format("{}: {}: {}", path, what, std::strerror(err)));
}

// Where the bytes end up: the path after following every symlink, and what is there now.
struct Target {
  std::string path;                // the final path (the given one when no symlink is involved)
  std::optional<struct stat> now;  // empty when nothing exists there yet
  int descriptor = -1;             // ≥ 0: the path names this process's open descriptor (/dev/stdout)
};

// The descriptor a path names when it is one of this process's descriptor links (/proc/self/fd/N,
// /proc/thread-self/fd/N, /proc/<own pid>/fd/N, /dev/fd/N), else -1. Such a link reads back as the
// file behind the descriptor (or "pipe:[…]"), but writing there must continue the descriptor: renaming
// over the file would replace what the shell redirected stdout to (`--trace /dev/stdout > out.txt`).
int descriptor_named_by(const std::string& path) {
  const std::string own = fmt::format("/proc/{}/fd/", ::getpid());
  for (const std::string_view prefix : {std::string_view("/proc/self/fd/"), std::string_view("/dev/fd/"),
                                        std::string_view("/proc/thread-self/fd/"), std::string_view(own)}) {
    if (!path.starts_with(prefix)) continue;
    const std::string_view digits = std::string_view(path).substr(prefix.size());
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string_view::npos)
      return -1;
    return std::stoi(std::string(digits));
  }
  return -1;
}

Target resolve(const std::string& given) {
  Target t{given, std::nullopt};
  for (int hops = 0; hops < 40; ++hops) {  // 40: the kernel's own limit on a symlink chain (MAXSYMLINKS)
    if (const int fd = descriptor_named_by(t.path); fd >= 0) {
      struct stat st {};
      if (::fstat(fd, &st) != 0) fail(given, fmt::format("descriptor {} is not open", fd), errno);
      t.descriptor = fd;
      t.now = st;
      return t;
    }
    struct stat st {};
    if (::lstat(t.path.c_str(), &st) != 0) {
      // ENOTDIR: a file where a directory of the path must be (named by the directory check).
      if (errno == ENOENT || errno == ENOTDIR) return t;
      fail(given, "cannot write file", errno);
    }
    if (!S_ISLNK(st.st_mode)) {
      t.now = st;
      return t;
    }
    std::error_code ec;
    const fs::path link = fs::read_symlink(t.path, ec);
    if (ec) fail(given, "cannot read the symlink", ec.value());
    t.path = (link.is_absolute() ? link : fs::path(t.path).parent_path() / link).string();
  }
  fail(given, "cannot write file", ELOOP);
}

fs::path directory_of(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

// A new file's directory: the nearest part of it that exists must be a directory the process may
// write into (its missing part is created when the file is written).
void refuse_unless_directory_can_hold(const std::string& given, const std::string& path) {
  for (fs::path probe = directory_of(path);; probe = directory_of(probe.string())) {
    struct stat st {};
    if (::stat(probe.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode))
        throw InputError(
            fmt::format("{}: cannot create the output directory: '{}' is not a directory", given, probe.string()));
      if (::access(probe.c_str(), W_OK | X_OK) != 0)
        throw InputError(fmt::format("{}: cannot write into '{}': {}", given, probe.string(), std::strerror(errno)));
      return;
    }
    // ENOENT: missing, to be created; ENOTDIR: a file above it, named when the walk reaches it.
    if (errno != ENOENT && errno != ENOTDIR) fail(given, "cannot write file", errno);
    if (probe == "." || probe == probe.root_path()) return;
  }
}

// Creates the missing directories above a new file (as mkdir -p).
void make_parent_directories(const std::string& given, const std::string& path) {
  const fs::path dir = directory_of(path);
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError(
        fmt::format("{}: cannot create the output directory '{}': {}", given, dir.string(), ec.message()));
}

// The refusals of the policy, in one place (header comment).
void refuse_unless_writable(const std::string& given, const Target& t, std::span<const std::string> inputs) {
  if (!t.now) {
    refuse_unless_directory_can_hold(given, t.path);
    return;
  }
  const struct stat& st = *t.now;
  for (const std::string& input : inputs) {
    struct stat in {};
    if (::stat(input.c_str(), &in) == 0 && in.st_dev == st.st_dev && in.st_ino == st.st_ino) {
      throw InputError(
          fmt::format("{}: is the input file '{}'; an output never overwrites an input", given, input));
    }
  }
  if (S_ISDIR(st.st_mode)) throw InputError(fmt::format("{}: cannot write file: is a directory", given));
  if (t.descriptor >= 0) return;  // an open descriptor (a socket or device the caller gave) is streamed
  if (S_ISBLK(st.st_mode))
    throw InputError(fmt::format("{}: refusing to write output to a block device", given));
  if (S_ISSOCK(st.st_mode)) throw InputError(fmt::format("{}: refusing to write output to a socket", given));
}

// FIFO or character device: opened as it is and streamed (a pipe reader, /dev/null, a terminal).
void stream_into(const std::string& given, const std::string& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) fail(given, "cannot write file", errno);
  if (!write_all(fd, content)) {
    const int err = errno;
    ::close(fd);
    fail(given, "write failed", err);
  }
  if (::close(fd) != 0) fail(given, "write failed", errno);
}

// A descriptor of this process (`/dev/stdout`): written where it stands, after what stdio holds for it,
// never closed (the results that follow go to the same descriptor).
void continue_descriptor(const std::string& given, int fd, std::string_view content) {
  (void)std::fflush(nullptr);
  if (!write_all(fd, content)) fail(given, "write failed", errno);
}

// Removes the temporaries of processes that are gone (killed between link and rename) from `dir`.
void remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t mark = name.rfind(kTemporaryMark);
    if (name.empty() || name[0] != '.' || mark == std::string::npos) continue;
    const std::string digits = name.substr(mark + kTemporaryMark.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const long pid = std::stol(digits);
    if (pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) ::unlink(it->path().c_str());
  }
}

// Gives the new file the permission bits and, as root, the owner of the file it replaces.
void keep_identity(int fd, const std::optional<struct stat>& replaced) {
  if (!replaced) return;
  (void)::fchmod(fd, replaced->st_mode & 07777);
  if (::geteuid() == 0) (void)::fchown(fd, replaced->st_uid, replaced->st_gid);
}

enum class Placed { kAtPath, kAtTemporary, kNotSupported };

// Linux: the content goes to an unnamed file (O_TMPFILE) in the target's directory and gets a name only
// once complete. A new file is linked straight to its path; an existing one cannot be replaced by
// linkat, so the complete file is linked to `temporary` for the caller to rename over it.
// kNotSupported when the file system or kernel lacks O_TMPFILE or /proc (then the named path is used).
Placed write_through_unnamed_file(const std::string& given, const Target& t, const std::string& temporary,
                                  std::string_view content) {
#ifdef O_TMPFILE
  fs::path dir = fs::path(t.path).parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == ENOENT || errno == ENOTDIR || errno == EACCES || errno == EROFS)
      fail(given, "cannot write file", errno);
    return Placed::kNotSupported;  // EOPNOTSUPP, EISDIR (old kernel), EINVAL: no O_TMPFILE here
  }
  keep_identity(fd, t.now);
  if (!write_all(fd, content) || ::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail(given, "write failed", err);
  }
  const std::string self = fmt::format("/proc/self/fd/{}", fd);
  if (!t.now && ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, t.path.c_str(), AT_SYMLINK_FOLLOW) == 0) {
    ::close(fd);
    return Placed::kAtPath;
  }
  if (!t.now && errno != EEXIST) {
    ::close(fd);
    return Placed::kNotSupported;  // no /proc: fall back
  }
  ::unlink(temporary.c_str());  // a stale name from a process with our pid that was killed
  if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, temporary.c_str(), AT_SYMLINK_FOLLOW) != 0) {
    ::close(fd);
    return Placed::kNotSupported;
  }
  ::close(fd);
  return Placed::kAtTemporary;
#else
  (void)given;
  (void)t;
  (void)temporary;
  (void)content;
  return Placed::kNotSupported;
#endif
}

// Portable path: write a named temporary, flush it, rename. A kill mid-write leaves the temporary,
// which the next write into the directory removes.
void write_through_named_file(const std::string& given, const Target& t, const std::string& temporary,
                              std::string_view content) {
  ::unlink(temporary.c_str());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail(given, "cannot write file", errno);
  keep_identity(fd, t.now);
  if (!write_all(fd, content)) {
    const int err = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    fail(given, "write failed", err);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(temporary.c_str());
    fail(given, "cannot flush file", err);
  }
}

}  // namespace

std::string temporary_name_for(const std::string& path, long pid) {
  const fs::path p(path);
  return (p.parent_path() / fmt::format(".{}{}{}", p.filename().string(), kTemporaryMark, pid)).string();
}

void check_output_target(const std::string& path, std::span<const std::string> inputs) {
  refuse_unless_writable(path, resolve(path), inputs);
}

void check_output_targets(std::span<const std::string> outputs, std::span<const std::string> inputs) {
  for (const std::string& path : outputs) check_output_target(path, inputs);
  // Standard output: the results table, CSV or JSON. A shell redirection onto an input (`run LOG >> LOG`)
  // would mix the results into the file being read; `>` has emptied it already (named here, not as an
  // empty log).
  struct stat out {};
  if (::fstat(STDOUT_FILENO, &out) != 0 || !S_ISREG(out.st_mode)) return;
  for (const std::string& input : inputs) {
    struct stat in {};
    if (::stat(input.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino) {
      throw InputError(fmt::format(
          "standard output: is the input file '{}'; an output never overwrites an input (redirect it "
          "elsewhere)",
          input));
    }
  }
}

void write_file_atomically(const std::string& path, std::string_view content,
                           std::span<const std::string> inputs) {
  const Target t = resolve(path);
  refuse_unless_writable(path, t, inputs);
  if (t.descriptor >= 0) {
    continue_descriptor(path, t.descriptor, content);
    return;
  }
  if (t.now && (S_ISFIFO(t.now->st_mode) || S_ISCHR(t.now->st_mode))) {
    stream_into(path, t.path, content);
    return;
  }
  if (!t.now) make_parent_directories(path, t.path);
  const fs::path dir = directory_of(t.path);
  remove_stale_temporaries(dir);
  // The temporary name carries the pid so that two processes writing the same target do not clash.
  const std::string temporary = temporary_name_for(t.path, static_cast<long>(::getpid()));
  const Placed placed = write_through_unnamed_file(path, t, temporary, content);
  if (placed == Placed::kAtPath) return;
  if (placed == Placed::kNotSupported) write_through_named_file(path, t, temporary, content);
  fault_point("after-link");
  if (std::rename(temporary.c_str(), t.path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temporary.c_str());
    fail(path, "cannot rename into place", err);
  }
}

void make_output_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec) return;
  const std::filesystem::path p(dir);
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(p)) && !std::filesystem::exists(p)) {
    throw InputError(
        fmt::format("{}: is a symlink to '{}', which does not exist: create that directory or give "
                    "another output directory",
                    dir, std::filesystem::read_symlink(p, ec).string()));
  }
  throw InputError(fmt::format("{}: cannot create the output directory: {}", dir, ec.message()));
}

}  // namespace sideslip
