#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/types/detection.h"
#include "core/types/wall_line.h"

namespace roomslam {

// A wall measured in one frame (paper, Section III-D), in the robot base frame.
struct WallMeasurement {
  WallLine line;                       // canonical: rho >= 0 from the robot
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // seen extent
  // The stretches between from and to that its points cover, in order along the line: a
  // doorway in the wall is the gap between two of them.
  struct Piece {
    Eigen::Vector2d from, to;
  };
  std::vector<Piece> pieces;
  int lines = 0;                       // row lines grouped into this wall
  int points = 0;
  // Seen through a gap (a doorway) of a nearer wall measured in the same frame: it bounds
  // another room, not the one the robot is in.
  bool beyond_wall = false;
};

// An object measured in one frame (paper, Section III-C), in the robot base frame.
struct ObjectMeasurement {
  std::string class_name;
  double score = 0.0;
  // The object's centre on the floor, placed from the visible surfaces (not their centroid,
  // which lies in front of it).
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  // The spread of the points: the "point covariance", used in optimisation.
  Eigen::Matrix2d point_covariance = Eigen::Matrix2d::Identity();
  // Diagonal, variances twice the object's dimensions, dimensions twice the point standard
  // deviation: the "rigid-body covariance", used in data association.
  Eigen::Matrix2d rigid_covariance = Eigen::Matrix2d::Identity();
  int points = 0;
  double width_m = 0.0;                // the box's width at the object's front face
  bool beyond_wall = false;            // seen through a doorway, as for walls
  Detection box;
};

// A thinned copy of the frame's cloud in the base frame, for display.
struct CloudPoints {
  std::vector<Eigen::Vector3f> xyz;
  std::vector<std::array<std::uint8_t, 3>> rgb;
};

struct FrontEndOutput {
  std::vector<WallMeasurement> walls;
  std::vector<ObjectMeasurement> objects;
  // The farthest reading of each of a fan of image columns (one a degree), on the floor plane in
  // the base frame: the camera saw free space all the way there. Not in the paper.
  std::vector<Eigen::Vector2d> far_points;
  // The class of each of the frame's boxes of objects.min_score or more (ObjectClassKey), measured
  // or not: what the detector saw. Not in the paper.
  std::vector<std::string> detected;
  CloudPoints cloud;
};

}  // namespace roomslam
