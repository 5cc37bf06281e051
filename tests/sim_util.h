#pragma once

// Small simulated sequences, for tests that need one: the box world (tests/test_util.h) or a
// bundled world.

#include <filesystem>

#include "core/common/assets.h"
#include "core/io/world.h"
#include "core/sim/simulator.h"
#include "tests/test_util.h"

namespace roomslam::testing {

inline void SimulateWorld(const World& world, const std::filesystem::path& folder, int width, int height,
                          double rate_hz) {
  SimulatorOptions options;
  options.width = width;
  options.height = height;
  options.rate_hz = rate_hz;
  Simulate(world, folder, options);
}

inline void SimulateBoxWorld(const std::filesystem::path& folder, int width, int height, double rate_hz) {
  SimulateWorld(ParseWorld(kBoxWorldJson, "box.json"), folder, width, height, rate_hz);
}

// name: a world in assets/worlds/ ("suite" for suite.json).
inline void SimulateBundledWorld(const std::string& name, const std::filesystem::path& folder, int width,
                                 int height, double rate_hz) {
  const std::string file = name + ".json";
  SimulateWorld(ParseWorld(std::string(BundledAsset("worlds/" + file)), file), folder, width, height, rate_hz);
}

}  // namespace roomslam::testing
