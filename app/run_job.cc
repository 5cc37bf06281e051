#include "app/run_job.h"

#include <Eigen/Geometry>
#include <cstdio>
#include <memory>

#include "core/common/error.h"
#include "core/eval/map_evaluation.h"
#include "core/eval/trajectory_error.h"
#include "core/slam/g2o_export.h"
#include "core/io/world.h"
#include "core/frontend/object_detector.h"
#include "core/pipeline/run.h"
#include "core/slam/room_slam.h"
#include "core/slam/slam_options.h"
#include "render/floorplan.h"
#include "render/scene.h"
#include "render/scene_recorder.h"

namespace roomslam::app {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<Estimator> MakeEstimator(const RunJob& job, const Sequence& sequence,
                                         const SlamOptions& options) {
  if (job.estimator == EstimatorKind::kOdometry) return std::make_unique<OdometryEstimator>();
  return std::make_unique<RoomSlam>(options, sequence.sensor(), MakeObjectDetector(options.detector, sequence));
}

// The rigid 2D fit of the estimated robot positions onto the ground truth's: the map frame in
// the world frame. Empty without ground truth.
struct Alignment {
  Eigen::Matrix3d map_to_world = Eigen::Matrix3d::Identity();
  std::vector<Eigen::Vector2d> truth;  // ground-truth positions of the frames that have one
};

std::optional<Alignment> AlignToGroundTruth(const Sequence& sequence, const RunResult& result) {
  Alignment alignment;
  std::vector<Eigen::Vector2d> estimate;
  for (std::size_t i = 0; i < result.frames.size(); ++i) {
    const auto& gt = sequence.frames()[i].groundtruth_base;
    if (!gt) continue;
    estimate.push_back(result.frames[i].pose.translation());
    alignment.truth.push_back(gt->translation());
  }
  if (estimate.size() < 3) return std::nullopt;
  alignment.map_to_world = FitMapToWorld(estimate, alignment.truth);
  return alignment;
}

}  // namespace

RunJobSummary ExecuteRunJob(const RunJob& job) {
  if (job.snapshot_every < 0) throw InputError("--snapshot-every", 0, "must be >= 0");
  Sequence sequence = Sequence::Open(job.sequence, job.sequence_options);
  std::optional<FloorCalibration> calibration;
  if (job.calibrate_floor) calibration = ApplyFloorCalibration(&sequence);
  const SlamOptions options = SlamOptions::Load(job.config);
  std::unique_ptr<Estimator> estimator = MakeEstimator(job, sequence, options);
  if (!job.g2o.empty() && job.estimator != EstimatorKind::kRoomSlam) {
    throw InputError("--g2o", 0, "only the roomslam estimator has a graph to export");
  }
  fs::create_directories(job.output);

  // With --snapshot-every N, the 3D view of every N-th frame, rendered headless.
  StepObserver observer;
  std::unique_ptr<SceneRecorder> recorder;
  std::unique_ptr<SceneRenderer> renderer;
  if (job.snapshot_every > 0) {
    fs::create_directories(job.output / "snapshots");
    recorder = std::make_unique<SceneRecorder>(sequence);
    renderer = std::make_unique<SceneRenderer>();
    renderer->SetView(SceneView::kPerspective);
    observer = [&](const FrameRecord& record, const FrameInput& input, const Estimator& current) {
      recorder->Record(record, input, current);
      if (record.frame % job.snapshot_every != 0) return;
      renderer->Show(recorder->Current(current), SceneLayers{});
      char name[64];
      std::snprintf(name, sizeof(name), "frame_%06d.png", record.frame);
      renderer->WritePng(job.output / "snapshots" / name, 960, 720);
    };
  }
  const RunResult result = RunEstimator(sequence, estimator.get(), observer);
  WriteRunOutputs(job.output, result, sequence, job.trajectory_frame);
  if (!job.g2o.empty()) WriteG2o(job.g2o, static_cast<const RoomSlam&>(*estimator).map(), options.graph());

  FloorPlanInput plan;
  plan.map = result.map;
  plan.title = job.title.empty() ? job.sequence.filename().string() : job.title;
  const std::vector<Pose2> dead_reckoning = DeadReckoning(sequence);
  for (std::size_t i = 0; i < result.frames.size(); ++i) {
    plan.estimate.push_back(result.frames[i].pose.translation());
    plan.odometry.push_back(dead_reckoning[i].translation());
  }
  const std::optional<Alignment> alignment = AlignToGroundTruth(sequence, result);
  if (alignment) {
    const Eigen::Matrix3d world_to_map = alignment->map_to_world.inverse();
    for (const auto& p : alignment->truth) plan.groundtruth.push_back((world_to_map * p.homogeneous()).head<2>());
  }
  WriteFloorPlan(job.output / "floorplan.png", job.output / "floorplan.svg", plan);

  RunJobSummary summary;
  summary.frames = static_cast<int>(result.frames.size());
  summary.dropped_frames = sequence.dropped_frames();
  summary.calibration = calibration;
  summary.rooms = static_cast<int>(result.map.rooms.size());
  summary.objects = static_cast<int>(result.map.objects.size());
  if (!sequence.groundtruth().empty()) {
    const AteResult ate = ComputeAte(sequence.groundtruth(),
                                     TrajectoryInGroundTruthFrame(result, sequence.sensor()));
    if (ate.matched >= 3) summary.ate_rmse_m = ate.rmse;
    const AteResult odometry_ate = ComputeAte(
        sequence.groundtruth(), TrajectoryInGroundTruthFrame(sequence, dead_reckoning));
    if (odometry_ate.matched >= 3) summary.odometry_ate_rmse_m = odometry_ate.rmse;
  }
  // A simulated sequence keeps its world: the map can be checked against it.
  if (alignment && fs::exists(job.sequence / "world.json")) {
    summary.map_evaluation =
        EvaluateMap(result.map, LoadWorld(job.sequence / "world.json"), alignment->map_to_world);
  }
  return summary;
}

}  // namespace roomslam::app
