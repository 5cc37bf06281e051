#include "core/eval/map_evaluation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "core/common/object_class.h"

namespace roomslam {
Eigen::Matrix3d FitMapToWorld(const std::vector<Eigen::Vector2d>& estimate,
                              const std::vector<Eigen::Vector2d>& truth) {
  Eigen::Matrix2Xd src(2, estimate.size()), dst(2, truth.size());
  for (std::size_t k = 0; k < estimate.size(); ++k) src.col(k) = estimate[k], dst.col(k) = truth[k];
  return Eigen::umeyama(src, dst, false);
}

MapEvaluation EvaluateMap(const MapSnapshot& map, const World& world, const Eigen::Matrix3d& map_to_world) {
  MapEvaluation e;
  std::set<int> ids;  // a room of several parts counts once
  for (const RoomSnapshot& room : map.rooms) ids.insert(room.id);
  e.mapped_rooms = static_cast<int>(ids.size());
  auto to_world = [&](const Eigen::Vector2d& p) { return (map_to_world * p.homogeneous()).head<2>().eval(); };

  std::vector<Polygon2> polygons;
  std::map<int, RoomRegion> mapped_by_id;  // in id order
  for (const RoomSnapshot& room : map.rooms) {
    Polygon2 polygon;
    for (const auto& corner : room.polygon) polygon.push_back(to_world(corner));
    polygons.push_back(polygon);
    RoomRegion& region = mapped_by_id[room.id];
    region.label = "R" + std::to_string(room.id);
    region.parts.push_back(polygon);
  }
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    for (std::size_t j = i + 1; j < polygons.size(); ++j) {
      const double smaller = std::min(PolygonArea(polygons[i]), PolygonArea(polygons[j]));
      if (smaller <= 1e-9) continue;
      const double overlap = IntersectionArea(polygons[i], polygons[j]) / smaller;
      e.worst_overlap = std::max(e.worst_overlap, overlap);
      e.overlapping_pairs += overlap > 0.10;
    }
  }

  // The true rooms, their parts of one name together, in the world's order.
  std::vector<RoomRegion> true_rooms;
  for (const WorldRoom& room : world.rooms) {
    auto same = std::find_if(true_rooms.begin(), true_rooms.end(), [&](const RoomRegion& r) { return r.label == room.name; });
    if (same == true_rooms.end()) same = true_rooms.insert(true_rooms.end(), RoomRegion{room.name, {}});
    same->parts.push_back(room.polygon);
  }
  std::vector<RoomRegion> mapped_rooms;
  for (auto& [id, region] : mapped_by_id) mapped_rooms.push_back(std::move(region));
  const RoomScores scores = ScoreRooms(true_rooms, mapped_rooms, world.path);
  e.true_rooms = static_cast<int>(true_rooms.size());
  e.room_recall = scores.recall;
  e.room_precision = scores.precision;
  e.room_scores = scores.true_rooms;
  for (const TrueRoomScore& room : scores.true_rooms) {
    if (!room.entered) continue;
    ++e.entered_rooms;
    e.worst_coverage = std::min(e.worst_coverage, room.coverage);
    e.uncovered_rooms += room.coverage < MapEvaluation::kCoveredShare;
  }

  // Objects: nearest true object of the same class; duplicates are further mapped objects of
  // one true instance within one mapped room.
  std::map<std::pair<int, std::size_t>, int> instances;  // (room, true index) -> count
  std::vector<bool> seen(world.objects.size(), false), found(world.objects.size(), false);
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
    if (best <= 0.6) found[best_index] = true;
    if (!std::isfinite(best)) continue;  // a class the world does not have
    ++e.mapped_objects;
    e.object_errors_m.push_back(best);
    seen[best_index] = true;
    if (++instances[{object.room, best_index}] > 1) ++e.duplicate_objects;
  }
  e.true_objects_matched = static_cast<int>(std::count(seen.begin(), seen.end(), true));
  e.true_objects_found = static_cast<int>(std::count(found.begin(), found.end(), true));
  e.true_objects = static_cast<int>(
      std::count_if(world.objects.begin(), world.objects.end(), [](const WorldObject& o) { return !o.clutter; }));
  const bool counted = std::all_of(world.objects.begin(), world.objects.end(),
                                   [](const WorldObject& o) { return o.clutter || o.detected_frames; });
  if (counted) {
    e.true_objects_detected = 0;
    for (std::size_t t = 0; t < world.objects.size(); ++t) {
      const WorldObject& o = world.objects[t];
      if (o.clutter || *o.detected_frames < MapEvaluation::kDetectedFrames) continue;
      ++*e.true_objects_detected;
      e.detected_objects_found += found[t];
    }
  }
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
