#include "core/frontend/front_end.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/frontend/internal/organized_cloud.h"
#include "core/sim/raycaster.h"
#include "core/sim/simulator.h"

namespace roomslam {
namespace {

// A 6 m x 4 m room; the robot near its west wall looks east at the far wall and both sides.
World Room() {
  return ParseWorld(R"({"format": "roomslam-world/1", "name": "room",
      "walls": [{"from": [0, 0], "to": [6, 0]}, {"from": [6, 0], "to": [6, 4]},
                {"from": [6, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]}],
      "objects": [{"class": "chair", "position": [3.5, 1.2], "size": [0.5, 0.5, 0.9]}],
      "path": [[1.5, 2.0], [2.0, 2.0]]})",
                    "room.json");
}

SensorSetup Sensor() {
  SensorSetup sensor;
  sensor.camera = {262.5, 262.5, 159.5, 119.5, 320, 240, 5000.0};
  sensor.camera_in_base = LevelForwardCamera(0.1, 1.0);
  return sensor;
}

struct Rendered {
  DepthImage depth;
  ColorImage color;
  RaycastImage truth;
};

Rendered Render(const World& world, const SensorSetup& sensor, const Pose2& pose) {
  Rendered r;
  Raycaster(world, sensor).Render(pose, &r.truth);
  r.depth.width = r.color.width = r.truth.width;
  r.depth.height = r.color.height = r.truth.height;
  for (const float z : r.truth.depth) r.depth.pixels.push_back(QuantizeDepth(z, 5000.0));
  r.color.rgb = r.truth.rgb;
  return r;
}

// The walls of the room in the robot frame at `pose`, canonical.
std::vector<WallLine> TrueWalls(const World& world, const Pose2& pose) {
  std::vector<WallLine> lines;
  for (const auto& w : world.walls) {
    const Eigen::Vector2d d = (w.to - w.from).normalized(), n(-d.y(), d.x());
    lines.push_back(WallInRobotFrame(WallLine{n.dot(w.from), std::atan2(n.y(), n.x())}, pose).Canonical());
  }
  return lines;
}

TEST(WallDetector, FindsTheVisibleWallsWithTheirParameters) {
  const World world = Room();
  const SensorSetup sensor = Sensor();
  const Pose2 pose(1.5, 2.0, 0.0);
  const Rendered r = Render(world, sensor, pose);
  FrontEnd front_end(FrontEndOptions{}, sensor);
  const FrontEndOutput out = front_end.Process(r.depth, r.color, {});
  // Looking east from (1.5, 2) within 4.5 m the camera sees the east wall and both long walls.
  ASSERT_EQ(out.walls.size(), 3u);
  const auto truth = TrueWalls(world, pose);
  for (const WallMeasurement& m : out.walls) {
    double best_rho = 1e9;
    for (const WallLine& t : truth) {
      if (AngleDistance(t.theta, m.line.theta) < 0.02) best_rho = std::min(best_rho, std::fabs(t.rho - m.line.rho));
    }
    EXPECT_LT(best_rho, 0.02) << "wall rho " << m.line.rho << " theta " << m.line.theta;
    EXPECT_GE(m.lines, 2);  // seen in more than one row
    EXPECT_FALSE(m.beyond_wall);
  }
}

TEST(WallDetector, AWallWithADoorwayIsMeasuredAsTwoPiecesWithTheGapBetween) {
  // The room's east wall has a doorway from y = 1.5 to 2.5.
  const World world = ParseWorld(R"({"format": "roomslam-world/1", "name": "door",
      "walls": [{"from": [0, 0], "to": [6, 0]}, {"from": [6, 0], "to": [6, 1.5]}, {"from": [6, 2.5], "to": [6, 4]},
                {"from": [6, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]}],
      "path": [[2.5, 2.0], [3.0, 2.0]]})",
                                 "door.json");
  const SensorSetup sensor = Sensor();
  const Pose2 pose(2.5, 2.0, 0.0);
  const Rendered r = Render(world, sensor, pose);
  const FrontEndOutput out = FrontEnd(FrontEndOptions{}, sensor).Process(r.depth, r.color, {});
  const WallMeasurement* east = nullptr;
  for (const WallMeasurement& m : out.walls) {
    if (AngleDistance(m.line.theta, 0.0) < 0.05 && std::fabs(m.line.rho - 3.5) < 0.05) east = &m;
  }
  ASSERT_NE(east, nullptr);
  ASSERT_EQ(east->pieces.size(), 2u);
  // Robot frame: y is the world's y - 2, so the doorway runs from -0.5 to 0.5.
  const double gap_low = std::min(east->pieces[0].to.y(), east->pieces[1].from.y());
  const double gap_high = std::max(east->pieces[0].to.y(), east->pieces[1].from.y());
  EXPECT_NEAR(gap_low, -0.5, 0.1);
  EXPECT_NEAR(gap_high, 0.5, 0.1);
  // The extent spans both pieces.
  EXPECT_NEAR((east->to - east->from).norm(), std::fabs(east->pieces[1].to.y() - east->pieces[0].from.y()), 1e-9);
}

TEST(WallDetector, TheStubsEitherSideOfADoorShorterThanALineAreTogetherAWall) {
  // A 2 m end wall, a 0.9 m door in it: 0.55 m either side, each shorter than min_line_length_m.
  const World world = ParseWorld(R"({"format": "roomslam-world/1", "name": "stubs",
      "walls": [{"from": [0, 0], "to": [6, 0]}, {"from": [6, 0], "to": [6, 0.55]}, {"from": [6, 1.45], "to": [6, 2]},
                {"from": [6, 2], "to": [0, 2]}, {"from": [0, 2], "to": [0, 0]}],
      "path": [[4.0, 1.0], [4.5, 1.0]]})",
                                 "stubs.json");
  const SensorSetup sensor = Sensor();
  const Pose2 pose(4.0, 1.0, 0.0);
  const Rendered r = Render(world, sensor, pose);
  auto end_wall = [&](const FrontEndOptions& options) -> std::optional<WallMeasurement> {
    for (const WallMeasurement& m : FrontEnd(options, sensor).Process(r.depth, r.color, {}).walls) {
      if (AngleDistance(m.line.theta, 0.0) < 0.05 && std::fabs(m.line.rho - 2.0) < 0.05) return m;
    }
    return std::nullopt;
  };
  const auto wall = end_wall(FrontEndOptions{});
  ASSERT_TRUE(wall);
  ASSERT_EQ(wall->pieces.size(), 2u);
  EXPECT_NEAR(wall->pieces[0].to.y(), -0.45, 0.1);  // robot frame: the door from y = -0.45 to 0.45
  EXPECT_NEAR(wall->pieces[1].from.y(), 0.45, 0.1);
  FrontEndOptions each_on_its_own;
  each_on_its_own.walls.doorway_gap_m = 0.0;
  EXPECT_FALSE(end_wall(each_on_its_own));
}

