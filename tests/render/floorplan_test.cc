#include "render/floorplan.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/object_class.h"
#include "core/io/image.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

// A 4 m x 3 m room: walls 0 and 1 real, 2 and 3 virtual; a chair inside; a short trajectory.
// Corner k is the intersection of walls k and k+1, so wall k runs from corner k-1 to corner k.
FloorPlanInput KnownMap() {
  FloorPlanInput input;
  RoomSnapshot room;
  room.id = 0;
  room.polygon = {Eigen::Vector2d(4, 0), Eigen::Vector2d(4, 3), Eigen::Vector2d(0, 3),
                  Eigen::Vector2d(0, 0)};
  room.walls[0] = {0, 0.0, -M_PI / 2, true, {}};  // y = 0, from corner 3 (0,0) to corner 0 (4,0)
  room.walls[1] = {1, 4.0, 0.0, true, {}};        // x = 4
  room.walls[2] = {2, 3.0, M_PI / 2, false, {}};  // y = 3
  room.walls[3] = {3, 0.0, M_PI, false, {}};      // x = 0
  input.map.rooms.push_back(room);
  input.map.objects.push_back({0, "chair", {1.0, 1.0}, 0, 5});
  input.estimate = {{2.0, 1.5}, {3.0, 1.5}, {3.0, 2.5}};
  input.title = "known map";
  return input;
}

struct Pixel {
  int r, g, b;
};

Pixel At(const ColorImage& image, const Eigen::Vector2d& p) {
  const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
  const std::size_t i = (static_cast<std::size_t>(v) * image.width + u) * 3;
  return {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}

bool Greenish(const Pixel& p) { return p.g > p.r + 60 && p.g > p.b + 40; }
bool Reddish(const Pixel& p) { return p.r > p.g + 80 && p.r > p.b + 80; }

// Fraction of sample points along the world segment a-b whose pixel passes `test`.
double FractionAlong(const ColorImage& image, const FloorPlanFrame& frame, Eigen::Vector2d a,
                     Eigen::Vector2d b, bool (*test)(const Pixel&)) {
  int hits = 0, samples = 0;
  for (double s = 0.1; s <= 0.9; s += 0.01, ++samples) {
    hits += test(At(image, frame.ToPixel(a + s * (b - a))));
  }
  return static_cast<double>(hits) / samples;
}

class FloorPlanImage : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteFloorPlan(dir_ / "plan.png", dir_ / "plan.svg", input_);
    image_ = ReadColorImage(dir_ / "plan.png");
    frame_ = FloorPlanFrameOf(input_);
  }
  void TearDown() override {
    if (HasFailure()) {
      // Keep the candidate image for review.
      std::filesystem::copy_file(dir_ / "plan.png", "floorplan_test_failure.png",
                                 std::filesystem::copy_options::overwrite_existing);
    }
  }
  testing::TempDir dir_;
  FloorPlanInput input_ = KnownMap();
  ColorImage image_;
  FloorPlanFrame frame_;
};

TEST_F(FloorPlanImage, HasTheSizeOfTheLayout) {
  const Drawing drawing = BuildFloorPlan(input_);
  EXPECT_EQ(image_.width, drawing.width);
  EXPECT_EQ(image_.height, drawing.height);
}

TEST_F(FloorPlanImage, RealWallsAreGreenWhereTheWallsAre) {
  EXPECT_GT(FractionAlong(image_, frame_, {0, 0}, {4, 0}, Greenish), 0.9);
  EXPECT_GT(FractionAlong(image_, frame_, {4, 0}, {4, 3}, Greenish), 0.9);
  // ... and not elsewhere: half a metre inside the room there is no wall.
  EXPECT_LT(FractionAlong(image_, frame_, {0.5, 0.5}, {3.5, 0.5}, Greenish), 0.05);
}

TEST_F(FloorPlanImage, VirtualWallsAreRedAndDashed) {
  const double top = FractionAlong(image_, frame_, {0, 3}, {4, 3}, Reddish);
  const double left = FractionAlong(image_, frame_, {0, 0}, {0, 3}, Reddish);
  for (const double fraction : {top, left}) {
    EXPECT_GT(fraction, 0.35);  // dashes...
    EXPECT_LT(fraction, 0.85);  // ...with gaps
  }
  EXPECT_LT(FractionAlong(image_, frame_, {0, 0}, {4, 0}, Reddish), 0.05);
}

