#include "app/map_evaluation_report.h"

#include <cstdio>

namespace roomslam::app {
namespace {

nlohmann::json OrNull(const std::optional<double>& value) { return value ? nlohmann::json(*value) : nlohmann::json(); }

std::string Score(const std::optional<double>& value) {
  char text[16];
  std::snprintf(text, sizeof(text), "%.3f", value.value_or(0.0));
  return value ? text : "n/a";
}

}  // namespace

std::string MapEvaluationText(const MapEvaluation& e) {
  char line[768];
  std::snprintf(line, sizeof(line),
                "map vs world: %d rooms mapped for %d true; worst room overlap %.1f %%; %d objects of the world's "
                "classes, median error %.3f m, %d duplicates; %d of all %d objects with no true one of their class "
                "within 0.6 m; %d true rooms entered, the least covered %.1f %% inside mapped rooms\n",
                e.mapped_rooms, e.true_rooms, 100.0 * e.worst_overlap, e.mapped_objects, e.median_object_error_m,
                e.duplicate_objects, e.unmatched_objects, e.all_mapped_objects, e.entered_rooms,
                100.0 * e.worst_coverage);
  std::string text = std::string(line) + "rooms as the IPA benchmark scores them: recall " + Score(e.room_recall) +
                     ", precision " + Score(e.room_precision) + "\n";
  if (e.true_objects_detected) {
    text += "objects the camera saw (boxed in " + std::to_string(MapEvaluation::kDetectedFrames) +
            " frames or more): " + std::to_string(e.detected_objects_found) + " of " +
            std::to_string(*e.true_objects_detected) + " mapped within 0.6 m\n";
  }
  return text;
}

nlohmann::json MapEvaluationJson(const MapEvaluation& e) {
  nlohmann::json rooms = nlohmann::json::array();
  for (const TrueRoomScore& room : e.room_scores) {
    rooms.push_back({{"name", room.label}, {"area_m2", room.area_m2}, {"entered", room.entered},
                     {"coverage", room.coverage}, {"best_overlap", room.best_overlap},
                     {"best_mapped_room", room.best_mapped.empty() ? nlohmann::json() : nlohmann::json(room.best_mapped)}});
  }
  return {{"rooms",
           {{"true", e.true_rooms}, {"mapped", e.mapped_rooms}, {"entered", e.entered_rooms},
            {"recall", OrNull(e.room_recall)}, {"precision", OrNull(e.room_precision)},
            {"worst_overlap", e.worst_overlap}, {"overlapping_pairs", e.overlapping_pairs},
            {"least_covered", e.entered_rooms > 0 ? nlohmann::json(e.worst_coverage) : nlohmann::json()},
            {"uncovered", e.uncovered_rooms}, {"per_true_room", rooms}}},
          {"objects",
           {{"true", e.true_objects}, {"true_matched", e.true_objects_matched},
            {"true_found_within_0.6_m", e.true_objects_found},
            {"detected", e.true_objects_detected ? nlohmann::json(*e.true_objects_detected) : nlohmann::json()},
            {"detected_found_within_0.6_m", e.true_objects_detected ? nlohmann::json(e.detected_objects_found) : nlohmann::json()},
            {"mapped", e.all_mapped_objects},
            {"mapped_of_world_classes", e.mapped_objects}, {"median_error_m", e.median_object_error_m},
            {"max_error_m", e.max_object_error_m}, {"duplicates", e.duplicate_objects},
            {"unmatched", e.unmatched_objects}}}};
}

}  // namespace roomslam::app
