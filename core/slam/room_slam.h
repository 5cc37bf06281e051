#pragma once

#include <memory>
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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roomslam
