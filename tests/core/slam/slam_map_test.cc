#include "core/slam/slam_map.h"

#include <gtest/gtest.h>

#include <cmath>

namespace roomslam {
namespace {

// A wall whose line is its west face x = 1.9, 0.2 m thick: a robot west of it sees the line, one
// east of it the east face 0.2 m nearer; before the thickness is estimated both see the line.
TEST(SeenFace, TheFarSideSeesTheOtherFaceItsThicknessNearer) {
  Wall wall;
  wall.line = {1.9, 0.0};
  const Pose2 west(0.0, 0.0, 0.0), east(4.0, 1.0, M_PI);
  EXPECT_NEAR(SeenFace(wall, west).rho, 1.9, 1e-12);
  EXPECT_NEAR(SeenFace(wall, east).rho, 2.1, 1e-12);
  wall.thickness_m = 0.2;
  wall.thickness_face = 1;  // first measured from the west: the line's normal points away from it
  EXPECT_DOUBLE_EQ(wall.FaceOffset(1), 0.0);
  EXPECT_DOUBLE_EQ(wall.FaceOffset(-1), 0.2);
  EXPECT_NEAR(SeenFace(wall, west).rho, 1.9, 1e-12);
  EXPECT_NEAR(SeenFace(wall, east).rho, 1.9, 1e-12);
  EXPECT_NEAR(SeenFace(wall, east).theta, WallInRobotFrame(wall.line, east).Canonical().theta, 1e-12);
}

}  // namespace
}  // namespace roomslam
