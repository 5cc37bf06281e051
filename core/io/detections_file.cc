#include "core/io/detections_file.h"

#include <algorithm>
#include <cstdio>

#include "core/common/error.h"
#include "core/io/text_table.h"

namespace roomslam {
namespace {

// Box corners in pixels: a box may reach past the image, but not this far.
constexpr double kMaxPixel = 1e5;

}  // namespace

std::vector<StampedDetection> ReadDetectionsFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::vector<StampedDetection> result;
  ForEachTextRow(path, [&](const TextRow& row) {
    ExpectFieldCount(file, row, 7, "timestamp class score x_min y_min x_max y_max");
    StampedDetection d;
    d.timestamp = ParseTimestamp(file, row, 0);
    d.detection.class_name = row.fields[1];
    std::replace(d.detection.class_name.begin(), d.detection.class_name.end(), '_', ' ');
    d.detection.score = ParseFiniteDouble(file, row, 2, "score", 0.0, 1.0);
    d.detection.x_min = ParseFiniteDouble(file, row, 3, "x_min", -kMaxPixel, kMaxPixel);
    d.detection.y_min = ParseFiniteDouble(file, row, 4, "y_min", -kMaxPixel, kMaxPixel);
    d.detection.x_max = ParseFiniteDouble(file, row, 5, "x_max", -kMaxPixel, kMaxPixel);
    d.detection.y_max = ParseFiniteDouble(file, row, 6, "y_max", -kMaxPixel, kMaxPixel);
    if (d.detection.x_max < d.detection.x_min || d.detection.y_max < d.detection.y_min) {
      throw InputError(file, row.line, "the box has x_max < x_min or y_max < y_min");
    }
    result.push_back(std::move(d));
  });
  return result;
}

std::size_t KeepBestBoxes(std::vector<Detection>* boxes) {
  if (boxes->size() <= kMaxBoxesPerFrame) return 0;
  std::stable_sort(boxes->begin(), boxes->end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
  const std::size_t dropped = boxes->size() - kMaxBoxesPerFrame;
  boxes->resize(kMaxBoxesPerFrame);
  return dropped;
}

std::string FormatDetectionLine(const StampedDetection& d) {
  std::string name = d.detection.class_name;
  std::replace(name.begin(), name.end(), ' ', '_');
  char line[256];
  std::snprintf(line, sizeof(line), "%.6f %s %.3f %.1f %.1f %.1f %.1f\n", d.timestamp,
                name.c_str(), d.detection.score, d.detection.x_min, d.detection.y_min,
                d.detection.x_max, d.detection.y_max);
  return line;
}

}  // namespace roomslam
