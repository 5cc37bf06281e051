#include "core/common/file_roles.h"

#include <climits>
#include <optional>

#include "core/common/error.h"
#include "core/common/output_lock.h"
#include "core/common/text.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;

// The path with every symbolic link of its existing part resolved, absolute and without a
// trailing separator.
fs::path Resolve(const fs::path& path) {
  std::error_code error;
  fs::path absolute = fs::absolute(path, error);
  if (error) absolute = path;
  fs::path resolved = fs::weakly_canonical(absolute, error);
  if (error) resolved = absolute;
  resolved = resolved.lexically_normal();
  if (resolved.has_relative_path() && resolved.filename().empty()) resolved = resolved.parent_path();
  return resolved;
}

bool SameFile(const fs::path& a, const fs::path& b) {
  if (a == b) return true;
  std::error_code error;
  return fs::equivalent(a, b, error) && !error;  // a hard link to the same file
}

// Where `path` lies inside `folder`: the folder's entry it falls under ("" for the folder itself),
// or nothing when it lies outside it or under an entry the folder's role does not name.
std::optional<std::string> EntryOf(const fs::path& path, const fs::path& folder, const std::vector<std::string>& entries) {
  const fs::path relative = path.lexically_relative(folder);
  if (relative.empty()) return std::nullopt;
  if (relative == ".") return std::string();
  const std::string first = relative.begin()->string();
  if (first == "..") return std::nullopt;
  if (entries.empty()) return first;
  for (const std::string& entry : entries) {
    if (entry == first) return first;
  }
  return std::nullopt;
}

std::string Quoted(const fs::path& path) { return "'" + ShortPath(path.string()) + "'"; }

}  // namespace

fs::path InsideFolder(const fs::path& path, const fs::path& folder) {
  if (path.empty() || folder.empty()) return {};
  const fs::path relative = NormalOutputPath(path).lexically_relative(NormalOutputPath(folder));
  if (relative.empty() || *relative.begin() == ".." || relative == ".") return {};
  return relative;
}

std::vector<std::string> EntriesInside(const std::vector<fs::path>& files, const fs::path& folder) {
  std::vector<std::string> entries;
  for (const fs::path& file : files) {
    if (const fs::path inside = InsideFolder(file, folder); !inside.empty()) entries.push_back(inside.begin()->string());
  }
  return entries;
}

bool PathFitsFileSystem(const fs::path& path) {
  if (path.native().size() >= PATH_MAX) return false;
  for (const fs::path& name : path) {
    if (name.native().size() > NAME_MAX) return false;
  }
  return true;
}

void CheckPathFlag(const fs::path& path, const std::string& flag) {
  if (path.empty()) throw InputError(flag, 0, "an empty path names no file");
  if (!PathFitsFileSystem(path)) {
    throw InputError(flag, 0, Quoted(path) + " is longer than a file system allows (a name at most " +
                                  std::to_string(NAME_MAX) + " characters, the path at most " +
                                  std::to_string(PATH_MAX - 1) + ")");
  }
}

void FileRoles::Input(const fs::path& file, std::string label) {
  if (file.empty()) return;
  input_files_.push_back({file, Resolve(file), {}, std::move(label)});
}

void FileRoles::InputFolder(const fs::path& folder, std::vector<std::string> entries, std::string label) {
  if (folder.empty()) return;
  input_folders_.push_back({folder, Resolve(folder), std::move(entries), std::move(label)});
}

void FileRoles::Output(const fs::path& file, std::string flag) {
  CheckPathFlag(file, flag);
  output_files_.push_back({file, Resolve(file), {}, std::move(flag)});
}

void FileRoles::OutputFolder(const fs::path& folder, std::vector<std::string> entries, std::string flag) {
  CheckPathFlag(folder, flag);
  output_folders_.push_back({folder, Resolve(folder), std::move(entries), std::move(flag)});
}

void FileRoles::Check() const {
  for (std::size_t i = 0; i < output_files_.size(); ++i) {
    const Role& out = output_files_[i];
    for (const Role& in : input_files_) {
      if (SameFile(out.resolved, in.resolved)) {
        throw InputError(out.label, 0, Quoted(out.given) + " is an input of this command (" + in.label +
                                           "); an output never overwrites an input");
      }
    }
    for (const Role& in : input_folders_) {
      if (EntryOf(out.resolved, in.resolved, in.entries)) {
        throw InputError(out.label, 0, Quoted(out.given) + " lies among the files of " + in.label + " (" +
                                           Quoted(in.given) + "), which this command reads; an output never "
                                           "overwrites an input");
      }
    }
    for (std::size_t j = i + 1; j < output_files_.size(); ++j) {
      if (SameFile(out.resolved, output_files_[j].resolved)) {
        throw InputError(out.label, 0, Quoted(out.given) + " is also the file of " + output_files_[j].label +
                                           "; each output needs a file of its own");
      }
    }
    for (const Role& folder : output_folders_) {
      if (const auto entry = EntryOf(out.resolved, folder.resolved, folder.entries)) {
        throw InputError(out.label, 0,
                         entry->empty() ? Quoted(out.given) + " is the output folder of " + folder.label
                                        : Quoted(out.given) + " is '" + *entry + "' of the output set that " +
                                              folder.label + " " + Quoted(folder.given) + " holds");
      }
    }
  }
  for (const Role& folder : output_folders_) {
    for (const Role& in : input_folders_) {
      if (const auto entry = EntryOf(folder.resolved, in.resolved, in.entries)) {
        throw InputError(folder.label, 0,
                         Quoted(folder.given) + (entry->empty() ? " is " : " lies among the files of ") + in.label +
                             " (" + Quoted(in.given) + "), which this command reads; an output never overwrites an input");
      }
    }
    // An input, file or folder, that the new set would take the place of.
    for (const auto* inputs : {&input_files_, &input_folders_}) {
      for (const Role& in : *inputs) {
        if (EntryOf(in.resolved, folder.resolved, folder.entries)) {
          throw InputError(folder.label, 0, "the output set in " + Quoted(folder.given) + " would replace " +
                                                Quoted(in.given) + " (" + in.label + "), which this command reads");
        }
      }
    }
  }
}

}  // namespace roomslam
