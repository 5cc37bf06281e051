#include "core/eval/trajectory_error.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/common/pose2.h"
#include "core/io/sequence.h"

namespace roomslam {

AteResult ComputeAte(const std::vector<StampedPose>& groundtruth,
                     const std::vector<StampedPose>& estimate, double max_difference) {
  std::vector<double> gt_times, est_times;
  for (const auto& p : groundtruth) gt_times.push_back(p.timestamp);
  for (const auto& p : estimate) est_times.push_back(p.timestamp);
  const auto matches = AssociateTimestamps(gt_times, est_times, max_difference);

  AteResult result;
  result.matched = static_cast<int>(matches.size());
  if (matches.size() < 3) return result;

  Eigen::Matrix3Xd gt(3, matches.size()), est(3, matches.size());
  for (std::size_t k = 0; k < matches.size(); ++k) {
    gt.col(k) = groundtruth[matches[k].first].pose.translation();
    est.col(k) = estimate[matches[k].second].pose.translation();
    result.timestamps.push_back(groundtruth[matches[k].first].timestamp);
  }
  result.alignment = Eigen::umeyama(est, gt, /*with_scaling=*/false);
  const Eigen::Matrix3d rotation = result.alignment.topLeftCorner<3, 3>();
  const Eigen::Vector3d translation = result.alignment.topRightCorner<3, 1>();

  double sum_squares = 0.0, sum = 0.0;
  for (std::size_t k = 0; k < matches.size(); ++k) {
    const Eigen::Vector3d aligned = rotation * est.col(k) + translation;
    const double error = (aligned - gt.col(k)).norm();
    result.errors.push_back(error);
    result.groundtruth_positions.push_back(gt.col(k));
    result.aligned_positions.push_back(aligned);
    sum_squares += error * error;
    sum += error;
    result.max = std::max(result.max, error);
  }
  const double n = static_cast<double>(matches.size());
  result.rmse = std::sqrt(sum_squares / n);
  result.mean = sum / n;
  std::vector<double> sorted = result.errors;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t mid = sorted.size() / 2;
  result.median = sorted.size() % 2 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
  return result;
}

}  // namespace roomslam

namespace roomslam {

RpeResult ComputeRpe(const std::vector<StampedPose>& groundtruth,
                     const std::vector<StampedPose>& estimate, double delta_m, double max_difference) {
  std::vector<double> gt_times, est_times;
  for (const auto& p : groundtruth) gt_times.push_back(p.timestamp);
  for (const auto& p : estimate) est_times.push_back(p.timestamp);
  const auto matches = AssociateTimestamps(gt_times, est_times, max_difference);
  RpeResult result;
  result.delta_m = delta_m;
  // Distance travelled along the ground truth up to each match.
  std::vector<double> travelled(matches.size(), 0.0);
  for (std::size_t k = 1; k < matches.size(); ++k) {
    travelled[k] = travelled[k - 1] + (groundtruth[matches[k].first].pose.translation() -
                                       groundtruth[matches[k - 1].first].pose.translation()).norm();
  }
  double sum_t2 = 0.0, sum_t = 0.0, sum_r2 = 0.0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < matches.size(); ++i) {
    j = std::max(j, i + 1);
    while (j < matches.size() && travelled[j] - travelled[i] < delta_m - 1e-9) ++j;
    if (j >= matches.size()) break;
    const Eigen::Isometry3d truth = groundtruth[matches[i].first].pose.inverse() * groundtruth[matches[j].first].pose;
    const Eigen::Isometry3d moved = estimate[matches[i].second].pose.inverse() * estimate[matches[j].second].pose;
    const Eigen::Isometry3d error = truth.inverse() * moved;
    const double t = error.translation().norm();
    const double r = Eigen::AngleAxisd(error.rotation()).angle() / kDegree;
    sum_t2 += t * t, sum_t += t, sum_r2 += r * r;
    ++result.pairs;
  }
  if (result.pairs > 0) {
    result.translation_rmse_m = std::sqrt(sum_t2 / result.pairs);
    result.translation_mean_m = sum_t / result.pairs;
    result.rotation_rmse_deg = std::sqrt(sum_r2 / result.pairs);
  }
  return result;
}

}  // namespace roomslam
