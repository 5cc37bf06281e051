#include "core/pipeline/stage_profile.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

namespace roomslam {
namespace {

StageTime Summarise(const std::string& stage, const std::vector<FrameRecord>& frames,
                    const std::function<double(const FrameRecord&)>& of) {
  StageTime time{stage};
  if (frames.empty()) return time;
  std::vector<double> values;
  values.reserve(frames.size());
  for (const FrameRecord& f : frames) values.push_back(of(f));
  double sum = 0.0;
  for (const double v : values) sum += v;
  std::sort(values.begin(), values.end());
  time.mean_ms = sum / static_cast<double>(values.size());
  time.median_ms = values[values.size() / 2];
  time.p95_ms = values[std::min(values.size() - 1, values.size() * 95 / 100)];
  time.total_s = sum / 1000.0;
  return time;
}

}  // namespace

RunStages StageTimes(const RunResult& result) {
  const auto& f = result.frames;
  return {Summarise("decode (reader threads)", f, [](const FrameRecord& r) { return r.decode_ms; }),
          Summarise("waited for decode", f, [](const FrameRecord& r) { return r.wait_ms; }),
          Summarise("front-end", f, [](const FrameRecord& r) { return r.frontend_ms; }),
          Summarise("back-end", f, [](const FrameRecord& r) { return r.backend_ms; }),
          Summarise("per-frame outputs", f, [](const FrameRecord& r) { return r.output_ms; }),
          Summarise("whole frame", f, [](const FrameRecord& r) { return r.frame_ms; })};
}

std::string FormatStageProfile(const RunResult& result, double outputs_ms) {
  std::string text = "stage                     mean ms  median ms  p95 ms   total s\n";
  char line[160];
  const RunStages stages = StageTimes(result);
  for (const StageTime* t : stages.InOrder()) {
    std::snprintf(line, sizeof(line), "%-24s %8.3f %10.3f %7.3f %9.2f\n", t->stage.c_str(), t->mean_ms, t->median_ms,
                  t->p95_ms, t->total_s);
    text += line;
  }
  const double frames = static_cast<double>(result.frames.size());
  std::snprintf(line, sizeof(line),
                "%.0f frames in %.2f s: %.2f ms a frame, %.0f frames per second; after the last frame: "
                "finish %.0f ms, outputs %.0f ms\n",
                frames, result.loop_ms / 1000.0, result.loop_ms / std::max(1.0, frames),
                frames / std::max(1e-9, result.loop_ms / 1000.0), result.finish_ms, outputs_ms);
  text += line;
  return text;
}

}  // namespace roomslam
