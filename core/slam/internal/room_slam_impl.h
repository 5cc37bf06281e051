#pragma once

// Private to core/slam: the state of RoomSlam, whose parts of the paper live in files of their
// own: room_slam.cc (a step: motion, room changes, keyframes, the room's graph),
// room_slam_association.cc (association bookkeeping: walls turning real, shared walls, objects),
// loop_closure.cc (loops on re-entry, known corridors), slam_map_retirement.cc (a visit folded
// into landmark priors) and background_solver.cc (the worker thread).

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "core/frontend/front_end.h"
#include "core/frontend/object_detector.h"
#include "core/slam/internal/background_solver.h"
#include "core/slam/data_association.h"
#include "core/slam/heading_gate.h"
#include "core/slam/room_graph.h"
#include "core/slam/room_slam.h"
#include "core/slam/slam_map.h"

namespace roomslam {

struct RoomSlam::Impl {
  Impl(const SlamOptions& o, const SensorSetup& s, std::unique_ptr<ObjectDetector> d)
      : options(o),
        sensor(s),
        detector(std::move(d)),
        front_end(o.front_end(), s),
        heading_gate(o.association.wall_theta_probability, o.walls.sigma_theta_deg * kDegree,
                     o.association.wall_theta_deg * kDegree) {
    if (o.backend.background) solver = std::make_unique<BackgroundSolver>();
    map.view_correlation = o.association.object_view_correlation;
    map.min_object_observations = o.association.min_object_observations;
    map.min_part_m = o.rooms.min_part_m;
    map.off_axis_rad = o.rooms.off_axis_deg * kDegree;
  }

  using Clock = std::chrono::steady_clock;
  static double Milliseconds(Clock::time_point since) {
    return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
  }
  // Keyframes after re-entering a known room during which walls are matched with the wider
  // relocalisation gate, and the evidence needed before the loop is closed.
  static constexpr int kRelocalisationKeyframes = 8;
  static constexpr int kLoopEvidence = 3;

  // One processed frame: its odometry and the keyframe its pose hangs from.
  struct FrameAnchor {
    Pose2 odometry;
    int keyframe = -1;
  };

  // A known room entered again: the loop is closed once the robot has re-observed enough of
  // the room's old landmarks.
  struct PendingLoop {
    int room = -1;
    int from_room = -1;
    int start_keyframe = -1;   // the room's last keyframe of its previous visit
    int entry_keyframe = -1;
    int frame = 0;
    int evidence = 0;
  };

  SlamOptions options;
  SensorSetup sensor;
  std::unique_ptr<ObjectDetector> detector;
  FrontEnd front_end;
  SlamMap map;
  std::unique_ptr<BackgroundSolver> solver;

  std::vector<FrameAnchor> frames;
  Pose2 pose, last_odometry;
  // The odometry's scale correction (motion.calibrate_scale): readings in, calibrated readings
  // out, the last of each kept to correct the next step.
  struct OdometryCalibration {
    double translation_scale = 1.0;
    std::optional<Pose2> last_raw;
    Pose2 last_calibrated;
  } odometry_calibration;
  int current_room = -1;
  int keyframes_since_optimisation = 0;
  int relocalising = 0;
  HeadingGate heading_gate;  // association.wall_theta_probability
  std::optional<PendingLoop> pending_loop;
  std::vector<LoopClosureSnapshot> loop_closures, rejected_loops;
  GraphSummary room_graph;
  RoomSlamStepInfo info;

