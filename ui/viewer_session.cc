#include "ui/viewer_session.h"

#include <algorithm>

#include "core/frontend/depth_cloud.h"
#include "core/frontend/object_detector.h"

namespace roomslam {
namespace {

constexpr int kCloudStep = 4;         // every 4th pixel of the current frame is drawn
constexpr int kAccumulateEvery = 5;   // every 5th frame's points join the accumulated cloud

std::vector<Eigen::Vector2d> Positions(const std::vector<Pose2>& poses, int count) {
  std::vector<Eigen::Vector2d> out;
  const int n = std::min<int>(count, static_cast<int>(poses.size()));
  const int step = std::max(1, n / 5000);
  for (int i = 0; i < n; i += step) out.push_back(poses[i].translation());
  if (n > 0) out.push_back(poses[n - 1].translation());
  return out;
}

SlamOptions ViewerSlamOptions(const ViewerOptions& options) {
  SlamOptions slam = options.config.empty() ? SlamOptions() : SlamOptions::FromFile(options.config);
  slam.backend.background = true;  // the window stays responsive while a room is optimised
  return slam;
}

}  // namespace

ViewerSession::ViewerSession(const ViewerOptions& options)
    : sequence_(Sequence::Open(options.sequence, options.sequence_options)),
      dead_reckoning_(DeadReckoning(sequence_)) {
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
  entry.record = {frame.index, frame.timestamp, step.pose, step.room, step.nodes,
                  step.edges,  step.frontend_ms, step.backend_ms};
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
  SceneFrame scene;
  scene.map = entry.map;
  scene.sensor = sequence_.sensor();
  const std::vector<Pose2> trajectory = slam_->Trajectory();
  scene.estimate = Positions(trajectory, cursor_ + 1);
  scene.odometry = Positions(dead_reckoning_, cursor_ + 1);
  const auto& frames = sequence_.frames();
  if (frames.front().groundtruth_base) {
    std::vector<Pose2> truth;
    for (int i = 0; i <= cursor_; ++i) {
      if (frames[i].groundtruth_base) truth.push_back(frames[0].groundtruth_base->inverse() * *frames[i].groundtruth_base);
    }
    scene.groundtruth = Positions(truth, static_cast<int>(truth.size()));
  }
  scene.has_robot = true;
  scene.robot = cursor_ < static_cast<int>(trajectory.size()) ? trajectory[cursor_] : entry.record.pose;
  const SequenceFrame& frame = frames[cursor_];
  // The newest frame's points are at hand; an earlier frame's are rebuilt from its images.
  scene.cloud = Transformed(at_head() ? newest_cloud_
                                      : DepthToCloud(sequence_.ReadDepth(frame), sequence_.ReadColor(frame),
                                                     sequence_.sensor(), kCloudStep),
                            scene.robot);
  scene.accumulated = &accumulator_.points();
  scene.accumulated_count = accumulator_.SizeAfter(entry.accumulated_adds);
  scene.accumulated_version = accumulator_.version();
  SceneHud& hud = scene.hud;
  hud.frame = cursor_;
  hud.frames = static_cast<int>(frames.size());
  hud.timestamp = frame.timestamp - frames.front().timestamp;
  hud.room = entry.record.room;
  for (const auto& room : entry.map.rooms) hud.corridor = hud.corridor || (room.id == hud.room && room.corridor);
  hud.nodes = entry.record.nodes;
  hud.edges = entry.record.edges;
  hud.frontend_ms = entry.record.frontend_ms;
  hud.backend_ms = entry.record.backend_ms;
  return scene;
}

}  // namespace roomslam
