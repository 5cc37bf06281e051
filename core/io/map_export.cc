#include "core/io/map_export.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/polygon.h"

namespace roomslam {
namespace {

using Json = nlohmann::json;

Json Point(const Eigen::Vector2d& p) { return Json::array({p.x(), p.y()}); }

double SignedArea(const std::array<Eigen::Vector2d, 4>& polygon) {
  double twice = 0.0;
  for (int i = 0, j = 3; i < 4; j = i++) twice += polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
  return 0.5 * twice;
}

// What stands of a room's wall k: its seen pieces, or (a virtual wall, or a real one with none
// kept) the side it closes.
std::vector<WallPiece> SeenOrSide(const RoomSnapshot& room, int k) {
  const WallSnapshot& wall = room.walls[k];
  if (wall.real && !wall.seen.empty()) return wall.seen;
  return {{room.polygon[(k + 3) % 4], room.polygon[k]}};
}

// What stands of a free wall: its seen pieces, or the whole stretch seen.
std::vector<WallPiece> SeenOrWhole(const FreeWallSnapshot& wall) {
  if (!wall.seen.empty()) return wall.seen;
  return {{wall.from, wall.to}};
}

// One wall of the map: where it was seen, or the side it closes.
struct WallFeature {
  const WallSnapshot* wall = nullptr;
  std::vector<int> rooms;
  std::vector<WallPiece> lines;
};

// Every wall once, with the rooms it bounds and what is drawn of it: its seen pieces, or (for a
// virtual wall, or a real one with none kept) the first side it closes.
std::vector<WallFeature> CollectWalls(const MapSnapshot& map) {
  std::map<int, WallFeature> walls;
  std::vector<int> order;
  for (const RoomSnapshot& room : map.rooms) {
    for (int k = 0; k < 4; ++k) {
      const WallSnapshot& wall = room.walls[k];
      auto [it, inserted] = walls.try_emplace(wall.id);
      WallFeature& feature = it->second;
      if (inserted) order.push_back(wall.id);
      // A wall real in one room and virtual in the other is described by the real one.
      if (!feature.wall || (wall.real && !feature.wall->real)) {
        feature.wall = &wall;
        feature.lines = SeenOrSide(room, k);
      }
      if (std::find(feature.rooms.begin(), feature.rooms.end(), room.id) == feature.rooms.end()) {
        feature.rooms.push_back(room.id);
      }
    }
  }
  std::vector<WallFeature> list;
  for (const int id : order) list.push_back(walls[id]);
  return list;
}

Json MultiLine(const std::vector<WallPiece>& pieces) {
  Json lines = Json::array();
  for (const WallPiece& piece : pieces) lines.push_back({Point(piece[0]), Point(piece[1])});
  return {{"type", "MultiLineString"}, {"coordinates", lines}};
}

Json Feature(Json geometry, Json properties) {
  return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

// What the grid marks occupied: the real walls' seen pieces, or their sides.
std::vector<WallPiece> OccupiedSegments(const MapSnapshot& map) {
  std::vector<WallPiece> segments;
  for (const RoomSnapshot& room : map.rooms) {
    for (int k = 0; k < 4; ++k) {
      if (!room.walls[k].real) continue;
      const std::vector<WallPiece> pieces = SeenOrSide(room, k);
      segments.insert(segments.end(), pieces.begin(), pieces.end());
    }
  }
  for (const FreeWallSnapshot& wall : map.free_walls) {
    const std::vector<WallPiece> pieces = SeenOrWhole(wall);
    segments.insert(segments.end(), pieces.begin(), pieces.end());
  }
  return segments;
}

void AppendBytes(std::string* out, const void* data, std::size_t size) {
  out->append(static_cast<const char*>(data), size);
}

std::string PlyBytes(const CloudPoints& cloud) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment roomslam map cloud, metres, map frame\n";
  out += "element vertex " + std::to_string(cloud.xyz.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  out.reserve(out.size() + 15 * cloud.xyz.size());
  for (std::size_t i = 0; i < cloud.xyz.size(); ++i) {
    AppendBytes(&out, cloud.xyz[i].data(), 3 * sizeof(float));
    AppendBytes(&out, cloud.rgb[i].data(), 3);
  }
  return out;
}

std::string PcdBytes(const CloudPoints& cloud) {
  const std::string n = std::to_string(cloud.xyz.size());
  std::string out = "# .PCD v0.7 - Point Cloud Data file format (roomslam map cloud, metres, map frame)\n";
  out += "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n";
  out += "WIDTH " + n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA binary\n";
  out.reserve(out.size() + 16 * cloud.xyz.size());
  for (std::size_t i = 0; i < cloud.xyz.size(); ++i) {
    AppendBytes(&out, cloud.xyz[i].data(), 3 * sizeof(float));
    // PCL's packing: 0x00RRGGBB in the four bytes of a float field.
    const std::uint32_t rgb = (std::uint32_t{cloud.rgb[i][0]} << 16) | (std::uint32_t{cloud.rgb[i][1]} << 8) |
                              std::uint32_t{cloud.rgb[i][2]};
    AppendBytes(&out, &rgb, sizeof(rgb));
  }
  return out;
}

}  // namespace

std::string MapToGeoJson(const MapSnapshot& map) {
  Json features = Json::array();
  for (const RoomSnapshot& room : map.rooms) {
    // RFC 7946: the exterior ring counter-clockwise, its first point repeated at its end.
    std::array<Eigen::Vector2d, 4> polygon = room.polygon;
    if (SignedArea(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
    Json ring = Json::array();
    for (const auto& p : polygon) ring.push_back(Point(p));
    ring.push_back(Point(polygon[0]));
    Json walls = Json::array();
    for (const WallSnapshot& wall : room.walls) walls.push_back(wall.id);
    features.push_back(Feature({{"type", "Polygon"}, {"coordinates", Json::array({ring})}},
                               {{"kind", "room"},
                                {"id", room.id},
                                {"part", room.part},
                                {"corridor", room.corridor},
                                {"current", room.id == map.current_room},
                                {"area_m2", std::fabs(SignedArea(room.polygon))},
                                {"walls", walls}}));
  }
  for (const WallFeature& w : CollectWalls(map)) {
    features.push_back(Feature(MultiLine(w.lines), {{"kind", "wall"},
                                                    {"id", w.wall->id},
                                                    {"real", w.wall->real},
                                                    {"free", false},
                                                    {"seen", w.wall->real && !w.wall->seen.empty()},
                                                    {"rho", w.wall->rho},
                                                    {"theta", w.wall->theta},
                                                    {"rooms", w.rooms}}));
  }
  for (const FreeWallSnapshot& w : map.free_walls) {
    features.push_back(Feature(MultiLine(SeenOrWhole(w)),
                               {{"kind", "wall"},
                                {"id", w.id},
                                {"real", true},
                                {"free", true},
                                {"seen", !w.seen.empty()},
                                {"rho", w.rho},
                                {"theta", w.theta},
                                {"rooms", Json::array({w.room})}}));
  }
  for (const ObjectSnapshot& o : map.objects) {
    features.push_back(Feature({{"type", "Point"}, {"coordinates", Point(o.position)}},
                               {{"kind", "object"},
                                {"id", o.id},
                                {"class", o.class_name},
                                {"room", o.room},
                                {"observations", o.observations}}));
  }
  const Json collection = {{"type", "FeatureCollection"},
                           {"name", "roomslam map"},
                           {"crs_note", "coordinates are metres in the map frame (x, y), not longitude and latitude"},
                           {"method", map.method},
                           {"partial", map.partial},
                           {"features", features}};
  return collection.dump(1) + "\n";
}

void WriteGeoJson(const std::filesystem::path& path, const MapSnapshot& map) {
  WriteFileAtomically(path, MapToGeoJson(map));
}

Eigen::Vector2i OccupancyGrid::CellOf(const Eigen::Vector2d& point) const {
  const Eigen::Vector2d local = (point - origin) / resolution;
  return {static_cast<int>(std::floor(local.x())), height - 1 - static_cast<int>(std::floor(local.y()))};
}

void CheckPointCloudPath(const std::filesystem::path& path, const std::string& what) {
  if (path.extension() != ".ply" && path.extension() != ".pcd") {
    throw InputError(what, 0, "'" + path.string() + "': the cloud is written as .ply or .pcd");
  }
}

void CheckOccupancyGridPath(const std::filesystem::path& yaml) {
  if (yaml.extension() != ".yaml" && yaml.extension() != ".yml") {
    throw InputError("--grid", 0,
                     "'" + yaml.string() + "': names the map_server YAML file (FILE.yaml); the PGM is written beside it");
  }
}

void CheckGridResolution(double resolution) {
  if (!(resolution >= 0.005 && resolution <= 10.0)) {
    throw InputError("--grid-resolution", 0, "must be between 0.005 and 10 m");
  }
}

OccupancyGrid RasteriseMap(const MapSnapshot& map, double resolution, double margin_m) {
  CheckGridResolution(resolution);
  const std::vector<WallPiece> walls = OccupiedSegments(map);
  // The extent: the walls and objects; room corners kept within 5 m of them (a corner of nearly
  // parallel walls may lie far away).
  Eigen::Vector2d low = Eigen::Vector2d::Constant(1e18), high = -low;
  auto add = [&](const Eigen::Vector2d& p) { low = low.cwiseMin(p), high = high.cwiseMax(p); };
  for (const WallPiece& w : walls) add(w[0]), add(w[1]);
  for (const ObjectSnapshot& o : map.objects) add(o.position);
  const bool anchored = low.x() <= high.x();
  for (const RoomSnapshot& room : map.rooms) {
    for (const auto& p : room.polygon) {
      add(anchored ? Eigen::Vector2d(p.cwiseMax((low.array() - 5.0).matrix()).cwiseMin((high.array() + 5.0).matrix())) : p);
    }
  }
  if (low.x() > high.x()) low = Eigen::Vector2d::Zero(), high = Eigen::Vector2d::Zero();
  OccupancyGrid grid;
  grid.resolution = resolution;
  grid.origin = low - Eigen::Vector2d::Constant(margin_m);
  const Eigen::Vector2d size = (high - low + Eigen::Vector2d::Constant(2.0 * margin_m)) / resolution;
  if (size.x() * size.y() > 2e8) {
    throw InputError("--grid", 0, "the grid would have more than 200 million cells: choose a coarser resolution");
  }
  grid.width = std::max(1, static_cast<int>(std::ceil(size.x() - 1e-6)));
  grid.height = std::max(1, static_cast<int>(std::ceil(size.y() - 1e-6)));
  grid.cells.assign(static_cast<std::size_t>(grid.width) * grid.height, OccupancyGrid::kUnknown);
  const auto centre = [&](int column, int row) {
    return Eigen::Vector2d(grid.origin + resolution * Eigen::Vector2d(column + 0.5, grid.height - 1 - row + 0.5));
  };
  const auto cell = [&](int column, int row) -> std::uint8_t& {
    return grid.cells[static_cast<std::size_t>(row) * grid.width + column];
  };
  // A room: row by row, the cells whose centres lie inside it by the even-odd rule, found from
  // where the row's centre line crosses the sides, so that the cost is the rows and the cells
  // filled, not the box around a long sliver.
  for (const RoomSnapshot& room : map.rooms) {
    const auto& q = room.polygon;
    double low_y = q[0].y(), high_y = q[0].y();
    for (const auto& p : q) low_y = std::min(low_y, p.y()), high_y = std::max(high_y, p.y());
    const int first_row = std::max(0, grid.CellOf(Eigen::Vector2d(0.0, high_y)).y());
    const int last_row = std::min(grid.height - 1, grid.CellOf(Eigen::Vector2d(0.0, low_y)).y());
    for (int row = first_row; row <= last_row; ++row) {
      const double y = centre(0, row).y();
      std::vector<double> crossings;
      for (int i = 0, j = 3; i < 4; j = i++) {
        if ((q[i].y() > y) != (q[j].y() > y)) {
          crossings.push_back((q[j].x() - q[i].x()) * (y - q[i].y()) / (q[j].y() - q[i].y()) + q[i].x());
        }
      }
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
        // Inside: centres x with crossings[k] <= x < crossings[k + 1] (an odd number of crossings
        // to their right). The columns found by division, one either side, then tested exactly.
        const auto column_near = [&](double x) { return static_cast<int>(std::floor((x - grid.origin.x()) / resolution)); };
        const int from = std::max(0, column_near(crossings[k]) - 1);
        const int to = std::min(grid.width - 1, column_near(crossings[k + 1]) + 1);
        for (int column = from; column <= to; ++column) {
          const double x = centre(column, row).x();
          if (crossings[k] <= x && x < crossings[k + 1]) cell(column, row) = OccupancyGrid::kFree;
        }
      }
    }
  }
  // Walls a cell thick at least, about 10 cm: every cell whose centre lies within half the
  // thickness of the wall, found around points a cell apart along it (each such centre lies within
  // half the thickness and half a cell of one of them, so within `reach` cells of its cell), so
  // that a long diagonal wall costs its length, not its box.
  const double half_thickness = std::max(0.05, 0.75 * resolution);  // every cell the line crosses
  const int reach = static_cast<int>(std::ceil((half_thickness + resolution) / resolution));
  for (const WallPiece& w : walls) {
    const double length = (w[1] - w[0]).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / resolution)));
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2i at = grid.CellOf(w[0] + (w[1] - w[0]) * (static_cast<double>(k) / steps));
      for (int row = std::max(0, at.y() - reach); row <= std::min(grid.height - 1, at.y() + reach); ++row) {
        for (int column = std::max(0, at.x() - reach); column <= std::min(grid.width - 1, at.x() + reach); ++column) {
          if (SegmentDistance(centre(column, row), w[0], w[1]) <= half_thickness) cell(column, row) = OccupancyGrid::kOccupied;
        }
      }
    }
  }
  return grid;
}