TEST_F(FloorPlanImage, ObjectMarkerHasItsClassColour) {
  const Rgb c = ObjectClassColor("chair");
  const Pixel p = At(image_, frame_.ToPixel({1.0, 1.0}));
  EXPECT_NEAR(p.r, c.r, 12);
  EXPECT_NEAR(p.g, c.g, 12);
  EXPECT_NEAR(p.b, c.b, 12);
}

TEST_F(FloorPlanImage, TrajectoryIsBlue) {
  const Pixel p = At(image_, frame_.ToPixel({2.5, 1.5}));
  EXPECT_GT(p.b, p.r + 80);
}

// The known map with the wall y = 0 seen from x = 0 to 1.5 and 2.5 to 4 (a doorway between) and
// the wall x = 4 seen whole, all turned by `angle` about the origin.
FloorPlanInput SeenMap(double angle) {
  FloorPlanInput input = KnownMap();
  RoomSnapshot& room = input.map.rooms[0];
  room.walls[0].seen = {{Eigen::Vector2d(0, 0), Eigen::Vector2d(1.5, 0)}, {Eigen::Vector2d(2.5, 0), Eigen::Vector2d(4, 0)}};
  room.walls[1].seen = {{Eigen::Vector2d(4, 0), Eigen::Vector2d(4, 3)}};
  const Eigen::Rotation2Dd turn(angle);
  for (auto& corner : room.polygon) corner = turn * corner;
  for (auto& wall : room.walls) {
    for (auto& piece : wall.seen) piece = {turn * piece[0], turn * piece[1]};
  }
  for (auto& object : input.map.objects) object.position = turn * object.position;
  for (auto& p : input.estimate) p = turn * p;
  return input;
}

TEST(FloorPlan, IsDrawnSquareToTheWallsWhateverTheMapFramesAngle) {
  for (const double degrees : {0.0, 30.0, -40.0, 45.0, 100.0}) {
    const double angle = degrees * M_PI / 180.0;
    const FloorPlanInput input = SeenMap(angle);
    // Directions modulo 90 degrees, in (-45, 45].
    const double expected = std::remainder(angle, M_PI / 2);
    EXPECT_NEAR(std::remainder(FloorPlanAngle(input.map) - expected, M_PI / 2), 0.0, 1e-9) << degrees;
    const FloorPlanFrame frame = FloorPlanFrameOf(input);
    const Eigen::Rotation2Dd turn(angle);
    // The wall y = 0 (turned) runs along the page, the wall x = 4 across it.
    const Eigen::Vector2d a = frame.ToPixel(turn * Eigen::Vector2d(0, 0)), b = frame.ToPixel(turn * Eigen::Vector2d(4, 0));
    const Eigen::Vector2d c = frame.ToPixel(turn * Eigen::Vector2d(4, 3));
    const Eigen::Vector2d along = (b - a).normalized(), across = (c - b).normalized();
    EXPECT_NEAR(std::min(std::fabs(along.x()), std::fabs(along.y())), 0.0, 1e-9) << degrees;
    EXPECT_NEAR(std::min(std::fabs(across.x()), std::fabs(across.y())), 0.0, 1e-9) << degrees;
    // Unturned, the page shows the map frame.
    FloorPlanStyle plain;
    plain.square_to_walls = false;
    EXPECT_EQ(FloorPlanFrameOf(input, plain).angle, 0.0);
  }
}

// A map whose one object lies 140 km from the rest (a legal map.json) is drawn on a page of the
// bounded size, with a grid of a few hundred lines, not one a metre (280,000: a 28 MB SVG).
TEST(FloorPlan, AMapOfAnyExtentIsABoundedDrawing) {
  FloorPlanInput input = KnownMap();
  const std::size_t near = BuildFloorPlan(input).elements.size();
  input.map.objects.push_back({1, "chair", {99999.0, 99999.0}, 0, 3});
  const Drawing far = BuildFloorPlan(input);
  EXPECT_LE(far.width, FloorPlanStyle{}.max_size_px);
  EXPECT_LE(far.height, FloorPlanStyle{}.max_size_px);
  EXPECT_LT(far.elements.size(), near + 1000);
}

