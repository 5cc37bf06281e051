#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/pipeline/map_cloud.h"
#include "core/types/map_snapshot.h"
#include "core/types/measurements.h"

namespace roomslam::app {

// The exports that `run` and `export` write (docs/formats.md, "Exports").
struct MapExports {
  std::filesystem::path cloud;    // .ply or .pcd
  std::filesystem::path grid;     // map_server YAML; the PGM goes beside it
  std::filesystem::path geojson;
  double grid_resolution = 0.05;  // metres a cell
  MapCloudOptions cloud_options;

  // Every file they write (the grid's YAML and PGM both), with the flag that asks for it.
  std::vector<std::pair<std::filesystem::path, std::string>> FilesWithFlags() const;
  std::vector<std::filesystem::path> Files() const;
  // Throws InputError for a bad extension or resolution, before any work is done.
  void Check() const;
};

void AddExportFlags(CLI::App* command, MapExports* exports);

// Writes what was asked for. `cloud` builds the point cloud (only called for --cloud); `place`
// gives where a requested file is written (a staging folder's copy of it, for run's output set).
void WriteMapExports(const MapExports& exports, const MapSnapshot& map, const std::function<CloudPoints()>& cloud,
                     const std::function<std::filesystem::path(const std::filesystem::path&)>& place);

}  // namespace roomslam::app
