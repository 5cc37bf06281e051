// RoomSLAM's association bookkeeping (paper, Section III-G): the first room, measurements
// matched to the current room's walls and objects, virtual walls turning real, shared walls.

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "core/common/object_class.h"
#include "core/slam/data_association.h"
#include "core/slam/internal/room_slam_impl.h"
#include "core/slam/rooms.h"

namespace roomslam {

// The first room: made from the nearest measured wall along the frame's dominant direction, or
// of four virtual walls.
void RoomSlam::Impl::CreateFirstRoom(const FrontEndOutput& measured) {
  // The frame's dominant direction (mod 90 degrees), weighted by points: one diagonal wall
  // nearer than the others does not set the room's axes.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const WallMeasurement& w : measured.walls) {
    sum += w.points * Eigen::Vector2d(std::cos(4.0 * w.line.theta), std::sin(4.0 * w.line.theta));
  }
  const double dominant = 0.25 * std::atan2(sum.y(), sum.x());
  const WallMeasurement* nearest = nullptr;
  for (const WallMeasurement& w : measured.walls) {
    const double off = 0.25 * std::fabs(WrapAngle(4.0 * (w.line.theta - dominant)));
    if (off > options.rooms.off_axis_deg * kDegree) continue;
    if (!nearest || w.line.rho < nearest->line.rho) nearest = &w;
  }
  if (nearest) {
    const int wall = map.AddWall(WallInWorldFrame(nearest->line, pose), true);
    current_room = CreateRoom(&map, pose, wall, options.rooms);
  } else {
    current_room = CreateVirtualRoom(&map, pose, options.rooms);
  }
  map.rooms[current_room].visits = 1;
}

// Counts a measured line towards turning a virtual wall real: the same line (within the wall
// gates) in confirm_keyframes graph poses. Returns true when the wall has turned real.
bool RoomSlam::Impl::ConfirmVirtualWall(Wall* wall, const WallLine& measured) const {
  const WallLine m = measured.Canonical();
  const WallLine c = wall->candidate.Canonical();
  const bool same = wall->candidate_count > 0 &&
                    std::fabs(m.rho - c.rho) < options.association.wall_rho_m &&
                    AngleDistance(m.theta, c.theta) < options.association.wall_theta_deg * kDegree;
  if (same) {
    const double n = wall->candidate_count;
    wall->candidate = {(n * c.rho + m.rho) / (n + 1), c.theta + WrapAngle(m.theta - c.theta) / (n + 1)};
    ++wall->candidate_count;
  } else {
    wall->candidate = m;
    wall->candidate_count = 1;
  }
  if (wall->candidate_count < options.rooms.confirm_keyframes) return false;
  wall->line = wall->candidate;  // the virtual wall turns real
  wall->real = true;
  return true;
}

WallGates RoomSlam::Impl::CurrentWallGates() const {
  const AssociationOptions& a = options.association;
  WallGates gates{relocalising > 0 ? options.loop_closure.relocalise_rho_m : a.wall_rho_m,
                  a.wall_theta_deg * kDegree};
  // Re-entering a known room, the heading is off its walls by the drift since the last visit,
  // which the motion model since the last wall does not hold: the paper's gate.
  if (relocalising > 0 || a.wall_theta_probability <= 0.0) return gates;
  gates.theta_of = [this](int wall) { return heading_gate.Gate(wall); };
  return gates;
}

