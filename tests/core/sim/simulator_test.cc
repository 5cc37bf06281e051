#include "core/sim/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <vector>

#include "core/common/assets.h"
#include "core/common/error.h"
#include "core/io/image.h"
#include "core/io/sequence.h"
#include "core/sim/profile.h"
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

// FNV-1a, 64 bits.
std::uint64_t Fnv(const void* data, std::size_t size, std::uint64_t hash = 14695981039346656037ull) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
  return hash;
}

// A seed's sequence is the same from any build: GCC's Release, clang's sanitizer builds (where
// this test runs in CI). The odometry once drew its three noises in the compiler's order of a
// call's arguments, and clang's runs of the realistic demo, seed 2, saw odometry that had drifted
// half as far (0.19 m against 0.40 m). The figures below are those of the GCC build; a change to
// the simulator's models changes them, and they are then taken again from a GCC build.
TEST(Simulator, ASeedGivesTheSameSequenceFromAnyBuild) {
  TempDir dir;
  const std::string asset = "worlds/suite.json";
  SimulatorOptions options;
  options.UseProfile(*NamedProfile("realistic"));
  options.width = 32, options.height = 24, options.rate_hz = 5.0, options.seed = 2;
  Simulate(ParseWorld(std::string(BundledAsset(asset)), asset), dir / "seq", options);
  std::map<std::string, std::uint64_t> hashes;
  for (const char* name : {"odometry.txt", "groundtruth.txt", "detections.txt", "depth.txt"}) {
    const std::string text = testing::ReadText(dir / "seq" / name);
    hashes[name] = Fnv(text.data(), text.size());
  }
  std::uint64_t depth = Fnv(nullptr, 0);
  const Sequence sequence = Sequence::Open(dir / "seq", {});
  for (const SequenceFrame& frame : sequence.frames()) {
    const DepthImage image = ReadDepthPng(frame.depth_path);
    depth = Fnv(image.pixels.data(), image.pixels.size() * sizeof(std::uint16_t), depth);
  }
  hashes["depth pixels"] = depth;
  for (const auto& [name, hash] : hashes) {  // what to take again after a change to the models
    std::printf("%s %016llx\n", name.c_str(), static_cast<unsigned long long>(hash));
  }
  EXPECT_EQ(hashes["odometry.txt"], 0x29cd45f6d77b81b8ull);
  EXPECT_EQ(hashes["groundtruth.txt"], 0xea8a3362f13b9c94ull);
  EXPECT_EQ(hashes["detections.txt"], 0xe007f5d9d4e0d1b4ull);
  EXPECT_EQ(hashes["depth.txt"], 0xa8b845c23cb4e886ull);
  EXPECT_EQ(hashes["depth pixels"], 0x6a513e831ca34966ull);
}

// The sequence's world.json says how often each object was boxed: the objects the camera saw.
TEST(Simulator, CountsTheFramesEachObjectWasBoxedIn) {
  TempDir dir;
  const World world = ParseWorld(R"({"format": "roomslam-world/1", "name": "seen",
      "walls": [{"from": [2.1, -20], "to": [2.1, 20]}],
      "objects": [{"class": "chair", "position": [1.2, 0], "size": [0.5, 0.5, 0.9]},
                  {"class": "sofa", "position": [3.5, 0], "size": [1.8, 0.8, 0.8]},
                  {"class": "cupboard", "clutter": true, "position": [1.2, 1.5], "size": [0.6, 0.4, 1.8]}],
      "path": [[0, 0], [0.4, 0]]})",
                                 "seen.json");
  SimulatorOptions options = Small();
  options.detection_noise = 0.0;  // no misses: every frame with the chair in view boxes it
  const SimulationSummary summary = Simulate(world, dir / "seq", options);
  const World written = LoadWorld(dir / "seq" / "world.json");
  ASSERT_EQ(written.objects.size(), 3u);
  EXPECT_EQ(written.objects[0].detected_frames, summary.frames);  // in view throughout
  EXPECT_EQ(written.objects[1].detected_frames, 0);               // behind the wall
  EXPECT_FALSE(written.objects[2].detected_frames);               // clutter is never detected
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

// A seed gives the same odometry from any compiler: the heading's noise is drawn first, then
// y's, then x's (the order GCC's builds used), not in the compiler's order of a call's arguments.
TEST(NoiseModel, OdometryDrawsInAFixedOrder) {
  const Pose2 step(0.3, -0.1, 0.2);
  Random random(11), same(11);
  const Pose2 noisy = NoisyOdometryStep(step, 1.0, &random);
  const double d = step.translation().norm();
  const double sigma_t = 0.02 * d, sigma_r = 0.05 * 0.2 + 0.01 * d;
  const double theta_noise = same.Gaussian(sigma_r);
  const double y_noise = same.Gaussian(sigma_t);
  const double x_noise = same.Gaussian(sigma_t);
  EXPECT_EQ(noisy.x(), step.x() + x_noise);
  EXPECT_EQ(noisy.y(), step.y() + y_noise);
  EXPECT_EQ(noisy.theta(), Pose2(0.0, 0.0, step.theta() + theta_noise + 0.005 * d).theta());  // wrapped alike
}

TEST(NoiseModel, DepthRangeAndQuantisation) {
  EXPECT_NEAR(DepthNoiseSigma(0.4), 0.0012, 1e-12);
  EXPECT_EQ(QuantizeDepth(0.49, 5000), 0);
  EXPECT_EQ(QuantizeDepth(4.51, 5000), 0);
  EXPECT_EQ(QuantizeDepth(1.00011, 5000), 5001);
}

}  // namespace
}  // namespace roomslam
