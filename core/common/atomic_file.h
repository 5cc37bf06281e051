#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace roomslam {

// An output file that appears whole or not at all: the content goes to a temporary file in the
// same folder (same extension, so writers that pick a format by extension still work), which
// Commit() renames over the final path. Destroyed uncommitted, it removes the temporary file.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_path_; }
  const std::filesystem::path& final_path() const { return final_path_; }
  // Throws std::runtime_error when the temporary file is missing or cannot be renamed.
  void Commit();

 private:
  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;
  bool committed_ = false;
};

// An output folder that appears whole or not at all: its content goes to a hidden folder beside
// it, which MoveTo() renames into place (replacing what was there). Destroyed before, it removes
// the hidden folder.
class StagingFolder {
 public:
  explicit StagingFolder(const std::filesystem::path& output);
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  void MoveTo(const std::filesystem::path& output);

 private:
  std::filesystem::path path_;
  bool moved_ = false;
};

// Writes `content` to `path` atomically; throws std::runtime_error on an I/O failure.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace roomslam
