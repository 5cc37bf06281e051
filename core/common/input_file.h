#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace roomslam {

// The most bytes each kind of input file may hold (docs/formats.md, "Limits"). A cap keeps a
// mistaken path (/dev/zero, a disk image) from growing the process without bound; each is far
// above what a real input of its kind holds, and below what its parsed form costs too much
// memory for (JSON documents cost some 50 times their size once parsed).
inline constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
inline constexpr std::uint64_t kMaxTextFileBytes = 256 * kMiB;     // rgb.txt, trajectories, detections, stats.csv
inline constexpr std::uint64_t kMaxSettingsFileBytes = 1 * kMiB;   // sequence.json, --config
inline constexpr std::uint64_t kMaxWorldFileBytes = 16 * kMiB;     // roomslam-world/1
inline constexpr std::uint64_t kMaxMapFileBytes = 64 * kMiB;       // map.json, each line of history.jsonl
inline constexpr std::uint64_t kMaxHistoryFileBytes = 4096 * kMiB; // history.jsonl
inline constexpr std::uint64_t kMaxModelFileBytes = 2048 * kMiB;   // a detector's network

// An input file opened for reading, checked first: it must be a regular file (a folder, a FIFO, a
// socket or a device is refused before anything is read from it, so that a FIFO with no writer
// cannot block the program and /dev/zero cannot feed it for ever) of at most `max_bytes`, a cap
// that also holds while it is read (a file still growing). Every failure is an InputError that
// names the file.
class InputFile {
 public:
  InputFile(const std::filesystem::path& path, std::uint64_t max_bytes);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::uint64_t size() const { return size_; }  // as it was when opened
  // Up to `count` bytes into `buffer`; 0 at the end of the file.
  std::size_t Read(char* buffer, std::size_t count);
  // The rest of the file.
  std::string ReadAll();

 private:
  std::filesystem::path path_;
  std::uint64_t max_bytes_, size_ = 0, read_ = 0;
  int fd_ = -1;
};

// The whole content of an input file, checked as InputFile checks it.
std::string ReadInputFile(const std::filesystem::path& path, std::uint64_t max_bytes);

// The same checks for a file that a library opens by its path (OpenCV's network readers): throws
// InputError unless it is a regular file of at most `max_bytes`.
void CheckInputFile(const std::filesystem::path& path, std::uint64_t max_bytes);

// "12.0 MiB", for messages about sizes.
std::string FormatMiB(std::uint64_t bytes);

}  // namespace roomslam
