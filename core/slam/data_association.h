#pragma once

#include <algorithm>
#include <functional>
#include <optional>
#include <vector>

#include "core/common/pose2.h"
#include "core/types/measurements.h"
#include "core/slam/slam_map.h"

namespace roomslam {

// Data association (paper, Section III-G), against the current room only.

struct WallGates {
  double rho_m = 0.2;
  double theta_rad = 0.436;  // 25 degrees: the paper's, and the widest
  // Each wall's angle gate where narrower than theta_rad (HeadingGate::Gate); empty: theta_rad
  // for every wall.
  std::function<double(int wall)> theta_of = nullptr;
  double Theta(int wall) const { return theta_of ? std::min(theta_rad, theta_of(wall)) : theta_rad; }
  // The gates for comparing a line with `wall`.
  WallGates For(int wall) const { return {rho_m, Theta(wall), {}}; }
};

// The cost of matching a measured line with a predicted one (both robot frame, canonical):
// |rho difference| / rho gate + |theta difference| / theta gate, when both are under their
// gates; nullopt otherwise.
std::optional<double> WallGateCost(const WallLine& predicted, const WallLine& measured, const WallGates& gates);

// The room's wall (its index 0..3 in the room) that a measurement belongs to: a real wall when
// both |rho difference| and |theta difference| (eq. 6, robot frame, angles wrapped) are under the
// gates, the closest such; failing that, a virtual wall facing the same way within the angle gate
// (a virtual wall's rho is made up, so only its direction can be compared).
std::optional<int> AssociateWall(const SlamMap& map, const Room& room, const Pose2& robot,
                                 const WallMeasurement& measurement, const WallGates& gates);

// A real free wall of the room that lies nearer the measured line than real side `side` (both
// under the gates; eq. 6's cost), and along whose seen part at least half the measured segment
// lies: the face of a cupboard measured again, which the wide gate of a re-entry would otherwise
// let reach the wall behind it. The nearest such, or nullopt. Not in the paper.
std::optional<int> NearerFreeWall(const SlamMap& map, const Room& room, const Pose2& robot,
                                  const WallMeasurement& measurement, int side, const WallGates& gates);

// A virtual side of room `room_id` about to turn real may already exist as a real wall of a
// neighbouring room (the two rooms share it): that wall, within the gates, the closest.
// Reusing it keeps rooms from overlapping. Not in the paper. The measured stretch must reach
// within SlamMap::kFaceM of what was seen of that wall: a line that merely continues another
// room's wall far along it (a cupboard's face in line with the next room's wall, metres away)
// is not that wall; nor is a wall that the measured line meets at a corner (MeetAtCorner, at
// more than `corner_rad`).
std::optional<int> SharedWall(const SlamMap& map, int room_id, const Pose2& robot, const WallMeasurement& measurement,
                              const WallGates& gates, double corner_rad);

// Whether the measured segment from-to (world frame) on `line` and the seen part of `wall` lie on
// either side of the point where the two lines cross, neither reaching more than 0.3 m past it,
// the lines more than `min_angle_rad` apart: two walls meeting at a corner (the hall's end wall
// and the next room's leaning wall), not one wall seen from two rooms whose headings drifted
// apart. Not in the paper.
bool MeetAtCorner(const Wall& wall, const WallLine& line, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                  double min_angle_rad);

// The object a measurement belongs to: squared Mahalanobis distance (eq. 4) with
// S = R^-1 Sigma_o R^-T + Q (eq. 5, Q the rigid-body covariance) under `chi2`, the smallest, of
// the measurement's class; failing one of its class, the nearest of another class whose centre
// is also within `cross_class_m` of the measured one (two objects cannot stand in one place;
// 0: the paper's same-class association).
// Not in the paper: with `max_m` above 0, no object farther from the measured position than
// max_m, or than the measurement's box is wide if wider, is in the gate.
std::optional<int> AssociateObject(const SlamMap& map, const Room& room, const Pose2& robot,
                                   const ObjectMeasurement& measurement, double chi2, double cross_class_m = 0.0,
                                   double max_m = 0.0);

// What became of each of one frame's object measurements.
struct ObjectAssignment {
  std::optional<int> object;  // the object it joins; none: a new object
  bool duplicate = false;     // a second box on an object already measured in this frame: dropped
};

// The frame's measurements matched as a whole: AssociateObject's gates and costs, the cheapest
// pairs first, each object taking at most one measurement of the frame (two boxes in one image
// are two objects: two chairs at a table must not join one chair between them). A measurement
// whose gated objects all went to cheaper pairs is a new object, unless it was placed within
// half a box's width (at least `cross_class_m`) of the measurement that took one of them: a
// second box on the same object, dropped (never with `cross_class_m` 0).
// Not in the paper, which matches each measurement alone.
std::vector<ObjectAssignment> AssignObjects(const SlamMap& map, const Room& room, const Pose2& robot,
                                            const std::vector<const ObjectMeasurement*>& measurements, double chi2,
                                            double cross_class_m, double max_m = 0.0);

// Whether `minor` is `major` under another class: a detector that called the object by another
// name in a few frames made a second object of it, placed off by that class's shape (a sofa's
// end measured as a chair's front lies 0.6 m from the sofa's centre). Such an object lies within
// half of the bigger one's widest box, was measured from at most `share` of the graph poses that
// measured the bigger one and never from one of them, and in none of its graph poses' frames
// (Keyframe::detected) did the detector give a box of the bigger one's class: two objects side
// by side are seen together (a chair at a table is measured where the table, behind it, is
// seen but not measured). Judged once the smaller one is measured from `min_observations` graph
// poses (an object is confirmed then): every object is first measured where its neighbour was
// not. Not in the paper.
bool ConfusedFor(const SlamMap& map, const Object& minor, const Object& major, double share, int min_observations);

// How many graph poses measured both objects.
int PosesMeasuringBoth(const Object& a, const Object& b);

// Eq. (4)-(5) for one pair, for tests and diagnostics.
double SquaredMahalanobis(const Object& object, const Pose2& robot, const ObjectMeasurement& measurement);

}  // namespace roomslam
