#include "app/map_exports.h"

#include <cstdio>

#include "core/common/error.h"
#include "core/io/map_export.h"

namespace roomslam::app {

namespace fs = std::filesystem;

std::vector<std::pair<fs::path, std::string>> MapExports::FilesWithFlags() const {
  std::vector<std::pair<fs::path, std::string>> files;
  if (!cloud.empty()) files.emplace_back(cloud, "--cloud");
  if (!grid.empty()) {
    files.emplace_back(grid, "--grid");
    files.emplace_back(fs::path(grid).replace_extension(".pgm"), "--grid (its PGM)");
  }
  if (!geojson.empty()) files.emplace_back(geojson, "--geojson");
  return files;
}

std::vector<fs::path> MapExports::Files() const {
  std::vector<fs::path> files;
  for (const auto& [file, flag] : FilesWithFlags()) files.push_back(file);
  return files;
}

void MapExports::Check() const {
  if (!cloud.empty()) CheckPointCloudPath(cloud, "--cloud");
  if (!grid.empty()) CheckOccupancyGridPath(grid);
  CheckGridResolution(grid_resolution);
  if (cloud_options.frame_step < 1) throw InputError("--cloud-every", 0, "must be >= 1");
}

void AddExportFlags(CLI::App* command, MapExports* exports) {
  command->add_option("--cloud", exports->cloud,
                      "write the map's point cloud (FILE.ply or FILE.pcd): the depth images placed with the "
                      "final trajectory, one point per 2 cm voxel");
  command->add_option("--cloud-every", exports->cloud_options.frame_step, "the cloud from every N-th frame")
      ->capture_default_str();
  command->add_option("--grid", exports->grid,
                      "write an occupancy grid for ROS map_server (FILE.yaml and FILE.pgm): walls occupied, rooms "
                      "free, the rest unknown");
  command->add_option("--grid-resolution", exports->grid_resolution, "the grid's cell size, metres")
      ->capture_default_str();
  command->add_option("--geojson", exports->geojson, "write rooms, walls and objects as GeoJSON features");
}

void WriteMapExports(const MapExports& exports, const MapSnapshot& map, const std::function<CloudPoints()>& cloud,
                     const std::function<fs::path(const fs::path&)>& place) {
  auto target = [&](const fs::path& path) {
    const fs::path where = place(path);
    if (where.has_parent_path()) fs::create_directories(where.parent_path());
    return where;
  };
  if (!exports.geojson.empty()) WriteGeoJson(target(exports.geojson), map);
  if (!exports.grid.empty()) {
    const OccupancyGrid grid = RasteriseMap(map, exports.grid_resolution);
    WriteOccupancyGrid(target(exports.grid), grid);
  }
  if (!exports.cloud.empty()) {
    const CloudPoints points = cloud();
    WritePointCloud(target(exports.cloud), points, "--cloud");
  }
}

}  // namespace roomslam::app
