#include "core/slam/rooms.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace roomslam {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2;
// A side set aside is replaced by a free wall at most this far ahead of the robot and at most
// this far from parallel to it.
constexpr double kFreeWallAheadM = 3.0;

// A new virtual wall at distance `rho` from the robot, with robot-frame direction `theta`.
int AddVirtualWall(SlamMap* map, const Pose2& robot, double rho, double theta) {
  return map->AddWall(WallInWorldFrame({rho, theta}, robot), false);
}

// The position of a wall in a room's list, or -1.
int WallIndex(const Room& room, int wall) {
  for (int k = 0; k < 4; ++k) {
    if (room.walls[k] == wall) return k;
  }
  return -1;
}

// The known room the robot at `b` enters across real wall `wall`: one that contains b (within
// `margin`), preferring one on the far side of this very wall, then the most central; -1 if none.
int RoomEntered(const SlamMap& map, int current_room, int wall, const Eigen::Vector2d& b, double margin) {
  int best = -1;
  double best_score = -1e18;
  for (const Room& other : map.rooms) {
    if (other.id == current_room || other.merged_into >= 0) continue;
    const double inside = map.InsideMargin(other, b);
    if (inside < -margin) continue;
    const double score = inside + (WallIndex(other, wall) >= 0 ? 1e6 : 0.0);
    if (score > best_score) best_score = score, best = other.id;
  }
  return best;
}

// How far from `origin` along the unit direction `along` the nearest room already mapped (but
// `except`) begins that lies wholly ahead (a room beginning right at `origin`, to rounding,
// counts: 0) and reaches more than kAcrossM into the band from `low` to `high` across the
// direction (coordinates along its left normal); 1e18 if none.
double KnownRoomAhead(const SlamMap& map, int except, const Eigen::Vector2d& origin, const Eigen::Vector2d& along,
                      double low, double high) {
  constexpr double kAcrossM = 0.3, kRoundingM = 1e-9;
  const Eigen::Vector2d beside(-along.y(), along.x());
  double nearest = 1e18;
  for (const Room& other : map.rooms) {
    if (other.id == except || other.merged_into >= 0) continue;
    double near = 1e18, from = 1e18, to = -1e18;
    for (const Eigen::Vector2d& corner : map.Corners(other)) {
      const Eigen::Vector2d p = corner - origin;
      near = std::min(near, p.dot(along));
      from = std::min(from, p.dot(beside)), to = std::max(to, p.dot(beside));
    }
    if (near > -kRoundingM && from < high - kAcrossM && to > low + kAcrossM) {
      nearest = std::min(nearest, std::max(near, 0.0));
    }
  }
  return nearest;
}

// How far beyond a side of `room`, from `from` on its line along `outward`, a room already
// mapped (but `room`) begins that reaches across more than 0.3 m of the room's width there
// (KnownRoomAhead); 1e18 if none.
double KnownRoomBeyondSide(const SlamMap& map, const Room& room, const Eigen::Vector2d& from,
                           const Eigen::Vector2d& outward) {
  const Eigen::Vector2d beside(-outward.y(), outward.x());
  double low = 1e18, high = -1e18;
  for (const Eigen::Vector2d& corner : map.Corners(room)) {
    low = std::min(low, (corner - from).dot(beside)), high = std::max(high, (corner - from).dot(beside));
  }
  return KnownRoomAhead(map, room.id, from, outward, low, high);
}