  // A step (room_slam.cc).
  StepResult Step(const FrameInput& input);
  // The frame's odometry reading with its motion since the last one scaled by the calibration.
  Pose2 CalibratedOdometry(const Pose2& raw);
  // At the end of a visit: the scale that best maps the visit's odometry steps between graph
  // poses onto the optimised steps, folded into the calibration.
  void CalibrateOdometry();
  // Counts where the camera saw through the current room's real walls (Wall::open_bins).
  void NoteSightLines(const std::vector<Eigen::Vector2d>& far_points);
  // The current room's virtual sides pushed out to what the camera saw beyond them
  // (PushVirtualSidesBySight, rooms.push_by_sight).
  void PushVirtualSides(const std::vector<Eigen::Vector2d>& far_points);
  // The room change DetectRoom finds at this frame; true when the robot entered another room.
  bool ChangeRooms(const SequenceFrame& frame, double* backend_ms);
  // A new graph pose: associations, corridors, loops, the room's window and optimisation.
  int AddGraphPose(const SequenceFrame& frame, const Pose2& odometry, const FrontEndOutput& measured, bool entry,
                   double* backend_ms);
  // A new corridor that is a known corridor again is merged into it, closing a loop.
  double MergeKnownCorridor(const SequenceFrame& frame);
  // A long visit (a long corridor) keeps a window of its newest poses in the room's graph.
  void WindowLongVisit();
  void RetireCurrentVisit(std::size_t keep_newest = 0);
  Pose2 PoseOf(const FrameAnchor& f) const;
  GraphSelection RoomSelection(int room_id) const;
  // The current room graph's marginals for the inspector (a running optimisation waited for);
  // nothing outside a room graph or when they cannot be computed.
  std::optional<LandmarkCovariances> CurrentRoomMarginals();
  // The baseline: every graph pose, real wall and object in one graph, the first pose fixed.
  GraphSelection GlobalSelection() const;
  // At the end of the run: the whole map in one graph, virtual walls carried with their rooms.
  void OptimiseWholeMap();
  // Whether an object is measured from enough graph poses to be in the graphs and the map.
  bool Confirmed(int object) const { return map.Confirmed(map.objects[object]); }
  // `odometry`: the frame's reading as calibrated (CalibratedOdometry).
  int AddKeyframe(const SequenceFrame& frame, const Pose2& odometry, bool entry);
  bool NeedsKeyframe(const Pose2& odometry) const;
  // The first room: made from the nearest measured wall along the frame's dominant direction,
  // or of four virtual walls.
  void CreateFirstRoom(const FrontEndOutput& measured);
  // Counts a measured line towards turning a virtual wall real: the same line (within the wall
  // gates) in confirm_keyframes graph poses. Returns true when the wall has turned real.
  bool ConfirmVirtualWall(Wall* wall, const WallLine& measured) const;
  void AssociateWalls(Keyframe* kf, const std::vector<WallMeasurement>& walls);
  // The wall gates for this graph pose: the rho gate (wider while relocalising) and the angle
  // gate of heading_gate.
  WallGates CurrentWallGates() const;
  // The room's free wall (real or candidate) that a measurement matches within the gates.
  std::optional<int> MatchFreeWall(const WallMeasurement& m, const Room& room, const WallGates& gates) const;
  // A measured wall that no side of the room took: an observation of a free wall, a count
  // towards a candidate free wall, or a new candidate. Lines within twice the gates of a real
  // side are that side seen under a pose error and are left out. `matched`: the free walls
  // this graph pose has measured already (one measurement each).
  void AssociateFreeWall(Keyframe* kf, const WallMeasurement& m, const WallGates& gates, std::vector<int>* matched);
  // An observation of wall `id` by the keyframe (with eq. (2)'s sign) and its seen part grown.
  void AddWallObservation(Keyframe* kf, int id, const WallMeasurement& m);
  void AssociateObjects(Keyframe* kf, const std::vector<ObjectMeasurement>& objects);
  // Two objects of the current room whose estimates lie within association.cross_class_m of
  // each other are one (two objects cannot stand in one place), unless most graph poses that
  // measured the one measured from fewer measured both: that one is merged into the other. They
  // arise where a box given another class started an object before the first box of the
  // object's own class, or where two views placed one object apart before the optimisation
  // brought them together. Not in the paper.
  void MergeCoincidentObjects();
  // After an optimisation moved keyframe `newest` from `before` to its new pose, keyframes made
  // since (while a worker was solving) follow it rigidly.
  void CarryCorrection(int newest, const Pose2& before);
  void ApplyFinished(bool wait);
  // Optimises the current room's graph; returns the back-end time spent in this thread.
  double OptimiseRoom(bool force_synchronous);
  // Loop closure (paper, Section III-H): one optimisation across every keyframe from the
  // revisited room's previous visit to now, the oldest held fixed; priors of the visits in
  // between are re-anchored to the corrected poses. The loop is kept only if what the new
  // visit measured of the room's old landmarks adds to the optimum's chi2 no more than the
  // chi-square bound at loop_closure.check_probability for as many residuals (the same graph
  // optimised without them is the reference); else the estimates are put back as they were and
  // the loop is logged as rejected (not in the paper). Returns whether it was kept; adds the
  // time spent to *backend_ms.
  bool CloseLoop(const PendingLoop& loop, double* backend_ms);
  // After a rejected loop the robot is not in the room it seemed to enter: the keyframes since
  // the entry leave it for a new room around the robot, without what they measured of the
  // room's old landmarks, and the objects first seen since go with them.
  void LeaveWrongRoom(const PendingLoop& loop);
  // A loop closed; or a rejected one left behind (loop_closure.split_rejected), or its evidence
  // forgotten and the relocalisation's wide gate closed, so that the measurements that did not
  // fit do not pull the room's graph after all.
  void CloseOrLeave(const PendingLoop& loop, double* backend_ms);
  // The room's last keyframe before its current visit began, or -1.
  int PreviousVisitEnd(int room_id, int before_keyframe) const;
  // A room that has just become a corridor may be a known corridor entered again with a drifted
  // pose (paper, Section III-H): same direction, centre lines close, overlapping along the axis.
  std::optional<int> KnownCorridor(int room_id) const;
  // Folds room `from` into the known corridor `into`: its keyframes, observations and objects
  // move over, its two corridor walls become the known corridor's walls on the same sides.
  void MergeInto(int from, int into);
  void UpdateCorridorFlag(int room_id);
};

}  // namespace roomslam
