// Draws a floor plan of one square room with the installed renderer (roomslam::render).
#include <cstdio>
#include <filesystem>

#include "render/floorplan.h"

int main(int argc, char** argv) {
  using namespace roomslam;
  if (argc != 2) {
    std::fprintf(stderr, "usage: draw_a_floor PLAN.png\n");
    return 2;
  }
  FloorPlanInput plan;
  RoomSnapshot room;
  room.id = 0;
  room.polygon = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(4.0, 0.0), Eigen::Vector2d(4.0, 3.0),
                  Eigen::Vector2d(0.0, 3.0)};
  plan.map.rooms.push_back(room);
  plan.estimate = {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(2.0, 1.5), Eigen::Vector2d(3.5, 2.5)};
  const std::filesystem::path png = argv[1];
  std::filesystem::path svg = png;
  WriteFloorPlan(png, svg.replace_extension(".svg"), plan);
  return std::filesystem::file_size(png) > 1000 ? 0 : 1;
}
