#include "core/slam/slam_map.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/common/object_class.h"
#include "core/common/polygon.h"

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

std::array<Eigen::Vector2d, 4> SlamMap::Corners(const std::array<int, 4>& quadrilateral) const {
  std::array<Eigen::Vector2d, 4> corners;
  for (int k = 0; k < 4; ++k) {
    const WallLine& a = walls[quadrilateral[k]].line;
    const WallLine& b = walls[quadrilateral[(k + 1) % 4]].line;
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

namespace {

// The smallest inward distance of a point from a quadrilateral's lines (negative outside).
double QuadrilateralMargin(const std::vector<Wall>& walls, const std::array<int, 4>& q,
                           const std::array<Eigen::Vector2d, 4>& corners, const Eigen::Vector2d& point) {
  const Eigen::Vector2d centre = Centre(corners);
  double margin = 1e18;
  for (const int w : q) {
    const WallLine& line = walls[w].line;
    const double side = line.SignedDistance(centre) >= 0.0 ? 1.0 : -1.0;
    margin = std::min(margin, side * line.SignedDistance(point));
  }
  return margin;
}

// Which of a quadrilateral's lines faces `direction` (its outward normal nearest it).
int Facing(const std::vector<Wall>& walls, const std::array<int, 4>& q, const Eigen::Vector2d& centre,
           const Eigen::Vector2d& direction) {
  int best = 0;
  double best_dot = -1e18;
  for (int k = 0; k < 4; ++k) {
    const WallLine& line = walls[q[k]].line;
    const Eigen::Vector2d outward = line.SignedDistance(centre) >= 0.0 ? -line.normal() : line.normal();
    if (outward.dot(direction) > best_dot) best_dot = outward.dot(direction), best = k;
  }
  return best;
}

}  // namespace

std::vector<std::array<int, 4>> SlamMap::Parts(const Room& room) const {
  constexpr double kNear = 0.5;  // how near the meeting point and the sides the walls are seen
  std::vector<std::array<int, 4>> parts{room.walls};
  std::vector<int> free;
  for (const int w : room.free_walls) {
    if (walls[w].real && walls[w].seen) free.push_back(w);
  }
  std::vector<bool> used(free.size(), false);
  for (std::size_t i = 0; i < free.size(); ++i) {
    for (std::size_t j = 0; j < free.size() && !used[i]; ++j) {
      if (i == j || used[j]) continue;
      const Wall& a = walls[free[i]];
      const Wall& b = walls[free[j]];
      if (std::fabs(AngleDistance(a.line.theta, b.line.theta) - std::numbers::pi / 2) > off_axis_rad) continue;
      const auto meet = Intersect(a.line, b.line);
      if (!meet) continue;
      // Each wall's seen part runs from near the meeting point outwards: its far end.
      auto outward = [&](const Wall& w) -> std::optional<Eigen::Vector2d> {
        const bool from_near = (w.seen_from - *meet).norm() < (w.seen_to - *meet).norm();
        const Eigen::Vector2d near = from_near ? w.seen_from : w.seen_to, far = from_near ? w.seen_to : w.seen_from;
        if ((near - *meet).norm() > kNear || (far - *meet).norm() < min_part_m) return std::nullopt;
        return far;
      };
      const auto far_a = outward(a), far_b = outward(b);
      if (!far_a || !far_b) continue;
      const Eigen::Vector2d da = (*far_a - *meet).normalized(), db = (*far_b - *meet).normalized();
      for (std::size_t p = 0; p < parts.size(); ++p) {
        const auto corners = Corners(parts[p]);
        if (QuadrilateralMargin(walls, parts[p], corners, *meet) < kNear) continue;
        const Eigen::Vector2d centre = Centre(corners);
        const int plus_b = Facing(walls, parts[p], centre, db), minus_b = Facing(walls, parts[p], centre, -db);
        const int plus_a = Facing(walls, parts[p], centre, da);
        // Both walls reach the sides they run towards.
        if (std::fabs(walls[parts[p][plus_a]].line.SignedDistance(*far_a)) > kNear ||
            std::fabs(walls[parts[p][plus_b]].line.SignedDistance(*far_b)) > kNear) {
          continue;
        }
        std::array<int, 4> beside = parts[p], beyond = parts[p];
        beside[plus_b] = free[i];                       // the side of wall a away from the corner
        beyond[minus_b] = free[i], beyond[plus_a] = free[j];  // beyond wall a, short of wall b
        parts[p] = beside;
        parts.push_back(beyond);
        used[i] = used[j] = true;
        break;
      }
    }
  }
  return parts;
}

bool SlamMap::Contains(const Room& room, const Eigen::Vector2d& point) const {
  const auto corners = Corners(room);
  return PolygonContains({corners.begin(), corners.end()}, point);
}

double SlamMap::InwardDistance(const Room& room, int k, const Eigen::Vector2d& point) const {
  const WallLine& line = walls[room.walls[k]].line;
  const Eigen::Vector2d centre = Centre(Corners(room));
  const double side = line.SignedDistance(centre) >= 0.0 ? 1.0 : -1.0;
  return side * line.SignedDistance(point);
}

double SlamMap::InsideMargin(const Room& room, const Eigen::Vector2d& point) const {
  double margin = -1e18;
  for (const auto& part : Parts(room)) {
    margin = std::max(margin, QuadrilateralMargin(walls, part, Corners(part), point));
  }
  return margin;
}

bool SlamMap::InsideRealWalls(const Room& room, const Eigen::Vector2d& point, double margin) const {
  for (int k = 0; k < 4; ++k) {
    if (walls[room.walls[k]].real && InwardDistance(room, k, point) < -margin) return false;
  }
  return true;
}

bool SlamMap::SeenInsideRealWalls(const Room& room, const Eigen::Vector2d& eye, const Eigen::Vector2d& point,
                                  double margin, double beyond_seen) const {
  for (int k = 0; k < 4; ++k) {
    const Wall& wall = walls[room.walls[k]];
    if (!wall.real || InwardDistance(room, k, point) >= -margin) continue;
    const double de = wall.line.SignedDistance(eye), dp = wall.line.SignedDistance(point);
    if (wall.seen && wall.SeenLength() < kFaceM && de * dp < 0.0 &&
        wall.BeyondSeen(eye + (point - eye) * (de / (de - dp))) > beyond_seen) {
      continue;
    }
    return false;
  }
  return true;
}

bool SlamMap::BetweenNeighbours(const Room& room, int k, const Eigen::Vector2d& point, double margin) const {
  return InwardDistance(room, (k + 1) % 4, point) >= -margin && InwardDistance(room, (k + 3) % 4, point) >= -margin;
}

bool SlamMap::BehindFace(const Room& room, const Eigen::Vector2d& eye, const Eigen::Vector2d& point,
                         double margin) const {
  for (int k = 0; k < 4; ++k) {
    const Wall& wall = walls[room.walls[k]];
    const double outside = -InwardDistance(room, k, point);
    if (!wall.real || !wall.seen || outside <= margin || outside > kBehindFaceM) continue;
    if (!BetweenNeighbours(room, k, point, margin)) continue;
    const double de = wall.line.SignedDistance(eye), dp = wall.line.SignedDistance(point);
    if (de * dp < 0.0 && wall.BeyondSeen(eye + (point - eye) * (de / (de - dp))) > kPastFaceEndM) return true;
  }
  return false;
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

void Wall::ExtendSeen(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d t = line.direction(), foot = line.rho * line.normal();
  double low = std::min(t.dot(a), t.dot(b)), high = std::max(t.dot(a), t.dot(b));
  if (seen) {
    low = std::min({low, t.dot(seen_from), t.dot(seen_to)});
    high = std::max({high, t.dot(seen_from), t.dot(seen_to)});
  }
  seen = true;
  seen_from = foot + low * t;
  seen_to = foot + high * t;
}

double Wall::BeyondSeen(const Eigen::Vector2d& point) const {
  if (!seen) return 0.0;
  const Eigen::Vector2d t = line.direction();
  const double s = t.dot(point), a = t.dot(seen_from), b = t.dot(seen_to);
  return std::max({0.0, std::min(a, b) - s, s - std::max(a, b)});
}

double Wall::SeenOverlap(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  if (!seen) return 0.0;
  const Eigen::Vector2d t = line.direction();
  const double low = std::max(std::min(t.dot(a), t.dot(b)), std::min(t.dot(seen_from), t.dot(seen_to)));
  const double high = std::min(std::max(t.dot(a), t.dot(b)), std::max(t.dot(seen_from), t.dot(seen_to)));
  return std::max(0.0, high - low);
}

void Wall::NoteSightLine(const Eigen::Vector2d& camera, const Eigen::Vector2d& reading) {
  // Beyond the line by more than depth noise and a wall's thickness; the camera clearly off it.
  const double dc = line.SignedDistance(camera), dr = line.SignedDistance(reading);
  if (dc * dr >= 0.0 || std::fabs(dr) < 0.25 || std::fabs(dc) < 0.1) return;
  const Eigen::Vector2d crossing = camera + (reading - camera) * (dc / (dc - dr));
  ++open_bins[static_cast<int>(std::floor(line.direction().dot(crossing) / kOpenBinM))];
}

double Wall::OpenSpan(const Eigen::Vector2d& point) const {
  auto open = [this](int bin) {
    const auto it = open_bins.find(bin);
    return it != open_bins.end() && it->second >= 2;
  };
  const int at = static_cast<int>(std::floor(line.direction().dot(point) / kOpenBinM));
  int start = at;
  if (!open(start)) start = open(at - 1) ? at - 1 : open(at + 1) ? at + 1 : at;
  if (!open(start)) return 0.0;
  int low = start, high = start;
  while (open(low - 1) || open(low - 2)) low -= open(low - 1) ? 1 : 2;
  while (open(high + 1) || open(high + 2)) high += open(high + 1) ? 1 : 2;
  return (high - low + 1) * kOpenBinM;
}

void Wall::NoteCovered(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d t = line.direction();
  const double low = std::min(t.dot(a), t.dot(b)), high = std::max(t.dot(a), t.dot(b));
  // The bins whose centres the segment reaches.
  const int first = static_cast<int>(std::ceil(low / kOpenBinM - 0.5));
  const int last = static_cast<int>(std::floor(high / kOpenBinM - 0.5));
  for (int bin = first; bin <= last; ++bin) ++covered_bins[bin];
}

std::vector<std::array<Eigen::Vector2d, 2>> Wall::CoveredPieces(int min_count) const {
  std::vector<std::array<Eigen::Vector2d, 2>> pieces;
  const Eigen::Vector2d t = line.direction(), foot = line.rho * line.normal();
  auto point = [&](int bin_edge) { return Eigen::Vector2d(foot + bin_edge * kOpenBinM * t); };
  std::optional<int> start, end;  // the run being built: bins [start, end]
  for (const auto& [bin, count] : covered_bins) {
    if (count < min_count) continue;
    if (start && bin > *end + 2) {
      pieces.push_back({point(*start), point(*end + 1)});
      start.reset();
    }
    if (!start) start = bin;
    end = bin;
  }
  if (start) pieces.push_back({point(*start), point(*end + 1)});
  return pieces;
}

WallLine SeenFace(const Wall& wall, const Pose2& robot) {
  const WallLine line = WallInRobotFrame(wall.line, robot);
  const WallLine face = line.Canonical();
  return {face.rho - wall.FaceOffset(line.rho >= 0.0 ? 1 : -1), face.theta};
}

void Wall::Absorb(const Wall& other) {
  // The other wall's bins count along its own direction: reversed, bin b is bin -b-1 here.
  const bool reversed = line.direction().dot(other.line.direction()) < 0.0;
  for (const auto& [bin, count] : other.open_bins) open_bins[reversed ? -bin - 1 : bin] += count;
  for (const auto& [bin, count] : other.covered_bins) covered_bins[reversed ? -bin - 1 : bin] += count;
  if (other.seen) ExtendSeen(other.seen_from, other.seen_to);
}

std::optional<double> SlamMap::DominantDirection() const {
  QuarterTurnMean mean;
  for (const Wall& wall : walls) {
    if (wall.real && wall.seen) mean.Add(wall.line.theta, wall.SeenLength());
  }
  return mean.Mean();
}

void Object::VoteClass(const std::string& name, int times) {
  const std::string key = ObjectClassKey(name);
  auto it = std::find_if(class_votes.begin(), class_votes.end(),
                         [&](const auto& vote) { return ObjectClassKey(vote.first) == key; });
  if (it == class_votes.end()) it = class_votes.insert(class_votes.end(), {name, 0});
  it->second += times;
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

void Object::Absorb(const Object& other) {
  const Eigen::Matrix2d total = information + other.information;
  if (total.determinant() > 1e-12) {
    position = total.ldlt().solve(information * position + other.information * other.position);
    covariance = total.inverse();
  }
  information = total;
  const Eigen::Matrix2d prior_total = prior_information + other.prior_information;
  if (prior_total.determinant() > 1e-12) {
    prior = prior_total.ldlt().solve(prior_information * prior + other.prior_information * other.prior);
  }
  prior_information = prior_total;
  for (const auto& [name, count] : other.class_votes) VoteClass(name, count);
  // The two sets of measurements' mean and scatter, pooled (Chan et al.'s parallel update).
  const int count = measured_count + other.measured_count;
  if (count > 0) {
    const Eigen::Vector2d apart = other.measured_mean - measured_mean;
    measured_scatter += other.measured_scatter +
                        (static_cast<double>(measured_count) * other.measured_count / count) * apart * apart.transpose();
    measured_mean += apart * (static_cast<double>(other.measured_count) / count);
    measured_count = count;
  }
  for (int b = 0; b < kViewBins; ++b) view_bins[b] += other.view_bins[b];
  width_m = std::max(width_m, other.width_m);
  // Observers may repeat (two boxes in one graph pose); observations counts the graph poses.
  observers.insert(observers.end(), other.observers.begin(), other.observers.end());
  std::sort(observers.begin(), observers.end());
  std::vector<int> poses = observers;
  observations = static_cast<int>(std::unique(poses.begin(), poses.end()) - poses.begin());
}

namespace {

// An object merged or dropped leaves the map: its room's list, and its count of graph poses.
void Unlist(std::vector<Room>* rooms, Object* object) {
  if (object->room >= 0) std::erase((*rooms)[object->room].objects, object->id);
  object->room = -1;
  object->observations = 0;
  object->observers.clear();
}

}  // namespace

void SlamMap::MergeObject(int from, int into) {
  Object& source = objects[from];
  objects[into].Absorb(source);
  for (const int k : source.observers) {
    for (ObjectObservation& o : keyframes[k].objects) {
      if (o.object == from) o.object = into;
    }
  }
  Unlist(&rooms, &source);
}

void SlamMap::DropObject(int id) {
  Object& object = objects[id];
  for (const int k : object.observers) {
    std::erase_if(keyframes[k].objects, [&](const ObjectObservation& o) { return o.object == id; });
  }
  Unlist(&rooms, &object);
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

// A stretch of wall is drawn where points were seen from two graph poses (one, for a wall
// measured once): a single pose's stray points do not close a doorway.
constexpr int kMinCoveredPoses = 2;

MapSnapshot SlamMap::Snapshot(int current_room, const std::string& method, int min_observations) const {
  MapSnapshot snapshot;
  snapshot.method = method;
  snapshot.current_room = current_room;
  for (const Room& room : rooms) {
    if (room.merged_into >= 0) continue;
    const auto parts = Parts(room);
    for (std::size_t p = 0; p < parts.size(); ++p) {
      RoomSnapshot r;
      r.id = room.id;
      r.part = static_cast<int>(p);
      r.corridor = room.corridor;
      r.polygon = Corners(parts[p]);
      for (int k = 0; k < 4; ++k) {
        const Wall& wall = walls[parts[p][k]];
        const WallLine canonical = wall.line.Canonical();
        const bool side = std::find(room.walls.begin(), room.walls.end(), wall.id) != room.walls.end();
        r.walls[k] = {wall.id, canonical.rho, canonical.theta, wall.real && side, {}};
        if (r.walls[k].real) r.walls[k].seen = wall.CoveredPieces(std::min(kMinCoveredPoses, wall.observations));
      }
      snapshot.rooms.push_back(r);
    }
    for (const int w : room.free_walls) {
      const Wall& wall = walls[w];
      if (!wall.real) continue;
      const WallLine canonical = wall.line.Canonical();
      // The seen part's ends, moved onto the line as optimised.
      const Eigen::Vector2d from = wall.seen_from - wall.line.SignedDistance(wall.seen_from) * wall.line.normal();
      const Eigen::Vector2d to = wall.seen_to - wall.line.SignedDistance(wall.seen_to) * wall.line.normal();
      snapshot.free_walls.push_back({wall.id, room.id, canonical.rho, canonical.theta, from, to,
                                     wall.CoveredPieces(std::min(kMinCoveredPoses, wall.observations))});
    }
  }
  for (const Object& object : objects) {
    if (object.room < 0 || object.observations < min_observations) continue;
    snapshot.objects.push_back(
        {object.id, object.class_name, object.position, object.room, object.observations});
  }
  return snapshot;
}

}  // namespace roomslam
