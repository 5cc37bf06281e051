// RoomSLAM's loop closure (paper, Section III-H): a known room entered again, a new corridor
// that is a known corridor.

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "core/common/error.h"
#include "core/common/object_class.h"
#include "core/slam/data_association.h"
#include "core/slam/internal/room_slam_impl.h"
#include "core/slam/rooms.h"

namespace roomslam {

// Loop closure (paper, Section III-H): one optimisation across every keyframe from the
// revisited room's previous visit to now, the oldest held fixed; priors of the visits in
// between are re-anchored to the corrected poses. Checked before it is kept (not in the paper).
bool RoomSlam::Impl::CloseLoop(const PendingLoop& loop, double* backend_ms) {
  ApplyFinished(/*wait=*/true);
  const auto start = Clock::now();
  GraphSelection selection;
  std::set<int> walls, objects;
  for (int k = loop.start_keyframe; k < static_cast<int>(map.keyframes.size()); ++k) {
    selection.keyframes.push_back(k);
    for (const auto& o : map.keyframes[k].walls) walls.insert(o.wall);
    for (const auto& o : map.keyframes[k].objects) {
      if (Confirmed(o.object)) objects.insert(o.object);
    }
  }
  selection.walls.assign(walls.begin(), walls.end());
  selection.objects.assign(objects.begin(), objects.end());
  selection.fixed_keyframes.insert(loop.start_keyframe);
  LoopClosureSnapshot record{loop.frame, loop.from_room, loop.room};
  info.optimised = true;
  if (options.loop_closure.check) {
    const LoopCheck check = CheckLoop(&map, selection, loop.entry_keyframe, options.graph(),
                                      options.loop_closure.check_probability);
    record.chi2 = check.chi2, record.dof = check.dof, record.bound = check.bound;
    if (!check.kept) {
      rejected_loops.push_back(record);
      info.loop_rejected = true;
      *backend_ms += Milliseconds(start);
      return false;
    }
  } else {
    OptimiseGraph(&map, selection, options.graph());
  }
  for (const int k : selection.keyframes) {
    if (map.keyframes[k].entry) map.keyframes[k].entry_prior = map.keyframes[k].pose;
  }
  map.RecentrePriors();
  loop_closures.push_back(record);
  info.loop_closed = true;
  *backend_ms += Milliseconds(start);
  return true;
}

void RoomSlam::Impl::CloseOrLeave(const PendingLoop& loop, double* backend_ms) {
  if (CloseLoop(loop, backend_ms)) return;
  if (options.loop_closure.split_rejected) {
    LeaveWrongRoom(loop);
  } else {
    DropLoopEvidence(&map, loop.room, loop.entry_keyframe);
    relocalising = 0;
  }
}

void RoomSlam::Impl::LeaveWrongRoom(const PendingLoop& loop) {
  current_room = SplitOffVisit(&map, loop.room, loop.entry_keyframe, pose, options.rooms);
  relocalising = 0;
}

// The room's last keyframe before its current visit began, or -1.
int RoomSlam::Impl::PreviousVisitEnd(int room_id, int before_keyframe) const {
  const auto& kfs = map.rooms[room_id].keyframes;
  for (auto it = kfs.rbegin(); it != kfs.rend(); ++it) {
    if (*it < before_keyframe) return *it;
  }
  return -1;
}

// A room that has just become a corridor may be a known corridor entered again with a drifted
// pose (paper, Section III-H): same direction, centre lines close, overlapping along the axis.
std::optional<int> RoomSlam::Impl::KnownCorridor(int room_id) const {
  const Room& room = map.rooms[room_id];
  const auto pair = CorridorWalls(map, room, options.loop_closure);
  if (!pair) return std::nullopt;
  const WallLine a = map.walls[room.walls[pair->first]].line.Canonical();
  const Eigen::Vector2d axis = a.direction();
  const WallLine b = map.walls[room.walls[pair->second]].line.Canonical();
  // The centre line, as a line parallel to a, halfway to b.
  const double offset = a.SignedDistance(b.rho * b.normal());
  const WallLine centre{a.rho + 0.5 * offset, a.theta};
  for (const Room& other : map.rooms) {
    if (other.id == room_id || other.merged_into >= 0 || !other.corridor) continue;
    const auto other_pair = CorridorWalls(map, other, options.loop_closure);
    if (!other_pair) continue;
    const WallLine c = map.walls[other.walls[other_pair->first]].line.Canonical();
    const WallLine d = map.walls[other.walls[other_pair->second]].line.Canonical();
    const double angle = std::min(AngleDistance(c.theta, a.theta), AngleDistance(c.theta, a.theta + std::numbers::pi));
    if (angle > options.loop_closure.corridor_angle_deg * kDegree) continue;
    const Eigen::Vector2d other_middle = 0.5 * (c.rho * c.normal() + d.rho * d.normal());
    if (std::fabs(centre.SignedDistance(other_middle)) > options.loop_closure.corridor_distance_m) continue;
    // Overlap along the axis: the robot lies within the other corridor's extent.
    const auto corners = map.Corners(other);
    double low = 1e18, high = -1e18;
    for (const auto& p : corners) low = std::min(low, p.dot(axis)), high = std::max(high, p.dot(axis));
    const double here = pose.translation().dot(axis);
    if (here < low - 1.0 || here > high + 1.0) continue;
    return other.id;
  }
  return std::nullopt;
}

// Folds room `from` into the known corridor `into`: its keyframes, observations and objects
// move over, its two corridor walls become the known corridor's walls on the same sides.
void RoomSlam::Impl::MergeInto(int from, int into) {
  Room& source = map.rooms[from];
  Room& target = map.rooms[into];
  const auto source_pair = CorridorWalls(map, source, options.loop_closure);
  const auto target_pair = CorridorWalls(map, target, options.loop_closure);
  ROOMSLAM_CHECK(source_pair && target_pair);  // KnownCorridor() found both corridors
  std::map<int, int> wall_map;
  for (const int s : {source.walls[source_pair->first], source.walls[source_pair->second]}) {
    const WallLine ls = WallInRobotFrame(map.walls[s].line, pose).Canonical();
    for (const int t : {target.walls[target_pair->first], target.walls[target_pair->second]}) {
      const WallLine lt = WallInRobotFrame(map.walls[t].line, pose).Canonical();
      if (AngleDistance(ls.theta, lt.theta) < options.loop_closure.corridor_angle_deg * kDegree) wall_map[s] = t;
    }
  }
  for (const auto& [s, t] : wall_map) map.walls[t].Absorb(map.walls[s]);
  for (const int k : source.keyframes) {
    Keyframe& kf = map.keyframes[k];
    kf.room = into;
    for (WallObservation& o : kf.walls) {
      const auto it = wall_map.find(o.wall);
      if (it == wall_map.end()) continue;
      o.wall = it->second;
      o.sign = WallInRobotFrame(map.walls[o.wall].line, kf.pose).rho >= 0.0 ? 1 : -1;
      map.walls[o.wall].observers.push_back(k);
      ++map.walls[o.wall].observations;
    }
    target.keyframes.push_back(k);
  }
  std::sort(target.keyframes.begin(), target.keyframes.end());
  for (const int o : source.objects) {
    map.objects[o].room = into;
    target.objects.push_back(o);
  }
  for (const int w : source.free_walls) {
    if (std::find(target.walls.begin(), target.walls.end(), w) == target.walls.end()) target.free_walls.push_back(w);
  }
  ++target.visits;
  source.merged_into = into;
}

void RoomSlam::Impl::UpdateCorridorFlag(int room_id) {
  map.rooms[room_id].corridor = CorridorWalls(map, map.rooms[room_id], options.loop_closure).has_value();
}

}  // namespace roomslam
