#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "core/common/enum_table.h"
#include "core/io/sequence.h"
#include "core/io/tum_trajectory.h"
#include "core/slam/estimator.h"
#include "core/types/frame_record.h"

namespace roomslam {

FrameRecord MakeFrameRecord(const SequenceFrame& frame, const StepResult& step);

struct RunResult {
  std::string method;
  std::vector<FrameRecord> frames;
  MapSnapshot map;  // map.partial: stopped early
  int interrupted_by = 0;  // the signal that stopped the run before its last frame, or 0
  double loop_ms = 0.0;    // the frames, from the first read to the last frame's outputs
  double finish_ms = 0.0;  // the estimator's work after the last frame (Finish, trajectory, map)
};

struct RunOptions {
  // Frames read and decoded ahead in a worker thread (FrameReader); 0 decodes each frame in the
  // calling thread just before it is processed. The results are the same either way.
  int read_ahead = 4;
  int read_threads = 2;  // the workers decoding them, each its own frames
};

// Called after every frame with the frame's record, its input and the estimator (snapshots).
using StepObserver = std::function<void(const FrameRecord&, const FrameInput&, const Estimator&)>;

// Drives `estimator` over every frame of `sequence`. Bad images throw InputError. An interrupt
// request (core/common/interrupt.h) stops it before the next frame: the result then holds the
// frames processed so far, finished and optimised as at the end, marked partial.
RunResult RunEstimator(const Sequence& sequence, Estimator* estimator,
                       const StepObserver& observer = {}, const RunOptions& options = {});

// Odometry alone composed with eq. (3) from the origin, for every frame: the baseline that
// RoomSLAM improves on.
std::vector<Pose2> DeadReckoning(const Sequence& sequence);

// The trajectory in the frame that the sequence's ground truth describes (robot base, or camera
// for real TUM sequences), as the trajectory error is computed.
std::vector<StampedPose> TrajectoryInGroundTruthFrame(const RunResult& result,
                                                      const SensorSetup& sensor);
std::vector<StampedPose> TrajectoryInGroundTruthFrame(const Sequence& sequence,
                                                      const std::vector<Pose2>& poses);

// The robot base poses that a run's trajectory.txt holds, one for each of the sequence's frames
// from the first (as `run` wrote them); `camera_frame` when it describes the camera (what
// map.json's source says). A pose whose time is not its frame's is an InputError naming it.
std::vector<Pose2> ReadRunTrajectory(const Sequence& sequence, const std::filesystem::path& trajectory,
                                     bool camera_frame);

// What trajectory.txt describes: the robot base, or the camera's optical frame (what TUM's
// groundtruth.txt describes, for TUM's evaluate_ate.py).
enum class TrajectoryFrame { kBase, kCamera };
inline constexpr EnumTable<TrajectoryFrame, 2> kTrajectoryFrames{
    {{{TrajectoryFrame::kBase, "base"}, {TrajectoryFrame::kCamera, "camera"}}}};

// Writes trajectory.txt (in `frame`), map.json and stats.csv into `folder` (each atomically).
void WriteRunOutputs(const std::filesystem::path& folder, const RunResult& result, const Sequence& sequence,
                     TrajectoryFrame frame = TrajectoryFrame::kBase);

}  // namespace roomslam
