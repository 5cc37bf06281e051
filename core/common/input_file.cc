#include "core/common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/common/error.h"
#include "core/common/text.h"

namespace roomslam {
namespace {

std::string TooLarge(std::uint64_t bytes, std::uint64_t max_bytes) {
  return "holds " + FormatMiB(bytes) + ", more than the " + FormatMiB(max_bytes) +
         " an input of its kind may hold (docs/formats.md, \"Limits\")";
}

}  // namespace

std::string FormatMiB(std::uint64_t bytes) {
  char text[48];
  std::snprintf(text, sizeof(text), "%.1f MiB", static_cast<double>(bytes) / static_cast<double>(kMiB));
  return text;
}

InputFile::InputFile(const std::filesystem::path& path, std::uint64_t max_bytes)
    : path_(path), max_bytes_(max_bytes) {
  const std::string file = path.string();
  if (file.empty()) throw InputError("(an empty path)", 0, "no such file");
  // O_NONBLOCK: opening a FIFO that no process writes would otherwise wait for a writer.
  fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd_ < 0) {
    const int error = errno;
    if (error == ENOENT || error == ENOTDIR) throw InputError(file, 0, "no such file");
    if (error == ENAMETOOLONG) throw InputError(ShortPath(file), 0, "the path is too long for the file system");
    throw InputError(file, 0, std::string("cannot be read: ") + std::strerror(error));
  }
  struct stat status = {};
  if (::fstat(fd_, &status) != 0) {
    const int error = errno;
    ::close(fd_);
    throw InputError(file, 0, std::string("cannot be read: ") + std::strerror(error));
  }
  if (!S_ISREG(status.st_mode)) {
    ::close(fd_);
    throw InputError(file, 0, S_ISDIR(status.st_mode)
                                  ? "is a folder, not a file"
                                  : "is not a regular file (a FIFO, a socket or a device); roomslam reads its "
                                    "inputs from files");
  }
  size_ = static_cast<std::uint64_t>(status.st_size);
  if (size_ > max_bytes_) {
    ::close(fd_);
    throw InputError(file, 0, TooLarge(size_, max_bytes_));
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t InputFile::Read(char* buffer, std::size_t count) {
  for (;;) {
    const ssize_t n = ::read(fd_, buffer, count);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path_.string(), 0, std::string("read error: ") + std::strerror(errno));
    read_ += static_cast<std::uint64_t>(n);
    if (read_ > max_bytes_) throw InputError(path_.string(), 0, TooLarge(read_, max_bytes_) + " (it grew while read)");
    return static_cast<std::size_t>(n);
  }
}

std::string InputFile::ReadAll() {
  std::string content;
  content.reserve(static_cast<std::size_t>(size_));
  char buffer[65536];
  while (const std::size_t n = Read(buffer, sizeof(buffer))) content.append(buffer, n);
  return content;
}

std::string ReadInputFile(const std::filesystem::path& path, std::uint64_t max_bytes) {
  InputFile file(path, max_bytes);
  return file.ReadAll();
}

void CheckInputFile(const std::filesystem::path& path, std::uint64_t max_bytes) { InputFile file(path, max_bytes); }

}  // namespace roomslam
