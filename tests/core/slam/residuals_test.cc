#include "core/slam/internal/residuals.h"

#include <gtest/gtest.h>

#include <ceres/gradient_checker.h>

#include <cmath>

namespace roomslam {
namespace {

using backend::ObjectResidual;
using backend::OdometryResidual;
using backend::OtherFaceResidual;
using backend::PosePriorResidual;
using backend::SquareWallResidual;
using backend::WallResidual;

// Central differences of a cost function's residuals with respect to one parameter block.
Eigen::MatrixXd NumericJacobian(const ceres::CostFunction& cost, std::vector<std::vector<double>> params,
                                int block, int residuals) {
  const int size = static_cast<int>(params[block].size());
  Eigen::MatrixXd jacobian(residuals, size);
  for (int j = 0; j < size; ++j) {
    auto evaluate = [&](double delta) {
      auto p = params;
      p[block][j] += delta;
      std::vector<const double*> pointers;
      for (auto& v : p) pointers.push_back(v.data());
      Eigen::VectorXd r(residuals);
      cost.Evaluate(pointers.data(), r.data(), nullptr);
      return r;
    };
    const double h = 1e-6;
    jacobian.col(j) = (evaluate(h) - evaluate(-h)) / (2 * h);
  }
  return jacobian;
}

Eigen::MatrixXd AnalyticJacobian(const ceres::CostFunction& cost, std::vector<std::vector<double>> params,
                                 int block, int residuals) {
  std::vector<const double*> pointers;
  for (auto& v : params) pointers.push_back(v.data());
  std::vector<std::vector<double>> storage;
  std::vector<double*> jacobians;
  for (auto& v : params) {
    storage.emplace_back(residuals * v.size());
    jacobians.push_back(storage.back().data());
  }
  Eigen::VectorXd r(residuals);
  cost.Evaluate(pointers.data(), r.data(), jacobians.data());
  return Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      jacobians[block], residuals, static_cast<Eigen::Index>(params[block].size()));
}

void ExpectJacobiansMatchNumerical(const ceres::CostFunction& cost, const std::vector<std::vector<double>>& params,
                                   int residuals) {
  for (std::size_t b = 0; b < params.size(); ++b) {
    const Eigen::MatrixXd analytic = AnalyticJacobian(cost, params, static_cast<int>(b), residuals);
    const Eigen::MatrixXd numeric = NumericJacobian(cost, params, static_cast<int>(b), residuals);
    EXPECT_TRUE(analytic.isApprox(numeric, 1e-6)) << "block " << b << "\n" << analytic << "\nvs\n" << numeric;
  }
  // Ceres' own checker agrees.
  std::vector<const double*> pointers;
  for (auto& v : params) pointers.push_back(v.data());
  ceres::NumericDiffOptions options;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(&cost, no_manifolds, options);
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(pointers.data(), 1e-5, &results)) << results.error_log;
}

