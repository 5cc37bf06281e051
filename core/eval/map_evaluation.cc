#include "core/eval/map_evaluation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "core/common/object_class.h"

namespace roomslam {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::vector<Eigen::Vector2d> CounterClockwise(std::vector<Eigen::Vector2d> polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) twice += Cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  if (twice < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

}  // namespace

double ConvexIntersectionArea(const std::vector<Eigen::Vector2d>& a_in, const std::vector<Eigen::Vector2d>& b_in) {
  std::vector<Eigen::Vector2d> subject = CounterClockwise(a_in);
  const std::vector<Eigen::Vector2d> clip = CounterClockwise(b_in);
  for (std::size_t e = 0; e < clip.size() && !subject.empty(); ++e) {
    const Eigen::Vector2d p = clip[e], q = clip[(e + 1) % clip.size()];
    auto inside = [&](const Eigen::Vector2d& x) { return Cross(q - p, x - p) >= 0.0; };
    std::vector<Eigen::Vector2d> output;
    for (std::size_t i = 0; i < subject.size(); ++i) {
      const Eigen::Vector2d current = subject[i], next = subject[(i + 1) % subject.size()];
      const bool in_current = inside(current), in_next = inside(next);
      if (in_current) output.push_back(current);
      if (in_current != in_next) {
        const Eigen::Vector2d d = next - current;
        const double t = Cross(q - p, p - current) / Cross(q - p, d);
        output.push_back(current + t * d);
      }
    }
    subject = std::move(output);
  }
  return subject.size() >= 3 ? PolygonArea(subject) : 0.0;
}

namespace {

struct Bounds {
  Eigen::Vector2d low, high;
  bool Meets(const Bounds& other) const {
    return (low.array() <= other.high.array()).all() && (other.low.array() <= high.array()).all();
  }
};

// Empty for no corners: it meets nothing.
Bounds BoundsOf(const std::vector<Eigen::Vector2d>& polygon) {
  const double inf = std::numeric_limits<double>::infinity();
  Bounds b{Eigen::Vector2d(inf, inf), Eigen::Vector2d(-inf, -inf)};
  for (const auto& p : polygon) b.low = b.low.cwiseMin(p), b.high = b.high.cwiseMax(p);
  return b;
}

}  // namespace

double CoveredShare(const std::vector<Eigen::Vector2d>& polygon,
                    const std::vector<std::vector<Eigen::Vector2d>>& all_cover, double step) {
  if (polygon.size() < 3) return 0.0;
  const Bounds bounds = BoundsOf(polygon);
  const Eigen::Vector2d low = bounds.low, high = bounds.high;
  // Only the cover polygons whose bounds meet the polygon's can hold its samples: at hundreds
  // of rooms, testing every sample against every room took most of a run's time.
  std::vector<const std::vector<Eigen::Vector2d>*> cover;
  for (const auto& c : all_cover) {
    if (BoundsOf(c).Meets(bounds)) cover.push_back(&c);
  }
  int samples = 0, covered = 0;
  for (double y = low.y() + 0.5 * step; y < high.y(); y += step) {
    for (double x = low.x() + 0.5 * step; x < high.x(); x += step) {
      const Eigen::Vector2d p(x, y);
      if (!PolygonContains(polygon, p)) continue;
      ++samples;
      covered += std::any_of(cover.begin(), cover.end(), [&](const auto* c) { return PolygonContains(*c, p); });
    }
  }
  return samples > 0 ? static_cast<double>(covered) / samples : 0.0;
}

Eigen::Matrix3d FitMapToWorld(const std::vector<Eigen::Vector2d>& estimate,
                              const std::vector<Eigen::Vector2d>& truth) {
  Eigen::Matrix2Xd src(2, estimate.size()), dst(2, truth.size());
  for (std::size_t k = 0; k < estimate.size(); ++k) src.col(k) = estimate[k], dst.col(k) = truth[k];
  return Eigen::umeyama(src, dst, false);
}

MapEvaluation EvaluateMap(const MapSnapshot& map, const World& world, const Eigen::Matrix3d& map_to_world) {
  MapEvaluation e;
  e.true_rooms = static_cast<int>(world.rooms.size());
  std::set<int> ids;  // a room of several parts counts once
  for (const RoomSnapshot& room : map.rooms) ids.insert(room.id);
  e.mapped_rooms = static_cast<int>(ids.size());
  auto to_world = [&](const Eigen::Vector2d& p) { return (map_to_world * p.homogeneous()).head<2>().eval(); };

  std::vector<std::vector<Eigen::Vector2d>> polygons;
  for (const RoomSnapshot& room : map.rooms) {
    std::vector<Eigen::Vector2d> polygon;
    for (const auto& corner : room.polygon) polygon.push_back(to_world(corner));
    polygons.push_back(polygon);
  }
  std::vector<Bounds> bounds;
  for (const auto& polygon : polygons) bounds.push_back(BoundsOf(polygon));
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    for (std::size_t j = i + 1; j < polygons.size(); ++j) {
      if (!bounds[i].Meets(bounds[j])) continue;  // no overlap
      const double smaller = std::min(PolygonArea(polygons[i]), PolygonArea(polygons[j]));
      if (smaller <= 1e-9) continue;
      const double overlap = ConvexIntersectionArea(polygons[i], polygons[j]) / smaller;
      e.worst_overlap = std::max(e.worst_overlap, overlap);
      e.overlapping_pairs += overlap > 0.10;
    }
  }

