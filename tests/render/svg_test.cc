#include <gtest/gtest.h>

#include "render/drawing.h"
#include "render/floorplan.h"

namespace roomslam {
namespace {

int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(Svg, WritesEachElementWithItsStyle) {
  Drawing d;
  d.width = 100;
  d.height = 50;
  PolylineElement line;
  line.points = {{0, 0}, {10, 5}};
  line.stroke = {{255, 0, 0}, 2.0, true};
  d.elements.push_back(line);
  d.elements.push_back(CircleElement{{5, 5}, 3, {0, 0, 255}, {{0, 0, 0}, 1.0}});
  d.elements.push_back(TextElement{{1, 2}, "a<b & c", 10, {0, 0, 0}, TextElement::Anchor::kMiddle, false});
  const std::string svg = DrawingToSvg(d);
  EXPECT_NE(svg.find("width=\"100\" height=\"50\""), std::string::npos);
  EXPECT_NE(svg.find("<polyline points=\"0,0 10,5\""), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#ff0000\""), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray=\"6 5\""), std::string::npos);
  EXPECT_NE(svg.find("<circle cx=\"5\" cy=\"5\" r=\"3\" fill=\"#0000ff\""), std::string::npos);
  EXPECT_NE(svg.find(">a&lt;b &amp; c</text>"), std::string::npos);
  EXPECT_NE(svg.find("text-anchor=\"middle\""), std::string::npos);
}

TEST(Svg, FloorPlanDrawsOneSegmentPerWallAndOneMarkerPerObject) {
  FloorPlanInput input;
  RoomSnapshot room;
  room.id = 0;
  room.polygon = {Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 0)};
  room.walls[0].real = true;
  input.map.rooms = {room, room};
  input.map.objects = {{0, "chair", {0.5, 0.5}, 0, 1}, {1, "sofa", {0.2, 0.2}, 0, 1}};
  const std::string svg = DrawingToSvg(BuildFloorPlan(input));
  // real walls: 2 (one per room) plus the legend sample; virtual: 6 plus the legend sample.
  EXPECT_EQ(Count(svg, "stroke=\"#14963c\""), 3);
  EXPECT_EQ(Count(svg, "stroke=\"#d72828\""), 7);
  EXPECT_EQ(Count(svg, ">chair</text>"), 1);
  EXPECT_EQ(Count(svg, ">sofa</text>"), 1);
  EXPECT_EQ(Count(svg, ">R0</text>"), 2);
}

}  // namespace
}  // namespace roomslam
