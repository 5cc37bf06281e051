#include "render/scene_recorder.h"

#include <cstdio>

#include "core/frontend/depth_cloud.h"

namespace roomslam {
namespace {

// At most `limit` points of a polyline, evenly picked, the last one kept.
std::vector<Eigen::Vector2d> Thinned(const std::vector<Eigen::Vector2d>& line, std::size_t limit) {
  if (line.size() <= limit) return line;
  std::vector<Eigen::Vector2d> out;
  const double step = static_cast<double>(line.size()) / limit;
  for (double i = 0; i < static_cast<double>(line.size()); i += step) out.push_back(line[static_cast<std::size_t>(i)]);
  out.push_back(line.back());
  return out;
}

}  // namespace

SceneRecorder::SceneRecorder(const Sequence& sequence, int cloud_step, int accumulate_every)
    : sequence_(sequence), cloud_step_(cloud_step), accumulate_every_(accumulate_every),
      dead_reckoning_(DeadReckoning(sequence)) {}

void SceneRecorder::Record(const FrameRecord& record, const FrameInput& input, const Estimator&) {
  cloud_ = DepthToCloud(*input.depth, *input.color, sequence_.sensor(), cloud_step_);
  if (accumulate_every_ > 0 && record.frame % accumulate_every_ == 0) {
    accumulator_.Add(Transformed(cloud_, record.pose));
  }
  last_ = record;
  any_ = true;
}

SceneFrame SceneRecorder::Current(const Estimator& estimator) const {
  SceneFrame frame;
  frame.map = estimator.Snapshot();
  frame.sensor = sequence_.sensor();
  frame.accumulated = &accumulator_.points();
  frame.accumulated_count = accumulator_.size();
  frame.accumulated_version = accumulator_.version();
  if (!any_) return frame;
  const int n = last_.frame + 1;
  std::vector<Eigen::Vector2d> estimate, odometry, truth;
  const std::vector<Pose2> trajectory = estimator.Trajectory();
  for (int i = 0; i < n && i < static_cast<int>(trajectory.size()); ++i) estimate.push_back(trajectory[i].translation());
  for (int i = 0; i < n; ++i) odometry.push_back(dead_reckoning_[i].translation());
  const auto& first_truth = sequence_.frames().front().groundtruth_base;
  for (int i = 0; i < n && first_truth; ++i) {
    if (const auto& gt = sequence_.frames()[i].groundtruth_base) {
      truth.push_back((first_truth->inverse() * *gt).translation());
    }
  }
  frame.estimate = Thinned(estimate, 5000);
  frame.odometry = Thinned(odometry, 5000);
  frame.groundtruth = Thinned(truth, 5000);
  frame.has_robot = true;
  frame.robot = trajectory.empty() ? last_.pose : trajectory.back();
  frame.cloud = Transformed(cloud_, frame.robot);
  SceneHud& hud = frame.hud;
  hud.frame = last_.frame;
  hud.frames = static_cast<int>(sequence_.frames().size());
  hud.timestamp = last_.timestamp - sequence_.frames().front().timestamp;
  hud.room = last_.room;
  for (const auto& room : frame.map.rooms) hud.corridor = hud.corridor || (room.id == last_.room && room.corridor);
  hud.nodes = last_.nodes;
  hud.edges = last_.edges;
  hud.frontend_ms = last_.frontend_ms;
  hud.backend_ms = last_.backend_ms;
  return frame;
}

}  // namespace roomslam
