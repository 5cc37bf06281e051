#pragma once

#include "core/common/pose2.h"
#include "core/types/measurements.h"
#include "core/io/image.h"
#include "core/io/sensor.h"

namespace roomslam {

// Every step-th pixel's point of a depth image (both directions) in the robot base frame, with
// its colour: the cloud the viewer draws, rebuilt from the images when stepping back in time.
CloudPoints DepthToCloud(const DepthImage& depth, const ColorImage& color, const SensorSetup& sensor,
                         int step, double max_depth_m = 5.0);

// The points moved from the robot frame into the map frame by the robot's pose (a rotation about
// z and a planar translation).
CloudPoints Transformed(const CloudPoints& cloud, const Pose2& pose);
void AppendTransformed(const CloudPoints& cloud, const Pose2& pose, CloudPoints* out);

}  // namespace roomslam
