#pragma once

#include <vector>

#include "core/common/pose2.h"
#include "core/io/sequence.h"
#include "core/types/measurements.h"

namespace roomslam {

struct MapCloudOptions {
  int frame_step = 5;      // every n-th frame
  int pixel_step = 2;      // every n-th pixel of those frames, in both directions
  double voxel_m = 0.02;   // one point per voxel, the first to arrive
  double max_depth_m = 4.5;
  std::size_t max_points = 5'000'000;
};

// The point cloud of a run, for export: the depth images of the sequence's frames placed with
// `poses` (the estimated trajectory, robot base in the map frame, one per frame from the first;
// frames beyond it are skipped), thinned to one point per voxel. Unlike the viewer's
// accumulated cloud, floor and ceiling are kept and every point sits where the final estimate
// puts it.
CloudPoints BuildMapCloud(const Sequence& sequence, const std::vector<Pose2>& poses,
                          const MapCloudOptions& options = {});

}  // namespace roomslam
