#include "core/common/pose2.h"

#include <cmath>
#include <numbers>

namespace roomslam {

double WrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle + std::numbers::pi, kTwoPi);
  if (wrapped <= 0.0) wrapped += kTwoPi;
  return wrapped - std::numbers::pi;
}

Pose2::Pose2(double x, double y, double theta) : translation_(x, y), theta_(WrapAngle(theta)) {}

Pose2::Pose2(const Eigen::Vector2d& translation, double theta)
    : translation_(translation), theta_(WrapAngle(theta)) {}

Eigen::Matrix2d Pose2::rotation() const {
  const double c = std::cos(theta_);
  const double s = std::sin(theta_);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

Eigen::Matrix3d Pose2::matrix() const {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m.topLeftCorner<2, 2>() = rotation();
  m.topRightCorner<2, 1>() = translation_;
  return m;
}

Pose2 Pose2::operator*(const Pose2& other) const {
  return Pose2(translation_ + rotation() * other.translation_, theta_ + other.theta_);
}

Eigen::Vector2d Pose2::operator*(const Eigen::Vector2d& point) const {
  return translation_ + rotation() * point;
}

Pose2 Pose2::inverse() const {
  const Eigen::Matrix2d rt = rotation().transpose();
  return Pose2(-(rt * translation_), -theta_);
}

Pose2 ApplyOdometry(const Pose2& previous_pose, const Pose2& previous_odometry,
                    const Pose2& odometry) {
  return previous_pose * (previous_odometry.inverse() * odometry);
}

Pose2 Interpolate(const Pose2& a, const Pose2& b, double s) {
  const Eigen::Vector2d t = (1.0 - s) * a.translation() + s * b.translation();
  return Pose2(t, a.theta() + s * WrapAngle(b.theta() - a.theta()));
}

}  // namespace roomslam
