#pragma once

// Private to the core's .cc files and tests: the Ceres residuals of the back-end (paper,
// Section III-I, eq. 7). Each is a functor with a templated operator() and a static Create(),
// as in Ceres' examples/slam/pose_graph_2d. Parameter blocks: a pose is (x, y, alpha), an
// object (x, y), a wall (rho, theta).

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <numbers>

#include "core/common/pose2.h"
#include "core/types/wall_line.h"

namespace roomslam::backend {

template <typename T>
T WrapAngleT(const T& angle) {
  const T two_pi(2.0 * std::numbers::pi);
  return angle - two_pi * ceres::floor((angle + T(std::numbers::pi)) / two_pi);
}

// The square root of an information matrix: L with L^T L = covariance^-1.
inline Eigen::Matrix2d SqrtInformation(const Eigen::Matrix2d& covariance) {
  return Eigen::LLT<Eigen::Matrix2d>(covariance.inverse()).matrixU();
}

// Odometry between two graph poses: the measured motion u = z_a^-1 z_b against r_a^-1 r_b.
// With a third block, u's translation is taken times that scale (the whole-map graph's estimate
// of what the odometry's distances are off by, not in the paper).
struct OdometryResidual {
  OdometryResidual(const Pose2& motion, const Eigen::Vector3d& sigma)
      : motion_(motion), inverse_sigma_(sigma.cwiseInverse()) {}

  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    return Evaluate(a, b, T(1.0), r);
  }
  template <typename T>
  bool operator()(const T* a, const T* b, const T* scale, T* r) const {
    return Evaluate(a, b, scale[0], r);
  }

  static ceres::CostFunction* Create(const Pose2& motion, const Eigen::Vector3d& sigma) {
    return new ceres::AutoDiffCostFunction<OdometryResidual, 3, 3, 3>(new OdometryResidual(motion, sigma));
  }
  static ceres::CostFunction* CreateScaled(const Pose2& motion, const Eigen::Vector3d& sigma) {
    return new ceres::AutoDiffCostFunction<OdometryResidual, 3, 3, 3, 1>(new OdometryResidual(motion, sigma));
  }

 private:
  template <typename T>
  bool Evaluate(const T* a, const T* b, const T& scale, T* r) const {
    const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    r[0] = (c * dx + s * dy - scale * T(motion_.x())) * T(inverse_sigma_[0]);
    r[1] = (-s * dx + c * dy - scale * T(motion_.y())) * T(inverse_sigma_[1]);
    r[2] = WrapAngleT(b[2] - a[2] - T(motion_.theta())) * T(inverse_sigma_[2]);
    return true;
  }

  Pose2 motion_;
  Eigen::Vector3d inverse_sigma_;
};

// A prior on one number: (value - mean) / sigma.
struct ScalarPriorResidual {
  ScalarPriorResidual(double mean, double sigma) : mean_(mean), sigma_(sigma) {}

  template <typename T>
  bool operator()(const T* value, T* r) const {
    r[0] = (value[0] - T(mean_)) / T(sigma_);
    return true;
  }

  static ceres::CostFunction* Create(double mean, double sigma) {
    return new ceres::AutoDiffCostFunction<ScalarPriorResidual, 1, 1>(new ScalarPriorResidual(mean, sigma));
  }

 private:
  double mean_, sigma_;
};

// A prior on one pose (a room's first pose of a visit, held where the previous room left it).
struct PosePriorResidual {
  PosePriorResidual(const Pose2& prior, const Eigen::Vector3d& sigma)
      : prior_(prior), inverse_sigma_(sigma.cwiseInverse()) {}

  template <typename T>
  bool operator()(const T* pose, T* r) const {
    r[0] = (pose[0] - T(prior_.x())) * T(inverse_sigma_[0]);
    r[1] = (pose[1] - T(prior_.y())) * T(inverse_sigma_[1]);
    r[2] = WrapAngleT(pose[2] - T(prior_.theta())) * T(inverse_sigma_[2]);
    return true;
  }

