#include "core/eval/map_evaluation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace roomslam {
namespace {

std::vector<Eigen::Vector2d> Box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

TEST(MapEvaluation, IntersectionOfConvexPolygons) {
  EXPECT_NEAR(ConvexIntersectionArea(Box(0, 0, 2, 2), Box(1, 1, 3, 3)), 1.0, 1e-12);
  EXPECT_NEAR(ConvexIntersectionArea(Box(0, 0, 2, 2), Box(2, 0, 3, 2)), 0.0, 1e-12);
  EXPECT_NEAR(ConvexIntersectionArea(Box(0, 0, 4, 4), Box(1, 1, 2, 2)), 1.0, 1e-12);
  // Orientation does not matter.
  auto reversed = Box(1, 1, 3, 3);
  std::reverse(reversed.begin(), reversed.end());
  EXPECT_NEAR(ConvexIntersectionArea(Box(0, 0, 2, 2), reversed), 1.0, 1e-12);
  EXPECT_NEAR(PolygonArea(Box(0, 0, 2, 3)), 6.0, 1e-12);
}

TEST(MapEvaluation, CoverageOfARoomThatIsNoQuadrilateral) {
  // An L: a 4 x 4 square without its 2 x 2 top right quarter (area 12).
  const std::vector<Eigen::Vector2d> l_room{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  EXPECT_TRUE(PolygonContains(l_room, {1, 3}));
  EXPECT_FALSE(PolygonContains(l_room, {3, 3}));
  const std::vector<Eigen::Vector2d> bottom{{0, 0}, {4, 0}, {4, 2}, {0, 2}}, top_left{{0, 2}, {2, 2}, {2, 4}, {0, 4}};
  EXPECT_NEAR(CoveredShare(l_room, {bottom}), 8.0 / 12.0, 0.01);
  EXPECT_NEAR(CoveredShare(l_room, {bottom, top_left}), 1.0, 1e-9);
  EXPECT_NEAR(CoveredShare(l_room, {}), 0.0, 1e-9);

  // The evaluation covers only the rooms the path enters.
  World world;
  world.rooms = {{"l", l_room}, {"far", {{10, 0}, {12, 0}, {12, 2}, {10, 2}}}};
  world.path = {{1, 1}, {1, 3}};
  MapSnapshot map;
  RoomSnapshot part;
  part.polygon = {Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0), Eigen::Vector2d(4, 2), Eigen::Vector2d(0, 2)};
  map.rooms.push_back(part);
  MapEvaluation e = EvaluateMap(map, world, Eigen::Matrix3d::Identity());
  EXPECT_EQ(e.entered_rooms, 1);
  EXPECT_NEAR(e.worst_coverage, 8.0 / 12.0, 0.01);
  EXPECT_EQ(e.uncovered_rooms, 1);
  part.part = 1;
  part.polygon = {Eigen::Vector2d(0, 2), Eigen::Vector2d(2, 2), Eigen::Vector2d(2, 4), Eigen::Vector2d(0, 4)};
  map.rooms.push_back(part);
  e = EvaluateMap(map, world, Eigen::Matrix3d::Identity());
  EXPECT_EQ(e.uncovered_rooms, 0);
  EXPECT_NEAR(e.worst_overlap, 0.0, 1e-9);  // the two parts only share an edge
}

TEST(MapEvaluation, CountsOverlapsErrorsAndDuplicates) {
  World world;
  world.rooms = {{"a", Box(0, 0, 4, 4)}, {"b", Box(4, 0, 8, 4)}};
  world.objects = {{"chair", {1, 1}, {0.5, 0.5, 0.9}, 0}, {"sofa", {6, 2}, {1.8, 0.8, 0.8}, 0}};
  MapSnapshot map;
  for (const auto& [x0, x1] : {std::pair{0.0, 4.5}, std::pair{4.0, 8.0}}) {
    RoomSnapshot room;
    room.id = static_cast<int>(map.rooms.size());
    const auto box = Box(x0, 0, x1, 4);
    std::copy(box.begin(), box.end(), room.polygon.begin());
    map.rooms.push_back(room);
  }
  map.objects = {{0, "chair", {1.1, 1.0}, 0, 3}, {1, "chair", {1.3, 1.0}, 0, 2}, {2, "sofa", {6, 2.4}, 1, 4}};
  const MapEvaluation e = EvaluateMap(map, world, Eigen::Matrix3d::Identity());
  EXPECT_EQ(e.mapped_rooms, 2);
  EXPECT_NEAR(e.worst_overlap, 0.5 * 4 / 16.0, 1e-12);  // 0.5 m x 4 m of a 16 m2 room
  EXPECT_EQ(e.overlapping_pairs, 1);
  EXPECT_EQ(e.duplicate_objects, 1);
  EXPECT_EQ(e.true_objects_matched, 2);
  EXPECT_NEAR(e.median_object_error_m, 0.3, 1e-12);
  EXPECT_NEAR(e.max_object_error_m, 0.4, 1e-12);
}

TEST(MapEvaluation, CountsObjectsWithNoTrueOneOfTheirClassNearAndLeavesClutterOut) {
  World world;
  world.objects = {{"chair", {1, 1}, {0.5, 0.5, 0.9}, 0}, {"cupboard", {3, 1}, {1, 0.5, 1.8}, 0, true}};
  MapSnapshot map;
  map.objects = {{0, "chair", {1.5, 1.0}, 0, 3},    // 0.5 m off: matched
                 {1, "chair", {2.0, 1.0}, 0, 3},    // 1 m off: unmatched, though its class is the world's
                 {2, "person", {1.0, 1.0}, 0, 3},   // a class the world does not have
                 {3, "cupboard", {3.0, 1.0}, 0, 3}};  // clutter is nothing to map
  const MapEvaluation e = EvaluateMap(map, world, Eigen::Matrix3d::Identity());
  EXPECT_EQ(e.all_mapped_objects, 4);
  EXPECT_EQ(e.mapped_objects, 2);
  EXPECT_EQ(e.unmatched_objects, 3);
  EXPECT_EQ(e.true_objects, 1);
  EXPECT_EQ(e.true_objects_found, 1);
}

// Objects the camera saw: only those boxed in enough frames count, found or not.
TEST(MapEvaluation, CountsTheObjectsTheCameraSawWhenTheWorldSaysHowOften) {
  World world;
  world.objects = {{"chair", {1, 1}, {0.5, 0.5, 0.9}, 0},
                   {"sofa", {5, 1}, {1.8, 0.8, 0.8}, 0},
                   {"tvmonitor", {9, 1}, {1.0, 0.2, 0.6}, 0},
                   {"cupboard", {3, 1}, {1, 0.5, 1.8}, 0, true}};
  MapSnapshot map;
  map.objects = {{0, "chair", {1.2, 1.0}, 0, 3}, {1, "tvmonitor", {9.1, 1.0}, 0, 3}};
  EXPECT_FALSE(EvaluateMap(map, world, Eigen::Matrix3d::Identity()).true_objects_detected);

  world.objects[0].detected_frames = MapEvaluation::kDetectedFrames;      // seen, found
  world.objects[1].detected_frames = 40;                                 // seen, not found
  world.objects[2].detected_frames = MapEvaluation::kDetectedFrames - 1;  // a glimpse, found
  const MapEvaluation e = EvaluateMap(map, world, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(e.true_objects_detected);
  EXPECT_EQ(*e.true_objects_detected, 2);
  EXPECT_EQ(e.detected_objects_found, 1);
  EXPECT_EQ(e.true_objects_found, 2);
}

TEST(MapEvaluation, FitsTheMapFrameOntoTheWorld) {
  const Eigen::Rotation2Dd rotation(0.4);
  const Eigen::Vector2d shift(3, -1);
  std::vector<Eigen::Vector2d> estimate = {{0, 0}, {1, 0}, {1, 2}, {-1, 3}}, truth;
  for (const auto& p : estimate) truth.push_back(rotation * p + shift);
  const Eigen::Matrix3d fit = FitMapToWorld(estimate, truth);
  const Eigen::Matrix2d fitted_rotation = fit.topLeftCorner<2, 2>();
  const Eigen::Vector2d fitted_shift = fit.topRightCorner<2, 1>();
  EXPECT_TRUE(fitted_rotation.isApprox(rotation.toRotationMatrix(), 1e-12));
  EXPECT_TRUE(fitted_shift.isApprox(shift, 1e-12));
}

}  // namespace
}  // namespace roomslam
