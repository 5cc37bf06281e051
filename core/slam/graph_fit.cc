// How well a graph fits its measurements: the whole map's chi2 (as `run --g2o` exports it) and
// a loop closure's test, which optimises a selection with and without the loop's measurements.

#include <boost/math/distributions/chi_squared.hpp>

#include <algorithm>
#include <array>
#include <vector>

#include "core/slam/internal/residuals.h"
#include "core/slam/room_graph.h"

namespace roomslam {

double GraphFit::Chi2PerDegreeOfFreedom() const {
  const int dof = DegreesOfFreedom();
  return dof > 0 ? chi2 / dof : 0.0;
}

GraphFit EvaluateWholeGraph(const SlamMap& map, const GraphOptions& options) {
  GraphFit fit;
  auto add = [&](const double* residual, int size) {
    for (int i = 0; i < size; ++i) fit.chi2 += residual[i] * residual[i];
    fit.residuals += size;
    ++fit.edges;
  };
  const double sigma_rho = options.wall_sigma_rho_m;
  const double sigma_theta = options.wall_sigma_theta_deg * kDegree;
  for (const Keyframe& kf : map.keyframes) {
    const std::array<double, 3> pose{kf.pose.x(), kf.pose.y(), kf.pose.theta()};
    if (kf.id > 0) {
      const Keyframe& previous = map.keyframes[kf.id - 1];
      const std::array<double, 3> before{previous.pose.x(), previous.pose.y(), previous.pose.theta()};
      const Pose2 motion = previous.odometry.inverse() * kf.odometry;
      double r[3];
      backend::OdometryResidual(motion, OdometrySigma(motion, options.motion))(before.data(), pose.data(), r);
      add(r, 3);
    }
    for (const WallObservation& o : kf.walls) {
      const Wall& wall = map.walls[o.wall];
      if (!wall.real) continue;
      const std::array<double, 2> line{wall.line.rho, wall.line.theta};
      const WallLine measured = wall.AsLineMeasurement(o.measured, o.sign);
      double r[2];
      backend::WallResidual(measured, o.sign, sigma_rho, sigma_theta)(pose.data(), line.data(), r);
      add(r, 2);
    }
    for (const ObjectObservation& o : kf.objects) {
      const Object& object = map.objects[o.object];
      if (!map.Confirmed(object)) continue;
      double r[2];
      backend::ObjectResidual(o.position, map.ObservationCovariance(kf, o))(pose.data(), object.position.data(), r);
      add(r, 2);
    }
  }
  int walls = 0, thicknesses = 0, objects = 0;
  for (const Wall& wall : map.walls) {
    walls += wall.real;
    thicknesses += wall.real && wall.thickness_face != 0;
  }
  for (const Object& object : map.objects) objects += map.Confirmed(object);
  fit.parameters =
      3 * std::max(0, static_cast<int>(map.keyframes.size()) - 1) + 2 * walls + thicknesses + 2 * objects;
  return fit;
}

double ChiSquareQuantile(double probability, int dof) {
  if (dof <= 0) return 0.0;
  return boost::math::quantile(boost::math::chi_squared(dof), probability);
}

namespace {

// The estimates an optimisation of a selection changes, to put back or to choose between.
struct Estimates {
  std::vector<Pose2> poses;
  std::vector<WallLine> lines;
  std::vector<Eigen::Vector2d> positions;

  Estimates(const SlamMap& map, const GraphSelection& s) {
    for (const int k : s.keyframes) poses.push_back(map.keyframes[k].pose);
    for (const int w : s.walls) lines.push_back(map.walls[w].line);
    for (const int o : s.objects) positions.push_back(map.objects[o].position);
  }
  void Restore(SlamMap* map, const GraphSelection& s) const {
    for (std::size_t i = 0; i < poses.size(); ++i) map->keyframes[s.keyframes[i]].pose = poses[i];
    for (std::size_t i = 0; i < lines.size(); ++i) map->walls[s.walls[i]].line = lines[i];
    for (std::size_t i = 0; i < positions.size(); ++i) map->objects[s.objects[i]].position = positions[i];
  }
};

}  // namespace

LoopCheck CheckLoop(SlamMap* map, const GraphSelection& selection, int entry_keyframe, const GraphOptions& options,
                    double probability) {
  const Estimates before(*map, selection);
  const GraphSummary with_loop = OptimiseGraph(map, selection, options);
  const Estimates closed(*map, selection);
  before.Restore(map, selection);
  GraphSelection without = selection;
  without.without_loop_from = entry_keyframe;
  const GraphSummary no_loop = OptimiseGraph(map, without, options);
  LoopCheck check;
  check.chi2 = std::max(0.0, 2.0 * (with_loop.final_cost - no_loop.final_cost));
  check.dof = 2 * (with_loop.edges - no_loop.edges);  // two residuals a measurement
  check.bound = ChiSquareQuantile(probability, check.dof);
  check.kept = check.dof <= 0 || check.chi2 <= check.bound;
  (check.kept ? closed : before).Restore(map, selection);
  return check;
}

}  // namespace roomslam