// How many measured lines face straight ahead of a robot looking along +x, `rho` metres off.
std::ptrdiff_t WallsAhead(const std::vector<WallMeasurement>& walls, double rho) {
  return std::count_if(walls.begin(), walls.end(), [&](const WallMeasurement& m) {
    return AngleDistance(m.line.theta, 0.0) < 0.05 && std::fabs(m.line.rho - rho) < 0.1;
  });
}

TEST(WallDetector, AFaceTheCameraSeesOverIsNoWall) {
  // A 1.4 m high face (a cupboard's back, a counter) 3 m ahead of the robot, the room's east wall
  // 1.5 m behind it. The lowest two sampled rows meet the face; the rows above see the wall past it.
  const World world = ParseWorld(R"({"format": "roomslam-world/1", "name": "low",
      "walls": [{"from": [0, 0], "to": [6, 0]}, {"from": [6, 0], "to": [6, 4]},
                {"from": [6, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]},
                {"from": [4.5, 0.8], "to": [4.5, 3.2], "height": 1.4}],
      "path": [[1.5, 2.0], [2.0, 2.0]]})",
                                 "low.json");
  const SensorSetup sensor = Sensor();
  const Pose2 pose(1.5, 2.0, 0.0);
  const Rendered r = Render(world, sensor, pose);
  const FrontEndOutput out = FrontEnd(FrontEndOptions{}, sensor).Process(r.depth, r.color, {});
  EXPECT_EQ(WallsAhead(out.walls, 3.0), 0) << "the low face";
  EXPECT_EQ(WallsAhead(out.walls, 4.5), 1) << "the east wall behind it";
  // Without the test, the face is a wall too.
  FrontEndOptions paper;
  paper.walls.seen_over_share = 1.0;
  const FrontEndOutput all = FrontEnd(paper, sensor).Process(r.depth, r.color, {});
  EXPECT_EQ(WallsAhead(all.walls, 3.0), 1);
  // A full-height wall in the same place hides the east wall and is measured.
  World tall = world;
  tall.walls.back().height = 2.5;
  const Rendered t = Render(tall, sensor, pose);
  const FrontEndOutput full = FrontEnd(FrontEndOptions{}, sensor).Process(t.depth, t.color, {});
  EXPECT_EQ(WallsAhead(full.walls, 3.0), 1);
}

TEST(WallDetector, AFaceAtTheEdgeOfReachWithNothingWithinReachBehindItIsNoWall) {
  // A 1.7 m high face 4.3 m ahead of the robot in a hall 12 m long: the rows above the face read
  // nothing within the cloud's 5 m, where a wall in its place would have been read by all of them.
  const World world = ParseWorld(R"({"format": "roomslam-world/1", "name": "far",
      "walls": [{"from": [0, 0], "to": [12, 0]}, {"from": [12, 0], "to": [12, 4]},
                {"from": [12, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]},
                {"from": [6, 0.8], "to": [6, 3.2], "height": 1.7}],
      "path": [[1.7, 2.0], [2.0, 2.0]]})",
                                 "far.json");
  const SensorSetup sensor = Sensor();
  const Pose2 pose(1.7, 2.0, 0.0);
  const Rendered r = Render(world, sensor, pose);
  const auto ahead = [](const std::vector<WallMeasurement>& walls) { return WallsAhead(walls, 4.3); };
  EXPECT_EQ(ahead(FrontEnd(FrontEndOptions{}, sensor).Process(r.depth, r.color, {}).walls), 0);
  // Rays that read nothing counted for nothing: the face is a wall.
  FrontEndOptions readings_only;
  readings_only.walls.seen_over_empty_incidence_deg = 0.0;
  EXPECT_EQ(ahead(FrontEnd(readings_only, sensor).Process(r.depth, r.color, {}).walls), 1);
  // A full-height wall in its place is read by the rows above and measured.
  World tall = world;
  tall.walls.back().height = 2.5;
  const Rendered t = Render(tall, sensor, pose);
  EXPECT_EQ(ahead(FrontEnd(FrontEndOptions{}, sensor).Process(t.depth, t.color, {}).walls), 1);
  // So is that wall where any one of the sampled rows reads nothing (a dropout): the highest
  // of its rows within the height band among them, which leaves one empty row above the rest.
  const WallDetectorOptions rows = FrontEndOptions{}.walls;
  for (int k = 0; k < rows.rows_sampled; ++k) {
    const double fraction = rows.top_row_fraction + (rows.bottom_row_fraction - rows.top_row_fraction) * k /
                                                        (rows.rows_sampled - 1);
    const auto v = static_cast<std::size_t>(std::lround(fraction * (t.depth.height - 1)));
    Rendered dropout = t;
    std::fill_n(dropout.depth.pixels.begin() + static_cast<std::ptrdiff_t>(v * t.depth.width), t.depth.width, 0);
    EXPECT_EQ(ahead(FrontEnd(FrontEndOptions{}, sensor).Process(dropout.depth, dropout.color, {}).walls), 1)
        << "row " << k << " reading nothing";
  }
}

TEST(WallDetector, IsRepeatable) {
  const World world = Room();
  const SensorSetup sensor = Sensor();
  const Rendered r = Render(world, sensor, Pose2(2.0, 1.0, 0.5));
  FrontEnd a(FrontEndOptions{}, sensor), b(FrontEndOptions{}, sensor);
  const auto wa = a.Process(r.depth, r.color, {}).walls, wb = b.Process(r.depth, r.color, {}).walls;
  ASSERT_EQ(wa.size(), wb.size());
  for (std::size_t i = 0; i < wa.size(); ++i) EXPECT_EQ(wa[i].line.rho, wb[i].line.rho);
}

TEST(FrontEnd, FarPointsShowHowFarTheCameraSawFreeSpace) {
  const World world = Room();
  const SensorSetup sensor = Sensor();
  const Pose2 pose(1.5, 2.0, 0.0);
  const Rendered r = Render(world, sensor, pose);
  FrontEnd front_end(FrontEndOptions{}, sensor);
  const FrontEndOutput out = front_end.Process(r.depth, r.color, {});
  // One a degree over the 63 degree view; each the far end of a sight line, within the room.
  EXPECT_GE(out.far_points.size(), 60u);
  EXPECT_LE(out.far_points.size(), 65u);
  int at_east_wall = 0;
  for (const Eigen::Vector2d& p : out.far_points) {
    const Eigen::Vector2d world_point = pose * p;
    EXPECT_LT(world_point.x(), 6.05);
    EXPECT_GT(world_point.y(), -0.05);
    EXPECT_LT(world_point.y(), 4.05);
    at_east_wall += world_point.x() > 5.9;
  }
  EXPECT_GT(at_east_wall, 30);  // the columns that look at the east wall reach it
}

