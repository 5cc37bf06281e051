#include "core/io/map_json.h"

#include "core/common/atomic_file.h"
#include "core/common/input_file.h"
#include "core/io/internal/map_json_value.h"
#include "core/io/json_util.h"
#include "core/io/text_table.h"

namespace roomslam {

using json_util::Json;
using json_util::JsonNode;

namespace {
constexpr char kFormat[] = "roomslam-map/1";

// A wall's seen pieces: [[x0, y0, x1, y1], ...].
Json PiecesJson(const std::vector<WallPiece>& pieces) {
  Json list = Json::array();
  for (const WallPiece& p : pieces) list.push_back({p[0].x(), p[0].y(), p[1].x(), p[1].y()});
  return list;
}

// A wall's line, x cos(theta) + y sin(theta) = rho: rho a distance within the bound of every
// position, theta an angle within the bound of every angle read (docs/formats.md).
double Rho(const JsonNode& wall) { return wall["rho"].NumberIn(-kMaxPositionM, kMaxPositionM); }
double Theta(const JsonNode& wall) { return wall["theta"].NumberIn(-kMaxAngleRad, kMaxAngleRad); }

std::vector<WallPiece> ReadPieces(const JsonNode& wall) {
  std::vector<WallPiece> pieces;
  const auto list = wall.Find("seen");
  if (!list) return pieces;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const JsonNode piece = list->at(i);
    if (piece.size() != 4) piece.Fail("a seen piece is [x0, y0, x1, y1]");
    const auto coordinate = [&](std::size_t k) { return piece.at(k).NumberIn(-kMaxPositionM, kMaxPositionM); };
    pieces.push_back({Eigen::Vector2d(coordinate(0), coordinate(1)), Eigen::Vector2d(coordinate(2), coordinate(3))});
  }
  return pieces;
}
}  // namespace

Json MapToJsonValue(const MapSnapshot& map) {
  Json rooms = Json::array();
  for (const RoomSnapshot& room : map.rooms) {
    Json walls = Json::array();
    for (const WallSnapshot& w : room.walls) {
      Json wall = {{"id", w.id}, {"rho", w.rho}, {"theta", w.theta}, {"real", w.real}};
      if (w.real) wall["seen"] = PiecesJson(w.seen);
      walls.push_back(wall);
    }
    Json polygon = Json::array();
    for (const Eigen::Vector2d& p : room.polygon) polygon.push_back({p.x(), p.y()});
    rooms.push_back({{"id", room.id}, {"part", room.part}, {"corridor", room.corridor}, {"walls", walls},
                     {"polygon", polygon}});
  }
  Json free_walls = Json::array();
  for (const FreeWallSnapshot& w : map.free_walls) {
    free_walls.push_back({{"id", w.id}, {"room", w.room}, {"rho", w.rho}, {"theta", w.theta},
                          {"from", {w.from.x(), w.from.y()}}, {"to", {w.to.x(), w.to.y()}},
                          {"seen", PiecesJson(w.seen)}});
  }
  Json objects = Json::array();
  for (const ObjectSnapshot& o : map.objects) {
    objects.push_back({{"id", o.id},
                       {"class", o.class_name},
                       {"position", {o.position.x(), o.position.y()}},
                       {"room", o.room},
                       {"observations", o.observations}});
  }
  const auto loops_json = [](const std::vector<LoopClosureSnapshot>& list) {
    Json loops = Json::array();
    for (const LoopClosureSnapshot& l : list) {
      loops.push_back({{"frame", l.frame}, {"from_room", l.from_room}, {"to_room", l.to_room},
                       {"chi2", l.chi2}, {"dof", l.dof}, {"bound", l.bound}});
    }
    return loops;
  };
  Json root = {{"format", kFormat},     {"method", map.method},
                     {"current_room", map.current_room}, {"rooms", rooms},
                     {"free_walls", free_walls}, {"objects", objects},
                     {"loop_closures", loops_json(map.loop_closures)},
                     {"rejected_loops", loops_json(map.rejected_loops)},
                     {"partial", map.partial}};
  if (!map.source_sequence.empty()) {
    root["source"] = {{"sequence", map.source_sequence}, {"trajectory_frame", map.source_trajectory_frame}};
  }
  return root;
}

