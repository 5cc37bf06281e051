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
  // Where the rest of the frame's time went (`run --profile-stages`; not in stats.csv): reading
  // and decoding its images (in the reader's thread, ahead of the frame), how long the frame
  // waited for them, the per-frame outputs (history, snapshots, video), and the main thread's
  // whole time for the frame.
  double decode_ms = 0.0, wait_ms = 0.0, output_ms = 0.0, frame_ms = 0.0;
};

}  // namespace roomslam
