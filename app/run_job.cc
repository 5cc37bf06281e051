#include "app/run_job.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/file_roles.h"
#include "core/eval/map_evaluation.h"
#include "core/eval/trajectory_error.h"
#include "core/slam/g2o_export.h"
#include "core/io/detections_file.h"
#include "core/io/run_history.h"
#include "core/io/world.h"
#include "core/frontend/object_detector.h"
#include "core/pipeline/run.h"
#include "core/pipeline/stage_profile.h"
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

// The files besides the fixed outputs that the run writes, with their flags: --g2o, --video and
// the exports.
std::vector<std::pair<fs::path, std::string>> ExtraFiles(const RunJob& job) {
  std::vector<std::pair<fs::path, std::string>> files = job.exports.FilesWithFlags();
  if (!job.g2o.empty()) files.emplace_back(job.g2o, "--g2o");
  if (!job.video.empty()) files.emplace_back(job.video, "--video");
  return files;
}

// The run's own entries of the output folder: its fixed outputs, and the demo's sequence.
std::vector<std::string> OwnEntries(const RunJob& job) {
  std::vector<std::string> own = RunOutputEntries();
  if (job.make_sequence) own.push_back(job.sequence.filename().string());
  return own;
}

// What an existing output folder may hold to be replaced: the own entries and the extra files
// that the run writes inside it.
std::vector<std::string> Replaceable(const RunJob& job) {
  std::vector<std::string> own = OwnEntries(job);
  std::vector<fs::path> extras;
  for (const auto& [file, flag] : ExtraFiles(job)) extras.push_back(file);
  for (std::string& entry : EntriesInside(extras, job.output)) own.push_back(std::move(entry));
  return own;
}

// What the run reads and writes. `image_folders`: the folders of the sequence that its index files
// list images in (rgb/, depth/), once it is open.
FileRoles RunJobRoles(const RunJob& job, const std::vector<std::string>& image_folders) {
  FileRoles roles;
  if (!job.make_sequence) {
    if (fs::is_directory(job.sequence)) {
      std::vector<std::string> entries = SequenceFolderEntries();
      entries.insert(entries.end(), image_folders.begin(), image_folders.end());
      roles.InputFolder(job.sequence, entries, "the sequence SEQ");
    } else {
      roles.Input(job.sequence, "the bag SEQ");
    }
  }
  const SequenceOptions& in = job.sequence_options;
  roles.Input(job.config, "--config");
  roles.Input(in.odometry_file, "--odometry");
  roles.Input(in.detections_file, "--detections");
  roles.Input(in.groundtruth_file, "--groundtruth");
  roles.OutputFolder(job.output, OwnEntries(job), "-o");
  for (const auto& [file, flag] : ExtraFiles(job)) roles.Output(file, flag);
  return roles;
}

// The first folder of every image path the sequence's frames list, relative to the sequence.
std::vector<std::string> ImageFolders(const Sequence& sequence) {
  std::vector<std::string> folders;
  if (sequence.is_bag()) return folders;
  for (const SequenceFrame& frame : sequence.frames()) {
    for (const fs::path& image : {frame.rgb_path, frame.depth_path}) {
      const fs::path relative = image.lexically_relative(sequence.folder());
      if (relative.empty()) continue;
      const std::string first = relative.begin()->string();
      if (std::find(folders.begin(), folders.end(), first) == folders.end()) folders.push_back(first);
    }
  }
  return folders;
}

}  // namespace

const std::vector<std::string>& RunOutputEntries() {
  static const std::vector<std::string> entries = {"trajectory.txt", "map.json",      "stats.csv",
                                                   "floorplan.png",  "floorplan.svg", "snapshots",
                                                   "history.jsonl"};
  return entries;
}

SlamOptions CheckRunJob(const RunJob& job) {
  if (job.snapshot_every < 0) throw InputError("--snapshot-every", 0, "must be >= 0");
  if (job.video_every < 1) throw InputError("--video-every", 0, "must be >= 1");
  if (job.video_fps < 1 || job.video_fps > 120) throw InputError("--video-fps", 0, "must be between 1 and 120");
  if (job.run.read_ahead < 0 || job.run.read_ahead > 64) throw InputError("--read-ahead", 0, "must be between 0 and 64");
  if (job.run.read_threads < 1 || job.run.read_threads > 16) throw InputError("--read-threads", 0, "must be between 1 and 16");
  if (!job.video.empty()) CheckVideoPath(job.video);
  job.exports.Check();
  if (!job.g2o.empty() && job.estimator != EstimatorKind::kRoomSlam) {
    throw InputError("--g2o", 0, "only the roomslam estimator has a graph to export");
  }
  RunJobRoles(job, {}).Check();
  StagingFolder::CheckReplaceable(job.output, Replaceable(job));
  return SlamOptions::Load(job.config);
}

