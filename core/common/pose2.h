#pragma once

#include <Eigen/Core>
#include <numbers>

namespace roomslam {

// One degree in radians: configuration angles are in degrees, the method works in radians.
inline constexpr double kDegree = std::numbers::pi / 180.0;

// Wraps an angle to (-pi, pi].
double WrapAngle(double angle);

// A planar rigid transform, an element of SE(2) (paper, Section III-A): rotation by `theta` then
// translation by (x, y). As a robot pose it maps robot-frame points into the world frame.
class Pose2 {
 public:
  Pose2() = default;
  Pose2(double x, double y, double theta);
  Pose2(const Eigen::Vector2d& translation, double theta);

  double x() const { return translation_.x(); }
  double y() const { return translation_.y(); }
  double theta() const { return theta_; }
  const Eigen::Vector2d& translation() const { return translation_; }
  Eigen::Matrix2d rotation() const;
  Eigen::Matrix3d matrix() const;

  Pose2 operator*(const Pose2& other) const;
  Eigen::Vector2d operator*(const Eigen::Vector2d& point) const;
  Pose2 inverse() const;

 private:
  Eigen::Vector2d translation_ = Eigen::Vector2d::Zero();
  double theta_ = 0.0;
};

// Eq. (3): the black-box motion model, r_i = r_{i-1} * (z_{i-1}^-1 * z_i), where z are
// consecutive odometry readings in the odometry's own frame.
Pose2 ApplyOdometry(const Pose2& previous_pose, const Pose2& previous_odometry,
                    const Pose2& odometry);

// Interpolates between two poses: linear in translation, shortest arc in rotation; s in [0, 1].
Pose2 Interpolate(const Pose2& a, const Pose2& b, double s);

}  // namespace roomslam
