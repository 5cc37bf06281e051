// The realistic profile's models, each against what it claims: the Kinect's depth artefacts,
// the detector's false boxes, confusions and runs of misses, the drive's systematic errors and
// clock, the clutter and the people.

#include "core/sim/sensor_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "core/common/error.h"
#include "core/common/object_class.h"
#include "core/sim/raycaster.h"

namespace roomslam {
namespace {

SensorSetup Camera(int width = 160, int height = 120, double height_m = 1.0, double pitch_deg = 0.0) {
  SensorSetup sensor;
  sensor.camera = {525.0 * width / 640.0, 525.0 * height / 480.0, (width - 1) / 2.0, (height - 1) / 2.0, width, height,
                   5000.0};
  sensor.camera_in_base = CameraFromBodyPose(0.0, 0.0, height_m, 0.0, pitch_deg, 0.0);
  return sensor;
}

World Walls(const std::string& walls_and_objects) {
  return ParseWorld(R"({"format": "roomslam-world/1", "name": "w", )" + walls_and_objects +
                        R"(, "path": [[0, 0], [1, 0]]})",
                    "w.json");
}

// A depth model with every effect off and no noise, to switch on one at a time.
DepthModel Plain() {
  DepthModel model;
  model.sigma_base_m = model.sigma_quadratic = 0.0;
  return model;
}

double Metres(const DepthImage& depth, int u, int v) { return depth.at(u, v) / 5000.0; }

RaycastImage TrueImage(const World& world, const SensorSetup& sensor) {
  RaycastImage truth;
  Raycaster(world, sensor).Render(Pose2(), &truth);
  return truth;
}

// What the depth model makes of the true image, its noise drawn from `seed`.
DepthImage Sense(const RaycastImage& truth, const DepthModel& model, double fx, std::uint64_t seed,
                 double depth_factor = 5000.0) {
  Random random(seed);
  DepthImage depth;
  SenseDepth(truth, model, 1.0, fx, depth_factor, &random, &depth);
  return depth;
}

// A chair whose front is 1.5 m ahead, before a wall at 4 m.
World ChairBeforeWall() {
  return Walls(R"("walls": [{"from": [4, -50], "to": [4, 50]}],
      "objects": [{"class": "chair", "position": [1.75, 0], "size": [0.5, 0.6, 1.0]}])");
}

TEST(SenseDepth, QuantisesInverseDepthInStepsGrowingWithTheSquare) {
  for (const double z : {1.0, 2.0, 4.0}) {
    const SensorSetup sensor = Camera();
    const World world = Walls(R"("walls": [{"from": [)" + std::to_string(z) + R"(, -50], "to": [)" +
                              std::to_string(z) + R"(, 50]}])");
    DepthModel model = Plain();
    model.disparity_step = 2.85e-3;
    model.sigma_base_m = 0.01;  // noise spreads the readings over several steps
    const DepthImage depth = Sense(TrueImage(world, sensor), model, sensor.camera.fx, 3);
    std::set<double> levels;
    for (int v = 0; v < depth.height; ++v) {
      for (int u = 0; u < depth.width; ++u) levels.insert(Metres(depth, u, v));
    }
    levels.erase(0.0);
    ASSERT_GE(levels.size(), 3u) << z;
    // Every reading is 1 / (k step) (to the 0.2 mm of the 5000 depth factor), so neighbouring
    // levels lie at least about step z^2 apart: 2.85 mm at 1 m, 4.6 cm at 4 m.
    std::vector<double> sorted(levels.begin(), levels.end());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      const double k = 1.0 / (sorted[i] * 2.85e-3);
      EXPECT_NEAR(k, std::round(k), k * 1e-4 / sorted[i] + 1e-9) << z;
      if (i == 0) continue;
      const double mid = 0.5 * (sorted[i] + sorted[i - 1]);
      EXPECT_GT(sorted[i] - sorted[i - 1], 0.9 * 2.85e-3 * mid * mid - 2e-4) << z;
    }
  }
}

TEST(SenseDepth, NoReadingAtGrazingAnglesOrOutOfRange) {
  // A wall running away at 10 degrees off the optical axis: met at 50 to 90 degrees of incidence.
  const SensorSetup sensor = Camera();
  const World world = Walls(R"("walls": [{"from": [0.5, -0.2], "to": [12, 1.83]}])");
  const RaycastImage truth = TrueImage(world, sensor);
  DepthModel model = Plain();
  DepthImage depth = Sense(truth, model, sensor.camera.fx, 1);
  const double min_cos = std::cos(75.0 * M_PI / 180.0);
  int oblique = 0, head_on = 0;
  for (std::size_t i = 0; i < depth.pixels.size(); ++i) {
    if (truth.surface[i] != RaycastImage::kWall) continue;
    EXPECT_EQ(depth.pixels[i] > 0, truth.depth[i] >= model.min_range_m && truth.depth[i] <= model.max_range_m);
    if (depth.pixels[i] > 0) (truth.incidence[i] < min_cos ? oblique : head_on)++;
  }
  ASSERT_GT(oblique, 100);
  ASSERT_GT(head_on, 100);
  model.max_incidence_deg = 75.0;
  depth = Sense(truth, model, sensor.camera.fx, 1);
  int kept = 0;
  for (std::size_t i = 0; i < depth.pixels.size(); ++i) {
    if (truth.surface[i] != RaycastImage::kWall || depth.pixels[i] == 0) continue;
    ++kept;
    EXPECT_GE(truth.incidence[i], min_cos);
  }
  EXPECT_EQ(kept, head_on);
}

TEST(SenseDepth, ShadowsTheBackgroundLeftOfANearEdgeAsWideAsTheBaselineSays) {
  // A box 1.5 m ahead in front of a wall at 4 m; the camera looks level at 0.5 m.
  const SensorSetup sensor = Camera(320, 240, 0.5);
  const RaycastImage truth = TrueImage(ChairBeforeWall(), sensor);
  DepthModel model = Plain();
  model.baseline_m = 0.075;
  const DepthImage depth = Sense(truth, model, sensor.camera.fx, 1);
  const int v = 120;
  int left_edge = -1, right_edge = -1;
  for (int u = 0; u < truth.width; ++u) {
    if (truth.object[static_cast<std::size_t>(v) * truth.width + u] >= 0) {
      if (left_edge < 0) left_edge = u;
      right_edge = u;
    }
  }
  ASSERT_GT(left_edge, 0);
  int shadow = 0;
  for (int u = left_edge - 1; u >= 0 && depth.at(u, v) == 0; --u) ++shadow;
  const double expected = sensor.camera.fx * 0.075 * (1.0 / 1.5 - 1.0 / 4.0);  // 8.2 px
  EXPECT_NEAR(shadow, expected, 1.0);
  EXPECT_GT(depth.at(right_edge + 1, v), 0) << "no shadow on the other side";
  EXPECT_GT(depth.at(left_edge, v), 0) << "the near surface itself is read";
}

TEST(SenseDepth, FlyingPixelsLieBetweenTheTwoSidesOfAnEdge) {
  const SensorSetup sensor = Camera(320, 240, 0.5);
  const RaycastImage truth = TrueImage(ChairBeforeWall(), sensor);
  DepthModel model = Plain();
  model.flying_pixel_rate = 1.0;
  const DepthImage depth = Sense(truth, model, sensor.camera.fx, 1);
  // Every reading that moved lies between its own surface and a neighbour's.
  int moved = 0, box_to_wall = 0;
  for (int v = 0; v < truth.height; ++v) {
    for (int u = 0; u < truth.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * truth.width + u;
      const double z = depth.pixels[i] / 5000.0;
      if (depth.pixels[i] == 0 || std::fabs(z - truth.depth[i]) <= 1e-3) continue;
      ++moved;
      box_to_wall += z > 1.6 && z < 3.9;
      bool between = false;
      for (const auto& [du, dv] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
        if (u + du < 0 || v + dv < 0 || u + du >= truth.width || v + dv >= truth.height) continue;
        const double there = truth.depth[i + du + static_cast<std::ptrdiff_t>(dv) * truth.width];
        between = between || (z - truth.depth[i]) * (z - there) < 0.0;
      }
      EXPECT_TRUE(between) << u << " " << v;
    }
  }
  EXPECT_GT(box_to_wall, 100);  // both vertical edges of the box against the wall, at every row
  EXPECT_GE(moved, box_to_wall);
}

// The correlation of neighbouring pixels' noise on a wall 2 m ahead.
double NeighbourCorrelation(double shared_fraction) {
  const SensorSetup sensor = Camera(320, 240);
  const World world = Walls(R"("walls": [{"from": [2, -50], "to": [2, 50]}])");
  const RaycastImage truth = TrueImage(world, sensor);
  DepthModel model = Plain();
  model.sigma_base_m = 0.02;
  model.correlated_fraction = shared_fraction;
  const DepthImage depth = Sense(truth, model, sensor.camera.fx, 5, 1e4);
  double sum_xy = 0, sum_xx = 0;
  for (int v = 60; v < 180; ++v) {
    for (int u = 0; u + 1 < depth.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * depth.width + u;
      const double a = depth.pixels[i] / 1e4 - truth.depth[i], b = depth.pixels[i + 1] / 1e4 - truth.depth[i + 1];
      sum_xy += a * b;
      sum_xx += a * a;
    }
  }
  return sum_xy / sum_xx;
}

TEST(SenseDepth, SharedNoiseIsCorrelatedBetweenNeighbours) {
  EXPECT_LT(std::fabs(NeighbourCorrelation(0.0)), 0.05);
  EXPECT_GT(NeighbourCorrelation(0.6), 0.4);
}

TEST(SenseDepth, DropoutBlobsLeaveHoles) {
  const SensorSetup sensor = Camera(320, 240);
  const World world = Walls(R"("walls": [{"from": [2, -50], "to": [2, 50]}])");
  const RaycastImage truth = TrueImage(world, sensor);
  DepthModel model = Plain();
  model.dropouts_per_frame = 4.0;
  Random random(2);
  DepthImage depth;
  double holes = 0;
  for (int frame = 0; frame < 50; ++frame) {
    SenseDepth(truth, model, 1.0, sensor.camera.fx, 5000.0, &random, &depth);
    for (std::size_t i = 0; i < depth.pixels.size(); ++i) holes += truth.depth[i] > 0 && depth.pixels[i] == 0;
  }
  // 4 blobs of mean radius 2.5 px at 320 wide: about 4 pi 2.5^2 (1 + 1/12) = 85 pixels a frame.
  EXPECT_NEAR(holes / 50, 85, 35);
}

// A room 6 x 5 m with four objects, seen from its centre turning.
struct Scene {
  World world = Walls(R"("walls": [{"from": [-3, -2.5], "to": [3, -2.5]}, {"from": [3, -2.5], "to": [3, 2.5]},
                                   {"from": [3, 2.5], "to": [-3, 2.5]}, {"from": [-3, 2.5], "to": [-3, -2.5]}],
      "objects": [{"class": "chair", "position": [2, 0], "size": [0.5, 0.5, 0.9]},
                  {"class": "tvmonitor", "position": [0, 2], "size": [0.9, 0.25, 1.4]},
                  {"class": "sofa", "position": [-2, 0], "size": [1.8, 0.8, 0.8], "yaw": 1.57},
                  {"class": "cupboard", "clutter": true, "position": [0, -2], "size": [1, 0.5, 1.8]}])");
  SensorSetup sensor = Camera(320, 240);
};