  static ceres::CostFunction* Create(const Pose2& prior, const Eigen::Vector3d& sigma) {
    return new ceres::AutoDiffCostFunction<PosePriorResidual, 3, 3>(new PosePriorResidual(prior, sigma));
  }

 private:
  Pose2 prior_;
  Eigen::Vector3d inverse_sigma_;
};

// Eq. (1): an object o seen from pose r at g(o, r) = R(alpha)^-1 o + t^-1, weighted by the
// point covariance of the measurement.
struct ObjectResidual {
  ObjectResidual(const Eigen::Vector2d& measured, const Eigen::Matrix2d& covariance)
      : measured_(measured), sqrt_information_(SqrtInformation(covariance)) {}

  template <typename T>
  static void Predict(const T* pose, const T* object, T* predicted) {
    const T c = ceres::cos(pose[2]), s = ceres::sin(pose[2]);
    predicted[0] = c * object[0] + s * object[1] - pose[0] * c - pose[1] * s;
    predicted[1] = -s * object[0] + c * object[1] + pose[0] * s - pose[1] * c;
  }

  template <typename T>
  bool operator()(const T* pose, const T* object, T* r) const {
    T predicted[2];
    Predict(pose, object, predicted);
    const T ex = predicted[0] - T(measured_.x()), ey = predicted[1] - T(measured_.y());
    r[0] = T(sqrt_information_(0, 0)) * ex + T(sqrt_information_(0, 1)) * ey;
    r[1] = T(sqrt_information_(1, 0)) * ex + T(sqrt_information_(1, 1)) * ey;
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& measured, const Eigen::Matrix2d& covariance) {
    return new ceres::AutoDiffCostFunction<ObjectResidual, 2, 3, 2>(new ObjectResidual(measured, covariance));
  }

 private:
  Eigen::Vector2d measured_;
  Eigen::Matrix2d sqrt_information_;
};

// Eq. (2): a wall w seen from pose r at h(w, r) = (rho - x cos theta - y sin theta,
// theta - alpha). The measurement is canonical in the robot frame (rho >= 0); `sign` = -1 says
// that the prediction must be flipped to (-rho, theta + pi) to be compared with it.
struct WallResidual {
  WallResidual(const WallLine& measured, int sign, double sigma_rho, double sigma_theta)
      : measured_(measured), sign_(sign), inverse_sigma_rho_(1.0 / sigma_rho),
        inverse_sigma_theta_(1.0 / sigma_theta) {}

  template <typename T>
  static void Predict(const T* pose, const T* wall, int sign, T* predicted) {
    predicted[0] = wall[0] - pose[0] * ceres::cos(wall[1]) - pose[1] * ceres::sin(wall[1]);
    predicted[1] = wall[1] - pose[2];
    if (sign < 0) {
      predicted[0] = -predicted[0];
      predicted[1] = predicted[1] + T(std::numbers::pi);
    }
  }

  template <typename T>
  bool operator()(const T* pose, const T* wall, T* r) const {
    T predicted[2];
    Predict(pose, wall, sign_, predicted);
    r[0] = (predicted[0] - T(measured_.rho)) * T(inverse_sigma_rho_);
    r[1] = WrapAngleT(predicted[1] - T(measured_.theta)) * T(inverse_sigma_theta_);
    return true;
  }

  static ceres::CostFunction* Create(const WallLine& measured, int sign, double sigma_rho,
                                     double sigma_theta) {
    return new ceres::AutoDiffCostFunction<WallResidual, 2, 3, 2>(
        new WallResidual(measured, sign, sigma_rho, sigma_theta));
  }

 private:
  WallLine measured_;
  int sign_;
  double inverse_sigma_rho_, inverse_sigma_theta_;
};

// A wall measured from the side opposite its face (the side of its first measurement): the line
// seen is its other face, `thickness` nearer the robot than eq. (2) predicts. Not in the paper.
struct OtherFaceResidual {
  OtherFaceResidual(const WallLine& measured, int sign, double sigma_rho, double sigma_theta)
      : measured_(measured), sign_(sign), inverse_sigma_rho_(1.0 / sigma_rho),
        inverse_sigma_theta_(1.0 / sigma_theta) {}

