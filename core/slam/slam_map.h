#pragma once

#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2.h"
#include "core/types/map_snapshot.h"
#include "core/types/wall_line.h"

namespace roomslam {

// The mutable state of RoomSLAM (paper, Section III-A): walls, objects, rooms and the keyframes
// (graph poses) with the measurements associated to them. Ids are indices into the vectors.

struct Wall {
  int id = -1;
  WallLine line;            // world frame; kept as optimised (not re-canonicalised)
  bool real = false;        // has a measurement associated
  int observations = 0;
  std::vector<int> observers;  // keyframes that measured it, in order
  // A virtual wall turns real only after the same line was measured in several graph poses
  // (rooms.confirm_keyframes), so one stray line (a cupboard face the detector missed) does not.
  WallLine candidate;
  int candidate_count = 0;
  // What finished room visits measured of this wall, summarised (see RetireVisit): a prior at
  // `prior` with this information in (rho, theta). Zero information: no prior yet.
  WallLine prior;
  Eigen::Matrix2d prior_information = Eigen::Matrix2d::Zero();
  // How far the face seen from the side opposite `thickness_face` (the side the first
  // measurement came from, +1 or -1 as WallObservation::sign; 0: not yet estimated) lies nearer
  // that side's observers (backend.wall_thickness_sigma_m). Not in the paper.
  double thickness_m = 0.0;
  int thickness_face = 0;
  // How much nearer than the line a measurement from side `sign` sees the wall: the thickness
  // from the side opposite its face, else 0.
  double FaceOffset(int sign) const { return thickness_face != 0 && sign != thickness_face ? thickness_m : 0.0; }
  // A measurement of this wall as one of its line: a far-side face's moved out by the thickness,
  // as the whole map's chi2 and the g2o export compare it with eq. (2).
  WallLine AsLineMeasurement(const WallLine& measured, int sign) const {
    return {measured.rho + FaceOffset(sign), measured.theta};
  }
  // The part of the line measurements have covered (world frame, on the line), not in the
  // paper: where the robot saw the wall, as against the infinite line the method keeps.
  bool seen = false;
  Eigen::Vector2d seen_from = Eigen::Vector2d::Zero(), seen_to = Eigen::Vector2d::Zero();
  // Grows the seen part by a measured segment (its end points' feet on the line).
  void ExtendSeen(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  // How far along the line a point's foot lies outside the seen part (0 within; 0 if unseen).
  double BeyondSeen(const Eigen::Vector2d& point) const;
  double SeenLength() const { return seen ? (seen_to - seen_from).norm() : 0.0; }
  // How much of the segment a-b, its ends' feet on the line, lies within the seen part.
  double SeenOverlap(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // Where the camera saw through the line (a reading beyond it, the sight line crossing it):
  // counts per kOpenBinM of the line, keyed by the bin's place along it. Not in the paper.
  static constexpr double kOpenBinM = 0.2;
  std::map<int, int> open_bins;
  // Counts a sight line from `camera` to `reading` (world frame) if it crosses the line.
  void NoteSightLine(const Eigen::Vector2d& camera, const Eigen::Vector2d& reading);
  // The length of the stretch of the line around `point`'s foot that was seen through (bins
  // seen through at least twice, a single bin's gap bridged); 0 if it was not seen through there.
  double OpenSpan(const Eigen::Vector2d& point) const;
  // Where its points were: how many graph poses measured points on each kOpenBinM bin of the
  // line (keyed as open_bins). Not in the paper: the floor plan draws the wall where it is,
  // with its doorways, over the infinite line.
  std::map<int, int> covered_bins;
  // Counts the bins that the segment a-b (world frame, its ends' feet on the line) covers.
  void NoteCovered(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  // The stretches of the line covered in at least `min_count` graph poses (a gap of one bin
  // bridged), end points on the line as it is now, in order along it.
  std::vector<std::array<Eigen::Vector2d, 2>> CoveredPieces(int min_count) const;
  // Takes over what another wall found to be the same one has seen (the corridor merge).
  void Absorb(const Wall& other);
};

// The face of `wall` that a robot at `robot` sees, in the robot's frame (canonical): the wall's
// line, nearer by its thickness from the side opposite its face (Wall::FaceOffset).
WallLine SeenFace(const Wall& wall, const Pose2& robot);

struct Object {
  int id = -1;
  std::string class_name;
  std::string class_key;    // ObjectClassKey(class_name)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // Sigma_o of eq. (5)
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();  // of all measurements, world frame
  Eigen::Vector2d prior = Eigen::Vector2d::Zero();         // finished visits, summarised
  Eigen::Matrix2d prior_information = Eigen::Matrix2d::Zero();
  int room = -1;
  int observations = 0;         // graph poses that measured it
  double width_m = 0.0;         // the widest of its measurements' boxes, at the object's front
  std::vector<int> observers;
  // How often each class was measured (first spelling seen, count); class_name is the majority.
  std::vector<std::pair<std::string, int>> class_votes;
  void VoteClass(const std::string& name, int times = 1);
  // The spread of its measurements in the world frame (at the poses of their time): what the
  // measurement model does not know, a view's bias that changes with the view.
  Eigen::Vector2d measured_mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d measured_scatter = Eigen::Matrix2d::Zero();  // sum of outer products about the mean
  int measured_count = 0;
  void AddMeasured(const Eigen::Vector2d& world);
  // The sample covariance of the measurements, zero before three.
  Eigen::Matrix2d Spread() const;
  // Its measurements by the direction they looked from (world bearing, kViewBins bins): those
  // from one direction share that view's bias, so they count as correlated.
  static constexpr int kViewBins = 16;
  std::array<int, kViewBins> view_bins{};
  // How many of its measurements looked from about the direction of bin b (it and its neighbours).
  int SimilarViews(int bin) const;
  // Takes in another object found to be the same one: its information, prior, class votes,
  // measurement spread, views and observers (SlamMap::MergeObject re-points the observations).
  void Absorb(const Object& other);
};

struct Room {
  int id = -1;
  std::array<int, 4> walls{-1, -1, -1, -1};  // in order; corner k = walls k and k+1
  bool corridor = false;
  int merged_into = -1;     // a room found to be a known corridor again points to it
  std::vector<int> keyframes;
  // keyframes[active_from...] are the room's graph poses: the retired ones (finished visits)
  // are always a prefix, so finding the active ones costs nothing however long the run.
  std::size_t active_from = 0;
  std::vector<int> objects;
  int visits = 0;
  // Walls measured in the room that are none of its four sides: a diagonal wall, a half wall,
  // a side the robot walked past the end of, a wall of a room that is not a quadrilateral.
  // Candidates until seen from rooms.confirm_keyframes graph poses (real = false); once real,
  // landmarks of the room's graph and walls of the map. Not in the paper.
  std::vector<int> free_walls;
};

struct WallObservation {
  int wall = -1;
  WallLine measured;        // robot frame, canonical
  int sign = 1;             // +1 when eq. (2) gives rho >= 0 at association, else -1
};

struct ObjectObservation {
  int object = -1;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();        // robot frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // point covariance
  int view_bin = 0;                                          // Object::view_bins of its direction
};

struct Keyframe {
  int id = -1;
  int frame = 0;
  double timestamp = 0.0;
  Pose2 pose;               // r_i, world frame
  Pose2 odometry;           // z_r|i, as calibrated online (motion.calibrate_scale)
  Pose2 raw_odometry;       // the reading as it came (the whole-map graph scales it itself)
  int room = -1;
  bool entry = false;       // first keyframe of a visit to its room
  Pose2 entry_prior;        // where the previous room left the robot (entry keyframes)
  bool retired = false;     // its visit is over: its measurements live on in landmark priors
  std::vector<WallObservation> walls;
  std::vector<ObjectObservation> objects;
  std::vector<std::string> detected;  // FrontEndOutput::detected of its frame
};

class SlamMap {
 public:
  std::vector<Wall> walls;
  std::vector<Object> objects;
  std::vector<Room> rooms;
  std::vector<Keyframe> keyframes;

  int AddWall(const WallLine& line, bool real);
  int AddRoom(const std::array<int, 4>& walls);

  // Corner k of a room: the intersection of walls k and k+1. Parallel neighbours (a degenerate
  // room) fall back to the foot of wall k+1's normal on wall k.
  std::array<Eigen::Vector2d, 4> Corners(const Room& room) const { return Corners(room.walls); }
  std::array<Eigen::Vector2d, 4> Corners(const std::array<int, 4>& quadrilateral) const;

  // The room's floor as quadrilaterals that do not overlap (not in the paper). A room is one
  // quadrilateral unless two of its free walls, at right angles, make an inner corner inside
  // it: seen from near their meeting point outwards to the room's sides, each at least
  // min_part_m long (an L-shaped room). The corner's quadrant is then no floor of the room, and
  // the rest is cut along one of the two walls into two quadrilaterals, each four wall ids.
  std::vector<std::array<int, 4>> Parts(const Room& room) const;
  double min_part_m = 1.0;
  double off_axis_rad = 0.26;  // how far from a right angle the two walls may be
  bool Contains(const Room& room, const Eigen::Vector2d& point) const;
  // How far inside the room a point is: the smallest distance to its walls (negative outside),
  // in the part of the room that holds it best (see Parts).
  double InsideMargin(const Room& room, const Eigen::Vector2d& point) const;
  double Area(const Room& room) const;
  // Whether the point lies on the inner side of every real wall of the room, within `margin`.
  bool InsideRealWalls(const Room& room, const Eigen::Vector2d& point, double margin) const;
  // The same for a point seen from `eye`, except that a real wall seen over less than kFaceM
  // (it may be a face: a cupboard's taken for a side) whose line the sight line crosses more than
  // `beyond_seen` past the part of it that was seen does not count: the camera saw past its end,
  // to the wall behind it. Not in the paper.
  static constexpr double kFaceM = 1.5;
  // A wall behind a face lies at most kBehindFaceM behind the side, seen more than
  // kPastFaceEndM past the side's end.
  static constexpr double kBehindFaceM = 1.0, kPastFaceEndM = 0.3;
  bool SeenInsideRealWalls(const Room& room, const Eigen::Vector2d& eye, const Eigen::Vector2d& point,
                           double margin, double beyond_seen) const;
  // The signed distance of a point from wall k, positive towards the room's inside.
  double InwardDistance(const Room& room, int k, const Eigen::Vector2d& point) const;
  // Whether a point outside a real side (more than `margin`, at most kBehindFaceM), between the
  // side's two neighbours, is seen from `eye` past the side's seen end by more than
  // kPastFaceEndM: it may lie on the wall behind a face (a wardrobe's, a carton stack's) that was
  // taken for the side, whatever their lengths. Not in the paper.
  bool BehindFace(const Room& room, const Eigen::Vector2d& eye, const Eigen::Vector2d& point, double margin) const;
  // Whether a point lies inside (within `margin`) the two sides next to side k.
  bool BetweenNeighbours(const Room& room, int k, const Eigen::Vector2d& point, double margin) const;

  // The covariance an object observation enters a graph with: the measurement's plus the
  // object's spread turned into the keyframe's frame, times 1 + (n - 1) `view_correlation` for
  // the n measurements from about its direction (n correlated measurements then carry
  // n / (1 + (n - 1) rho) measurements' information, not n).
  Eigen::Matrix2d ObservationCovariance(const Keyframe& kf, const ObjectObservation& o) const;
  double view_correlation = 0.0;
  // An object is in the graphs (and the map) once measured from this many graph poses; before,
  // a candidate.
  int min_object_observations = 1;
  bool Confirmed(const Object& object) const {
    return object.room >= 0 && object.observations >= min_object_observations;
  }

  // Object `from` is object `into`: its observations become `into`'s, and it leaves the map
  // (no room, no observations). Not in the paper.
  void MergeObject(int from, int into);
  // Object `id` was never one: its observations are dropped, and it leaves the map. Not in
  // the paper.
  void DropObject(int id);

  // The building's dominant wall direction modulo 90 degrees, in (-pi/4, pi/4]: the
  // seen-length-weighted circular mean of 4 theta over the real walls. nullopt before any wall
  // was seen.
  std::optional<double> DominantDirection() const;

  // Objects measured from fewer than `min_observations` graph poses are left out.
  MapSnapshot Snapshot(int current_room, const std::string& method, int min_observations = 1) const;

  // Ends the current visit of a room: the measurements of its keyframes are folded into their
  // landmarks' priors (information J^T Q^-1 J at the current estimates, with eq. (1) and (2)'s
  // Jacobians), and the keyframes leave the room's graph. The room's graph thus holds one visit
  // at a time, however often the room is revisited. With keep_newest > 0, only the keyframes
  // beyond the newest keep_newest retire: a window over a long visit. Not in the paper.
  // With `marginals` (covariances from the room's graph, see GraphJob::Covariances), each
  // landmark they cover takes its marginal as its prior instead: the room's graph held the old
  // prior too, so the marginal is what all visits so far say, with the uncertainty of the
  // visit's poses in it. Not in the paper.
  void RetireVisit(int room, double sigma_rho, double sigma_theta, std::size_t keep_newest = 0,
                   const std::map<int, Eigen::Matrix2d>* wall_marginals = nullptr,
                   const std::map<int, Eigen::Matrix2d>* object_marginals = nullptr);
  // After an optimisation that moved landmarks outside a room graph (a loop closure), the priors
  // are re-centred on the new estimates.
  void RecentrePriors();
  // After an optimisation that moved graph poses across rooms (the whole map's graph at the end
  // of a run), each room's virtual walls follow the rigid motion that best carries the room's
  // graph poses from `poses_before` (by keyframe id) to where they are now: the mean turn, and
  // the move of their centroid. Real walls were optimised; a virtual wall of two rooms moves
  // once, with the first. Not in the paper.
  void CarryVirtualWalls(const std::vector<Pose2>& poses_before);
};

}  // namespace roomslam