// A chair 2 m ahead of a still camera, a cupboard of no detector class beside it, a wall behind:
// every frame shows the same two boxes, so what the detector makes of them can be counted.
struct DetectionCounts {
  int frames = 0, detected = 0, confused = 0, false_boxes = 0, false_high = 0, clutter = 0;
  std::vector<int> miss_runs;
};

double Iou(const Detection& a, const Detection& b) {
  const double w = std::min(a.x_max, b.x_max) - std::max(a.x_min, b.x_min);
  const double h = std::min(a.y_max, b.y_max) - std::max(a.y_min, b.y_min);
  if (w <= 0 || h <= 0) return 0.0;
  const double area_a = (a.x_max - a.x_min) * (a.y_max - a.y_min), area_b = (b.x_max - b.x_min) * (b.y_max - b.y_min);
  return w * h / (area_a + area_b - w * h);
}

DetectionCounts Detect(const DetectionModel& model, int frames) {
  const World world = Walls(R"("walls": [{"from": [3, -50], "to": [3, 50]}],
      "objects": [{"class": "chair", "position": [2, 0.3], "size": [0.5, 0.5, 0.9]},
                  {"class": "cupboard", "clutter": true, "position": [2, -0.5], "size": [0.6, 0.5, 1.6]}])");
  const SensorSetup sensor = Camera(160, 120);
  const RaycastImage image = TrueImage(world, sensor);
  std::vector<const WorldObject*> objects;
  for (const WorldObject& o : world.objects) objects.push_back(&o);
  // The exact boxes: a detector with no noise, the clutter taken as furniture.
  WorldObject cupboard = world.objects[1];
  cupboard.clutter = false;
  DetectionModel exact;
  exact.miss_rate = exact.jitter_px = 0.0;
  DetectionSimulator perfect(exact, 1.0, sensor.camera.fx, 1);
  const std::vector<Detection> truth = perfect.Detect({objects[0], &cupboard}, image);
  EXPECT_EQ(truth.size(), 2u);
  if (truth.size() != 2u) return {};

  DetectionSimulator detector(model, 1.0, sensor.camera.fx, 11);
  DetectionCounts counts;
  int run = 0;
  for (int f = 0; f < frames; ++f) {
    bool found = false;
    for (const Detection& d : detector.Detect(objects, image)) {
      if (!found && Iou(d, truth[0]) > 0.6) {
        found = true;
        (ObjectClassKey(d.class_name) == ObjectClassKey("chair") ? counts.detected : counts.confused)++;
        continue;
      }
      counts.clutter += Iou(d, truth[1]) > 0.6 || d.class_name == "cupboard";
      ++counts.false_boxes;
      counts.false_high += d.score >= 0.5;
    }
    if (!found) ++run;
    if ((found || f + 1 == frames) && run > 0) counts.miss_runs.push_back(run), run = 0;
    ++counts.frames;
  }
  return counts;
}