void RoomSlam::Impl::AssociateWalls(Keyframe* kf, const std::vector<WallMeasurement>& walls) {
  Room& room = map.rooms[current_room];
  const WallGates gates = CurrentWallGates();
  std::array<const WallMeasurement*, 4> chosen{};
  std::vector<const WallMeasurement*> unplaced;  // taken by no side: free walls
  std::vector<std::pair<const WallMeasurement*, int>> on_free_walls;  // nearer a real free wall than a side
  for (const WallMeasurement& m : walls) {
    if (m.beyond_wall) continue;
    // A wall seen beyond a real wall of this room belongs to another room, unless the camera saw
    // it past that wall's end.
    const Eigen::Vector2d middle = pose * (0.5 * (m.from + m.to));
    const Eigen::Vector2d eye = pose * sensor.camera_in_base.translation().head<2>();
    if (!map.SeenInsideRealWalls(room, eye, middle, options.rooms.outside_margin_m, options.rooms.doorway_m)) {
      if (map.BehindFace(room, eye, middle, options.rooms.outside_margin_m)) unplaced.push_back(&m);
      continue;
    }
    const auto k = AssociateWall(map, room, pose, m, gates);
    if (k && map.walls[room.walls[*k]].real) {
      if (const auto free = NearerFreeWall(map, room, pose, m, room.walls[*k], gates)) {
        on_free_walls.emplace_back(&m, *free);
        continue;
      }
    }
    if (!k) {
      unplaced.push_back(&m);
    } else if (!chosen[*k] || m.points > chosen[*k]->points) {
      if (chosen[*k]) unplaced.push_back(chosen[*k]);
      chosen[*k] = &m;
    } else {
      unplaced.push_back(&m);
    }
  }
  std::vector<int> turned_real;
  for (int k = 0; k < 4; ++k) {
    const WallMeasurement* m = chosen[k];
    if (!m) continue;
    ++info.walls_associated;
    int id = room.walls[k];
    if (!map.walls[id].real) {
      const auto shared = options.rooms.share_walls ? SharedWall(map, current_room, pose, *m,
                                                                   {options.association.wall_rho_m, gates.theta_rad,
                                                                    gates.theta_of},
                                                                   options.rooms.corner_deg * kDegree)
                                                      : std::nullopt;
      const auto free = MatchFreeWall(*m, room, gates);
      if (shared) {
        room.walls[k] = id = *shared;
        std::erase(room.free_walls, id);
      } else if (free && map.walls[*free].real) {
        // A free wall of the room found to bound it in this direction becomes the side.
        room.walls[k] = id = *free;
        std::erase(room.free_walls, id);
      } else if (!ConfirmVirtualWall(&map.walls[id], WallInWorldFrame(m->line, pose))) {
        continue;  // not yet seen often enough to turn real
      }
      turned_real.push_back(k);
    } else if (pending_loop && !map.walls[id].observers.empty() &&
               map.walls[id].observers.front() < pending_loop->entry_keyframe) {
      ++pending_loop->evidence;
    }
    AddWallObservation(kf, id, *m);
  }
  for (const int k : turned_real) LeaveSidesOutside(&map, current_room, k, options.rooms.outside_margin_m);
  std::vector<int> matched;  // free walls measured in this graph pose
  for (const auto& [m, id] : on_free_walls) {
    if (std::find(matched.begin(), matched.end(), id) != matched.end()) continue;  // one a graph pose
    matched.push_back(id);
    AddWallObservation(kf, id, *m);
  }
  for (const WallMeasurement* m : unplaced) AssociateFreeWall(kf, *m, gates, &matched);
}

void RoomSlam::Impl::AddWallObservation(Keyframe* kf, int id, const WallMeasurement& m) {
  Wall& wall = map.walls[id];
  const int sign = WallInRobotFrame(wall.line, pose).rho >= 0.0 ? 1 : -1;
  kf->walls.push_back({id, m.line, sign});
  wall.observers.push_back(kf->id);
  heading_gate.Seen(id);
  ++wall.observations;
  wall.ExtendSeen(pose * m.from, pose * m.to);
  if (m.pieces.empty()) wall.NoteCovered(pose * m.from, pose * m.to);
  for (const WallMeasurement::Piece& piece : m.pieces) wall.NoteCovered(pose * piece.from, pose * piece.to);
}

std::optional<int> RoomSlam::Impl::MatchFreeWall(const WallMeasurement& m, const Room& room,
                                                 const WallGates& gates) const {
  std::optional<int> best;
  double best_cost = 1e18;
  for (const int id : room.free_walls) {
    const auto cost = WallGateCost(SeenFace(map.walls[id], pose), m.line, gates.For(id));
    if (cost && *cost < best_cost) best_cost = *cost, best = id;
  }
  return best;
}

void RoomSlam::Impl::AssociateFreeWall(Keyframe* kf, const WallMeasurement& m, const WallGates& gates,
                                       std::vector<int>* matched) {
  Room& room = map.rooms[current_room];
  // A line near a real side that overlaps the part of it that was seen is the side, measured
  // once more; one that lies mostly beyond that part is another wall (a wall behind the face of
  // a cupboard that was taken for the side).
  const Eigen::Vector2d from = pose * m.from, to = pose * m.to;
  for (const int side : room.walls) {
    const Wall& wall = map.walls[side];
    if (!wall.real || !WallGateCost(SeenFace(wall, pose), m.line, {2.0 * gates.rho_m, gates.Theta(side), {}})) continue;
    if (!wall.seen || wall.SeenOverlap(from, to) >= 0.5 * (to - from).norm()) return;
  }
  const WallLine world = WallInWorldFrame(m.line, pose);
  const auto id = MatchFreeWall(m, room, gates);
  if (!id) {
    // Stray lines (clutter, noise) would pile up as candidates over a long visit: the oldest
    // beyond kMaxFreeWallCandidates make way.
    constexpr int kMaxFreeWallCandidates = 32;
    int candidates = 0;
    for (const int w : room.free_walls) candidates += !map.walls[w].real;
    if (candidates >= kMaxFreeWallCandidates) {
      room.free_walls.erase(std::find_if(room.free_walls.begin(), room.free_walls.end(),
                                         [&](int w) { return !map.walls[w].real; }));
    }
    const int candidate = map.AddWall(world, false);
    map.walls[candidate].candidate = world;
    map.walls[candidate].candidate_count = 1;
    room.free_walls.push_back(candidate);
    matched->push_back(candidate);
    return;
  }
  if (std::find(matched->begin(), matched->end(), *id) != matched->end()) return;  // one a graph pose
  matched->push_back(*id);
  Wall& wall = map.walls[*id];
  const bool confirmed_now = !wall.real;
  if (!wall.real && !ConfirmVirtualWall(&wall, world)) {
    wall.line = wall.candidate;
    return;
  }
  AddWallObservation(kf, *id, m);
  // A wall beyond a side that was a face takes the side.
  const Wall& seen = map.walls[*id];
  const double margin = options.rooms.outside_margin_m;
  const auto k = confirmed_now ? FaceSideTakenBy(map, room, seen, from, to, margin)
                               : FaceSideTakenBy(map, room, seen, seen.seen_from, seen.seen_to, margin, false);
  if (k) {
    std::erase(room.free_walls, *id);
    room.free_walls.push_back(room.walls[*k]);
    room.walls[*k] = *id;
  }
}

