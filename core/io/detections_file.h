#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/types/detection.h"

namespace roomslam {

// detections.txt: `timestamp class score x_min y_min x_max y_max` per detection; class names
// with spaces are written with `_`.
struct StampedDetection {
  double timestamp = 0.0;
  Detection detection;
};

std::vector<StampedDetection> ReadDetectionsFile(const std::filesystem::path& path);

// The most detector boxes a frame keeps (a detector's own limit: YOLO keeps at most 300 after its
// non-maximum suppression), so that a detections file cannot make one frame's work unbounded.
inline constexpr std::size_t kMaxBoxesPerFrame = 300;
// Keeps a frame's kMaxBoxesPerFrame best scored boxes (a detector keeps its best); returns how
// many it dropped.
std::size_t KeepBestBoxes(std::vector<Detection>* boxes);
std::string FormatDetectionLine(const StampedDetection& detection);

}  // namespace roomslam
