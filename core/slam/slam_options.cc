#include "core/slam/slam_options.h"

#include <cmath>
#include <functional>
#include <variant>
#include <vector>

#include "core/common/error.h"
#include "core/common/input_file.h"
#include "core/common/object_class.h"
#include "core/io/json_util.h"

namespace roomslam {

using json_util::Json;
using json_util::JsonNode;

namespace {

constexpr char kFormat[] = "roomslam-config/1";

// One configuration key: where it lives, its value in the options, and its valid range.
// An enum-valued key, read and written through its EnumTable.
struct EnumField {
  std::function<std::string()> get;
  std::function<bool(const std::string&)> set;
  std::string choices;
};

template <typename E, std::size_t N>
EnumField Choice(E* target, const EnumTable<E, N>& table) {
  return {[target, &table] { return std::string(table.Name(*target)); },
          [target, &table](const std::string& name) {
            const auto value = table.Parse(name);
            if (value) *target = *value;
            return value.has_value();
          },
          table.List()};
}

struct Field {
  const char* key;
  std::variant<double*, int*, bool*, std::string*, EnumField> value;
  double min = -1e18, max = 1e18;
};

struct Section {
  const char* name;
  std::vector<Field> fields;
};

constexpr double kBig = 1e9;

// The single list of every parameter: reading, validation and writing all walk it.
std::vector<Section> Describe(SlamOptions& o) {
  return {
      {"cloud", {{"min_depth_m", &o.cloud.min_depth_m, 0.0, 100.0},
                 {"max_depth_m", &o.cloud.max_depth_m, 0.01, 100.0}}},
      {"walls",
       {{"rows_sampled", &o.walls.rows_sampled, 1, 200},
        {"top_row_fraction", &o.walls.top_row_fraction, 0.0, 1.0},
        {"bottom_row_fraction", &o.walls.bottom_row_fraction, 0.0, 1.0},
        {"min_point_height_m", &o.walls.min_point_height_m, -10.0, 10.0},
        {"max_point_height_m", &o.walls.max_point_height_m, -10.0, 10.0},
        {"ransac_distance_m", &o.walls.ransac_distance_m, 1e-4, 1.0},
        {"ransac_iterations", &o.walls.ransac_iterations, 1, 100000},
        {"max_lines_per_row", &o.walls.max_lines_per_row, 1, 10},
        {"column_spacing_deg", &o.walls.column_spacing_deg, 0.0, 10.0},
        {"min_inliers", &o.walls.min_inliers, 2, 100000},
        {"min_line_length_m", &o.walls.min_line_length_m, 0.0, 100.0},
        {"max_gap_m", &o.walls.max_gap_m, 0.01, 100.0},
        {"doorway_gap_m", &o.walls.doorway_gap_m, 0.0, 100.0},
        {"group_rho_m", &o.walls.group_rho_m, 0.0, 10.0},
        {"group_theta_deg", &o.walls.group_theta_deg, 0.0, 90.0},
        {"min_group_lines", &o.walls.min_group_lines, 1, 200},
        {"seen_over_share", &o.walls.seen_over_share, 0.0, 1.0},
        {"seen_over_margin_m", &o.walls.seen_over_margin_m, 0.0, 10.0},
        {"seen_over_empty_incidence_deg", &o.walls.seen_over_empty_incidence_deg, 0.0, 89.0},
        {"mask_detected_objects", &o.walls.mask_detected_objects},
        {"sigma_rho_m", &o.walls.sigma_rho_m, 1e-4, 10.0},
        {"sigma_theta_deg", &o.walls.sigma_theta_deg, 1e-3, 90.0}}},
      {"objects",
       {{"min_score", &o.objects.min_score, 0.0, 1.0},
        {"box_margin", &o.objects.box_margin, 0.0, 0.45},
        {"min_cuboid_depth_m", &o.objects.min_cuboid_depth_m, 0.01, 10.0},
        {"max_cuboid_depth_m", &o.objects.max_cuboid_depth_m, 0.01, 10.0},
        {"max_guessed_depth_m", &o.objects.max_guessed_depth_m, 0.01, 10.0},
        {"footprints", &o.objects.footprints},
        {"max_top_resolution_m", &o.objects.max_top_resolution_m, 0.01, 10.0},
        {"border_margin_deg", &o.objects.border_margin_deg, -1.0, 45.0},
        {"cut_box_sigma_scale", &o.objects.cut_box_sigma_scale, 1.0, 1000.0},
        {"border_box_fraction", &o.objects.border_box_fraction, 0.0, 1.0},
        {"hidden_beside_sigma_scale", &o.objects.hidden_beside_sigma_scale, 0.0, 1000.0},
        {"min_box_deg", &o.objects.min_box_deg, 0.0, 90.0},
        {"max_distance_m", &o.objects.max_distance_m, 0.1, 100.0},
        {"min_points", &o.objects.min_points, 1, 1000000},
        {"min_sigma_m", &o.objects.min_sigma_m, 1e-4, 10.0},
        {"sample_spacing_deg", &o.objects.sample_spacing_deg, 0.0, 10.0},
        {"wall_exclusion_m", &o.objects.wall_exclusion_m, 0.0, 10.0},
        {"ignore_classes", &o.objects.ignore_classes}}},
      {"detector",
       {{"type", Choice(&o.detector.type, kDetectorTypes)},
        {"model", &o.detector.model},
        {"model_config", &o.detector.model_config},
        {"class_names", &o.detector.class_names},
        {"score_threshold", &o.detector.score_threshold, 0.0, 1.0},
        {"nms_threshold", &o.detector.nms_threshold, 0.0, 1.0},
        {"input_size", &o.detector.input_size, 32, 4096}}},
      {"motion",
       {{"translation_sigma_per_m", &o.motion.translation_sigma_per_m, 1e-6, 10.0},
        {"rotation_sigma_per_rad", &o.motion.rotation_sigma_per_rad, 1e-6, 10.0},
        {"rotation_sigma_per_m", &o.motion.rotation_sigma_per_m, 0.0, 10.0},
        {"min_translation_sigma_m", &o.motion.min_translation_sigma_m, 1e-6, 10.0},
        {"min_rotation_sigma_rad", &o.motion.min_rotation_sigma_rad, 1e-6, 10.0},
        {"calibrate_scale", &o.motion.calibrate_scale}}},
      {"keyframes", {{"distance_m", &o.keyframes.distance_m, 0.0, 100.0},
                     {"angle_deg", &o.keyframes.angle_deg, 0.0, 180.0}}},
      {"rooms", {{"min_virtual_distance_m", &o.rooms.min_virtual_distance_m, 0.1, 100.0},
                 {"virtual_push_m", &o.rooms.virtual_push_m, 0.01, 100.0},
                 {"outside_margin_m", &o.rooms.outside_margin_m, 0.0, 10.0},
                 {"share_walls", &o.rooms.share_walls},
                 {"corner_deg", &o.rooms.corner_deg, 0.0, 90.0},
                 {"push_by_sight", &o.rooms.push_by_sight},
                 {"confirm_keyframes", &o.rooms.confirm_keyframes, 1, 1000},
                 {"doorway_m", &o.rooms.doorway_m, 0.0, kBig},
                 {"open_span_m", &o.rooms.open_span_m, 0.0, kBig},
                 {"leave_when_outside", &o.rooms.leave_when_outside},
                 {"enter_through_virtual_sides", &o.rooms.enter_through_virtual_sides},
                 {"close_open_ends", &o.rooms.close_open_ends},
                 {"off_axis_deg", &o.rooms.off_axis_deg, 0.0, 45.0},
                 {"min_part_m", &o.rooms.min_part_m, 0.0, kBig}}},
      {"association", {{"object_chi2", &o.association.object_chi2, 0.01, 1000.0},
                       {"wall_rho_m", &o.association.wall_rho_m, 0.0, 10.0},
                       {"wall_theta_deg", &o.association.wall_theta_deg, 0.0, 90.0},
                       {"wall_theta_probability", &o.association.wall_theta_probability, 0.0, 0.999999},
                       {"min_object_observations", &o.association.min_object_observations, 1, 1000000},
                       {"cross_class_m", &o.association.cross_class_m, 0.0, 10.0},
                       {"confused_object_share", &o.association.confused_object_share, 0.0, 1.0},
                       {"object_view_correlation", &o.association.object_view_correlation, 0.0, 1.0},
                       {"object_max_m", &o.association.object_max_m, 0.0, kBig}}},
      {"backend", {{"optimise_every_keyframes", &o.backend.optimise_every_keyframes, 1, 100000},
                   {"max_iterations", &o.backend.max_iterations, 1, 10000},
                   {"huber_delta", &o.backend.huber_delta, 1e-3, kBig},
                   {"entry_prior_sigma_m", &o.backend.entry_prior_sigma_m, 1e-6, 100.0},
                   {"entry_prior_sigma_deg", &o.backend.entry_prior_sigma_deg, 1e-6, 180.0},
                   {"background", &o.backend.background},
                   {"max_room_poses", &o.backend.max_room_poses, 10, 1000000},
                   {"marginal_priors", &o.backend.marginal_priors},
                   {"square_sigma_deg", &o.backend.square_sigma_deg, 0.0, 90.0},
                   {"square_gate_deg", &o.backend.square_gate_deg, 0.0, 45.0},
                   {"graph", Choice(&o.backend.graph, kGraphModes)},
                   {"final_global", &o.backend.final_global},
                   {"final_scale_sigma", &o.backend.final_scale_sigma, 0.0, 1.0},
                   {"wall_thickness_sigma_m", &o.backend.wall_thickness_sigma_m, 0.0, 1.0}}},
      {"loop_closure", {{"enabled", &o.loop_closure.enabled},
                        {"any_room", &o.loop_closure.any_room},
                        {"corridor_max_width_m", &o.loop_closure.corridor_max_width_m, 0.1, 100.0},
                        {"corridor_parallel_deg", &o.loop_closure.corridor_parallel_deg, 0.0, 90.0},
                        {"corridor_distance_m", &o.loop_closure.corridor_distance_m, 0.0, 100.0},
                        {"corridor_angle_deg", &o.loop_closure.corridor_angle_deg, 0.0, 180.0},
                        {"relocalise_rho_m", &o.loop_closure.relocalise_rho_m, 0.0, 100.0},
                        {"check", &o.loop_closure.check},
                        {"check_probability", &o.loop_closure.check_probability, 0.5, 0.999999},
                        {"split_rejected", &o.loop_closure.split_rejected}}},
  };
}

void ReadField(const JsonNode& node, const Field& field) {
  auto in_range = [&](double value) {
    if (value < field.min || value > field.max) {
      node.Fail("must lie in [" + Json(field.min).dump() + ", " + Json(field.max).dump() + "]");
    }
  };
  std::visit(
      [&](auto& target) {
        using V = std::decay_t<decltype(target)>;
        if constexpr (std::is_same_v<V, EnumField>) {
          const std::string name = node.String();
          if (!target.set(name)) node.Fail("'" + name + "' is not one of " + target.choices);
          return;
        } else {
        using T = std::remove_pointer_t<V>;
        if constexpr (std::is_same_v<T, double>) {
          *target = node.Number();
          in_range(*target);
        } else if constexpr (std::is_same_v<T, int>) {
          *target = node.Integer();
          in_range(*target);
        } else if constexpr (std::is_same_v<T, bool>) {
          *target = node.Bool();
        } else {
          *target = node.String();
        }
        }
      },
      field.value);
}

void CheckConsistency(const SlamOptions& o, const std::string& file) {
  auto fail = [&](const char* key, const char* message) {
    throw InputError::AtKey(file, key, message);
  };
  if (o.cloud.min_depth_m >= o.cloud.max_depth_m) fail("cloud.min_depth_m", "must be below max_depth_m");
  if (o.walls.top_row_fraction >= o.walls.bottom_row_fraction) {
    fail("walls.top_row_fraction", "must be below bottom_row_fraction");
  }
  if (o.walls.min_point_height_m >= o.walls.max_point_height_m) {
    fail("walls.min_point_height_m", "must be below max_point_height_m");
  }
  if (o.objects.min_cuboid_depth_m > o.objects.max_cuboid_depth_m) {
    fail("objects.min_cuboid_depth_m", "must not exceed max_cuboid_depth_m");
  }
  try {
    ParseClassFootprints(o.objects.footprints);
  } catch (const std::invalid_argument& e) {
    fail("objects.footprints", e.what());
  }
  if (o.detector.type == DetectorType::kYolo && o.detector.model.empty()) {
    fail("detector.model", "the yolo detector needs a model file (.weights with a .cfg, or .onnx)");
  }
}

SlamOptions FromNode(const JsonNode& root) {
  const std::string& file_label = root.file();
  if (!root.IsObject()) root.Fail("expected a JSON object");
  SlamOptions options;
  const std::vector<Section> sections = Describe(options);
  std::vector<std::string_view> section_names = {"format"};
  for (const Section& s : sections) section_names.push_back(s.name);
  for (const auto& [name, unused] : root.raw().items()) {
    bool known = false;
    for (const std::string_view s : section_names) known = known || s == name;
    if (!known) throw InputError::AtKey(file_label, name, "unknown section");
  }
  if (const auto format = root.Find("format"); format && format->String() != kFormat) {
    format->Fail(std::string("expected \"") + kFormat + "\"");
  }
  for (const Section& section : sections) {
    const auto node = root.Find(section.name);
    if (!node) continue;
    if (!node->IsObject()) node->Fail("expected an object");
    for (const auto& [key, unused] : node->raw().items()) {
      const Field* field = nullptr;
      for (const Field& f : section.fields) field = (key == f.key) ? &f : field;
      if (!field) throw InputError::AtKey(file_label, std::string(section.name) + "." + key, "unknown key");
      ReadField((*node)[key], *field);
    }
  }
  CheckConsistency(options, file_label);
  return options;
}

}  // namespace

SlamOptions SlamOptions::FromJson(const std::string& text, const std::string& file_label) {
  return FromNode(JsonNode::Parse(text, file_label));
}

SlamOptions SlamOptions::FromFile(const std::filesystem::path& path) {
  return FromNode(JsonNode::ParseFile(path, kMaxSettingsFileBytes));
}

SlamOptions SlamOptions::Load(const std::filesystem::path& path_or_empty) {
  return path_or_empty.empty() ? SlamOptions() : FromFile(path_or_empty);
}

std::string SlamOptions::ToJson() const {
  SlamOptions copy = *this;
  Json root = {{"format", kFormat}};
  for (const Section& section : Describe(copy)) {
    Json values = Json::object();
    for (const Field& field : section.fields) {
      std::visit(
          [&](const auto& target) {
            if constexpr (std::is_same_v<std::decay_t<decltype(target)>, EnumField>) {
              values[field.key] = target.get();
            } else {
              values[field.key] = *target;
            }
          },
          field.value);
    }
    root[section.name] = values;
  }
  return root.dump(2) + "\n";
}

}  // namespace roomslam