// The viewer's pane: a page of a given size, the map fitted into it whatever its extent, and a
// pixel turned back into the map point drawn there.
TEST(FloorPlan, APageOfAGivenSizeFitsTheMapAndItsPixelsTurnBackIntoMapPoints) {
  for (const double degrees : {0.0, 30.0}) {
    for (const auto& [width, height] : {std::pair{480, 440}, std::pair{300, 700}, std::pair{1200, 200}}) {
      const FloorPlanInput input = SeenMap(degrees * M_PI / 180.0);
      FloorPlanStyle style;
      style.page_width_px = width;
      style.page_height_px = height;
      style.margin_px = 12;
      style.legend = false;
      const Drawing drawing = BuildFloorPlan(input, style);
      EXPECT_EQ(drawing.width, width);
      EXPECT_EQ(drawing.height, height);
      const FloorPlanFrame frame = FloorPlanFrameOf(input, style);
      double left = 1e9, right = -1e9, top = 1e9, bottom = -1e9;
      for (const RoomSnapshot& room : input.map.rooms) {
        for (const Eigen::Vector2d& corner : room.polygon) {
          const Eigen::Vector2d pixel = frame.ToPixel(corner);
          left = std::min(left, pixel.x()), right = std::max(right, pixel.x());
          top = std::min(top, pixel.y()), bottom = std::max(bottom, pixel.y());
          EXPECT_LT((frame.ToWorld(pixel) - corner).norm(), 1e-9);
        }
      }
      // Inside the page and its margins, and filling the map's area (under the title, over the
      // scale bar: 46 and 56 pixels) along one of its sides at least, to its half-metre margin.
      EXPECT_GE(left, 12.0);
      EXPECT_LE(right, width - 12.0);
      EXPECT_GE(top, 12.0 + 46.0);
      EXPECT_LE(bottom, height - 12.0 - 56.0);
      const double fill = std::max((right - left) / (width - 24.0), (bottom - top) / (height - 24.0 - 102.0));
      EXPECT_GT(fill, 0.6) << width << "x" << height << ": " << right - left << " x " << bottom - top;
    }
  }
}

TEST(FloorPlan, WallsAreDrawnWhereSeenWithTheDoorwayOpenAndRoomsCarryTheirArea) {
  testing::TempDir dir;
  const FloorPlanInput input = SeenMap(0.3);
  WriteFloorPlan(dir / "plan.png", dir / "plan.svg", input);
  const ColorImage image = ReadColorImage(dir / "plan.png");
  const FloorPlanFrame frame = FloorPlanFrameOf(input);
  const Eigen::Rotation2Dd turn(0.3);
  EXPECT_GT(FractionAlong(image, frame, turn * Eigen::Vector2d(0.1, 0), turn * Eigen::Vector2d(1.4, 0), Greenish), 0.9);
  EXPECT_GT(FractionAlong(image, frame, turn * Eigen::Vector2d(2.6, 0), turn * Eigen::Vector2d(3.9, 0), Greenish), 0.9);
  EXPECT_LT(FractionAlong(image, frame, turn * Eigen::Vector2d(1.6, 0), turn * Eigen::Vector2d(2.4, 0), Greenish), 0.05)
      << "the doorway: only the wall's thin line";
  EXPECT_GT(FractionAlong(image, frame, turn * Eigen::Vector2d(4, 0.1), turn * Eigen::Vector2d(4, 2.9), Greenish), 0.9);
  bool area = false;
  for (const DrawingElement& element : BuildFloorPlan(input).elements) {
    if (const auto* text = std::get_if<TextElement>(&element)) area = area || text->text == "12.0 m\u00b2";
  }
  EXPECT_TRUE(area) << "the room's label gives its 12 m^2";
}

}  // namespace
}  // namespace roomslam