RunJobSummary ExecuteRunJob(const RunJob& job) {
  const SlamOptions options = CheckRunJob(job);
  std::unique_ptr<StagingFolder> staging;
  fs::path sequence_folder = job.sequence;
  if (job.make_sequence) {
    staging = std::make_unique<StagingFolder>(job.output, Replaceable(job));
    sequence_folder = staging->path() / job.sequence.filename();
    job.make_sequence(sequence_folder);
  }
  Sequence sequence = Sequence::Open(sequence_folder, job.sequence_options);
  RunJobRoles(job, ImageFolders(sequence)).Check();  // images listed outside rgb/ and depth/ too
  if (sequence.dropped_boxes() > 0) {
    std::fprintf(stderr,
                 "roomslam: warning: %d frames held more than %zu detector boxes; their %ld lowest scored boxes "
                 "are dropped (a detector keeps at most %zu)\n",
                 sequence.frames_with_dropped_boxes(), kMaxBoxesPerFrame, sequence.dropped_boxes(), kMaxBoxesPerFrame);
  }
  std::optional<FloorCalibration> calibration;
  if (job.calibrate_floor) calibration = ApplyFloorCalibration(&sequence);
  std::unique_ptr<Estimator> estimator = MakeEstimator(job, sequence, options);
  if (!staging) staging = std::make_unique<StagingFolder>(job.output, Replaceable(job));
  const fs::path out = staging->path();

  // A file inside the output folder is part of the set, so it goes into the staging folder.
  const auto place = [&](const fs::path& path) { return staging->Place(path); };

  // With --snapshot-every N, the 3D view of every N-th frame, rendered headless; with --video,
  // the same view of every video_every-th frame into a video.
  StepObserver observer;
  std::unique_ptr<SceneRecorder> recorder;
  std::unique_ptr<SceneRenderer> renderer;
  if (job.snapshot_every > 0 || !job.video.empty()) {
    if (job.snapshot_every > 0) fs::create_directories(out / "snapshots");
    recorder = std::make_unique<SceneRecorder>(sequence);
    renderer = std::make_unique<SceneRenderer>();
    renderer->SetView(SceneView::kPerspective);
    if (!job.video.empty()) {
      const fs::path video = place(job.video);
      if (video.has_parent_path()) fs::create_directories(video.parent_path());
      renderer->OpenVideo(video, 960, 720, job.video_fps);
    }
    observer = [&](const FrameRecord& record, const FrameInput& input, const Estimator& current) {
      recorder->Record(record, input, current);
      const bool snapshot = job.snapshot_every > 0 && record.frame % job.snapshot_every == 0;
      const bool video = !job.video.empty() && record.frame % job.video_every == 0;
      if (!snapshot && !video) return;
      renderer->Show(recorder->Current(current), SceneLayers{});
      if (video) renderer->AddVideoFrame();
      if (!snapshot) return;
      char name[64];
      std::snprintf(name, sizeof(name), "frame_%06d.png", record.frame);
      renderer->WritePng(out / "snapshots" / name, 960, 720);
    };
  }
  // With --history, every frame's record and map (where it changed) for `view OUT`.
  std::unique_ptr<HistoryWriter> history;
  if (job.history) {
    history = std::make_unique<HistoryWriter>(out / "history.jsonl");
    observer = [&, scenes = std::move(observer)](const FrameRecord& record, const FrameInput& input,
                                                 const Estimator& current) {
      if (scenes) scenes(record, input, current);
      history->Add({record, std::make_shared<const MapSnapshot>(current.Snapshot())});
    };
  }
  RunResult result = RunEstimator(sequence, estimator.get(), observer, job.run);
  const auto outputs_start = std::chrono::steady_clock::now();
  if (renderer) renderer->CloseVideo();
  if (history) history->Close();
  result.map.source_sequence = fs::absolute(job.sequence).lexically_normal().string();
  result.map.source_trajectory_frame = std::string(kTrajectoryFrames.Name(job.trajectory_frame));
  WriteRunOutputs(out, result, sequence, job.trajectory_frame);
  if (!job.g2o.empty()) {
    const fs::path g2o = place(job.g2o);
    if (g2o.has_parent_path()) fs::create_directories(g2o.parent_path());
    WriteG2o(g2o, static_cast<const RoomSlam&>(*estimator).map(), options.graph());
  }
  WriteMapExports(job.exports, result.map, [&] {
    std::vector<Pose2> poses;
    for (const FrameRecord& record : result.frames) poses.push_back(record.pose);
    return BuildMapCloud(sequence, poses, job.exports.cloud_options);
  }, place);

  FloorPlanInput plan;
  plan.map = result.map;
  plan.title = job.title.empty() ? job.sequence.filename().string() : job.title;
  std::vector<Pose2> dead_reckoning = DeadReckoning(sequence);
  dead_reckoning.resize(result.frames.size());  // the frames processed, when interrupted
  for (std::size_t i = 0; i < result.frames.size(); ++i) {
    plan.estimate.push_back(result.frames[i].pose.translation());
    plan.odometry.push_back(dead_reckoning[i].translation());
  }
  const std::optional<Alignment> alignment = AlignToGroundTruth(sequence, result);
  if (alignment) {
    const Eigen::Matrix3d world_to_map = alignment->map_to_world.inverse();
    for (const auto& p : alignment->truth) plan.groundtruth.push_back((world_to_map * p.homogeneous()).head<2>());
  }
  WriteFloorPlan(out / "floorplan.png", out / "floorplan.svg", plan);

  RunJobSummary summary;
  summary.frames = static_cast<int>(result.frames.size());
  summary.sequence_frames = static_cast<int>(sequence.frames().size());
  summary.interrupted_by = result.interrupted_by;
  summary.dropped_frames = sequence.dropped_frames();
  summary.dropped_without_odometry = sequence.dropped_without_odometry();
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
  if (alignment && fs::exists(sequence_folder / "world.json")) {
    World world = LoadWorld(sequence_folder / "world.json");
    // Interrupted, the rooms to cover are those the robot entered by then: the processed frames'
    // ground truth stands in for the world's path.
    if (result.interrupted_by) world.path = alignment->truth;
    summary.map_evaluation = EvaluateMap(result.map, world, alignment->map_to_world);
  }
  staging->Commit();
  if (job.profile_stages) {
    summary.stage_profile = FormatStageProfile(
        result, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - outputs_start).count());
  }
  return summary;
}

}  // namespace roomslam::app
