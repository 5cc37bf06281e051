#include "core/common/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/common/error.h"

namespace roomslam {

namespace fs = std::filesystem;

fs::path NormalOutputPath(const fs::path& path) {
  fs::path normal = fs::absolute(path).lexically_normal();
  if (normal.filename().empty() && normal.has_parent_path()) normal = normal.parent_path();
  return normal;
}

fs::path OutputLock::LockPath(const fs::path& output) {
  const fs::path normal = NormalOutputPath(output);
  return normal.parent_path() / ("." + normal.filename().string() + ".lock");
}

OutputLock::OutputLock(const fs::path& output) {
  const fs::path lock = LockPath(output);
  fs::create_directories(lock.parent_path());
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw InputError(output.string(), 0, "cannot create its lock file " + lock.string() + ": " + std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char holder[32] = {};
    const ssize_t n = ::pread(fd_, holder, sizeof(holder) - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      const std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "unknown";
      throw InputError(output.string(), 0,
                       "is being written by another roomslam process (pid " + pid.substr(0, pid.find('\n')) +
                           "); wait for it to finish or choose another output");
    }
    throw InputError(output.string(), 0, "cannot lock " + lock.string() + ": " + std::strerror(error));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The lock holds without the pid; a second process then says "pid unknown".
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace roomslam
