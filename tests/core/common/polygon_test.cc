#include "core/common/polygon.h"

#include <gtest/gtest.h>

#include <cmath>

namespace roomslam {
namespace {

// An L of 3 x 3 m with a 2 x 2 m square cut out of its top right: 5 m^2, not convex.
const std::vector<Eigen::Vector2d> kL = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};

TEST(Polygon, AreaOfEitherWinding) {
  EXPECT_DOUBLE_EQ(PolygonArea(kL), 5.0);
  EXPECT_DOUBLE_EQ(PolygonArea({kL.rbegin(), kL.rend()}), 5.0);
  EXPECT_DOUBLE_EQ(PolygonArea({{0, 0}, {1, 0}}), 0.0);
}

TEST(Polygon, ContainsTheInsideOfANonConvexShapeOnly) {
  EXPECT_TRUE(PolygonContains(kL, {0.5, 0.5}));
  EXPECT_TRUE(PolygonContains(kL, {2.5, 0.5}));
  EXPECT_TRUE(PolygonContains(kL, {0.5, 2.5}));
  EXPECT_FALSE(PolygonContains(kL, {2.0, 2.0}));  // the cut-out corner
  EXPECT_FALSE(PolygonContains(kL, {-0.1, 0.5}));
  EXPECT_FALSE(PolygonContains(kL, {0.5, 3.1}));
}

// Walls square to each other are one direction; a direction and the same turned by a quarter
// turn add up, opposite ones (45 degrees apart) cancel.
TEST(QuarterTurnMean, WallsSquareToEachOtherShareOneDirection) {
  const double a = 20.0 * M_PI / 180.0;
  QuarterTurnMean mean;
  EXPECT_FALSE(mean.Mean().has_value());
  mean.Add(a, 4.0);
  mean.Add(a + M_PI / 2, 3.0);
  mean.Add(a - M_PI, 1.0);  // the same line pointing the other way
  ASSERT_TRUE(mean.Mean().has_value());
  EXPECT_NEAR(*mean.Mean(), a, 1e-12);
  // A short wall 10 degrees off pulls the mean by less than its share of the length.
  mean.Add(a + 10.0 * M_PI / 180.0, 1.0);
  EXPECT_GT(*mean.Mean(), a);
  EXPECT_LT(*mean.Mean(), a + 2.0 * M_PI / 180.0);
  QuarterTurnMean cancelled;
  cancelled.Add(0.0, 1.0);
  cancelled.Add(M_PI / 4, 1.0);
  EXPECT_FALSE(cancelled.Mean().has_value());
  // The mean of directions near 45 degrees stays in (-45, 45].
  QuarterTurnMean diagonal;
  diagonal.Add(44.0 * M_PI / 180.0, 1.0);
  diagonal.Add(-44.0 * M_PI / 180.0 + M_PI / 2, 1.0);  // 46 degrees: the same as -44
  ASSERT_TRUE(diagonal.Mean().has_value());
  EXPECT_NEAR(std::fabs(*diagonal.Mean()), M_PI / 4, 1e-9);
}

}  // namespace
}  // namespace roomslam

namespace roomslam {
namespace {

TEST(SegmentDistance, ToTheNearestPointOfTheSegment) {
  const Eigen::Vector2d a(0, 0), b(4, 0);
  EXPECT_NEAR(SegmentDistance({2, 3}, a, b), 3.0, 1e-12);   // above its middle
  EXPECT_NEAR(SegmentDistance({7, 4}, a, b), 5.0, 1e-12);   // past b: to b
  EXPECT_NEAR(SegmentDistance({-1, 0}, a, b), 1.0, 1e-12);  // before a, on its line
  EXPECT_NEAR(SegmentDistance({3, 4}, a, a), 5.0, 1e-12);   // a point: to it
}

}  // namespace
}  // namespace roomslam
