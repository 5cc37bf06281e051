#include "core/sim/robot_path.h"

#include <algorithm>
#include <cmath>

namespace roomslam {

RobotPath::RobotPath(const std::vector<Eigen::Vector2d>& path, const RobotMotion& motion) {
  double heading = std::atan2(path[1].y() - path[0].y(), path[1].x() - path[0].x());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d delta = path[i + 1] - path[i];
    const double target = std::atan2(delta.y(), delta.x());
    const double turn = WrapAngle(target - heading);
    if (std::fabs(turn) > 1e-9) {
      segments_.push_back({Pose2(path[i], heading), 0.0, turn, std::fabs(turn) / motion.turn_rate_rad_per_s});
    }
    heading = target;
    segments_.push_back({Pose2(path[i], heading), delta.norm(), 0.0, delta.norm() / motion.speed_m_per_s});
  }
  for (const Segment& s : segments_) {
    starts_.push_back(duration_);
    duration_ += s.duration;
    ends_.push_back(duration_);
  }
}

Pose2 RobotPath::PoseAt(double t) const {
  t = std::clamp(t, 0.0, duration_);
  // The first segment that ends at or after t: at a waypoint, the end of the segment before it.
  const std::size_t i = std::min(
      static_cast<std::size_t>(std::lower_bound(ends_.begin(), ends_.end(), t) - ends_.begin()), segments_.size() - 1);
  const Segment& segment = segments_[i];
  const double elapsed = t - starts_[i];
  const double s = segment.duration > 0.0 ? std::clamp(elapsed / segment.duration, 0.0, 1.0) : 1.0;
  return segment.start * Pose2(s * segment.distance, 0.0, s * segment.turn);
}

std::vector<Pose2> SampleRobotPath(const std::vector<Eigen::Vector2d>& path,
                                   const RobotMotion& motion) {
  const RobotPath robot(path, motion);
  std::vector<Pose2> poses;
  const double period = 1.0 / motion.rate_hz;
  for (long frame = 0;; ++frame) {
    const double t = std::min(static_cast<double>(frame) * period, robot.Duration());
    poses.push_back(robot.PoseAt(t));
    if (t >= robot.Duration()) break;
  }
  return poses;
}

}  // namespace roomslam
