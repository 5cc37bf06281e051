#pragma once

#include <optional>

#include "core/common/pose2.h"
#include "core/types/measurements.h"
#include "core/slam/slam_map.h"

namespace roomslam {

// Data association (paper, Section III-G), against the current room only.

struct WallGates {
  double rho_m = 0.2;
  double theta_rad = 0.436;  // 25 degrees
};

// The cost of matching a measured line with a predicted one (both robot frame, canonical):
// |rho difference| / rho gate + |theta difference| / theta gate, when both are under their
// gates; nullopt otherwise.
std::optional<double> WallGateCost(const WallLine& predicted, const WallLine& measured, const WallGates& gates);

// The room's wall (its index 0..3 in the room) that a measurement belongs to: a real wall when
// both |rho difference| and |theta difference| (eq. 6, robot frame, angles wrapped) are under the
// gates, the closest such; failing that, a virtual wall facing the same way within the angle gate
// (a virtual wall's rho is made up, so only its direction can be compared).
std::optional<int> AssociateWall(const SlamMap& map, const Room& room, const Pose2& robot,
                                 const WallMeasurement& measurement, const WallGates& gates);

// The object a measurement belongs to: squared Mahalanobis distance (eq. 4) with
// S = R^-1 Sigma_o R^-T + Q (eq. 5, Q the rigid-body covariance) under `chi2`, the smallest, of
// the measurement's class; failing one of its class, the nearest of another class whose centre
// is also within `cross_class_m` of the measured one (two objects cannot stand in one place;
// 0: the paper's same-class association).
std::optional<int> AssociateObject(const SlamMap& map, const Room& room, const Pose2& robot,
                                   const ObjectMeasurement& measurement, double chi2, double cross_class_m = 0.0);

// Eq. (4)-(5) for one pair, for tests and diagnostics.
double SquaredMahalanobis(const Object& object, const Pose2& robot, const ObjectMeasurement& measurement);

}  // namespace roomslam
