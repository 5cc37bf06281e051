#pragma once

// Private to core/io: the numbers a bag's messages hold, checked as the numbers of a sequence
// folder are (docs/formats.md): finite, positions within 100 km, quaternions of a usable length,
// a camera's intrinsics those of a camera. Each throws InputError naming the bag and
// `message` (a BagReader::Describe of the message) and the field.

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "core/io/rosbag/ros_messages.h"

namespace roomslam {

// A position and an x y z w quaternion as a pose; the quaternion is normalised.
Eigen::Isometry3d CheckedPose(const std::array<double, 3>& position, const std::array<double, 4>& orientation,
                              const std::string& bag, const std::string& message);
void CheckCameraInfo(const rosbag_io::CameraInfo& info, const std::string& bag, const std::string& message);

}  // namespace roomslam
