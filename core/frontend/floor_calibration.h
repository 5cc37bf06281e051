#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "core/io/image.h"
#include "core/io/sensor.h"

namespace roomslam {

class Sequence;

// The camera's height, pitch and roll found from the floor (not in the paper), fitted with PCL's
// RANSAC in one depth image at a time: of the large planes whose normal is within max_tilt_deg
// of a level camera's up, and parallel to the best supported of them, the floor is the lowest
// below the camera.
struct FloorFitOptions {
  int frames = 30;               // spread evenly over the sequence
  double max_depth_m = 3.5;      // nearer readings only: depth noise grows with z^2
  double distance_m = 0.02;      // RANSAC inlier distance
  int ransac_iterations = 1000;  // per plane
  double max_tilt_deg = 35.0;    // of the floor's normal from the optical frame's up (-y)
  double min_inlier_fraction = 0.05;  // of the frame's sampled points
  double parallel_deg = 3.0;     // planes this close in direction to the best supported are level
  int min_frames = 3;            // fewer frames with a floor: the calibration fails
};

// One frame's floor: the camera's height above it and its pitch (positive = looking down) and
// roll (positive = right side down), as the camera body's (x forward, z up).
struct FloorFit {
  double height_m = 0.0, pitch_deg = 0.0, roll_deg = 0.0;
  int inliers = 0, points = 0;
};
std::optional<FloorFit> FitFloor(const DepthImage& depth, const CameraIntrinsics& camera,
                                 const FloorFitOptions& options);

// The medians over the sequence's frames, and their spread (1.4826 times the median absolute
// deviation, a standard deviation robust to a frame that took a table top for the floor).
struct FloorCalibration {
  double height_m = 0.0, pitch_deg = 0.0, roll_deg = 0.0;
  double height_spread_m = 0.0, pitch_spread_deg = 0.0, roll_spread_deg = 0.0;
  int frames_tried = 0, frames_used = 0;
  // The sequence's mounting with height, pitch and roll replaced; x, y and yaw, which the floor
  // does not show, are kept.
  Eigen::Isometry3d camera_in_base = Eigen::Isometry3d::Identity();
  std::string Describe() const;  // "height 0.600 m, pitch 6.00 deg, roll 0.00 deg (28 of 30 frames)"
};
// Throws InputError naming the sequence when fewer than options.min_frames frames show a floor.
FloorCalibration CalibrateFromFloor(const Sequence& sequence, const FloorFitOptions& options = {});
// Calibrates and gives the sequence the mounting found (`run --calibrate-floor`).
FloorCalibration ApplyFloorCalibration(Sequence* sequence, const FloorFitOptions& options = {});

}  // namespace roomslam
