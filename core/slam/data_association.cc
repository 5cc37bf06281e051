#include "core/slam/data_association.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "core/common/object_class.h"

namespace roomslam {

std::optional<double> WallGateCost(const WallLine& predicted, const WallLine& measured, const WallGates& gates) {
  const double d_rho = std::fabs(predicted.rho - measured.rho);            // eq. (6)
  const double d_theta = AngleDistance(predicted.theta, measured.theta);
  if (d_rho >= gates.rho_m || d_theta >= gates.theta_rad) return std::nullopt;
  return d_rho / gates.rho_m + d_theta / gates.theta_rad;
}

std::optional<int> AssociateWall(const SlamMap& map, const Room& room, const Pose2& robot,
                                 const WallMeasurement& measurement, const WallGates& gates) {
  std::optional<int> best_real, best_virtual;
  double best_real_cost = 1e18, best_virtual_cost = 1e18;
  for (int k = 0; k < 4; ++k) {
    const Wall& wall = map.walls[room.walls[k]];
    const WallLine predicted = WallInRobotFrame(wall.line, robot).Canonical();  // eq. (2)
    const double d_theta = AngleDistance(predicted.theta, measurement.line.theta);
    if (d_theta >= gates.theta_rad) continue;
    if (wall.real) {
      const auto cost = WallGateCost(predicted, measurement.line, gates);
      if (cost && *cost < best_real_cost) best_real_cost = *cost, best_real = k;
    } else if (d_theta < best_virtual_cost) {
      best_virtual_cost = d_theta;
      best_virtual = k;
    }
  }
  return best_real ? best_real : best_virtual;
}

double SquaredMahalanobis(const Object& object, const Pose2& robot,
                          const ObjectMeasurement& measurement) {
  const Eigen::Matrix2d r_inverse = robot.rotation().transpose();
  const Eigen::Vector2d predicted = r_inverse * (object.position - robot.translation());  // eq. (1)
  const Eigen::Matrix2d s = r_inverse * object.covariance * r_inverse.transpose() +
                            measurement.rigid_covariance;  // eq. (5)
  const Eigen::Vector2d innovation = predicted - measurement.position;
  return innovation.dot(s.ldlt().solve(innovation));  // eq. (4)
}

std::optional<int> AssociateObject(const SlamMap& map, const Room& room, const Pose2& robot,
                                   const ObjectMeasurement& measurement, double chi2, double cross_class_m) {
  const std::string key = ObjectClassKey(measurement.class_name);
  std::optional<int> best;
  double best_cost = 2.0 * chi2;  // another class costs chi2 more: its own class always wins
  for (const int id : room.objects) {
    const Object& object = map.objects[id];
    const bool same = object.class_key == key;
    if (!same && !((robot * measurement.position - object.position).norm() < cross_class_m)) continue;
    const double d2 = SquaredMahalanobis(object, robot, measurement);
    if (d2 >= chi2) continue;
    const double cost = d2 + (same ? 0.0 : chi2);
    if (cost < best_cost) best_cost = cost, best = id;
  }
  return best;
}

}  // namespace roomslam
