#include "render/scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/io/image.h"
#include "tests/image_compare.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

// Two rooms side by side, the left one current, with a chair, trajectories, and a ring of points.
SceneFrame KnownScene() {
  SceneFrame frame;
  auto room = [](int id, double x0, double x1, bool real_right) {
    RoomSnapshot r;
    r.id = id;
    r.polygon = {Eigen::Vector2d(x1, 0), Eigen::Vector2d(x1, 3), Eigen::Vector2d(x0, 3), Eigen::Vector2d(x0, 0)};
    for (int k = 0; k < 4; ++k) r.walls[k].real = true;
    r.walls[1].real = real_right;  // wall 1 runs from corner 0 to corner 1: x = x1
    return r;
  };
  frame.map.rooms = {room(0, 0, 4, true), room(1, 4, 7, false)};
  frame.map.current_room = 0;
  frame.map.objects = {{0, "chair", {1.0, 2.0}, 0, 3}, {1, "sofa", {5.5, 1.0}, 1, 2}};
  frame.estimate = {{0.5, 0.5}, {2.0, 0.8}, {3.0, 1.5}, {5.0, 2.0}};
  frame.odometry = {{0.5, 0.5}, {2.0, 1.0}, {3.0, 1.9}, {5.0, 2.6}};
  frame.groundtruth = {{0.5, 0.5}, {2.0, 0.7}, {3.0, 1.4}, {5.0, 1.9}};
  frame.has_robot = true;
  frame.robot = Pose2(3.0, 1.5, 0.3);
  frame.sensor.camera = {262.5, 262.5, 159.5, 119.5, 320, 240, 5000.0};
  frame.sensor.camera_in_base = LevelForwardCamera(0.1, 1.0);
  for (int i = 0; i < 400; ++i) {
    const double a = i * 2 * M_PI / 400;
    frame.cloud.xyz.emplace_back(3.0 + 1.2 * std::cos(a), 1.5 + 1.2 * std::sin(a), 1.0);
    frame.cloud.rgb.push_back({200, 60, 200});
  }
  frame.hud.frame = 42;
  frame.hud.frames = 100;
  return frame;
}

int CountPixels(const ColorImage& image, bool (*test)(int r, int g, int b)) {
  int n = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) n += test(image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]);
  return n;
}

bool Green(int r, int g, int b) { return g > r + 60 && g > b + 40; }
bool Red(int r, int g, int b) { return r > g + 120 && r > b + 120; }  // not the orange odometry
bool Magenta(int r, int g, int b) { return r > 150 && b > 150 && g < 110; }

class SceneImages : public ::testing::Test {
 protected:
  ColorImage Render(const SceneFrame& frame, const SceneLayers& layers, SceneView view, const std::string& name) {
    SceneRenderer renderer;
    renderer.SetView(view);
    renderer.Show(frame, layers);
    renderer.WritePng(dir_ / name, 480, 360);
    return ReadColorImage(dir_ / name);
  }
  testing::TempDir dir_;
};

TEST_F(SceneImages, TopDownMatchesTheBaseline) {
  Render(KnownScene(), SceneLayers{}, SceneView::kTopDown, "scene_topdown.png");
  testing::ExpectMatchesBaseline(dir_ / "scene_topdown.png", "scene_topdown.png");
}

TEST_F(SceneImages, PerspectiveMatchesTheBaseline) {
  Render(KnownScene(), SceneLayers{}, SceneView::kPerspective, "scene_perspective.png");
  testing::ExpectMatchesBaseline(dir_ / "scene_perspective.png", "scene_perspective.png");
}

TEST_F(SceneImages, TogglingALayerRemovesItFromThePicture) {
  const SceneFrame frame = KnownScene();
  SceneLayers all;  // the text and the objects' colours stay out of the colour counts
  all.legend = all.hud = all.objects = all.labels = false;
  const ColorImage full = Render(frame, all, SceneView::kTopDown, "all.png");
  ASSERT_GT(CountPixels(full, Green), 300);    // real walls
  ASSERT_GT(CountPixels(full, Red), 30);       // the virtual wall
  ASSERT_GT(CountPixels(full, Magenta), 100);  // the current cloud
  SceneLayers no_rooms = all;
  no_rooms.rooms = false;
  const ColorImage without_rooms = Render(frame, no_rooms, SceneView::kTopDown, "no_rooms.png");
  EXPECT_LT(CountPixels(without_rooms, Green), CountPixels(full, Green) / 10);
  EXPECT_LT(CountPixels(without_rooms, Red), CountPixels(full, Red) / 10 + 1);
  SceneLayers no_cloud = all;
  no_cloud.cloud = false;
  EXPECT_LT(CountPixels(Render(frame, no_cloud, SceneView::kTopDown, "no_cloud.png"), Magenta),
            CountPixels(full, Magenta) / 10);
}

