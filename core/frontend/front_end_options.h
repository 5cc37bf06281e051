#pragma once

#include <string>

#include "core/common/enum_table.h"

namespace roomslam {

// The front-end's parameters (paper, Sections III-C and III-D), part of the configuration file
// (core/slam/slam_options.h reads it; docs/configuration.md explains each one).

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
  // Runs of a line across gaps of at most this (a doorway) count their lengths together towards
  // min_line_length_m: the stubs either side of a door. 0: each run on its own. Not in the paper.
  double doorway_gap_m = 1.0;
  double group_rho_m = 0.12;            // lines of different rows closer than these are grouped
  double group_theta_deg = 6.0;
  int min_group_lines = 2;              // a group of more lines than one is a wall
  // A wall reaches the ceiling: a line that the rows above it see past over more than this share
  // of its length is a low face (a sofa's back, a counter), not a wall; 1: never (not in the paper)
  double seen_over_share = 0.5;
  double seen_over_margin_m = 0.25;     // what is seen past the line lies at least this far behind it
  // Rays from above that read nothing where a wall would meet them no farther than the line's own
  // readings and within this angle of its normal also see past it, where nothing above reads
  // the line (a low face at the edge of the sensor's reach); 0: never. Not in the paper.
  double seen_over_empty_incidence_deg = 60.0;
  bool mask_detected_objects = true;    // ignore pixels inside object boxes (not in the paper)
  double sigma_rho_m = 0.05;            // wall measurement noise Q_w used in optimisation
  double sigma_theta_deg = 2.0;
};

struct ObjectMeasurementOptions {       // paper, Section III-C
  double min_score = 0.5;
  double box_margin = 0.15;             // fraction of the box trimmed at each side
  double min_cuboid_depth_m = 0.4;      // the cuboid behind the box's front face is twice as deep
  double max_cuboid_depth_m = 1.5;      // as the box is wide, within these bounds
  double max_guessed_depth_m = 0.8;     // an object showing one face is taken this deep at most,
                                        // unless its class has a footprint below
  // Typical footprints of classes much longer than deep (name:LENGTHxWIDTH in metres, comma-
  // separated, any spelling; "" for none): an object showing one face is as deep as the side of
  // its footprint that its face is not. Not in the paper.
  std::string footprints = "bed:2.0x1.4,sofa:2.0x0.9,dining table:1.6x0.9,bench:1.2x0.45,tvmonitor:1.0x0.2";
  double max_top_resolution_m = 0.15;   // a top is read where one pixel row spans at most this
  // Angles at the camera, turned into pixels with the intrinsics, so that they mean the same at
  // any image size (a detector's boxes are only known to some fraction of the image).
  double border_margin_deg = 0.9;       // boxes this close to the left or right border: skipped
  double border_box_fraction = 0.15;    // plus this fraction of the box's width: may be cut,
                                        // where the object's middle along its face is unsure
  double cut_box_sigma_scale = 10.0;    // boxes cut at the top or bottom: their sigma times this
  double hidden_beside_sigma_scale = 1.0;  // half of what a box beside it may hide, times this,
                                        // adds to an object's sigma (not in the paper)
  double min_box_deg = 1.75;            // narrower or lower boxes are skipped
  double max_distance_m = 4.0;          // objects whose front is farther are skipped
  int min_points = 25;
  double min_sigma_m = 0.05;            // floor of the point standard deviation
  double sample_spacing_deg = 0.44;     // the box is read on a grid of this spacing (2 px at 320x240)
  double wall_exclusion_m = 0.1;        // points this close to a wall seen in the frame are not
                                        // the object's (not in the paper)
  // Classes that move (comma-separated, any spelling): their boxes still mask walls and occlude
  // other objects, but they are not measured as map objects. Not in the paper.
  std::string ignore_classes = "person";
};

enum class DetectorType { kFile, kYolo, kNone };
inline constexpr EnumTable<DetectorType, 3> kDetectorTypes{
    {{{DetectorType::kFile, "file"}, {DetectorType::kYolo, "yolo"}, {DetectorType::kNone, "none"}}}};

struct DetectorOptions {
  DetectorType type = DetectorType::kFile;  // file (detections.txt), yolo, none
  std::string model;                    // yolo: .weights (Darknet) or .onnx
  std::string model_config;             // yolo: Darknet .cfg (empty for ONNX)
  std::string class_names;              // yolo: one class name per line (default: COCO)
  double score_threshold = 0.5;
  double nms_threshold = 0.45;
  int input_size = 416;
};

// What the measuring front-end (core/frontend/front_end.h) takes.
struct FrontEndOptions {
  CloudOptions cloud;
  WallDetectorOptions walls;
  ObjectMeasurementOptions objects;
};

}  // namespace roomslam
