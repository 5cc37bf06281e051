#include "core/slam/data_association.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <string>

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
    const WallLine predicted = SeenFace(wall, robot);  // eq. (2)
    const double d_theta = AngleDistance(predicted.theta, measurement.line.theta);
    const WallGates wall_gates = gates.For(room.walls[k]);
    if (d_theta >= wall_gates.theta_rad) continue;
    if (wall.real) {
      const auto cost = WallGateCost(predicted, measurement.line, wall_gates);
      if (cost && *cost < best_real_cost) best_real_cost = *cost, best_real = k;
    } else if (d_theta < best_virtual_cost) {
      best_virtual_cost = d_theta;
      best_virtual = k;
    }
  }
  return best_real ? best_real : best_virtual;
}

std::optional<int> NearerFreeWall(const SlamMap& map, const Room& room, const Pose2& robot,
                                  const WallMeasurement& measurement, int side, const WallGates& gates) {
  const auto side_cost =
      WallGateCost(SeenFace(map.walls[side], robot), measurement.line, gates.For(side));
  const Eigen::Vector2d from = robot * measurement.from, to = robot * measurement.to;
  std::optional<int> best;
  double best_cost = side_cost ? *side_cost : 1e18;
  for (const int id : room.free_walls) {
    const Wall& wall = map.walls[id];
    if (!wall.real || !wall.seen || wall.SeenOverlap(from, to) < 0.5 * (to - from).norm()) continue;
    const auto cost = WallGateCost(SeenFace(wall, robot), measurement.line, gates.For(id));
    if (cost && *cost < best_cost) best_cost = *cost, best = id;
  }
  return best;
}

namespace {

// How far inside a seen part the crossing of two walls meeting at a corner may lie: the ends of
// seen parts are measured to about this.
constexpr double kCornerM = 0.3;

}  // namespace

bool MeetAtCorner(const Wall& wall, const WallLine& line, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                  double min_angle_rad) {
  if (!wall.seen || std::fabs(std::sin(line.theta - wall.line.theta)) <= std::sin(min_angle_rad)) return false;
  const auto crossing = Intersect(wall.line, line);
  if (!crossing) return false;
  const Eigen::Vector2d along = wall.line.direction();
  const double x = along.dot(*crossing);
  // (minmax of an initializer list: of two temporaries it would return dangling references)
  const auto [m_lo, m_hi] = std::minmax({along.dot(from), along.dot(to)});
  const auto [s_lo, s_hi] = std::minmax({along.dot(wall.seen_from), along.dot(wall.seen_to)});
  return (m_hi - kCornerM <= x && x <= s_lo + kCornerM) || (s_hi - kCornerM <= x && x <= m_lo + kCornerM);
}

std::optional<int> SharedWall(const SlamMap& map, int room_id, const Pose2& robot, const WallMeasurement& measurement,
                              const WallGates& gates, double corner_rad) {
  const Room& room = map.rooms[room_id];
  const Eigen::Vector2d from = robot * measurement.from, to = robot * measurement.to;
  const WallLine line = WallInWorldFrame(measurement.line, robot);
  std::optional<int> best;
  double best_cost = 1e18;
  for (const Room& other : map.rooms) {
    if (other.id == room_id || other.merged_into >= 0) continue;
    for (const int w : other.walls) {
      const Wall& wall = map.walls[w];
      if (!wall.real || std::find(room.walls.begin(), room.walls.end(), w) != room.walls.end()) continue;
      if (wall.seen && wall.SeenOverlap(from, to) <= 0.0 &&
          std::min(wall.BeyondSeen(from), wall.BeyondSeen(to)) > SlamMap::kFaceM) {
        continue;
      }
      if (MeetAtCorner(wall, line, from, to, corner_rad)) continue;
      const auto cost = WallGateCost(SeenFace(wall, robot), measurement.line, gates.For(w));
      if (cost && *cost < best_cost) best_cost = *cost, best = w;
    }
  }
  return best;
}

double SquaredMahalanobis(const Object& object, const Pose2& robot,
                          const ObjectMeasurement& measurement) {
  const Eigen::Matrix2d r_inverse = robot.rotation().transpose();
  const Eigen::Vector2d predicted = r_inverse * (object.position - robot.translation());  // eq. (1)
  // An object placed only from boxes that weigh little (cut at the image's top or bottom) has a
  // wide covariance, which would let it take in every object of its class across the room: its
  // uncertainty counts at most as much as the measurement's rigid-body one. Not in the paper.
  Eigen::Matrix2d landmark = r_inverse * object.covariance * r_inverse.transpose();
  const double widest = measurement.rigid_covariance.trace();
  if (landmark.trace() > widest) landmark *= widest / landmark.trace();
  const Eigen::Matrix2d s = landmark + measurement.rigid_covariance;  // eq. (5)
  const Eigen::Vector2d innovation = predicted - measurement.position;
  return innovation.dot(s.ldlt().solve(innovation));  // eq. (4)
}

