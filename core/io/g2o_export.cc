#include "core/io/g2o_export.h"

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/common/atomic_file.h"
#include "core/slam/room_graph.h"

namespace roomslam {
namespace {

void Append(std::string* out, const char* format, auto... values) {
  char line[512];
  std::snprintf(line, sizeof(line), format, values...);
  *out += line;
}

}  // namespace

std::string GraphToG2o(const SlamMap& map, const SlamOptions& options) {
  std::string out;
  const int poses = static_cast<int>(map.keyframes.size());
  const int wall_base = poses;
  const int object_base = poses + static_cast<int>(map.walls.size());
  for (const Keyframe& kf : map.keyframes) {
    Append(&out, "VERTEX_SE2 %d %.9g %.9g %.9g\n", kf.id, kf.pose.x(), kf.pose.y(), kf.pose.theta());
  }
  for (const Wall& wall : map.walls) {
    if (!wall.real) continue;
    const WallLine line = wall.line.Canonical();
    Append(&out, "VERTEX_LINE2D %d %.9g %.9g\n", wall_base + wall.id, line.theta, line.rho);
  }
  for (const Object& object : map.objects) {
    if (object.room < 0) continue;
    Append(&out, "VERTEX_XY %d %.9g %.9g\n", object_base + object.id, object.position.x(), object.position.y());
  }
  if (poses > 0) Append(&out, "FIX %d\n", 0);
  const double wall_rho_information = 1.0 / std::pow(options.walls.sigma_rho_m, 2);
  const double wall_theta_information = 1.0 / std::pow(options.walls.sigma_theta_deg * std::numbers::pi / 180.0, 2);
  for (const Keyframe& kf : map.keyframes) {
    if (kf.id > 0) {
      const Keyframe& previous = map.keyframes[kf.id - 1];
      const Pose2 motion = previous.odometry.inverse() * kf.odometry;
      const Eigen::Vector3d sigma = OdometrySigma(motion, options.motion);
      Append(&out, "EDGE_SE2 %d %d %.9g %.9g %.9g %.9g 0 0 %.9g 0 %.9g\n", previous.id, kf.id, motion.x(), motion.y(),
             motion.theta(), 1.0 / (sigma[0] * sigma[0]), 1.0 / (sigma[1] * sigma[1]), 1.0 / (sigma[2] * sigma[2]));
    }
    for (const WallObservation& o : kf.walls) {
      if (!map.walls[o.wall].real) continue;
      // g2o's Line2D measurement is (theta, rho) in the pose's frame, with rho's sign as measured.
      Append(&out, "EDGE_SE2_LINE2D %d %d %.9g %.9g %.9g 0 %.9g\n", kf.id, wall_base + o.wall, o.measured.theta,
             o.measured.rho, wall_theta_information, wall_rho_information);
    }
    for (const ObjectObservation& o : kf.objects) {
      const Eigen::Matrix2d information = o.covariance.inverse();
      Append(&out, "EDGE_SE2_XY %d %d %.9g %.9g %.9g %.9g %.9g\n", kf.id, object_base + o.object, o.position.x(),
             o.position.y(), information(0, 0), information(0, 1), information(1, 1));
    }
  }
  return out;
}

void WriteG2o(const std::filesystem::path& path, const SlamMap& map, const SlamOptions& options) {
  WriteFileAtomically(path, GraphToG2o(map, options));
}

}  // namespace roomslam
