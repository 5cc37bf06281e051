#include "ui/viewer_session.h"

#include <algorithm>

#include <cstdio>

#include "core/frontend/depth_cloud.h"
#include "core/frontend/floor_calibration.h"
#include "core/frontend/object_detector.h"
#include "render/scene_recorder.h"

namespace roomslam {
namespace {

constexpr int kCloudStep = 4;         // every 4th pixel of the current frame is drawn
constexpr int kAccumulateEvery = 5;   // every 5th frame's points join the accumulated cloud

SlamOptions ViewerSlamOptions(const ViewerOptions& options) {
  SlamOptions slam = SlamOptions::Load(options.config);
  slam.backend.background = true;  // the window stays responsive while a room is optimised
  return slam;
}

}  // namespace

ViewerSession::ViewerSession(const ViewerOptions& options)
    : sequence_(Sequence::Open(options.sequence, options.sequence_options)),
      dead_reckoning_(DeadReckoning(sequence_)) {
  if (options.calibrate_floor) {
    std::fprintf(stderr, "camera %s\n", ApplyFloorCalibration(&sequence_).Describe().c_str());
  }
  const SlamOptions slam = ViewerSlamOptions(options);
  slam_ = std::make_unique<RoomSlam>(slam, sequence_.sensor(), MakeObjectDetector(slam.detector, sequence_));
  StepForward();  // the first frame
}

bool ViewerSession::StepForward() {
  if (cursor_ + 1 < processed()) {
    ++cursor_;
    return true;
  }
  if (processed() >= frames()) return false;
  const SequenceFrame& frame = sequence_.frames()[processed()];
  const DepthImage depth = sequence_.ReadDepth(frame);
  const ColorImage color = sequence_.ReadColor(frame);
  const StepResult step = slam_->Step({&frame, &depth, &color});
  newest_cloud_ = DepthToCloud(depth, color, sequence_.sensor(), kCloudStep);
  if (frame.index % kAccumulateEvery == 0) accumulator_.Add(Transformed(newest_cloud_, step.pose));
  HistoryEntry entry;
  entry.map = slam_->Snapshot();
  entry.record = MakeFrameRecord(frame, step);
  entry.accumulated_adds = accumulator_.adds();
  history_.push_back(std::move(entry));
  cursor_ = processed() - 1;
  return true;
}

bool ViewerSession::StepBack() {
  if (cursor_ <= 0) return false;
  --cursor_;
  return true;
}

void ViewerSession::Seek(int frame) { cursor_ = std::clamp(frame, 0, processed() - 1); }

double ViewerSession::seconds_per_frame() const {
  const auto& f = sequence_.frames();
  return f.size() > 1 ? (f.back().timestamp - f.front().timestamp) / (f.size() - 1) : 1.0 / 30.0;
}

SceneFrame ViewerSession::Scene() const {
  const HistoryEntry& entry = history_[cursor_];
  const std::vector<Pose2> trajectory = slam_->Trajectory();
  // The newest frame's points are at hand; an earlier frame's are rebuilt from its images.
  const SequenceFrame& frame = sequence_.frames()[cursor_];
  const CloudPoints earlier = at_head() ? CloudPoints{}
                                        : DepthToCloud(sequence_.ReadDepth(frame), sequence_.ReadColor(frame),
                                                       sequence_.sensor(), kCloudStep);
  return AssembleScene({&sequence_, entry.map, &entry.record, &trajectory, &dead_reckoning_,
                        at_head() ? &newest_cloud_ : &earlier, &accumulator_,
                        accumulator_.SizeAfter(entry.accumulated_adds)});
}

}  // namespace roomslam
