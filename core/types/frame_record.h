#pragma once

#include "core/common/pose2.h"

namespace roomslam {

// What a run records of one frame: a row of stats.csv, a line of history.jsonl.
struct FrameRecord {
  int frame = 0;
  double timestamp = 0.0;
  Pose2 pose;
  int room = -1;
  int nodes = 0, edges = 0;
  double frontend_ms = 0.0, backend_ms = 0.0;
};

}  // namespace roomslam
