#include "core/pipeline/estimator.h"

namespace roomslam {

StepResult OdometryEstimator::Step(const FrameInput& input) {
  const Pose2& odometry = input.frame->odometry;
  pose_ = started_ ? ApplyOdometry(pose_, last_odometry_, odometry) : Pose2();
  started_ = true;
  last_odometry_ = odometry;
  StepResult result;
  result.pose = pose_;
  return result;
}

MapSnapshot OdometryEstimator::Snapshot() const {
  MapSnapshot map;
  map.method = "odometry only (eq. 3): no walls, rooms or objects are estimated";
  return map;
}

}  // namespace roomslam
