#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/output_lock.h"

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

// An output folder that appears whole or not at all, written by one process at a time. The
// constructor locks `output` (OutputLock: a second process fails naming the first), checks that
// an existing `output` may be replaced, removes what killed writers left beside it, and creates
// a hidden staging folder beside it for the content. Commit() swaps the staging folder and
// `output` in one step (renameat2's RENAME_EXCHANGE), then removes the old set; until then
// `output` holds the previous set, whole. Destroyed before, it removes the staging folder.
class StagingFolder {
 public:
  // `own` lists the entries a complete set may hold: an existing `output` is replaced only if it
  // is a folder and every entry in it (hidden ones aside) is one of these, so that a mistyped -o
  // never removes somebody's files. Otherwise, or when another process holds `output`, the
  // constructor throws InputError and touches nothing.
  StagingFolder(const std::filesystem::path& output, std::vector<std::string> own);
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  // Throws the constructor's InputError if `output` exists and may not be replaced.
  static void CheckReplaceable(const std::filesystem::path& output, const std::vector<std::string>& own);

  const std::filesystem::path& path() const { return path_; }
  // Where a file of the set is written: inside the staging folder where it lies in `output` (a
  // --g2o OUT/graph.g2o), else where it is.
  std::filesystem::path Place(const std::filesystem::path& file) const;
  void Commit();

 private:
  std::unique_ptr<OutputLock> lock_;
  std::filesystem::path output_, path_;
  std::vector<std::string> own_;
  bool committed_ = false;
};

// Writes `content` to `path` atomically; throws std::runtime_error on an I/O failure.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace roomslam
