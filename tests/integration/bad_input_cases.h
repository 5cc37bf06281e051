#pragma once

// The list of bad inputs and faults, in several files by kind: each case breaks one thing a user
// can get wrong (a flag, a file of the sequence, the configuration, a world, a map, a bag), runs
// the program as a user would, and checks the exit status, that the message names the file and
// the line or key, and what is left in the output folder: a run that fails leaves the previous
// run's outputs exactly as they were, and nothing half-written beside them.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "tests/integration/cli_util.h"
#include "tests/test_util.h"

namespace roomslam::bad_input {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::WriteText;

// What a case leaves in OUT, which holds a previous run's outputs before it.
enum class Left {
  kPrevious,  // the previous run's files, byte for byte
  kNewRun,    // a complete new run (the input was accepted)
  kNoOutput,  // commands that write no folder (eval, config, ...): OUT untouched as well
};

struct Case {
  const char* name;
  std::function<void(const fs::path& seq, const fs::path& dir)> setup;
  std::string command;  // {seq}, {out} and {dir} are replaced
  int status;
  std::vector<std::string> messages;  // each must appear in the output; {seq} and {dir} replaced
  Left left = Left::kPrevious;
};

// gtest prints a case by its name.
inline void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

inline std::string Substitute(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) {
    for (std::size_t at; (at = text.find(key)) != std::string::npos;) text.replace(at, key.size(), value);
  }
  return text;
}


// Edits of the sequence's files.
inline void ReplaceLine(const fs::path& file, int line, const std::string& text) {
  std::vector<std::string> lines;
  std::string content = ReadText(file), result;
  std::size_t start = 0;
  for (std::size_t end; (end = content.find('\n', start)) != std::string::npos; start = end + 1) {
    lines.push_back(content.substr(start, end - start));
  }
  ASSERT_LE(line, static_cast<int>(lines.size())) << file;
  lines[static_cast<std::size_t>(line - 1)] = text;
  for (const std::string& l : lines) result += l + "\n";
  WriteText(file, result);
}
inline void Replace(const fs::path& file, const std::string& from, const std::string& to) {
  std::string content = ReadText(file);
  const auto at = content.find(from);
  ASSERT_NE(at, std::string::npos) << from << " in " << file;
  WriteText(file, content.replace(at, from.size(), to));
}
inline void Append(const fs::path& file, const std::string& text) { WriteText(file, ReadText(file) + text); }
// The n-th image listed in rgb.txt or depth.txt (1-based among the data lines).
inline fs::path ListedImage(const fs::path& seq, const std::string& index, int n) {
  const std::string content = ReadText(seq / index);
  std::size_t at = 0;
  int data = 0;
  while (at < content.size()) {
    const std::size_t end = content.find('\n', at);
    const std::string line = content.substr(at, end - at);
    at = end + 1;
    if (line.empty() || line[0] == '#') continue;
    if (++data == n) return seq / line.substr(line.find(' ') + 1);
  }
  return {};
}
// A PNG header that declares `width` x `height` pixels, with no image data behind it.
inline std::string PngHeader(std::uint32_t width, std::uint32_t height) {
  std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
  for (const std::uint32_t v : {width, height}) {
    for (int shift = 24; shift >= 0; shift -= 8) png.push_back(static_cast<char>((v >> shift) & 0xff));
  }
  return png + std::string("\x10\0\0\0\0\0\0\0\0", 9);
}
inline const char* kWorldStart = R"({"format": "roomslam-world/1", "name": "w", )";
inline void World(const fs::path& dir, const std::string& rest) { WriteText(dir / "w.json", kWorldStart + rest); }
inline const char* kWalls = R"("walls": [{"from": [0, 0], "to": [4, 0]}, {"from": [4, 0], "to": [4, 3]}], )";
inline const char* kMapStart = R"({"format": "roomslam-map/1", )";

inline const char* kRun = "run {seq} -o {out}";
inline const char* kSim = "simulate {dir}/w.json -o {dir}/sim --width 64 --height 48 --rate 2";

// A bag of the sequence written by tests/tools/foreign_bag.py (a writer that is not roomslam's) as
// {dir}/f.bag, its detections as {dir}/f.detections.txt, with one damaged thing (its --fault).
inline void ForeignBag(const fs::path& seq, const fs::path& dir, const std::string& fault) {
  const std::string command = "python3 " + std::string(ROOMSLAM_SOURCE_DIR) + "/tests/tools/foreign_bag.py " +
                              seq.string() + " " + (dir / "f.bag").string() + " " +
                              (dir / "f.detections.txt").string() + (fault.empty() ? "" : " --fault " + fault);
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

// The fixture every case runs in: a copy of a small sequence as {seq}, its bag as {dir}/seq.bag, a
// previous run of it as {out}.
class BadInput : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite();
  static inline fs::path fixture_;
};

inline std::string CaseName(const ::testing::TestParamInfo<Case>& param) { return param.param.name; }

}  // namespace roomslam::bad_input
