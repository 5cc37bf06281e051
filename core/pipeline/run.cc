#include "core/pipeline/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/interrupt.h"
#include "core/common/progress.h"
#include "core/io/map_json.h"
#include "core/pipeline/frame_reader.h"

namespace roomslam {

FrameRecord MakeFrameRecord(const SequenceFrame& frame, const StepResult& step) {
  return {frame.index, frame.timestamp, step.pose, step.room, step.nodes, step.edges, step.frontend_ms, step.backend_ms};
}

RunResult RunEstimator(const Sequence& sequence, Estimator* estimator,
                       const StepObserver& observer, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto milliseconds = [](Clock::time_point since) {
    return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
  };
  RunResult result;
  result.method = estimator->Name();
  Progress progress("run " + estimator->Name(), static_cast<long>(sequence.frames().size()));
  const auto loop_start = Clock::now();
  {
    // Every frame's images are decoded and checked, whatever the estimator reads of them, so
    // that a bad image is reported (exit 2) before any output is written.
    FrameReader reader(sequence, static_cast<std::size_t>(std::max(0, options.read_ahead)), options.read_threads);
    while (true) {
      if (InterruptRequested()) {
        result.interrupted_by = InterruptSignal();
        break;
      }
      const auto frame_start = Clock::now();
      const DecodedFrame* decoded = reader.Next();
      if (!decoded) break;
      const SequenceFrame& frame = *decoded->frame;
      const FrameInput input{&frame, &decoded->depth, &decoded->color};
      const StepResult step = estimator->Step(input);
      FrameRecord record = MakeFrameRecord(frame, step);
      record.decode_ms = decoded->decode_ms;
      record.wait_ms = decoded->wait_ms;
      const auto output_start = Clock::now();
      if (observer) observer(record, input, *estimator);
      progress.Update(frame.index + 1);
      record.output_ms = milliseconds(output_start);
      record.frame_ms = milliseconds(frame_start);
      result.frames.push_back(record);
    }
  }
  result.loop_ms = milliseconds(loop_start);
  const auto finish_start = Clock::now();
  estimator->Finish();
  // The trajectory after every optimisation, not the poses as they were known online.
  const std::vector<Pose2> trajectory = estimator->Trajectory();
  for (std::size_t i = 0; i < result.frames.size() && i < trajectory.size(); ++i) {
    result.frames[i].pose = trajectory[i];
  }
  result.map = estimator->Snapshot();
  result.map.partial = result.interrupted_by != 0;
  result.finish_ms = milliseconds(finish_start);
  return result;
}

std::vector<Pose2> ReadRunTrajectory(const Sequence& sequence, const std::filesystem::path& trajectory_file,
                                     bool camera_frame) {
  const std::vector<StampedPose> trajectory = ReadTumTrajectory(trajectory_file);
  const auto& frames = sequence.frames();
  std::vector<Pose2> poses;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    // trajectory.txt keeps 6 decimals of the frames' timestamps.
    if (i >= frames.size() || std::fabs(frames[i].timestamp - trajectory[i].timestamp) > 1e-5) {
      throw InputError(trajectory_file.string(), 0,
                       "pose " + std::to_string(i + 1) + " (t = " + FormatTimestamp(trajectory[i].timestamp) +
                           ") is not at the time of the sequence's frame " + std::to_string(i) +
                           ": was the run made from another sequence? (give --sequence)");
    }
    const Eigen::Isometry3d base =
        camera_frame ? trajectory[i].pose * sequence.sensor().camera_in_base.inverse() : trajectory[i].pose;
    poses.push_back(ToPose2(base));
  }
  return poses;
}

std::vector<Pose2> DeadReckoning(const Sequence& sequence) {
  OdometryEstimator odometry;  // it reads nothing but the frames' odometry
  for (const SequenceFrame& frame : sequence.frames()) odometry.Step({&frame, nullptr, nullptr});
  return odometry.Trajectory();
}

namespace {

Eigen::Isometry3d InGroundTruthFrame(const Pose2& pose, const SensorSetup& sensor) {
  Eigen::Isometry3d result = ToIsometry(pose);
  if (sensor.groundtruth_frame == SensorSetup::Frame::kCamera) result = result * sensor.camera_in_base;
  return result;
}

}  // namespace

std::vector<StampedPose> TrajectoryInGroundTruthFrame(const RunResult& result,
                                                      const SensorSetup& sensor) {
  std::vector<StampedPose> trajectory;
  for (const FrameRecord& f : result.frames) trajectory.push_back({f.timestamp, InGroundTruthFrame(f.pose, sensor)});
  return trajectory;
}

std::vector<StampedPose> TrajectoryInGroundTruthFrame(const Sequence& sequence,
                                                      const std::vector<Pose2>& poses) {
  std::vector<StampedPose> trajectory;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    trajectory.push_back({sequence.frames()[i].timestamp, InGroundTruthFrame(poses[i], sequence.sensor())});
  }
  return trajectory;
}

void WriteRunOutputs(const std::filesystem::path& folder, const RunResult& result, const Sequence& sequence,
                     TrajectoryFrame frame) {
  std::vector<StampedPose> trajectory;
  for (const FrameRecord& f : result.frames) {
    Eigen::Isometry3d pose = ToIsometry(f.pose);
    if (frame == TrajectoryFrame::kCamera) pose = pose * sequence.sensor().camera_in_base;
    trajectory.push_back({f.timestamp, pose});
  }
  WriteTumTrajectory(folder / "trajectory.txt", trajectory,
                     {"roomslam trajectory, estimator: " + result.method,
                      frame == TrajectoryFrame::kBase
                          ? "pose of the robot base; the first pose is the origin"
                          : "pose of the camera's optical frame (as TUM's groundtruth.txt); the base starts at the origin",
                      "timestamp tx ty tz qx qy qz qw"});
  WriteMapJson(folder / "map.json", result.map);
  std::string csv = "frame,timestamp,room,nodes,edges,frontend_ms,backend_ms\n";
  char line[160];
  for (const FrameRecord& f : result.frames) {
    std::snprintf(line, sizeof(line), "%d,%.6f,%d,%d,%d,%.3f,%.3f\n", f.frame, f.timestamp, f.room,
                  f.nodes, f.edges, f.frontend_ms, f.backend_ms);
    csv += line;
  }
  WriteFileAtomically(folder / "stats.csv", csv);
}

}  // namespace roomslam
