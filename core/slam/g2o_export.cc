#include "core/slam/g2o_export.h"

#include <Eigen/Geometry>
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

// A wall measurement as g2o's EDGE_SE2_LINE2D takes it: (theta, rho), g2o's order.
struct G2oLine {
  double theta = 0.0, rho = 0.0;
};

G2oLine G2oWallMeasurement(const WallObservation& observation) {
  // roomslam compares the measurement with the prediction flipped to (-rho, theta + pi) when
  // sign < 0 (core/slam/internal/residuals.h); g2o compares the unflipped prediction, so the
  // measurement is flipped instead: the same residual up to the sign of its rho component.
  if (observation.sign >= 0) return {WrapAngle(observation.measured.theta), observation.measured.rho};
  return {WrapAngle(observation.measured.theta + std::numbers::pi), -observation.measured.rho};
}

Eigen::Matrix3d G2oOdometryInformation(const Pose2& motion, const Eigen::Vector3d& sigma) {
  // roomslam's translation residual is R(a)^T (b - a) - u, g2o's is R(u)^T of that: the same
  // cost needs the information rotated into the frame at the end of the measured motion.
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(motion.theta()).toRotationMatrix();
  const Eigen::Matrix2d translation =
      rotation.transpose() * sigma.head<2>().cwiseInverse().cwiseAbs2().asDiagonal() * rotation;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  information.topLeftCorner<2, 2>() = translation;
  information(2, 2) = 1.0 / (sigma[2] * sigma[2]);
  return information;
}

}  // namespace

std::string GraphToG2o(const SlamMap& map, const GraphOptions& options) {
  std::string out;
  const int poses = static_cast<int>(map.keyframes.size());
  const int wall_base = poses;
  const int object_base = poses + static_cast<int>(map.walls.size());
  // Full precision, so that g2o evaluates the graph at exactly roomslam's estimate.
  for (const Keyframe& kf : map.keyframes) {
    Append(&out, "VERTEX_SE2 %d %.17g %.17g %.17g\n", kf.id, kf.pose.x(), kf.pose.y(), kf.pose.theta());
  }
  for (const Wall& wall : map.walls) {
    if (!wall.real) continue;
    // As estimated, not canonicalised: the observations' signs refer to this (rho, theta).
    // The two -1 are g2o's ids of the segment's end points: none.
    Append(&out, "VERTEX_LINE2D %d %.17g %.17g -1 -1\n", wall_base + wall.id, WrapAngle(wall.line.theta),
           wall.line.rho);
  }
  for (const Object& object : map.objects) {
    if (!map.Confirmed(object)) continue;
    Append(&out, "VERTEX_XY %d %.17g %.17g\n", object_base + object.id, object.position.x(), object.position.y());
  }
  if (poses > 0) Append(&out, "FIX %d\n", 0);
  const double wall_rho_information = 1.0 / std::pow(options.wall_sigma_rho_m, 2);
  const double wall_theta_information = 1.0 / std::pow(options.wall_sigma_theta_deg * kDegree, 2);
  for (const Keyframe& kf : map.keyframes) {
    if (kf.id > 0) {
      const Keyframe& previous = map.keyframes[kf.id - 1];
      const Pose2 motion = previous.odometry.inverse() * kf.odometry;
      const Eigen::Matrix3d i = G2oOdometryInformation(motion, OdometrySigma(motion, options.motion));
      Append(&out, "EDGE_SE2 %d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", previous.id, kf.id,
             motion.x(), motion.y(), motion.theta(), i(0, 0), i(0, 1), i(0, 2), i(1, 1), i(1, 2), i(2, 2));
    }
    for (const WallObservation& o : kf.walls) {
      if (!map.walls[o.wall].real) continue;
      // The other face's measurement, moved out by the thickness, is the residual roomslam minimised.
      WallObservation seen = o;
      seen.measured = map.walls[o.wall].AsLineMeasurement(o.measured, o.sign);
      const G2oLine z = G2oWallMeasurement(seen);
      Append(&out, "EDGE_SE2_LINE2D %d %d %.17g %.17g %.17g 0 %.17g\n", kf.id, wall_base + o.wall, z.theta, z.rho,
             wall_theta_information, wall_rho_information);
    }
    for (const ObjectObservation& o : kf.objects) {
      if (!map.Confirmed(map.objects[o.object])) continue;
      const Eigen::Matrix2d information = map.ObservationCovariance(kf, o).inverse();
      Append(&out, "EDGE_SE2_XY %d %d %.17g %.17g %.17g %.17g %.17g\n", kf.id, object_base + o.object,
             o.position.x(), o.position.y(), information(0, 0), information(0, 1), information(1, 1));
    }
  }
  return out;
}

void WriteG2o(const std::filesystem::path& path, const SlamMap& map, const GraphOptions& options) {
  WriteFileAtomically(path, GraphToG2o(map, options));
}

}  // namespace roomslam