  template <typename T>
  bool operator()(const T* pose, const T* wall, const T* thickness, T* r) const {
    T predicted[2];
    WallResidual::Predict(pose, wall, sign_, predicted);
    r[0] = (predicted[0] - thickness[0] - T(measured_.rho)) * T(inverse_sigma_rho_);
    r[1] = WrapAngleT(predicted[1] - T(measured_.theta)) * T(inverse_sigma_theta_);
    return true;
  }

  static ceres::CostFunction* Create(const WallLine& measured, int sign, double sigma_rho,
                                     double sigma_theta) {
    return new ceres::AutoDiffCostFunction<OtherFaceResidual, 2, 3, 2, 1>(
        new OtherFaceResidual(measured, sign, sigma_rho, sigma_theta));
  }

 private:
  WallLine measured_;
  int sign_;
  double inverse_sigma_rho_, inverse_sigma_theta_;
};

// A wall square to its room's direction phi (not in the paper): theta - phi - offset, offset the
// multiple of a quarter turn it was nearest when the graph was built.
struct SquareWallResidual {
  SquareWallResidual(double offset, double sigma) : offset_(offset), inverse_sigma_(1.0 / sigma) {}

  template <typename T>
  bool operator()(const T* wall, const T* direction, T* r) const {
    r[0] = WrapAngleT(wall[1] - direction[0] - T(offset_)) * T(inverse_sigma_);
    return true;
  }

  static ceres::CostFunction* Create(double offset, double sigma) {
    return new ceres::AutoDiffCostFunction<SquareWallResidual, 1, 2, 1>(new SquareWallResidual(offset, sigma));
  }

 private:
  double offset_, inverse_sigma_;
};

// A prior on a wall (rho, theta): what finished visits measured of it, summarised.
struct WallPriorResidual {
  WallPriorResidual(const WallLine& prior, const Eigen::Matrix2d& information)
      : prior_(prior), sqrt_information_(Eigen::LLT<Eigen::Matrix2d>(information).matrixU()) {}

  template <typename T>
  bool operator()(const T* wall, T* r) const {
    const T d_rho = wall[0] - T(prior_.rho);
    const T d_theta = WrapAngleT(wall[1] - T(prior_.theta));
    r[0] = T(sqrt_information_(0, 0)) * d_rho + T(sqrt_information_(0, 1)) * d_theta;
    r[1] = T(sqrt_information_(1, 1)) * d_theta;
    return true;
  }

  static ceres::CostFunction* Create(const WallLine& prior, const Eigen::Matrix2d& information) {
    return new ceres::AutoDiffCostFunction<WallPriorResidual, 2, 2>(new WallPriorResidual(prior, information));
  }

 private:
  WallLine prior_;
  Eigen::Matrix2d sqrt_information_;
};

// A prior on an object's position, likewise.
struct PointPriorResidual {
  PointPriorResidual(const Eigen::Vector2d& prior, const Eigen::Matrix2d& information)
      : prior_(prior), sqrt_information_(Eigen::LLT<Eigen::Matrix2d>(information).matrixU()) {}

  template <typename T>
  bool operator()(const T* point, T* r) const {
    const T dx = point[0] - T(prior_.x()), dy = point[1] - T(prior_.y());
    r[0] = T(sqrt_information_(0, 0)) * dx + T(sqrt_information_(0, 1)) * dy;
    r[1] = T(sqrt_information_(1, 1)) * dy;
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& prior, const Eigen::Matrix2d& information) {
    return new ceres::AutoDiffCostFunction<PointPriorResidual, 2, 2>(new PointPriorResidual(prior, information));
  }

 private:
  Eigen::Vector2d prior_;
  Eigen::Matrix2d sqrt_information_;
};

}  // namespace roomslam::backend
