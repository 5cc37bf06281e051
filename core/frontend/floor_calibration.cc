#include "core/frontend/floor_calibration.h"

#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/common/error.h"
#include "core/common/pose2.h"
#include "core/io/sequence.h"

namespace roomslam {
namespace {

constexpr int kMaxPlanes = 4;  // planes tried per frame: a table top or a bench may come first

// PCL reports a frame without a plane on stderr; here that is an answer, not an error.
class QuietPcl {
 public:
  QuietPcl() : level_(pcl::console::getVerbosityLevel()) { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }
  ~QuietPcl() { pcl::console::setVerbosityLevel(level_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL level_;
};

double Median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

double Spread(const std::vector<double>& values, double median) {
  std::vector<double> deviations;
  for (const double v : values) deviations.push_back(std::fabs(v - median));
  return 1.4826 * Median(deviations);
}

}  // namespace

std::optional<FloorFit> FitFloor(const DepthImage& depth, const CameraIntrinsics& camera,
                                 const FloorFitOptions& options) {
  // A grid of about 0.5 degrees: some ten thousand points at any image size.
  const int step = std::max(1, static_cast<int>(std::lround(camera.PixelsForAngle(0.5 * kDegree))));
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int v = 0; v < depth.height; v += step) {
    for (int u = 0; u < depth.width; u += step) {
      const std::uint16_t raw = depth.at(u, v);
      if (raw == 0) continue;
      const double z = raw / camera.depth_factor;
      if (z > options.max_depth_m) continue;
      cloud->points.emplace_back(static_cast<float>((u - camera.cx) / camera.fx * z),
                                 static_cast<float>((v - camera.cy) / camera.fy * z), static_cast<float>(z));
    }
  }
  const int points = static_cast<int>(cloud->points.size());
  const int min_inliers = std::max(50, static_cast<int>(options.min_inlier_fraction * points));
  struct Plane {
    Eigen::Vector3d normal;  // pointing up, towards the optical frame's -y
    double height;           // of the camera above the plane (negative: a ceiling)
    int inliers;
  };
  std::vector<Plane> planes;
  const QuietPcl quiet;
  for (int plane = 0; plane < kMaxPlanes && static_cast<int>(cloud->points.size()) >= min_inliers; ++plane) {
    cloud->width = static_cast<std::uint32_t>(cloud->points.size());
    cloud->height = 1;
    // random = false: PCL seeds its generator with a constant, so runs are repeatable.
    auto model = std::make_shared<pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>>(cloud, false);
    model->setAxis(Eigen::Vector3f(0.0f, -1.0f, 0.0f));  // up, for a level camera (y points down)
    model->setEpsAngle(options.max_tilt_deg * kDegree);
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model);
    ransac.setDistanceThreshold(options.distance_m);
    ransac.setMaxIterations(options.ransac_iterations);
    if (!ransac.computeModel()) break;
    pcl::Indices inliers;
    ransac.getInliers(inliers);
    if (static_cast<int>(inliers.size()) < min_inliers) break;
    Eigen::VectorXf coefficients;
    ransac.getModelCoefficients(coefficients);
    Eigen::VectorXf refined;
    model->optimizeModelCoefficients(inliers, coefficients, refined);
    if (refined.size() == 4 && refined.head<3>().allFinite()) coefficients = refined;
    // n . p + d = 0 with n pointing up (towards -y): d is the camera's height above the plane.
    Eigen::Vector3d n = coefficients.head<3>().cast<double>();
    double d = coefficients[3];
    const double norm = n.norm();
    n /= norm, d /= norm;
    if (n.y() > 0.0) n = -n, d = -d;
    planes.push_back({n, d, static_cast<int>(inliers.size())});
    std::vector<bool> is_inlier(cloud->points.size(), false);
    for (const auto index : inliers) is_inlier[static_cast<std::size_t>(index)] = true;
    pcl::PointCloud<pcl::PointXYZ> rest;
    for (std::size_t i = 0; i < cloud->points.size(); ++i) {
      if (!is_inlier[i]) rest.points.push_back(cloud->points[i]);
    }
    cloud->points = std::move(rest.points);
  }
  if (planes.empty()) return std::nullopt;
  // Floor, table tops and ceiling are parallel, and the best supported plane is one of them; a
  // plane that RANSAC laid at a slant through edges (a table's, a wall's foot) is not parallel
  // to it. Of the parallel planes below the camera, the floor is the lowest.
  const Plane& strongest = *std::max_element(planes.begin(), planes.end(),
                                             [](const Plane& a, const Plane& b) { return a.inliers < b.inliers; });
  const Plane* floor = nullptr;
  for (const Plane& plane : planes) {
    if (plane.height < 0.1 || plane.normal.dot(strongest.normal) < std::cos(options.parallel_deg * kDegree)) continue;
    if (floor == nullptr || plane.height > floor->height) floor = &plane;
  }
  if (floor == nullptr) return std::nullopt;
  // The up direction in the camera body (x forward = optical z, y left = -x, z up = -y).
  const Eigen::Vector3d up(floor->normal.z(), -floor->normal.x(), -floor->normal.y());
  FloorFit fit;
  fit.height_m = floor->height;
  fit.pitch_deg = std::asin(std::clamp(-up.x(), -1.0, 1.0)) / kDegree;
  fit.roll_deg = std::atan2(up.y(), up.z()) / kDegree;
  fit.inliers = floor->inliers;
  fit.points = points;
  return fit;
}

std::string FloorCalibration::Describe() const {
  char text[160];
  std::snprintf(text, sizeof(text), "height %.3f m, pitch %.2f deg, roll %.2f deg (floor in %d of %d frames)",
                height_m, pitch_deg, roll_deg, frames_used, frames_tried);
  return text;
}

FloorCalibration CalibrateFromFloor(const Sequence& sequence, const FloorFitOptions& options) {
  const auto& frames = sequence.frames();
  FloorCalibration calibration;
  std::vector<double> heights, pitches, rolls;
  const int count = std::min<int>(options.frames, static_cast<int>(frames.size()));
  for (int k = 0; k < count; ++k) {
    // Spread evenly, the first and last frames included.
    const std::size_t index = count == 1 ? 0 : static_cast<std::size_t>(std::llround(
                                                   static_cast<double>(k) * (frames.size() - 1) / (count - 1)));
    ++calibration.frames_tried;
    const auto fit = FitFloor(sequence.ReadDepth(frames[index]), sequence.sensor().camera, options);
    if (!fit) continue;
    heights.push_back(fit->height_m);
    pitches.push_back(fit->pitch_deg);
    rolls.push_back(fit->roll_deg);
  }
  calibration.frames_used = static_cast<int>(heights.size());
  if (calibration.frames_used < options.min_frames) {
    throw InputError(sequence.folder().string(), 0,
                     "the floor was found in " + std::to_string(calibration.frames_used) + " of " +
                         std::to_string(calibration.frames_tried) +
                         " frames; calibrating from the floor needs the floor in view in at least " +
                         std::to_string(options.min_frames));
  }
  calibration.height_m = Median(heights);
  calibration.pitch_deg = Median(pitches);
  calibration.roll_deg = Median(rolls);
  calibration.height_spread_m = Spread(heights, calibration.height_m);
  calibration.pitch_spread_deg = Spread(pitches, calibration.pitch_deg);
  calibration.roll_spread_deg = Spread(rolls, calibration.roll_deg);
  // The camera body's pose on the base: x, y and yaw from the mounting the sequence gave.
  const auto xyzrpy = XyzRpyFromPose(CameraBodyPose(sequence.sensor().camera_in_base));
  calibration.camera_in_base = CameraFromBodyPose(xyzrpy[0], xyzrpy[1], calibration.height_m, calibration.roll_deg,
                                                  calibration.pitch_deg, xyzrpy[5] / kDegree);
  return calibration;
}

FloorCalibration ApplyFloorCalibration(Sequence* sequence, const FloorFitOptions& options) {
  FloorCalibration calibration = CalibrateFromFloor(*sequence, options);
  sequence->SetMounting(calibration.camera_in_base, "calibrated from the floor: " + calibration.Describe());
  return calibration;
}

}  // namespace roomslam
