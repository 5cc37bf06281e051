#include "core/eval/room_scores.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/common/polygon.h"

namespace roomslam {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Polygon2 CounterClockwise(Polygon2 polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) twice += Cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  if (twice < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

bool IsConvex(const Polygon2& polygon) {
  if (polygon.size() < 3) return false;
  bool left = false, right = false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    const Eigen::Vector2d& c = polygon[(i + 2) % polygon.size()];
    const double turn = Cross(b - a, c - b);
    left |= turn > 1e-12, right |= turn < -1e-12;
  }
  return !(left && right);
}

struct Bounds {
  Eigen::Vector2d low, high;
  bool Meets(const Bounds& other) const {
    return (low.array() <= other.high.array()).all() && (other.low.array() <= high.array()).all();
  }
};

// Empty for no corners: it meets nothing.
Bounds BoundsOf(const Polygon2& polygon) {
  const double inf = std::numeric_limits<double>::infinity();
  Bounds b{Eigen::Vector2d(inf, inf), Eigen::Vector2d(-inf, -inf)};
  for (const auto& p : polygon) b.low = b.low.cwiseMin(p), b.high = b.high.cwiseMax(p);
  return b;
}

// The edges of a region's outline: those of its parts, less the cuts two parts share.
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> OutlineEdges(const RoomRegion& room) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges;
  for (std::size_t i = 0; i < room.parts.size(); ++i) {
    const Polygon2& part = room.parts[i];
    for (std::size_t k = 0; k < part.size(); ++k) {
      const Eigen::Vector2d a = part[k], b = part[(k + 1) % part.size()];
      const Eigen::Vector2d middle = 0.5 * (a + b);
      bool shared = false;
      for (std::size_t j = 0; j < room.parts.size() && !shared; ++j) {
        if (j == i) continue;
        const Polygon2& other = room.parts[j];
        for (std::size_t m = 0; m < other.size() && !shared; ++m) {
          shared = SegmentDistance(middle, other[m], other[(m + 1) % other.size()]) < 1e-6;
        }
      }
      if (!shared) edges.emplace_back(a, b);
    }
  }
  return edges;
}

}  // namespace

double RoomRegion::Area() const {
  double area = 0.0;
  for (const Polygon2& part : parts) area += PolygonArea(part);
  return area;
}

double ConvexIntersectionArea(const Polygon2& a_in, const Polygon2& b_in) {
  Polygon2 subject = CounterClockwise(a_in);
  const Polygon2 clip = CounterClockwise(b_in);
  for (std::size_t e = 0; e < clip.size() && !subject.empty(); ++e) {
    const Eigen::Vector2d p = clip[e], q = clip[(e + 1) % clip.size()];
    auto inside = [&](const Eigen::Vector2d& x) { return Cross(q - p, x - p) >= 0.0; };
    Polygon2 output;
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

double IntersectionArea(const Polygon2& a, const Polygon2& b) {
  if (a.size() < 3 || b.size() < 3 || !BoundsOf(a).Meets(BoundsOf(b))) return 0.0;
  // Clipping a simple polygon against a convex one leaves, at worst, zero-width bridges between
  // its pieces, which add no area.
  if (IsConvex(b)) return ConvexIntersectionArea(a, b);
  if (IsConvex(a)) return ConvexIntersectionArea(b, a);
  const Bounds bounds = BoundsOf(a);
  constexpr double kStep = 0.05;
  double area = 0.0;
  for (double y = bounds.low.y() + 0.5 * kStep; y < bounds.high.y(); y += kStep) {
    for (double x = bounds.low.x() + 0.5 * kStep; x < bounds.high.x(); x += kStep) {
      const Eigen::Vector2d p(x, y);
      if (PolygonContains(a, p) && PolygonContains(b, p)) area += kStep * kStep;
    }
  }
  return area;
}

double CoveredShare(const Polygon2& polygon, const std::vector<Polygon2>& all_cover, double step) {
  if (polygon.size() < 3) return 0.0;
  const Bounds bounds = BoundsOf(polygon);
  const Eigen::Vector2d low = bounds.low, high = bounds.high;
  // Only the cover polygons whose bounds meet the polygon's can hold its samples: at hundreds
  // of rooms, testing every sample against every room took most of a run's time.
  std::vector<const Polygon2*> cover;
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

bool PathEnters(const RoomRegion& room, const std::vector<Eigen::Vector2d>& path) {
  Bounds bounds = BoundsOf(room.parts.empty() ? Polygon2{} : room.parts.front());
  for (const Polygon2& part : room.parts) {
    const Bounds b = BoundsOf(part);
    bounds.low = bounds.low.cwiseMin(b.low), bounds.high = bounds.high.cwiseMax(b.high);
  }
  const auto edges = OutlineEdges(room);
  auto deep_inside = [&](const Eigen::Vector2d& p) {
    if ((p.array() < bounds.low.array()).any() || (p.array() > bounds.high.array()).any()) return false;
    if (std::none_of(room.parts.begin(), room.parts.end(), [&](const Polygon2& part) { return PolygonContains(part, p); })) {
      return false;
    }
    return std::all_of(edges.begin(), edges.end(),
                       [&](const auto& e) { return SegmentDistance(p, e.first, e.second) >= kEnteredDepth; });
  };
  constexpr double kStep = 0.05;
  double inside = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Eigen::Vector2d a = path[k], b = path[k + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kStep)));
    const double length = (b - a).norm() / steps;
    // Each sample stands for the stretch of path that follows it.
    for (int i = 0; i < steps; ++i) {
      if (deep_inside(a + (b - a) * (static_cast<double>(i) / steps))) inside += length;
      if (inside >= kEnteredLength) return true;
    }
  }
  return false;
}