TEST(ObjectResidual, Eq1PredictsTheObjectInTheRobotFrame) {
  // Robot at (1, 2) facing +y: an object at (1, 4) is 2 m straight ahead.
  const double pose[3] = {1.0, 2.0, M_PI / 2}, object[2] = {1.0, 4.0};
  double predicted[2];
  ObjectResidual::Predict(pose, object, predicted);
  EXPECT_NEAR(predicted[0], 2.0, 1e-12);
  EXPECT_NEAR(predicted[1], 0.0, 1e-12);
  // Residual scaled by the point covariance: sigma 0.1 -> 1 m error is 10.
  std::unique_ptr<ceres::CostFunction> cost(
      ObjectResidual::Create(Eigen::Vector2d(1.0, 0.0), 0.01 * Eigen::Matrix2d::Identity()));
  const double* params[2] = {pose, object};
  double r[2];
  cost->Evaluate(params, r, nullptr);
  EXPECT_NEAR(r[0], 10.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
}

TEST(ObjectResidual, JacobianWithRespectToTheObjectIsTheInverseRotation) {
  // d g / d o = R^-1, which is what eq. (5) uses to carry Sigma_o into the robot frame.
  const double alpha = 0.7;
  std::unique_ptr<ceres::CostFunction> cost(ObjectResidual::Create(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity()));
  const Eigen::MatrixXd j = AnalyticJacobian(*cost, {{0.3, -0.2, alpha}, {2.0, 1.0}}, 1, 2);
  EXPECT_TRUE(j.isApprox(Pose2(0, 0, alpha).rotation().transpose(), 1e-12));
}

TEST(ObjectResidual, JacobiansMatchNumericalDifferences) {
  Eigen::Matrix2d covariance;
  covariance << 0.04, 0.01, 0.01, 0.09;
  std::unique_ptr<ceres::CostFunction> cost(ObjectResidual::Create({1.5, -0.3}, covariance));
  ExpectJacobiansMatchNumerical(*cost, {{0.4, -1.2, 2.5}, {2.2, 0.7}}, 2);
}

TEST(WallResidual, Eq2PredictsTheWallInTheRobotFrame) {
  // Wall x = 3 (rho 3, theta 0); robot at (1, 5) facing +x: 2 m ahead, straight on.
  const double pose[3] = {1.0, 5.0, 0.0}, wall[2] = {3.0, 0.0};
  double predicted[2];
  WallResidual::Predict(pose, wall, 1, predicted);
  EXPECT_NEAR(predicted[0], 2.0, 1e-12);
  EXPECT_NEAR(predicted[1], 0.0, 1e-12);
  // Robot beyond the wall at (4, 5) facing +x: the wall is 1 m behind (rho 1, theta pi).
  const double beyond[3] = {4.0, 5.0, 0.0};
  WallResidual::Predict(beyond, wall, -1, predicted);
  EXPECT_NEAR(predicted[0], 1.0, 1e-12);
  EXPECT_NEAR(std::remainder(predicted[1] - M_PI, 2 * M_PI), 0.0, 1e-12);
  std::unique_ptr<ceres::CostFunction> cost(WallResidual::Create({1.0, -M_PI}, -1, 0.1, 0.1));
  const double* params[2] = {beyond, wall};
  double r[2];
  cost->Evaluate(params, r, nullptr);
  EXPECT_NEAR(r[0], 0.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);  // angles compared wrapped: pi and -pi agree
}

// Wall x = 3 0.25 m thick, its line the west face; the robot at (4, 5) east of it measures the
// east face 0.75 m away, which the wall's line and thickness explain.
TEST(OtherFaceResidual, TheFarSideMeasuresTheLineNearerByTheThickness) {
  const double beyond[3] = {4.0, 5.0, 0.0}, wall[2] = {3.0, 0.0}, thickness[1] = {0.25};
  std::unique_ptr<ceres::CostFunction> cost(OtherFaceResidual::Create({0.75, M_PI}, -1, 0.1, 0.1));
  const double* params[3] = {beyond, wall, thickness};
  double r[2];
  cost->Evaluate(params, r, nullptr);
  EXPECT_NEAR(r[0], 0.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
  ExpectJacobiansMatchNumerical(*cost, {{0.5, -0.8, 0.3}, {2.5, 0.9}, {0.1}}, 2);
}

TEST(WallResidual, JacobiansMatchNumericalDifferences) {
  for (const int sign : {1, -1}) {
    std::unique_ptr<ceres::CostFunction> cost(WallResidual::Create({2.1, 0.4}, sign, 0.05, 0.03));
    ExpectJacobiansMatchNumerical(*cost, {{0.5, -0.8, 0.3}, {2.5, 0.9}}, 2);
  }
}

TEST(OdometryResidual, ZeroAtTheMeasuredMotionAndJacobiansMatch) {
  const Pose2 a(1.0, 2.0, 0.5), b(1.3, 2.4, 0.9);
  const Pose2 motion = a.inverse() * b;
  std::unique_ptr<ceres::CostFunction> cost(OdometryResidual::Create(motion, {0.01, 0.01, 0.02}));
  const double pa[3] = {a.x(), a.y(), a.theta()}, pb[3] = {b.x(), b.y(), b.theta()};
  const double* params[2] = {pa, pb};
  double r[3];
  cost->Evaluate(params, r, nullptr);
  EXPECT_NEAR(Eigen::Vector3d(r[0], r[1], r[2]).norm(), 0.0, 1e-9);
  ExpectJacobiansMatchNumerical(*cost, {{1.0, 2.0, 0.5}, {1.5, 2.2, 1.4}}, 3);
  std::unique_ptr<ceres::CostFunction> prior(PosePriorResidual::Create(a, {0.1, 0.1, 0.1}));
  ExpectJacobiansMatchNumerical(*prior, {{1.2, 1.8, 0.4}}, 3);
}

// The whole-map graph's odometry: the measured translation taken times a scale, which is a block.
TEST(OdometryResidual, ScaledItIsZeroAtTheMotionTimesTheScaleAndJacobiansMatch) {
  const Pose2 a(1.0, 2.0, 0.5), b(1.3, 2.4, 0.9);
  const Pose2 truth = a.inverse() * b;
  const double scale = 0.97;
  const Pose2 measured(truth.translation() / scale, truth.theta());  // the wheels said 3 % more
  std::unique_ptr<ceres::CostFunction> cost(OdometryResidual::CreateScaled(measured, {0.01, 0.01, 0.02}));
  const double pa[3] = {a.x(), a.y(), a.theta()}, pb[3] = {b.x(), b.y(), b.theta()};
  double s[1] = {scale};
  const double* params[3] = {pa, pb, s};
  double r[3];
  cost->Evaluate(params, r, nullptr);
  EXPECT_NEAR(Eigen::Vector3d(r[0], r[1], r[2]).norm(), 0.0, 1e-9);
  s[0] = 1.0;  // unscaled, the translation is off by 3 % of 0.5 m: 1.5 sigma
  cost->Evaluate(params, r, nullptr);
  EXPECT_NEAR(Eigen::Vector2d(r[0], r[1]).norm(), 0.03 / 0.97 * truth.translation().norm() / 0.01, 1e-6);
  ExpectJacobiansMatchNumerical(*cost, {{1.0, 2.0, 0.5}, {1.5, 2.2, 1.4}, {1.02}}, 3);
  std::unique_ptr<ceres::CostFunction> prior(backend::ScalarPriorResidual::Create(1.0, 0.05));
  ExpectJacobiansMatchNumerical(*prior, {{0.98}}, 1);
}

TEST(SquareWallResidual, ZeroWhereTheWallIsSquareToTheDirectionAcrossAFullTurn) {
  // A wall at theta = pi - 0.01 (canonically near -pi) a quarter turn off a direction of -pi/2:
  // offset 3 pi / 2 as built, wrapped, the residual is the 0.01 rad it lies off square.
  std::unique_ptr<ceres::CostFunction> cost(SquareWallResidual::Create(1.5 * M_PI, 0.01));
  const double wall[2] = {2.0, M_PI - 0.01}, off_direction[1] = {-M_PI / 2};
  const double* parameters[2] = {wall, off_direction};
  double r = 0.0;
  ASSERT_TRUE(cost->Evaluate(parameters, &r, nullptr));
  EXPECT_NEAR(r, -1.0, 1e-9);
  const double square_wall[2] = {2.0, -M_PI};
  parameters[0] = square_wall;
  ASSERT_TRUE(cost->Evaluate(parameters, &r, nullptr));
  EXPECT_NEAR(r, 0.0, 1e-9);
  ExpectJacobiansMatchNumerical(*cost, {{2.0, 0.3}, {-0.2}}, 1);
}

TEST(Residuals, AnglesWrapAcrossPi) {
  EXPECT_NEAR(backend::WrapAngleT(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(backend::WrapAngleT(-3 * M_PI / 2), M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace roomslam
