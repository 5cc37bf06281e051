#include "core/frontend/depth_cloud.h"

namespace roomslam {

CloudPoints DepthToCloud(const DepthImage& depth, const ColorImage& color, const SensorSetup& sensor,
                         int step, double max_depth_m) {
  CloudPoints cloud;
  const CameraIntrinsics& k = sensor.camera;
  const Eigen::Matrix3f rotation = sensor.camera_in_base.rotation().cast<float>();
  const Eigen::Vector3f origin = sensor.camera_in_base.translation().cast<float>();
  const bool has_color = color.width == depth.width && color.height == depth.height;
  for (int v = 0; v < depth.height; v += step) {
    for (int u = 0; u < depth.width; u += step) {
      const std::size_t i = static_cast<std::size_t>(v) * depth.width + u;
      if (depth.pixels[i] == 0) continue;
      const double z = depth.pixels[i] / k.depth_factor;
      if (z > max_depth_m) continue;
      const Eigen::Vector3f ray(static_cast<float>((u - k.cx) / k.fx), static_cast<float>((v - k.cy) / k.fy), 1.0f);
      cloud.xyz.push_back(origin + static_cast<float>(z) * (rotation * ray));
      if (has_color) {
        cloud.rgb.push_back({color.rgb[3 * i], color.rgb[3 * i + 1], color.rgb[3 * i + 2]});
      } else {
        cloud.rgb.push_back({200, 200, 200});
      }
    }
  }
  return cloud;
}

void AppendTransformed(const CloudPoints& cloud, const Pose2& pose, CloudPoints* out) {
  const Eigen::Matrix2f r = pose.rotation().cast<float>();
  const Eigen::Vector2f t = pose.translation().cast<float>();
  for (std::size_t i = 0; i < cloud.xyz.size(); ++i) {
    const Eigen::Vector3f& p = cloud.xyz[i];
    const Eigen::Vector2f xy = r * p.head<2>() + t;
    out->xyz.emplace_back(xy.x(), xy.y(), p.z());
    out->rgb.push_back(cloud.rgb[i]);
  }
}

CloudPoints Transformed(const CloudPoints& cloud, const Pose2& pose) {
  CloudPoints out;
  out.xyz.reserve(cloud.xyz.size());
  out.rgb.reserve(cloud.rgb.size());
  AppendTransformed(cloud, pose, &out);
  return out;
}

}  // namespace roomslam
