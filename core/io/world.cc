#include "core/io/world.h"

#include <algorithm>

#include "core/common/error.h"
#include "core/common/input_file.h"
#include "core/common/object_class.h"
#include "core/io/json_util.h"
#include "core/io/text_table.h"

namespace roomslam {

using json_util::Json;
using json_util::JsonNode;

namespace {

constexpr char kFormat[] = "roomslam-world/1";
constexpr double kMaxSizeM = 1000.0;     // a wall's height, an object's extent

double PositiveAtMost(const JsonNode& node, double max) {
  const double value = node.PositiveNumber();
  if (value > max) node.Fail("expected at most " + Json(max).dump());
  return value;
}

WorldWall ParseWall(const JsonNode& node) {
  WorldWall wall;
  wall.from = node["from"].Vector2();
  wall.to = node["to"].Vector2();
  if ((wall.to - wall.from).norm() < 1e-6) node.Fail("a wall needs two distinct end points");
  if (const auto height = node.Find("height")) wall.height = PositiveAtMost(*height, kMaxSizeM);
  wall.glass = node.BoolOr("glass", false);
  return wall;
}

WorldObject ParseObject(const JsonNode& node) {
  WorldObject object;
  const JsonNode class_node = node["class"];
  object.class_name = class_node.String();
  object.clutter = node.BoolOr("clutter", false);
  if (!object.clutter && !IsKnownObjectClass(object.class_name)) {
    class_node.Fail("'" + object.class_name + "' is not a COCO class name (see coco.names; furniture of no "
                    "detector class is marked \"clutter\": true)");
  }
  object.position = node["position"].Vector2();
  const JsonNode size = node["size"];
  object.size = size.Vector3();
  if (object.size.minCoeff() <= 0.0 || object.size.maxCoeff() > kMaxSizeM) {
    size.Fail("expected positive width, depth and height of at most " + Json(kMaxSizeM).dump() + " m");
  }
  if (const auto yaw = node.Find("yaw")) object.yaw = yaw->NumberIn(-kMaxAngleRad, kMaxAngleRad);
  if (const auto detections = node.Find("detections")) {
    object.detected_frames = detections->Integer();
    if (*object.detected_frames < 0) detections->Fail("expected a count of frames, 0 or more");
  }
  return object;
}

WorldRoom ParseRoom(const JsonNode& node) {
  WorldRoom room;
  if (const auto name = node.Find("name")) room.name = name->String();
  const JsonNode polygon = node["polygon"];
  if (polygon.size() < 3) polygon.Fail("a room polygon needs at least 3 corners");
  for (std::size_t i = 0; i < polygon.size(); ++i) room.polygon.push_back(polygon.at(i).Vector2());
  return room;
}

Json Point(const Eigen::Vector2d& p) { return Json::array({p.x(), p.y()}); }

}  // namespace

double World::CeilingHeight() const {
  double height = 0.0;
  for (const WorldWall& wall : walls) height = std::max(height, wall.height);
  return height > 0.0 ? height : 2.5;
}

static World ParseWorldNode(const JsonNode& root) {
  if (!root.IsObject()) root.Fail("expected a JSON object");
  const std::string format = root["format"].String();
  if (format != kFormat) {
    root["format"].Fail("expected \"" + std::string(kFormat) + "\", got \"" + format + "\"");
  }
  World world;
  if (const auto name = root.Find("name")) world.name = name->String();
  const JsonNode walls = root["walls"];
  for (std::size_t i = 0; i < walls.size(); ++i) world.walls.push_back(ParseWall(walls.at(i)));
  if (const auto objects = root.Find("objects")) {
    for (std::size_t i = 0; i < objects->size(); ++i) {
      world.objects.push_back(ParseObject(objects->at(i)));
    }
  }
  if (const auto rooms = root.Find("rooms")) {
    for (std::size_t i = 0; i < rooms->size(); ++i) world.rooms.push_back(ParseRoom(rooms->at(i)));
  }
  const JsonNode path = root["path"];
  if (path.size() < 2) path.Fail("the path needs at least 2 waypoints");
  for (std::size_t i = 0; i < path.size(); ++i) {
    world.path.push_back(path.at(i).Vector2());
    if (i > 0 && (world.path[i] - world.path[i - 1]).norm() < 1e-6) {
      path.at(i).Fail("repeats the waypoint before it");
    }
  }
  return world;
}

World ParseWorld(const std::string& json_text, const std::string& file_label) {
  World world = ParseWorldNode(JsonNode::Parse(json_text, file_label));
  world.source = file_label;
  return world;
}

World LoadWorld(const std::filesystem::path& path) {
  World world = ParseWorldNode(JsonNode::ParseFile(path, kMaxWorldFileBytes));
  world.source = path.string();
  return world;
}

std::string WorldToJson(const World& world) {
  Json walls = Json::array();
  for (const WorldWall& w : world.walls) {
    walls.push_back({{"from", Point(w.from)}, {"to", Point(w.to)}, {"height", w.height},
                     {"glass", w.glass}});
  }
  Json objects = Json::array();
  for (const WorldObject& o : world.objects) {
    Json object = {{"class", o.class_name},
                   {"position", Point(o.position)},
                   {"size", {o.size.x(), o.size.y(), o.size.z()}},
                   {"yaw", o.yaw}};
    if (o.clutter) object["clutter"] = true;
    if (o.detected_frames) object["detections"] = *o.detected_frames;
    objects.push_back(object);
  }
  Json rooms = Json::array();
  for (const WorldRoom& r : world.rooms) {
    Json polygon = Json::array();
    for (const Eigen::Vector2d& p : r.polygon) polygon.push_back(Point(p));
    rooms.push_back({{"name", r.name}, {"polygon", polygon}});
  }
  Json path = Json::array();
  for (const Eigen::Vector2d& p : world.path) path.push_back(Point(p));
  const Json root = {{"format", kFormat}, {"name", world.name}, {"walls", walls},
                     {"objects", objects}, {"rooms", rooms},   {"path", path}};
  return root.dump(2) + "\n";
}

}  // namespace roomslam
