#include "sideslip/formats/text_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "sideslip/error.hpp"

namespace sideslip {
namespace {

// What a file that is neither regular nor a FIFO is, for the message.
const char* non_regular_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISCHR(mode)) return "is a character device, not a regular file";
  if (S_ISBLK(mode)) return "is a block device, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  if (S_ISREG(mode) || S_ISFIFO(mode)) return nullptr;
  return "is not a regular file";
}

std::string size_text(std::uint64_t bytes) {
  if (bytes >= (std::uint64_t{1} << 20) && bytes % (std::uint64_t{1} << 20) == 0)
    return fmt::format("{} MiB", bytes >> 20);
  return fmt::format("{} bytes", bytes);
}

}  // namespace

[[noreturn]] void fail_too_large(const std::string& path, std::uint64_t max_bytes) {
  throw InputError(
      fmt::format("{}: file too large: more than {} (the cap of this input, see docs/hardening.md)", path,
                  size_text(max_bytes)));
}

namespace {

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

namespace {

// The bytes of the open descriptor `fd`, named `name` in messages: checked (kind, size) on what is open.
std::string read_descriptor(int fd, const std::string& name, std::uint64_t max_bytes) {
  struct stat info {};
  if (::fstat(fd, &info) != 0)
    throw InputError(fmt::format("{}: cannot read file: {}", name, std::strerror(errno)));
  if (const char* kind = non_regular_kind(info.st_mode)) {
    throw InputError(fmt::format("{}: cannot read file: {}", name, kind));
  }
  if (S_ISREG(info.st_mode) && static_cast<std::uint64_t>(info.st_size) > max_bytes) fail_too_large(name, max_bytes);

  std::string content;
  if (S_ISREG(info.st_mode)) content.reserve(static_cast<std::size_t>(info.st_size));
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(fmt::format("{}: cannot read file: {}", name, std::strerror(errno)));
    }
    // A file that grows while read, or a FIFO, is cut at the cap.
    if (content.size() + static_cast<std::size_t>(n) > max_bytes) fail_too_large(name, max_bytes);
    content.append(buffer, static_cast<std::size_t>(n));
  }
  return content;
}

}  // namespace

std::string read_text_file(const std::string& path, std::uint64_t max_bytes) {
  // Refused before opening: opening a device can block or have effects (a tape rewinds).
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0) {
    if (const char* kind = non_regular_kind(info.st_mode))
      throw InputError(fmt::format("{}: cannot read file: {}", path, kind));
  }
  // A FIFO blocks here until its writer opens it, as `cat` would.
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) throw InputError(fmt::format("{}: cannot open file: {}", path, std::strerror(errno)));
  // Checked again on what was opened (the path may have changed in between).
  return read_descriptor(fd.get(), path, max_bytes);
}

std::string read_standard_input(std::uint64_t max_bytes) {
  return read_descriptor(STDIN_FILENO, kStandardInputName, max_bytes);
}

}  // namespace sideslip
