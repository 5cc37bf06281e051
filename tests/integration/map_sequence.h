#pragma once

// Maps a sequence with RoomSLAM and scores it against its ground truth and its world: what the
// end-to-end accuracy tests share.

#include <vector>

#include "core/eval/map_evaluation.h"
#include "core/eval/trajectory_error.h"
#include "core/frontend/object_detector.h"
#include "core/io/sequence.h"
#include "core/pipeline/run.h"
#include "core/slam/room_slam.h"

namespace roomslam::testing {

struct Outcome {
  double ate = 0, odometry_ate = 0;
  MapEvaluation map;
  Eigen::Matrix3d map_to_world = Eigen::Matrix3d::Identity();
  RunResult run;
  std::vector<StampedPose> trajectory;
};

inline Outcome MapSequence(const Sequence& sequence, const World& world, const SlamOptions& options = {}) {
  RoomSlam slam(options, sequence.sensor(), MakeObjectDetector(options.detector, sequence));
  Outcome outcome;
  outcome.run = RunEstimator(sequence, &slam);
  outcome.trajectory = TrajectoryInGroundTruthFrame(outcome.run, sequence.sensor());
  outcome.ate = ComputeAte(sequence.groundtruth(), outcome.trajectory).rmse;
  outcome.odometry_ate =
      ComputeAte(sequence.groundtruth(), TrajectoryInGroundTruthFrame(sequence, DeadReckoning(sequence))).rmse;
  std::vector<Eigen::Vector2d> estimate, truth;
  for (std::size_t i = 0; i < outcome.run.frames.size(); ++i) {
    estimate.push_back(outcome.run.frames[i].pose.translation());
    truth.push_back(sequence.frames()[i].groundtruth_base->translation());
  }
  outcome.map_to_world = FitMapToWorld(estimate, truth);
  outcome.map = EvaluateMap(outcome.run.map, world, outcome.map_to_world);
  return outcome;
}

}  // namespace roomslam::testing