// The box of an object's pixels, as the simulator's detector gives it: of what is visible.
Detection BoxOf(const Rendered& r, int object, const std::string& class_name) {
  Detection box{class_name, 0.9, 1e9, 1e9, -1e9, -1e9};
  for (int v = 0; v < r.truth.height; ++v) {
    for (int u = 0; u < r.truth.width; ++u) {
      if (r.truth.object[v * r.truth.width + u] != object) continue;
      box.x_min = std::min<double>(box.x_min, u), box.x_max = std::max<double>(box.x_max, u);
      box.y_min = std::min<double>(box.y_min, v), box.y_max = std::max<double>(box.y_max, v);
    }
  }
  return box;
}

Detection ChairBox(const Rendered& r) { return BoxOf(r, 0, "chair"); }

// A kitchen island, no detector class, stands before a television and hides the lower part of
// its box (the whole object's, as the default profile's detector gives it).
TEST(ObjectMeasurement, AnUndetectedThingBeforeTheObjectIsNotTheObject) {
  auto world_with_tv_at = [](double x, bool island) {
    std::string json = R"({"format": "roomslam-world/1", "name": "island",
        "walls": [{"from": [0, 0], "to": [9, 0]}, {"from": [9, 0], "to": [9, 4]},
                  {"from": [9, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]}],
        "objects": [{"class": "tvmonitor", "position": [X, 2.0], "size": [0.15, 1.2, 1.1]})";
    if (island) json += R"(, {"class": "island", "clutter": true, "position": [2.3, 2.0], "size": [0.6, 2.0, 0.9]})";
    json += R"(], "path": [[0.5, 2.0], [1.0, 2.0]]})";
    json.replace(json.find('X'), 1, std::to_string(x));
    return ParseWorld(json, "island.json");
  };
  const SensorSetup sensor = Sensor();
  const Pose2 pose(0.5, 2.0, 0.0);
  auto measured_tv = [&](double x) -> std::optional<Eigen::Vector2d> {
    const Detection box = BoxOf(Render(world_with_tv_at(x, false), sensor, pose), 0, "tvmonitor");
    const Rendered r = Render(world_with_tv_at(x, true), sensor, pose);
    for (const ObjectMeasurement& m : FrontEnd(FrontEndOptions{}, sensor).Process(r.depth, r.color, {box}).objects) {
      if (m.class_name == "tvmonitor") return pose * m.position;
    }
    return std::nullopt;
  };
  // 3.5 m away, the top of its box sees the television over the island; 6 m away, beyond the
  // depth's reach, the box shows the island alone. Either way the island is not the television.
  for (const double x : {4.0, 6.5}) {
    const auto tv = measured_tv(x);
    EXPECT_TRUE(!tv || tv->x() > 3.5) << "a television placed at x = " << tv->x() << ", the island's";
  }
}

TEST(ObjectMeasurement, PlacesTheChairNearItsCentreWithBothCovariances) {
  const World world = Room();
  const SensorSetup sensor = Sensor();
  const Pose2 pose(0.6, 1.2, 0.0);  // the chair is 2.9 m straight ahead, wholly in view
  const Rendered r = Render(world, sensor, pose);
  const Detection box = ChairBox(r);
  FrontEnd front_end(FrontEndOptions{}, sensor);
  const FrontEndOutput out = front_end.Process(r.depth, r.color, {box});
  ASSERT_EQ(out.objects.size(), 1u);
  const ObjectMeasurement& m = out.objects[0];
  const Eigen::Vector2d truth = pose.inverse() * Eigen::Vector2d(3.5, 1.2);
  EXPECT_LT((m.position - truth).norm(), 0.1) << m.position.transpose();
  // The point covariance reflects the spread (a 0.5 m chair: sigma well under 0.5 m); the
  // rigid-body covariance is diagonal with variances 4 sigma of the points.
  EXPECT_LT(std::sqrt(m.point_covariance(1, 1)), 0.25);
  EXPECT_EQ(m.rigid_covariance(0, 1), 0.0);
  EXPECT_NEAR(m.rigid_covariance(1, 1), 4.0 * std::sqrt(m.point_covariance(1, 1)), 1e-12);
  // A box cut by the image border is not measured.
  Detection cut = box;
  cut.x_min = 0;
  EXPECT_TRUE(front_end.Process(r.depth, r.color, {cut}).objects.empty());
}

TEST(ObjectMeasurement, APanelSeenAtASlantIsPlacedNearItsCentre) {
  // A 1.2 m wide, 0.15 m deep television turned 40 degrees from square on, 3 m ahead: its face
  // recedes along the view as a corner's two sides would. The corner rule (the centre at the far
  // end of what is seen, on the bearing of the box's middle) places a thin panel within 0.2 m of
  // its centre; a lone face's rule (half a guessed depth behind the face's middle) was tried
  // and put it 0.34 m off.
  const World world = ParseWorld(R"({"format": "roomslam-world/1", "name": "tv",
      "walls": [{"from": [0, -3], "to": [8, -3]}, {"from": [8, -3], "to": [8, 5]},
                {"from": [8, 5], "to": [0, 5]}, {"from": [0, 5], "to": [0, -3]}],
      "objects": [{"class": "tvmonitor", "position": [4.0, 1.0], "size": [1.2, 0.15, 1.2], "yaw": 0.8727}],
      "path": [[1.0, 1.0], [1.5, 1.0]]})",
                                 "tv.json");
  const SensorSetup sensor = Sensor();
  const Pose2 pose(1.0, 1.0, 0.0);
  const Rendered r = Render(world, sensor, pose);
  const FrontEndOutput out = FrontEnd(FrontEndOptions{}, sensor).Process(r.depth, r.color, {BoxOf(r, 0, "tvmonitor")});
  ASSERT_EQ(out.objects.size(), 1u);
  const Eigen::Vector2d truth = pose.inverse() * Eigen::Vector2d(4.0, 1.0);
  EXPECT_LT((out.objects[0].position - truth).norm(), 0.2) << out.objects[0].position.transpose();
}