// Not in the paper: the new room's sides lie at `distance[l]` from the robot along robot-frame
// directions axis + l * 90 degrees; each made-up side (`stop[l]`) is brought in to where a known
// room begins across the new room's width (KnownRoomAhead), so that a side the robot has not
// seen does not reach into a room already mapped (a bath entered beside a hall, the wall between
// them not yet seen). A room that holds the robot does not stop a side.
void StopAtKnownRooms(const SlamMap& map, const Pose2& robot, double axis, const std::array<bool, 4>& stop,
                      std::array<double, 4>* distance) {
  const std::array<double, 4> across = *distance;  // the width, as the room was made
  for (int l = 0; l < 4; ++l) {
    if (!stop[l]) continue;
    const double along_theta = robot.theta() + axis + l * kHalfPi;
    const Eigen::Vector2d along(std::cos(along_theta), std::sin(along_theta));
    // Across it, side l + 1 lies to the left, side l + 3 to the right.
    const double right = -across[(l + 3) % 4], left = across[(l + 1) % 4];
    (*distance)[l] = std::min((*distance)[l], KnownRoomAhead(map, -1, robot.translation(), along, right, left));
  }
}

}  // namespace

int CreateRoom(SlamMap* map, const Pose2& robot, int real_wall, const RoomOptions& options) {
  const WallLine seen = WallInRobotFrame(map->walls[real_wall].line, robot).Canonical();
  const double rho = std::max(options.min_virtual_distance_m, seen.rho);
  // How far the wall's direction is off the nearest dominant direction (signed, mod 90 degrees).
  const std::optional<double> dominant = map->DominantDirection();
  const double off = dominant ? 0.25 * WrapAngle(4.0 * (seen.theta + robot.theta() - *dominant)) : 0.0;
  std::array<int, 4> walls{real_wall, -1, -1, -1};
  std::array<double, 4> distance{seen.rho, rho, rho, rho};
  const std::array<bool, 4> made_up{false, true, true, true};
  if (std::fabs(off) <= options.off_axis_deg * kDegree) {
    StopAtKnownRooms(*map, robot, seen.theta, made_up, &distance);
    for (int l = 1; l <= 3; ++l) walls[l] = AddVirtualWall(map, robot, distance[l], seen.theta + l * kHalfPi);
    return map->AddRoom(walls);
  }
  const double axis = seen.theta - off;  // the dominant direction nearest the wall's normal
  StopAtKnownRooms(*map, robot, axis, made_up, &distance);
  walls[0] = AddVirtualWall(map, robot, seen.rho, axis);
  for (int l = 1; l <= 3; ++l) walls[l] = AddVirtualWall(map, robot, distance[l], axis + l * kHalfPi);
  const int room = map->AddRoom(walls);
  map->rooms[room].free_walls.push_back(real_wall);
  return room;
}

int CreateVirtualRoom(SlamMap* map, const Pose2& robot, const RoomOptions& options) {
  // Along the map's dominant directions once it has walls, else the robot's.
  const std::optional<double> dominant = map->DominantDirection();
  const double axis = dominant ? *dominant - robot.theta() : 0.0;
  std::array<int, 4> walls{};
  const double d = options.min_virtual_distance_m;
  std::array<double, 4> distance{d, d, d, d};
  StopAtKnownRooms(*map, robot, axis, {true, true, true, true}, &distance);
  for (int l = 0; l < 4; ++l) walls[l] = AddVirtualWall(map, robot, distance[l], axis + l * kHalfPi);
  return map->AddRoom(walls);
}

