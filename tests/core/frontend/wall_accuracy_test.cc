// How far the front-end's walls lie from the true ones under the simulator's depth noise: the
// figure a wall gate is judged against (association.wall_rho_m, the paper's 0.2 m, is about
// eight of it; docs/method.md, "a wall gate that tells a wall's two faces apart").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/common/assets.h"
#include "core/common/random.h"
#include "core/frontend/front_end.h"
#include "core/io/world.h"
#include "core/sim/profile.h"
#include "core/sim/raycaster.h"
#include "core/sim/sensor_models.h"
#include "core/sim/simulator.h"

namespace roomslam {
namespace {

// The distance error of each measured wall against the world wall it lies along (parallel
// within 3 degrees, overlapping what was measured): measured minus true, in metres.
std::vector<double> WallErrors(const World& world, const SimulatorProfile& profile, int width, int height) {
  SimulatorOptions options;
  options.width = width, options.height = height;
  const SensorSetup sensor = SimulatedSensor(options);
  const Raycaster raycaster(world, sensor);
  FrontEnd front_end(FrontEndOptions{}, sensor);
  Random random(11);
  std::vector<double> errors;
  // Poses along the world's path, facing along it and across it.
  for (std::size_t k = 0; k + 1 < world.path.size(); ++k) {
    const Eigen::Vector2d a = world.path[k], b = world.path[k + 1];
    const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
    for (const double turn : {0.0, std::numbers::pi / 2, -std::numbers::pi / 2}) {
      const Pose2 pose(0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y()), heading + turn);
      RaycastImage truth;
      raycaster.Render(pose, &truth);
      DepthImage depth;
      SenseDepth(truth, profile.depth, 1.0, sensor.camera.fx, sensor.camera.depth_factor, &random, &depth, nullptr);
      ColorImage color;
      color.width = width, color.height = height, color.rgb = truth.rgb;
      for (const WallMeasurement& m : front_end.Process(depth, color, {}).walls) {
        const double theta = m.line.theta + pose.theta();
        const Eigen::Vector2d normal(std::cos(theta), std::sin(theta)), middle = pose * (0.5 * (m.from + m.to));
        double best = 1e9;
        for (const WorldWall& w : world.walls) {
          const Eigen::Vector2d along = (w.to - w.from).normalized();
          if (std::fabs(along.dot(normal)) > std::sin(3.0 * std::numbers::pi / 180.0)) continue;
          const double s0 = (w.from - middle).dot(along), s1 = (w.to - middle).dot(along);
          if (std::min(s0, s1) > 0.5 || std::max(s0, s1) < -0.5) continue;
          const double error = m.line.rho - std::fabs(normal.dot(w.from - pose.translation()));
          if (std::fabs(error) < std::fabs(best)) best = error;
        }
        if (std::fabs(best) < 0.3) errors.push_back(best);  // farther: no wall of the world
      }
    }
  }
  return errors;
}

TEST(WallAccuracy, TheWallsLieWithinAFewCentimetresOfTheTrueOnesAtBothProfiles) {
  const World world = ParseWorld(std::string(BundledAsset("worlds/home.json")), "home.json");
  for (const SimulatorProfile& profile : {DefaultProfile(), RealisticProfile()}) {
    const std::vector<double> errors = WallErrors(world, profile, 320, 240);
    ASSERT_GE(errors.size(), 40u) << profile.name;
    double sum = 0.0, squares = 0.0;
    for (const double e : errors) sum += e, squares += e * e;
    const double mean = sum / errors.size(), rms = std::sqrt(squares / errors.size());
    EXPECT_LT(std::fabs(mean), 0.01) << profile.name;  // no bias a room's size would show
    EXPECT_LT(rms, 0.03) << profile.name;  // 0.023 m (default) and 0.025 m (realistic) measured
    RecordProperty(profile.name + "_rms_m", std::to_string(rms));
    RecordProperty(profile.name + "_mean_m", std::to_string(mean));
  }
}

}  // namespace
}  // namespace roomslam
