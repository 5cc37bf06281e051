#include "core/pipeline/map_cloud.h"

#include <algorithm>
#include <limits>

#include "core/common/progress.h"
#include "core/frontend/cloud_accumulator.h"
#include "core/frontend/depth_cloud.h"

namespace roomslam {

CloudPoints BuildMapCloud(const Sequence& sequence, const std::vector<Pose2>& poses, const MapCloudOptions& options) {
  CloudAccumulator accumulator(options.voxel_m, options.max_points, -std::numeric_limits<float>::infinity(),
                               std::numeric_limits<float>::infinity());
  const std::size_t frames = std::min(poses.size(), sequence.frames().size());
  const std::size_t step = static_cast<std::size_t>(std::max(1, options.frame_step));
  Progress progress("map cloud", static_cast<long>(frames));
  for (std::size_t i = 0; i < frames; i += step) {
    const SequenceFrame& frame = sequence.frames()[i];
    const CloudPoints cloud = DepthToCloud(sequence.ReadDepth(frame), sequence.ReadColor(frame), sequence.sensor(),
                                           std::max(1, options.pixel_step), options.max_depth_m);
    accumulator.Add(Transformed(cloud, poses[i]));
    progress.Update(static_cast<long>(i + 1));
  }
  return accumulator.points();
}

}  // namespace roomslam
