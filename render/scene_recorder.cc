#include "render/scene_recorder.h"

#include <algorithm>

#include "core/frontend/depth_cloud.h"

namespace roomslam {
namespace {

constexpr std::size_t kMaxLinePoints = 5000;

// At most kMaxLinePoints of the first `count` poses' positions, evenly picked, the last kept.
std::vector<Eigen::Vector2d> Thinned(const std::vector<Pose2>& poses, std::size_t count) {
  count = std::min(count, poses.size());
  std::vector<Eigen::Vector2d> out;
  const std::size_t step = std::max<std::size_t>(1, count / kMaxLinePoints);
  for (std::size_t i = 0; i < count; i += step) out.push_back(poses[i].translation());
  if (count > 0) out.push_back(poses[count - 1].translation());
  return out;
}

}  // namespace

SceneFrame AssembleScene(SceneSources s) {
  SceneFrame scene;
  scene.map = std::move(s.map);
  const Sequence& sequence = *s.sequence;
  const auto& frames = sequence.frames();
  scene.sensor = sequence.sensor();
  scene.accumulated = &s.accumulator->points();
  scene.accumulated_count = s.accumulated_count;
  scene.accumulated_version = s.accumulator->version();
  if (!s.record) return scene;
  const FrameRecord& record = *s.record;
  const std::size_t shown = static_cast<std::size_t>(record.frame) + 1;
  scene.estimate = Thinned(*s.trajectory, shown);
  scene.odometry = Thinned(*s.dead_reckoning, shown);
  if (const auto& first = frames.front().groundtruth_base) {
    std::vector<Pose2> truth;
    for (std::size_t i = 0; i < shown && i < frames.size(); ++i) {
      if (frames[i].groundtruth_base) truth.push_back(first->inverse() * *frames[i].groundtruth_base);
    }
    scene.groundtruth = Thinned(truth, truth.size());
  }
  scene.has_robot = true;
  scene.robot = record.frame < static_cast<int>(s.trajectory->size()) ? (*s.trajectory)[record.frame] : record.pose;
  scene.cloud = Transformed(*s.cloud, scene.robot);
  SceneHud& hud = scene.hud;
  hud.frame = record.frame;
  hud.frames = static_cast<int>(frames.size());
  hud.timestamp = record.timestamp - frames.front().timestamp;
  hud.room = record.room;
  for (const auto& room : scene.map.rooms) hud.corridor = hud.corridor || (room.id == record.room && room.corridor);
  hud.nodes = record.nodes;
  hud.edges = record.edges;
  hud.frontend_ms = record.frontend_ms;
  hud.backend_ms = record.backend_ms;
  return scene;
}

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
  const std::vector<Pose2> trajectory = estimator.Trajectory();
  return AssembleScene({&sequence_, estimator.Snapshot(), any_ ? &last_ : nullptr, &trajectory, &dead_reckoning_,
                        &cloud_, &accumulator_, accumulator_.size()});
}

}  // namespace roomslam
