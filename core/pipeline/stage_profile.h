#pragma once

#include <array>
#include <string>

#include "core/pipeline/run.h"

namespace roomslam {

// Per-frame time of one stage of a run, over its frames.
struct StageTime {
  std::string stage;
  double mean_ms = 0.0, median_ms = 0.0, p95_ms = 0.0, total_s = 0.0;
};

// The stages of a run's frames: decoding (the reader threads), the main thread's wait for it,
// front-end, back-end, per-frame outputs, and the main thread's whole frame.
struct RunStages {
  StageTime decode, waited, frontend, backend, outputs, frame;
  // In the order `run --profile-stages` prints them.
  std::array<const StageTime*, 6> InOrder() const { return {&decode, &waited, &frontend, &backend, &outputs, &frame}; }
};

RunStages StageTimes(const RunResult& result);

// `run --profile-stages`: the stages as a table, then the loop's frame rate and the time after
// the last frame (the estimator's finish, and `outputs_ms` spent writing the outputs).
std::string FormatStageProfile(const RunResult& result, double outputs_ms);

}  // namespace roomslam