  // Coverage of the true rooms the path enters (sampled every 0.1 m along it).
  for (const WorldRoom& room : world.rooms) {
    bool entered = false;
    for (std::size_t k = 0; k + 1 < world.path.size() && !entered; ++k) {
      const Eigen::Vector2d a = world.path[k], b = world.path[k + 1];
      const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.1)));
      for (int i = 0; i <= steps && !entered; ++i) entered = PolygonContains(room.polygon, a + (b - a) * i / steps);
    }
    if (!entered) continue;
    ++e.entered_rooms;
    const double share = CoveredShare(room.polygon, polygons);
    e.worst_coverage = std::min(e.worst_coverage, share);
    e.uncovered_rooms += share < MapEvaluation::kCoveredShare;
  }

  // Objects: nearest true object of the same class; duplicates are further mapped objects of
  // one true instance within one mapped room.
  std::map<std::pair<int, std::size_t>, int> instances;  // (room, true index) -> count
  std::vector<bool> seen(world.objects.size(), false);
  e.all_mapped_objects = static_cast<int>(map.objects.size());
  for (const ObjectSnapshot& object : map.objects) {
    const Eigen::Vector2d p = to_world(object.position);
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_index = 0;
    for (std::size_t t = 0; t < world.objects.size(); ++t) {
      if (world.objects[t].clutter) continue;
      if (ObjectClassKey(world.objects[t].class_name) != ObjectClassKey(object.class_name)) continue;
      const double d = (world.objects[t].position - p).norm();
      if (d < best) best = d, best_index = t;
    }
    e.unmatched_objects += !(best <= 0.6);
    if (!std::isfinite(best)) continue;  // a class the world does not have
    ++e.mapped_objects;
    e.object_errors_m.push_back(best);
    seen[best_index] = true;
    if (++instances[{object.room, best_index}] > 1) ++e.duplicate_objects;
  }
  e.true_objects_seen = static_cast<int>(std::count(seen.begin(), seen.end(), true));
  e.true_objects = static_cast<int>(
      std::count_if(world.objects.begin(), world.objects.end(), [](const WorldObject& o) { return !o.clutter; }));
  if (!e.object_errors_m.empty()) {
    std::vector<double> sorted = e.object_errors_m;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t mid = sorted.size() / 2;
    e.median_object_error_m = sorted.size() % 2 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
    e.max_object_error_m = sorted.back();
  }
  return e;
}

}  // namespace roomslam