RoomScores ScoreRooms(const std::vector<RoomRegion>& true_rooms, const std::vector<RoomRegion>& mapped_rooms,
                      const std::vector<Eigen::Vector2d>& path) {
  RoomScores scores;
  // overlap[t][m]: the area true room t shares with mapped room m.
  std::vector<std::vector<double>> overlap(true_rooms.size(), std::vector<double>(mapped_rooms.size(), 0.0));
  for (std::size_t t = 0; t < true_rooms.size(); ++t) {
    for (std::size_t m = 0; m < mapped_rooms.size(); ++m) {
      for (const Polygon2& a : true_rooms[t].parts) {
        for (const Polygon2& b : mapped_rooms[m].parts) overlap[t][m] += IntersectionArea(a, b);
      }
    }
  }
  std::vector<Polygon2> cover;
  for (const RoomRegion& room : mapped_rooms) cover.insert(cover.end(), room.parts.begin(), room.parts.end());
  double recall_sum = 0.0;
  int entered = 0;
  for (std::size_t t = 0; t < true_rooms.size(); ++t) {
    TrueRoomScore score;
    score.label = true_rooms[t].label;
    score.area_m2 = true_rooms[t].Area();
    score.entered = PathEnters(true_rooms[t], path);
    if (score.area_m2 > 0.0) {
      for (const Polygon2& part : true_rooms[t].parts) {
        score.coverage += PolygonArea(part) / score.area_m2 * CoveredShare(part, cover);
      }
      for (std::size_t m = 0; m < mapped_rooms.size(); ++m) {
        const double share = std::min(1.0, overlap[t][m] / score.area_m2);
        if (share > score.best_overlap) score.best_overlap = share, score.best_mapped = mapped_rooms[m].label;
      }
    }
    if (score.entered) recall_sum += score.best_overlap, ++entered;
    scores.true_rooms.push_back(score);
  }
  if (entered > 0) scores.recall = recall_sum / entered;
  double precision_sum = 0.0;
  for (std::size_t m = 0; m < mapped_rooms.size(); ++m) {
    const double area = mapped_rooms[m].Area();
    if (area < RoomScores::kMinMappedArea) continue;
    double best = 0.0;
    for (std::size_t t = 0; t < true_rooms.size(); ++t) best = std::max(best, overlap[t][m]);
    precision_sum += std::min(1.0, best / area);
    ++scores.scored_mapped_rooms;
  }
  if (scores.scored_mapped_rooms > 0 && !true_rooms.empty()) {
    scores.precision = precision_sum / scores.scored_mapped_rooms;
  }
  return scores;
}

}  // namespace roomslam
