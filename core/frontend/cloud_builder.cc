#include <cassert>

#include "core/frontend/internal/organized_cloud.h"

namespace roomslam::frontend_internal {

CloudBuilder::CloudBuilder(const SensorSetup& sensor, const CloudOptions& options)
    : sensor_(sensor), scale_(static_cast<float>(1.0 / sensor.camera.depth_factor)) {
  const CameraIntrinsics& k = sensor.camera;
  const Eigen::Matrix3f rotation = sensor.camera_in_base.rotation().cast<float>();
  auto rays = std::make_shared<std::vector<Eigen::Vector3f>>();
  rays->reserve(static_cast<std::size_t>(k.width) * k.height);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3f ray(static_cast<float>((u - k.cx) / k.fx),
                                static_cast<float>((v - k.cy) / k.fy), 1.0f);
      rays->push_back(rotation * ray);
    }
  }
  rays_ = std::move(rays);
  // Depth grows with the raw value, so the readings within [min_depth_m, max_depth_m] are one
  // run of raw values; 0 is no reading.
  for (int d = 1; d <= 65535; ++d) {
    const float z = static_cast<float>(d) * scale_;
    if (z < options.min_depth_m || z > options.max_depth_m) continue;
    if (valid_from_ > valid_to_) valid_from_ = d;
    valid_to_ = d;
  }
}

void CloudBuilder::Build(const DepthImage& depth, Frame* frame) const {
  const CameraIntrinsics& k = sensor_.camera;
  assert(depth.width == k.width && depth.height == k.height);
  frame->width = k.width;
  frame->height = k.height;
  frame->raw = depth.pixels.data();
  frame->valid_from = valid_from_;
  frame->valid_to = valid_to_;
  frame->scale = scale_;
  frame->rays = rays_;
  frame->origin = sensor_.camera_in_base.translation().cast<float>();
}

}  // namespace roomslam::frontend_internal
