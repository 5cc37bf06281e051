#pragma once

#include <vector>

#include "core/frontend/cloud_accumulator.h"
#include "core/io/sequence.h"
#include "core/pipeline/run.h"
#include "render/scene.h"

namespace roomslam {

// What the scene of one frame is made of, wherever it comes from (a run being recorded, the
// viewer's history). Pointers, not copies: they must outlive the call.
struct SceneSources {
  const Sequence* sequence = nullptr;
  MapSnapshot map;                                  // the map as it was at the frame
  const FrameRecord* record = nullptr;              // the frame's record
  const std::vector<Pose2>* trajectory = nullptr;   // the latest estimate of every processed frame
  const std::vector<Pose2>* dead_reckoning = nullptr;
  const CloudPoints* cloud = nullptr;               // the frame's points, robot frame
  const CloudAccumulator* accumulator = nullptr;
  std::size_t accumulated_count = 0;                // of the accumulator's points, shown
};

// The one place a frame's scene is assembled, for the headless snapshots and the viewer: the
// map, the frame's cloud, the accumulated cloud, the trajectories up to the frame (thinned to at
// most 5000 points each) and the HUD. Ground truth is drawn anchored at the first pose (the
// alignment of the whole run is known only at its end).
SceneFrame AssembleScene(SceneSources sources);

// Follows a run frame by frame, for `run --snapshot-every`.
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
