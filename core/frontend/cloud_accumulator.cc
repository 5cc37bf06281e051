#include "core/frontend/cloud_accumulator.h"

#include <cmath>

namespace roomslam {

void CloudAccumulator::Add(const CloudPoints& cloud) {
  const std::size_t before = points_.xyz.size();
  for (std::size_t i = 0; i < cloud.xyz.size() && points_.xyz.size() < max_points_; ++i) {
    const Eigen::Vector3f& p = cloud.xyz[i];
    if (p.z() < min_z_ || p.z() > max_z_) continue;
    // 21 bits per axis, offset so that +-50 km around the origin fits.
    auto cell = [this](float v) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / voxel_)) + (1 << 20)) & 0x1FFFFF;
    };
    const std::uint64_t key = cell(p.x()) | (cell(p.y()) << 21) | (cell(p.z()) << 42);
    if (!voxels_.emplace(key, static_cast<std::uint32_t>(points_.xyz.size())).second) continue;
    points_.xyz.push_back(p);
    points_.rgb.push_back(cloud.rgb[i]);
  }
  if (points_.xyz.size() != before) ++version_;
  sizes_.push_back(points_.xyz.size());
}

}  // namespace roomslam
