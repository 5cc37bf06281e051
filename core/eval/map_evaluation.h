#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/common/polygon.h"  // PolygonArea, PolygonContains: the evaluation's own tools too
#include "core/eval/room_scores.h"
#include "core/io/world.h"
#include "core/types/map_snapshot.h"

namespace roomslam {

// How a map compares with the world it was built in (the simulator's ground truth). The map is
// first moved into the world frame by `map_to_world` (the rigid fit of the trajectory).
struct MapEvaluation {
  int true_rooms = 0, mapped_rooms = 0;  // a room of several parts (one name, one id) counts once
  double worst_overlap = 0.0;          // largest intersection / smaller area over room pairs
  int overlapping_pairs = 0;           // pairs above 10 %
  // The IPA benchmark's scores (room_scores.h); none for a world without true rooms.
  std::optional<double> room_recall, room_precision;
  std::vector<TrueRoomScore> room_scores;  // per true room (its parts of one name together)
  // Each true room the robot's path enters (PathEnters): the share of its area inside some
  // mapped room.
  int entered_rooms = 0;
  double worst_coverage = 1.0;         // the least covered entered room's share
  int uncovered_rooms = 0;             // entered rooms less than kCoveredShare covered
  static constexpr double kCoveredShare = 0.8;
  int mapped_objects = 0, true_objects = 0;
  int true_objects_matched = 0;        // true objects nearest to some mapped one of their class
  int true_objects_found = 0;          // true objects with a mapped one of their class within 0.6 m
  // The objects the camera saw: boxed by the detector in at least kDetectedFrames frames (one
  // second at 10 Hz, as a detector's boxes must persist to be trusted), and of those the found
  // ones. Only when the world says how often each was boxed (a simulated sequence's world.json).
  static constexpr int kDetectedFrames = 10;
  std::optional<int> true_objects_detected;
  int detected_objects_found = 0;
  double median_object_error_m = 0.0;  // each mapped object to the nearest true one of its class
  double max_object_error_m = 0.0;
  int duplicate_objects = 0;           // extra mapped objects of one true instance in one room
  // Mapped objects (of any class, the world's or not) with no true object of their class within
  // 0.6 m: false detections and people that became objects, or objects placed far off.
  int unmatched_objects = 0;
  int all_mapped_objects = 0;
  std::vector<double> object_errors_m;
};

// The rigid 2D fit (Umeyama, no scale) of estimated positions onto true ones: the map frame in
// the world frame. Needs at least 3 pairs.
Eigen::Matrix3d FitMapToWorld(const std::vector<Eigen::Vector2d>& estimate,
                              const std::vector<Eigen::Vector2d>& truth);

// True objects marked clutter are left out: no detector class, nothing to map.
MapEvaluation EvaluateMap(const MapSnapshot& map, const World& world, const Eigen::Matrix3d& map_to_world);

}  // namespace roomslam
