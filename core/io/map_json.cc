#include "core/io/map_json.h"

#include "core/common/atomic_file.h"
#include "core/io/json_util.h"

namespace roomslam {

using json_util::Json;
using json_util::JsonNode;

namespace {
constexpr char kFormat[] = "roomslam-map/1";
}

std::string MapToJson(const MapSnapshot& map) {
  Json rooms = Json::array();
  for (const RoomSnapshot& room : map.rooms) {
    Json walls = Json::array();
    for (const WallSnapshot& w : room.walls) {
      walls.push_back({{"id", w.id}, {"rho", w.rho}, {"theta", w.theta}, {"real", w.real}});
    }
    Json polygon = Json::array();
    for (const Eigen::Vector2d& p : room.polygon) polygon.push_back({p.x(), p.y()});
    rooms.push_back({{"id", room.id}, {"corridor", room.corridor}, {"walls", walls},
                     {"polygon", polygon}});
  }
  Json objects = Json::array();
  for (const ObjectSnapshot& o : map.objects) {
    objects.push_back({{"id", o.id},
                       {"class", o.class_name},
                       {"position", {o.position.x(), o.position.y()}},
                       {"room", o.room},
                       {"observations", o.observations}});
  }
  Json loops = Json::array();
  for (const LoopClosureSnapshot& l : map.loop_closures) {
    loops.push_back({{"frame", l.frame}, {"from_room", l.from_room}, {"to_room", l.to_room}});
  }
  const Json root = {{"format", kFormat},     {"method", map.method},
                     {"current_room", map.current_room}, {"rooms", rooms},
                     {"objects", objects},    {"loop_closures", loops}};
  return root.dump(2) + "\n";
}

void WriteMapJson(const std::filesystem::path& path, const MapSnapshot& map) {
  WriteFileAtomically(path, MapToJson(map));
}

MapSnapshot ReadMapJson(const std::filesystem::path& path) {
  const JsonNode root = JsonNode::ParseFile(path);
  if (!root.IsObject()) root.Fail("expected a JSON object");
  if (root["format"].String() != kFormat) {
    root["format"].Fail(std::string("expected \"") + kFormat + "\"");
  }
  MapSnapshot map;
  if (const auto method = root.Find("method")) map.method = method->String();
  if (const auto current = root.Find("current_room")) map.current_room = current->Integer();
  const JsonNode rooms = root["rooms"];
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    const JsonNode node = rooms.at(i);
    RoomSnapshot room;
    room.id = node["id"].Integer();
    room.corridor = node.BoolOr("corridor", false);
    const JsonNode walls = node["walls"], polygon = node["polygon"];
    if (walls.size() != 4) walls.Fail("a room has exactly 4 walls");
    if (polygon.size() != 4) polygon.Fail("a room has exactly 4 corners");
    for (std::size_t k = 0; k < 4; ++k) {
      const JsonNode w = walls.at(k);
      room.walls[k] = {w["id"].Integer(), w["rho"].Number(), w["theta"].Number(), w["real"].Bool()};
      room.polygon[k] = polygon.at(k).Vector2();
    }
    map.rooms.push_back(room);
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
  if (const auto loops = root.Find("loop_closures")) {
    for (std::size_t i = 0; i < loops->size(); ++i) {
      const JsonNode node = loops->at(i);
      map.loop_closures.push_back(
          {node["frame"].Integer(), node["from_room"].Integer(), node["to_room"].Integer()});
    }
  }
  return map;
}

}  // namespace roomslam
