#include <cmath>
#include <limits>

#include "core/frontend/internal/organized_cloud.h"

namespace roomslam::frontend_internal {

CloudBuilder::CloudBuilder(const SensorSetup& sensor, const CloudOptions& options)
    : sensor_(sensor), options_(options) {
  const CameraIntrinsics& k = sensor.camera;
  const Eigen::Matrix3f rotation = sensor.camera_in_base.rotation().cast<float>();
  rays_.reserve(static_cast<std::size_t>(k.width) * k.height);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3f ray(static_cast<float>((u - k.cx) / k.fx),
                                static_cast<float>((v - k.cy) / k.fy), 1.0f);
      rays_.push_back(rotation * ray);
    }
  }
}

void CloudBuilder::Build(const DepthImage& depth, const ColorImage& color, Frame* frame) const {
  const CameraIntrinsics& k = sensor_.camera;
  auto& cloud = frame->cloud;
  cloud.width = static_cast<std::uint32_t>(k.width);
  cloud.height = static_cast<std::uint32_t>(k.height);
  cloud.is_dense = false;
  cloud.points.resize(static_cast<std::size_t>(k.width) * k.height);
  frame->depth_m.assign(cloud.points.size(), 0.0f);
  const Eigen::Vector3f origin = sensor_.camera_in_base.translation().cast<float>();
  const float scale = static_cast<float>(1.0 / k.depth_factor);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const bool has_color = color.width == k.width && color.height == k.height;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    pcl::PointXYZRGB& p = cloud.points[i];
    const float z = depth.pixels[i] * scale;
    if (has_color) {
      p.r = color.rgb[3 * i], p.g = color.rgb[3 * i + 1], p.b = color.rgb[3 * i + 2];
    }
    if (depth.pixels[i] == 0 || z < options_.min_depth_m || z > options_.max_depth_m) {
      p.x = p.y = p.z = nan;
      continue;
    }
    frame->depth_m[i] = z;
    p.getVector3fMap() = origin + z * rays_[i];
  }
}

}  // namespace roomslam::frontend_internal