std::string MapToJson(const MapSnapshot& map) { return MapToJsonValue(map).dump(2) + "\n"; }

void WriteMapJson(const std::filesystem::path& path, const MapSnapshot& map) {
  WriteFileAtomically(path, MapToJson(map));
}

MapSnapshot ReadMapJson(const std::filesystem::path& path) { return MapFromJsonNode(JsonNode::ParseFile(path, kMaxMapFileBytes)); }

MapSnapshot MapFromJsonNode(const JsonNode& root) {
  if (!root.IsObject()) root.Fail("expected a JSON object");
  if (root["format"].String() != kFormat) {
    root["format"].Fail(std::string("expected \"") + kFormat + "\"");
  }
  MapSnapshot map;
  if (const auto method = root.Find("method")) map.method = method->String();
  if (const auto current = root.Find("current_room")) map.current_room = current->Integer();
  map.partial = root.BoolOr("partial", false);
  if (const auto source = root.Find("source")) {
    map.source_sequence = (*source)["sequence"].String();
    map.source_trajectory_frame = (*source)["trajectory_frame"].String();
  }
  const JsonNode rooms = root["rooms"];
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    const JsonNode node = rooms.at(i);
    RoomSnapshot room;
    room.id = node["id"].Integer();
    if (const auto part = node.Find("part")) room.part = part->Integer();
    room.corridor = node.BoolOr("corridor", false);
    const JsonNode walls = node["walls"], polygon = node["polygon"];
    if (walls.size() != 4) walls.Fail("a room has exactly 4 walls");
    if (polygon.size() != 4) polygon.Fail("a room has exactly 4 corners");
    for (std::size_t k = 0; k < 4; ++k) {
      const JsonNode w = walls.at(k);
      room.walls[k] = {w["id"].Integer(), Rho(w), Theta(w), w["real"].Bool(), ReadPieces(w)};
      room.polygon[k] = polygon.at(k).Vector2();
    }
    map.rooms.push_back(room);
  }
  if (const auto free_walls = root.Find("free_walls")) {
    for (std::size_t i = 0; i < free_walls->size(); ++i) {
      const JsonNode node = free_walls->at(i);
      map.free_walls.push_back({node["id"].Integer(), node["room"].Integer(), Rho(node), Theta(node),
                                node["from"].Vector2(), node["to"].Vector2(), ReadPieces(node)});
    }
  }
  const JsonNode objects = root["objects"];
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const JsonNode node = objects.at(i);
    ObjectSnapshot o;
    o.id = node["id"].Integer();
    o.class_name = node["class"].String();
    o.position = node["position"].Vector2();
    o.room = node["room"].Integer();
    if (const auto observations = node.Find("observations")) o.observations = observations->Integer();
    map.objects.push_back(o);
  }
  for (const auto& [key, list] : {std::pair{"loop_closures", &map.loop_closures}, std::pair{"rejected_loops", &map.rejected_loops}}) {
    const auto loops = root.Find(key);
    if (!loops) continue;
    for (std::size_t i = 0; i < loops->size(); ++i) {
      const JsonNode node = loops->at(i);
      LoopClosureSnapshot l{node["frame"].Integer(), node["from_room"].Integer(), node["to_room"].Integer()};
      if (const auto chi2 = node.Find("chi2")) l.chi2 = chi2->Number();
      if (const auto dof = node.Find("dof")) l.dof = dof->Integer();
      if (const auto bound = node.Find("bound")) l.bound = bound->Number();
      list->push_back(l);
    }
  }
  return map;
}

}  // namespace roomslam
