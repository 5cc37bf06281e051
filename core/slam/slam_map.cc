#include "core/slam/slam_map.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "core/common/object_class.h"

namespace roomslam {
namespace {

Eigen::Vector2d Centre(const std::array<Eigen::Vector2d, 4>& corners) {
  return 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
}

}  // namespace

int SlamMap::AddWall(const WallLine& line, bool real) {
  Wall wall;
  wall.id = static_cast<int>(walls.size());
  wall.line = line;
  wall.real = real;
  walls.push_back(wall);
  return wall.id;
}

int SlamMap::AddRoom(const std::array<int, 4>& room_walls) {
  Room room;
  room.id = static_cast<int>(rooms.size());
  room.walls = room_walls;
  rooms.push_back(room);
  return room.id;
}

std::array<Eigen::Vector2d, 4> SlamMap::Corners(const Room& room) const {
  std::array<Eigen::Vector2d, 4> corners;
  for (int k = 0; k < 4; ++k) {
    const WallLine& a = walls[room.walls[k]].line;
    const WallLine& b = walls[room.walls[(k + 1) % 4]].line;
    if (const auto p = Intersect(a, b)) {
      corners[k] = *p;
    } else {
      // Parallel neighbours: use the point of wall a nearest to wall b's foot (degenerate room).
      const Eigen::Vector2d foot = b.rho * b.normal();
      corners[k] = foot - a.SignedDistance(foot) * a.normal();
    }
  }
  return corners;
}

bool SlamMap::Contains(const Room& room, const Eigen::Vector2d& point) const {
  const auto corners = Corners(room);
  bool inside = false;
  for (int i = 0, j = 3; i < 4; j = i++) {
    const Eigen::Vector2d& a = corners[i];
    const Eigen::Vector2d& b = corners[j];
    if ((a.y() > point.y()) != (b.y() > point.y()) &&
        point.x() < (b.x() - a.x()) * (point.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

double SlamMap::InwardDistance(const Room& room, int k, const Eigen::Vector2d& point) const {
  const WallLine& line = walls[room.walls[k]].line;
  const Eigen::Vector2d centre = Centre(Corners(room));
  const double side = line.SignedDistance(centre) >= 0.0 ? 1.0 : -1.0;
  return side * line.SignedDistance(point);
}

double SlamMap::InsideMargin(const Room& room, const Eigen::Vector2d& point) const {
  double margin = 1e18;
  for (int k = 0; k < 4; ++k) margin = std::min(margin, InwardDistance(room, k, point));
  return margin;
}

bool SlamMap::InsideRealWalls(const Room& room, const Eigen::Vector2d& point, double margin) const {
  for (int k = 0; k < 4; ++k) {
    if (walls[room.walls[k]].real && InwardDistance(room, k, point) < -margin) return false;
  }
  return true;
}

double SlamMap::Area(const Room& room) const {
  const auto c = Corners(room);
  double twice = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = c[i];
    const Eigen::Vector2d& b = c[(i + 1) % 4];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::fabs(twice);
}

void Object::VoteClass(const std::string& name) {
  const std::string key = ObjectClassKey(name);
  auto it = std::find_if(class_votes.begin(), class_votes.end(),
                         [&](const auto& vote) { return ObjectClassKey(vote.first) == key; });
  if (it == class_votes.end()) it = class_votes.insert(class_votes.end(), {name, 0});
  ++it->second;
  // A tie keeps the class it has.
  int current = 0;
  for (const auto& [vote, count] : class_votes) {
    if (ObjectClassKey(vote) == class_key) current = count;
  }
  if (it->second > current) {
    class_name = it->first;
    class_key = key;
  }
}

void Object::AddMeasured(const Eigen::Vector2d& world) {
  // Welford's update of the mean and the scatter.
  ++measured_count;
  const Eigen::Vector2d before = world - measured_mean;
  measured_mean += before / measured_count;
  measured_scatter += before * (world - measured_mean).transpose();
}

Eigen::Matrix2d Object::Spread() const {
  if (measured_count < 3) return Eigen::Matrix2d::Zero();
  const Eigen::Matrix2d s = measured_scatter / (measured_count - 1);
  return 0.5 * (s + s.transpose());
}

int Object::SimilarViews(int bin) const {
  return view_bins[(bin + kViewBins - 1) % kViewBins] + view_bins[bin] + view_bins[(bin + 1) % kViewBins];
}

Eigen::Matrix2d SlamMap::ObservationCovariance(const Keyframe& kf, const ObjectObservation& o) const {
  const Object& object = objects[o.object];
  const Eigen::Matrix2d r = kf.pose.rotation();
  const int similar = std::max(1, object.SimilarViews(o.view_bin));
  return (1.0 + (similar - 1) * view_correlation) * (o.covariance + r.transpose() * object.Spread() * r);
}

MapSnapshot SlamMap::Snapshot(int current_room, const std::string& method, int min_observations) const {
  MapSnapshot snapshot;
  snapshot.method = method;
  snapshot.current_room = current_room;
  for (const Room& room : rooms) {
    if (room.merged_into >= 0) continue;
    RoomSnapshot r;
    r.id = room.id;
    r.corridor = room.corridor;
    r.polygon = Corners(room);
    for (int k = 0; k < 4; ++k) {
      const Wall& wall = walls[room.walls[k]];
      const WallLine canonical = wall.line.Canonical();
      r.walls[k] = {wall.id, canonical.rho, canonical.theta, wall.real};
    }
    snapshot.rooms.push_back(r);
  }
  for (const Object& object : objects) {
    if (object.room < 0 || object.observations < min_observations) continue;
    snapshot.objects.push_back(
        {object.id, object.class_name, object.position, object.room, object.observations});
  }
  return snapshot;
}

}  // namespace roomslam
