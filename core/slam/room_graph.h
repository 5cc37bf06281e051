#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "core/slam/slam_map.h"
#include "core/slam/slam_options.h"

namespace roomslam {

// Which part of the map one optimisation covers (paper, Section III-I). Per-room optimisation
// selects a room's keyframes, walls and objects; loop closure selects a range of keyframes across
// the rooms involved.
struct GraphSelection {
  std::vector<int> keyframes;      // optimised poses
  std::vector<int> walls;          // optimised walls (real ones only are useful)
  std::vector<int> objects;        // optimised objects
  std::set<int> fixed_keyframes;   // keyframes of the selection held constant (loop anchors)
  // A room's graph: landmarks carry their priors from finished visits, and no other keyframe
  // enters. Without (loop closure): observations from keyframes outside the selection enter
  // with those keyframes held constant, and no priors.
  bool landmark_priors = false;
  // When >= 0: the measurements by keyframes from this one on of landmarks first measured
  // before it are left out, the graph without a loop's evidence (the loop check).
  int without_loop_from = -1;
  // When > 0: the odometry is taken from the keyframes' readings as they came (raw_odometry),
  // their translations times one scale that the graph estimates, with a prior of 1 and this
  // sigma (the whole map's graph at the end of a run, which sees how far the robot went between
  // the walls of every room, in place of the online calibration's scale, which changed along
  // the run). Not in the paper.
  double odometry_scale_sigma = 0.0;
};

struct GraphSummary {
  int nodes = 0;                   // optimised poses, walls and objects
  int edges = 0;                   // residual blocks
  int iterations = 0;
  double milliseconds = 0.0;
  double initial_cost = 0.0, final_cost = 0.0;
  double odometry_scale = 1.0;     // GraphSelection::odometry_scale_sigma's estimate
};

// The odometry noise assumed for a motion: the back-end's Q_r (docs/configuration.md).
Eigen::Vector3d OdometrySigma(const Pose2& motion, const MotionOptions& options);

// The Ceres problem of eq. (7) for a selection: built from the map, solved on its own copy of
// the parameters (so a worker thread can solve it while the front-end goes on), then applied back
// to the map. Observations of the selected landmarks from keyframes outside the selection (a wall
// shared with a neighbouring room) enter with those keyframes held constant, so that a shared
// wall is not pulled back and forth between two rooms' graphs. One thread: deterministic.
// Marginal covariances of landmarks, by wall and object id.
struct LandmarkCovariances {
  std::map<int, Eigen::Matrix2d> walls, objects;
  std::map<int, Eigen::Matrix3d> poses;  // the keyframes asked for, (x, y, theta)
};

class GraphJob {
 public:
  GraphJob(const SlamMap& map, const GraphSelection& selection, const GraphOptions& options);
  ~GraphJob();
  GraphJob(const GraphJob&) = delete;
  GraphJob& operator=(const GraphJob&) = delete;

  void Solve();
  // Writes the solution into the map. newest_keyframe() and its pose before the job let the
  // caller carry the correction on to keyframes added while the job was solving.
  void Apply(SlamMap* map) const;
  const GraphSummary& summary() const { return summary_; }
  // The marginal covariances of the job's walls and objects at its current estimate, keyframe
  // `anchor` held fixed (Ceres' Covariance). Empty when the problem is rank deficient.
  // `poses`: keyframes of the job whose (x, y, theta) marginals are wanted too.
  LandmarkCovariances Covariances(int anchor, const std::vector<int>& poses = {});
  int newest_keyframe() const { return newest_keyframe_; }
  const Pose2& newest_keyframe_before() const { return newest_before_; }

 private:
  struct Data;
  std::unique_ptr<Data> data_;
  GraphSummary summary_;
  int newest_keyframe_ = -1;
  Pose2 newest_before_;
  int max_iterations_ = 10;
};

// Prepare, solve and apply in one go.
GraphSummary OptimiseGraph(SlamMap* map, const GraphSelection& selection, const GraphOptions& options);

// The whole map as one graph, as `run --g2o` exports it: every graph pose (the first fixed),
// real wall and mapped object, odometry between consecutive poses and every measurement,
// evaluated at the current estimate without the robust loss. A chi2 per degree of freedom near
// 1 says that the noise models describe the residuals; well below 1, that they are too loose.
struct GraphFit {
  double chi2 = 0.0;         // sum of the squared whitened residuals
  int edges = 0;
  int residuals = 0;         // scalar residuals
  int parameters = 0;        // free scalar parameters
  int DegreesOfFreedom() const { return residuals - parameters; }
  double Chi2PerDegreeOfFreedom() const;
};
GraphFit EvaluateWholeGraph(const SlamMap& map, const GraphOptions& options);

// A loop closure's test (not in the paper): the selection optimised with and without what
// keyframes from `entry_keyframe` on measured of landmarks measured before it (the revisited
// room's old walls and objects). What those measurements add to the optimum's chi2 (twice its
// cost) is chi-square, one degree of freedom per scalar residual, when they are measurements of
// the same room; the loop is kept if it stays within the bound at `probability`. The map is
// left at the loop's optimum when kept, else as it was.
struct LoopCheck {
  double chi2 = 0.0;
  int dof = 0;
  double bound = 0.0;
  bool kept = true;
};
LoopCheck CheckLoop(SlamMap* map, const GraphSelection& selection, int entry_keyframe, const GraphOptions& options,
                    double probability);

// The chi-square distribution's quantile: the chi2 that `probability` of draws stay below.
double ChiSquareQuantile(double probability, int dof);

// Of a room's walls (ids), those within `gate` (radians) of square to the direction (modulo a
// quarter turn) that most of their seen length lies within the gate of, and the seen-length
// weighted mean direction of those: what the graphs hold square (backend.square_sigma_deg).
// Fewer than two such walls: nothing. Not in the paper.
struct SquareWalls {
  double direction = 0.0;  // in (-pi/4, pi/4]
  std::vector<int> walls;
};
std::optional<SquareWalls> FindSquareWalls(const SlamMap& map, const std::vector<int>& walls, double gate);

// The size the selection's graph would have, without solving (a room's graph exactly).
GraphSummary MeasureGraph(const SlamMap& map, const GraphSelection& selection, const GraphOptions& options);

}  // namespace roomslam
