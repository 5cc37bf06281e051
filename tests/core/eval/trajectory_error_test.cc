#include "core/eval/trajectory_error.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/random.h"

namespace roomslam {
namespace {

std::vector<StampedPose> Circle(int n) {
  std::vector<StampedPose> poses;
  for (int i = 0; i < n; ++i) {
    const double a = 0.1 * i;
    poses.push_back({0.1 * i, ToIsometry(Pose2(3 * std::cos(a), 2 * std::sin(a), a))});
  }
  return poses;
}

TEST(Ate, ARigidlyMovedCopyHasZeroError) {
  const auto gt = Circle(50);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  motion.translation() = Eigen::Vector3d(5, -2, 0);
  auto est = gt;
  for (auto& p : est) p.pose = motion * p.pose;
  const AteResult ate = ComputeAte(gt, est);
  EXPECT_EQ(ate.matched, 50);
  EXPECT_NEAR(ate.rmse, 0.0, 1e-9);
  const Eigen::Matrix3d rotation = ate.alignment.topLeftCorner<3, 3>();
  EXPECT_TRUE(rotation.isApprox(motion.linear().transpose(), 1e-9));
}

TEST(Ate, HandComputedResidualsAfterAlignment) {
  // The corners of a unit square, the estimate shifted by (5, 5, 5) and with the corners pushed
  // up and down by 0.3 m in the pattern +,-,-,+. That pattern has zero mean and no correlation
  // with the corners' x and y, so the best rigid fit is the pure shift and every residual is
  // exactly 0.3 m.
  std::vector<StampedPose> gt, est;
  const double xs[4] = {0, 1, 0, 1}, ys[4] = {0, 0, 1, 1}, dz[4] = {0.3, -0.3, -0.3, 0.3};
  for (int i = 0; i < 4; ++i) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Eigen::Vector3d(xs[i], ys[i], 0);
    gt.push_back({double(i), p});
    p.translation() += Eigen::Vector3d(5, 5, 5 + dz[i]);
    est.push_back({double(i) + 0.01, p});  // within 0.02 s
  }
  const AteResult ate = ComputeAte(gt, est);
  EXPECT_EQ(ate.matched, 4);
  EXPECT_NEAR(ate.rmse, 0.3, 1e-9);
  EXPECT_NEAR(ate.mean, 0.3, 1e-9);
  EXPECT_NEAR(ate.median, 0.3, 1e-9);
  EXPECT_NEAR(ate.max, 0.3, 1e-9);
  EXPECT_NEAR(ate.alignment(2, 3), -5.0, 1e-9);
}

TEST(Ate, NoiseOfKnownSizeGivesThatRmse) {
  const auto gt = Circle(2000);
  auto est = gt;
  Random random(5);
  for (auto& p : est) p.pose.translation() += Eigen::Vector3d(random.Gaussian(0.1), random.Gaussian(0.1), 0);
  // 2D isotropic noise of 0.1 per axis: expected RMSE sqrt(2) * 0.1.
  EXPECT_NEAR(ComputeAte(gt, est).rmse, std::sqrt(2.0) * 0.1, 0.005);
}

TEST(Ate, TooFewMatchesIsReported) {
  const auto gt = Circle(10);
  auto est = gt;
  for (auto& p : est) p.timestamp += 0.5;  // only the overlapping half matches
  const AteResult ate = ComputeAte(gt, est);
  EXPECT_EQ(ate.matched, 5);
  std::vector<StampedPose> two(gt.begin(), gt.begin() + 2);
  EXPECT_LT(ComputeAte(gt, two).matched, 3);
}

}  // namespace
}  // namespace roomslam

namespace roomslam {
namespace {

TEST(Rpe, ZeroForAPerfectEstimateAndTheDriftOtherwise) {
  std::vector<StampedPose> gt, est;
  for (int i = 0; i <= 100; ++i) {
    gt.push_back({0.1 * i, ToIsometry(Pose2(0.1 * i, 0.0, 0.0))});  // 10 m straight along x
    // The estimate believes it drives 5 % further than it does: 5 cm too far per metre.
    est.push_back({0.1 * i, ToIsometry(Pose2(0.105 * i, 0.0, 0.0))});
  }
  const RpeResult perfect = ComputeRpe(gt, gt, 1.0);
  EXPECT_GT(perfect.pairs, 80);
  EXPECT_NEAR(perfect.translation_rmse_m, 0.0, 1e-12);
  const RpeResult drift = ComputeRpe(gt, est, 1.0);
  EXPECT_NEAR(drift.translation_rmse_m, 0.05, 1e-6);  // every 1 m step is 0.05 m off
  EXPECT_NEAR(drift.rotation_rmse_deg, 0.0, 1e-9);
}

}  // namespace
}  // namespace roomslam
