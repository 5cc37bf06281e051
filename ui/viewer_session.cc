#include "ui/viewer_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/error.h"
#include "core/frontend/depth_cloud.h"
#include "core/frontend/floor_calibration.h"
#include "core/frontend/object_detector.h"
#include "core/io/map_json.h"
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
  if (!options.replay.empty()) {
    LoadReplay(options.replay);
  } else {
    const SlamOptions slam = ViewerSlamOptions(options);
    slam_ = std::make_unique<RoomSlam>(slam, sequence_.sensor(), MakeObjectDetector(slam.detector, sequence_));
  }
  StepForward();  // the first frame
}

void ViewerSession::LoadReplay(const std::filesystem::path& run) {
  const auto map = std::make_shared<const MapSnapshot>(ReadMapJson(run / "map.json"));
  replay_trajectory_ = ReadRunTrajectory(sequence_, run / "trajectory.txt", map->source_trajectory_frame == "camera");
  if (std::filesystem::exists(run / "history.jsonl")) {
    replay_ = ReadRunHistory(run / "history.jsonl");
  } else {
    // Without a history, the final map at every frame, the poses of trajectory.txt.
    for (std::size_t i = 0; i < replay_trajectory_.size(); ++i) {
      const SequenceFrame& frame = sequence_.frames()[i];
      replay_.push_back({{frame.index, frame.timestamp, replay_trajectory_[i], -1, 0, 0, 0.0, 0.0}, map});
    }
  }
  const std::string history = (run / "history.jsonl").string();
  if (replay_.size() > replay_trajectory_.size()) {
    throw InputError(history, 0, "has more frames than " + (run / "trajectory.txt").string() + " has poses");
  }
  for (std::size_t i = 0; i < replay_.size(); ++i) {
    if (replay_[i].record.frame != static_cast<int>(i) ||
        std::fabs(replay_[i].record.timestamp - sequence_.frames()[i].timestamp) > 1e-5) {
      throw InputError(history, static_cast<int>(i) + 1, "is not the sequence's frame " + std::to_string(i) +
                                                             ": was the run made from another sequence?");
    }
  }
  if (replay_.empty()) throw InputError(run.string(), 0, "the run holds no frames");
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
  HistoryEntry entry;
  if (slam_) {
    const StepResult step = slam_->Step({&frame, &depth, &color});
    entry.map = slam_->Snapshot();
    entry.record = MakeFrameRecord(frame, step);
  } else {
    // Replaying: the run's record of the frame, placed where its final trajectory puts it.
    const HistoryFrame& recorded = replay_[frame.index];
    entry.map = *recorded.map;
    entry.record = recorded.record;
    entry.record.pose = replay_trajectory_[frame.index];
  }
  newest_cloud_ = DepthToCloud(depth, color, sequence_.sensor(), kCloudStep);
  if (frame.index % kAccumulateEvery == 0) accumulator_.Add(Transformed(newest_cloud_, entry.record.pose));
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

std::vector<FrameRecord> ViewerSession::Records() const {
  std::vector<FrameRecord> records;
  records.reserve(history_.size());
  for (const HistoryEntry& entry : history_) records.push_back(entry.record);
  return records;
}

double ViewerSession::seconds_per_frame() const {
  const auto& f = sequence_.frames();
  return f.size() > 1 ? (f.back().timestamp - f.front().timestamp) / (f.size() - 1) : 1.0 / 30.0;
}

SceneFrame ViewerSession::Scene() const {
  const HistoryEntry& entry = history_[cursor_];
  const std::vector<Pose2> trajectory = slam_ ? slam_->Trajectory() : replay_trajectory_;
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
