#pragma once

#include <filesystem>
#include <string>

#include "core/io/sequence.h"

namespace roomslam {

struct ViewerOptions {
  std::filesystem::path sequence;
  // A finished run's output folder (`view OUT`): its map, trajectory and history.jsonl are
  // replayed over `sequence` (for the clouds) without computing again.
  std::filesystem::path replay;
  std::filesystem::path config;
  SequenceOptions sequence_options;
  std::filesystem::path screenshots = ".";  // where the screenshot key writes
  // Keys to press, comma separated, one per tick (about 33 ms): for scripted sessions and tests.
  // "wait:S" waits S seconds; "click:X/Y" clicks at that window position, X and Y fractions of
  // its width and height from the bottom left. The viewer quits after the last one when the
  // list ends with "q".
  std::string keys;
  int width = 1280, height = 800;
  int start_frame = 0;  // open at this frame, the ones before it processed first
  bool calibrate_floor = false;  // find the camera's height, pitch and roll from the floor first
};

// Opens the interactive viewer on a sequence and returns when its window is closed. Needs an
// X display (a real one or Xvfb); without one it says so and fails.
void RunViewer(const ViewerOptions& options);

}  // namespace roomslam
