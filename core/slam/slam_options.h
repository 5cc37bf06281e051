#pragma once

#include <filesystem>
#include <string>

namespace roomslam {

// Every parameter of the method, one plain structure per part, nested into SlamOptions. The
// defaults here are the defaults of assets/config/default.json (a test keeps the two equal);
// docs/configuration.md explains each one.

struct CloudOptions {
  double min_depth_m = 0.4;  // readings outside [min, max] are dropped
  double max_depth_m = 5.0;
};

struct WallDetectorOptions {            // paper, Section III-D
  int rows_sampled = 8;                 // image rows fitted with RANSAC...
  double top_row_fraction = 0.04;       // ...spread between these fractions of the image height,
  double bottom_row_fraction = 0.42;    // the upper rows, above most furniture
  double min_point_height_m = 0.2;      // points outside this band (floor, ceiling) are dropped
  double max_point_height_m = 2.3;
  double ransac_distance_m = 0.03;
  int ransac_iterations = 100;
  int max_lines_per_row = 3;            // the paper finds 0 to 2; a corner view can show 3
  // Every n-th pixel of a row is read, n the pixels this angle spans (1 at 320x240): the
  // thresholds in points below then mean the same at any image size.
  double column_spacing_deg = 0.22;
  int min_inliers = 12;
  double min_line_length_m = 0.6;       // shorter lines are discarded
  double max_gap_m = 0.4;               // a line's inliers are split at larger gaps
  double group_rho_m = 0.12;            // lines of different rows closer than these are grouped
  double group_theta_deg = 6.0;
  int min_group_lines = 2;              // a group of more lines than one is a wall
  bool mask_detected_objects = true;    // ignore pixels inside object boxes (not in the paper)
  double sigma_rho_m = 0.05;            // wall measurement noise Q_w used in optimisation
  double sigma_theta_deg = 2.0;
};

struct ObjectMeasurementOptions {       // paper, Section III-C
  double min_score = 0.5;
  double box_margin = 0.15;             // fraction of the box trimmed at each side
  double min_cuboid_depth_m = 0.4;      // the cuboid behind the box's front face is twice as deep
  double max_cuboid_depth_m = 1.5;      // as the box is wide, within these bounds
  double max_guessed_depth_m = 0.8;     // an object showing one face is taken this deep at most
  // Angles at the camera, turned into pixels with the intrinsics, so that they mean the same at
  // any image size (a detector's boxes are only known to some fraction of the image).
  double border_margin_deg = 0.9;       // boxes this close to the left or right border: skipped
  double cut_box_sigma_scale = 10.0;    // boxes cut at the top or bottom: their sigma times this
  double min_box_deg = 1.75;            // narrower or lower boxes are skipped
  double max_distance_m = 4.0;          // objects whose front is farther are skipped
  int min_points = 25;
  double min_sigma_m = 0.05;            // floor of the point standard deviation
  double sample_spacing_deg = 0.44;     // the box is read on a grid of this spacing (2 px at 320x240)
  double wall_exclusion_m = 0.1;        // points this close to a wall seen in the frame are not
                                        // the object's (not in the paper)
};

struct DetectorOptions {
  std::string type = "file";            // file (detections.txt), yolo, none
  std::string model;                    // yolo: .weights (Darknet) or .onnx
  std::string model_config;             // yolo: Darknet .cfg (empty for ONNX)
  std::string class_names;              // yolo: one class name per line (default: COCO)
  double score_threshold = 0.5;
  double nms_threshold = 0.45;
  int input_size = 416;
};

struct MotionOptions {                  // odometry noise assumed by the back-end
  double translation_sigma_per_m = 0.03;
  double rotation_sigma_per_rad = 0.06;
  double rotation_sigma_per_m = 0.015;
  double min_translation_sigma_m = 0.003;
  double min_rotation_sigma_rad = 0.003;
};

struct KeyframeOptions {
  double distance_m = 0.15;             // a new graph node after this much motion...
  double angle_deg = 8.0;               // ...or this much turning
};

struct RoomOptions {                    // paper, Section III-F
  double min_virtual_distance_m = 2.0;  // the constant of createRoom
  double virtual_push_m = 0.5;          // the constant of DetectRoom
  double outside_margin_m = 0.3;        // a wall seen beyond a real wall belongs to another room
  bool share_walls = true;              // a virtual wall turning real may reuse a neighbour's wall
  int confirm_keyframes = 3;            // graph poses that must see a line before a virtual
                                        // wall takes it (not in the paper)
};

struct AssociationOptions {             // paper, Section III-G
  double object_chi2 = 5.99;            // chi2(2, 0.95)
  double wall_rho_m = 0.2;
  double wall_theta_deg = 25.0;
  // Objects seen fewer times stay in the graph but out of the map (a stray measurement is not
  // an object). Not in the paper.
  int min_object_observations = 2;
};

struct BackEndOptions {                 // paper, Section III-I
  int optimise_every_keyframes = 4;
  int max_iterations = 15;
  double huber_delta = 2.0;             // robust loss on object and wall residuals
  double entry_prior_sigma_m = 0.3;     // the prior holding a room's first pose of a visit
  double entry_prior_sigma_deg = 6.0;
  bool background = false;              // optimise in a worker thread (the viewer)
  int max_room_poses = 300;             // a room's graph keeps this many poses of a long visit;
                                        // older ones retire into landmark priors (not in the paper)
  std::string graph = "room";           // room: one graph per room (RoomSLAM); global: one graph
                                        // of everything (the baseline of `roomslam bench`)
};

struct LoopClosureOptions {             // paper, Section III-H
  bool enabled = true;
  bool any_room = true;                 // any known room, not only corridors (not in the paper)
  double corridor_max_width_m = 2.5;
  double corridor_parallel_deg = 10.0;
  double corridor_distance_m = 1.0;     // two corridors are the same within these
  double corridor_angle_deg = 15.0;
  double relocalise_rho_m = 1.0;        // wall gate when re-entering a known room
};

struct SlamOptions {
  CloudOptions cloud;
  WallDetectorOptions walls;
  ObjectMeasurementOptions objects;
  DetectorOptions detector;
  MotionOptions motion;
  KeyframeOptions keyframes;
  RoomOptions rooms;
  AssociationOptions association;
  BackEndOptions backend;
  LoopClosureOptions loop_closure;

  // Reads a configuration file (roomslam-config/1 JSON) over the defaults: keys it omits keep
  // their defaults, an unknown key or a value out of range throws InputError naming the key.
  static SlamOptions FromFile(const std::filesystem::path& path);
  static SlamOptions FromJson(const std::string& text, const std::string& file_label);
  // The whole configuration as JSON, every key present.
  std::string ToJson() const;
};

}  // namespace roomslam