// A 6 m x 4 m room holding one object of `class_name`, `size` (x, y, height) centred at (4, 2)
// unless `centre` says otherwise, turned `yaw`, seen from `pose` (by default (1, 2) looking east)
// by a camera 0.6 m up, level with a bed's top: only the faces towards the camera show.
struct LoneFace {
  World world;
  SensorSetup sensor;
  Rendered rendered;
  Pose2 pose{1.0, 2.0, 0.0};
  Eigen::Vector2d centre{4.0, 2.0};
  LoneFace(const std::string& class_name, double x, double y, double height, double yaw = 0.0,
           const Eigen::Vector2d& at = {4.0, 2.0}, const Pose2& from = {1.0, 2.0, 0.0})
      : pose(from), centre(at) {
    world = ParseWorld(R"({"format": "roomslam-world/1", "name": "face",
        "walls": [{"from": [0, 0], "to": [6, 0]}, {"from": [6, 0], "to": [6, 4]},
                  {"from": [6, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]}],
        "objects": [{"class": ")" + class_name + R"(", "position": [)" + std::to_string(at.x()) + ", " +
                           std::to_string(at.y()) + R"(], "size": [)" + std::to_string(x) + ", " +
                           std::to_string(y) + ", " + std::to_string(height) + R"(], "yaw": )" +
                           std::to_string(yaw) + R"(}], "path": [[1.0, 2.0], [1.5, 2.0]]})",
                       "face.json");
    sensor = Sensor();
    sensor.camera_in_base = LevelForwardCamera(0.1, 0.6);
    rendered = Render(world, sensor, pose);
  }
  // How far the one measurement of the object lies from its centre; -1 if none.
  double Error(const FrontEndOptions& options, const std::string& box_class) const {
    const FrontEndOutput out =
        FrontEnd(options, sensor).Process(rendered.depth, rendered.color, {BoxOf(rendered, 0, box_class)});
    if (out.objects.size() != 1u) return -1.0;
    return (out.objects[0].position - pose.inverse() * centre).norm();
  }
};

TEST(ObjectMeasurement, AFaceSeenAtASlantIsPlacedSquareBehindIt) {
  // A 2 x 0.9 m sofa end-on, its end turned 30 degrees from square on, 2.5 m off: the sofa
  // reaches its length back square to its end, not along the view (1.0 m x sin 30 = 0.5 m aside).
  const double yaw = 30.0 * kDegree;
  const Eigen::Vector2d centre(4.0, 2.0);
  const Eigen::Vector2d end = centre - 1.0 * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  const LoneFace sofa("sofa", 2.0, 0.9, 0.8, yaw, centre, Pose2(end.x() - 2.5, end.y(), 0.0));
  const double error = sofa.Error(FrontEndOptions{}, "sofa");
  EXPECT_GE(error, 0.0);
  EXPECT_LT(error, 0.15);
}

TEST(ObjectMeasurement, TwoSidesSeenFromACornerPlaceTheCentreHalfwayBetweenTheirFarEnds) {
  // A 1.4 x 0.4 m, 1.9 m high bookcase turned 30 degrees in mid-room: its long side and an end
  // recede from the corner nearest the camera. Its centre is halfway between the two far
  // corners, the ends of the box's sides; the far end of what is seen along the view is the
  // long side's end, 0.35 m beyond the centre.
  const LoneFace bookcase("book", 1.4, 0.4, 1.9, 30.0 * kDegree, {3.5, 2.5});
  const double error = bookcase.Error(FrontEndOptions{}, "book");
  EXPECT_GE(error, 0.0);
  EXPECT_LT(error, 0.1);
}

TEST(ObjectMeasurement, ACornersSideWhoseFarEndIsNotSeenIsGivenTheFootprintsOtherSide) {
  // A 2 x 0.9 m sofa turned 30 degrees, 1.5 m off: its end and its long side recede from the
  // nearest corner, the long side seen within 6 degrees of edge-on, where the box's left side
  // does not tell where it ends (0.63 m off, taken from where they meet). The end, seen square
  // enough, is shorter than the footprint's mean side: the long side is the footprint's length.
  FrontEndOptions none;
  none.objects.footprints = "";
  const LoneFace slanted("sofa", 2.0, 0.9, 0.8, 30.0 * kDegree, {3.5, 2.5});
  const double error = slanted.Error(FrontEndOptions{}, "sofa");
  EXPECT_GE(error, 0.0);
  EXPECT_LT(error, 0.25);
  EXPECT_GT(slanted.Error(none, "sofa"), 0.4);
  // The robot turned right, the box's left side within the slack of the image's border: the
  // long side may run on past it (0.57 m off, taken from where it is cut).
  const LoneFace cut("sofa", 2.0, 0.9, 0.8, 30.0 * kDegree, {3.5, 2.5}, Pose2(1.0, 2.0, -4.0 * kDegree));
  frontend_internal::Frame frame;
  frontend_internal::CloudBuilder(cut.sensor, CloudOptions{}).Build(cut.rendered.depth, &frame);
  const auto candidate =
      frontend_internal::CollectObjectPoints(frame, BoxOf(cut.rendered, 0, "sofa"), cut.sensor.camera, {}, {}, {});
  ASSERT_TRUE(candidate);
  ASSERT_GT(candidate->near_border, 0.0);
  ASSERT_EQ(candidate->near_border_side, -1);
  const double cut_error = cut.Error(FrontEndOptions{}, "sofa");
  EXPECT_GE(cut_error, 0.0);
  EXPECT_LT(cut_error, 0.2);
  EXPECT_GT(cut.Error(none, "sofa"), 0.4);
}

TEST(ObjectMeasurement, ACornerOfAChairGivenTheClassSofaIsNotPlacedByTheSofasFootprint) {
  // A 0.6 m chair turned 30 degrees, 1.6 m off: its two sides recede from the nearest corner,
  // the left one seen at too slanted an angle to tell where it ends. Its box given the class
  // sofa, the side whose end is known is shorter than 0.8 of a sofa's short side (0.9 m), which
  // no side of a sofa is: the sofa's footprint does not place it (the long side it would give
  // the other put it 0.7 m back).
  const LoneFace chair("chair", 0.6, 0.6, 0.9, 30.0 * kDegree, {2.6, 2.3});
  const double as_chair = chair.Error(FrontEndOptions{}, "chair");
  EXPECT_GE(as_chair, 0.0);
  EXPECT_LT(as_chair, 0.15);
  EXPECT_NEAR(chair.Error(FrontEndOptions{}, "sofa"), as_chair, 1e-9);
}

TEST(ObjectMeasurement, AnObjectShowingOneFaceReachesNoFurtherBackThanTheWallBehindIt) {
  // A 1.2 m wide, 0.35 m deep bookcase against the east wall, seen square on: a lone face is
  // taken as deep as it is wide (0.8 m at most), which would put the centre 0.22 m into the
  // wall; the wall seen beside it bounds it. Standing free, 1 m from the wall, it is placed as
  // deep as the guess.
  const LoneFace against("book", 0.35, 1.2, 1.9, 0.0, {6.0 - 0.175, 2.0}, Pose2(3.0, 2.0, 0.0));
  const double at_wall = against.Error(FrontEndOptions{}, "book");
  EXPECT_GE(at_wall, 0.0);
  EXPECT_LT(at_wall, 0.08);
  const LoneFace free("book", 0.35, 1.2, 1.9, 0.0, {5.0 - 0.175, 2.0}, Pose2(2.0, 2.0, 0.0));
  EXPECT_GT(free.Error(FrontEndOptions{}, "book"), 0.15);
}

TEST(ObjectMeasurement, ALoneFaceOfALongObjectIsPlacedByItsClassFootprint) {
  FrontEndOptions none;
  none.objects.footprints = "";
  // A 1.6 x 2 m bed seen from its foot reaches its length back, not the 0.8 m a lone face is
  // otherwise given at most: 0.6 m off without the footprint.
  const LoneFace bed("bed", 2.0, 1.6, 0.6);
  EXPECT_LT(bed.Error(FrontEndOptions{}, "bed"), 0.15);
  EXPECT_GT(bed.Error(none, "bed"), 0.4);
  // A 2 m sofa seen from the front is its width deep.
  const LoneFace sofa("sofa", 0.9, 2.0, 0.8);
  EXPECT_LT(sofa.Error(FrontEndOptions{}, "sofa"), 0.1);
  // A chair's box given the class sofa by a detector is narrower than any side of a sofa: the
  // sofa's footprint does not place it.
  const LoneFace chair("chair", 0.5, 0.5, 0.9);
  const double as_chair = chair.Error(FrontEndOptions{}, "chair");
  EXPECT_GE(as_chair, 0.0);
  EXPECT_LT(as_chair, 0.15);
  EXPECT_NEAR(chair.Error(FrontEndOptions{}, "sofa"), as_chair, 1e-9);
}

TEST(ObjectMeasurement, ABoxThatMayBeCutAtASideLeavesItsObjectsMiddleUnsureTheNearerTheBorder) {
  // A 2 m bed end-on, the robot turned so that the box's left side lies a few pixels from the
  // image's border: within the border margin plus border_box_fraction of the box's width, where
  // a detector's box of a bed running out of view may end.
  const double yaw = -7.0 * kDegree;
  const LoneFace bed("bed", 2.0, 1.4, 0.6, 0.0, {4.0, 2.0}, Pose2(1.0, 2.0, yaw));
  const Detection box = BoxOf(bed.rendered, 0, "bed");
  frontend_internal::Frame frame;
  frontend_internal::CloudBuilder(bed.sensor, CloudOptions{}).Build(bed.rendered.depth, &frame);
  const ObjectMeasurementOptions defaults;
  const auto candidate = frontend_internal::CollectObjectPoints(frame, box, bed.sensor.camera, {}, {}, defaults);
  ASSERT_TRUE(candidate);
  ASSERT_GT(box.x_min, candidate->border_px);
  EXPECT_GT(candidate->near_border, 0.2);
  EXPECT_LT(candidate->near_border, 1.0);
  Detection inward = box;  // the same box 10 px further in
  inward.x_min += 10.0;
  const auto further = frontend_internal::CollectObjectPoints(frame, inward, bed.sensor.camera, {}, {}, defaults);
  ASSERT_TRUE(further);
  EXPECT_LT(further->near_border, candidate->near_border);
  // Turned further, the bed runs out of view; a box drawn well short of the border, beyond the
  // slack, is taken as cut all the same: the bed's surface runs on from its side to the border.
  const LoneFace cut("bed", 2.0, 1.4, 0.6, 0.0, {4.0, 2.0}, Pose2(1.0, 2.0, -15.0 * kDegree));
  Detection short_box = BoxOf(cut.rendered, 0, "bed");
  ASSERT_LE(short_box.x_min, 0.0);
  short_box.x_min = candidate->border_px + 0.2 * (short_box.x_max - short_box.x_min);
  frontend_internal::Frame cut_frame;
  frontend_internal::CloudBuilder(cut.sensor, CloudOptions{}).Build(cut.rendered.depth, &cut_frame);
  const auto running =
      frontend_internal::CollectObjectPoints(cut_frame, short_box, cut.sensor.camera, {}, {}, defaults);
  ASSERT_TRUE(running);
  EXPECT_GT(short_box.x_min, running->slack_px);
  EXPECT_EQ(running->near_border, 1.0);

  const auto measure = [&](const FrontEndOptions& options) {
    const FrontEndOutput out = FrontEnd(options, bed.sensor).Process(bed.rendered.depth, bed.rendered.color, {box});
    EXPECT_EQ(out.objects.size(), 1u);
    return out.objects.empty() ? ObjectMeasurement{} : out.objects[0];
  };
  FrontEndOptions whole;
  whole.objects.border_box_fraction = 0.0;
  const ObjectMeasurement unsure = measure(FrontEndOptions{}), sure = measure(whole);
  // Along its face (square to the world's x axis, turned by the robot's yaw in its frame), the
  // bed's middle may lie anywhere within half its length (1 m) either way: a variance of 1/3 m^2,
  // by as much as the side is near.
  const Eigen::Vector2d along_face(std::sin(yaw), std::cos(yaw));
  const double added = along_face.dot((unsure.point_covariance - sure.point_covariance) * along_face);
  EXPECT_NEAR(added, candidate->near_border / 3.0, 0.02);
  // A face that may run on past the border does not tell which side of the bed it is: the bed
  // reaches back the mean of its footprint's sides (1.7 m), not its length (2.0 m), and its
  // middle lies half that from the face's end away from the border, not halfway along the 1.4 m
  // face: 0.15 m nearer and 0.15 m further left than where a whole end would put it.
  const Eigen::Vector2d shift = Pose2(0.0, 0.0, yaw).rotation() * (unsure.position - sure.position);
  EXPECT_NEAR(shift.x(), -0.15, 0.04);
  EXPECT_NEAR(shift.y(), 0.15, 0.04);
}

TEST(ObjectMeasurement, AFaceThatMayRunOnButIsWiderThanTheMeanSideIsALongSide) {
  // A 2 m sofa's front seen square on, the robot turned so that the box's left side lies within
  // the slack of the border: the face may run on, but what is seen of it (the whole 2 m) is more
  // than the mean of the footprint's sides (1.45 m), so it is a long side and the sofa is its
  // width (0.9 m) deep, not that mean (0.3 m further back).
  const LoneFace sofa("sofa", 0.9, 2.0, 0.8, 0.0, {4.0, 2.0}, Pose2(1.0, 2.0, -8.0 * kDegree));
  frontend_internal::Frame frame;
  frontend_internal::CloudBuilder(sofa.sensor, CloudOptions{}).Build(sofa.rendered.depth, &frame);
  const Detection box = BoxOf(sofa.rendered, 0, "sofa");
  const auto candidate = frontend_internal::CollectObjectPoints(frame, box, sofa.sensor.camera, {}, {}, {});
  ASSERT_TRUE(candidate);
  ASSERT_TRUE(candidate->measurable);
  ASSERT_GT(candidate->near_border, 0.0);
  const double error = sofa.Error(FrontEndOptions{}, "sofa");
  EXPECT_GE(error, 0.0);
  EXPECT_LT(error, 0.15);
}

// A 2 m sofa's front running out of view at the image's left border, its box drawn a few pixels
// short of the border: seen 0.33 m wide, less than half the footprint's short side (0.9 m), it
// may lie anywhere within half the footprint's length either way: a variance of at least 1/3 m^2
// in every direction. Seen 0.69 m wide it is no sliver: along the view it is as sure as its
// points and the guess of its depth say.
TEST(ObjectMeasurement, ASliverOfALongObjectAtTheBorderDoesNotTellWhereItsMiddleLies) {
  const auto least_variance = [](double yaw_deg) {
    const LoneFace sofa("sofa", 0.9, 2.0, 0.8, 0.0, {4.0, 2.0}, Pose2(1.0, 2.0, yaw_deg * kDegree));
    Detection box = BoxOf(sofa.rendered, 0, "sofa");
    EXPECT_EQ(box.x_min, 0.0);
    box.x_min = 6.0;
    const FrontEndOutput out =
        FrontEnd(FrontEndOptions{}, sofa.sensor).Process(sofa.rendered.depth, sofa.rendered.color, {box});
    EXPECT_EQ(out.objects.size(), 1u);
    if (out.objects.empty()) return -1.0;
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(out.objects[0].point_covariance).eigenvalues()(0);
  };
  EXPECT_GE(least_variance(-44.0), 1.0 / 3.0);
  const double whole = least_variance(-36.0);
  EXPECT_GT(whole, 0.0);
  EXPECT_LT(whole, 0.2);
}

// A 9 m x 4 m room holding `objects` (world-format JSON items), seen by `sensor` from `pose`.
Rendered RenderFurnished(const std::string& objects, const SensorSetup& sensor, const Pose2& pose) {
  const World world = ParseWorld(R"({"format": "roomslam-world/1", "name": "furnished",
      "walls": [{"from": [0, 0], "to": [9, 0]}, {"from": [9, 0], "to": [9, 4]},
                {"from": [9, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]}],
      "objects": [)" + objects + R"(], "path": [[0.5, 2.0], [1.0, 2.0]]})",
                                 "furnished.json");
  return Render(world, sensor, pose);
}

