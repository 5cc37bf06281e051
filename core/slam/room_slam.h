#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/types/measurements.h"
#include "core/frontend/object_detector.h"
#include "core/io/sensor.h"
#include "core/slam/estimator.h"
#include "core/slam/slam_options.h"

namespace roomslam {

class SlamMap;

// What one step did, for the viewer's HUD and for tests.
struct RoomSlamStepInfo {
  int keyframe = -1;                 // the keyframe made at this frame, or -1
  int walls_measured = 0, walls_associated = 0;
  int objects_measured = 0, objects_associated = 0;
  bool optimised = false;
  bool loop_closed = false;
  bool loop_rejected = false;        // a loop's check failed (RoomSlam::Impl::CloseLoop)
  std::string room_event;            // "", "pushed", "set aside", "entered", "created", "merged"
};

// What the map holds now of one of its walls or objects, for the viewer's inspector.
struct LandmarkDetail {
  bool found = false;
  int observations = 0;     // graph poses that measured it
  std::vector<int> frames;  // the frames of those graph poses, in order
  // The marginal covariance of an object's position (x, y) or a wall's line (rho, theta): from
  // the current room's graph for its landmarks, else the prior its room's last visit left
  // (the marginal then). Empty for a landmark of neither.
  std::optional<Eigen::Matrix2d> covariance;
  std::string covariance_source;  // says which
};

// RoomSLAM (paper, Section III): per frame, the motion model of eq. (3), the front-end, room
// detection and creation, data association against the current room, and one small Ceres
// graph per room; loop closure across rooms when a known room or corridor is entered again.
class RoomSlam final : public Estimator {
 public:
  RoomSlam(const SlamOptions& options, const SensorSetup& sensor,
           std::unique_ptr<ObjectDetector> detector);
  ~RoomSlam() override;

  std::string Name() const override { return "roomslam"; }
  StepResult Step(const FrameInput& input) override;
  void Finish() override;
  MapSnapshot Snapshot() const override;
  std::vector<Pose2> Trajectory() const override;

  // What the last Step() did: its keyframe, associations, room event and loop closure.
  const RoomSlamStepInfo& last_step() const;
  const SlamMap& map() const;
  // The id of the room the robot is in (-1 before the first frame).
  int current_room() const;

  // The inspector's questions, answered for the map as it is now (a running optimisation is
  // waited for; the covariances come from one Ceres covariance computation on the current
  // room's graph, its first graph pose held fixed).
  LandmarkDetail InspectObject(int id);
  LandmarkDetail InspectWall(int id);
  // The newest graph pose's marginal (x, y, theta), relative to the room's first graph pose of
  // the visit; empty outside a room graph or when it cannot be computed.
  std::optional<Eigen::Matrix3d> RobotCovariance();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roomslam
