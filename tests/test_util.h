#pragma once

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace roomslam::testing {

// A fresh folder under /tmp, removed with everything in it when the test ends.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "roomslam-test-XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// One 6 m x 4 m room with a doorway in its east wall, two objects, a path around the room.
inline const char* kBoxWorldJson = R"({
  "format": "roomslam-world/1",
  "name": "box",
  "walls": [
    {"from": [0, 0], "to": [6, 0]},
    {"from": [6, 0], "to": [6, 1.5]},
    {"from": [6, 2.5], "to": [6, 4]},
    {"from": [6, 4], "to": [0, 4]},
    {"from": [0, 4], "to": [0, 0], "height": 2.5, "glass": false}
  ],
  "objects": [
    {"class": "chair", "position": [4.5, 3.2], "size": [0.5, 0.5, 0.9], "yaw": 0.3},
    {"class": "dining table", "position": [1.2, 3.2], "size": [1.2, 0.7, 0.75]}
  ],
  "rooms": [{"name": "box", "polygon": [[0, 0], [6, 0], [6, 4], [0, 4]]}],
  "path": [[1.0, 1.0], [5.0, 1.0], [5.0, 2.5], [1.5, 2.5]]
})";

}  // namespace roomslam::testing