// The one measurement of `class_name` among `boxes`, if there is one.
std::optional<ObjectMeasurement> MeasurementOf(const Rendered& r, const SensorSetup& sensor,
                                               const std::vector<Detection>& boxes, const std::string& class_name,
                                               const FrontEndOptions& options = {}) {
  std::optional<ObjectMeasurement> found;
  for (const ObjectMeasurement& m : FrontEnd(options, sensor).Process(r.depth, r.color, boxes).objects) {
    if (m.class_name != class_name) continue;
    if (found) return std::nullopt;
    found = m;
  }
  return found;
}

// A 2 x 1.6 m bed end-on, its foot 2.2 m off, seen from 1.2 m up: the camera looks down on its
// top at a shallow angle, where a pixel row spans 0.1 m of the top at its head. Its box's top
// side drawn 3 px low (as a detector draws a box a few pixels off), and a few rows trimmed from
// it, end 0.6 m short of the head: the top is read on past them to the head, and the bed is
// placed within 0.12 m of its centre, not 0.3 m short of it.
TEST(ObjectMeasurement, ATopSeenFromAboveIsReadOnPastItsBoxsTopSide) {
  SensorSetup sensor = Sensor();
  sensor.camera_in_base = LevelForwardCamera(0.1, 1.2);
  const Pose2 pose(0.7, 2.0, 0.0);
  const Rendered r = RenderFurnished(R"({"class": "bed", "position": [4.0, 2.0], "size": [2.0, 1.6, 0.55]})",
                                     sensor, pose);
  Detection box = BoxOf(r, 0, "bed");
  box.y_min += 3.0;
  const auto bed = MeasurementOf(r, sensor, {box}, "bed");
  ASSERT_TRUE(bed);
  EXPECT_LT((bed->position - pose.inverse() * Eigen::Vector2d(4.0, 2.0)).norm(), 0.12) << bed->position.transpose();
}

