#include "core/common/atomic_file.h"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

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

StagingFolder::StagingFolder(const std::filesystem::path& output) {
  namespace fs = std::filesystem;
  const fs::path parent = output.has_parent_path() ? output.parent_path() : fs::path(".");
  fs::create_directories(parent);
  path_ = parent / ("." + output.filename().string() + ".tmp-" + std::to_string(::getpid()));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

StagingFolder::~StagingFolder() {
  std::error_code ignored;
  if (!moved_) std::filesystem::remove_all(path_, ignored);
}

void StagingFolder::MoveTo(const std::filesystem::path& output) {
  std::filesystem::remove_all(output);
  std::filesystem::rename(path_, output);
  moved_ = true;
}

}  // namespace roomslam
