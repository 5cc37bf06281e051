#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/io/tum_trajectory.h"

namespace roomslam {

// Absolute trajectory error as TUM's evaluate_ate.py computes it: timestamps associated within
// `max_difference` seconds (closest pairs first), the estimate's positions aligned to the ground
// truth's by a rigid Umeyama fit without scale, then statistics of the position residuals.
struct AteResult {
  int matched = 0;
  double rmse = 0.0, mean = 0.0, median = 0.0, max = 0.0;
  Eigen::Matrix4d alignment = Eigen::Matrix4d::Identity();  // estimate -> ground truth
  std::vector<double> timestamps;          // of the ground-truth side of each match
  std::vector<double> errors;              // metres, per match
  std::vector<Eigen::Vector3d> groundtruth_positions, aligned_positions;
};

// Fewer than 3 matches make the alignment meaningless: returns matched < 3 and zero errors.
AteResult ComputeAte(const std::vector<StampedPose>& groundtruth,
                     const std::vector<StampedPose>& estimate, double max_difference = 0.02);

// Relative pose error over `delta_m` of travelled distance (as TUM's evaluate_rpe.py with
// --delta_unit m): for each matched pose i and the first j at least delta_m further along the
// ground truth, the error of the estimate's motion from i to j against the truth's,
// E = (gt_i^-1 gt_j)^-1 (est_i^-1 est_j). No alignment is needed.
struct RpeResult {
  int pairs = 0;
  double delta_m = 1.0;
  double translation_rmse_m = 0.0;     // per delta_m of travel
  double translation_mean_m = 0.0;
  double rotation_rmse_deg = 0.0;
};
RpeResult ComputeRpe(const std::vector<StampedPose>& groundtruth,
                     const std::vector<StampedPose>& estimate, double delta_m = 1.0,
                     double max_difference = 0.02);

}  // namespace roomslam