// A chair 1.25 m off stands before a bed 3 m off, of which a sliver shows beside the chair. The
// detector draws the chair's box 3 px inside the chair and the bed's box 5 px into it: the
// bed's box holds a fringe of the chair outside the chair's box, nearer than the bed, and its
// front is read on it. Its points within its cuboid are the chair's: it shows the chair, and the
// bed is not placed where the chair stands (it was, 1.5 m before the bed). The chair is.
TEST(ObjectMeasurement, TheFringeOfANearerObjectsBoxIsNotTheObjectBehindIt) {
  const SensorSetup sensor = Sensor();
  const Pose2 pose(0.9, 2.0, 0.0);
  const Rendered r = RenderFurnished(R"({"class": "chair", "position": [2.5, 2.0], "size": [0.5, 0.5, 0.9]},
      {"class": "bed", "position": [5.0, 2.15], "size": [2.0, 1.2, 0.55]})",
                                     sensor, pose);
  Detection chair = BoxOf(r, 0, "chair"), bed = BoxOf(r, 1, "bed");
  ASSERT_LT(bed.x_max, chair.x_min + 2.0);  // the bed shows left of the chair only
  ASSERT_GT(bed.x_max - bed.x_min, 10.0);
  chair.x_min += 3.0;
  bed.x_max += 5.0;
  const FrontEndOutput out = FrontEnd(FrontEndOptions{}, sensor).Process(r.depth, r.color, {chair, bed});
  int chairs = 0;
  for (const ObjectMeasurement& m : out.objects) {
    const Eigen::Vector2d at = pose * m.position;
    if (m.class_name == "bed") {
      EXPECT_GT(at.x(), 3.8) << "the bed placed at " << at.transpose() << ", before its foot";
    } else {
      chairs += (at - Eigen::Vector2d(2.5, 2.0)).norm() < 0.15;
    }
  }
  EXPECT_EQ(chairs, 1);
}

// A 1.8 x 0.9 m dining table turned 63 degrees, a chair before its long side: from 1 m up the
// camera sees the table's nearest corner, its end receding to the left at a slant of 14 degrees
// to the box's side (too slanted to tell where the end stops) and its long side to the right as
// far as the chair, whose box hides the rest. Neither far corner is known; the end was seen
// about as long as a short side, far shorter than a long one, so the long side lies behind the
// chair, and the table is placed within 0.25 m of its centre (taken halfway between the ends
// seen, 0.5 m off; without footprints, as far).
TEST(ObjectMeasurement, ACornerWithNeitherFarEndKnownTakesTheFootprintsSidesWhereTheyFit) {
  const SensorSetup sensor = Sensor();
  const Pose2 pose(1.0, 2.0, 0.0);
  const Rendered r = RenderFurnished(
      R"({"class": "dining table", "position": [3.46, 1.56], "size": [1.8, 0.9, 0.75], "yaw": -1.105},
      {"class": "chair", "position": [2.74, 1.2], "size": [0.5, 0.5, 0.9], "yaw": -1.105})",
      sensor, pose);
  const std::vector<Detection> boxes{BoxOf(r, 0, "dining table"), BoxOf(r, 1, "chair")};
  const Eigen::Vector2d truth = pose.inverse() * Eigen::Vector2d(3.46, 1.56);
  const auto table = MeasurementOf(r, sensor, boxes, "dining table");
  ASSERT_TRUE(table);
  EXPECT_LT((table->position - truth).norm(), 0.25) << table->position.transpose();
  FrontEndOptions none;
  none.objects.footprints = "";
  const auto unplaced = MeasurementOf(r, sensor, boxes, "dining table", none);
  ASSERT_TRUE(unplaced);
  EXPECT_GT((unplaced->position - truth).norm(), 0.35) << unplaced->position.transpose();
}