void RoomSlam::Impl::AssociateObjects(Keyframe* kf, const std::vector<ObjectMeasurement>& objects) {
  Room& room = map.rooms[current_room];
  const Eigen::Matrix2d rotation = pose.rotation();
  std::vector<const ObjectMeasurement*> inside;
  for (const ObjectMeasurement& m : objects) {
    if (!m.beyond_wall && map.InsideRealWalls(room, pose * m.position, options.rooms.outside_margin_m)) {
      inside.push_back(&m);
    }
  }
  const std::vector<ObjectAssignment> assigned = AssignObjects(
      map, room, pose, inside, options.association.object_chi2, options.association.cross_class_m,
      options.association.object_max_m);
  for (std::size_t k = 0; k < inside.size(); ++k) {
    if (assigned[k].duplicate) continue;
    const ObjectMeasurement& m = *inside[k];
    const Eigen::Vector2d world = pose * m.position;
    const Eigen::Matrix2d covariance = rotation * m.point_covariance * rotation.transpose();
    const Eigen::Matrix2d information = covariance.inverse();
    auto id = assigned[k].object;
    if (id) {
      ++info.objects_associated;
      if (pending_loop && map.objects[*id].observers.front() < pending_loop->entry_keyframe) {
        ++pending_loop->evidence;
      }
    } else {
      Object object;  // a candidate until measured from min_object_observations graph poses
      object.id = static_cast<int>(map.objects.size());
      object.position = world;
      object.room = room.id;
      map.objects.push_back(object);
      room.objects.push_back(object.id);
      id = object.id;
    }
    Object& object = map.objects[*id];
    // Information-weighted running mean until the next optimisation refines it.
    const Eigen::Matrix2d total = object.information + information;
    object.position = total.ldlt().solve(object.information * object.position + information * world);
    object.information = total;
    object.covariance = total.inverse();
    object.VoteClass(m.class_name);
    object.AddMeasured(world);
    object.width_m = std::max(object.width_m, m.width_m);
    if (object.observers.empty() || object.observers.back() != kf->id) ++object.observations;
    object.observers.push_back(kf->id);
    const Eigen::Vector2d look = world - pose.translation();
    const double bearing = std::atan2(look.y(), look.x()) + std::numbers::pi;  // [0, 2 pi]
    const int bin = std::min(Object::kViewBins - 1, static_cast<int>(bearing / (2.0 * std::numbers::pi) * Object::kViewBins));
    ++object.view_bins[bin];
    kf->objects.push_back({*id, m.position, m.point_covariance, bin});
  }
}

void RoomSlam::Impl::MergeCoincidentObjects() {
  const double apart = options.association.cross_class_m;
  if (apart <= 0.0 || current_room < 0) return;
  const double share = options.association.confused_object_share;
  const int confirmed = options.association.min_object_observations;
  bool merged = true;
  while (merged) {
    merged = false;
    const std::vector<int> ids = map.rooms[current_room].objects;
    for (std::size_t i = 0; i < ids.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < ids.size() && !merged; ++j) {
        const Object& a = map.objects[ids[i]];
        const Object& b = map.objects[ids[j]];
        // Ties keep the older object.
        const bool keep_a = a.observations >= b.observations;
        const int from = keep_a ? b.id : a.id, into = keep_a ? a.id : b.id;
        // Unless most graph poses that measured the smaller one measured both: two boxes of one
        // frame are two objects (a television standing 0.4 m behind a table was merged into it
        // once both were placed well). Now and then is chance: a false box beside the true one.
        const bool together = 2 * PosesMeasuringBoth(a, b) > map.objects[from].observations;
        if ((a.position - b.position).norm() < apart && !together) {
          map.MergeObject(from, into);
        } else if (ConfusedFor(map, map.objects[from], map.objects[into], share, confirmed)) {
          // Its measurements placed it by the other class's shape: they are dropped, not merged.
          map.DropObject(from);
        } else {
          continue;
        }
        merged = true;
      }
    }
  }
}

}  // namespace roomslam
