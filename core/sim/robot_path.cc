#include "core/sim/robot_path.h"

#include <cmath>

namespace roomslam {
namespace {

// A piece of the motion: a straight drive or a turn on the spot, lasting `duration` seconds.
struct Segment {
  Pose2 start;
  double distance = 0.0;  // driven along the start heading
  double turn = 0.0;      // signed rotation
  double duration = 0.0;
};

Pose2 PoseWithin(const Segment& segment, double elapsed) {
  const double s = segment.duration > 0.0 ? std::clamp(elapsed / segment.duration, 0.0, 1.0) : 1.0;
  return segment.start * Pose2(s * segment.distance, 0.0, s * segment.turn);
}

}  // namespace

std::vector<Pose2> SampleRobotPath(const std::vector<Eigen::Vector2d>& path,
                                   const RobotMotion& motion) {
  std::vector<Segment> segments;
  double heading = std::atan2(path[1].y() - path[0].y(), path[1].x() - path[0].x());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d delta = path[i + 1] - path[i];
    const double target = std::atan2(delta.y(), delta.x());
    const double turn = WrapAngle(target - heading);
    if (std::fabs(turn) > 1e-9) {
      segments.push_back({Pose2(path[i], heading), 0.0, turn,
                          std::fabs(turn) / motion.turn_rate_rad_per_s});
    }
    heading = target;
    segments.push_back({Pose2(path[i], heading), delta.norm(), 0.0,
                        delta.norm() / motion.speed_m_per_s});
  }
  double total = 0.0;
  for (const Segment& s : segments) total += s.duration;

  std::vector<Pose2> poses;
  const double period = 1.0 / motion.rate_hz;
  std::size_t current = 0;
  double segment_start = 0.0;
  for (long frame = 0;; ++frame) {
    const double t = std::min(static_cast<double>(frame) * period, total);
    while (current + 1 < segments.size() && t > segment_start + segments[current].duration) {
      segment_start += segments[current].duration;
      ++current;
    }
    poses.push_back(PoseWithin(segments[current], t - segment_start));
    if (t >= total) break;
  }
  return poses;
}

}  // namespace roomslam
