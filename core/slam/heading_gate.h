#pragma once

#include <optional>
#include <vector>

#include "core/common/pose2.h"
#include "core/slam/slam_options.h"

namespace roomslam {

// The angle gate of wall association from the heading's uncertainty against each wall
// (association.wall_theta_probability). The paper's fixed 25 degrees are its odometry's drift in
// a building square to itself; where walls meet at a smaller angle (36 degrees in a pentagon), a
// line from the next wall met that gate as the robot stood by their corner, and its association
// turned the robot. A wall measured a moment ago is predicted as well as the lines' own noise; one
// measured long ago carries the heading's drift since, the motion model's rotation variance
// summed over the steps between (an upper bound: walls measured in between that the graph ties to
// it fix the heading too).
class HeadingGate {
 public:
  // Lines are compared within the chi-square bound at `probability` (0: always `widest_rad`, the
  // paper's gate) for two lines of `line_sigma_rad` each plus the drift, at most `widest_rad`.
  HeadingGate(double probability, double line_sigma_rad, double widest_rad);
  // The robot moved by `step` (the odometry between two graph poses).
  void Moved(const Pose2& step, const MotionOptions& motion);
  // A graph pose measured `wall`.
  void Seen(int wall);
  // The heading's drift (rad^2) since `wall` was last measured; nullopt if it never was.
  std::optional<double> DriftSince(int wall) const;
  // The gate (rad) for comparing a measured line with `wall`: the widest for a wall never
  // measured.
  double Gate(int wall) const;

 private:
  double sigmas_;                     // the bound in standard deviations; 0: off
  double line_sigma_rad_, widest_rad_;
  double drift_ = 0.0;                // the heading's variance summed over every step, rad^2
  std::vector<double> last_seen_at_;  // drift_ when each wall was last measured; < 0: never
};

}  // namespace roomslam
