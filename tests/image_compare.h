#pragma once

// Image regression: a headless render against a baseline PNG with one default tolerance. A
// failing candidate is written next to the test binary for review; ROOMSLAM_UPDATE_BASELINES=1
// writes the candidate over the baseline instead (then review the diff before committing).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/io/image.h"

namespace roomslam::testing {

struct ImageDifference {
  bool same_size = false;
  double fraction = 1.0;  // of pixels differing by more than the threshold in some channel
};

inline ImageDifference CompareImages(const ColorImage& a, const ColorImage& b, int threshold = 48) {
  ImageDifference d;
  if (a.width != b.width || a.height != b.height) return d;
  d.same_size = true;
  std::size_t different = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) differs = differs || std::abs(a.rgb[i + c] - b.rgb[i + c]) > threshold;
    different += differs;
  }
  d.fraction = static_cast<double>(different) / (a.rgb.size() / 3);
  return d;
}

// Compares `candidate` (a PNG just rendered) with tests/baselines/<name>: at most `tolerance` of
// the pixels may differ.
inline void ExpectMatchesBaseline(const std::filesystem::path& candidate, const std::string& name,
                                  double tolerance = 0.01) {
  const std::filesystem::path baseline = std::filesystem::path(ROOMSLAM_SOURCE_DIR) / "tests" / "baselines" / name;
  if (const char* update = std::getenv("ROOMSLAM_UPDATE_BASELINES"); update && std::string(update) == "1") {
    std::filesystem::copy_file(candidate, baseline, std::filesystem::copy_options::overwrite_existing);
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(baseline)) << "no baseline " << baseline;
  const ImageDifference d = CompareImages(ReadColorImage(candidate), ReadColorImage(baseline));
  const bool ok = d.same_size && d.fraction <= tolerance;
  if (!ok) {
    const std::filesystem::path kept = std::filesystem::current_path() / ("candidate-" + name);
    std::filesystem::copy_file(candidate, kept, std::filesystem::copy_options::overwrite_existing);
    ADD_FAILURE() << name << ": " << 100.0 * d.fraction << " % of pixels differ (tolerance "
                  << 100.0 * tolerance << " %); candidate written to " << kept;
  }
}

}  // namespace roomslam::testing
