#include "core/slam/estimator.h"

namespace roomslam {

StepResult OdometryEstimator::Step(const FrameInput& input) {
  const Pose2& odometry = input.frame->odometry;
  trajectory_.push_back(trajectory_.empty()
                            ? Pose2()
                            : ApplyOdometry(trajectory_.back(), last_odometry_, odometry));
  last_odometry_ = odometry;
  StepResult result;
  result.pose = trajectory_.back();
  return result;
}

MapSnapshot OdometryEstimator::Snapshot() const {
  MapSnapshot map;
  map.method = "odometry only (eq. 3): no walls, rooms or objects are estimated";
  return map;
}

}  // namespace roomslam
