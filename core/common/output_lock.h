#pragma once

#include <filesystem>

namespace roomslam {

// Holds an output path for this process: an exclusive lock (flock) on a hidden file beside it,
// `.NAME.lock`, which names the holder's process id. A second roomslam process that asks for the
// same output fails with InputError naming that process; the lock goes with the process, however
// it ends. The lock file itself stays (removing it would let two processes hold two files).
class OutputLock {
 public:
  explicit OutputLock(const std::filesystem::path& output);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  static std::filesystem::path LockPath(const std::filesystem::path& output);

 private:
  int fd_ = -1;
};

// `path` made absolute and without a trailing separator, so that its parent is the folder it
// sits in ("out/" and "out" name the same output).
std::filesystem::path NormalOutputPath(const std::filesystem::path& path);

}  // namespace roomslam
