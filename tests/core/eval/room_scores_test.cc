#include "core/eval/room_scores.h"

#include <gtest/gtest.h>

namespace roomslam {
namespace {

Polygon2 Box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// An L: a 4 x 4 square without its 2 x 2 top right quarter (area 12).
const Polygon2 kL{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};

TEST(RoomScores, IntersectionOfAConcaveAndAConvexPolygonIsExact) {
  EXPECT_NEAR(IntersectionArea(kL, Box(1, 1, 3, 3)), 3.0, 1e-12);
  EXPECT_NEAR(IntersectionArea(Box(1, 1, 3, 3), kL), 3.0, 1e-12);
  EXPECT_NEAR(IntersectionArea(kL, Box(2.5, 2.5, 3.5, 3.5)), 0.0, 1e-12);  // in the notch
  EXPECT_NEAR(IntersectionArea(kL, Box(10, 10, 11, 11)), 0.0, 1e-12);
  // Two concave polygons: sampled.
  Polygon2 mirrored;
  for (const auto& p : kL) mirrored.emplace_back(4.0 - p.x(), p.y());
  EXPECT_NEAR(IntersectionArea(kL, mirrored), 8.0, 0.05);  // the bottom half only
}

TEST(RoomScores, EnteringNeedsAMetreOfPathAQuarterMetreIn) {
  const RoomRegion room{"a", {Box(0, 0, 4, 4)}};
  EXPECT_TRUE(PathEnters(room, {{-1, 2}, {2, 2}}));
  // Along a wall 0.2 m in, over its whole length: never a quarter metre in.
  EXPECT_FALSE(PathEnters(room, {{0.2, -1}, {0.2, 5}}));
  // In by one doorway and out by the next, round a corner: 0.7 m of path deep inside.
  EXPECT_FALSE(PathEnters(room, {{-1, 0.6}, {0.6, 0.6}, {0.6, -1}}));
  EXPECT_TRUE(PathEnters(room, {{-1, 0.8}, {0.8, 0.8}, {0.8, -1}}));  // 1.1 m
  EXPECT_FALSE(PathEnters(room, {}));
  // The cut between two parts of one room is not its outline: a path along it enters.
  const RoomRegion halves{"b", {Box(0, 0, 2, 4), Box(2, 0, 4, 4)}};
  EXPECT_TRUE(PathEnters(halves, {{2, 0.5}, {2, 3.5}}));
}

TEST(RoomScores, RecallAndPrecisionAreTheBenchmarks) {
  // Two true rooms side by side; the path enters both.
  const std::vector<RoomRegion> truth{{"a", {Box(0, 0, 4, 4)}}, {"b", {Box(4, 0, 8, 4)}}};
  const std::vector<Eigen::Vector2d> path{{1, 2}, {7, 2}};
  // One mapped room over both: recall 1 for each, precision 1/2.
  RoomScores s = ScoreRooms(truth, {{"R0", {Box(0, 0, 8, 4)}}}, path);
  ASSERT_TRUE(s.recall && s.precision);
  EXPECT_NEAR(*s.recall, 1.0, 1e-12);
  EXPECT_NEAR(*s.precision, 0.5, 1e-12);
  EXPECT_EQ(s.true_rooms[1].best_mapped, "R0");
  // Room a cut in four: recall (1/4 + 1) / 2, precision 1.
  s = ScoreRooms(truth,
                 {{"R0", {Box(0, 0, 2, 2)}}, {"R1", {Box(2, 0, 4, 2)}}, {"R2", {Box(0, 2, 2, 4)}},
                  {"R3", {Box(2, 2, 4, 4)}}, {"R4", {Box(4, 0, 8, 4)}}},
                 path);
  EXPECT_NEAR(*s.recall, 0.625, 1e-12);
  EXPECT_NEAR(*s.precision, 1.0, 1e-12);
  EXPECT_NEAR(s.true_rooms[0].coverage, 1.0, 1e-9);
  // A mapped room of two parts counts as one; a sliver under 0.25 m^2 is not scored.
  s = ScoreRooms(truth, {{"R0", {Box(0, 0, 4, 2), Box(0, 2, 4, 4)}}, {"R1", {Box(9, 0, 9.2, 1)}}}, path);
  EXPECT_NEAR(*s.recall, 0.5, 1e-12);  // b is not mapped at all
  EXPECT_NEAR(*s.precision, 1.0, 1e-12);
  EXPECT_EQ(s.scored_mapped_rooms, 1);
  EXPECT_TRUE(s.true_rooms[1].best_mapped.empty());
  // Only entered rooms count toward recall.
  s = ScoreRooms(truth, {{"R0", {Box(0, 0, 4, 4)}}}, {{1, 2}, {3, 2}});
  EXPECT_NEAR(*s.recall, 1.0, 1e-12);
  EXPECT_FALSE(s.true_rooms[1].entered);
  // Nothing mapped: recall 0, no precision; no true room: neither.
  s = ScoreRooms(truth, {}, path);
  EXPECT_NEAR(*s.recall, 0.0, 1e-12);
  EXPECT_FALSE(s.precision);
  s = ScoreRooms({}, {{"R0", {Box(0, 0, 4, 4)}}}, path);
  EXPECT_FALSE(s.recall || s.precision);
}

}  // namespace
}  // namespace roomslam
