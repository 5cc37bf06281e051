#include "core/types/wall_line.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace roomslam {

Eigen::Vector2d WallLine::normal() const { return {std::cos(theta), std::sin(theta)}; }

Eigen::Vector2d WallLine::direction() const { return {-std::sin(theta), std::cos(theta)}; }

double WallLine::SignedDistance(const Eigen::Vector2d& point) const {
  return normal().dot(point) - rho;
}

WallLine WallLine::Canonical() const {
  if (rho < 0.0) return {-rho, WrapAngle(theta + std::numbers::pi)};
  return {rho, WrapAngle(theta)};
}

WallLine WallInRobotFrame(const WallLine& world, const Pose2& robot) {
  return {world.rho - robot.x() * std::cos(world.theta) - robot.y() * std::sin(world.theta),
          WrapAngle(world.theta - robot.theta())};
}

WallLine WallInWorldFrame(const WallLine& in_robot, const Pose2& robot) {
  const double theta = WrapAngle(in_robot.theta + robot.theta());
  return {in_robot.rho + robot.x() * std::cos(theta) + robot.y() * std::sin(theta), theta};
}

std::optional<WallLine> FitLine(const Eigen::Matrix2Xd& points) {
  if (points.cols() < 2) return std::nullopt;
  const Eigen::Vector2d mean = points.rowwise().mean();
  const Eigen::Matrix2Xd centred = points.colwise() - mean;
  const Eigen::Matrix2d scatter = centred * centred.transpose();
  if (scatter.trace() < 1e-12) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  const Eigen::Vector2d normal = solver.eigenvectors().col(0);  // smallest eigenvalue
  return WallLine{normal.dot(mean), std::atan2(normal.y(), normal.x())}.Canonical();
}

std::optional<Eigen::Vector2d> Intersect(const WallLine& a, const WallLine& b) {
  Eigen::Matrix2d m;
  m << std::cos(a.theta), std::sin(a.theta), std::cos(b.theta), std::sin(b.theta);
  const double determinant = m.determinant();
  if (std::fabs(determinant) < 1e-6) return std::nullopt;
  return m.inverse() * Eigen::Vector2d(a.rho, b.rho);
}

bool SegmentCrosses(const WallLine& wall, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double da = wall.SignedDistance(a), db = wall.SignedDistance(b);
  return (da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0);
}

double AngleDistance(double a, double b) { return std::fabs(WrapAngle(a - b)); }

}  // namespace roomslam
