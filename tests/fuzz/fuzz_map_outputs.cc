// A map.json as `floorplan` and `export` take it: read, then drawn as a floor plan (the drawing and
// its SVG; the PNG's rasterisation is VTK's), rasterised as an occupancy grid and written as
// GeoJSON. A map of any extent must give a bounded drawing.
#include "core/io/map_export.h"
#include "core/io/map_json.h"
#include "render/drawing.h"
#include "render/floorplan.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roomslam;
  const auto path = fuzz::WriteInput(data, size, "map.json");
  fuzz::Expect([&] {
    FloorPlanInput plan;
    plan.map = ReadMapJson(path);
    const Drawing drawing = BuildFloorPlan(plan, FloorPlanStyle{});
    // Bounded by the map: a grid of a few hundred lines whatever its extent, some elements a thing.
    std::size_t things = plan.map.rooms.size() + plan.map.objects.size() + plan.map.free_walls.size();
    for (const RoomSnapshot& room : plan.map.rooms) {
      for (const WallSnapshot& wall : room.walls) things += wall.seen.size();
    }
    for (const FreeWallSnapshot& wall : plan.map.free_walls) things += wall.seen.size();
    if (drawing.width > 10000 || drawing.height > 10000 || drawing.elements.size() > 1000 + 40 * things) std::abort();
    WriteDrawingSvg(fuzz::Scratch() / "plan.svg", drawing);
    WriteGeoJson(fuzz::Scratch() / "map.geojson", plan.map);
    const OccupancyGrid grid = RasteriseMap(plan.map, 0.25);
    WriteOccupancyGrid(fuzz::Scratch() / "grid.yaml", grid);
  });
  return 0;
}
