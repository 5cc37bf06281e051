#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/types/map_snapshot.h"
#include "core/types/measurements.h"

namespace roomslam {

// The map in formats other tools open (docs/formats.md, "Exports"). Every writer replaces its
// file atomically.

// GeoJSON (RFC 7946) FeatureCollection: one Polygon feature per room part, one LineString per
// real wall (its seen pieces as a MultiLineString, or the room side where none were kept), one
// Point per object. Coordinates are metres in the map frame, not longitude and latitude: the
// collection says so in its "crs_note" member and a GIS opens it in a local projection.
std::string MapToGeoJson(const MapSnapshot& map);
void WriteGeoJson(const std::filesystem::path& path, const MapSnapshot& map);

// An occupancy grid as ROS's map_server reads it: cells of `resolution` metres, row 0 the
// grid's top (largest y), `origin` the map-frame position of the bottom left cell's corner.
struct OccupancyGrid {
  static constexpr std::uint8_t kOccupied = 0, kFree = 254, kUnknown = 205;
  int width = 0, height = 0;
  double resolution = 0.05;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  std::vector<std::uint8_t> cells;  // PGM grey levels, row-major from the top row
  std::uint8_t at(int column, int row) const { return cells[static_cast<std::size_t>(row) * width + column]; }
  // The cell holding a map-frame point (column, row), which may lie outside the grid.
  Eigen::Vector2i CellOf(const Eigen::Vector2d& point) const;
};

// Rooms free, the seen pieces of real walls (free walls included) occupied, the rest unknown;
// doorways, the gaps between a wall's pieces, stay free. A wall with no seen pieces is drawn
// along its whole side. A margin of `margin_m` of unknown cells surrounds the map.
OccupancyGrid RasteriseMap(const MapSnapshot& map, double resolution = 0.05, double margin_m = 0.5);

// FILE.yaml and the PGM it names (FILE.pgm beside it), map_server's format: image, resolution,
// origin [x, y, yaw], negate 0, occupied_thresh 0.65, free_thresh 0.196.
void WriteOccupancyGrid(const std::filesystem::path& yaml, const OccupancyGrid& grid);

// The checks the writers below make of their arguments, for a caller to make before any work:
// each throws the InputError the writer would.
void CheckPointCloudPath(const std::filesystem::path& path, const std::string& what);
void CheckOccupancyGridPath(const std::filesystem::path& yaml);
void CheckGridResolution(double resolution);

// A point cloud as PLY (binary little endian, float x y z, uchar red green blue) or PCD (binary,
// x y z and rgb packed as PCL does), chosen by the extension; another extension is an InputError
// naming `what` (the flag).
void WritePointCloud(const std::filesystem::path& path, const CloudPoints& cloud, const std::string& what);

}  // namespace roomslam