// The labels (drawn together, placed before each render) stand where their rooms and objects
// are: the dark text pixels are there, and go with the layers.
TEST_F(SceneImages, LabelsStandOverTheirRoomsAndObjects) {
  const SceneFrame frame = KnownScene();
  SceneLayers only_labels;
  only_labels.legend = only_labels.hud = only_labels.robot = only_labels.grid = false;
  only_labels.cloud = only_labels.estimate = only_labels.odometry = only_labels.groundtruth = false;
  const auto dark = [](int r, int g, int b) { return r < 90 && g < 90 && b < 90; };
  // Rooms off: only the objects' labels. The chair's (over x = 1) is in the left half of the
  // picture, the sofa's (x = 5.5) in the right half.
  SceneLayers objects = only_labels;
  objects.rooms = false;
  const ColorImage with_objects = Render(frame, objects, SceneView::kTopDown, "object_labels.png");
  int left = 0, right = 0;
  for (int y = 0; y < with_objects.height; ++y) {
    for (int x = 0; x < with_objects.width; ++x) {
      const std::size_t i = 3 * (static_cast<std::size_t>(y) * with_objects.width + x);
      if (dark(with_objects.rgb[i], with_objects.rgb[i + 1], with_objects.rgb[i + 2])) ++(x < with_objects.width / 2 ? left : right);
    }
  }
  EXPECT_GT(left, 20);
  EXPECT_GT(right, 20);
  SceneLayers no_labels = objects;
  no_labels.labels = false;
  EXPECT_LT(CountPixels(Render(frame, no_labels, SceneView::kTopDown, "no_labels.png"), +dark), 5);
  // The rooms' names come with the rooms.
  SceneLayers rooms = no_labels;
  rooms.rooms = true;
  EXPECT_GT(CountPixels(Render(frame, rooms, SceneView::kTopDown, "room_labels.png"), +dark), 40);
}

// A building's worth of labels (1,600, more than one column of the labels' texture holds) is
// drawn, the last in the list (standing in the top right) as well as the first.
TEST_F(SceneImages, ThousandsOfLabelsAreAllDrawn) {
  SceneFrame frame;
  for (int i = 0; i < 1600; ++i) {
    frame.map.objects.push_back({i, "table " + std::to_string(i), {2.0 * (i % 40), 2.0 * (i / 40)}, 0, 3});
  }
  SceneLayers layers;
  layers.legend = layers.hud = layers.grid = false;
  const ColorImage image = Render(frame, layers, SceneView::kTopDown, "many_labels.png");
  const auto dark = [&](int x0, int x1, int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const std::size_t i = 3 * (static_cast<std::size_t>(y) * image.width + x);
        n += image.rgb[i] < 90 && image.rgb[i + 1] < 90 && image.rgb[i + 2] < 90;
      }
    }
    return n;
  };
  const int w = image.width, h = image.height;
  EXPECT_GT(dark(0, w / 2, h / 2, h), 200);  // the first objects' labels: bottom left
  EXPECT_GT(dark(w / 2, w, 0, h / 2), 200);  // the last ones': top right
}

TEST_F(SceneImages, AStepChangesWhatIsDrawn) {
  SceneFrame frame = KnownScene();
  const ColorImage before = Render(frame, SceneLayers{}, SceneView::kTopDown, "before.png");
  frame.robot = Pose2(5.5, 2.0, 2.0);
  for (auto& p : frame.cloud.xyz) p += Eigen::Vector3f(2.5f, 0.5f, 0.0f);
  frame.estimate.push_back({5.5, 2.0});
  const ColorImage after = Render(frame, SceneLayers{}, SceneView::kTopDown, "after.png");
  EXPECT_GT(testing::CompareImages(before, after).fraction, 0.003);
}

}  // namespace
}  // namespace roomslam
