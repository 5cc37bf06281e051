#pragma once

#include <string>
#include <vector>

#include "core/common/enum_table.h"
#include "core/common/pose2.h"
#include "core/io/image.h"
#include "core/io/sequence.h"
#include "core/types/map_snapshot.h"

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

// The estimators `run` offers (--estimator).
enum class EstimatorKind { kRoomSlam, kOdometry };
inline constexpr EnumTable<EstimatorKind, 2> kEstimatorKinds{
    {{{EstimatorKind::kRoomSlam, "roomslam"}, {EstimatorKind::kOdometry, "odometry"}}}};

// Anything `run` can drive frame by frame: RoomSLAM, or a baseline such as odometry alone.
class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual std::string Name() const = 0;
  virtual StepResult Step(const FrameInput& input) = 0;
  // After the last frame: lets the estimator finish pending work (a last optimisation).
  virtual void Finish() {}
  virtual MapSnapshot Snapshot() const = 0;
  // The best estimate of every processed frame's pose so far, in processing order (after
  // Finish(), the trajectory that trajectory.txt holds).
  virtual std::vector<Pose2> Trajectory() const = 0;
};

// Dead reckoning: odometry composed with eq. (3) from the origin. It builds no map.
class OdometryEstimator final : public Estimator {
 public:
  std::string Name() const override { return "odometry"; }
  StepResult Step(const FrameInput& input) override;
  MapSnapshot Snapshot() const override;
  std::vector<Pose2> Trajectory() const override { return trajectory_; }

 private:
  std::vector<Pose2> trajectory_;
  Pose2 last_odometry_;
};

}  // namespace roomslam
