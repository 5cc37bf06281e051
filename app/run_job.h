#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/eval/map_evaluation.h"
#include "core/frontend/floor_calibration.h"
#include "core/io/sequence.h"
#include "core/pipeline/run.h"
#include "core/slam/estimator.h"

namespace roomslam::app {

// What `run` and `demo` share: open a sequence, run the estimator, write every output.
struct RunJob {
  std::filesystem::path sequence, output;
  SequenceOptions sequence_options;
  EstimatorKind estimator = EstimatorKind::kRoomSlam;
  std::filesystem::path config;  // empty: the defaults (assets/config/default.json)
  int snapshot_every = 0;
  std::filesystem::path g2o;     // with a path, the whole graph in g2o's format
  TrajectoryFrame trajectory_frame = TrajectoryFrame::kBase;
  bool calibrate_floor = false;  // find the camera's height, pitch and roll from the floor first
  std::string title;
};

struct RunJobSummary {
  int frames = 0;
  int dropped_frames = 0;  // colour images with no depth partner or outside the odometry
  std::optional<FloorCalibration> calibration;  // with --calibrate-floor
  int rooms = 0, objects = 0;
  std::optional<double> ate_rmse_m, odometry_ate_rmse_m;
  std::optional<MapEvaluation> map_evaluation;  // when the sequence has its world.json
};

RunJobSummary ExecuteRunJob(const RunJob& job);

}  // namespace roomslam::app