RoomChange DetectRoom(SlamMap* map, int current_room, const Pose2& previous, const Pose2& pose,
                      const RoomOptions& options) {
  RoomChange change;
  change.room = current_room;
  const Eigen::Vector2d a = previous.translation(), b = pose.translation();
  Room& room = map->rooms[current_room];
  for (int k = 0; k < 4; ++k) {
    Wall& wall = map->walls[room.walls[k]];
    const double inward_b = map->InwardDistance(room, k, b);  // negative: b is outside
    // A correction from the back-end can carry the robot past a virtual wall between two frames
    // without the step between them crossing it: beyond a virtual wall is outside all the same.
    const bool crosses = SegmentCrosses(wall.line, a, b);
    if (wall.real && options.leave_when_outside) {
      // In a room is inside its outline: the robot leaves once it ends a step beyond the wall,
      // by crossing it or by being carried or having entered past it by more than the margin.
      if (inward_b >= 0.0 || (!crosses && -inward_b <= options.outside_margin_m)) continue;
    } else if (!crosses && (wall.real || inward_b >= 0.0)) {
      continue;
    }
    change.crossed_wall = wall.id;
    const int entered = wall.real ? RoomEntered(*map, current_room, wall.id, b, options.outside_margin_m) : -1;
    // A wall that another room has for a side, the robot crossing it into that room, is the
    // boundary between the two, however open (a corridor's end opening into another corridor).
    const bool between_rooms = entered >= 0 && WallIndex(map->rooms[entered], wall.id) >= 0;
    if (wall.real && !between_rooms) {
      const double da = wall.line.SignedDistance(a), db = wall.line.SignedDistance(b);
      // Where the step crossed the line, or, when it began beyond it, where b stands on it.
      const Eigen::Vector2d crossing = crosses ? Eigen::Vector2d(a + (b - a) * (da / (da - db)))
                                               : Eigen::Vector2d(b - db * wall.line.normal());
      if (wall.BeyondSeen(crossing) > options.doorway_m && wall.OpenSpan(crossing) > options.open_span_m) {
        // Not the room's boundary here (the camera saw through the line over more than a
        // doorway's width): the wall stays in the room as a free wall. The side becomes the
        // nearest free wall parallel to it just ahead of the robot (the wall behind a
        // cupboard's face that was taken for it), else a virtual wall parallel to it,
        // virtual_push_m beyond the robot.
        const Eigen::Vector2d outward = std::copysign(1.0, db) * wall.line.normal();
        std::optional<int> ahead;
        double nearest = kFreeWallAheadM;
        for (const int id : room.free_walls) {
          const Wall& free = map->walls[id];
          const double facing = free.line.normal().dot(outward);
          if (!free.real || std::fabs(facing) < std::cos(kParallelRad)) continue;
          const double distance = -free.line.SignedDistance(b) / facing;  // from b along outward
          if (distance > 0.0 && distance < nearest) nearest = distance, ahead = id;
        }
        room.free_walls.push_back(wall.id);
        if (ahead) {
          std::erase(room.free_walls, *ahead);
          room.walls[k] = *ahead;
        } else {
          const WallLine pushed{wall.line.rho + db + std::copysign(options.virtual_push_m, db), wall.line.theta};
          room.walls[k] = map->AddWall(pushed, false);
        }
        change.kind = RoomChange::Kind::kSetAsideWall;
        return change;
      }
    }
    if (!wall.real && options.enter_through_virtual_sides) {
      // A virtual side stands for space nobody has mapped: beyond it, inside a known room's
      // outline, the robot is in that room, and the side is not pushed over it.
      const int known = RoomEntered(*map, current_room, wall.id, b, 0.0);
      if (known >= 0) {
        change.kind = RoomChange::Kind::kEnteredKnownRoom;
        change.room = known;
        return change;
      }
    }
    if (!wall.real) {
      // Push the virtual wall outward, far enough that the robot is inside again.
      double shift = std::max(options.virtual_push_m, -inward_b + options.virtual_push_m);
      const double side = inward_b / wall.line.SignedDistance(b);  // +1 or -1: which side is in
      if (options.enter_through_virtual_sides) {  // ...but not over a known room beyond it
        const Eigen::Vector2d on_line = b - wall.line.SignedDistance(b) * wall.line.normal();
        shift = std::min(shift, KnownRoomBeyondSide(*map, room, on_line, -side * wall.line.normal()));
      }
      wall.line.rho -= side * shift;
      change.kind = RoomChange::Kind::kPushedVirtualWall;
      return change;
    }
    // Leaving across a real wall: into the known room entered, else a new room.
    if (entered >= 0) {
      change.kind = RoomChange::Kind::kEnteredKnownRoom;
      change.room = entered;
    } else {
      change.kind = RoomChange::Kind::kCreatedRoom;
      change.room = CreateRoom(map, pose, wall.id, options);
    }
    return change;
  }
  return change;
}

