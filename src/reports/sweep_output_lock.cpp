#include "sideslip/reports/sweep_output_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "sideslip/error.hpp"
#include "sideslip/formats/atomic_file.hpp"

namespace sideslip {

SweepOutputLock::SweepOutputLock(const std::string& dir) {
  make_output_directory(dir);
  const std::string path = (std::filesystem::path(dir) / ".sideslip-sweep.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(fmt::format("{}: cannot open the lock file: {}", path, std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char holder[32] = {};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      throw InputError(fmt::format(
          "{}: another sideslip (pid {}) is writing this output directory; wait for it or use another --out",
          dir, n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : std::string("unknown")));
    }
    throw InputError(fmt::format("{}: cannot lock: {}", path, std::strerror(err)));
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0) (void)::pwrite(fd_, pid.data(), pid.size(), 0);
}

SweepOutputLock::~SweepOutputLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock; the file stays (unlinking it would race a waiter)
}

}  // namespace sideslip
