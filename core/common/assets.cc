#include "core/common/assets.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

namespace roomslam {

// Defined in the generated bundled_assets.cc.
extern const std::pair<std::string_view, std::string_view> kBundledAssets[];
extern const int kBundledAssetCount;

std::optional<std::string_view> FindBundledAsset(std::string_view relative_path) {
  for (int i = 0; i < kBundledAssetCount; ++i) {
    if (kBundledAssets[i].first == relative_path) return kBundledAssets[i].second;
  }
  return std::nullopt;
}

std::string_view BundledAsset(std::string_view relative_path) {
  if (const auto asset = FindBundledAsset(relative_path)) return *asset;
  std::fprintf(stderr, "roomslam: bundled asset %s is missing from this build\n",
               std::string(relative_path).c_str());
  std::abort();
}

std::vector<std::string_view> BundledAssetNames() {
  std::vector<std::string_view> names;
  for (int i = 0; i < kBundledAssetCount; ++i) names.push_back(kBundledAssets[i].first);
  return names;
}

}  // namespace roomslam
