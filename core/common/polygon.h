#pragma once

// Plane geometry shared by the map, its evaluation and its drawing.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace roomslam {

// The area of a simple polygon (either winding), m^2.
double PolygonArea(const std::vector<Eigen::Vector2d>& polygon);

// The distance from p to the segment a-b (to a, when a and b coincide).
double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

// Whether a point lies inside a simple polygon (any shape; even-odd rule).
bool PolygonContains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& point);

// The weighted mean of directions taken modulo a quarter turn (walls square to each other count
// as one direction): each direction is a unit vector at four times its angle.
class QuarterTurnMean {
 public:
  void Add(double angle, double weight);
  // In (-pi/4, pi/4]; nothing when no weight was added or the directions cancel out.
  std::optional<double> Mean() const;

 private:
  Eigen::Vector2d sum_ = Eigen::Vector2d::Zero();
};

}  // namespace roomslam
