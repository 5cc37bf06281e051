#include <signal.h>

#include <cstdio>
#include <string>

#include "app/commands.h"
#include "app/flags.h"
#include "app/map_evaluation_report.h"
#include "app/map_exports.h"
#include "app/run_job.h"
#include "core/common/assets.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/interrupt.h"
#include "core/io/bag_topics.h"
#include "core/io/world.h"
#include "core/sim/simulator.h"

namespace roomslam::app {
namespace {

void AddSequenceOptions(CLI::App* command, RunJob* job) {
  AddInputFlags(command, &job->sequence_options, &job->config);
  AddEnumFlag(command, "--estimator", kEstimatorKinds, &job->estimator, "estimator",
              "roomslam, or odometry (dead reckoning)");
  AddEnumFlag(command, "--trajectory-frame", kTrajectoryFrames, &job->trajectory_frame, "frame",
              "what trajectory.txt describes: base (the robot), or camera (its optical frame, as TUM's "
              "groundtruth.txt)");
  command->add_flag("--calibrate-floor", job->calibrate_floor,
                   "find the camera's height, pitch and roll from the floor before mapping (see calibrate); x, y "
                   "and yaw stay as sequence.json, the bag's tf or --extrinsics give them");
  command->add_option("--snapshot-every", job->snapshot_every,
                      "write a rendered 3D view every N frames into OUT/snapshots/");
  command->add_option("--video", job->video,
                      "write the 3D view (960x720, as the snapshots) as an Ogg Theora video, FILE.ogv");
  command->add_option("--video-every", job->video_every, "the video shows every N-th frame")->capture_default_str();
  command->add_option("--video-fps", job->video_fps, "the video's frames a second")->capture_default_str();
  command->add_flag("--history", job->history,
                   "also write OUT/history.jsonl, every frame's record and map, so that `view OUT` replays the run");
  AddExportFlags(command, &job->exports);
  command->add_option("--read-ahead", job->run.read_ahead,
                      "frames read and decoded ahead in a second thread (0: each in turn, in the main thread; "
                      "the results are the same)")
      ->capture_default_str();
  command->add_option("--read-threads", job->run.read_threads, "threads decoding the frames read ahead")
      ->capture_default_str();
  command->add_flag("--profile-stages", job->profile_stages,
                    "print where each frame's time went: decoding, front-end, back-end, outputs");
}

// Prints what a run did; an interrupted run then throws Interrupted, for main()'s exit status.
void PrintSummary(const RunJob& job, const RunJobSummary& summary) {
  if (summary.interrupted_by) {
    std::printf("interrupted by %s: stopped after %d of %d frames; the outputs are partial (map.json says "
                "\"partial\": true)\n",
                summary.interrupted_by == SIGINT ? "SIGINT" : "SIGTERM", summary.frames, summary.sequence_frames);
  }
  std::printf("processed %d frames: %d rooms, %d objects\n", summary.frames, summary.rooms,
              summary.objects);
  if (summary.dropped_frames > 0) {
    std::printf("dropped %d colour images: %d with no depth image within the tolerance, %d with no odometry "
                "reading near their time\n",
                summary.dropped_frames, summary.dropped_frames - summary.dropped_without_odometry,
                summary.dropped_without_odometry);
  }
  if (summary.calibration) std::printf("camera calibrated from the floor: %s\n", summary.calibration->Describe().c_str());
  if (summary.ate_rmse_m) {
    std::printf("ate_rmse_m=%.4f (odometry alone: %.4f)\n", *summary.ate_rmse_m,
                summary.odometry_ate_rmse_m.value_or(0.0));
  }
  if (const auto& e = summary.map_evaluation) std::printf("%s", MapEvaluationText(*e).c_str());
  const std::string out = job.output.string();
  std::printf("floor plan: %s/floorplan.png and %s/floorplan.svg\n", out.c_str(), out.c_str());
  std::printf("also written: %s/trajectory.txt, map.json, stats.csv\n", out.c_str());
  for (const auto& file : job.exports.Files()) std::printf("exported: %s\n", file.c_str());
  if (!job.video.empty()) std::printf("video: %s\n", job.video.c_str());
  if (!summary.stage_profile.empty()) std::printf("%s", summary.stage_profile.c_str());
  std::fflush(stdout);
  if (summary.interrupted_by) throw Interrupted{summary.interrupted_by};
}

}  // namespace

void AddInputFlags(CLI::App* command, SequenceOptions* sequence, std::filesystem::path* config) {
  AddCameraPresetFlag(command, &sequence->camera_preset,
                      "camera preset for a folder without sequence.json: fr1, fr2, fr3, ros");
  command->add_option("--odometry", sequence->odometry_file,
                      "odometry file (TUM format) to use instead of SEQ/odometry.txt");
  command->add_option("--config", *config, "configuration file (roomslam-config/1 JSON)");
  command->add_option("--groundtruth", sequence->groundtruth_file,
                      "ground truth to evaluate against instead of SEQ/groundtruth.txt: TUM format (the camera) "
                      "or MIT Stata's t_us,x,y,theta (*.gt.laser.poses, the robot base)");
  AddBagFlags(command, sequence);
}

void AddBagFlags(CLI::App* command, SequenceOptions* sequence) {
  command->add_option("--detections", sequence->detections_file,
                      "detections file (detections.txt format) to use instead of SEQ/detections.txt; for a bag, "
                      "its timestamps are the bag's");
  command->add_option_function<std::string>(
      "--topics", Validated("--topics", [sequence](const std::string& text) { sequence->topics = ParseBagTopics(text); }),
      "a bag's topics, where not found by layout: rgb=/a,depth=/b,odom=/c,info=/d,tf=/e");
  command->add_option_function<std::string>(
      "--extrinsics",
      Validated("--extrinsics", [sequence](const std::string& text) { sequence->extrinsics = ParseExtrinsics(text); }),
      "the camera's mounting on the base, \"x y z roll pitch yaw\" (m, degrees; camera body x forward, z up; "
      "pitch positive = looking down), over sequence.json or the bag's tf");
}

Command AddRunCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand("run", "run RoomSLAM over a sequence folder, headless");
  auto job = std::make_shared<RunJob>();
  command->add_option("SEQ", job->sequence, "sequence folder (TUM RGB-D layout) or ROS1 bag")->required();
  command->add_option("-o,--output", job->output, "output folder")->required();
  AddSequenceOptions(command, job.get());
  command->add_option("--g2o", job->g2o, "also write the whole graph in g2o's text format");
  return {command, [job] { PrintSummary(*job, ExecuteRunJob(*job)); }, true};
}

