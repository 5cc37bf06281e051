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
std::string FormatDetectionLine(const StampedDetection& detection);

}  // namespace roomslam
