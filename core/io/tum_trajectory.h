#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/pose2.h"

namespace roomslam {

// One line of a TUM trajectory file: `timestamp tx ty tz qx qy qz qw`.
struct StampedPose {
  double timestamp = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// Reads a TUM trajectory (groundtruth.txt, odometry.txt, trajectory.txt). Timestamps must
// increase; quaternions are normalised (a zero quaternion is an error). Errors name the line.
std::vector<StampedPose> ReadTumTrajectory(const std::filesystem::path& path);

// MIT Stata Center's ground truth (`*.gt.laser.poses`): lines `t_us,x,y,theta`, the robot base in
// the plane, times in microseconds; a first line that is not numbers is a header.
std::vector<StampedPose> ReadStataPoses(const std::filesystem::path& path);
// Ground truth in either format: Stata's when the first data line has commas, else TUM's.
// `describes_base` (when given) is set for Stata's, which holds the robot base, not the camera.
std::vector<StampedPose> ReadGroundTruthFile(const std::filesystem::path& path, bool* describes_base = nullptr);

// Formats the file atomically; `header` lines are written as # comments.
void WriteTumTrajectory(const std::filesystem::path& path, const std::vector<StampedPose>& poses,
                        const std::vector<std::string>& header);
std::string FormatTumLine(const StampedPose& pose);
// A timestamp as the TUM files write it (6 decimals), also for image file names.
std::string FormatTimestamp(double t);

// Planar poses and full 3D poses: z = 0 and rotation about z only, as simulated sequences use.
Eigen::Isometry3d ToIsometry(const Pose2& pose);
// Drops z, roll and pitch: the yaw of the rotation's x axis projected on the floor.
Pose2 ToPose2(const Eigen::Isometry3d& pose);

}  // namespace roomslam