namespace {

bool MeasuredBefore(const std::vector<int>& observers, int keyframe) {
  return !observers.empty() && observers.front() < keyframe;
}

}  // namespace

void DropLoopEvidence(SlamMap* map, int room_id, int entry_keyframe) {
  for (const int k : map->rooms[room_id].keyframes) {
    if (k < entry_keyframe) continue;
    Keyframe& kf = map->keyframes[k];
    // A wall counts each of its measurements (and observer entries); an object the graph poses.
    std::erase_if(kf.walls, [&](const WallObservation& o) {
      Wall& wall = map->walls[o.wall];
      if (!MeasuredBefore(wall.observers, entry_keyframe)) return false;
      wall.observers.erase(std::find(wall.observers.begin(), wall.observers.end(), k));
      wall.observations = std::max(0, wall.observations - 1);
      return true;
    });
    std::erase_if(kf.objects, [&](const ObjectObservation& o) {
      Object& object = map->objects[o.object];
      if (!MeasuredBefore(object.observers, entry_keyframe)) return false;
      if (std::erase(object.observers, k) > 0) object.observations = std::max(0, object.observations - 1);
      return true;
    });
  }
}

int SplitOffVisit(SlamMap* map, int room_id, int entry_keyframe, const Pose2& robot, const RoomOptions& options) {
  DropLoopEvidence(map, room_id, entry_keyframe);
  const int fresh = CreateVirtualRoom(map, robot, options);
  Room& wrong = map->rooms[room_id];
  Room& room = map->rooms[fresh];
  const auto since = std::find_if(wrong.keyframes.begin(), wrong.keyframes.end(),
                                  [&](int k) { return k >= entry_keyframe; });
  for (auto it = since; it != wrong.keyframes.end(); ++it) {
    map->keyframes[*it].room = fresh;
    room.keyframes.push_back(*it);
  }
  wrong.keyframes.erase(since, wrong.keyframes.end());
  wrong.active_from = std::min(wrong.active_from, wrong.keyframes.size());
  std::erase_if(wrong.objects, [&](int o) {
    if (MeasuredBefore(map->objects[o].observers, entry_keyframe)) return false;
    map->objects[o].room = fresh;
    room.objects.push_back(o);
    return true;
  });
  --wrong.visits;
  room.visits = 1;
  return fresh;
}

std::optional<std::pair<int, int>> CorridorWalls(const SlamMap& map, const Room& room,
                                                 const LoopClosureOptions& options) {
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const Wall& a = map.walls[room.walls[i]];
      const Wall& b = map.walls[room.walls[j]];
      if (!a.real || !b.real) continue;
      // Facing each other: normals anti-parallel in canonical form about the room centre.
      const WallLine la = a.line.Canonical(), lb = b.line.Canonical();
      const double parallel = std::min(AngleDistance(la.theta, lb.theta),
                                       AngleDistance(la.theta, lb.theta + std::numbers::pi));
      if (parallel > options.corridor_parallel_deg * kDegree) continue;
      // Width: distance of b's foot point from line a.
      const Eigen::Vector2d foot = lb.rho * lb.normal();
      if (std::fabs(la.SignedDistance(foot)) < options.corridor_max_width_m) return std::pair{i, j};
    }
  }
  return std::nullopt;
}

