#include "app/run_job.h"

#include <Eigen/Geometry>
#include <cstdio>
#include <memory>

#include "core/common/error.h"
#include "core/eval/trajectory_error.h"
#include "core/pipeline/run.h"
#include "render/floorplan.h"

namespace roomslam::app {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<Estimator> MakeEstimator(const std::string& name) {
  if (name == "odometry") return std::make_unique<OdometryEstimator>();
  throw InputError("--estimator", 0, "unknown estimator '" + name + "' (known: odometry)");
}

// Ground truth drawn in the map's frame: the rigid 2D fit of the estimate onto it, inverted.
std::vector<Eigen::Vector2d> GroundTruthInMapFrame(const Sequence& sequence,
                                                   const RunResult& result) {
  std::vector<Eigen::Vector2d> estimate, truth;
  for (std::size_t i = 0; i < result.frames.size(); ++i) {
    const auto& gt = sequence.frames()[i].groundtruth_base;
    if (!gt) continue;
    estimate.push_back(result.frames[i].pose.translation());
    truth.push_back(gt->translation());
  }
  if (truth.size() < 3) return {};
  Eigen::Matrix2Xd src(2, estimate.size()), dst(2, truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) src.col(k) = estimate[k], dst.col(k) = truth[k];
  const Eigen::Matrix3d estimate_to_truth = Eigen::umeyama(src, dst, false);
  const Eigen::Matrix3d truth_to_map = estimate_to_truth.inverse();
  std::vector<Eigen::Vector2d> drawn;
  for (const auto& p : truth) drawn.push_back((truth_to_map * p.homogeneous()).head<2>());
  return drawn;
}

}  // namespace

RunJobSummary ExecuteRunJob(const RunJob& job) {
  if (job.snapshot_every < 0) throw InputError("--snapshot-every", 0, "must be >= 0");
  if (job.snapshot_every > 0) {
    throw InputError("--snapshot-every", 0, "3D snapshots are not available in this build yet");
  }
  const Sequence sequence = Sequence::Open(job.sequence, job.sequence_options);
  std::unique_ptr<Estimator> estimator = MakeEstimator(job.estimator);
  fs::create_directories(job.output);

  const RunResult result = RunEstimator(sequence, estimator.get());
  WriteRunOutputs(job.output, result, sequence);

  FloorPlanInput plan;
  plan.map = result.map;
  plan.title = job.title.empty() ? job.sequence.filename().string() : job.title;
  const Pose2 odometry_origin_inverse = sequence.frames().front().odometry.inverse();
  for (std::size_t i = 0; i < result.frames.size(); ++i) {
    plan.estimate.push_back(result.frames[i].pose.translation());
    plan.odometry.push_back((odometry_origin_inverse * sequence.frames()[i].odometry).translation());
  }
  plan.groundtruth = GroundTruthInMapFrame(sequence, result);
  WriteFloorPlan(job.output / "floorplan.png", job.output / "floorplan.svg", plan);

  RunJobSummary summary;
  summary.frames = static_cast<int>(result.frames.size());
  summary.rooms = static_cast<int>(result.map.rooms.size());
  summary.objects = static_cast<int>(result.map.objects.size());
  if (!sequence.groundtruth().empty()) {
    const AteResult ate = ComputeAte(sequence.groundtruth(),
                                     TrajectoryInGroundTruthFrame(result, sequence.sensor()));
    if (ate.matched >= 3) summary.ate_rmse_m = ate.rmse;
    OdometryEstimator odometry;
    const RunResult dead_reckoning = RunEstimator(sequence, &odometry);
    const AteResult odometry_ate = ComputeAte(
        sequence.groundtruth(), TrajectoryInGroundTruthFrame(dead_reckoning, sequence.sensor()));
    if (odometry_ate.matched >= 3) summary.odometry_ate_rmse_m = odometry_ate.rmse;
  }
  return summary;
}

}  // namespace roomslam::app
