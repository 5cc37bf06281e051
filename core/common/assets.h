#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace roomslam {

// The text files of assets/ (worlds, default configuration, class names) compiled into the
// library, so that `roomslam demo` works from any folder. Paths are relative to assets/, e.g.
// "worlds/demo.json".
std::optional<std::string_view> FindBundledAsset(std::string_view relative_path);
// The asset at `relative_path`; a missing one is a build error of the program, so it aborts.
std::string_view BundledAsset(std::string_view relative_path);
std::vector<std::string_view> BundledAssetNames();

}  // namespace roomslam
