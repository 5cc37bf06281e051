#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/frontend/cloud_accumulator.h"
#include "core/io/run_history.h"
#include "core/io/sequence.h"
#include "core/pipeline/frame_reader.h"
#include "core/pipeline/run.h"
#include "core/slam/room_slam.h"
#include "render/scene.h"
#include "ui/viewer.h"
#include "ui/viewer_inspector.h"

namespace roomslam {

// What the viewer shows, independent of any window: the SLAM core stepped frame by frame (with
// its background optimisation), or a finished run replayed from its outputs; a history of every
// processed frame to step back through, and the scene of the frame under the cursor.
class ViewerSession {
 public:
  explicit ViewerSession(const ViewerOptions& options);
  ViewerSession(const ViewerSession&) = delete;  // its frame reader holds on to its sequence
  ViewerSession& operator=(const ViewerSession&) = delete;

  int frames() const { return replaying() ? static_cast<int>(replay_.size()) : static_cast<int>(sequence_.frames().size()); }
  bool replaying() const { return slam_ == nullptr; }
  int processed() const { return static_cast<int>(history_.size()); }
  int cursor() const { return cursor_; }
  bool at_head() const { return cursor_ + 1 == processed(); }

  // One frame on: through the history, or by processing the next frame of the sequence.
  // Returns false at the end of the sequence.
  bool StepForward();
  bool StepBack();
  void Seek(int frame);  // within the processed frames
  void JumpToStart() { Seek(0); }
  void JumpToEnd() { Seek(processed() - 1); }

  // The scene at the cursor. Stepping back shows the map as it was at that frame; the
  // trajectory is the latest estimate up to that frame, the accumulated cloud what had been
  // gathered by then.
  SceneFrame Scene() const;
  // What was recorded of each processed frame (its graph size and times), in order.
  std::vector<FrameRecord> Records() const;

  // The inspector: what a click picked in the shown frame's map, as the map holds it now (its
  // observations, covariance and the graph poses that measured it; the robot's covariance
  // beside it), shown in Scene() until the next pick. A pick of nothing clears it.
  void Inspect(const MapPick& pick);
  const SceneInspection& inspection() const { return inspection_; }
  double seconds_per_frame() const;

 private:
  struct HistoryEntry {
    MapSnapshot map;
    FrameRecord record;
    std::size_t accumulated_adds = 0;
  };

  void LoadReplay(const std::filesystem::path& run);

  Sequence sequence_;
  std::unique_ptr<FrameReader> reader_;  // the frames, decoded ahead of StepForward
  std::unique_ptr<RoomSlam> slam_;  // none when replaying a finished run
  std::vector<HistoryFrame> replay_;
  std::vector<Pose2> replay_trajectory_;  // the run's final trajectory
  std::vector<Pose2> dead_reckoning_;
  std::vector<HistoryEntry> history_;
  CloudAccumulator accumulator_;
  CloudPoints newest_cloud_;  // the newest processed frame's, robot frame: no second decode
  SceneInspection inspection_;
  int cursor_ = -1;
};

}  // namespace roomslam
