#pragma once

#include <filesystem>
#include <string>

#include "core/frontend/front_end_options.h"

namespace roomslam {

// Every parameter of the method, one plain structure per part, nested into SlamOptions (the
// front-end's parts are in core/frontend/front_end_options.h). The defaults here are the
// defaults of assets/config/default.json (a test keeps the two equal); docs/configuration.md
// explains each one.

struct MotionOptions {                  // odometry noise assumed by the back-end
  double translation_sigma_per_m = 0.03;
  double rotation_sigma_per_rad = 0.06;
  double rotation_sigma_per_m = 0.015;
  double min_translation_sigma_m = 0.003;
  double min_rotation_sigma_rad = 0.003;
  // Not in the paper: the odometry's scale error (a wheel radius a percent or two off) is
  // estimated from the graph poses of each room the robot leaves, and its readings' distances
  // corrected from then on.
  bool calibrate_scale = true;
};

struct KeyframeOptions {
  double distance_m = 0.15;             // a new graph node after this much motion...
  double angle_deg = 8.0;               // ...or this much turning
};

struct RoomOptions {                    // paper, Section III-F
  double min_virtual_distance_m = 2.0;  // the constant of createRoom
  double virtual_push_m = 0.5;          // the constant of DetectRoom
  double outside_margin_m = 0.3;        // a wall seen beyond a real wall belongs to another room
  // Not in the paper: the robot leaves across a real wall when it is more than outside_margin_m
  // beyond it, whether or not the last step crossed the line (it entered within the margin, or
  // a correction moved it), and a step back in across the line is not leaving.
  bool leave_when_outside = true;
  // Not in the paper: crossing a virtual side into a known room's outline is entering that room,
  // and a crossed side is pushed no further than where a known room begins beyond it.
  bool enter_through_virtual_sides = true;
  bool share_walls = true;              // a virtual wall turning real may reuse a neighbour's wall
  // Not in the paper: ...unless the two lines, more than this apart, cross between the measured
  // stretch and the wall's seen part (two walls meeting at a corner; the headings of two rooms'
  // estimates drift apart by less).
  double corner_deg = 2.5;
  bool push_by_sight = true;            // virtual walls pushed out to what the camera saw beyond
                                        // them (not in the paper)
  int confirm_keyframes = 3;            // graph poses that must see a line before a virtual
                                        // wall takes it (not in the paper)
  // Not in the paper: the path may cross a real wall's line this far beyond the part of it that
  // was seen (a doorway at the end of a wall); crossing further out means the line was not the
  // room's boundary there (a half wall, a cupboard's face), so it is set aside as a free wall
  // and the side turns virtual again, if the camera saw through the line there over more than
  // open_span_m (a part of the wall the camera did not see, looking along it, is not a gap).
  double doorway_m = 1.0;
  double open_span_m = 2.0;
  // Not in the paper: a virtual side whose two neighbours the camera saw through past their ends
  // over more than open_span_m turns real where they end (an opening as wide as the room), so
  // that the robot passing it enters another room (CloseOpenEnd).
  bool close_open_ends = true;
  // Not in the paper: a room is built along the building's dominant wall directions; a wall
  // more than this off them (a diagonal wall) does not turn a new room but is kept as a free
  // wall of it.
  double off_axis_deg = 15.0;
  // Not in the paper: two free walls at right angles making an inner corner inside a room, each
  // seen at least this long, split it into two quadrilateral parts (an L-shaped room).
  double min_part_m = 1.0;
};

struct AssociationOptions {             // paper, Section III-G
  double object_chi2 = 5.99;            // chi2(2, 0.95)
  double wall_rho_m = 0.2;
  double wall_theta_deg = 25.0;
  // Not in the paper: a measured line is another wall than the one it is compared with when
  // their angles differ by more than the chi-square bound at this probability of two lines'
  // sigma and the heading's drift since that wall was last measured (HeadingGate), and never by
  // more than wall_theta_deg. 0: the paper's gate alone.
  double wall_theta_probability = 0.999;
  // An object enters the graph and the map once measured from this many graph poses; until
  // then it is a candidate, so a false detection neither pulls the poses nor shows. Not in the
  // paper.
  int min_object_observations = 3;
  // A measurement joins an object of another class within the gate and this close to it when
  // none of its own class is in the gate (a detector calls one chair a sofa now and then, and
  // two objects cannot stand in one place); an object's class is the majority of its
  // measurements'. 0: the paper's same-class association. Not in the paper.
  double cross_class_m = 0.3;
  // An object measured from at most this share of the graph poses that measured a bigger one,
  // never from one of them, within half the bigger one's widest box of it, and where the
  // detector gave no box of the bigger one's class, is the bigger one under another class: once
  // confirmed, it is dropped, with its measurements, which placed it by the other class's shape
  // (0: never). Not in the paper.
  double confused_object_share = 0.25;
  // Measurements of an object from about one direction share that view's bias (the depth of a
  // face seen alone, a top out of sight): n of them count as n / (1 + (n - 1) rho) measurements
  // (0: independent, as in the paper). Not in the paper.
  double object_view_correlation = 0.5;
  // A measurement joins no object farther than this from it, or than the box is wide if wider:
  // the paper's gate, from the rigid-body covariance, reaches about 2.4 m for a chair and took
  // in the next chair along a table 1.9 m off; measurements of one object fall within about a
  // metre of each other (partial views of a 2 m sofa placed up to 0.75 m off). 0: the paper's
  // gate alone. Not in the paper.
  double object_max_m = 1.5;
};

// Which graphs the back-end optimises.
enum class GraphMode {
  kRoom,    // one graph per room (RoomSLAM)
  kGlobal,  // one graph of everything (the baseline of `roomslam bench`)
};
inline constexpr EnumTable<GraphMode, 2> kGraphModes{{{{GraphMode::kRoom, "room"}, {GraphMode::kGlobal, "global"}}}};

struct BackEndOptions {                 // paper, Section III-I
  int optimise_every_keyframes = 4;
  int max_iterations = 15;
  double huber_delta = 2.0;             // robust loss on object and wall residuals
  double entry_prior_sigma_m = 0.3;     // the prior holding a room's first pose of a visit
  double entry_prior_sigma_deg = 6.0;
  bool background = false;              // optimise in a worker thread (the viewer)
  int max_room_poses = 300;             // a room's graph keeps this many poses of a long visit;
                                        // older ones retire into landmark priors (not in the paper)
  // Not in the paper: a finished visit leaves on each landmark of the room's graph a prior of
  // its marginal covariance there (Ceres' Covariance, the visit's first pose held), which
  // carries the uncertainty of the visit's poses; false: the sum of the measurements'
  // information at the final estimates, as if the poses were known.
  bool marginal_priors = true;
  GraphMode graph = GraphMode::kRoom;
  // Not in the paper: at the end of the run, one optimisation of every graph pose, real wall and
  // object together, from the per-room estimates (RoomSlam::Finish).
  bool final_global = true;
  // In that graph, one scale on every odometry translation, estimated with a prior of 1 and this
  // sigma: the rooms measure how far the robot went between their walls. 0: the odometry as
  // calibrated online (motion.calibrate_scale).
  double final_scale_sigma = 0.05;
  // Not in the paper: the walls of a room that lie within square_gate_deg of square to each
  // other (parallel or at right angles, about the direction most of their seen length takes)
  // are held square to a direction of the room's own in its graphs, this loosely. Built walls
  // are square far more tightly than odometry keeps its heading through a turn, so a wall first
  // seen after one (the far side of a large room) is not placed with the turn's heading error.
  // 0: off.
  double square_sigma_deg = 1.0;
  double square_gate_deg = 6.0;
  // Not in the paper: a wall is as thick as a wall is, and a line measured from the other side
  // of a wall than its first measurement is its other face, nearer by the wall's thickness, a
  // parameter of each graph that holds such a measurement, with a prior of 0 and this sigma (at
  // least 0). 0: one line seen alike from both sides, as in the paper.
  double wall_thickness_sigma_m = 0.5;
};

// What the back-end's graphs take: the measurements' noise models and the solver's settings.
struct GraphOptions {
  MotionOptions motion;
  BackEndOptions backend;
  double wall_sigma_rho_m = WallDetectorOptions{}.sigma_rho_m;
  double wall_sigma_theta_deg = WallDetectorOptions{}.sigma_theta_deg;
};

struct LoopClosureOptions {             // paper, Section III-H
  bool enabled = true;
  bool any_room = true;                 // any known room, not only corridors (not in the paper)
  double corridor_max_width_m = 2.5;
  double corridor_parallel_deg = 10.0;
  double corridor_distance_m = 1.0;     // two corridors are the same within these
  double corridor_angle_deg = 15.0;
  double relocalise_rho_m = 1.0;        // wall gate when re-entering a known room
  // Not in the paper: a loop is kept only if its optimisation leaves the new visit's
  // measurements of the room's old landmarks within the chi-square bound at this probability.
  bool check = true;
  double check_probability = 0.999;
  // After a rejected loop, the visit's graph poses leave the room for a room of their own (the
  // robot was not where it seemed); false: the visit stays, only the loop's optimisation is
  // not kept.
  bool split_rejected = false;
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

  FrontEndOptions front_end() const { return {cloud, walls, objects}; }
  GraphOptions graph() const { return {motion, backend, walls.sigma_rho_m, walls.sigma_theta_deg}; }

  // Reads a configuration file (roomslam-config/1 JSON) over the defaults: keys it omits keep
  // their defaults, an unknown key or a value out of range throws InputError naming the key.
  static SlamOptions FromFile(const std::filesystem::path& path);
  // FromFile, or the defaults for an empty path (`--config` not given).
  static SlamOptions Load(const std::filesystem::path& path_or_empty);
  static SlamOptions FromJson(const std::string& text, const std::string& file_label);
  // The whole configuration as JSON, every key present.
  std::string ToJson() const;
};

}  // namespace roomslam
