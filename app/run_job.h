#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/map_exports.h"
#include "core/eval/map_evaluation.h"
#include "core/frontend/floor_calibration.h"
#include "core/io/sequence.h"
#include "core/pipeline/run.h"
#include "core/slam/estimator.h"
#include "core/slam/slam_options.h"

namespace roomslam::app {

// What `run` and `demo` share: open a sequence, run the estimator, write every output.
struct RunJob {
  std::filesystem::path sequence, output;
  SequenceOptions sequence_options;
  EstimatorKind estimator = EstimatorKind::kRoomSlam;
  std::filesystem::path config;  // empty: the defaults (assets/config/default.json)
  int snapshot_every = 0;
  std::filesystem::path video;   // with a path, the 3D view as an Ogg Theora video
  int video_every = 2;           // of every N-th frame
  int video_fps = 15;
  bool history = false;          // OUT/history.jsonl: every frame's record and map, for `view OUT`
  std::filesystem::path g2o;     // with a path, the whole graph in g2o's format
  MapExports exports;            // --cloud, --grid, --geojson
  TrajectoryFrame trajectory_frame = TrajectoryFrame::kBase;
  bool calibrate_floor = false;  // find the camera's height, pitch and roll from the floor first
  RunOptions run;                // frames decoded ahead (--read-ahead)
  bool profile_stages = false;   // print where each frame's time went
  std::string title;
  // The demo's: the sequence is made inside the output set, at `sequence` (an entry of `output`),
  // by this function given the folder to write it into, so that the sequence and the outputs of
  // its run are one set, replaced as a whole.
  std::function<void(const std::filesystem::path& folder)> make_sequence;
};

// The entries a run writes into its output folder: an existing folder holding anything else
// (hidden files and `RunJob::keep` aside) is not replaced.
const std::vector<std::string>& RunOutputEntries();

struct RunJobSummary {
  int frames = 0;
  int sequence_frames = 0;  // the sequence's usable frames, all processed unless interrupted
  int interrupted_by = 0;   // the signal that stopped the run early, or 0
  int dropped_frames = 0;  // colour images with no depth partner or outside the odometry
  int dropped_without_odometry = 0;  // of those, the ones outside the odometry
  std::optional<FloorCalibration> calibration;  // with --calibrate-floor
  int rooms = 0, objects = 0;
  std::optional<double> ate_rmse_m, odometry_ate_rmse_m;
  std::optional<MapEvaluation> map_evaluation;  // when the sequence has its world.json
  std::string stage_profile;  // with profile_stages: FormatStageProfile's table
};

// Checks every flag of the job, the roles of its files (no output may be an input, or another
// output; core/common/file_roles.h) and that `output` may be replaced, and loads the
// configuration: everything a run can refuse before it does any work. Throws InputError.
SlamOptions CheckRunJob(const RunJob& job);

// Writes the outputs into a staging folder and swaps it in at the end (StagingFolder), so that
// `output` holds one whole run; interrupted, the outputs of the frames processed so far.
RunJobSummary ExecuteRunJob(const RunJob& job);

}  // namespace roomslam::app
