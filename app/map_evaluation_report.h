#pragma once

// How `run` and `eval` report a map against its world: one line of text for people, and the
// same figures as JSON for scripts.

#include <nlohmann/json.hpp>
#include <string>

#include "core/eval/map_evaluation.h"

namespace roomslam::app {

std::string MapEvaluationText(const MapEvaluation& evaluation);
nlohmann::json MapEvaluationJson(const MapEvaluation& evaluation);

}  // namespace roomslam::app
