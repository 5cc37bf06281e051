#pragma once

#include <string>

#include "core/common/pose2.h"
#include "core/io/image.h"
#include "core/io/sequence.h"
#include "core/map/map_snapshot.h"

namespace roomslam {

// What an estimator receives for one frame.
struct FrameInput {
  const SequenceFrame* frame = nullptr;
  const DepthImage* depth = nullptr;
  const ColorImage* color = nullptr;
};

// What it reports after the frame: the pose r_i and the size and cost of the current graph.
struct StepResult {
  Pose2 pose;
  int room = -1;
  int nodes = 0, edges = 0;
  double frontend_ms = 0.0, backend_ms = 0.0;
};

// Anything `run` can drive frame by frame: RoomSLAM, or a baseline such as odometry alone.
class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual std::string Name() const = 0;
  virtual StepResult Step(const FrameInput& input) = 0;
  virtual MapSnapshot Snapshot() const = 0;
};

// Dead reckoning: odometry composed with eq. (3) from the origin. It builds no map.
class OdometryEstimator final : public Estimator {
 public:
  std::string Name() const override { return "odometry"; }
  StepResult Step(const FrameInput& input) override;
  MapSnapshot Snapshot() const override;

 private:
  bool started_ = false;
  Pose2 pose_, last_odometry_;
};

}  // namespace roomslam
