#include "core/common/atomic_file.h"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>

#include <fstream>
#include <stdexcept>
#include <system_error>

#include "core/common/error.h"
#include "core/common/file_roles.h"

namespace roomslam {

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_path_(std::move(final_path)) {
  const std::string name = "." + final_path_.stem().string() + ".tmp-" +
                           std::to_string(::getpid()) + final_path_.extension().string();
  temp_path_ = final_path_.parent_path() / name;
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temp_path_, ignored);
  }
}

void AtomicFile::Commit() {
  std::error_code error;
  if (!std::filesystem::is_regular_file(temp_path_, error)) {
    throw std::runtime_error("could not write " + final_path_.string());
  }
  std::filesystem::rename(temp_path_, final_path_, error);
  if (error) {
    throw std::runtime_error("could not write " + final_path_.string() + ": " + error.message());
  }
  committed_ = true;
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  {
    std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw std::runtime_error("could not write " + path.string());
  }
  file.Commit();
}

namespace {

namespace fs = std::filesystem;

// Whether `name` is one of the hidden folders a writer of `output` leaves beside it: its
// staging folder, or the previous set it swapped out.
bool IsLeftover(const std::string& name, const std::string& output_name) {
  const std::string prefix = "." + output_name + ".";
  return name.rfind(prefix + "tmp-", 0) == 0 || name.rfind(prefix + "old-", 0) == 0;
}

}  // namespace

void StagingFolder::CheckReplaceable(const fs::path& output, const std::vector<std::string>& own) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(output, error);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status)) {
    throw InputError(output.string(), 0, "exists and is not a folder; refusing to replace it");
  }
  for (const auto& entry : fs::directory_iterator(output)) {
    const std::string name = entry.path().filename().string();
    if (name.front() == '.' || std::find(own.begin(), own.end(), name) != own.end()) continue;
    throw InputError(output.string(), 0,
                     "exists and holds '" + name +
                         "', which roomslam did not write there; refusing to replace it (choose a new or "
                         "empty folder)");
  }
}

StagingFolder::StagingFolder(const fs::path& output, std::vector<std::string> own)
    : output_(NormalOutputPath(output)), own_(std::move(own)) {
  CheckReplaceable(output_, own_);
  lock_ = std::make_unique<OutputLock>(output);  // messages name the output as given
  CheckReplaceable(output_, own_);  // again, now that nobody else writes it
  const fs::path parent = output_.parent_path();
  const std::string name = output_.filename().string();
  for (const auto& entry : fs::directory_iterator(parent)) {
    const std::string entry_name = entry.path().filename().string();
    std::error_code ignored;
    if (IsLeftover(entry_name, name) && entry.is_directory(ignored)) fs::remove_all(entry.path(), ignored);
  }
  path_ = parent / ("." + name + ".tmp-" + std::to_string(::getpid()));
  fs::create_directories(path_);
}

StagingFolder::~StagingFolder() {
  std::error_code ignored;
  if (!committed_) std::filesystem::remove_all(path_, ignored);
}

fs::path StagingFolder::Place(const fs::path& file) const {
  const fs::path inside = InsideFolder(file, output_);
  return inside.empty() ? file : path_ / inside;
}

void StagingFolder::Commit() {
  CheckReplaceable(output_, own_);
  std::error_code error;
  if (!fs::exists(fs::symlink_status(output_, error))) {
    fs::rename(path_, output_);
  } else if (::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, output_.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(path_, error);  // the previous set, now at the staging path
  } else {
    // A file system without the exchange: two renames, with a moment of no `output` between.
    const fs::path old = output_.parent_path() / ("." + output_.filename().string() + ".old-" + std::to_string(::getpid()));
    fs::rename(output_, old);
    fs::rename(path_, output_);
    fs::remove_all(old, error);
  }
  committed_ = true;
}

}  // namespace roomslam
