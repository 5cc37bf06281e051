#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace roomslam {

// The files a command reads and the files it writes, declared before it does any work, so that
// Check() can refuse every way an output could overwrite an input or another output: an output
// that is an input file or lies inside an input folder's files, two outputs naming one file, an
// output inside an output folder that is one of that folder's own files (a --geojson OUT/map.json
// that run's map.json would replace), or an input inside an output folder. Paths are compared
// after symbolic links are resolved, and existing files by identity (a hard link is the same
// file). Every refusal is an InputError naming the flag.
class FileRoles {
 public:
  // An input file; `label` names it in messages ("--config", "MAP").
  void Input(const std::filesystem::path& file, std::string label);
  // An input folder of which the command reads the entries `entries` and everything below them
  // (a sequence: rgb.txt, rgb/, ...), or, with no entries, everything.
  void InputFolder(const std::filesystem::path& folder, std::vector<std::string> entries, std::string label);
  // An output file given by `flag`. An empty path, or one too long for the file system, is refused
  // here at once.
  void Output(const std::filesystem::path& file, std::string flag);
  // An output folder replaced as a set whose own files are `entries`.
  void OutputFolder(const std::filesystem::path& folder, std::vector<std::string> entries, std::string flag);

  // Throws InputError for the first conflict found.
  void Check() const;

 private:
  struct Role {
    std::filesystem::path given, resolved;
    std::vector<std::string> entries;
    std::string label;
  };
  std::vector<Role> input_files_, input_folders_, output_files_, output_folders_;
};

// `path` relative to `folder` where it lies inside it (a --g2o OUT/graph.g2o is part of run's
// output set in OUT), else empty; compared as written, after normalisation.
std::filesystem::path InsideFolder(const std::filesystem::path& path, const std::filesystem::path& folder);

// The first names, inside `folder`, of those of `files` that lie in it (the entries they add to
// an output set there).
std::vector<std::string> EntriesInside(const std::vector<std::filesystem::path>& files,
                                       const std::filesystem::path& folder);

// Whether a file system can hold the path: no name longer than NAME_MAX, the whole shorter than
// PATH_MAX.
bool PathFitsFileSystem(const std::filesystem::path& path);

// Throws InputError naming `flag` for an empty path or one that no file system can hold (a name
// over NAME_MAX, the whole over PATH_MAX), before any file is opened.
void CheckPathFlag(const std::filesystem::path& path, const std::string& flag);

}  // namespace roomslam