bool PushVirtualSidesBySight(SlamMap* map, int room_id, const Eigen::Vector2d& eye,
                             const std::vector<Eigen::Vector2d>& readings) {
  constexpr int kLeastSightLines = 8;  // a reading a degree: 8 degrees of the view
  constexpr double kLeastPushM = 0.1;
  const Room& room = map->rooms[room_id];
  bool moved = false;
  for (int k = 0; k < 4; ++k) {
    if (map->walls[room.walls[k]].real) continue;
    const double eye_in = map->InwardDistance(room, k, eye);
    if (eye_in <= 0.0) continue;
    const auto corners = map->Corners(room);
    const Eigen::Vector2d a = corners[(k + 3) % 4], ab = corners[k] - a;  // the side's stretch
    const double length2 = ab.squaredNorm();
    if (length2 <= 0.0) continue;
    std::vector<double> beyond;  // how far past the side each sight line crossing it ended
    for (const Eigen::Vector2d& r : readings) {
      const double out = -map->InwardDistance(room, k, r);
      if (out <= 0.0) continue;
      const Eigen::Vector2d crossing = eye + (r - eye) * (eye_in / (eye_in + out));
      const double s = (crossing - a).dot(ab) / length2;
      if (s >= 0.0 && s <= 1.0) beyond.push_back(out);
    }
    if (static_cast<int>(beyond.size()) < kLeastSightLines) continue;
    const auto quarter = beyond.begin() + static_cast<std::ptrdiff_t>(beyond.size() / 4);
    std::nth_element(beyond.begin(), quarter, beyond.end());
    WallLine& line = map->walls[room.walls[k]].line;
    const double side = eye_in / line.SignedDistance(eye);  // +1 or -1: which side is in
    // Not into a room already mapped beyond the side, across the side's stretch.
    const Eigen::Vector2d outward = -side * line.normal();
    const double across = ab.dot(Eigen::Vector2d(-outward.y(), outward.x()));
    const double push =
        std::min(*quarter, KnownRoomAhead(*map, room_id, a, outward, std::min(0.0, across), std::max(0.0, across)));
    if (push < kLeastPushM) continue;
    line.rho -= side * push;
    moved = true;
  }
  return moved;
}

int CloseOpenEnd(SlamMap* map, int room_id, const Eigen::Vector2d& robot, double open_span) {
  constexpr double kPastEndM = 2 * Wall::kOpenBinM;  // where the opening is probed, past the end
  const Room& room = map->rooms[room_id];
  const auto corners = map->Corners(room);
  const Eigen::Vector2d centre = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
  for (int k = 0; k < 4; ++k) {
    Wall& side = map->walls[room.walls[k]];
    if (side.real) continue;
    const Eigen::Vector2d outward = (side.line.SignedDistance(centre) >= 0.0 ? -1.0 : 1.0) * side.line.normal();
    std::optional<Eigen::Vector2d> farthest;
    bool open = true;
    for (const int n : {(k + 1) % 4, (k + 3) % 4}) {
      const Wall& neighbour = map->walls[room.walls[n]];
      if (!neighbour.real || !neighbour.seen) {
        open = false;
        break;
      }
      Eigen::Vector2d along = neighbour.line.direction();
      if (along.dot(outward) < 0.0) along = -along;
      const Eigen::Vector2d end =
          outward.dot(neighbour.seen_from) > outward.dot(neighbour.seen_to) ? neighbour.seen_from : neighbour.seen_to;
      if (map->InwardDistance(room, k, end) <= 0.0 || neighbour.OpenSpan(end + kPastEndM * along) <= open_span) {
        open = false;
        break;
      }
      if (!farthest || outward.dot(end) > outward.dot(*farthest)) farthest = end;
    }
    if (!open || !farthest) continue;
    const WallLine line{side.line.normal().dot(*farthest), side.line.theta};
    const double robot_in = line.SignedDistance(robot) * line.SignedDistance(centre);
    if (robot_in <= 0.0) continue;  // the robot already past the ends: too late to tell
    side.line = line;
    side.real = true;
    side.candidate_count = 0;
    return k;
  }
  return -1;
}

