#pragma once

// Rooms scored the way the IPA room segmentation benchmark scores a segmentation (Bormann et al.,
// "Room Segmentation: Survey, Implementation, and Analysis", ICRA 2016): each true room against
// the one mapped room that covers most of it, each mapped room against the one true room that
// holds most of it.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace roomslam {

using Polygon2 = std::vector<Eigen::Vector2d>;

// One room as simple polygons that do not overlap: a true room cut in parts around a hole, or a
// mapped room of several quadrilaterals.
struct RoomRegion {
  std::string label;
  std::vector<Polygon2> parts;
  double Area() const;
};

struct TrueRoomScore {
  std::string label;
  double area_m2 = 0.0;
  bool entered = false;
  double coverage = 0.0;      // share of its area inside any mapped room (the union)
  double best_overlap = 0.0;  // share of its area inside the one mapped room that covers most
  std::string best_mapped;    // that room's label; empty when none covers any of it
};

struct RoomScores {
  // Mean over the true rooms the path enters of best_overlap; none when the path enters none.
  std::optional<double> recall;
  // Mean over the mapped rooms of at least kMinMappedArea of the largest overlap with one true
  // room over the mapped room's area; none when there is no such mapped room or no true room.
  std::optional<double> precision;
  int scored_mapped_rooms = 0;
  std::vector<TrueRoomScore> true_rooms;
  static constexpr double kMinMappedArea = 0.25;  // m^2: the benchmark drops segments of < 100 px
};

// A room counts as entered where the path runs at least kEnteredLength inside it, kEnteredDepth
// in from its outline, so that driving past a doorway does not count (the development set's
// definition, ../worlds/ipa/README.md). Outline edges shared by two parts do not count.
constexpr double kEnteredLength = 1.0, kEnteredDepth = 0.25;
bool PathEnters(const RoomRegion& room, const std::vector<Eigen::Vector2d>& path);

// The area two simple polygons share. Exact when one of them is convex (the other is clipped
// against it); otherwise sampled on a 0.05 m grid.
double IntersectionArea(const Polygon2& a, const Polygon2& b);

// The share of `polygon`'s area inside the union of `cover`'s polygons (any shapes), sampled on
// a grid of `step` metres.
double CoveredShare(const Polygon2& polygon, const std::vector<Polygon2>& cover, double step = 0.05);

// The area a simple polygon `a` shares with a convex polygon `b` (Sutherland-Hodgman clipping).
double ConvexIntersectionArea(const Polygon2& a, const Polygon2& b);

// `path`: where the robot drove, for which true rooms it entered.
RoomScores ScoreRooms(const std::vector<RoomRegion>& true_rooms, const std::vector<RoomRegion>& mapped_rooms,
                      const std::vector<Eigen::Vector2d>& path);

}  // namespace roomslam
