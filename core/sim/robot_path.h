#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/common/pose2.h"

namespace roomslam {

// How the simulated robot follows a world's path: it starts at path[0] facing path[1], drives
// straight between waypoints at `speed`, and turns on the spot at each waypoint at `turn_rate`.
struct RobotMotion {
  double speed_m_per_s = 0.4;
  double turn_rate_rad_per_s = 0.6;
  double rate_hz = 30.0;
};

// The robot's motion along a path as a function of time.
class RobotPath {
 public:
  RobotPath(const std::vector<Eigen::Vector2d>& path, const RobotMotion& motion);

  double Duration() const { return duration_; }
  // The base pose at time t seconds from the start, clamped to [0, Duration()].
  Pose2 PoseAt(double t) const;

 private:
  struct Segment {  // a straight drive along the start heading, or a turn on the spot
    Pose2 start;
    double distance = 0.0, turn = 0.0, duration = 0.0;
  };
  std::vector<Segment> segments_;
  std::vector<double> starts_, ends_;  // each segment's start and end time
  double duration_ = 0.0;
};

// The robot base pose at every frame, sampled every 1/rate seconds from the start to the end of
// the path (the last sample is the end of the path).
std::vector<Pose2> SampleRobotPath(const std::vector<Eigen::Vector2d>& path,
                                   const RobotMotion& motion);

}  // namespace roomslam