double Mean(const std::vector<int>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / std::max<std::size_t>(1, values.size());
}

TEST(DetectionSimulator, TheDefaultModelMissesAboutOneBoxInTwentyAtRandom) {
  const DetectionCounts c = Detect(DetectionModel{}, 3000);
  EXPECT_NEAR(1.0 - double(c.detected) / c.frames, 0.05, 0.015);
  EXPECT_LT(Mean(c.miss_runs), 1.3);
  EXPECT_EQ(c.false_boxes, 0);
  EXPECT_EQ(c.confused, 0);
  EXPECT_EQ(c.clutter, 0);
}

TEST(DetectionSimulator, TheRealisticModelMissesInRunsConfusesClassesAndSeesWhatIsNotThere) {
  const DetectionModel model = RealisticProfile().detections;
  const DetectionCounts c = Detect(model, 3000);
  EXPECT_NEAR(1.0 - double(c.detected + c.confused) / c.frames, model.miss_rate, 0.04);
  EXPECT_NEAR(Mean(c.miss_runs), model.miss_run_frames, 3.0);
  EXPECT_NEAR(double(c.confused) / (c.detected + c.confused), model.confusion_rate, 0.02);
  EXPECT_NEAR(double(c.false_boxes) / c.frames, model.false_per_frame, 0.05);
  EXPECT_NEAR(double(c.false_high) / c.false_boxes, model.false_high_score, 0.06);
  // False boxes may fall on the cupboard, but as often as on any surface; never one its own size.
  EXPECT_LT(c.clutter, c.false_boxes / 10);
}

