#pragma once

#include <vector>

#include "core/frontend/cloud_accumulator.h"
#include "core/io/sequence.h"
#include "core/pipeline/run.h"
#include "render/scene.h"

namespace roomslam {

// Follows a run frame by frame and assembles what the scene shows: the map, the current cloud,
// the accumulated cloud, the trajectories so far and the HUD. Ground truth is drawn anchored at
// the first pose (the alignment of the whole run is known only at its end).
class SceneRecorder {
 public:
  explicit SceneRecorder(const Sequence& sequence, int cloud_step = 4, int accumulate_every = 5);

  void Record(const FrameRecord& record, const FrameInput& input, const Estimator& estimator);
  // The scene after the last recorded frame.
  SceneFrame Current(const Estimator& estimator) const;

 private:
  const Sequence& sequence_;
  int cloud_step_, accumulate_every_;
  std::vector<Pose2> dead_reckoning_;
  CloudAccumulator accumulator_;
  CloudPoints cloud_;  // the last frame's, robot frame
  FrameRecord last_;
  bool any_ = false;
};

}  // namespace roomslam