int ShareSidesReachedInto(SlamMap* map, int room_id, double margin) {
  constexpr double kAcrossM = 0.3;
  const Room& room = map->rooms[room_id];
  const auto corners = map->Corners(room);
  int taken = 0;
  for (int j = 0; j < 4; ++j) {
    const Wall& side = map->walls[room.walls[j]];
    const Eigen::Vector2d a = corners[(j + 3) % 4], ab = corners[j] - a;  // side j's stretch
    const double length = ab.norm();
    if (!side.real || !side.seen || length <= 0.0) continue;
    for (Room& other : map->rooms) {
      if (other.id == room_id || other.merged_into >= 0 ||
          std::find(other.walls.begin(), other.walls.end(), room.walls[j]) != other.walls.end()) {
        continue;
      }
      const auto theirs = map->Corners(other);
      const Eigen::Vector2d centre = 0.25 * (theirs[0] + theirs[1] + theirs[2] + theirs[3]);
      if (map->InwardDistance(room, j, centre) >= -margin) continue;  // not a room beyond side j
      for (int i = 0; i < 4; ++i) {
        const Wall& made_up = map->walls[other.walls[i]];
        if (made_up.real || std::fabs(made_up.line.normal().dot(side.line.normal())) < std::cos(kParallelRad)) {
          continue;
        }
        const Eigen::Vector2d p = theirs[(i + 3) % 4], q = theirs[i];  // its stretch
        if (map->InwardDistance(room, j, p) <= margin || map->InwardDistance(room, j, q) <= margin) continue;
        // Across the part of side j that was seen: a room's side made up where this room's
        // own extent is made up too proves nothing.
        const double s0 = (p - a).dot(ab) / length, s1 = (q - a).dot(ab) / length;
        const double w0 = (side.seen_from - a).dot(ab) / length, w1 = (side.seen_to - a).dot(ab) / length;
        const double across =
            std::min(std::max(s0, s1), std::max(w0, w1)) - std::max(std::min(s0, s1), std::min(w0, w1));
        if (across <= kAcrossM) continue;
        other.walls[i] = room.walls[j];
        ++taken;
      }
    }
  }
  return taken;
}

std::vector<int> LeaveSidesOutside(SlamMap* map, int room_id, int k, double outside_margin) {
  std::vector<int> left;
  Room& room = map->rooms[room_id];
  for (int i = 0; i < 4; ++i) {
    const Wall& side = map->walls[room.walls[i]];
    if (i == k || !side.real || !side.seen) continue;
    if (map->InwardDistance(room, k, side.seen_from) >= -outside_margin ||
        map->InwardDistance(room, k, side.seen_to) >= -outside_margin) {
      continue;
    }
    const WallLine line = side.line;  // AddWall may move the walls
    left.push_back(room.walls[i]);
    room.free_walls.push_back(room.walls[i]);
    room.walls[i] = map->AddWall(line, false);
  }
  return left;
}

std::optional<int> FaceSideTakenBy(const SlamMap& map, const Room& room, const Wall& wall, const Eigen::Vector2d& from,
                                   const Eigen::Vector2d& to, double outside_margin, bool just_confirmed) {
  const Eigen::Vector2d middle = 0.5 * (from + to);
  const bool long_enough = (to - from).norm() >= SlamMap::kFaceM;
  for (int k = 0; k < 4; ++k) {
    const Wall& side = map.walls[room.walls[k]];
    if (!side.real || &side == &wall) continue;
    if (std::fabs(side.line.normal().dot(wall.line.normal())) < std::cos(kParallelRad)) continue;
    const double outside = -map.InwardDistance(room, k, middle);
    if (outside <= outside_margin) continue;
    if (just_confirmed && long_enough && side.SeenLength() < SlamMap::kFaceM) return k;
    // Close behind the side, between its neighbours, and seen past its end: the side was a face.
    if (outside <= SlamMap::kBehindFaceM && wall.seen &&
        map.BetweenNeighbours(room, k, wall.seen_from, outside_margin) &&
        map.BetweenNeighbours(room, k, wall.seen_to, outside_margin) &&
        std::max(side.BeyondSeen(wall.seen_from), side.BeyondSeen(wall.seen_to)) > SlamMap::kPastFaceEndM) {
      return k;
    }
  }
  return std::nullopt;
}

}  // namespace roomslam
