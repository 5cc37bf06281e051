#include <gtest/gtest.h>

#include "render/floorplan.h"
#include "tests/image_compare.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

TEST(FloorPlanBaseline, MatchesTheBaseline) {
  FloorPlanInput input;
  for (int i = 0; i < 2; ++i) {
    RoomSnapshot room;
    room.id = i;
    room.corridor = i == 1;
    const double x0 = i * 5.0, x1 = x0 + 5.0;
    room.polygon = {Eigen::Vector2d(x1, 0), Eigen::Vector2d(x1, 4), Eigen::Vector2d(x0, 4), Eigen::Vector2d(x0, 0)};
    for (int k = 0; k < 4; ++k) room.walls[k].real = k != 2;
    input.map.rooms.push_back(room);
  }
  input.map.objects = {{0, "chair", {1.0, 3.0}, 0, 4}, {1, "dining table", {7.0, 2.0}, 1, 9}};
  input.estimate = {{0.5, 1.0}, {4.0, 1.2}, {8.0, 2.5}};
  input.odometry = {{0.5, 1.0}, {4.0, 1.6}, {8.0, 3.3}};
  input.groundtruth = {{0.5, 1.0}, {4.0, 1.1}, {8.0, 2.4}};
  input.title = "baseline floor plan";
  input.map.method = "test";
  testing::TempDir dir;
  WriteFloorPlan(dir / "plan.png", dir / "plan.svg", input);
  testing::ExpectMatchesBaseline(dir / "plan.png", "floorplan.png");
}

}  // namespace
}  // namespace roomslam
