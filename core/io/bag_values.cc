#include "core/io/internal/bag_values.h"

#include <cmath>
#include <cstdio>

#include "core/common/error.h"
#include "core/io/image.h"
#include "core/io/text_table.h"

namespace roomslam {
namespace {

// A quaternion's components beyond this, or of no length, are no rotation anyone wrote down.
constexpr double kMaxQuaternion = 1e3;
constexpr double kMaxFocalPx = 1e6, kMaxCentrePx = 1e5;

void Check(double value, double min, double max, const std::string& field, const std::string& bag,
           const std::string& message) {
  if (std::isfinite(value) && value >= min && value <= max) return;
  char text[160];
  std::snprintf(text, sizeof(text), "%s: %g is %s", field.c_str(), value,
                std::isfinite(value) ? "out of range" : "not a finite number");
  char range[64];
  std::snprintf(range, sizeof(range), " (within [%g, %g])", min, max);
  throw InputError(bag, 0, message + ": " + text + range);
}

}  // namespace

Eigen::Isometry3d CheckedPose(const std::array<double, 3>& position, const std::array<double, 4>& orientation,
                              const std::string& bag, const std::string& message) {
  static const char* const kAxes[] = {"x", "y", "z", "w"};
  for (int i = 0; i < 3; ++i) Check(position[i], -kMaxPositionM, kMaxPositionM, std::string("position.") + kAxes[i], bag, message);
  for (int i = 0; i < 4; ++i) {
    Check(orientation[i], -kMaxQuaternion, kMaxQuaternion, std::string("orientation.") + kAxes[i], bag, message);
  }
  const Eigen::Quaterniond q(orientation[3], orientation[0], orientation[1], orientation[2]);
  if (q.norm() < 1e-9) throw InputError(bag, 0, message + ": the orientation is a zero quaternion");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(position[0], position[1], position[2]);
  return pose;
}

void CheckCameraInfo(const rosbag_io::CameraInfo& info, const std::string& bag, const std::string& message) {
  Check(info.k[0], 1e-3, kMaxFocalPx, "K[0] (fx)", bag, message);
  Check(info.k[4], 1e-3, kMaxFocalPx, "K[4] (fy)", bag, message);
  Check(info.k[2], -kMaxCentrePx, kMaxCentrePx, "K[2] (cx)", bag, message);
  Check(info.k[5], -kMaxCentrePx, kMaxCentrePx, "K[5] (cy)", bag, message);
  if (info.width < 1 || info.height < 1 || info.width > 16384 || info.height > 16384 ||
      static_cast<std::int64_t>(info.width) * info.height > kMaxImagePixels) {
    throw InputError(bag, 0, message + ": an image of " + std::to_string(info.width) + "x" + std::to_string(info.height) +
                                 " pixels (1 to 16384 a side, at most " + std::to_string(kMaxImagePixels) + " in all)");
  }
}

}  // namespace roomslam
