#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/common/pose2.h"

namespace roomslam {

// A wall as an infinite line x cos(theta) + y sin(theta) = rho (paper, Fig. 1). The canonical
// form has rho >= 0 and theta in (-pi, pi]: the normal (cos theta, sin theta) then points from
// the frame's origin towards the line. Both (rho, theta) and (-rho, theta + pi) are the same line.
struct WallLine {
  double rho = 0.0;
  double theta = 0.0;

  Eigen::Vector2d normal() const;
  Eigen::Vector2d direction() const;  // along the line: the normal turned a quarter turn left
  // Signed distance of a point from the line, positive on the far side from the normal's base.
  double SignedDistance(const Eigen::Vector2d& point) const;
  WallLine Canonical() const;
};

// Eq. (2): the wall w, given in the world frame, as seen from robot pose r:
// (rho - x cos theta - y sin theta, theta - alpha). Not canonicalised: rho may come out negative
// when the robot and the world origin lie on opposite sides of the wall.
WallLine WallInRobotFrame(const WallLine& world, const Pose2& robot);
// The inverse of eq. (2): a wall measured in the robot frame, expressed in the world frame.
WallLine WallInWorldFrame(const WallLine& in_robot, const Pose2& robot);

// The line fitted to points in the plane (total least squares); nullopt for fewer than 2
// distinct points.
std::optional<WallLine> FitLine(const Eigen::Matrix2Xd& points);

// Where two walls cross; nullopt when they are (nearly) parallel.
std::optional<Eigen::Vector2d> Intersect(const WallLine& a, const WallLine& b);

// Whether the segment from `a` to `b` crosses the line (end points on strictly opposite sides).
bool SegmentCrosses(const WallLine& wall, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

// The smallest difference between two directions, in [0, pi].
double AngleDistance(double a, double b);

}  // namespace roomslam