TEST(DetectionSimulator, ConfusionsStayWithinTheirGroups) {
  DetectionModel model;
  model.confusion_rate = 1.0;
  model.miss_rate = 0.0;
  const Scene scene;
  const Raycaster raycaster(scene.world, scene.sensor);
  DetectionSimulator detector(model, 1.0, scene.sensor.camera.fx, 2);
  std::vector<const WorldObject*> objects;
  for (const WorldObject& o : scene.world.objects) objects.push_back(&o);
  RaycastImage image;
  std::set<std::string> classes;
  for (int f = 0; f < 300; ++f) {
    raycaster.Render(Pose2(0, 0, 0.02 * f), &image);
    for (const Detection& d : detector.Detect(objects, image)) classes.insert(ObjectClassKey(d.class_name));
  }
  // chair -> sofa or bench, tvmonitor -> laptop, sofa -> chair, bench or bed.
  std::set<std::string> allowed;
  for (const char* c : {"chair", "sofa", "bench", "laptop", "bed"}) allowed.insert(ObjectClassKey(c));
  for (const std::string& c : classes) EXPECT_TRUE(allowed.count(c)) << c;
  EXPECT_FALSE(classes.count(ObjectClassKey("tvmonitor")));
}

TEST(DetectionSimulator, BoxEdgesJitterWithTheBoxSize) {
  DetectionModel model;
  model.miss_rate = 0.0;
  model.jitter_px = 0.0;
  model.jitter_fraction = 0.05;
  const Scene scene;
  const Raycaster raycaster(scene.world, scene.sensor);
  RaycastImage image;
  raycaster.Render(Pose2(0, 0, 0), &image);  // the chair 2 m ahead
  std::vector<const WorldObject*> objects;
  for (const WorldObject& o : scene.world.objects) objects.push_back(&o);
  DetectionModel exact;
  exact.miss_rate = exact.jitter_px = 0.0;
  DetectionSimulator perfect(exact, 1.0, scene.sensor.camera.fx, 1);
  const Detection truth = perfect.Detect(objects, image).at(0);
  DetectionSimulator detector(model, 1.0, scene.sensor.camera.fx, 1);
  double sum = 0;
  int n = 0;
  for (int f = 0; f < 400; ++f) {
    for (const Detection& d : detector.Detect(objects, image)) {
      if (d.class_name != "chair") continue;
      sum += (d.x_min - truth.x_min) * (d.x_min - truth.x_min);
      ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(sum / n), 0.05 * (truth.x_max - truth.x_min + 1), 0.3);
}

TEST(SimulateOdometry, RunsOnItsOwnClockWithTheErrorsOfItsWheels) {
  const RobotPath path({{0, 0}, {10, 0}, {10, 5}}, {0.4, 0.6, 30.0});
  std::vector<Pose2> poses;
  std::vector<double> times;
  for (int i = 0; i * (1.0 / 30.0) <= path.Duration(); ++i) {
    times.push_back(i / 30.0);
    poses.push_back(path.PoseAt(times.back()));
  }
  OdometryModel model;
  model.rate_hz = 10.0;
  model.max_time_offset_s = 0.02;
  model.wheel_radius_error = 0.02;
  model.wheelbase_error = 0.03;
  const SimulatedOdometry odometry = SimulateOdometry(path, poses, times, model, 0.0, 4);
  EXPECT_LE(std::fabs(odometry.wheel_radius_error), 0.02);
  EXPECT_LE(std::fabs(odometry.wheelbase_error), 0.03);
  EXPECT_LE(std::fabs(odometry.time_offset_s), 0.02);
  EXPECT_NE(odometry.time_offset_s, 0.0);
  ASSERT_GT(odometry.poses.size(), 10u);
  for (std::size_t i = 1; i < odometry.poses.size(); ++i) {
    EXPECT_NEAR(odometry.poses[i].timestamp - odometry.poses[i - 1].timestamp, 0.1, 1e-9);
  }
  EXPECT_LE(odometry.poses.front().timestamp, odometry.time_offset_s);
  EXPECT_GE(odometry.poses.back().timestamp, times.back() + odometry.time_offset_s);
  // Without random noise the drive reads 10 m as 10 (1 + e_r) and the 90 degree turn as
  // 90 (1 + e_r)(1 + e_b).
  const Pose2 end = ToPose2(odometry.poses.back().pose);
  const double radius = 1 + odometry.wheel_radius_error;
  const double turn = M_PI / 2 * radius * (1 + odometry.wheelbase_error);
  EXPECT_NEAR(end.theta(), turn, 1e-6);
  const Eigen::Vector2d expected = Eigen::Vector2d(10 * radius, 0) + 5 * radius * Eigen::Vector2d(std::cos(turn), std::sin(turn));
  // (a 10 Hz step across the corner drives and turns at once: a few micrometres of difference)
  EXPECT_NEAR((end.translation() - expected).norm(), 0.0, 1e-4);
}

TEST(SimulateOdometry, SlipBurstsMakeTheDistanceTooLong) {
  const RobotPath path({{0, 0}, {60, 0}}, {0.4, 0.6, 30.0});
  std::vector<Pose2> poses;
  std::vector<double> times;
  for (int i = 0; i * 0.1 <= path.Duration(); ++i) times.push_back(i * 0.1), poses.push_back(path.PoseAt(times.back()));
  OdometryModel model;
  model.slips_per_minute = 2.0;
  const SimulatedOdometry odometry = SimulateOdometry(path, poses, times, model, 0.0, 8);
  EXPECT_GE(odometry.slip_bursts, 1);  // 150 s at 2 a minute: about 5
  const Pose2 end = ToPose2(odometry.poses.back().pose);
  EXPECT_GT(end.x(), 60.0 + 1e-3);
  EXPECT_LT(end.x(), 60.0 + odometry.slip_bursts * 0.4 * 1.5 * model.slip_duration_s * model.slip_extra + 1e-6);
  // Without bursts and at the frames, the steps are the true ones.
  const SimulatedOdometry clean = SimulateOdometry(path, poses, times, OdometryModel{}, 0.0, 8);
  ASSERT_EQ(clean.poses.size(), times.size());
  EXPECT_NEAR(ToPose2(clean.poses.back().pose).x(), 60.0, 1e-9);
}

TEST(AddClutter, StandsAgainstTheWallsClearOfThePathAndTheFurniture) {
  World world = ParseWorld(R"({"format": "roomslam-world/1", "name": "room",
      "walls": [{"from": [0, 0], "to": [8, 0]}, {"from": [8, 0], "to": [8, 6]}, {"from": [8, 6], "to": [0, 6]},
                {"from": [0, 6], "to": [0, 0]}],
      "objects": [{"class": "sofa", "position": [4, 0.5], "size": [1.8, 0.8, 0.8]}],
      "rooms": [{"polygon": [[0, 0], [8, 0], [8, 6], [0, 6]]}],
      "path": [[2, 3], [6, 3], [6, 2]]})",
                           "room.json");
  SceneModel model;
  model.clutter_per_wall_m = 1.0;
  const int placed = AddClutter(model, 1, &world);
  EXPECT_GE(placed, 5);
  ASSERT_EQ(world.objects.size(), 1u + placed);
  for (std::size_t i = 1; i < world.objects.size(); ++i) {
    const WorldObject& o = world.objects[i];
    EXPECT_TRUE(o.clutter);
    // Inside the room, touching a wall (its centre half its depth from one).
    EXPECT_GT(o.position.x(), 0.0);
    EXPECT_LT(o.position.x(), 8.0);
    EXPECT_GT(o.position.y(), 0.0);
    EXPECT_LT(o.position.y(), 6.0);
    const double to_wall = std::min({o.position.x(), 8 - o.position.x(), o.position.y(), 6 - o.position.y()});
    EXPECT_NEAR(to_wall, 0.5 * o.size.y() + 0.02, 1e-6);
    // The path (y = 3 from x = 2 to 6, then x = 6 down to y = 2) stays 0.6 m clear.
    EXPECT_GT(std::fabs(o.position.y() - 3.0) - 0.5 * o.size.x(), 0.0);
    // Not on the sofa (4, 0.5), 1.8 x 0.8.
    if (std::fabs(o.position.y()) < 1.0) {
      EXPECT_GT(std::fabs(o.position.x() - 4.0), 0.9 + 0.5 * o.size.x());
    }
  }
}

