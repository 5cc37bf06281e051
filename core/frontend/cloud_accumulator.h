#pragma once

#include <cstdint>
#include <algorithm>
#include <unordered_map>
#include <vector>

#include "core/types/measurements.h"

namespace roomslam {

// The accumulated cloud for display: points in the map frame thinned to one per voxel, the
// first point to arrive in a voxel kept. Bounded: beyond max_points, new voxels are refused.
// Points are placed with the pose known when they arrive and are not moved by later
// optimisations.
class CloudAccumulator {
 public:
  // Points outside [min_z, max_z] (floor and ceiling, which would hide the floor plan from
  // above) are not kept.
  explicit CloudAccumulator(double voxel_m = 0.05, std::size_t max_points = 400000, float min_z = 0.1f,
                            float max_z = 2.2f)
      : voxel_(voxel_m), max_points_(max_points), min_z_(min_z), max_z_(max_z) {}

  void Add(const CloudPoints& map_frame_points);
  const CloudPoints& points() const { return points_; }
  // How many points the cloud held after the first `adds` calls to Add(): points arrive in
  // order, so the cloud as it was then is a prefix of points().
  std::size_t SizeAfter(std::size_t adds) const {
    return adds == 0 ? 0 : sizes_[std::min(adds, sizes_.size()) - 1];
  }
  std::size_t adds() const { return sizes_.size(); }
  std::size_t size() const { return points_.xyz.size(); }
  // Bumped whenever points were added, so a renderer can skip rebuilding an unchanged cloud.
  std::uint64_t version() const { return version_; }

 private:
  double voxel_;
  std::size_t max_points_;
  float min_z_, max_z_;
  std::unordered_map<std::uint64_t, std::uint32_t> voxels_;
  CloudPoints points_;
  std::vector<std::size_t> sizes_;
  std::uint64_t version_ = 0;
};

}  // namespace roomslam