// A person passing just before the camera, nearer than the sensor reads, hides most of a 2 m
// sofa's long side; the sofa's box covers the 0.4 m left in view, beside the person's box.
// Without the person's box that part is taken for the whole face (0.8 m off); with it, the
// person hides the sofa's left though none of their points could be read, and the sofa's middle
// lies half the footprint's mean side from its end seen.
TEST(ObjectMeasurement, APersonTooNearToReadHidesWhatLiesBesideThem) {
  const World world = ParseWorld(R"({"format": "roomslam-world/1", "name": "passing",
      "walls": [{"from": [0, 0], "to": [9, 0]}, {"from": [9, 0], "to": [9, 4]},
                {"from": [9, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]}],
      "objects": [{"class": "sofa", "position": [4.5, 2.0], "size": [0.9, 2.0, 0.8]},
                  {"class": "person", "position": [1.0, 2.15], "size": [0.2, 0.4, 1.7]}],
      "path": [[0.5, 2.0], [1.0, 2.0]]})",
                                 "passing.json");
  SensorSetup sensor = Sensor();
  sensor.camera_in_base = LevelForwardCamera(0.1, 0.6);
  const Pose2 pose(0.5, 2.0, 0.0);
  Rendered r = Render(world, sensor, pose);
  for (std::size_t i = 0; i < r.depth.pixels.size(); ++i) {
    if (r.truth.depth[i] < 0.5f) r.depth.pixels[i] = 0;  // nearer than the sensor reads
  }
  const Detection sofa = BoxOf(r, 0, "sofa"), person = BoxOf(r, 1, "person");
  ASSERT_GT(sofa.x_min, person.x_max);
  ASSERT_LT(sofa.x_min - person.x_max, 3.0);
  ASSERT_GT(sofa.x_min, 40.0);  // not cut by the image's border
  const Eigen::Vector2d truth = pose.inverse() * Eigen::Vector2d(4.5, 2.0);
  const auto error = [&](const std::vector<Detection>& boxes) {
    const FrontEndOutput out = FrontEnd(FrontEndOptions{}, sensor).Process(r.depth, r.color, boxes);
    return out.objects.size() == 1u ? (out.objects[0].position - truth).norm() : -1.0;
  };
  EXPECT_GT(error({sofa}), 0.7);
  const double hidden = error({sofa, person});
  EXPECT_GE(hidden, 0.0);
  EXPECT_LT(hidden, 0.45);
}

// A person before a bookcase beyond the sensor's range, the person's box drawn a little narrower
// than the person: the bookcase's box (the whole bookcase, as a detector may draw it) shows only
// the person, whose points are the person's, so the bookcase is not measured (it was, at the
// person's place, where it made a map object).
TEST(ObjectMeasurement, APersonsPointsAreNoneOfTheObjectBehindThePerson) {
  const auto scene = [](bool with_person) {
    const std::string person = R"({"class": "person", "position": [3.5, 2.0], "size": [0.3, 0.6, 1.7]}, )";
    return ParseWorld(R"({"format": "roomslam-world/1", "name": "people",
        "walls": [{"from": [0, 0], "to": [9, 0]}, {"from": [9, 0], "to": [9, 4]},
                  {"from": [9, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]}],
        "objects": [)" + (with_person ? person : std::string()) +
                          R"({"class": "book", "position": [6.8, 2.0], "size": [0.35, 1.0, 1.9]}],
        "path": [[1.0, 2.0], [1.5, 2.0]]})",
                      "people.json");
  };
  SensorSetup sensor = Sensor();
  sensor.camera_in_base = LevelForwardCamera(0.1, 0.6);
  const Pose2 pose(1.0, 2.0, 0.0);
  Rendered r = Render(scene(true), sensor, pose);
  for (std::size_t i = 0; i < r.depth.pixels.size(); ++i) {
    if (r.truth.depth[i] > 4.5f) r.depth.pixels[i] = 0;  // beyond the sensor's range
  }
  Detection person = BoxOf(r, 0, "person");
  const Detection bookcase = BoxOf(Render(scene(false), sensor, pose), 0, "book");
  ASSERT_GT(bookcase.x_min, person.x_min);
  ASSERT_LT(bookcase.x_max, person.x_max);
  const double narrower = 0.1 * (person.x_max - person.x_min);
  person.x_min += narrower;
  person.x_max -= narrower;
  EXPECT_TRUE(FrontEnd(FrontEndOptions{}, sensor).Process(r.depth, r.color, {person, bookcase}).objects.empty());
  // Without the person's box, the points are the bookcase's as far as the front end can tell.
  EXPECT_EQ(FrontEnd(FrontEndOptions{}, sensor).Process(r.depth, r.color, {bookcase}).objects.size(), 1u);
}

TEST(ClassFootprints, AreReadInAnySpellingAndRejectedWithTheItemNamed) {
  const auto f = ParseClassFootprints("bed:2.0x1.4, Dining_Table: 0.9 x 1.6,couch:2x0.9");
  ASSERT_EQ(f.size(), 3u);
  EXPECT_DOUBLE_EQ(f.at("bed").length_m, 2.0);
  EXPECT_DOUBLE_EQ(f.at("diningtable").length_m, 1.6);  // the longer side, whichever comes first
  EXPECT_DOUBLE_EQ(f.at("diningtable").width_m, 0.9);
  EXPECT_DOUBLE_EQ(f.at("sofa").width_m, 0.9);
  EXPECT_TRUE(ParseClassFootprints("").empty());
  for (const char* bad : {"bed", "bed:2.0", "bed:2.0x", "bed:2.0x1.4x3", ":2x1", "bed:-2x1", "bed:2x0",
                          "bed:nanx1", "bed:2x1,bed:2x1.4", "bed:2x1,"}) {
    try {
      ParseClassFootprints(bad);
      ADD_FAILURE() << bad << " was read";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("expected name:LENGTHxWIDTH"), std::string::npos) << e.what();
    }
  }
}

