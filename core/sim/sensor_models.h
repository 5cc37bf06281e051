#pragma once

#include <cstdint>
#include <vector>

#include "core/common/pose2.h"
#include "core/common/random.h"
#include "core/io/image.h"
#include "core/io/sensor.h"
#include "core/io/tum_trajectory.h"
#include "core/io/world.h"
#include "core/sim/profile.h"
#include "core/sim/raycaster.h"
#include "core/sim/robot_path.h"
#include "core/types/detection.h"

namespace roomslam {

// The simulator's sensor and scene models (docs: formats.md, "Simulator profiles"), each drawing
// from its own random streams so that switching one effect on leaves the others' draws alone.

// sigma(z) of the profile's axial depth noise.
double DepthNoiseSigma(double z, const DepthModel& model);

// The depth image a Kinect-like sensor returns for the true one: noise (`scale` times the model's
// sigma, partly shared between neighbours), 1/z quantisation, shadows and flying pixels at depth
// edges, no reading at grazing angles, out of range or in dropout blobs; stored with
// `depth_factor`.
// `scratch`, when given, keeps the working buffers from frame to frame.
struct DepthScratch {
  std::vector<double> z, nodes, noise;
};
void SenseDepth(const RaycastImage& truth, const DepthModel& model, double scale, double fx,
                double depth_factor, Random* random, DepthImage* depth, DepthScratch* scratch = nullptr);

// Boxes of the objects in view (the extent of their visible pixels), jittered, missed for runs of
// frames, sometimes given a confusable class, among false boxes on walls and furniture.
class DetectionSimulator {
 public:
  // `objects`: the world's objects, then the movers, as the raycaster indexes them.
  DetectionSimulator(const DetectionModel& model, double noise_scale, double fx, std::uint64_t seed);

  std::vector<Detection> Detect(const std::vector<const WorldObject*>& objects, const RaycastImage& image);
  // Per object index of Detect's `objects`, the frames it was boxed in so far (under any class).
  const std::vector<int>& BoxedFrames() const { return boxed_frames_; }

 private:
  DetectionModel model_;
  double noise_scale_, fx_;
  Random boxes_, misses_, confusions_, false_boxes_;
  std::vector<bool> missing_;  // per object, in a run of misses
  std::vector<int> boxed_frames_;
};

// The wheel odometry of a run: at the frames (rate 0), or on its own clock with its own offset;
// wheel radius and wheelbase errors drawn per run; slip bursts; then the default per-step noise.
struct SimulatedOdometry {
  std::vector<StampedPose> poses;  // as written to odometry.txt
  double wheel_radius_error = 0.0, wheelbase_error = 0.0, time_offset_s = 0.0;
  int slip_bursts = 0;
};
// `frame_poses` and `frame_times`: the true poses at the frames, used as they are at rate 0.
SimulatedOdometry SimulateOdometry(const RobotPath& path, const std::vector<Pose2>& frame_poses,
                                   const std::vector<double>& frame_times, const OdometryModel& model,
                                   double noise_scale, std::uint64_t seed);

// Cupboards and cartons of no detector class, against the walls, clear of the path, the objects
// and each other. Returns how many were placed.
int AddClutter(const SceneModel& model, std::uint64_t seed, World* world);

// People walking to and fro along the robot's path, a little to one side of it.
class Crowd {
 public:
  Crowd(const SceneModel& model, const std::vector<Eigen::Vector2d>& path, std::uint64_t seed);
  std::vector<WorldObject> At(double t) const;

 private:
  struct Walker {
    double start = 0.0, side = 0.0, speed = 0.0;
  };
  std::vector<Eigen::Vector2d> path_;
  std::vector<double> along_;  // arc length at each waypoint
  std::vector<Walker> walkers_;
};

}  // namespace roomslam
