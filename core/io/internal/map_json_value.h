#pragma once

// Private to core/io: map.json's content as a JSON value, for files that hold maps inside them
// (run's history.jsonl).

#include "core/io/json_util.h"
#include "core/types/map_snapshot.h"

namespace roomslam {

json_util::Json MapToJsonValue(const MapSnapshot& map);
// Errors name the node's file and key.
MapSnapshot MapFromJsonNode(const json_util::JsonNode& root);

}  // namespace roomslam
