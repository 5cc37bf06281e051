#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace roomslam {

// A `roomslam-world/1` file (docs: formats.md): the building the simulator drives through.
struct WorldWall {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  double height = 2.5;
  bool glass = false;  // returns no depth reading
};

struct WorldObject {
  std::string class_name;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // centre of the footprint
  Eigen::Vector3d size = Eigen::Vector3d::Ones();      // width (x), depth (y), height
  double yaw = 0.0;
  // Furniture of no detector class (a cupboard, stacked cartons): it occludes and returns depth
  // but is never detected, and the evaluation does not count it. Its class may be any name.
  bool clutter = false;
  // Frames in which the simulator's detector boxed it, written beside a simulated sequence so
  // that the evaluation can count the objects the camera saw; absent in a world made by hand.
  std::optional<int> detected_frames = std::nullopt;
};

struct WorldRoom {
  std::string name;
  std::vector<Eigen::Vector2d> polygon;
};

struct World {
  std::string name;
  std::string source;  // the file it was read from (or the label it was parsed under), for messages
  std::vector<WorldWall> walls;
  std::vector<WorldObject> objects;
  std::vector<WorldRoom> rooms;  // ground truth for evaluation only
  std::vector<Eigen::Vector2d> path;

  double CeilingHeight() const;  // the tallest wall; 2.5 m without walls
};

// Parse errors throw InputError naming `file_label` and the key.
World ParseWorld(const std::string& json_text, const std::string& file_label);
World LoadWorld(const std::filesystem::path& path);

// The inverse of ParseWorld, for copies stored beside a simulated sequence.
std::string WorldToJson(const World& world);

}  // namespace roomslam