void WriteOccupancyGrid(const std::filesystem::path& yaml, const OccupancyGrid& grid) {
  CheckOccupancyGridPath(yaml);
  std::filesystem::path pgm = yaml;
  pgm.replace_extension(".pgm");
  std::string image = "P5\n# roomslam occupancy grid\n" + std::to_string(grid.width) + " " +
                      std::to_string(grid.height) + "\n255\n";
  AppendBytes(&image, grid.cells.data(), grid.cells.size());
  char text[512];
  std::snprintf(text, sizeof(text),
                "image: %s\nresolution: %.6f\norigin: [%.6f, %.6f, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
                "free_thresh: 0.196\n",
                pgm.filename().c_str(), grid.resolution, grid.origin.x(), grid.origin.y());
  // The image first: a YAML file is never there without the image it names.
  WriteFileAtomically(pgm, image);
  WriteFileAtomically(yaml, text);
}

void WritePointCloud(const std::filesystem::path& path, const CloudPoints& cloud, const std::string& what) {
  static_assert(std::endian::native == std::endian::little, "PLY and PCD are written little endian");
  CheckPointCloudPath(path, what);
  WriteFileAtomically(path, path.extension() == ".ply" ? PlyBytes(cloud) : PcdBytes(cloud));
}

}  // namespace roomslam