namespace {

// AssociateObject's cost of one pair: the squared Mahalanobis distance under `chi2`, plus `chi2`
// for another class (so that its own class always wins), which must also lie within
// `cross_class_m`; nullopt outside the gates (and beyond `max_m`, if above 0).
std::optional<double> ObjectCost(const Object& object, const std::string& key, const Pose2& robot,
                                 const ObjectMeasurement& measurement, double chi2, double cross_class_m,
                                 double max_m) {
  const bool same = object.class_key == key;
  const double apart = (robot * measurement.position - object.position).norm();
  if (!same && !(apart < cross_class_m)) return std::nullopt;
  if (max_m > 0.0 && apart > std::max(max_m, measurement.width_m)) return std::nullopt;
  const double d2 = SquaredMahalanobis(object, robot, measurement);
  if (d2 >= chi2) return std::nullopt;
  return d2 + (same ? 0.0 : chi2);
}

}  // namespace

std::optional<int> AssociateObject(const SlamMap& map, const Room& room, const Pose2& robot,
                                   const ObjectMeasurement& measurement, double chi2, double cross_class_m,
                                   double max_m) {
  const std::string key = ObjectClassKey(measurement.class_name);
  std::optional<int> best;
  double best_cost = 2.0 * chi2;
  for (const int id : room.objects) {
    const auto cost = ObjectCost(map.objects[id], key, robot, measurement, chi2, cross_class_m, max_m);
    if (cost && *cost < best_cost) best_cost = *cost, best = id;
  }
  return best;
}

std::vector<ObjectAssignment> AssignObjects(const SlamMap& map, const Room& room, const Pose2& robot,
                                            const std::vector<const ObjectMeasurement*>& measurements, double chi2,
                                            double cross_class_m, double max_m) {
  struct Pair {
    double cost;
    int measurement, object;
  };
  std::vector<Pair> pairs;
  for (int k = 0; k < static_cast<int>(measurements.size()); ++k) {
    const std::string key = ObjectClassKey(measurements[k]->class_name);
    for (const int id : room.objects) {
      if (const auto cost = ObjectCost(map.objects[id], key, robot, *measurements[k], chi2, cross_class_m, max_m)) {
        pairs.push_back({*cost, k, id});
      }
    }
  }
  // Ties go to the earlier measurement and the earlier object, as AssociateObject's do.
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.cost < b.cost; });
  std::vector<ObjectAssignment> assigned(measurements.size());
  std::map<int, int> taken_by;  // object: the measurement that took it
  for (const Pair& pair : pairs) {
    if (assigned[pair.measurement].object || taken_by.contains(pair.object)) continue;
    assigned[pair.measurement].object = pair.object;
    taken_by[pair.object] = pair.measurement;
  }
  // The measurements left, whose gated objects all went to cheaper pairs: a second box on the
  // object that the taking box measured (the two placed within half the larger box's width, or
  // cross_class_m), or a new object.
  for (const Pair& pair : pairs) {
    if (assigned[pair.measurement].object || cross_class_m <= 0.0) continue;
    const ObjectMeasurement& left = *measurements[pair.measurement];
    const ObjectMeasurement& taker = *measurements[taken_by.at(pair.object)];
    const double apart = (left.position - taker.position).norm();
    if (apart < std::max(cross_class_m, 0.5 * std::max(left.width_m, taker.width_m))) {
      assigned[pair.measurement].duplicate = true;
    }
  }
  return assigned;
}

bool ConfusedFor(const SlamMap& map, const Object& minor, const Object& major, double share, int min_observations) {
  if (share <= 0.0 || minor.observations < min_observations || minor.observations > share * major.observations) {
    return false;
  }
  if ((minor.position - major.position).norm() >= 0.5 * major.width_m) return false;
  // Where it was measured, the detector saw nothing of the bigger one's class: its box was the
  // bigger one's (a chair at a table is measured where the table's box, behind it, is not).
  for (const int k : minor.observers) {
    const std::vector<std::string>& detected = map.keyframes[k].detected;
    if (std::find(detected.begin(), detected.end(), major.class_key) != detected.end()) return false;
  }
  return PosesMeasuringBoth(minor, major) == 0;
}

int PosesMeasuringBoth(const Object& a, const Object& b) {
  // Observers are kept in increasing order (AssociateObjects, Object::Absorb), a pose repeated
  // where it measured the object twice.
  std::vector<int> both;
  std::set_intersection(a.observers.begin(), a.observers.end(), b.observers.begin(), b.observers.end(),
                        std::back_inserter(both));
  return static_cast<int>(std::unique(both.begin(), both.end()) - both.begin());
}

}  // namespace roomslam
