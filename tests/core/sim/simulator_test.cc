#include "core/sim/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <vector>
#include <cmath>

#include "core/common/error.h"
#include "core/io/image.h"
#include "core/io/sequence.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

// A wall 2.1 m ahead of the start, across the whole view; the camera sits 0.1 m ahead of the base.
World WallAhead() {
  return ParseWorld(R"({"format": "roomslam-world/1", "name": "wall",
      "walls": [{"from": [2.1, -20], "to": [2.1, 20]}],
      "path": [[0, 0], [0.4, 0]]})",
                    "wall.json");
}

SimulatorOptions Small() {
  SimulatorOptions options;
  options.width = 80;
  options.height = 60;
  options.rate_hz = 5.0;
  return options;
}

std::vector<std::uint16_t> CentreColumnDepths(const fs::path& sequence) {
  const Sequence s = Sequence::Open(sequence, {});
  const DepthImage depth = s.ReadDepth(s.frames().front());
  std::vector<std::uint16_t> values;
  for (int v = 20; v < 40; ++v) values.push_back(depth.at(depth.width / 2, v));
  return values;
}

TEST(Simulator, AWallTwoMetresAheadReadsTenThousand) {
  TempDir dir;
  SimulatorOptions options = Small();
  options.depth_noise = 0.0;
  Simulate(WallAhead(), dir / "clean", options);
  for (const std::uint16_t value : CentreColumnDepths(dir / "clean")) EXPECT_EQ(value, 10000);

  options.depth_noise = 1.0;
  Simulate(WallAhead(), dir / "noisy", options);
  std::vector<std::uint16_t> noisy = CentreColumnDepths(dir / "noisy");
  std::sort(noisy.begin(), noisy.end());
  // sigma(2 m) = 0.0012 + 0.0019 * 1.6^2 = 6.1 mm = 30 units.
  EXPECT_NEAR(noisy[noisy.size() / 2], 10000, 40);
  EXPECT_NE(noisy.front(), noisy.back());
}

TEST(Simulator, SameSeedGivesByteIdenticalFiles) {
  TempDir dir;
  const World world = ParseWorld(testing::kBoxWorldJson, "box.json");
  Simulate(world, dir / "a", Small());
  Simulate(world, dir / "b", Small());
  SimulatorOptions other = Small();
  other.seed = 2;
  Simulate(world, dir / "c", other);
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "a")) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), dir / "a");
    ASSERT_EQ(testing::ReadText(entry.path()), testing::ReadText(dir / "b" / relative)) << relative;
    ++compared;
  }
  EXPECT_GT(compared, 20);
  EXPECT_NE(testing::ReadText(dir / "a" / "odometry.txt"), testing::ReadText(dir / "c" / "odometry.txt"));
  EXPECT_EQ(testing::ReadText(dir / "a" / "groundtruth.txt"),
            testing::ReadText(dir / "c" / "groundtruth.txt"));
}

TEST(Simulator, ReplacesASequenceButNotOtherFolders) {
  TempDir dir;
  const World world = WallAhead();
  Simulate(world, dir / "seq", Small());
  Simulate(world, dir / "seq", Small());  // replacing a sequence is fine
  testing::WriteText(dir / "precious" / "thesis.tex", "...");
  EXPECT_THROW(Simulate(world, dir / "precious", Small()), InputError);
  EXPECT_TRUE(fs::exists(dir / "precious" / "thesis.tex"));
  // No staging folder is left behind: beside the two folders, only the lock file of seq.
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(dir.path())) entries.push_back(e.path().filename().string());
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{".seq.lock", "precious", "seq"}));
}

TEST(Simulator, RejectsBadOptions) {
  SimulatorOptions options = Small();
  std::string error;
  options.rate_hz = 0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("--rate"), std::string::npos);
  options = Small();
  options.depth_noise = -1;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("--depth-noise"), std::string::npos);
  for (const auto& [flag, set] : std::vector<std::pair<std::string, std::function<void(SimulatorOptions*)>>>{
           {"--camera-height", [](SimulatorOptions* o) { o->camera_height_m = 0.0; }},
           {"--camera-pitch", [](SimulatorOptions* o) { o->camera_pitch_deg = 75.0; }},
           {"--camera-roll", [](SimulatorOptions* o) { o->camera_roll_deg = std::nan(""); }}}) {
    options = Small();
    set(&options);
    EXPECT_FALSE(options.IsValid(&error)) << flag;
    EXPECT_NE(error.find(flag), std::string::npos) << error;
  }
}

TEST(NoiseModel, OdometryMatchesTheFormatsModel) {
  Random random(3);
  const Pose2 step(0.1, 0.0, 0.0);  // 10 cm straight
  EXPECT_TRUE(NoisyOdometryStep(step, 0.0, &random).matrix().isApprox(step.matrix()));
  const int n = 100000;
  double heading = 0, heading_sq = 0, along_sq = 0;
  for (int i = 0; i < n; ++i) {
    const Pose2 noisy = NoisyOdometryStep(step, 1.0, &random);
    heading += noisy.theta();
    heading_sq += noisy.theta() * noisy.theta();
    along_sq += (noisy.x() - 0.1) * (noisy.x() - 0.1);
  }
  const double mean = heading / n;
  EXPECT_NEAR(mean, 0.005 * 0.1, 1e-4);                                 // the heading bias
  EXPECT_NEAR(std::sqrt(heading_sq / n - mean * mean), 0.01 * 0.1, 1e-4);  // 0.05|a| + 0.01 d
  EXPECT_NEAR(std::sqrt(along_sq / n), 0.02 * 0.1, 1e-4);
}

TEST(NoiseModel, DepthRangeAndQuantisation) {
  EXPECT_NEAR(DepthNoiseSigma(0.4), 0.0012, 1e-12);
  EXPECT_EQ(QuantizeDepth(0.49, 5000), 0);
  EXPECT_EQ(QuantizeDepth(4.51, 5000), 0);
  EXPECT_EQ(QuantizeDepth(1.00011, 5000), 5001);
}

}  // namespace
}  // namespace roomslam
