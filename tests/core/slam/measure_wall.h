#pragma once

#include "core/slam/slam_map.h"

namespace roomslam {

// Keyframe `kf` measures wall `w` exactly as it is seen from `from` (graph tests' measurements).
inline void MeasureWall(SlamMap* map, Keyframe* kf, int w, const Pose2& from) {
  const WallLine seen = WallInRobotFrame(map->walls[w].line, from);
  kf->walls.push_back({w, seen.Canonical(), seen.rho >= 0 ? 1 : -1});
  map->walls[w].observers.push_back(kf->id);
}

}  // namespace roomslam