TEST(ObjectMeasurement, ClassesThatMoveAreNeverMapObjects) {
  const World world = Room();
  const SensorSetup sensor = Sensor();
  const Pose2 pose(0.6, 1.2, 0.0);
  const Rendered r = Render(world, sensor, pose);
  Detection person = ChairBox(r);
  person.class_name = "person";  // a person standing where the chair is, as a detector would box it
  FrontEnd front_end(FrontEndOptions{}, sensor);
  EXPECT_TRUE(front_end.Process(r.depth, r.color, {person}).objects.empty());
  FrontEndOptions none;
  none.objects.ignore_classes = "";
  EXPECT_EQ(FrontEnd(none, sensor).Process(r.depth, r.color, {person}).objects.size(), 1u);
  FrontEndOptions listed;
  listed.objects.ignore_classes = "Person, chair";
  EXPECT_TRUE(FrontEnd(listed, sensor).Process(r.depth, r.color, {ChairBox(r)}).objects.empty());
}

TEST(ObjectMeasurement, MeasuresANearChairWhoseFootLeavesTheView) {
  const World world = Room();
  const SensorSetup sensor = Sensor();
  // 1.4 m from the chair the camera, 1 m up and level, sees the floor only from 2.2 m on: the
  // chair's box is cut at the bottom of the image but spans its width.
  const Pose2 pose(2.1, 1.3, 0.0);
  const Rendered r = Render(world, sensor, pose);
  const Detection box = ChairBox(r);
  ASSERT_GE(box.y_max, r.truth.height - 1);
  ASSERT_GT(box.x_min, 10);
  ASSERT_LT(box.x_max, r.truth.width - 11);
  FrontEnd front_end(FrontEndOptions{}, sensor);
  const FrontEndOutput out = front_end.Process(r.depth, r.color, {box});
  ASSERT_EQ(out.objects.size(), 1u);
  const Eigen::Vector2d truth = pose.inverse() * Eigen::Vector2d(3.5, 1.2);
  EXPECT_LT((out.objects[0].position - truth).norm(), 0.1) << out.objects[0].position.transpose();
}

// A 6 m x 4 m room with a 2 m table across the view and a chair at `chair_x` beside its left end.
World TableAndChair(double chair_x) {
  return ParseWorld(R"({"format": "roomslam-world/1", "name": "table",
      "walls": [{"from": [0, 0], "to": [6, 0]}, {"from": [6, 0], "to": [6, 4]},
                {"from": [6, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]}],
      "objects": [{"class": "dining table", "position": [4.5, 2.0], "size": [1.0, 2.0, 0.75]},
                  {"class": "chair", "position": [)" + std::to_string(chair_x) + R"(, 3.25], "size": [0.5, 0.5, 0.9]}],
      "path": [[0.6, 2.0], [1.0, 2.0]]})",
                    "table.json");
}

struct TwoCandidates {
  frontend_internal::Frame frame;
  Detection table, chair;
  std::optional<frontend_internal::ObjectCandidate> table_points, chair_points;
};

TwoCandidates Candidates(const Rendered& r, const SensorSetup& sensor) {
  TwoCandidates c;
  c.table = BoxOf(r, 0, "dining table"), c.chair = BoxOf(r, 1, "chair");
  frontend_internal::CloudBuilder(sensor, CloudOptions{}).Build(r.depth, &c.frame);
  const ObjectMeasurementOptions options;
  c.table_points = frontend_internal::CollectObjectPoints(c.frame, c.table, sensor.camera, {}, {&c.chair}, options);
  c.chair_points = frontend_internal::CollectObjectPoints(c.frame, c.chair, sensor.camera, {}, {&c.table}, options);
  return c;
}

TEST(ObjectMeasurement, AnObjectWhoseBoxMeetsAnotherNotBehindItIsPlacedLessSurely) {
  const SensorSetup sensor = Sensor();
  const Pose2 pose(0.6, 2.0, 0.0);
  // The chair stands beside the table's end, as deep: the boxes meet, and depth cannot tell
  // whether one hides the other, so each may be hidden in part.
  const Rendered r = Render(TableAndChair(4.25), sensor, pose);
  TwoCandidates c = Candidates(r, sensor);
  ASSERT_LT(c.chair.x_min, c.table.x_min - 20);
  ASSERT_GE(c.chair.x_max, c.table.x_min - 2);
  ASSERT_TRUE(c.table_points && c.chair_points);
  const double hidden = frontend_internal::HiddenBeside(c.frame, *c.table_points, {&*c.chair_points}).total_m();
  EXPECT_GT(hidden, 0.2);  // up to the chair's width at the table's depth
  EXPECT_LT(hidden, 0.8);
  EXPECT_GT(frontend_internal::HiddenBeside(c.frame, *c.chair_points, {&*c.table_points}).total_m(), 0.2);
  // The front end weighs the table's measurement less: its point variance grows by the square of
  // half of that (hidden_beside_sigma_scale 1), against the same measurement with the scale 0.
  FrontEndOptions unweighted;
  unweighted.objects.hidden_beside_sigma_scale = 0.0;
  auto table_of = [&](const FrontEndOptions& options) {
    for (const ObjectMeasurement& m : FrontEnd(options, sensor).Process(r.depth, r.color, {c.table, c.chair}).objects) {
      if (m.class_name == "dining table") return m;
    }
    ADD_FAILURE() << "no table measured";
    return ObjectMeasurement{};
  };
  const ObjectMeasurement weighted = table_of(FrontEndOptions{}), plain = table_of(unweighted);
  EXPECT_NEAR(weighted.point_covariance(0, 0) - plain.point_covariance(0, 0), std::pow(0.5 * hidden, 2), 1e-9);
  EXPECT_NEAR(weighted.point_covariance(1, 1) - plain.point_covariance(1, 1), std::pow(0.5 * hidden, 2), 1e-9);
  // Association keeps its gate: the rigid-body covariance does not grow.
  EXPECT_NEAR(weighted.rigid_covariance(0, 0), plain.rigid_covariance(0, 0), 1e-9);

  // A detector draws box sides a few pixels off, up to a fraction of the box (border_box_fraction):
  // a chair's box ending a little short of the table's still meets it; one ending well short
  // does not.
  const auto hidden_by_chair_ending = [&](double gap_px) {
    Detection chair = c.chair;
    chair.x_max = c.table.x_min - gap_px;
    const auto chair_points = frontend_internal::CollectObjectPoints(c.frame, chair, sensor.camera, {}, {&c.table},
                                                                     ObjectMeasurementOptions{});
    return chair_points ? frontend_internal::HiddenBeside(c.frame, *c.table_points, {&*chair_points}).total_m() : -1.0;
  };
  EXPECT_GT(hidden_by_chair_ending(0.5 * c.table_points->slack_px), 0.2);
  EXPECT_EQ(hidden_by_chair_ending(c.table_points->slack_px + 3.0), 0.0);

  // A chair a metre nearer is not hidden by the table behind it.
  const Rendered nearer = Render(TableAndChair(3.0), sensor, pose);
  TwoCandidates n = Candidates(nearer, sensor);
  ASSERT_TRUE(n.table_points && n.chair_points);
  EXPECT_EQ(frontend_internal::HiddenBeside(n.frame, *n.chair_points, {&*n.table_points}).total_m(), 0.0);
}

}  // namespace
}  // namespace roomslam