Command AddDemoCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand(
      "demo", "simulate the bundled demo world, run RoomSLAM on it headless, write the pictures");
  struct Settings {
    std::string output = "roomslam-demo";
    SimulatorOptions simulator;
    RunJob job;
  };
  auto s = std::make_shared<Settings>();
  s->simulator.rate_hz = 10.0;
  s->simulator.width = 320;
  s->simulator.height = 240;
  command->add_option("-o,--output", s->output, "output folder")->capture_default_str();
  AddSeedFlag(command, &s->simulator.seed, "simulator seed");
  command->add_option("--rate", s->simulator.rate_hz, "frame rate, Hz")->capture_default_str();
  command->add_option("--width", s->simulator.width, "image width")->capture_default_str();
  command->add_option("--height", s->simulator.height, "image height")->capture_default_str();
  AddSequenceOptions(command, &s->job);
  return {command, [s] {
            const World world = ParseWorld(std::string(BundledAsset("worlds/demo.json")),
                                           "assets/worlds/demo.json");
            RunJob job = s->job;
            job.sequence = std::filesystem::path(s->output) / "sequence";
            job.output = s->output;
            job.title = "roomslam demo: world '" + world.name + "'";
            // The sequence is simulated into the demo's output set, after every flag is checked.
            CheckSimulation(world, s->simulator);
            job.make_sequence = [&](const std::filesystem::path& folder) {
              const SimulationSummary simulated = SimulateInto(world, folder, s->simulator);
              std::printf("simulated %d frames of world '%s' -> %s\n", simulated.frames, world.name.c_str(),
                          job.sequence.c_str());
            };
            PrintSummary(job, ExecuteRunJob(job));
          }, true};
}

}  // namespace roomslam::app
