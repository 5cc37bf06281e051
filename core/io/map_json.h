#pragma once

#include <filesystem>
#include <string>

#include "core/types/map_snapshot.h"

namespace roomslam {

// map.json (`roomslam-map/1`, docs: formats.md).
std::string MapToJson(const MapSnapshot& map);
void WriteMapJson(const std::filesystem::path& path, const MapSnapshot& map);
// Reads a map.json back (for `roomslam floorplan` and tests); errors name the key.
MapSnapshot ReadMapJson(const std::filesystem::path& path);

}  // namespace roomslam