TEST(Crowd, PeopleWalkToAndFroBesideThePath) {
  SceneModel model;
  model.people = 3;
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {10, 0}, {10, 8}};
  const Crowd crowd(model, path, 5);
  std::vector<Eigen::Vector2d> before;
  for (const WorldObject& p : crowd.At(0.0)) before.push_back(p.position);
  ASSERT_EQ(before.size(), 3u);
  const std::vector<WorldObject> later = crowd.At(2.0);
  for (std::size_t k = 0; k < later.size(); ++k) {
    EXPECT_EQ(later[k].class_name, "person");
    const double moved = (later[k].position - before[k]).norm();
    EXPECT_GT(moved, 0.5);   // 2 s at 0.64 to 0.96 m/s, perhaps round a corner
    EXPECT_LT(moved, 2.0);
    const Eigen::Vector2d p = later[k].position;
    const double off_path = std::min(p.x() <= 10.5 ? std::fabs(p.y()) : 1e9, std::fabs(p.x() - 10));
    EXPECT_LE(off_path, 0.5 + 1e-9);
  }
}

TEST(SimulatorProfile, ParametersAreSetByNameAndCheckedAgainstTheirRange) {
  SimulatorProfile profile = RealisticProfile();
  SetProfileParameters("detections.false_per_frame=1.5,scene.people=0", &profile);
  EXPECT_EQ(profile.detections.false_per_frame, 1.5);
  EXPECT_EQ(profile.scene.people, 0);
  auto message = [&](const std::string& text) {
    try {
      SetProfileParameters(text, &profile);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("depth.bogus=1").find("unknown parameter 'depth.bogus'"), std::string::npos);
  EXPECT_NE(message("depth.baseline_m=abc").find("'abc' is not a number"), std::string::npos);
  EXPECT_NE(message("depth.baseline_m=nan").find("is not a number"), std::string::npos);
  EXPECT_NE(message("detections.miss_rate=2").find("detections.miss_rate must be in [0, 0.95]"), std::string::npos);
  EXPECT_NE(message("scene.people=1.5").find("whole number"), std::string::npos);
  EXPECT_NE(message("depth.baseline_m").find("expected name=value"), std::string::npos);
  // The default profile is the default noise model.
  EXPECT_DOUBLE_EQ(DepthNoiseSigma(2.0, DefaultProfile().depth), 0.0012 + 0.0019 * 1.6 * 1.6);
  for (const ProfileParameter& p : ProfileParameters()) {
    SimulatorProfile copy = RealisticProfile();
    const double value = *p.field(&copy);
    EXPECT_GE(value, p.low) << p.name;
    EXPECT_LE(value, p.high) << p.name;
  }
  EXPECT_FALSE(NamedProfile("kind"));
}

}  // namespace
}  // namespace roomslam
